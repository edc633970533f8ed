# ---
# jupyter:
#   jupytext:
#     cell_metadata_filter: tags,-all
#     formats: py:percent
#     notebook_metadata_filter: kernelspec,jupytext,-jupytext.text_representation.jupytext_version,-jupytext.text_representation.format_version
#     text_representation:
#       extension: .py
#       format_name: percent
#   kernelspec:
#     display_name: Python (cyclimb)
#     language: python
#     name: cyclimb
# ---

# %% [markdown]
# # Subject responses at three saddle heights (thesis section 3.2, Tables 3.1-3.6; section 4.10)
#
# **What it computes.** Ten subjects rode at three saddle heights, 95, 75 and 40 % of the
# leg's length (foot + shank + thigh; section 4.10 says 90 %, see the errata `SUBJ-*` in
# `data/errata.csv`: mistakes in the printed thesis, each with an id), and rated how their
# ankle, knee and hip felt. This notebook checks the transcription of Tables 3.1-3.6,
# computes the statistics the thesis reports, and compares the ratings with the model's
# average *joint moments* (the turning effect, in N m, the muscles must produce about each
# joint). The rating scale is never defined, so everything below treats it as ordinal:
# ranks, not distances.
#
# **What to change.** Nothing needs changing to run it; `model_averages_csv` empty skips the
# comparison with the model. Run from JupyterLab, everything it writes goes to `scratch/` at
# the top of the project (git ignores it, the pipeline never reads it); only the pipeline
# (`snakemake`), which passes its own output paths, writes `results/stats/` and
# `figures/subjects/`.

# %% tags=["parameters"]
responses_csv: str = "../data/subject_responses.csv"  # tidy transcription of Tables 3.1-3.6
responses_sha256: str = "../data/subject_responses.sha256"  # its sha256, checked on loading
summary_rows_csv: str = "../data/table_summary_rows.csv"  # the printed "mean ± SD" rows
out_dir: str = "../scratch/stats"  # CSV tables are written here
fig_dir: str = "../scratch/figures/subjects"  # fig3_01.png (and .pdf)
formats: str = "png"  # figure files to write: png, or png,pdf for vector copies too
model_averages_csv: str = ""  # model mean abs moment per saddle height; empty skips agreement
bootstrap_resamples: int = 999  # subject-bootstrap resamples of the Firth odds ratios' intervals

# %%
from cyclimb.app.notebook_params import check_parameters

check_parameters("subjects", globals())  # a bad value stops here, named in one line

from pathlib import Path

import matplotlib.pyplot as plt
import pandas as pd

from cyclimb.evidence import model_agreement, stats, stats_ordinal
from cyclimb.figures import save_figure
from cyclimb.figures.style import FULL_WIDTH_IN
from cyclimb.figures.subjects import plot_subject_responses

plt.style.use("cyclimb.figures.paper")
out, figs = Path(out_dir), Path(fig_dir)
out.mkdir(parents=True, exist_ok=True)
figs.mkdir(parents=True, exist_ok=True)

# %% [markdown]
# ## Load (with sha256 check) and recompute the printed "mean ± SD" rows

# %%
responses = stats.load_responses(responses_csv, sha256_path=responses_sha256)
printed = pd.read_csv(summary_rows_csv, dtype=str)
summary = stats.check_summary_rows(responses, printed)
summary.to_frame().to_csv(out / "summary_row_check.csv", index=False)
print("SD used by the thesis:", summary.sd_kind_used())
summary.to_frame().query("sd_matches == 'neither' or not mean_matches")

# %% [markdown]
# ## Descriptives

# %%
stats.describe(responses, by="table").to_frame().to_csv(out / "descriptives_by_table.csv",
                                                          index=False)
stats.describe(responses, by="saddle_pct").to_frame().to_csv(out / "descriptives_by_saddle.csv",
                                                               index=False)

# %% [markdown]
# ## Within-subject effect of saddle height: Friedman, pairwise Wilcoxon (Holm)
# The Friedman p-value is exact (all 6^10 within-subject orderings, by convolution); the
# chi-square approximation is shown beside it, labelled asymptotic.

# %%
friedman = stats.friedman_by_joint(responses).to_frame()
friedman.to_csv(out / "friedman.csv", index=False)
pairwise = stats.pairwise_wilcoxon(responses).to_frame()
pairwise.to_csv(out / "pairwise_wilcoxon.csv", index=False)
friedman[["joint", "chi2", "pvalue", "pvalue_asymptotic", "kendalls_w", "mean_ranks"]]

# %% [markdown]
# ## Ordinal model (proportional odds) and its check
# Convergence, the Hessian's condition number and a separation check are written to the
# table. No p-value is reported from this model (ten subject clusters; rules in
# `data/subject_responses.README.md`): Firth-penalised odds ratios with subject-bootstrap
# intervals take its place.

# %%
fit = stats_ordinal.fit_proportional_odds(responses, n_boot=int(bootstrap_resamples))
fit.to_frame().to_csv(out / "ordinal_fit.csv", index=False)
po = stats_ordinal.check_proportional_odds(responses, fit)
po.to_frame().to_csv(out / "po_check.csv", index=False)
limits = stats_ordinal.limitations_statement(po.verdict)
(out / "limitations.txt").write_text(limits + "\n")
print(f"converged: {fit.converged}, Hessian condition: {fit.hessian_condition:.3g}, "
      f"separated: {fit.separated}", "|", fit.flags or "no flags", "|", po.verdict)
fit.to_frame()[["term", "odds_ratio", "odds_ratio_firth", "odds_ratio_firth_low",
                "odds_ratio_firth_high"]]
print(limits)

# %% [markdown]
# ## Athletic vs non-athletic (exact permutation, 45 relabelings)

# %%
group = stats_ordinal.group_permutation_test(responses).to_frame()
group.to_csv(out / "group_permutation.csv", index=False)
print(group["statement"].iloc[0])

# %% [markdown]
# ## Power: knee 95 % vs 75 %

# %%
power = stats_ordinal.power_knee_95_vs_75(responses, fit)
power.to_frame().to_csv(out / "power_knee_95_vs_75.csv", index=False)
print(power.statement)

# %% [markdown]
# ## Agreement with the model's ordering (skipped when `model_averages_csv` is empty)

# %%
if model_averages_csv:
    agreement = model_agreement.ordering_agreement(responses, pd.read_csv(model_averages_csv))
    agreement.to_frame().to_csv(out / "ordering_agreement.csv", index=False)
else:
    print("model_averages_csv is empty: ordering agreement skipped")

# %% [markdown]
# **Figure 3.1 (compendium).** Each subject's rating at the three saddle heights, one panel
# per joint (Tables 3.1-3.6); athletes F and J dashed. Small vertical offsets separate ties.

# %%
fig, axes = plt.subplots(1, 3, figsize=(FULL_WIDTH_IN, 2.6), sharey=True, layout="constrained")
plot_subject_responses(axes, responses)
save_figure(fig, "fig3_01", figs, formats=formats.split(","))
