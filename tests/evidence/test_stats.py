"""Tests of cyclimb.evidence.stats and stats_ordinal on the responses of Tables 3.1-3.6."""

from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from scipy import stats as sps

from cyclimb.evidence import model_agreement as ma
from cyclimb.evidence import stats as cs
from cyclimb.evidence import stats_ordinal as co

ROOT = Path(__file__).resolve().parents[2]
CSV = ROOT / "data" / "subject_responses.csv"
SHA = ROOT / "data" / "subject_responses.sha256"
THESIS = Path("/work/shared/thesis/thesis.md")


@pytest.fixture(scope="module")
def responses():
    return cs.load_responses(CSV, sha256_path=SHA)


@pytest.fixture(scope="module")
def fit(responses):
    return co.fit_proportional_odds(responses, n_boot=40)


# ------------------------------------------------------------------ transcription
def test_row_counts(responses):
    # 10 subjects x 3 saddle heights x 3 joints (section 3.2.2, Tables 3.1-3.6)
    assert len(responses) == 90
    assert responses["subject"].nunique() == 10
    assert responses.groupby("table").size().to_dict() == {
        "3.1": 24, "3.2": 24, "3.3": 24, "3.4": 6, "3.5": 6, "3.6": 6}
    assert set(responses.loc[responses["group"] == "athletic", "subject"]) == {"F", "J"}
    assert set(responses.loc[responses["sex"] == "female", "subject"]) == {"I"}
    assert "male" not in set(responses["sex"])  # the thesis states no one's sex but I's
    assert responses.loc[responses["table"].isin(["3.1", "3.2"]), "rpm"].eq(64).all()
    assert responses.loc[~responses["table"].isin(["3.1", "3.2"]), "rpm"].isna().all()


@pytest.mark.skipif(not THESIS.exists(), reason="thesis text not available")
def test_transcription_matches_thesis_lines(responses):
    lines = THESIS.read_text().splitlines()
    first = {"3.1": 806, "3.2": 820, "3.3": 836, "3.4": 852, "3.5": 860, "3.6": 868}
    raw = pd.read_csv(CSV, dtype=str)
    for table, l0 in first.items():
        n = 8 if table in ("3.1", "3.2", "3.3") else 2
        for ln in range(l0, l0 + n):
            f = lines[ln - 1].split("\t")
            sub = raw[(raw["table"] == table) & (raw["subject"] == f[0].lstrip("*"))]
            assert list(sub["response"]) == f[3:6], (table, f[0])
            assert set(sub["weight_kg"]) == {f[1]} and set(sub["height_m"]) == {f[2]}


def test_sha256_mismatch_is_reported(tmp_path):
    bad = tmp_path / "r.csv"
    bad.write_bytes(CSV.read_bytes() + b"\n")
    with pytest.raises(ValueError, match="sha256"):
        cs.load_responses(bad, sha256_path=SHA)


@pytest.mark.parametrize("column, value, message", [
    ("joint", "elbow", "'joint'"), ("response", "x", "'response'"),
    ("group", "pro", "'group'"), ("response", "1.5", "non-integer")])
def test_validation_names_column_and_value(column, value, message):
    raw = pd.read_csv(CSV, dtype=str, keep_default_na=False)
    raw.loc[0, column] = value
    with pytest.raises(ValueError, match=message):
        cs.validate_responses(raw)


def test_validation_rejects_missing_cell():
    raw = pd.read_csv(CSV, dtype=str, keep_default_na=False).iloc[1:]
    with pytest.raises(ValueError, match="do not have all"):
        cs.validate_responses(raw)


