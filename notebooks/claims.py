# ---
# jupyter:
#   jupytext:
#     formats: py:percent
#     text_representation:
#       extension: .py
#       format_name: percent
#   kernelspec:
#     display_name: Python 3
#     language: python
#     name: python3
# ---

# %% [markdown]
# # Claims ledger: do the claims of thesis chapters 4-5 reproduce?
#
# Every claim of `data/claims.csv` (criteria written before computing) is checked against
# the sweep tables of each model. The verdict of record is the one under each model's
# default reading (`cyclimb.model.params.DEFAULT_RULE`); claims resting on the unstated
# saddle height of the crank-speed figures take 100 % there (Figs 4.69-4.71; a model that
# cannot close 100 % is computed at its nearest reachable height and the row says so).
# The reading sensitivity repeats them at 72, 75 and 80 %, and under every other reading
# of the options, one option at a time.

# %% tags=["parameters"]
sweeps_dir: str = "../results/sweeps"  # <model>/{profiles,averages,saddle_scan}.csv and
# <model>/readings/; friction, reach and segments tables
out_dir: str = "../results/claims"  # claims_results.csv, summary.csv, reading_sensitivity.csv,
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
