"""Validation, statistics, uncertainty and explorer pages: findings first, then the plots
the pipeline drew, then compact tables with their full CSVs linked.

Each page says what its test is and what it can and cannot show; each verdict line is
counted or quoted from a table (the statistics' own ``statement`` columns and
``limitations.txt``, the validation's ``status.csv``, the uncertainty's ``claims.csv``).
"""

from __future__ import annotations

import re

import pandas as pd

from cyclimb.figures.validation import load_label

from .blocks import Context, bullets, heading, image_figure, page, para, ref, table
from .pages_figures import figure_blocks

JOINTS = ("ankle", "knee", "hip")


def _models(ctx: Context) -> list[str]:
    return list(ctx.config.get("models") or ["printed", "consistent"])


# -- validation ----------------------------------------------------------------------------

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
                 "other load and reading, and where no power is stated the 569.7 W that "
                 f"earlier versions fixed); {n_flip} of them would give a decided verdict "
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
    models = _models(ctx)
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


# -- statistics ----------------------------------------------------------------------------

def statistics_page(ctx: Context, subject_blocks: list[dict]) -> dict:
    blocks = []
    limits = ctx.text("results/stats/limitations.txt")
    fried = ctx.csv("results/stats/friedman.csv")
    n = int(fried["n_subjects"].iloc[0]) if fried is not None else None
    desc = ctx.csv("results/stats/descriptives_by_saddle.csv")
    levels = sorted({float(x) for x in desc["level"]}, reverse=True) if desc is not None else []
    swept = [float(x) for x in (ctx.config.get("sweep") or {}).get("saddle_pct") or []]
    heights = ", ".join(f"{x:g}" for x in levels) or "three"
    low = (f"The {levels[-1]:g} % level lies below the {min(swept):g}-{max(swept):g} % the "
           "model sweeps, so the ratings cannot be set against the model there. "
           if levels and swept and levels[-1] < min(swept) else "")
    if fried is not None:
        found = []
        for r in fried.itertuples():
            ranks = dict(re.findall(r"([\d.]+)%: ([\d.]+)", str(r.mean_ranks)))
            lowest = min(ranks, key=lambda k: float(ranks[k])) if ranks else "?"
            highest = max(ranks, key=lambda k: float(ranks[k])) if ranks else "?"
            found.append(f"{r.joint} (Friedman exact p = {r.pvalue:.2g}, Kendall's W = "
                         f"{r.kendalls_w:.2f}): rated lowest at {lowest} %, highest at "
                         f"{highest} %")
        blocks.append(para("What was found. The ratings differ between saddle heights where p "
                           "is small: " + "; ".join(found) + ". What that can and cannot "
                           "support is said below."))
    blocks.append(para(
        "What the subject data are: " + (f"{n} subjects" if n else "the subjects")
        + " of Tables 3.1-3.6 rated their ankle, knee and hip after riding at saddle heights "
        f"of {heights} % of the lower-limb length. The rating scale is never defined in the "
        "thesis, so the ratings are treated as ordinal (ranks, not distances). " + low
        + (limits.strip() if limits else "")))
    if limits is None:
        blocks.append(ctx.missing_block("Limitations statement", "results/stats/limitations.txt"))
    blocks += subject_blocks
    blocks.append(heading("Effect of saddle height", "sec-friedman"))
    ratio = ""
    if fried is not None and "pvalue_asymptotic" in fried:
        q = fried["pvalue_asymptotic"] / fried["pvalue"]
        span = (f"{q.min():.0f}" if round(q.min()) == round(q.max()) else
                f"{q.min():.0f} to {q.max():.0f}")
        ratio = (f"; here it is {span} times the exact p, because ten subjects with many "
                 "ties are far from the large-sample limit")
    blocks.append(para(
        "Friedman test per joint (within subject, three heights): a small p says the ratings "
        "differ between heights; Kendall's W (0-1) says how consistently the subjects rank "
        "them. The p-value is exact: under no effect of height each subject's ratings could "
        "have come in any of their 3! orders, and the test counts, over all 6^10 arrangements "
        "of the ten subjects (computed by convolution, not by listing them), how often the "
        "statistic reaches the observed one. The chi-square approximation is shown beside it "
        "and labelled asymptotic" + ratio + "."))
    if fried is not None:
        f = fried[[c for c in ("joint", "chi2", "pvalue", "pvalue_asymptotic", "kendalls_w",
                               "mean_ranks") if c in fried]].copy()
        f = f.rename(columns={"chi2": "chi-square", "pvalue": "p (exact)",
                              "pvalue_asymptotic": "p (asymptotic)",
                              "kendalls_w": "Kendall's W", "mean_ranks": "mean rank per height"})
        blocks.append(table(ctx, f, "Friedman test", label="tab-friedman",
                            source="results/stats/friedman.csv",
                            widths=[*[1] * (len(f.columns) - 1), 3]))
    else:
        blocks.append(ctx.missing_block("Friedman test", "results/stats/friedman.csv"))
    pw = ctx.csv("results/stats/pairwise_wilcoxon.csv")
    if pw is not None:
        blocks.append(para("Pairwise Wilcoxon signed-rank tests, exact, Holm-corrected over "
                           "the nine comparisons:"))
        t = pw[["joint", "saddle_a_pct", "saddle_b_pct", "n_nonzero", "median_diff",
                "pvalue_holm"]].copy()
        t.columns = ["joint", "height a [%]", "height b [%]", "non-zero pairs",
                     "median difference", "p (Holm)"]
        blocks.append(table(ctx, t, "Pairwise comparisons", label="tab-wilcoxon",
                            source="results/stats/pairwise_wilcoxon.csv"))
    blocks.append(heading("Ordinal model", "sec-ordinal"))
    po = ctx.csv("results/stats/po_check.csv")
    fit = ctx.csv("results/stats/ordinal_fit.csv")
    diag = ""
    if fit is not None:
        r0 = fit.iloc[0]
        conv = str(r0["converged"]) == "True"
        sep = str(r0["separated"]) == "True"
        diag = (f"The maximum-likelihood fit {'converged' if conv else 'did not converge'}, "
                f"its Hessian has condition number {float(r0['hessian_condition']):.3g}, and "
                "the separation check (a linear program looking for a direction along "
                "which the likelihood keeps rising) "
                + ("found one, so the estimates do not exist. " if sep else
                   "found none. "))
    blocks.append(para(
        "A proportional-odds (cumulative logit) model of the ratings on saddle height, joint "
        "and group. " + diag
        + "It reports no p-value, by a rule written before it was computed: its Wald tests "
        "would rest either on errors clustered by subject, which need tens of clusters and "
        "are far too small with ten, or on errors that treat a subject's nine ratings as "
        "independent. What replaces it: odds ratios from the "
        "Firth-penalised model, which stay finite even when a height separates the ratings, "
        "with 95 % percentile intervals from resampling the ten subjects. Ten clusters make "
        "those intervals rough, and odds ratios in the thousands mean 'nearly always', not a "
        "measured size. The p-values on this page are the exact Friedman, Wilcoxon and "
        "permutation tests. "
        + (f"Proportional-odds check: {po['verdict'].iloc[0]}." if po is not None else "")))
    if fit is not None:
        t = fit[["term", "odds_ratio", "odds_ratio_firth", "odds_ratio_firth_low",
                 "odds_ratio_firth_high", "flags"]].copy()
        t.columns = ["term", "odds ratio (ML)", "odds ratio (Firth)", "low", "high", "flags"]
        blocks.append(table(ctx, t, "Proportional-odds fit", label="tab-ordinal",
                            source="results/stats/ordinal_fit.csv",
                            widths=[1.5, 1, 1, 1, 1, 3]))
    blocks.append(heading("Athletes, power and agreement", "sec-more-stats"))
    lines = []
    grp = ctx.csv("results/stats/group_permutation.csv")
    if grp is not None:
        lines.append("Athletic vs non-athletic: " + str(grp["statement"].iloc[0]))
    power = ctx.csv("results/stats/power_knee_95_vs_75.csv")
    if power is not None:
        lines.append("Power: " + str(power["statement"].iloc[0]))
    agree = ctx.csv("results/stats/ordering_agreement.csv")
    if agree is not None:
        ok = agree[agree["status"] != "cannot be computed"]
        lines.append(f"Agreement of the subjects' ordering with the model's: {len(ok)} of "
                     f"{len(agree)} comparisons can be computed ("
                     + (f"{int(ok['agrees'].astype(str).eq('True').sum())} agree" if len(ok)
                        else "the rest need 95 % or 40 %, outside what the model reaches")
                     + ").")
    check = ctx.csv("results/stats/summary_row_check.csv")
    if check is not None:
        kinds = check["sd_matches"].value_counts()
        lines.append(f"The printed 'mean ± SD' rows: {int(check['mean_matches'].sum())} of "
                     f"{len(check)} means recompute; the SDs match the "
                     + ", ".join(f"{k} SD in {v}" for k, v in kinds.items()) + ".")
    blocks.append(bullets(lines) if lines else para("No further statistics were built."))
    return page("statistics", "Subject statistics (Tables 3.1-3.6)", blocks)


