"""The statistics, uncertainty and first-page evidence blocks, read from small tables."""

import shutil
from pathlib import Path

import pandas as pd

from cyclimb.report.blocks import Context
from cyclimb.report.pages_front import headline_evidence
from cyclimb.report.pages_statistics import statistics_page
from cyclimb.report.pages_uncertainty import uncertainty_page

REPO = Path(__file__).resolve().parents[2]


def _text(obj) -> str:
    """Every string of a page or block list, joined (what a reader would see, roughly)."""
    out = []

    def walk(o):
        if isinstance(o, str):
            out.append(o)
        elif isinstance(o, dict):
            for v in o.values():
                walk(v)
        elif isinstance(o, (list, tuple)):
            for v in o:
                walk(v)
    walk(obj)
    return " ".join(out)


def _write(path: Path, df: pd.DataFrame) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    df.to_csv(path, index=False)


def test_statistics_page_states_exact_p_and_what_replaced_the_model_p(tmp_path):
    _write(tmp_path / "results/stats/friedman.csv", pd.DataFrame({
        "joint": ["knee"], "n_subjects": [10], "chi2": [19.2], "pvalue": [4e-7],
        "pvalue_asymptotic": [7e-5], "kendalls_w": [0.96],
        "mean_ranks": ["95%: 2.10; 75%: 1.00; 40%: 2.90"]}))
    _write(tmp_path / "results/stats/descriptives_by_saddle.csv", pd.DataFrame({
        "level": [95.0, 75.0, 40.0]}))
    _write(tmp_path / "results/stats/ordinal_fit.csv", pd.DataFrame({
        "term": ["saddle_95"], "odds_ratio": [161.4], "odds_ratio_firth": [109.7],
        "odds_ratio_firth_low": [68.0], "odds_ratio_firth_high": [2009.0], "pvalue": [None],
        "converged": [True], "hessian_condition": [433.6], "separated": [False],
        "n_bootstrap": [999], "flags": [""]}))
    (tmp_path / "results/stats/limitations.txt").write_text("Ten subjects rated.\n")
    ctx = Context(tmp_path, config={"sweep": {"saddle_pct": [72, 100]}})
    text = _text(statistics_page(ctx, []))
    assert "40 % level lies below the 72-100 %" in text  # the sentence survives the loop
    assert "75Ten" not in text and "rated lowest at 75 %, highest at 40 %" in text
    assert "Friedman exact p = 4e-07" in text
    assert "175 times the exact p" in text  # 7e-5 / 4e-7, computed from the table
    assert "no p-value" in text and "Firth" in text and "converged" in text
    assert "found none" in text  # the separation check's result is stated
    assert "from 999 resamples of the ten subjects" in text  # the number used


def test_headline_evidence_gives_interval_and_the_section_4_4_contradiction(tmp_path):
    for model, k, n, hi in (("consistent", 0, 9750, 0.000378), ("printed", 0, 10000, 0.000369)):
        _write(tmp_path / f"results/uncertainty/{model}/claims.csv", pd.DataFrame({
            "claim": ["knee_crosses_ankle_near_claim", "hip_crosses_ankle_near_claim"],
            "n_holds": [k, k], "n_defined": [n, n], "probability": [0.0, 0.0],
            "ci_low": [0.0, 0.0], "ci_high": [hi, hi]}))
    _write(tmp_path / "results/report/headline_conditions.csv", pd.DataFrame({
        "model": ["consistent", "consistent"], "saddle_pct": [99.4, 99.4],
        "accel_m_s2": [0, 0], "joint": ["knee", "hip"], "claimed_rpm": [50, 64]}))
    claims = pd.DataFrame({"id": ["C4.4-01"], "claim": ["hip highest, then knee"],
                           "consistent_verdict": ["reproduces"],
                           "printed_verdict": ["reproduces"]})
    text = _text(headline_evidence(Context(tmp_path, config={}), claims,
                                   ["consistent", "printed"]))
    assert "knee crossing at 50 rpm in 0 of 9750 samples" in text
    assert "95 % interval 0-0.000378" in text and "Clopper-Pearson" in text
    assert "C4.4-01: consistent model reproduces, printed model reproduces" in text
    assert "rules out the crossings" in text


def test_uncertainty_page_reports_excluded_share_and_range_kinds(tmp_path):
    (tmp_path / "data").mkdir()
    shutil.copyfile(REPO / "data/uncertainty_inputs.csv", tmp_path / "data/uncertainty_inputs.csv")
    _write(tmp_path / "results/uncertainty/excluded.csv", pd.DataFrame({
        "model": ["consistent", "consistent"], "option": ["foot_reference"] * 2,
        "choice": ["horizontal", "vertical"], "kept": [False, True],
        "highest_closing_pct": [72.06, 99.46],
        "reason": ["does not close at 72 and 75 %", "closes at 72 and 75 %"],
        "n_combinations": [48, 48], "n_excluded": [24, 24], "share_excluded": [0.5, 0.5],
        "share_undefined_samples": [0.025, 0.025]}))
    _write(tmp_path / "results/uncertainty/consistent/sobol.csv", pd.DataFrame({
        "model": ["consistent"] * 2, "output": ["knee_crosses_near_claim_ref"] * 2,
        "input": ["F_R", "H"], "S1": [0.0, 0.0], "ST": [0.0, 0.0], "constant": [True, True],
        "mean": [0.0, 0.0]}))
    text = _text(uncertainty_page(Context(tmp_path, config={})))
    assert "50% of the option grid left out (24 of 48" in text
    assert "foot_reference = horizontal" in text and "2.5% of the samples" in text
    assert "constant over every run" in text
    inputs = pd.read_csv(REPO / "data/uncertainty_inputs.csv")
    assert f"{(inputs.range_kind == 'chosen').sum()} chosen" in text
    assert "source or reason" in text
