"""The uncertainty page: how robust the thesis's optima are to what it leaves unstated.

The claim probabilities are counted from ``results/uncertainty/*/claims.csv``, the
sampling rule from ``excluded.csv``, the sensitivities from ``sobol.csv``; the inputs
and where their ranges come from from ``data/uncertainty_inputs.csv``.
"""

from __future__ import annotations

import pandas as pd

from .blocks import Context, heading, image_figure, page, para, table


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
