"""The thesis-figure pages: one page per figure family, one block per thesis figure.

Each figure block carries the thesis's caption and the sentences of its text that name
the figure (``data/thesis_quotes.csv``), the verdicts of the claims tied to it, a note on
what the reader sees (computed from the sweep tables: how far apart the curves are, and
whether both models drew the same image), and the figure: the overlay of both models
(``figures/both/<id>.png``) where the pipeline drew one, else each model's panel on
identical axes. Each page opens with what was found for its claims.
"""

from __future__ import annotations

import re

import numpy as np
import pandas as pd

from cyclimb.figures.report_figures import saddle_words
from cyclimb.io.files import sha256

from . import verdicts as vd
from .blocks import Context, bullets, para

FAMILY_TITLES = {
    "profiles": "Joint moments over the crank cycle (Figs 4.1-4.5, 4.11-4.15, 4.21-4.25, "
                "4.37-4.39)",
    "cadence": "Average moments against crank speed (Fig 4.36)",
    "acceleration": "Average moments against acceleration (Figs 4.6-4.10, 4.16-4.20, "
                    "4.26-4.35, 4.40)",
    "saddle": "Saddle height (Figs 4.41-4.64)",
    "friction": "Friction (Fig 4.65)",
    "validation": "Validation figures (Figs 4.66-4.71)",
}


def status_words(status: str) -> str:
    """A figure status of ``figures/index.csv`` in words."""
    s = str(status or "")
    if s == "ok":
        return "drawn"
    if s == "reference_pending":
        return ("the published curve is not available (no digitised copy), so only the "
                "model's is drawn")
    m = re.fullmatch(r"substituted: (?:(\w+): )?(.*?)\s*\((E-[\w-]+)\)", s)
    if m:  # "substituted: consistent: 99.4 % for 100 % (E-REACH)"
        pairs = re.findall(r"([\d.]+) % for ([\d.]+) %", m.group(2))
        said = "; ".join(saddle_words(float(t), float(c)).replace("saddle ", "drawn at ", 1)
                         for c, t in pairs) or m.group(2)
        return (f"{m.group(1)} model " if m.group(1) else "") + said + \
            f" (erratum {m.group(3)})"
    head, _, rest = s.partition(":")
    return head.replace("_", " ") + (f":{rest}" if rest else "")


def figure_table(ctx: Context) -> pd.DataFrame:
    """One row per figure and model: ``figures/index.csv`` joined with the registry.

    Without the index every registered figure is listed as not built. The column
    ``found`` holds the image path where it exists.
    """
    reg = ctx.csv("data/figures.csv", dtype=str)
    if reg is None:
        ctx.missing_block("Figure registry", "data/figures.csv")
        return pd.DataFrame(columns=["figure", "model", "file", "status", "family", "found"])
    reg = reg.fillna("")
    index = ctx.csv("figures/index.csv", dtype=str)
    if index is None:
        ctx.missing_block("Figure index (figures are drawn by the figure notebooks)",
                          "figures/index.csv")
        models = ctx.config.get("models") or ["printed", "consistent"]
        index = pd.DataFrame([{"figure": f, "model": m, "file": f"figures/{m}/{f}.png",
                               "status": "not built"} for m in models for f in reg["figure"]])
    index = index.fillna("").drop(columns=["caption", "notebook", "parameters"],
                                  errors="ignore")
    df = index.merge(reg, on="figure", how="left", validate="many_to_one").fillna("")
    df["found"] = [next((c for c in (r.file, f"figures/{r.family}/{r.figure}.png")
                         if ctx.image(c)), None) for r in df.itertuples()]
    return df


def _quote(quotes: pd.DataFrame | None, fid: str) -> dict | None:
    if quotes is None or fid not in set(quotes["figure"]):
        return None
    q = quotes.set_index("figure").loc[fid]
    return {"section": q["section"], "title": q["section_title"], "line": q["sentence_line"],
            "text": q["sentence"]}


def _claims_of(claims: pd.DataFrame | None, number: str, models) -> list[list]:
    if claims is None or not number:
        return []
    out = []
    base = number.rstrip("ab")
    for _, r in claims.iterrows():
        if number in r["figures"] or base in r["figures"]:
            out.append([f"{r['id']} \u201c{r['claim']}\u201d: "
                        + "; ".join(f"{m} {r[f'{m}_verdict']}" for m in models)])
    return out


def _found(value) -> str | None:
    return value if isinstance(value, str) and value else None


def _identical(ctx: Context, files) -> bool:
    files = [f for f in files if _found(f)]
    return len(files) > 1 and len({sha256(ctx.root / f) for f in files}) == 1


def spread_note(ctx: Context, rows: pd.DataFrame) -> str:
    """How far apart the plotted averages are, for the average-moment figures."""
    spec = rows.iloc[0]
    if spec.kind not in ("average_vs_saddle", "average_vs_accel") or not spec.joint:
        return ""
    joints = ("ankle", "knee", "hip") if spec.joint == "all" else (spec.joint,)
    rpm = float(str(spec.cadence_rpm).split(";")[0] or 64)
    parts = []
    for model in rows["model"]:
        avg = ctx.csv(f"results/sweeps/{model}/averages.csv")
        if avg is None:
            continue
        sel = avg[np.isclose(avg["cadence_rpm"], rpm) & np.isclose(avg["friction_coeff"], 0)
                  & avg["reachable"].astype(bool)]
        if spec.kind == "average_vs_accel":
            saddle = float((ctx.config.get("figures") or {}).get("saddle_pct", 100))
            sel = sel[np.isclose(sel["saddle_pct"], saddle)]
        for j in joints:
            v = sel[f"{j}_mean_abs_Nm"].to_numpy(float)
            if v.size > 1 and np.isfinite(v).all():
                parts.append(f"{model}, {j}: {v.min():.2f}-{v.max():.2f} N m, a spread of "
                             f"{100 * (v.max() - v.min()) / v.mean():.2g} % of the mean")
    if not parts:
        return ""
    return ("What you see: the y axis is fitted to the data, so small differences look "
            "large. The plotted averages span " + "; ".join(parts) + ".")