# --------------------------------------------------------------- printed summaries
def test_summary_rows_recompute(responses):
    printed = pd.read_csv(ROOT / "data" / "table_summary_rows.csv", dtype=str)
    check = cs.check_summary_rows(responses, printed)
    f = check.to_frame()
    assert len(f) == 30 and f["mean_matches"].all()  # every printed mean recomputes
    # Findings (data/errata.csv (SUBJ-*)), asserted so a transcription change shows up:
    mismatches = set(map(tuple, f.loc[f["sd_matches"] == "neither", ["table", "column"]].values))
    assert mismatches == {("3.1", "ankle"), ("3.2", "hip")}  # SUBJ-06, SUBJ-05
    assert not (f["sd_matches"] == "sample").any()
    assert check.sd_kind_used().startswith("population")  # SUBJ-04
    t31 = f[(f["table"] == "3.1") & (f["column"] == "ankle")].iloc[0]
    assert t31["sd_matches_truncated"]  # 0.829 printed as 0.82


def test_describe_hand_values(responses):
    d = cs.describe(responses, by="table").to_frame()
    w = d[(d["level"] == "3.4") & (d["variable"] == "weight_kg")].iloc[0]
    # F 98 kg, J 80 kg: mean 89, population SD 9, sample SD 9*sqrt(2)
    assert (w["n"], w["mean"], w["median"]) == (2, 89.0, 89.0)
    assert w["sd_population"] == pytest.approx(9.0, abs=1e-12)
    assert w["sd_sample"] == pytest.approx(9.0 * np.sqrt(2), abs=1e-12)
    k = d[(d["level"] == "3.1") & (d["variable"] == "knee")].iloc[0]
    # sorted (2,2,2,2,2,3,3,4); linear quantiles at positions 1.75 and 5.25: q1 = 2, q3 = 3
    assert k["iqr"] == pytest.approx(1.0, abs=1e-12)


# ------------------------------------------------------------ within-subject tests
def test_friedman_by_hand_and_kendalls_w():
    # 4 blocks x 3 treatments, no ties; rank sums R = (5, 8, 11):
    # Q = 12/(n k (k+1)) * sum R^2 - 3 n (k+1) = 12/48 * 210 - 48 = 4.5
    x = np.array([[1, 2, 3], [1, 2, 3], [1, 3, 2], [2, 1, 3]], float)
    q, _ = sps.friedmanchisquare(*x.T)
    assert q == pytest.approx(4.5, abs=1e-12)
    assert cs.kendalls_w(q, n=4, k=3) == pytest.approx(4.5 / 8, abs=1e-12)


def test_kendalls_w_perfect_agreement():
    x = np.tile([1.0, 2.0, 3.0], (5, 1))  # every block ranks identically -> W = 1
    q, _ = sps.friedmanchisquare(*x.T)
    assert cs.kendalls_w(q, n=5, k=3) == pytest.approx(1.0, abs=1e-12)


def _friedman_p_by_enumeration(x):
    """P(Q >= Q_obs) over every within-block permutation, by brute force (small n only):
    scipy's Q of each distinct arrangement, weighted by how many of the k! permutations of
    each block give it (tied values make some permutations the same arrangement)."""
    import collections
    import itertools
    import math

    q_obs, _ = sps.friedmanchisquare(*x.T)
    blocks = [collections.Counter(itertools.permutations(r)).items() for r in x]
    hits = total = 0
    for combo in itertools.product(*blocks):
        y = np.array([perm for perm, _ in combo], float)
        weight = math.prod(count for _, count in combo)
        with np.errstate(all="ignore"):
            q = sps.friedmanchisquare(*y.T)[0]
        total += weight
        hits += weight * bool(q >= q_obs * (1 - 1e-9))
    assert total == math.factorial(x.shape[1]) ** x.shape[0]  # every permutation counted
    return hits / total


@pytest.mark.parametrize("x", [
    [[1, 2, 3], [1, 2, 3], [1, 3, 2], [2, 1, 3]],  # no ties
    [[1, 1, 3], [2, 1, 3], [1, 2, 2], [3, 1, 2], [2, 2, 4]],  # ties within blocks
    [[2, 1, 5], [3, 1, 5], [2, 1, 4], [2, 2, 2]],  # one block tied throughout
])
def test_friedman_exact_equals_full_enumeration(x):
    x = np.asarray(x, float)
    assert cs.friedman_exact_p(x) == pytest.approx(_friedman_p_by_enumeration(x), rel=1e-12)


