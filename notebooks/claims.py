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
# **What to change.** `models`, or `figure_saddle_pct` (the first value is the verdict of
# record). Run from JupyterLab, everything it writes goes to `scratch/` at the top of the
# project (git ignores it, the pipeline never reads it); only the pipeline (`snakemake`),
# which passes its own output paths, writes `results/claims/`.
#
# **Words used below.** A *reading* is one way of taking something the thesis leaves open
# (how saddle height is measured, which way the foot angle is counted). *Saddle height* is a
# percentage of foot + shank + thigh (eq. 3.117); a height the model's leg cannot reach all
# round (100 % under the consistent model) is computed at the nearest one it reaches and the
# row says *substituted*. Ids such as `E-REACH` name errata of the printed thesis
# (`data/errata.csv`). A *joint moment* is the turning effect, in N m, that the muscles must
# produce about ankle, knee or hip.

# %% tags=["parameters"]
sweeps_dir: str = "../results/sweeps"  # <model>/{profiles,averages,saddle_scan}.csv and
# <model>/readings/; friction, reach and segments tables
out_dir: str = "../scratch/claims"  # claims_results.csv, summary.csv, reading_sensitivity.csv,
# diagnostic.csv
models: str = "printed,consistent"  # comma-separated
claims_csv: str = "../data/claims.csv"  # the ledger
responses_csv: str = "../data/subject_responses.csv"  # Tables 3.1-3.6 (section 4.10 claims)
responses_sha256: str = "../data/subject_responses.sha256"  # checked before any use
figure_saddle_pct: str = "100,72,75,80"  # readings of the unstated saddle height [%], default first

# %%
from cyclimb.app.notebook_params import check_parameters

check_parameters("claims", globals())  # a bad value stops here, named in one line

from pathlib import Path

from cyclimb import io
from cyclimb.evidence import claims
from cyclimb.evidence.subject_data import load_responses

out = Path(out_dir)
tables = claims.load_tables(sweeps_dir, models.split(","),
                            responses=load_responses(responses_csv, sha256_path=responses_sha256))

# %% [markdown]
# ## Evaluate every claim x model x reading

# %%
ledger = claims.load_claims(claims_csv)
readings = {"saddle_pct": tuple(float(p) for p in figure_saddle_pct.split(","))}
results = claims.evaluate(ledger, tables, readings=readings)
io.write_csv(results, out / "claims_results.csv")
io.write_csv(claims.summary(results), out / "summary.csv")
io.write_csv(claims.reading_sensitivity(results), out / "reading_sensitivity.csv")

# %% [markdown]
# ## Can each claim's check come out false?
#
# Every claim over both models and every reading: how often its check fails. A claim the
# ledger marks "not diagnostic" must never fail; if one does, the mark is wrong and the
# notebook stops (rule: `data/claims_README.md`, "Claims that cannot fail").

# %%
diagnostic = claims.diagnostic_table(results, ledger)
io.write_csv(diagnostic, out / "diagnostic.csv")
claims.check_marks(diagnostic)
diagnostic[diagnostic["finding"].str.startswith(("not diagnostic", "holds"))]

# %% [markdown]
# ## Verdict counts per model and saddle height of the crank-speed figures

# %%
claims.summary(results).pivot_table(index=["model", "figure_saddle_pct"], columns="verdict",
                                    values="n_claims")

# %% [markdown]
# ## Verdicts under each model's default reading

# %%
claims.default_verdicts(results).pivot_table(index="verdict", columns="model",
                                             values="claim_id", aggfunc="count")

# %% [markdown]
# ## Claims whose verdict changes with the reading

# %%
sens = claims.reading_sensitivity(results)
sens[sens["changes"]]

# %% [markdown]
# ## Claims that reproduce (at any reading)

# %%
results.query("verdict == 'reproduces'").groupby(["claim_id", "model"])["reading"].apply(
    "; ".join).unstack("model")
