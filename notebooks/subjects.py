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
# **Where the numbers come from.** The pipeline's rule `subject_tables` computes every
# statistic (`cyclimb.evidence.subject_tables`) and writes one table per analysis to
# `results/stats/`; this notebook reads those tables, explains them and draws Figure 3.1
# from the responses themselves.
#
# **What to change.** Nothing needs changing to run it; `stats_dir` points at the tables
# (rerun `snakemake results/stats/friedman.csv` after changing the data). Run from
# JupyterLab, everything it writes goes to `scratch/` at the top of the project (git
# ignores it, the pipeline never reads it); only the pipeline (`snakemake`), which passes
# its own output paths, writes `results/stats/` and `figures/subjects/`.

# %% tags=["parameters"]
responses_csv: str = "../data/subject_responses.csv"  # tidy transcription of Tables 3.1-3.6
responses_sha256: str = "../data/subject_responses.sha256"  # its sha256, checked on loading
stats_dir: str = "../results/stats"  # the tables of rule subject_tables
fig_dir: str = "../scratch/figures/subjects"  # fig3_01.png (and .pdf)
formats: str = "png"  # figure files to write: png, or png,pdf for vector copies too

# %%
from cyclimb.app.notebook_params import check_parameters

check_parameters("subjects", globals())  # a bad value stops here, named in one line

import matplotlib.pyplot as plt

from cyclimb.evidence import subject_tables
from cyclimb.evidence.subject_data import load_responses
from cyclimb.figures import save_figure, subjects

plt.style.use("cyclimb.figures.paper")
responses = load_responses(responses_csv, sha256_path=responses_sha256)
tables = subject_tables.read_tables(stats_dir)

# %% [markdown]
# ## The printed "mean ± SD" rows, recomputed
# Each printed row of Tables 3.1-3.6 recomputed from the transcribed data, with the sample
# and the population SD; `sd_matches` says which one the thesis printed. Shown: the rows
# where neither matches or the mean does not.

# %%
tables["summary_row_check"].query("sd_matches == 'neither' or not mean_matches")

# %% [markdown]
# ## Descriptives
# Median, interquartile range, mean and both SDs of every variable, per table and per
# saddle height (`descriptives_by_table.csv`, `descriptives_by_saddle.csv`).

# %%
tables["descriptives_by_saddle"]

# %% [markdown]
# ## Within-subject effect of saddle height: Friedman, pairwise Wilcoxon (Holm)
# The Friedman p-value is exact (all 6^10 within-subject orderings, by convolution); the
# chi-square approximation is shown beside it, labelled asymptotic. Kendall's W is the
# agreement among subjects (0 none, 1 all rank the heights alike).

# %%
tables["friedman"][["joint", "chi2", "pvalue", "pvalue_asymptotic", "kendalls_w", "mean_ranks"]]

# %%
tables["pairwise_wilcoxon"]

# %% [markdown]
# ## Ordinal model (proportional odds) and its check
# Convergence, the Hessian's condition number and a separation check are written to the
# table. No p-value is reported from this model (ten subject clusters; rules in
# `data/subject_responses.README.md`): Firth-penalised odds ratios with subject-bootstrap
# intervals take its place. Then the check of the proportional-odds assumption, and what
# the data cannot tell (`limitations.txt`).

# %%
tables["ordinal_fit"][["term", "odds_ratio", "odds_ratio_firth", "odds_ratio_firth_low",
                       "odds_ratio_firth_high", "converged", "hessian_condition", "separated"]]

# %%
print(tables["po_check"]["verdict"].iloc[0], tables["limitations"], sep="\n\n")

# %% [markdown]
# ## Athletic vs non-athletic (exact permutation, 45 relabelings), and power
# What two athletes can and cannot show; then how many subjects a test of knee 95 % vs
# 75 % would need.

# %%
print(tables["group_permutation"]["statement"].iloc[0])
print(tables["power_knee_95_vs_75"]["statement"].iloc[0])

# %% [markdown]
# ## Agreement with the model's ordering
# Whether the subjects order the three heights as the model's average moments do (rule
# `model_averages`; absent when the pipeline ran without them).

# %%
tables.get("ordering_agreement")

# %% [markdown]
# **Figure 3.1 (compendium).** Each subject's rating at the three saddle heights, one panel
# per joint (Tables 3.1-3.6); athletes F and J dashed. Small vertical offsets separate ties.

# %%
save_figure(subjects.subject_responses_figure(responses), "fig3_01", fig_dir,
            formats=formats.split(","))
