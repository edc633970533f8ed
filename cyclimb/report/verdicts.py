"""Claim verdicts as the report states them: one verdict per claim and model, in words.

Which verdict is of record is evidence (`cyclimb.evidence.claim_verdicts`), written by the
claims step: per claim and model the row of ``results/claims/claims_results.csv`` marked
``default_reading`` (the pipeline's rule, ``results/sweeps/default_rule.csv``) in
``results/claims/verdicts.csv``, and apart the other readings whose verdict differs in
``results/claims/differing_readings.csv``. The saddle height the thesis leaves unstated
for its crank-speed figures is tried at 100 % and at 72, 75, 80 %; claims that need no
saddle height have one reading ("as stated"). This module states them: each verdict
with its value in words, the height it was computed at
(``results/report/headline_conditions.csv``), and the readings that give another verdict;
the verdict glossary and the counts.
"""

from __future__ import annotations

import re

import pandas as pd

from cyclimb.evidence.claim_verdicts import DIFFERING_COLUMNS, VERDICT_COLUMNS
from cyclimb.evidence.claims import APART, VERDICTS
from cyclimb.figures.report_figures import saddle_words

from . import words
from .blocks import Context, badge
from .refs import named_figures

#: Verdict words, defined once (the glossary of the first page).
GLOSSARY = {
    "reproduces": "every clause of the claim's criterion (written before anything was "
                  "computed) holds at every condition the claim names.",
    "partly": "some conditions pass and some fail; or every value that could be computed "
              "passes but some could not be; or only the weaker 'partly' clause holds.",
    "does not": "no condition passes: the model contradicts the claim.",
    "at the grid edge": "the claim is about where a curve is lowest or highest, and the "
                        "extremum lies at the edge of the heights computed while the "
                        "linkage closes beyond it: the extremum is not found, so the claim "
                        "is not judged there.",
    "not diagnostic": "the claim's check cannot come out false for any model input: it "
                      "reads no model output (the subjects' ratings, the anthropometric "
                      "table) or tests a property the equations guarantee. The ledger "
                      "gives the reason; such claims are counted apart.",
    "cannot be tested here": "nothing could be computed: the model cannot reach the "
                             "condition (e.g. a saddle height its linkage cannot close at), "
                             "the claim needs data this compendium does not hold, or it is "
                             "not a model quantity (advice, injury, fatigue).",
    "default reading": "the saddle height each model is stated at where the thesis gives "
                       "none; other readings are listed where they change the verdict.",
}
#: Where a claim is decided when it names no figure: its section's figure family.
SECTION_PAGE = {"4.1": "figures-profiles", "4.2": "figures-profiles", "4.3": "figures-profiles",
                "4.4": "figures-acceleration", "4.5": "figures-cadence",
                "4.6": "figures-saddle", "4.7": "figures-saddle", "4.8": "figures-saddle",
                "4.9": "figures-friction", "4.10": "statistics"}
#: Badge colour (sphinx-design) of each verdict.
BADGE = {"reproduces": "success", "partly": "warning", "does not": "danger",
         "cannot be tested here": "secondary", "not tested": "light"}


def section_of(text: str) -> str:
    """``"4.5, Fig 4.36"`` -> ``"4.5"``; ``"Table 5.1, row 3"`` -> ``"Table 5.1"``."""
    m = re.match(r"\s*(Table \d+\.\d+|\d+\.\d+)", str(text))
    return m.group(1) if m else str(text).split(",")[0].strip()


def default_saddle(ctx: Context, models) -> dict[str, float]:
    """Model -> saddle height [%] of its default reading."""
    cond = ctx.csv("results/report/headline_conditions.csv")
    preferred = float((ctx.config.get("figures") or {}).get("saddle_pct", 100.0))
    out = {m: preferred for m in models}
    if cond is not None:
        for row in cond.drop_duplicates("model").itertuples():
            out[str(row.model)] = float(row.saddle_pct)
    return out


def badge_span(verdict: str) -> dict:
    """A verdict as a badge span (`cyclimb.report.blocks.badge`)."""
    return badge(verdict, BADGE.get(verdict, "secondary"))


