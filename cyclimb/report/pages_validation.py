"""The validation page: published values beside the model, the constant-power check and the
measured loads, findings first.

Each verdict line is counted or quoted from a table (``published_summary.csv``,
``published_sensitivity.csv``, the validation's ``status.csv``); the page says what the
comparison can and cannot show.
"""

from __future__ import annotations

import pandas as pd

from cyclimb.figures.validation import load_label

from .blocks import Context, bullets, heading, image_figure, page, para, ref, table
from .pages_figures import figure_blocks

PUBLISHED_LIMITS = (
    "What the comparison can show: whether the five-bar model, driven by the thesis load or "
    "by measured pedal forces scaled to a study's power and cadence, puts the cadence of "
    "least joint moment, the split of joint work and the direction of the knee moment where "
    "the studies found them. What it cannot show: the cadence studies minimised muscle "
    "stress or muscle activation (EMG), the model minimises average joint moments; it is one "
    "planar leg (a power stated for both legs is halved) with a rigid foot and a fixed hip; "
    "the thesis geometry puts the hip 0.212 m in front of the crank axis, and with the "
    "horizontal foot reading (eq. 3.17) the rider faces backwards to the crank's turning, so "
    "measured forces recorded in forward pedalling are applied to a mirrored posture; the "
    "measured loads are averages of other riders on other bicycles, applied to the Table "
    "4.1 rider.")
VERDICT_WORDS = (
    ("reproduces", "under the declared primary reading and load, at the study's stated power, "
                   "the model value satisfies the rule written with the published value"),
    ("does not reproduce", "it does not, or the model's optimum lies beyond the edge of the "
                           "grid searched, away from the accepted range"),
    ("undetermined", "the model's optimum is at the grid's edge and the accepted range "
                     "reaches past it, or the model gives no value"),
    ("undetermined: the source states no power", "no power decides it; the table gives the "
                                                 "powers per leg at which the rule would "
                                                 "pass and fail"),
    ("analogue", "the source measured what the model does not compute (muscle activity, "
                 "muscle stress): counted apart, never in the validation count"))

PRIMARY_COLUMNS = {"quantity": "value", "comparison_kind": "comparison", "published":
                   "published", "power": "power", "model_value": "model", "verdict": "verdict",
                   "passes_at_W": "would pass at", "fails_at_W": "would fail at"}


def _count_words(counts: dict) -> str:
    return ", ".join(f"{n} {w}" for w, n in counts.items())


def _counts(summ: pd.DataFrame, kind: str) -> dict:
    sel = summ[summ["comparison_kind"] == kind]["verdict"].astype(str)
    word = sel.where(sel.isin(["reproduces", "does not reproduce"]), "undetermined")
    return {w: int((word == w).sum()) for w in ("reproduces", "does not reproduce",
                                                 "undetermined")}


def published_counts(ctx: Context, model: str = "consistent") -> str | None:
    """The validation headline: primary comparisons of the same quantity only; analogues
    counted apart (``published_summary.csv``)."""
    summ = ctx.csv(f"results/validation/{model}/published_summary.csv")
    if summ is None or "comparison_kind" not in summ:
        return None
    same, analogue = _counts(summ, "same quantity"), _counts(summ, "analogue")
    n_same, n_an = sum(same.values()), sum(analogue.values())
    kinds = summ["comparison_kind"] == "same quantity"
    nopower = int(summ["verdict"][kinds].astype(str).str.contains("states no power").sum())
    return (f"Of {n_same} published values that state a quantity the {model} model computes, "
            f"judged once each by the comparison declared before computing, {same['reproduces']}"
            f" reproduce, {same['does not reproduce']} do not and {same['undetermined']} "
            f"cannot be decided ({nopower} because their source states no power). Counted "
            f"apart, the {n_an} analogues (muscle activity or muscle stress against joint "
            f"moments): {_count_words(analogue)}.")


def sensitivity_table(sens: pd.DataFrame, summ: pd.DataFrame | None = None) -> pd.DataFrame:
    """Per verdict unit: how many other loads, readings and powers were run and how many
    would flip its verdict to each word (the unit named by its quantity from ``summ``)."""
    names = ({} if summ is None else
             dict(zip(summ["verdict_unit"], summ["quantity"], strict=True)))
    rows = []
    for unit, g in sens.groupby("verdict_unit", sort=False):
        flips = g[g["flips"].astype(str) == "True"]
        rows.append({"value": names.get(unit, unit),
                     "primary verdict": g["primary_verdict"].iloc[0],
                     "other comparisons": len(g),
                     "would reproduce": int((flips["verdict"] == "reproduces").sum()),
                     "would not reproduce": int((flips["verdict"] == "does not reproduce")
                                                .sum())})
    return pd.DataFrame(rows)


