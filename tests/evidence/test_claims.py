"""Claims ledger: helpers on curves whose answer is known by construction, the criterion
language, the verdict rule, and the ledger file itself (data/claims.csv)."""

import os
import re
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from cyclimb.evidence import claims
from cyclimb.evidence import curve_features as cf
from cyclimb.evidence.claims import CheckValue, parse_arguments, parse_criterion, verdict
from cyclimb.evidence.claims_checks import CHECKS
from cyclimb.studies import sweeps

ROOT = Path(__file__).resolve().parents[2]
LEDGER = claims.load_claims(ROOT / "data" / "claims.csv")
THESIS = Path(os.environ.get("CYCLIMB_THESIS", "/work/shared/thesis/thesis.md"))
A = np.arange(72) * 5.0  # the thesis' 72 crank angles [deg]


# ------------------------------------------------------------------- helpers
@pytest.mark.parametrize("peak", [0.0, 37.0, 152.5, 358.0])
def test_peak_angle_of_a_shifted_cosine(peak):
    y = 3.0 * np.cos(np.radians(A - peak))
    # parabolic refinement on a 5 deg grid: error of a cosine vertex is far below 0.5 deg
    assert cf.circular_distance(cf.peak_angle(A, y), peak) < 0.5
    assert cf.circular_distance(cf.peak_angle(A, y, feature="min"), peak + 180) < 0.5


def test_zero_crossings_of_a_sine_are_interpolated_and_directed():
    y = np.sin(np.radians(A - 22.0))
    up = cf.zero_crossings(A, y, direction="up")
    down = cf.zero_crossings(A, y, direction="down")
    # linear interpolation across 5 deg of a unit sine near its zero: error < 0.01 deg
    np.testing.assert_allclose(up, [22.0], atol=0.01)
    np.testing.assert_allclose(down, [202.0], atol=0.01)
    np.testing.assert_allclose(cf.zero_crossings(A, y), [22.0, 202.0], atol=0.01)


def test_zero_crossing_across_the_wrap_and_a_touch_is_no_crossing():
    wrap = np.sin(np.radians(A + 2.5))  # crosses upward at 357.5 deg, between 355 and 0
    np.testing.assert_allclose(cf.zero_crossings(A, wrap, direction="up"), [357.5], atol=0.01)
    touch = 1.0 - np.cos(np.radians(A))  # zero at 0 deg but never negative
    assert cf.zero_crossings(A, touch).size == 0
    assert cf.nearest_miss(cf.zero_crossings(A, touch), [0.0]) == 180.0


def test_nearest_miss_and_circular_distance():
    assert cf.circular_distance(350.0, 10.0) == pytest.approx(20.0)
    assert cf.nearest_miss([88.0, 275.0], [90.0, 270.0]) == pytest.approx(5.0)


def test_dominant_cycles_ignores_the_constant():
    y = 5.0 + np.sin(2 * np.radians(A)) + 0.3 * np.cos(np.radians(A))
    assert cf.dominant_cycles(y) == 2
    assert cf.dominant_cycles(np.abs(np.sin(np.radians(A)))) == 2  # |sin|: two humps


def test_crossing_speed_of_two_lines():
    rpm = np.arange(5.0, 131.0)
    knee, ankle = 1.5 * rpm, 25.2 + rpm  # cross at 50.4 rpm, between grid points
    speed, n = cf.crossing_speed(rpm, knee, ankle)
    assert speed == pytest.approx(50.4, abs=1e-9) and n == 1  # linear: exact
    assert np.isnan(cf.crossing_speed(rpm, ankle + 100, ankle)[0])
    assert cf.crossing_speed(rpm, ankle - 1, ankle)[1] == 0


def test_linear_fit_relative_change_and_nonlinearity():
    x = np.arange(6.0)
    f = cf.linear_fit(x, 100.0 - 0.1 * x)  # -0.5 N m over 0-5 on 100 N m
    assert f.slope == pytest.approx(-0.1)
    assert f.rel_change_pct == pytest.approx(-0.5)
    assert f.nonlinearity_pct == pytest.approx(0.0, abs=1e-6)
    bent = cf.linear_fit(x, 100.0 + x + 0.2 * (x - 2.5) ** 2)
    assert bent.nonlinearity_pct > 5.0  # a 0.8 N m bow on a 5 N m change
    assert cf.linear_fit(x, np.full(6, 7.0)).nonlinearity_pct == 0.0


PCT = np.array([100.0, 95, 90, 85, 80, 75, 72])


def test_saddle_shape_of_a_parabola_peaking_at_95():
    s = cf.saddle_shape(PCT, -((PCT - 95.0) ** 2))
    assert s == {"rises_100_95": 1.0, "falls_95_75": 1.0, "bends_at_75": 0.0}


def test_saddle_shape_that_bends_at_75():
    y = -((PCT - 95.0) ** 2)
    y[-1] = -420.0  # slope 75->72 flattens (6.7 per %, was 35): curvature turns positive
    assert cf.saddle_shape(PCT, y)["bends_at_75"] == 1.0