def computed_saddle(ctx: Context, models) -> dict[str, float]:
    """Model -> saddle height [%] its default reading was computed at: the headline
    conditions' ``saddle_computed_pct`` where the thesis height cannot close the linkage
    (the nearest reachable height), else the thesis height of `default_saddle`."""
    out = default_saddle(ctx, models)
    cond = ctx.csv("results/report/headline_conditions.csv")
    if cond is not None and "saddle_computed_pct" in cond:
        for row in cond.drop_duplicates("model").itertuples():
            if pd.notna(row.saddle_computed_pct):
                out[str(row.model)] = float(row.saddle_computed_pct)
    return out


def saddle_text(ctx: Context, models) -> dict[str, str]:
    """Model -> the height of its default reading in words, as computed: ``"75 %"`` or
    ``"99.4 %, the nearest the linkage reaches to 100 %"``."""
    thesis, computed = default_saddle(ctx, models), computed_saddle(ctx, models)
    return {m: saddle_words(thesis[m], computed[m]).removeprefix("saddle ") for m in models}


#: Text columns of the verdict tables (read as text, empty where none).
_TEXT = ("claim_id", "model", "verdict", "value", "substitution", "options")


def _read(ctx: Context, rel: str) -> pd.DataFrame | None:
    df = ctx.csv(rel, dtype=dict.fromkeys(_TEXT, str))
    if df is not None:
        text = [c for c in _TEXT if c in df]
        df[text] = df[text].fillna("")
    return df


def verdict_tables(ctx: Context) -> tuple[pd.DataFrame, pd.DataFrame] | None:
    """The claims' verdicts of record and the readings that differ from them, as the
    claims step wrote them (``results/claims/verdicts.csv``, ``differing_readings.csv``:
    `cyclimb.evidence.claim_verdicts`); None when the pipeline has not written them."""
    verdicts = _read(ctx, "results/claims/verdicts.csv")
    differing = _read(ctx, "results/claims/differing_readings.csv")
    if verdicts is None or differing is None:
        return None
    return verdicts, differing


def claim_table(ctx: Context) -> tuple[pd.DataFrame, list[str]] | None:
    """One row per claim of ``data/claims.csv``, with each model's verdict and value.

    Columns: ``id, section, group, claim, thesis_value, figures`` and per model
    ``<model>_verdict``, ``<model>_value`` (the check's measured value, whole),
    ``<model>_short`` (it in one phrase, `cyclimb.report.words.short_value`),
    ``<model>_detail`` (a list of lines: the height computed where it is not the
    thesis's, each measure, and the other readings that change the verdict, in words)
    and ``<model>_other`` (how many other readings change the verdict, in words; empty
    when none does). The verdict is the
    default reading's (`verdict_tables`). Claims missing from the results are ``not
    tested``. Returns None without the ledger; else the table and the models.

    Computed once per context (the summary, the figure pages and the claims page read it);
    each call returns a copy of the table.
    """
    if "claim_table" not in ctx.derived:
        ctx.derived["claim_table"] = _claim_table(ctx)
    got = ctx.derived["claim_table"]
    return None if got is None else (got[0].copy(), list(got[1]))


def _claim_table(ctx: Context) -> tuple[pd.DataFrame, list[str]] | None:
    text = ctx.csv("data/claims.csv", dtype=str)
    if text is None or "id" not in text:
        return None
    text = text.fillna("")
    got = verdict_tables(ctx)
    verdicts, differing = got if got is not None else (
        pd.DataFrame(columns=list(VERDICT_COLUMNS)), pd.DataFrame(columns=list(DIFFERING_COLUMNS)))
    models = list(dict.fromkeys(verdicts["model"])) or list(ctx.config.get("models") or [])
    out = text[["id", "section", "claim", "thesis_value"]].copy()
    out["group"] = out["section"].map(section_of)
    out["figures"] = out["section"].map(lambda s: sorted(named_figures(s)))
    by = {(r.claim_id, r.model): r for r in verdicts.itertuples()}
    other = {k: g for k, g in differing.groupby(["claim_id", "model"], sort=False)}
    for m in models:
        cols: dict[str, list] = {k: [] for k in ("verdict", "value", "short", "detail",
                                                 "other")}
        for cid in out["id"]:
            row = by.get((cid, m))
            if row is None:
                for k, empty in (("verdict", "not tested"), ("value", ""), ("short", ""),
                                 ("detail", []), ("other", "")):
                    cols[k].append(empty)
                continue
            detail = words.detail_lines(row.value)
            if row.substitution:  # first: the values below name the thesis's height
                detail.insert(0, _substitution_words(row))
            diff = other.get((cid, m))
            n_other = 0 if diff is None else len(diff)
            if n_other:
                for verdict, g in diff.groupby("verdict", sort=False):
                    detail.append(f"{verdict.capitalize()} under " + "; ".join(
                        _reading_at(o, h["figure_saddle_pct"])
                        for o, h in g.groupby(_reading_options(g), sort=False)) + ".")
            cols["verdict"].append(row.verdict)
            cols["value"].append(row.value)
            cols["short"].append(words.short_value(row.value))
            cols["detail"].append(detail)
            cols["other"].append("" if not n_other else
                                 f"{n_other} of {row.n_other_readings} other readings differ")
        for k, vals in cols.items():
            out[f"{m}_{k}"] = vals
    return out.reset_index(drop=True), models


