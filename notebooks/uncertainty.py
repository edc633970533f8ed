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
# # How robust are the thesis's optima? (sections 4.5-4.9, conclusions 5.3 iii)
#
# **What it computes.** The thesis recommends 64 rpm (50 rpm for rehabilitation), a saddle
# at 72-75 % of the leg's length for recreation and 90-100 % for competition, and 2 m/s^2,
# for one rider whose segment masses, friction and hip position it does not state. Here
# every unstated input varies over a range that is either cited or chosen with a reason
# (`data/uncertainty_inputs.csv`, column `range_kind`); only option combinations under which
# the linkage closes at 72 and 75 % are sampled (`data/uncertainty_README.md`). The
# recommendations are recomputed thousands of times (Monte Carlo samples, and Sobol indices:
# the share of the spread each input causes); the tables come from
# `workflow/rules/uncertainty.smk` (rules `uq_merge`, `uq_sobol` and `uq_reference`, which
# also reads the Table 4.1 rider at the reference condition of `config/config.yaml`,
# `uncertainty: conditions:`), this notebook shows and draws them.
#
# **What to change.** `models` and `saddle_pct` choose what is drawn from the tables the
# pipeline computed. Run from JupyterLab, everything it writes goes to `scratch/` at the top
# of the project (git ignores it, the pipeline never reads it); only the pipeline
# (`snakemake`), which passes its own output paths, writes `figures/uncertainty/`.
#
# **Words used below.** A *joint moment* is the turning effect, in N m, that the muscles
# must produce about ankle, knee or hip. *Saddle height* is a percentage of foot + shank +
# thigh (eq. 3.117). A *verdict* is whether a thesis claim holds, decided by a rule written
# before the numbers were computed (`data/claims.csv`).

# %% tags=["parameters"]
uq_dir: str = "../results/uncertainty"  # <model>/{claims,distributions,sobol}.csv, samples.npy;
# excluded.csv and nominal.csv (rule uq_reference)
fig_dir: str = "../scratch/figures/uncertainty"  # fig7_01 ... fig7_04 (.png, and .pdf if asked)
formats: str = "png"  # figure files to write: png, or png,pdf for vector copies too
models: str = "consistent,printed"  # comma-separated models that were run
saddle_pct: str = "72,75,80,85,90,95,100"  # section 4.6 saddle heights [%]

# %%
from cyclimb.app.notebook_params import check_parameters

check_parameters("uncertainty", globals())  # a bad value stops here, named in one line

import matplotlib.pyplot as plt
from IPython.display import Markdown

from cyclimb.figures import save_figure
from cyclimb.figures import uncertainty as fu
from cyclimb.studies.uncertainty_reference import captions

plt.style.use("cyclimb.figures.paper")
model_list, formats_list = models.split(","), formats.split(",")
uq = fu.load_tables(uq_dir, model_list)
caption = captions(uq["nominal"])  # at the run's claim speed and reference height

# %% [markdown]
# ## What the sampling rule left out
# Option choices under which the Table 4.1 rider's linkage does not close at 72 and 75 %
# are not sampled; `share_excluded` is the equal-weight share of the option grid they
# make up. `share_undefined_samples` is what is still undefined at the claims' height (a
# sampled rider whose own linkage cannot close there).

# %%
uq["excluded"]

# %% [markdown]
# ## Probability that each claim holds
# `n_undefined` counts samples whose linkage cannot reach the saddle height the claim needs;
# `probability` is over the rest, `probability_all` counts them as failures.

# %%
uq["claims"].drop(columns="statement")

# %% [markdown]
# **Figure 7.1.** Probability that each claim holds (exact 95 % interval).

# %%
save_figure(fu.claim_probability_figure(uq["claims"]), "fig7_01", fig_dir, formats=formats_list)

# %% [markdown]
# ## Distributions of the averages and optima

# %%
uq["distributions"].round(3)

# %%
Markdown(caption["fig7_02"])

# %%
fig = fu.distributions_figure(uq["samples"], uq["nominal"])
save_figure(fig, "fig7_02", fig_dir, formats=formats_list)

# %% [markdown]
# ## Sobol indices (Saltelli design, SALib)

# %%
uq["sobol"].pivot_table(index=["model", "input"], columns="output", values="ST").round(3)

# %% [markdown]
# The claims hinge on a sign: the signed gaps (knee or hip minus ankle at the claimed
# crossing speed) and the claim indicators. An output that never varies (`constant`) has
# all indices 0; its `mean` is then the share of runs where the claim holds.

# %%
fu.hinge_table(uq["sobol"])

# %%
Markdown(caption["fig7_03"])

# %%
save_figure(fu.sobol_figure(uq["sobol"], model_list), "fig7_03", fig_dir, formats=formats_list)

# %%
Markdown(caption["fig7_04"])

# %%
fig = fu.saddle_optima_figure(uq["samples"], saddle_pct.split(","))
save_figure(fig, "fig7_04", fig_dir, formats=formats_list)
