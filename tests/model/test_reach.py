"""Saddle-height readings (section 3.1.7) and where the linkage closes under each.

The reach of ``cyclimb.model.reach.reachable_range`` (a scan refined by bisection on the
closure test) is checked against closed forms and an ankle path written out here.
"""

import numpy as np
import pytest
from scipy.optimize import brentq

from cyclimb.model import reach
from cyclimb.model.params import Options, thesis_bike, thesis_rider
from cyclimb.model.solver import geometry, reachable_saddle
from cyclimb.studies import fit

RIDER, BIKE = thesis_rider(), thesis_bike()
SEG = geometry(RIDER, BIKE, Options().resolve("consistent"))
L, l_c, l_x = float(SEG.L), BIKE.l_c, BIKE.l_x
l_f, l_s, l_t = float(SEG.l_f), float(SEG.l_s), float(SEG.l_t)
# bisection stops at 1e-4 % and the table rounds to 1e-4 %: 3e-4 % of L is ~3 micrometres
TOL_PCT = 3e-4


def _range(**opts):
    return reachable_saddle("consistent", Options(saddle_definition="hip_to_pedal",
                                                  **opts).resolve("consistent"))


@pytest.mark.parametrize("definition", ["vertical", "hypotenuse", "hip_to_pedal"])
def test_hip_height_inverts_and_measures_the_stated_line(definition):
    pct = np.array([30.0, 72.0, 85.0, 100.0])
    l_y = reach.hip_height(pct, L=L, l_x=l_x, l_c=l_c, saddle_definition=definition)
    back = reach.saddle_pct_of_hip(l_y, L=L, l_x=l_x, l_c=l_c, saddle_definition=definition)
    np.testing.assert_allclose(back, pct, rtol=1e-12)
    # the line each reading names, measured from the hip at (l_x, l_y)
    end = {"vertical": None, "hypotenuse": (0.0, 0.0), "hip_to_pedal": (0.0, -l_c)}[definition]
    length = l_y if end is None else np.hypot(l_x - end[0], l_y - end[1])
    np.testing.assert_allclose(length, pct / 100 * L, rtol=1e-12)


def test_lowest_height_puts_the_hip_on_the_crank_axis():
    low = float(reach.lowest_saddle_pct(L=L, l_x=l_x, l_c=l_c, saddle_definition="hip_to_pedal"))
    assert low == pytest.approx(100 * np.hypot(l_x, l_c) / L, rel=1e-12)
    assert np.isnan(reach.hip_height_or_nan(low - 0.01, L=L, l_x=l_x, l_c=l_c,
                                            saddle_definition="hip_to_pedal"))
    with pytest.raises(reach.SaddleHeightUnreachable, match="below the crank axis"):
        reach.hip_height(low - 0.01, L=L, l_x=l_x, l_c=l_c, saddle_definition="hip_to_pedal")


def test_reach_with_vertical_foot_matches_the_closed_form():
    # Fig 3.8: the ankle stays on the vertical through the crank axis, lowest at BDC at
    # (0, l_f - l_c). The leg straightens there when the hip-ankle distance is l_s + l_t:
    # l_y = sqrt((l_s + l_t)^2 - l_x^2) + l_f - l_c, and s L = hypot(l_x, l_y + l_c).
    hi = 100 * np.hypot(l_x, np.sqrt((l_s + l_t) ** 2 - l_x**2) + l_f) / L
    lo = 100 * np.hypot(l_x, l_c) / L  # hip on the crank axis
    (got_lo, got_hi), = _range(foot_reference="vertical").intervals
    assert got_lo == pytest.approx(lo, abs=TOL_PCT)
    assert got_hi == pytest.approx(hi, abs=TOL_PCT)
    # an independent implementation of the reach test: 23.71-99.46 %
    assert (round(got_lo, 2), round(got_hi, 2)) == (23.71, 99.46)


def test_reach_with_horizontal_foot_matches_an_ankle_path_written_out():
    # eq. 3.17 with q2 from the horizontal: ankle = l_c (sin q1, cos q1) + l_f (cos q2, sin q2),
    # l_f sin q2 = l_c sin q1 (eq. 3.71). Upper edge: max over the 72 angles of the
    # hip-ankle distance equals l_s + l_t.
    q1 = np.arange(72) * 2 * np.pi / 72
    q2 = np.arcsin(l_c * np.sin(q1) / l_f)
    ax, ay = l_c * np.sin(q1) + l_f * np.cos(q2), l_c * np.cos(q1) + l_f * np.sin(q2)

    def excess(pct):
        l_y = np.sqrt((pct / 100 * L) ** 2 - l_x**2) - l_c
        return np.max(np.hypot(l_x - ax, l_y - ay)) - (l_s + l_t)

    hi = brentq(excess, 50.0, 100.0, xtol=1e-9)
    (got_lo, got_hi), = _range(foot_reference="horizontal").intervals
    assert got_hi == pytest.approx(hi, abs=TOL_PCT)
    assert got_lo == pytest.approx(100 * np.hypot(l_x, l_c) / L, abs=TOL_PCT)
    # an independent 0.05 % scan gives 72.05 %; the edge is 72.061 %, 0.011 % higher (the
    # scan stops at the last step below it): within 0.02 %
    assert got_hi == pytest.approx(72.05, abs=0.02)


def test_printed_model_reaches_all_of_table_4_1_under_every_reading():
    for sd in ("vertical", "hypotenuse", "hip_to_pedal"):
        rng = reachable_saddle("printed", Options(saddle_definition=sd).resolve("printed"))
        assert rng.contains(72.0) and rng.contains(100.0), sd


def test_knee_flexion_at_bdc_follows_the_law_of_cosines():
    # vertical foot: ankle at (0, l_f - l_c) at BDC; knee angle between thigh and shank
    opts = Options().resolve("consistent")
    pct = np.array([72.0, 80.0, 90.0, 96.0, 99.0])
    l_y = reach.hip_height(pct, L=L, l_x=l_x, l_c=l_c, saddle_definition="hip_to_pedal")
    d = np.hypot(l_x, l_y - (l_f - l_c))
    inner = np.degrees(np.arccos((l_s**2 + l_t**2 - d**2) / (2 * l_s * l_t)))
    got = fit.knee_flexion_bdc(pct, opts=opts, rider=RIDER, bike=BIKE)
    np.testing.assert_allclose(got, 180.0 - inner, atol=1e-9)
    assert np.all(np.diff(got) < 0)  # a higher saddle straightens the leg
    # an independent implementation: about 99 deg at 72 % and 12 deg at 99 % (within 1 deg)
    assert got[0] == pytest.approx(99.0, abs=1.0) and got[-1] == pytest.approx(12.0, abs=1.0)


def test_bike_fit_knee_band_falls_near_96_to_98_pct():
    # Holmes et al. 25-35 deg at BDC (data/bikefit_rules.csv) under the consistent default
    lo, hi = fit.pct_for_flexion(25.0, 35.0, opts=Options().resolve("consistent"),
                                 rider=RIDER, bike=BIKE)
    assert 95.5 < lo < 96.5 and 97.0 < hi < 98.0


def test_nearest_reachable_height_rounds_inside_the_range():
    rng = _range()
    assert rng.nearest(100.0) == 99.4  # 99.4575 rounded down to the 0.1 % grid
    assert rng.nearest(85.0) == 85.0  # reachable: itself
    assert rng.nearest(10.0) == 23.8  # 23.7056 rounded up
    assert np.isnan(reach.ReachRange(()).nearest(50.0))
