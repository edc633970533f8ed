"""Model values for the published values: readings, the cadence map, the row kinds."""

import numpy as np
import pandas as pd
import pytest

from cyclimb.io import published_values
from cyclimb.model import crank_side_branch
from cyclimb.studies import published_loads as pl
from cyclimb.studies import published_readings as pr
from cyclimb.studies import published_study as ps

HORIZONTAL_HALF_L = {"foot_reference": "horizontal", "saddle_definition": "vertical",
                     "saddle_pct": 50.0}


@pytest.mark.parametrize(("foot", "pct", "branch"), [("vertical", 80.0, "plus"),
                                                     ("vertical", 50.0, "plus"),
                                                     ("horizontal", 50.0, "minus")])
def test_crank_side_branch(foot, pct, branch):
    got = crank_side_branch(pct, foot_reference=foot, saddle_definition="vertical")
    assert got == branch
    (r,) = pr.readings("consistent", [{"foot_reference": foot, "saddle_definition": "vertical",
                                       "saddle_pct": pct}])
    assert r.knee_branch == branch


def _thesis_specs(model="consistent"):
    specs, status = pl.study_loads(model, mirror=None, include_measured=False)
    assert status == [] and [s.label for s in specs] == ["thesis_500N", "thesis"]
    return specs


def test_issue_11_independent_implementation():
    # Issue 11 section 7: with the horizontal foot reference, the knee on the crank side of
    # the hip-ankle line and the hip at half L, an independent implementation finds the knee
    # and hip minima at 87/72, 106/90 and 120/103 rpm at 100, 200 and 300 W (one leg, the
    # thesis load F_R = P / (l_c q1_d)). It reports whole rpm: +-1 rpm.
    rs = pr.readings("consistent", [HORIZONTAL_HALF_L])
    specs = [s for s in _thesis_specs() if s.label == "thesis"]
    m = ps.optimum_cadence_map("consistent", specs, rs, powers=[100.0, 200.0, 300.0],
                               rpm=np.arange(40.0, 161.0, 1.0))
    got = m.set_index(["power_W", "joint"])["min_cadence_rpm"]
    for P, knee, hip in ((100, 87, 72), (200, 106, 90), (300, 120, 103)):
        assert abs(got[(P, "knee")] - knee) <= 1.0
        assert abs(got[(P, "hip")] - hip) <= 1.0
    assert (m["min_location"][m["joint"] != "ankle"] == "interior").all()


def test_band_powers_interpolates_the_crossing():
    m = pd.DataFrame({"model": "consistent", "load": "x", "reading": "r", "joint": "knee",
                      "power_W": [100.0, 200.0, 300.0], "min_cadence_rpm": [90.0, 100.0, 120.0],
                      "min_location": "interior"})
    b = ps.band_powers(m).iloc[0]
    assert b["power_at_95_rpm_W"] == pytest.approx(150.0)
    assert b["power_at_100_rpm_W"] == pytest.approx(200.0)
    assert b["power_at_105_rpm_W"] == pytest.approx(225.0)
    m.loc[2, "min_location"] = "upper_bound"  # a bound is not a crossing
    assert np.isnan(ps.band_powers(m).iloc[0]["power_at_105_rpm_W"])


def test_model_values_rows_and_loads():
    pub = published_values.with_numbers(published_values.read_cells())
    pub = pub[pub["id"].isin(["macintosh_2000_100W", "ericson_1986_share_knee_extensor",
                              "gregor_1985_knee_flexor_onset"])]
    rs = pr.readings("consistent", [{"foot_reference": "vertical",
                                     "saddle_definition": "vertical", "saddle_pct": 75.0}])
    mv = ps.model_values("consistent", pub, _thesis_specs(), rs,
                         rpm=np.arange(40.0, 161.0, 2.0), crank_lengths_m=[0.17],
                         n_angles=72, n_angles_work=72)
    loads = mv.groupby("id")["load"].apply(set)
    # a fixed 500 N cannot hold a power across cadences: only the scaled load for optima
    assert loads["macintosh_2000_100W"] == {"thesis"}
    assert loads["ericson_1986_share_knee_extensor"] == {"thesis", "thesis_500N"}
    er = mv[mv["id"] == "ericson_1986_share_knee_extensor"].set_index("load")
    np.testing.assert_allclose(er.loc["thesis", "mean_crank_power_W"], 60.0, rtol=1e-9)
    np.testing.assert_allclose(er.loc["thesis_500N", "mean_crank_power_W"],
                               500 * 0.17 * 2 * np.pi, rtol=1e-9)  # 60 rpm: 1 rev/s
    assert np.isfinite(mv["model_value"][mv["id"] == "macintosh_2000_100W"]).all()


