"""The statistics page: the subjects' ratings of Tables 3.1-3.6, findings first.

Each line is quoted or counted from the statistics' own tables (their ``statement``
columns and ``results/stats/limitations.txt``).
"""

from __future__ import annotations

import re

from .blocks import Context, bullets, heading, page, para, table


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
    diag, resamples = "", ""
    if fit is not None:
        r0 = fit.iloc[0]
        if "n_bootstrap" in fit:
            resamples = f"{int(r0['n_bootstrap'])} "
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
        f"with 95 % percentile intervals from {resamples}resamples of the ten subjects (drawn "
        "with replacement). Ten clusters make "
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
