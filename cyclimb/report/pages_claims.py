"""The claims page: every claim of chapters 4-5, one row each, grouped by section.

Each row: the thesis's statement (quoted in ``data/claims.csv``), the value the thesis
asserts, each model's verdict and measured value under its default reading (other
readings where they change the verdict), and a link to the figure or page that decides
it. Groups stay under `cyclimb.report.blocks.MAX_ROWS` rows (the largest section has 15).
"""

from __future__ import annotations

import pandas as pd

from . import verdicts as vd
from .blocks import Context, heading, page, para, ref, slug, table


def _section_key(group: str):
    """4.1 < 4.2 < ... < 4.10 < Table 5.1 < 5.2 < 5.3."""
    if group.startswith("Table"):
        return (5, 1, 0)
    major, minor = (int(x) for x in group.split(".")) if "." in group else (9, 0)
    return (major, minor, 1)


def verdict_cell(row, model: str) -> str:
    text = row[f"{model}_verdict"]
    if row[f"{model}_value"]:
        text += f": {row[f'{model}_value']}"
    if row[f"{model}_other"]:
        text += f" (other readings: {row[f'{model}_other']})"
    return text


def claims_page(ctx: Context, registered: set[str], pages: set[str]) -> dict:
    got = vd.claim_table(ctx)
    if got is None:
        return page("claims", "Claims ledger",
                    [para("The claims ledger is not built, so no claim is stated here."),
                     ctx.missing_block("Claims ledger", "data/claims.csv")])
    claims, models = got
    n = len(claims)
    counts = vd.counts(claims, models)
    saddle = vd.default_saddle(ctx, models)
    blocks = [para(
        f"The thesis makes {n} claims in chapters 4 and 5 that the ledger lists; each was "
        "given a test, written down before anything was computed, and held to each model. ",
        *[s for m in models for s in (
            f"Under the {m} model (default reading {saddle[m]:g} % saddle height): "
            + vd.count_sentence(counts, m) + ". ")],
        "The verdict words are defined on the ", ref("sec-glossary", "first page"), ". "
        "Each row links to the figure or page that decides it; the full results, one row "
        "per claim, model and reading, are in the linked CSV.")]
    if not ctx.exists("results/claims/claims_results.csv"):
        blocks.append(ctx.missing_block("Claims results", "results/claims/claims_results.csv"))
    groups = sorted(claims["group"].unique(), key=_section_key)
    for g in groups:
        rows = claims[claims["group"] == g]
        blocks.append(heading(f"Section {g}" if not g.startswith("Table") else g,
                              f"sec-claims-{slug(g)}"))
        cells = []
        for _, r in rows.iterrows():
            link = vd.decided_by(r, registered, pages)
            cells.append({"Claim": r["id"], "Thesis says": r["claim"],
                          "Thesis value": r["thesis_value"],
                          **{m.capitalize(): verdict_cell(r, m) for m in models},
                          "Decided by": [ref(*link)] if link else "this page"})
        blocks.append(table(ctx, pd.DataFrame(cells), f"Claims of {g.lower()}",
                            label=f"tab-claims-{slug(g)}",
                            source="results/claims/claims_results.csv",
                            widths=[1.1, 3.2, 1.2, *[2.4] * len(models), 1.1]))
    return page("claims", "Claims ledger", blocks)