def test_saddle_shape_with_unreachable_heights_is_nan_not_false():
    y = -((PCT - 95.0) ** 2)
    y[:4] = np.nan  # 85-100 % unreachable, as in the consistent model
    s = cf.saddle_shape(PCT, y)
    assert np.isnan(s["rises_100_95"]) and np.isnan(s["bends_at_75"])
    assert s["falls_95_75"] == 1.0


def test_stroke_ratio_and_steepest_fall():
    y = 1.0 + 0.5 * np.sin(np.radians(A))
    # (1 + 1/pi) / (1 - 1/pi) = 1.934 for the continuous curve; 72 samples within 1 %
    assert cf.stroke_ratio(A, y) == pytest.approx((np.pi + 1) / (np.pi - 1), rel=0.01)
    step = np.where(A < 345.0, 1.0, 0.0)
    assert cf.steepest_fall(A, step) == pytest.approx(342.5)


# ------------------------------------------------------------ criteria, verdicts
def test_criterion_language():
    c = parse_criterion("angle_deg within 15 of 30 and n < 3; partly: n >= 1")
    assert [str(x) for x in c.primary] == ["angle_deg within 15 of 30", "n < 3"]
    np.testing.assert_array_equal(c.primary[0].holds([350.0, 44.0, 46.0, np.nan]),
                                  [0.0, 1.0, 0.0, np.nan])
    # circular only for *_deg names
    np.testing.assert_array_equal(parse_criterion("x within 15 of 0").primary[0].holds([350.0]),
                                  [0.0])
    assert parse_criterion("untestable: an opinion").special
    with pytest.raises(ValueError, match="cannot parse"):
        parse_criterion("peak about 30")


def test_verdict_rule():
    crit = parse_criterion("v < 1; partly: v < 5")
    cv = lambda v, **kw: CheckValue(tuple(map(str, v)), {"v": np.array(v, float)}, **kw)  # noqa: E731
    assert verdict(crit, cv([0.5, 0.2]))[0] == "reproduces"
    assert verdict(crit, cv([0.5, 2.0]))[0] == "partly"
    assert verdict(crit, cv([2.0, 3.0]))[0] == "partly"  # the partly clause holds
    assert verdict(crit, cv([2.0, 9.0]))[0] == "does not"
    assert verdict(crit, cv([0.5, np.nan]))[0] == "partly"  # half cannot be computed
    assert verdict(crit, CheckValue((), untested=("100 % (unreachable)",))) == (
        "cannot be tested here", "100 % (unreachable)")
    # conditions whose extremum lies at the grid edge are not judged
    edge = lambda v, e: CheckValue(tuple(map(str, v)), {"v": np.array(v, float),  # noqa: E731
                                                        "at_grid_edge": np.array(e, float)})
    assert verdict(crit, edge([0.5, 0.5], [1, 1]))[0] == "at the grid edge"
    assert verdict(crit, edge([0.5, 0.5], [0, 1]))[0] == "at the grid edge"  # never reproduces
    assert verdict(crit, edge([9.0, 0.5], [0, 1]))[0] == "does not"  # a found one fails
    assert verdict(crit, edge([9.0, 0.5], [1, 0]))[0] == "at the grid edge"  # 9.0 is unjudged
    with pytest.raises(KeyError, match="computes no"):
        verdict(parse_criterion("w > 0"), cv([1.0]))


def test_ledger_marks_decide_the_verdict_of_record():
    assert claims.ledger_verdict("", "partly", "why") == ("partly", "why")
    v, why = claims.ledger_verdict("not diagnostic: no model input", "reproduces", "all hold")
    assert v == "not diagnostic" and why.startswith("no model input")
    assert claims.ledger_verdict("needs: curves", "reproduces", "")[0] == "cannot be tested here"
    with pytest.raises(ValueError, match="diagnostic mark"):
        claims.ledger_verdict("maybe", "reproduces", "")


def test_a_mark_the_grid_contradicts_stops_the_ledger():
    ledger = pd.DataFrame({"id": ["X1", "X2"], "diagnostic": ["not diagnostic: reason", ""]})
    res = pd.DataFrame({"claim_id": ["X1", "X1", "X2"], "check": ["accel_trend"] * 3,
                        "check_verdict": ["reproduces", "does not", "does not"],
                        "n_failing": [0, 3, 2], "value": ["a", "b", "c"], "criterion": ["x"] * 3})
    table = claims.diagnostic_table(res, ledger).set_index("claim_id")
    assert table.loc["X1", "finding"].startswith("contradicted")
    assert table.loc["X2", "finding"] == "can fail: fails under 1 of 1 evaluations"
    with pytest.raises(ValueError, match="X1"):
        claims.check_marks(table.reset_index())