# -- uncertainty ---------------------------------------------------------------------------

def uncertainty_page(ctx: Context) -> dict:
    blocks = []
    inputs = ctx.csv("data/uncertainty_inputs.csv")
    frames = [ctx.csv(p) for p in ctx.glob("results/uncertainty/*/claims.csv")]
    frames = [f for f in frames if f is not None]
    kinds = (inputs["range_kind"].value_counts().to_dict()
             if inputs is not None and "range_kind" in inputs else {})
    intro = (para(
        "How robust are the thesis's optima to what it does not state? Every unstated input "
        f"({len(inputs) if inputs is not None else 'each'} inputs: rider size, segment "
        "fractions, friction, hip offset, pedal force and the open readings) is varied over a "
        "range that is either cited from a source or chosen, with the reason, where no "
        "source gives one"
        + (f" ({kinds.get('cited', 0)} cited, {kinds.get('chosen', 0)} chosen; table below)"
           if kinds else "")
        + ", and the claims are re-tested on each sample. Only combinations of the open "
        "readings under which the Table 4.1 rider's linkage closes at 72 and 75 % saddle "
        "height are sampled (a rule declared before computing, data/uncertainty_README.md), "
        "and the saddle height of the cadence claims is drawn within the heights each "
        "combination reaches. The probability is over the samples where the claim is "
        "defined; 'undefined' counts samples whose linkage still cannot reach the height the "
        "claim needs. This shows whether a verdict could flip under plausible inputs; it "
        "cannot show which inputs the thesis used."))
    table_block = None
    if frames:
        c = pd.concat(frames, ignore_index=True)
        lines = []
        for model, g in c.groupby("model", sort=False):
            fails = int((g["ci_high"] <= 0.05).sum())
            holds = int((g["ci_low"] >= 0.95).sum())
            lines.append(f"{model.capitalize()} model: of {len(g)} claims, {fails} fail on at "
                         f"least 95 % of the samples where they are defined, {holds} hold that "
                         "often, and "
                         f"{len(g) - fails - holds} go either way (probabilities with exact 95 % "
                         "intervals in the table below).")
        blocks.append(para("What was found. ", " ".join(lines)))
        t = c[["model", "statement", "probability", "ci_low", "ci_high", "n_undefined",
               "n_samples"]].copy()
        t["statement"] = t["statement"].str.split(" (", regex=False).str[0]
        t.columns = ["model", "claim", "probability", "low", "high", "undefined", "samples"]
        table_block = table(ctx, t, "Probability that each claim holds",
                            label="tab-uq-claims",
                            source=ctx.glob("results/uncertainty/*/claims.csv")[0],
                            widths=[1.2, 4, 1, 0.8, 0.8, 1, 1])
    else:
        blocks.append(para("The uncertainty study is not built, so nothing is stated here."))
        blocks.append(ctx.missing_block("Uncertainty claims", "results/uncertainty/*/claims.csv"))
    rule_blocks = []
    excluded = ctx.csv("results/uncertainty/excluded.csv")
    if excluded is not None:
        lines = []
        for model, g in excluded.groupby("model", sort=False):
            out = g[g["kept"].astype(str) != "True"]
            why = "; ".join(f"{r.option} = {r.choice} ({r.reason})" for r in out.itertuples())
            share = float(g["share_excluded"].iloc[0])
            lines.append(f"{model.capitalize()} model: {share:.0%} of the "
                         f"option grid left out ({int(g['n_excluded'].iloc[0])} of "
                         f"{int(g['n_combinations'].iloc[0])} equally weighted combinations"
                         + (f": {why}" if why else "") + "); "
                         f"{float(g['share_undefined_samples'].iloc[0]):.1%} of the samples "
                         "still undefined at the cadence claims' height")
        rule_blocks.append(para("What the sampling rule left out. " + ". ".join(lines) + "."))
    sob = [ctx.csv(p) for p in ctx.glob("results/uncertainty/*/sobol.csv")]
    sob = [f for f in sob if f is not None and "constant" in f]
    if sob:
        sb = pd.concat(sob, ignore_index=True)
        lines = []
        for (model, out), g in sb.groupby(["model", "output"], sort=False):
            if not out.endswith("_at_claim_Nm_ref") and "_crosses_near_claim" not in out:
                continue
            joint = out.split("_")[0]
            if str(g["constant"].iloc[0]) == "True":
                lines.append(f"{model}, {joint} claim indicator: constant over every run "
                             f"(holds in a share {float(g['mean'].iloc[0]):.3g} of them), so "
                             "no input moves it" if "crosses" in out else
                             f"{model}, signed {joint} gap: constant")
                continue
            top = g.sort_values("ST", ascending=False).iloc[0]
            rng = (f", {float(g['min'].iloc[0]):.3g} to {float(g['max'].iloc[0]):.3g} N m over "
                   "the runs" if "min" in g else "")
            what = ("claim indicator" if "crosses" in out else
                    f"signed {joint} minus ankle gap at the claimed speed (mean "
                    f"{float(g['mean'].iloc[0]):.3g} N m{rng})")
            lines.append(f"{model}, {what}: most sensitive to {top.input} (total index "
                         f"{float(top.ST):.2f})")
        if lines:
            rule_blocks.append(para(
                "What the crossing claims hinge on. The cadence claims turn on a sign (does "
                "the knee or hip average fall below the ankle's below the claimed speed), so "
                "the Sobol analysis takes the signed gaps and the claim indicators as well as "
                "the averages: " + "; ".join(lines) + "."))
    blocks += rule_blocks
    blocks.append(intro)
    reg = ctx.csv("data/figures.csv", dtype=str)
    uq_figures = {} if reg is None else dict(
        zip(reg["figure"], reg["caption"], strict=True))
    uq_figures = {f: c for f, c in uq_figures.items() if f.startswith("fig7_")}
    for fid, caption in uq_figures.items():
        blocks.append(image_figure(f"fig-{fid.replace('_', '-')}",
                                   f"Figure {fid[3]}.{int(fid[5:])} (compendium)", caption,
                                   ctx.image(f"figures/uncertainty/{fid}.png"),
                                   model="both models", missing=f"figures/uncertainty/{fid}.png"))
    if table_block:
        blocks.append(heading("Claims under uncertainty", "sec-uq-claims"))
        blocks.append(table_block)
    if inputs is not None and "range_kind" in inputs:
        blocks.append(heading("Inputs and where their ranges come from", "sec-uq-inputs"))
        t = inputs[["name", "parameters", "unit", "range_kind", "source"]].copy()
        t["parameters"] = t["parameters"].astype(str).str.replace("|", ", ", regex=False)
        t.columns = ["input", "range or choices", "unit", "range", "source or reason"]
        blocks.append(table(ctx, t, "Uncertain inputs", label="tab-uq-inputs",
                            source="data/uncertainty_inputs.csv", widths=[1.5, 1.5, 0.6, 0.8, 5]))
    return page("uncertainty", "Uncertainty and sensitivity", blocks)


