"""The report's claim table is computed once per build (the summary, the figure pages and
the claims page read it), and a page that changes its copy changes no other page's."""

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
