"""The claims page: every claim of chapters 4-5, one row each, grouped by section.

Each row: the thesis's statement (quoted in ``data/claims.csv``), the value the thesis
asserts, each model's verdict and measured value under its default reading (other
readings where they change the verdict), and a link to the figure or page that decides
it. Groups stay under `cyclimb.report.blocks.MAX_ROWS` rows (the largest section has 15).
"""

from __future__ import annotations

import pandas as pd

from . import verdicts as vd
from .blocks import Context, details, heading, page, para, ref, slug, table


def _section_key(group: str):
    """4.1 < 4.2 < ... < 4.10 < Table 5.1 < 5.2 < 5.3."""
    if group.startswith("Table"):
        return (5, 1, 0)
    major, minor = (int(x) for x in group.split(".")) if "." in group else (9, 0)
    return (major, minor, 1)


def quoted(text: str) -> str:
    """The thesis's words in quotation marks (kept as printed, lower case included)."""
    return f"\u201c{str(text).strip()}\u201d"


def verdict_cell(row, model: str) -> list:
    """A verdict badge and the model's value in one phrase."""
    verdict = row[f"{model}_verdict"]
    cell: list = [vd.badge_span(verdict)]
    if row[f"{model}_short"]:
        cell.append(f" {row[f'{model}_short']}")
    if row[f"{model}_other"]:
        cell.append(f"; {row[f'{model}_other']}")
    return cell


def detail_block(row, models) -> dict | None:
    """Everything behind a row's verdicts: each measure, the height computed, the other
    readings that change the verdict."""
    items = [f"{m.capitalize()} model: {line}" for m in models
             for line in row[f"{m}_detail"]]
    if not items:
        return None
    return details(f"{row['id']}: the detail behind the verdicts", items)


def claims_page(ctx: Context, registered: set[str], pages: set[str]) -> dict:
    got = vd.claim_table(ctx)
    if got is None:
        return page("claims", "Claims ledger",
                    [para("The claims ledger is not built, so no claim is stated here."),
                     ctx.missing_block("Claims ledger", "data/claims.csv")])
    claims, models = got
    n = len(claims)
    counts = vd.counts(claims, models)
    saddle = vd.saddle_text(ctx, models)
    blocks = [para(
        f"The thesis makes {n} claims in chapters 4 and 5. Each was given a test, written "
        "down before anything was computed, and held to both models. ",
        *[f"Under the {m} model (saddle height {saddle[m]}, where the thesis states "
          "none): " + vd.count_sentence(counts, m) + ". " for m in models],
        "Each row gives the claim in the thesis's words, the value the thesis gives, and "
        "each model's verdict with its value; the detail behind a row (every measure, and "
        "the other readings that change its verdict) opens under the table, one line per "
        "claim. The verdict "
        "words are defined on the ", ref("sec-glossary", "first page"), ".")]
    if not ctx.exists("results/claims/verdicts.csv"):
        blocks.append(ctx.missing_block("Claim verdicts", "results/claims/verdicts.csv"))
    groups = sorted(claims["group"].unique(), key=_section_key)
    for g in groups:
        rows = claims[claims["group"] == g]
        blocks.append(heading(f"Section {g}" if not g.startswith("Table") else g,
                              f"sec-claims-{slug(g)}"))
        cells, more = [], []
        for _, r in rows.iterrows():
            link = vd.decided_by(r, registered, pages)
            cells.append({"Claim": [r["id"]] + ([", ", ref(*link)] if link else []),
                          "The thesis says": quoted(r["claim"]),
                          "Thesis value": r["thesis_value"] or "\u2014",
                          **{f"{m.capitalize()} model": verdict_cell(r, m) for m in models}})
            d = detail_block(r, models)
            if d:
                more.append(d)
        blocks.append(table(ctx, pd.DataFrame(cells), f"Claims of {g.lower()}",
                            label=f"tab-claims-{slug(g)}",
                            source="results/claims/verdicts.csv",
                            widths=[1, 3, 1.1, *[2] * len(models)]))
        blocks += more
    return page("claims", "Claims ledger", blocks)