# -- explorer and notebooks ----------------------------------------------------------------

#: The standalone explorer page the pipeline writes (workflow/rules/explore.smk).
EXPLORER_HTML = "results/explore/explorer.html"


def explorer_page(ctx: Context, notebooks: list[str]) -> dict:
    sweep = ctx.config.get("sweep", {})
    rpm = ", ".join(f"{v:g}" for v in sweep.get("profile_rpm", []))
    accel = ", ".join(f"{v:g}" for v in sweep.get("profile_accel_m_s2", []))
    saddle = ", ".join(f"{v:g}" for v in sweep.get("saddle_pct", []))
    grid = (f" The sliders step through the conditions of the sweep: crank speeds {rpm} rpm, "
            f"accelerations {accel} m/s^2 and saddle heights {saddle} %, the grid of the "
            "chapter 4 figures, so the page and the figures show the same numbers."
            if rpm and accel and saddle else "")
    blocks = [para(
        "Move a slider and the page redraws in the browser, with no Python and no network: "
        "the ankle, knee and hip moments over one crank revolution under both models (thick "
        "lines: the total, consistent model solid and printed model dashed; thin lines: the "
        "parts of the chosen model's moment), the average moments against crank speed with "
        "the crank speeds at which the thesis says the knee and the hip cross the ankle (50 "
        "and 64 rpm, Fig 4.36), and the linkage at the chosen crank angle. Every value is "
        "read from the pipeline's sweep tables, the moments from results/sweeps/consistent/"
        "profiles.csv and results/sweeps/printed/profiles.csv, the averages from the "
        "averages.csv beside them, the joint positions from results/explore/consistent/"
        "poses.csv and results/explore/printed/poses.csv." + grid + " A saddle height a "
        "model cannot reach is drawn at the nearest one it reaches, and the page says so "
        "in red above the plots; a height it cannot reach at all shows a message instead "
        "of curves.")]
    if ctx.exists(EXPLORER_HTML):
        ctx.read.add(EXPLORER_HTML)
        blocks.append({"kind": "embed", "file": EXPLORER_HTML, "title": "Explore the model",
                       "height": 1300, "link_text": "Open the explorer on a page of its own",
                       "pdf_text": "The explorer is interactive and lives in the HTML report "
                                   "(the page Explore the model)."})
    else:
        blocks.append(ctx.missing_block("Explore the model", EXPLORER_HTML))
    link = [{"doc": "notebooks/explore", "text": "the explorer notebook"}] \
        if "results/notebooks/explore.ipynb" in notebooks else ["the explorer notebook"]
    blocks += [heading("Every option, in Jupyter", "sec-explorer-notebook"), para(
        "The page above holds the grid the pipeline computed. To move any crank speed, "
        "acceleration, saddle height, rider size or open reading, run make lab in a clone "
        "and open notebooks/explore.py; the report shows ", *link,
        " as the pipeline ran it, without the sliders. Below: one revolution of the linkage "
        "under each model at 64 rpm, 2 m/s^2 and 75 % saddle height (Table 5.1's recreation "
        "setting); where the loop cannot close at a crank angle, that frame says so.")]
    for m in _models(ctx):
        blocks.append(image_figure(
            f"fig-animation-{m}", f"Animation, {m} model",
            f"One revolution, {m} model: the stick figure (crank, foot, shank, thigh) and the "
            "ankle, knee and hip moments traced as the crank turns.",
            ctx.image(f"figures/animation/linkage_{m}.gif"), model=f"{m} model",
            missing=f"figures/animation/linkage_{m}.gif"))
    return page("explorer", "Explore the model", blocks)