def test_friedman_exact_floor_and_asymptotic_differs():
    # 10 blocks all ranking identically (no ties): only the 6 arrangements in which every
    # block has the same order reach the observed Q, so p = 6 / 6^10 = 6^-9
    x = np.tile([1.0, 2.0, 3.0], (10, 1))
    assert cs.friedman_exact_p(x) == pytest.approx(6.0 ** -9, rel=1e-9)
    assert sps.friedmanchisquare(*x.T)[1] == pytest.approx(np.exp(-10), rel=1e-9)  # chi2(2)


def test_friedman_on_responses(responses):
    f = cs.friedman_by_joint(responses).to_frame().set_index("joint")
    assert (f["n_subjects"] == 10).all()
    assert ((f["kendalls_w"] > 0) & (f["kendalls_w"] <= 1)).all()
    # knee: 75 % ranked lowest by every subject -> mean rank exactly 1
    assert "75%: 1.00" in f.loc["knee", "mean_ranks"]
    assert (f["pvalue"] < 0.001).all()
    assert (f["pvalue"] != f["pvalue_asymptotic"]).all()
    assert f["method"].str.contains("exact").all() and f["method"].str.contains("asymptotic").all()


def test_rank_biserial_tiny():
    # |d| ranks 1,2,3,4; T+ = 1+2+4 = 7, T- = 3 -> r = 4/10
    assert cs.rank_biserial(np.array([1, 2, -3, 4])) == pytest.approx(0.4, abs=1e-12)
    assert cs.rank_biserial(np.array([0, 1, 2])) == pytest.approx(1.0, abs=1e-12)
    assert np.isnan(cs.rank_biserial(np.zeros(3)))


def test_holm_known_values():
    # sorted 0.01*3 = 0.03, 0.03*2 = 0.06, max(0.06, 0.04*1) = 0.06
    np.testing.assert_allclose(cs.holm(np.array([0.01, 0.04, 0.03])), [0.03, 0.06, 0.06],
                               atol=1e-12)


@pytest.mark.parametrize("d", [[1, 2, 3, 4, 5, 6, -7], [2, 1, 1, 2, 1, 1, 0, 2, 2, -1],
                               [1, 1, 1, 0, 0, 1], [3, -1, 2, 2, 0, -2]])
def test_signed_rank_exact_p_matches_scipy(d):
    d = np.asarray(d, float)
    if np.unique(np.abs(d)).size == d.size and (d != 0).all():
        ref = sps.wilcoxon(d, method="exact").pvalue
    else:  # full enumeration: 2**n resamples (fewer would make scipy sample at random)
        ref = sps.wilcoxon(d, method=sps.PermutationMethod(n_resamples=2 ** d.size)).pvalue
    assert co.signed_rank_exact_p(d) == pytest.approx(ref, abs=1e-12)


@pytest.mark.parametrize("seed", range(6))
def test_signed_rank_exact_is_scipys_full_enumeration_to_the_bit(seed):
    # pairwise_wilcoxon writes these in place of scipy's enumeration of the 2^n sign flips
    # (integer differences with ties and zeros; the statistic is min(T+, T-))
    rng = np.random.default_rng(seed)
    d = rng.integers(-3, 4, size=int(rng.integers(4, 11))).astype(float)
    d[0] = 1.0  # at least one non-zero difference
    ref = sps.wilcoxon(d, zero_method="wilcox",
                       method=sps.PermutationMethod(n_resamples=2 ** d.size))
    assert co.signed_rank_exact(d) == (float(ref.statistic), float(ref.pvalue))


def test_signed_rank_all_positive_is_floor():
    # all 6 differences positive: p = 2 / 2**6 whatever the ties
    assert co.signed_rank_exact_p(np.array([1, 1, 2, 1, 2, 1])) == pytest.approx(2 / 64, abs=1e-15)


def test_exact_p_of_many_rows_equals_row_by_row():
    """The power simulation's shortcut (each distinct sorted row once) changes no p value:
    integer differences with zeros and ties, rows in any order."""
    d = np.random.default_rng(3).integers(-3, 4, size=(400, 9))
    d[:5] = 0  # all-zero rows: p = 1
    np.testing.assert_array_equal(co._exact_p_rows(d),
                                  [co.signed_rank_exact_p(row) for row in d])


