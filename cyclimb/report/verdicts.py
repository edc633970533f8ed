"""Claim verdicts as the report states them: one verdict per claim and model.

``results/claims/claims_results.csv`` has one row per claim x model x reading (the
saddle height the thesis leaves unstated for its crank-speed figures is tried at 100 %
and at 72, 75, 80 %). The report states each model under its **default reading**: the row
the results mark ``default_reading`` (the pipeline's rule, ``results/sweeps/default_rule.csv``),
or, in results without that column, the saddle height of the headline figure
(``results/report/headline_conditions.csv``: the figure default where the model reaches
it, else the highest swept height it reaches); and it says where another reading gives
another verdict.
Claims that need no saddle height have one reading ("as stated").
"""

from __future__ import annotations

import re

import pandas as pd

from .blocks import Context
from .refs import named_figures

VERDICTS = ("reproduces", "partly", "does not", "at the grid edge", "not diagnostic",
            "cannot be tested here")
#: Verdicts counted apart: the claim is no test of the model here.
APART = ("not diagnostic", "cannot be tested here")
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
VALUE_CHARS = 110  # a value longer than this is cut on the page (the CSV holds all)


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


def _reading_name(reading: str) -> str:
    """A reading label in words: ``'defaults; saddle_pct=100'`` -> ``'saddle 100 %'``."""
    parts = [p.strip() for p in str(reading).split(";") if p.strip() != "defaults"]
    return ", ".join(p.replace("saddle_pct=", "saddle ").replace("_", " ") for p in parts) \
        or "defaults"


def _pct(reading: str) -> float | None:
    m = re.search(r"saddle_pct=([\d.]+)", str(reading))
    return float(m.group(1)) if m else None


def claim_table(ctx: Context) -> tuple[pd.DataFrame, list[str]] | None:
    """One row per claim of ``data/claims.csv``, with each model's verdict and value.

    Columns: ``id, section, group, claim, thesis_value, figures`` and per model
    ``<model>_verdict, <model>_value, <model>_other`` (verdicts at the other readings
    where they differ, e.g. ``"72-80 %: partly"``). Claims missing from the results
    are ``not tested``. Returns None without the ledger; else the table and the models.
    """
    text = ctx.csv("data/claims.csv", dtype=str)
    if text is None or "id" not in text:
        return None
    text = text.fillna("")
    res = ctx.csv("results/claims/claims_results.csv", dtype=str)
    res = res.fillna("") if res is not None else pd.DataFrame(
        columns=["claim_id", "model", "reading", "value", "verdict"])
    models = list(dict.fromkeys(res["model"])) or list(ctx.config.get("models") or [])
    saddle = default_saddle(ctx, models)
    out = text[["id", "section", "claim", "thesis_value"]].copy()
    out["group"] = out["section"].map(section_of)
    out["figures"] = out["section"].map(lambda s: sorted(named_figures(s)))
    by = {k: g for k, g in res.groupby(["claim_id", "model"], sort=False)}
    for m in models:
        verdicts, values, others = [], [], []
        for cid in out["id"]:
            g = by.get((cid, m))
            if g is None or g.empty:
                verdicts.append("not tested")
                values.append("")
                others.append("")
                continue
            pcts = g["reading"].map(_pct)
            if "default_reading" in g:  # the results mark each model's default reading
                pick = g[g["default_reading"].str.lower() == "true"]
            else:
                pick = g[pcts == saddle[m]]
            row = (pick if not pick.empty else g).iloc[0]
            verdicts.append(row["verdict"])
            v = str(row["value"])
            values.append(v if len(v) <= VALUE_CHARS else v[:VALUE_CHARS].rstrip() + " …")
            rest = g[g.index != row.name]
            diff = {}
            for r, p in zip(rest.itertuples(), pcts[rest.index], strict=True):
                if r.verdict != row["verdict"]:
                    diff.setdefault(r.verdict, []).append(
                        f"{p:g} %" if p is not None else _reading_name(r.reading))
            others.append("; ".join(f"{', '.join(dict.fromkeys(ps))}: {v}"
                                    for v, ps in diff.items()))
        out[f"{m}_verdict"], out[f"{m}_value"], out[f"{m}_other"] = verdicts, values, others
    return out.reset_index(drop=True), models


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