def published_blocks(ctx: Context, figures: pd.DataFrame, model: str = "consistent"):
    """Lead and closing note of the validation page: published values beside the model.

    Lead: the primary-only counts (``published_summary.csv``), fig8_01, the one-row-per-
    verdict table, the sensitivity counts (``published_sensitivity.csv``), what the
    comparison can and cannot show, the verdict words. Closing: each published value with
    its primary verdict and how many other comparisons would flip it.
    """
    base = f"results/validation/{model}"
    summ = ctx.csv(f"{base}/published_summary.csv")
    counts = published_counts(ctx, model)
    lead = [heading("Published values beside the model", "sec-published-values")]
    if summ is None or counts is None:
        return [*lead, para("The published values beside the model are not built yet; "
                            "they lead this page once the pipeline makes them."),
                ctx.missing_block("Published values beside the model",
                                  f"{base}/published_summary.csv")], []
    reading = "; ".join(dict.fromkeys(summ["reading"].astype(str)))
    load = "; ".join(dict.fromkeys(summ["load"].astype(str)))  # one load: the protocol's
    shown = summ[[c for c in PRIMARY_COLUMNS if c in summ]].rename(columns=PRIMARY_COLUMNS)
    lead += [
        para(counts + f" Primary reading: {reading}; load: {load}, scaled to the study's "
             "stated power per leg. Values, quotes and rules: ",
             ref("tab-published-values", "data/published_values.csv"), "; the protocol: "
             "data/validation_protocol.csv."),
        *figure_blocks(ctx, figures[(figures["figure"] == "fig8_01")
                                    & (figures["model"] == model)], None, []),
        table(ctx, shown, "Published values and the model's, one verdict each (primary "
              "comparison; >= / <=: optimum at the grid's edge; (c): found where the other "
              "variable's optimum is at its edge; n.c.: not computed)",
              label="tab-published-summary", source=f"{base}/published_summary.csv"),
    ]
    sens = ctx.csv(f"{base}/published_sensitivity.csv")
    if sens is not None and len(sens):
        n_flip = int((sens["flips"].astype(str) == "True").sum())
        lead += [
            para(f"Sensitivity, never the headline: {len(sens)} other comparisons (every "
                 "other load and reading, and where no power is stated 569.7 W, Table "
                 f"4.1's 500 N at 64 rpm); {n_flip} of them would give a decided verdict "
                 "other than the primary one."),
            table(ctx, sensitivity_table(sens, summ), "Other loads, readings and powers: how many "
                  "would flip each verdict", label="tab-published-sensitivity",
                  source=f"{base}/published_sensitivity.csv")]
    lead += [para(PUBLISHED_LIMITS), bullets([f"{w}: {d}" for w, d in VERDICT_WORDS])]
    closing = [heading("Closing note: each published value and the model's",
                       "sec-published-note")]
    flips = ({} if sens is None or not len(sens) else
             sensitivity_table(sens).set_index("value"))  # keyed by verdict unit
    items = []
    for rec in summ.to_dict(orient="records"):
        text = (f"{rec['quantity']} ({rec['comparison_kind']}): published {rec['published']}; "
                f"power {rec['power']}; ")
        if isinstance(rec.get("model_value"), str) and rec["model_value"]:
            text += f"model {rec['model_value']}; "
        text += f"{rec['verdict']}"
        if isinstance(rec.get("passes_at_W"), str) and rec["passes_at_W"]:
            text += (f" (would pass at {rec['passes_at_W']}, fail at {rec['fails_at_W']})"
                     .replace("at none", "at none of the powers tried"))
        if len(flips) and rec["verdict_unit"] in flips.index:
            f = flips.loc[rec["verdict_unit"]]
            text += (f"; of {f['other comparisons']} other comparisons, "
                     f"{f['would reproduce']} would reproduce and {f['would not reproduce']} "
                     "would not")
        items.append(text + ".")
    closing.append(bullets(items))
    return lead, closing


def constant_power_line(ctx: Context, model: str) -> str | None:
    cp = ctx.csv(f"results/validation/{model}/constant_power_minima.csv")
    if cp is None:
        return None
    sel = cp[(cp["variant"] == "default") & cp["reachable"].astype(bool)
             & (cp["joint"] != "ankle") & (cp["power_factor"] == 1.0)]
    if sel.empty:
        return (f"{model.capitalize()} model: no reachable saddle height in the "
                "constant-power check.")
    pub = float(sel["published_rpm"].iloc[0])
    parts = []
    for joint, g in sel.groupby("joint", sort=False):
        lo, hi = g["min_cadence_rpm"].min(), g["min_cadence_rpm"].max()
        edge = (g["min_location"] != "interior").all()
        span = f"{lo:g} rpm" if lo == hi else f"{lo:g}-{hi:g} rpm"
        grid = f"{g['rpm_low'].min():g}-{g['rpm_high'].max():g} rpm"
        parts.append(f"{joint} average least at {span}"
                     + (f" (the edge of the {grid} grid: no minimum inside it)" if edge
                        else ""))
    return (f"{model.capitalize()} model, reference power, saddle {g['saddle_pct'].min():g}-"
            f"{g['saddle_pct'].max():g} %: " + "; ".join(parts)
            + f" (published optimum near {pub:g} rpm).")