def _reading_options(rows: pd.DataFrame) -> pd.Series:
    """Each reading's options label, ``"; as stated"`` added where it was tried at the
    claim's stated conditions (no saddle height of the crank-speed figures)."""
    stated = rows["figure_saddle_pct"].isna()
    return rows["options"].astype(str).where(~stated, rows["options"].astype(str)
                                             + "; as stated")


def _reading_at(options: str, pcts) -> str:
    """Options of a reading in words with the saddle heights it was tried at:
    ``"the default reading at 72 and 75 %"``."""
    known = sorted({float(p) for p in pcts if pd.notna(p)})
    at = (" at " + ", ".join(f"{p:g}" for p in known[:-1]) + (" and " if len(known) > 1
                                                                else "")
          + f"{known[-1]:g} %") if known else ""
    what = words.reading_words(options)
    return ("the default reading" if what == "default reading" else what) + at


def _substitution_words(row) -> str:
    """``"Computed at 99.4 %, the nearest the linkage reaches to 100 % (erratum
    E-REACH)."``; a substitution without heights as the results write it."""
    if pd.isna(row.saddle_thesis_pct):
        return row.substitution[:1].upper() + row.substitution[1:] + "."
    return (f"Computed at {saddle_words(row.saddle_thesis_pct, row.saddle_computed_pct)[7:]}"
            " (erratum E-REACH).")


def counts(claims: pd.DataFrame, models) -> pd.DataFrame:
    """Claims per verdict (rows, in `VERDICTS` order) and model (columns); the last
    column, ``counted``, says which verdicts are counted apart (`APART`)."""
    rows = []
    for v in (*VERDICTS, "not tested"):
        n = {m: int((claims[f"{m}_verdict"] == v).sum()) for m in models}
        if v != "not tested" or any(n.values()):
            rows.append({"verdict": v, **n,
                         "counted": "apart" if v in (*APART, "not tested") else "as a test"})
    return pd.DataFrame(rows, columns=["verdict", *models, "counted"])


def count_sentence(counts: pd.DataFrame, model: str) -> str:
    """``"16 reproduces; ...; 3 at the grid edge; counted apart: 4 not diagnostic, 12
    cannot be tested here"`` for one model's column of :func:`counts`."""
    def part(sel):
        return [f"{r[model]} {r['verdict']}" for _, r in counts[sel].iterrows()]
    apart = counts["counted"] == "apart"
    tested, other = part(~apart), part(apart)
    return "; ".join(tested) + ("; counted apart: " + ", ".join(other) if other else "")


def figure_label(fid: str) -> str:
    return "fig-" + fid.replace("_", "-")


def thesis_to_id(number: str) -> str:
    """``'4.36a'`` -> ``'fig4_36a'``; ``'4.6'`` -> ``'fig4_06'``."""
    m = re.fullmatch(r"(\d)\.(\d+)([a-z]?)", number)
    return f"fig{m.group(1)}_{int(m.group(2)):02d}{m.group(3)}"


def decided_by(row, registered: set[str], pages: set[str]) -> tuple[str, str] | None:
    """(label, text) of what decides a claim: its first registered figure, else its
    section's page (one of ``pages``); None when neither exists in this report."""
    for number in row["figures"]:
        for fid in (thesis_to_id(number), thesis_to_id(number) + "a"):
            if fid in registered:
                return figure_label(fid), f"Fig {number}"
    page = SECTION_PAGE.get(row["group"])
    if page and (page in pages or page == "statistics"):
        return page, f"section {row['group']}"
    return None