# ------------------------------------------------------------------- the ledger
def test_ledger_columns_ids_and_checks():
    assert list(LEDGER.columns) == ["id", "section", "claim", "quantity", "check", "arguments",
                                    "criterion", "thesis_value", "unstated_parameters",
                                    "diagnostic"]
    assert LEDGER["id"].is_unique
    marks = LEDGER["diagnostic"]
    assert marks.map(lambda m: m == "" or m.startswith(("not diagnostic: ", "needs: "))).all()
    # a mark applies to a claim a check computes; untestable claims say so in the criterion
    assert not (LEDGER.loc[marks != "", "check"].isin(claims.SPECIAL_CHECKS)).any()
    unknown = set(LEDGER["check"]) - set(CHECKS)
    assert not unknown, f"checks not in cyclimb.evidence.claims_checks: {unknown}"


@pytest.mark.parametrize("row", LEDGER.to_dict("records"), ids=list(LEDGER["id"]))
def test_every_criterion_parses(row):
    crit = parse_criterion(row["criterion"])
    special = row["check"] in claims.SPECIAL_CHECKS
    assert bool(crit.special) == special, "untestable claims and only they have a reason"
    parse_arguments(row["arguments"])


@pytest.mark.skipif(not THESIS.exists(), reason="thesis.md not available")
def test_every_claim_is_quoted_verbatim():
    text = re.sub(r"\s+", " ", THESIS.read_text())
    missing = [r["id"] for r in LEDGER.to_dict("records")
               if re.sub(r"\s+", " ", r["claim"]).strip() not in text]
    assert not missing


@pytest.fixture(scope="module")
def small_tables():
    """A reduced sweep of the printed model at 100 % (reachable) and of the consistent
    model at 100 % (unreachable) and 75 %."""
    out = {}
    for model in ("printed", "consistent"):
        prof = sweeps.sweep(model, rpm=[10, 50, 64, 80, 110, 130], accel=[0, 3, 5],
                            saddle_pct=[75, 100])
        avg = sweeps.averages(sweeps.sweep(model, rpm=np.union1d(np.arange(5, 131, 5.0), [64]),
                                           accel=[0, 1, 2, 3, 4, 5], saddle_pct=[75, 100]))
        out[(model, "defaults")] = claims.Tables(model, prof, avg)
    return out


def test_evaluate_profile_and_average_claims(small_tables):
    sel = LEDGER[LEDGER["check"].isin(["extremum_angle", "accel_trend", "crossing_cadence",
                                       "untestable"])]
    res = claims.evaluate(sel, small_tables, readings={"saddle_pct": (100.0, 75.0)})
    assert set(res["verdict"]) <= set(claims.VERDICTS)
    # the consistent model cannot reach 100 %: every reading-dependent claim there says so
    c100 = res[(res["model"] == "consistent") & (res["figure_saddle_pct"] == 100)]
    assert (c100["verdict"] == "cannot be tested here").all()
    assert c100["why"].str.contains("unreachable").all()
    assert (res.loc[res["check"] == "untestable", "verdict"] == "cannot be tested here").all()
    counts = claims.summary(res)
    per = counts.groupby(["model", "figure_saddle_pct"])["n_claims"].sum()
    assert (per == len(sel)).all()  # each scenario counts every claim once
    assert isinstance(claims.reading_sensitivity(res), pd.DataFrame)


# ---------------------------------------------------- default reading, substitution
def test_one_default_verdict_per_claim_and_model_and_substitution_is_named():
    shared = dict(friction=sweeps.friction_table(mu=[0.0, 0.05], accel=[0.0]))
    sads = [72.0, 75.0, 80.0, 85.0, 90.0, 95.0, 100.0]
    prof = sweeps.sweep("consistent", rpm=[64.0], accel=[0.0], saddle_pct=sads, substitute=True)
    avg = sweeps.averages(sweeps.sweep("consistent", rpm=[64.0], accel=[0.0, 5.0],
                                       saddle_pct=sads, substitute=True))
    other = sweeps.sweep("consistent", rpm=[64.0], accel=[0.0], saddle_pct=sads,
                         options=claims_options(saddle_definition="vertical"))
    tables = {("consistent", "defaults"): claims.Tables("consistent", prof, avg, **shared),
              ("consistent", "saddle_definition=vertical"): claims.Tables(
                  "consistent", other, sweeps.averages(other), **shared)}
    ledger = LEDGER[LEDGER["id"].isin(["C4.6-05", "C4.7-10"])]
    res = claims.evaluate(ledger, tables)
    default = claims.default_verdicts(res)
    assert sorted(default["claim_id"]) == ["C4.6-05", "C4.7-10"]
    assert (default["substitution"].str.contains("100 % computed at 99.4 %")).all()
    sens = claims.reading_sensitivity(res).set_index("claim_id")
    # under the vertical reading 85-100 % cannot close: C4.7-10 cannot be tested there
    assert "saddle_definition=vertical: cannot be tested here" in sens.loc["C4.7-10", "verdicts"]
    assert sens.loc["C4.7-10", "verdicts"].startswith("defaults: ")


def claims_options(**kw):
    from cyclimb.model.params import Options

    return Options(**kw)