def test_pairwise_wilcoxon(responses):
    p = cs.pairwise_wilcoxon(responses).to_frame()
    assert len(p) == 9 and p["method"].str.startswith("Wilcoxon").all()
    assert p["correction"].str.contains("Holm over 9").all()
    assert (p["pvalue_holm"] >= p["pvalue"] - 1e-15).all()
    knee = p[(p["joint"] == "knee") & (p["saddle_a_pct"] == 95) & (p["saddle_b_pct"] == 75)].iloc[0]
    # all 10 knee differences 95-75 are positive: exact p = 2/1024, r = 1
    assert knee["pvalue"] == pytest.approx(2 / 1024, abs=1e-12)
    assert knee["rank_biserial"] == pytest.approx(1.0, abs=1e-12)
    for row in p.itertuples():  # scipy result equals our exact-conditional enumeration
        w = cs._wide(responses, row.joint)
        d = (w[row.saddle_a_pct] - w[row.saddle_b_pct]).to_numpy()
        assert row.pvalue == pytest.approx(co.signed_rank_exact_p(d), abs=1e-12)


# --------------------------------------------------------------------- group test
def test_exact_label_permutation_enumerable():
    # values 1..4, labelled {3, 4}: stat 2; the 6 relabelings give |stat| 2,1,0,0,1,2 -> p = 2/6
    obs, p, n = co.exact_label_permutation(np.array([1, 2, 3, 4.0]),
                                          np.array([False, False, True, True]))
    assert (obs, n) == (2.0, 6)
    assert p == pytest.approx(1 / 3, abs=1e-12)


def test_group_permutation(responses):
    g = co.group_permutation_test(responses).to_frame()
    assert (g["n_relabelings"] == 45).all()
    assert np.allclose(g["min_attainable_p"], 1 / 45)
    assert ((g["pvalue"] >= 1 / 45 - 1e-12) & (g["pvalue"] <= 1)).all()
    assert g["statement"].str.contains("Nothing can be concluded").all()


# ------------------------------------------------------------------ ordinal model
def test_ordinal_fit(fit):
    f = fit.to_frame().set_index("term")
    assert fit.converged and fit.n_obs == 90 and fit.n_clusters == 10
    # the resamples drawn are recorded (the report states them); each term is estimable
    # in at most that many
    assert (f["n_bootstrap"] == 40).all() and "from 40 subject-bootstrap" in fit.method
    assert (fit.n_bootstrap_used <= 40).all() and (fit.n_bootstrap_used > 20).all()
    assert np.isfinite(fit.hessian_condition) and fit.hessian_condition > 1
    assert np.all(np.diff(fit.thresholds) > 0)  # cut-points must be ordered
    # direction of the saddle effects: 40 % worst, then 95 %, 75 % best (Friedman ranks)
    assert f.loc["saddle_40", "coef"] > f.loc["saddle_95", "coef"] > 0
    # no p-value from the model, by rule; the Firth odds ratios and intervals replace it
    assert f["pvalue"].isna().all() and "not reported" in fit.pvalue_note
    assert (f["odds_ratio_firth_low"] <= f["odds_ratio_firth"]).all()
    assert (f["odds_ratio_firth"] <= f["odds_ratio_firth_high"]).all()
    # Firth shrinks every ML coefficient towards 0 here (bias reduction)
    assert (np.abs(f["coef_firth"]) < np.abs(f["coef"])).all()


def test_separation_direction_finds_and_clears():
    x = np.array([[0.0], [0.0], [1.0], [1.0]])
    assert co.separation_direction(x, np.array([1, 1, 2, 2])) is not None  # x orders y
    assert co.separation_direction(x, np.array([1, 2, 1, 2])) is None  # overlap
    # quasi-complete: x = 1 only ever rated 3, x = 0 rated 1-3
    xq = np.array([[0.0], [0.0], [0.0], [1.0], [1.0]])
    b = co.separation_direction(xq, np.array([1, 2, 3, 3, 3]))
    assert b is not None and b[0] > 0


