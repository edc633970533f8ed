"""Constant-power check (Redfield & Hull 1986): F_R scaling and the minimum finder."""

import numpy as np
import pytest

from cyclimb.model import bicycle
from cyclimb.model.params import Options, rpm_to_rad_s, thesis_bike, thesis_rider
from cyclimb.model.power import crank_power_at
from cyclimb.studies import constant_power as cp

RPM = np.arange(40.0, 141.0, 1.0)


def test_reference_power_is_table4_1_condition(bike):
    # Table 4.1: F_R = 500 N, l_c = 0.17 m; section 4.5: 64 rpm.
    assert cp.reference_power(bike) == pytest.approx(500 * 0.17 * 2 * np.pi * 64 / 60, rel=1e-15)


@pytest.mark.parametrize("model,opts,power_load,factor", [
    ("consistent", Options(), "force_balance", 1.0),
    ("consistent", Options(pedal_load="propulsive"), "force_balance", 2.0),
    ("printed", Options(), "force_balance", 2.0),
    ("printed", Options(), "ankle_moment", 1.0),
])
def test_force_holds_power_exactly(model, opts, power_load, factor, angles, bike):
    P = cp.reference_power(bike)
    F_R = cp.force_for_power(P, RPM, model=model, options=opts, power_load=power_load)
    q1_d = rpm_to_rad_s(RPM)
    # closed form: tangential load P = F_R l_c q1_d, propulsive/force-balance half of it
    np.testing.assert_allclose(F_R, factor * P / (bike.l_c * q1_d), rtol=1e-12)
    # independent evaluation of the mean crank power with the scaled force: round-off (1e-9 W)
    M_BR = bicycle.bicycle_rider_mass(bike.M_B, thesis_rider().M_R)
    F = cp.applied_load(model, angles, F_R=F_R[:, None], M_BR=M_BR, g=bike.g, options=opts,
                        power_load=power_load)
    power = np.mean(crank_power_at(angles, q1_d[:, None], F, l_c=bike.l_c), axis=-1)
    np.testing.assert_allclose(power, P, rtol=0, atol=1e-9)


def test_force_for_power_with_acceleration_and_friction(angles, bike):
    # the horizontal propulsive load M_BR (xdd + mu g) does no mean work over even angles,
    # so the power is still held when it is large
    P = 300.0
    opts = Options(pedal_load="propulsive")
    F_R = cp.force_for_power(P, 90.0, options=opts, accel=3.0, mu=0.05)
    F = cp.applied_load("consistent", angles, F_R=F_R, xdd=3.0, mu=0.05, M_BR=90.0, g=bike.g,
                        options=opts)
    assert np.mean(crank_power_at(angles, rpm_to_rad_s(90.0), F, l_c=bike.l_c)) == \
        pytest.approx(P, abs=1e-9)


def test_curves_use_the_scaled_force():
    c = cp.constant_power_curves("consistent", power=cp.reference_power(), rpm=[64.0],
                                 saddle_pct=[75.0])
    assert c.F_R[0] == pytest.approx(thesis_bike().F_R, rel=1e-12)  # 64 rpm gives back 500 N


def test_minimum_known_by_construction():
    # y = a/c + b c^2 has its minimum at c* = (a / 2b)^(1/3); pick c* = 105 rpm.
    b = 1e-4
    a = 2 * b * 105.0**3
    y = a / RPM + b * RPM**2
    m = cp.locate_minimum(RPM, y)
    assert m.location == "interior"
    assert m.grid_rpm == 105.0
    # parabolic vertex on a 1 rpm grid: error O(h^2 f'''/f'') << 0.05 rpm
    assert m.refined_rpm == pytest.approx(105.0, abs=0.05)
    # the same curve shifted to c* = 104.4 is refined off the grid point
    a2 = 2 * b * 104.4**3
    m2 = cp.locate_minimum(RPM, a2 / RPM + b * RPM**2)
    assert m2.refined_rpm == pytest.approx(104.4, abs=0.05)


def test_minimum_at_bound_is_flagged():
    assert cp.locate_minimum(RPM, 1.0 / RPM).location == "upper_bound"
    assert cp.locate_minimum(RPM, RPM).location == "lower_bound"
    y = 1.0 / RPM
    y[3] = np.nan
    assert cp.locate_minimum(RPM, y).location == "undefined"


def test_minima_table_columns_and_reachability():
    _, minima = cp.constant_power_study("consistent", rpm=RPM, saddle_pct=[75.0, 100.0],
                                        power_factors=(1.0,), variants=[("default", Options(),
                                                                         "force_balance")])
    assert set(minima["joint"]) == {"ankle", "knee", "hip"}
    assert not minima.loc[minima["saddle_pct"] == 100.0, "reachable"].any()  # max 82.89 %
    assert (minima.loc[minima["saddle_pct"] == 100.0, "min_location"] == "undefined").all()
    assert minima.loc[minima["saddle_pct"] == 75.0, "reachable"].all()