def compendium_title(fid: str) -> str:
    """``"fig8_01"`` -> ``"Figure 8.1 (compendium)"``: a figure the thesis does not have."""
    m = re.fullmatch(r"fig(\d+)_(\d+)([a-z]?)", fid)
    return f"Figure {m.group(1)}.{int(m.group(2))}{m.group(3)} (compendium)" if m else \
        f"Compendium figure {fid.replace('_', ' ')}"


def figure_blocks(ctx: Context, df: pd.DataFrame, claims, models) -> list[dict]:
    """One figure block per figure id: the overlay if drawn, else every model's panel."""
    quotes = ctx.csv("data/thesis_quotes.csv", dtype=str)
    quotes = quotes.fillna("") if quotes is not None else None
    blocks = []
    for fid, rows in df.groupby("figure", sort=True):
        first = rows.iloc[0]
        panels = []
        overlay = ctx.image(f"figures/both/{fid}.png")
        if overlay:
            status = rows[rows["model"] == "both"]["status"]
            panels.append({"model": "both models", "file": overlay,
                           "status": status_words(status.iloc[0]) if len(status) else
                           "both models on one set of axes"})
        else:
            for row in rows[rows["model"] != "both"].sort_values("model").itertuples():
                found = _found(row.found)
                panels.append({"model": f"{row.model} model", "file": found,
                               "status": status_words(row.status) if found else
                               f"not built: {row.file} does not exist"})
        notes = []
        if not overlay and _identical(ctx, [p["file"] for p in panels]):
            notes.append("Both models drew the same image: nothing in this figure depends "
                         "on how the two models differ.")
        notes.append(spread_note(ctx, rows))
        number = first.thesis_number
        blocks.append({
            "kind": "figure", "label": vd.figure_label(fid),
            "title": f"Figure {number}" if number else compendium_title(fid),
            "caption": first.caption, "quote": _quote(quotes, fid),
            "claims": _claims_of(claims, number, models),
            "note": " ".join(n for n in notes if n), "panels": panels})
    return blocks


def profile_note(ctx: Context, family: str) -> list:
    """How much the crank-cycle curves change between crank speeds (profiles family)."""
    if family != "profiles":
        return []
    items = []
    saddle = float((ctx.config.get("figures") or {}).get("saddle_pct", 100))
    for model in ctx.config.get("models") or []:
        prof = ctx.csv(f"results/sweeps/{model}/profiles.csv")
        if prof is None:
            continue
        sel = prof[np.isclose(prof["accel_m_s2"], 0) & prof["reachable"].astype(bool)]
        if not np.isclose(sel["saddle_pct"], saddle).any() and len(sel):
            saddle_m = sel["saddle_pct"].max()
        else:
            saddle_m = saddle
        sel = sel[np.isclose(sel["saddle_pct"], saddle_m)]
        if sel.empty:
            continue
        computed = (float(sel["saddle_computed_pct"].iloc[0])
                    if "saddle_computed_pct" in sel else saddle_m)
        for j in ("ankle", "knee", "hip"):
            wide = sel.pivot_table(index="crank_angle_deg", columns="cadence_rpm",
                                   values=f"{j}_Nm")
            spread = float((wide.max(axis=1) - wide.min(axis=1)).max())
            peak = float(wide.abs().max().max())
            items.append(f"{model.capitalize()} model, {j} "
                         f"({saddle_words(saddle_m, computed)}): the curves at "
                         f"{wide.columns.min():g}-{wide.columns.max():g} rpm differ by at most "
                         f"{spread:.3g} N m, {100 * spread / peak:.2g} % of the peak.")
    if not items:
        return []
    return [para("What you see across the speed figures: how far apart the curves at "
                 "different crank speeds are, read from the sweep tables."), bullets(items)]


def family_pages(ctx: Context, df: pd.DataFrame, claims, models) -> list[dict]:
    pages = []
    for family, title in FAMILY_TITLES.items():
        # thesis figures only: a compendium figure of a family (fig8_01) has its own page
        rows = df[(df["family"] == family) & (df["thesis_number"] != "")]
        if rows.empty:
            continue
        figs = figure_blocks(ctx, rows, claims, models)
        tied = {c[0].split(" ")[0]: c for b in figs for c in b["claims"]}
        lead = [f"{len(figs)} thesis figures, each with the thesis's caption and text, the "
                "claims tied to it and each model's redrawing on identical axes."]
        if claims is not None and tied:
            sub = claims[claims["id"].isin(tied)]
            lead.append(f" Of the {len(sub)} claims about these figures, "
                        + "; ".join(f"the {m} model reproduces "
                                    f"{int((sub[f'{m}_verdict'] == 'reproduces').sum())} "
                                    f"and contradicts "
                                    f"{int((sub[f'{m}_verdict'] == 'does not').sum())}"
                                    for m in models) + ".")
        pages.append({"label": f"figures-{family}", "title": title,
                      "blocks": [para(*lead), *profile_note(ctx, family), *figs]})
    return pages