def test_firth_bootstrap_is_seeded(responses):
    one = co.bootstrap_firth(responses, n_boot=20, seed=3)
    two = co.bootstrap_firth(responses, n_boot=20, seed=3)
    for u, v in zip(one, two, strict=True):
        assert np.array_equal(u, v)


def test_po_check_reports_separation(responses, fit):
    po = co.check_proportional_odds(responses, fit)
    f = po.to_frame()
    assert set(f["cutpoint"]) == {"> 1", "> 2", "> 3", "> 4"}
    assert (~f["usable"]).all() == po.verdict.startswith("proportional odds cannot be checked")
    assert (f.loc[~f["usable"], "flags"] != "").all()  # every unusable fit says why
    assert "pvalue" not in f.columns  # coefficients only


def test_power(responses, fit):
    pw = co.power_knee_95_vs_75(responses, fit, n_grid=range(4, 13), n_sim=400)
    f = pw.to_frame()
    # floor: no exact two-sided signed-rank test can reject with < 6 non-zero pairs
    assert (f.loc[f["n_subjects"] < 6, "power"] == 0).all()
    # observed differences are all positive, so resampling them gives power 1 from n = 6
    boot = f[f["method"] == "resample observed differences"]
    assert (boot.loc[boot["n_subjects"] >= 6, "power"] == 1).all()
    assert 6 <= pw.n_required <= 12
    same = co.power_knee_95_vs_75(responses, fit, n_grid=range(4, 13), n_sim=400)
    assert same.n_required == pw.n_required  # default rng is np.random.default_rng(0)


# ------------------------------------------------------------ agreement with model
def _model_table():
    rows = []
    for sdef, knee, hip in (("hypotenuse", (10.0, 5.0, 1.0), (20.0, 8.0, 3.0)),
                            ("vertical", (4.0, 6.0, 9.0), (7.0, 7.0, 9.0))):
        for pct, k, h in zip((95, 75, 40), knee, hip, strict=True):
            rows += [("m1", sdef, pct, "knee", k, pct != 40),
                     ("m1", sdef, pct, "hip", h, pct != 40)]
    return pd.DataFrame(rows, columns=list(ma.MODEL_COLUMNS))


def test_ordering_agreement(responses):
    a = ma.ordering_agreement(responses, _model_table()).to_frame()
    assert len(a) == 2 * 2 * 4  # 2 definitions x 2 joints x (all + 3 pairs)
    not_ok = a[a["status"] == "cannot be computed"]
    assert (not_ok["comparison"] != "95% vs 75%").all()
    assert not_ok["reason"].str.contains("40% unreachable").all()
    assert not_ok["reason"].str.contains("72-100").all()
    pair = a[a["comparison"] == "95% vs 75%"].set_index(["saddle_definition", "joint"])
    # subjects: median 95 % > 75 % for knee (2 > 1) and hip (3 > 1)
    assert pair.loc[("hypotenuse", "knee"), "agrees"] is True
    assert pair.loc[("vertical", "knee"), "agrees"] is False  # model 4 < 6
    assert pair.loc[("vertical", "hip"), "agrees"] is False  # model tie 7 = 7
    assert pair.loc[("vertical", "hip"), "model_order"] == "95% = 75%"


def test_ordering_agreement_missing_height_and_relabel(responses):
    m = _model_table()
    m = m[m["saddle_pct"] != 40]
    a = ma.ordering_agreement(responses, m).to_frame()
    assert a.loc[a["comparison"] == "all heights", "reason"].str.contains("40% missing").all()
    r = ma.ordering_agreement(responses, m, relabel={95.0: 90.0}).to_frame()
    # the model table has no 90 %, so with section 4.10's labels nothing can be computed
    assert (r["status"] == "cannot be computed").all()
    with pytest.raises(ValueError, match="reachable"):
        ma.ordering_agreement(responses, m.drop(columns="reachable"))
