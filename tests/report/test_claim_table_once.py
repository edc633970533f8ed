"""The report's claim table is computed once per build (the summary, the figure pages and
the claims page read it), from the verdict tables the claims step wrote, and a page that
changes its copy changes no other page's."""

import shutil

from cyclimb import io
from cyclimb.report import verdicts
from cyclimb.report.blocks import Context


def test_claim_table_is_computed_once_per_context(tmp_path, monkeypatch):
    (tmp_path / "data").mkdir()
    shutil.copy2(io.REPO_DIR / "data/claims.csv", tmp_path / "data/claims.csv")
    ctx = Context(tmp_path, config={"models": ["printed", "consistent"]})
    calls = []
    real = verdicts._claim_table
    monkeypatch.setattr(verdicts, "_claim_table", lambda c: calls.append(c) or real(c))
    first, models = verdicts.claim_table(ctx)
    assert models == ["printed", "consistent"] and len(first) > 10
    assert set(first["printed_verdict"]) == {"not tested"}  # no results yet
    first.loc[0, "claim"] = "changed by one page"
    again, _ = verdicts.claim_table(ctx)
    assert again.loc[0, "claim"] != "changed by one page"
    assert len(calls) == 1
    verdicts.claim_table(Context(tmp_path, config={"models": ["printed"]}))
    assert len(calls) == 2  # another build, another table


def test_the_report_reads_the_verdict_tables_the_claims_step_wrote(tmp_path):
    """The verdict of record and the differing readings come from the tables the claims
    step wrote (cyclimb.evidence.claim_verdicts), value for value; the report does not
    select them from claims_results.csv itself."""
    import pandas as pd

    from cyclimb.evidence.claim_verdicts import verdict_tables
    from tests.evidence.test_claim_verdicts import _results

    want = verdict_tables(_results())
    for df, name in zip(want, ("verdicts", "differing_readings"), strict=True):
        io.write_csv(df, tmp_path / f"results/claims/{name}.csv")
    ctx = Context(tmp_path, config={"models": ["m"]})
    got = verdicts.verdict_tables(ctx)
    for g, w in zip(got, want, strict=True):
        pd.testing.assert_frame_equal(g, w, check_dtype=False)
    assert got[0]["substitution"].tolist()[1:] == ["", ""]  # empty, not NaN
    assert ctx.read == {"results/claims/verdicts.csv", "results/claims/differing_readings.csv"}
