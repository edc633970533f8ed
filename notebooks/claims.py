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
# # Claims ledger: do the claims of thesis chapters 4-5 reproduce?
#
# **What it computes.** Every claim of chapters 4-5 (`data/claims.csv`: the sentence, and
# the rule that decides it, written before anything was computed) checked against the
# pipeline's tables for each model, giving a verdict: reproduces, partly, does not, or
# cannot be tested here. The verdict of record is the one under each model's default reading
# (`cyclimb.model.params.DEFAULT_RULE`); claims resting on the saddle height the crank-speed
# figures do not state take 100 % there (Figs 4.69-4.71). The reading sensitivity repeats
# them at 72, 75 and 80 %, and under every other reading of the options, one option at a
# time.
#
# **Where the verdicts come from.** The pipeline's rule `claim_tables` judges every claim
# (`cyclimb.evidence.claims`) and writes `results/claims/`: `claims_results.csv` (one row
# per claim, model and reading), `summary.csv`, `reading_sensitivity.csv`,
# `diagnostic.csv`, and `verdicts.csv` with `differing_readings.csv` (the verdict of record
# per claim and model, and the readings that change it: the report's tables). This
# notebook reads those tables and explains them; it writes nothing.
#
# **What to change.** The models and the readings of the saddle height are settings of the
# pipeline (`config/config.yaml`: `models`, `figures: saddle_pct` for the verdict of
# record and `claims: other_saddle_pct`); change them there and rerun `snakemake`.
# `claims_dir` points at another run's tables.
#
# **Words used below.** A *reading* is one way of taking something the thesis leaves open
# (how saddle height is measured, which way the foot angle is counted). *Saddle height* is a
# percentage of foot + shank + thigh (eq. 3.117); a height the model's leg cannot reach all
# round (100 % under the consistent model) is computed at the nearest one it reaches and the
# row says *substituted*. Ids such as `E-REACH` name errata of the printed thesis
# (`data/errata.csv`). A *joint moment* is the turning effect, in N m, that the muscles must
# produce about ankle, knee or hip.

# %% tags=["parameters"]
claims_dir: str = "../results/claims"  # the tables of rule claim_tables

# %%
from cyclimb.app.notebook_params import check_parameters

check_parameters("claims", globals())  # a bad value stops here, named in one line

from pathlib import Path

import pandas as pd

from cyclimb.evidence import claims

results = pd.read_csv(Path(claims_dir) / "claims_results.csv")

# %% [markdown]
# ## Can each claim's check come out false?
#
# Every claim over both models and every reading: how often its check fails. A claim the
# ledger marks "not diagnostic" must never fail; if one does, the mark is wrong and the
# pipeline stops (rule: `data/claims_README.md`, "Claims that cannot fail"). Shown: the
# claims that cannot fail, or always hold.

# %%
diagnostic = pd.read_csv(Path(claims_dir) / "diagnostic.csv")
diagnostic[diagnostic["finding"].str.startswith(("not diagnostic", "holds"))]

# %% [markdown]
# ## Verdict counts per model and saddle height of the crank-speed figures

# %%
pd.read_csv(Path(claims_dir) / "summary.csv").pivot_table(
    index=["model", "figure_saddle_pct"], columns="verdict", values="n_claims")

# %% [markdown]
# ## Verdicts under each model's default reading

# %%
claims.default_verdicts(results).pivot_table(index="verdict", columns="model",
                                             values="claim_id", aggfunc="count")

# %% [markdown]
# ## Claims whose verdict changes with the reading

# %%
sens = pd.read_csv(Path(claims_dir) / "reading_sensitivity.csv")
sens[sens["changes"]]

# %% [markdown]
# ## Claims that reproduce (at any reading)

# %%
results.query("verdict == 'reproduces'").groupby(["claim_id", "model"])["reading"].apply(
    "; ".join).unstack("model")