def test_printed_model_gives_reasons_not_numbers_for_joint_powers():
    pub = published_values.with_numbers(published_values.read_cells())
    pub = pub[pub["id"].isin(["ericson_1986_share_knee_extensor"])]
    rs = pr.readings("printed", [HORIZONTAL_HALF_L, {"foot_reference": "vertical",
                                                     "saddle_definition": "vertical",
                                                     "saddle_pct": 80.0}])
    assert len(rs) == 1  # the printed equations fix the foot reference (horizontal)
    mv = ps.model_values("printed", pub, _thesis_specs("printed"), rs,
                         rpm=np.arange(40.0, 161.0, 5.0), crank_lengths_m=[0.17])
    assert mv["model_value"].isna().all() and mv["reason"].str.contains("E-BAL").all()


def test_knee_side_matches_the_facing_direction():
    # the rider faces +x for the Fig 3.8 foot (knee in front), -x for eq. 3.17's foot
    for spec in ({"foot_reference": "vertical", "saddle_definition": "vertical",
                  "saddle_pct": 80.0}, HORIZONTAL_HALF_L):
        t = pr.readings_table("consistent", pr.readings("consistent", [spec]))
        assert t["rider_faces"].iloc[0] == ("+x" if spec["foot_reference"] == "vertical"
                                            else "-x")


def test_unreachable_height_is_computed_at_the_nearest_one():
    # hip to pedal surface closes the Table 4.1 linkage up to 99.46 %: 100 % -> 99.4 %
    (r,) = pr.readings("consistent", [{"foot_reference": "vertical",
                                       "saddle_definition": "hip_to_pedal",
                                       "saddle_pct": 100.0}])
    assert r.saddle_pct == pytest.approx(99.4) and r.saddle_requested_pct == 100.0
    (r,) = pr.readings("consistent", [{"foot_reference": "vertical",
                                       "saddle_definition": "hip_to_pedal",
                                       "saddle_pct": 75.0}])
    assert r.saddle_pct == r.saddle_requested_pct == 75.0


def test_unstated_power_is_computed_over_the_band_and_at_p_ref():
    pub = published_values.with_numbers(published_values.read_cells())
    pub = pub[pub["id"].isin(["redfield_hull_1986_knee", "macintosh_2000_100W"])]
    rs = pr.readings("consistent", [{"foot_reference": "vertical",
                                     "saddle_definition": "vertical", "saddle_pct": 75.0}])
    mv = ps.model_values("consistent", pub, _thesis_specs(), rs,
                         rpm=np.arange(40.0, 161.0, 2.0), crank_lengths_m=[0.17],
                         unstated_powers=[50.0, 100.0, 400.0])
    rh = mv[mv["id"] == "redfield_hull_1986_knee"].set_index("model_power_W")
    assert list(rh["power_role"]) == ["band", "band", "band", "reference"]
    np.testing.assert_allclose(rh.index, [50.0, 100.0, 400.0, ps.P_REF])
    # the optimum moves with the power (inverse scaling of force with cadence)
    assert rh["model_value"].iloc[0] < rh["model_value"].iloc[2]
    mc = mv[mv["id"] == "macintosh_2000_100W"]
    assert list(mc["power_role"]) == ["stated"] and (mc["model_power_W"] == 50.0).all()