def validation_page(ctx: Context, figures: pd.DataFrame) -> dict:
    models = ctx.models()
    blocks = []
    lines = [x for x in (constant_power_line(ctx, m) for m in models) if x]
    status = ctx.csv("results/validation/consistent/status.csv")
    found = ["What was found. "]
    counts = published_counts(ctx)
    if counts is not None:
        found.append(f"Published values: {counts} ")
    found.append("Constant power: " + (" ".join(lines) if lines else "not built."))
    if status is not None:
        st = status.set_index("check")["status"]
        ref_row = status[status["check"] == "reference_comparison"]
        if len(ref_row):
            found.append(f" Published curves of Figs 4.66-4.71: {ref_row['reason'].iloc[0]}.")
        measured = [c for c in st.index if c.startswith("measured")]
        ran = [c for c in measured if st[c] == "ok"]
        found.append(f" Measured loads: {len(ran)} of {len(measured)} measured-load runs "
                     "completed (consistent model; below).")
    blocks.append(para(*found))
    lead, closing = published_blocks(ctx, figures)
    blocks += lead
    blocks.append(heading("What the other tests are", "sec-validation-tests"))
    blocks.append(para(
        "The curves the thesis compares with in Figs 4.66-4.71 (Hull & Jorge 1985, Redfield & "
        "Hull 1986) exist only as printed figures; no digitised copy is held here, so those "
        "figures show the model alone and that comparison cannot be made. At constant power, "
        "the published cadence that minimises the knee and hip averages (Redfield & Hull "
        "1986) is compared with the model's. Measured pedal loads (Park & Caldwell; Kautz et "
        "al. 1991) drive the consistent model in place of the thesis's constant 500 N. These "
        "show whether the model behaves like measured pedalling; they cannot validate the "
        "thesis's own numbers, which rest on its unstated inputs."))
    blocks.append(heading("Constant power", "sec-constant-power"))
    blocks.append(bullets(lines) if lines else ctx.missing_block(
        "Constant-power check", "results/validation/*/constant_power_minima.csv"))
    for m in models:
        blocks.append(image_figure(
            f"fig-constant-power-{m}", f"Constant power, {m} model",
            "Average knee and hip moments against cadence at constant crank power (the "
            "thesis's 500 N x 0.17 m at 64 rpm, and half and twice that). Dotted: the published "
            "optimum. A curve still falling at the right edge has no minimum in the grid.",
            ctx.image(f"results/validation/{m}/constant_power.png"), model=f"{m} model",
            missing=f"results/validation/{m}/constant_power.png"))
    blocks.append(heading("Measured pedal loads", "sec-measured"))
    if status is not None:
        measured = status[status["check"].str.startswith("measured")]
        names = [load_label(c.removeprefix("measured_")) for c in measured["check"]]
        blocks.append(bullets([f"{n[:1].upper()}{n[1:]}: {r.status}; {r.reason}"
                               for n, r in zip(names, measured.itertuples(), strict=True)]
                              or ["No measured-load check ran."]))
    blocks.append(image_figure(
        "fig-measured-loads", "Measured loads, consistent model",
        "Ankle, knee and hip moments over one revolution under each pedal load at the "
        "highest reachable saddle height, each at its own cadence.",
        ctx.image("results/validation/consistent/measured_loads.png"),
        model="consistent model", missing="results/validation/consistent/measured_loads.png"))
    peaks_path = "results/validation/consistent/measured_peaks.csv"
    peaks = ctx.csv(peaks_path)
    if peaks is not None:
        sel = peaks[peaks["pedal_offset_deg"] == 0][["load", "saddle_pct", "joint", "max_Nm",
                                                     "min_Nm", "mean_abs_Nm"]]
        sel["load"] = sel["load"].map(load_label)
        sel.columns = ["load", "saddle [%]", "joint", "max [N m]", "min [N m]", "mean |M| [N m]"]
        blocks.append(para("Peak and average moments under each load (no pedal offset):"))
        blocks.append(table(ctx, sel, "Measured-load peaks", label="tab-measured-peaks",
                            source=peaks_path))
    blocks += closing
    pv = ctx.csv("data/published_values.csv")
    if pv is not None:
        blocks.append(heading("The published values, their sources and rules",
                              "sec-published-sources"))
        blocks.append(para("Each published value as quoted from its source, with the rule "
                           "it was held to (written before any model value was computed):"))
        cols = [c for c in ("id", "source", "quote", "quantity", "value", "unit", "rule")
                if c in pv]
        short = pv[cols].copy()
        if "source" in short:  # author and year; the full reference is in the CSV
            short["source"] = short["source"].astype(str).str.split(").", regex=False).str[0] + ")"
        blocks.append(table(ctx, short, "Published values, their sources and rules",
                            label="tab-published-values", source="data/published_values.csv",
                            widths=[1.4, 1.4, 3, 1.6, 0.7, 0.6, 1.6][:len(cols)]))
    return page("validation", "Validation against published and measured data", blocks)
