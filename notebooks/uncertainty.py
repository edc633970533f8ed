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
# `workflow/rules/uncertainty.smk`, this notebook draws them.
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
uq_dir: str = "../results/uncertainty"  # <model>/{claims,distributions,sobol}.csv, samples.npy
fig_dir: str = "../scratch/figures/uncertainty"  # fig7_01 ... fig7_04 (.png, and .pdf if asked)
formats: str = "png"  # figure files to write: png, or png,pdf for vector copies too
models: str = "consistent,printed"  # comma-separated models that were run
saddle_pct: str = "72,75,80,85,90,95,100"  # section 4.6 saddle heights [%]
sweeps_dir: str = "../results/sweeps"  # <model>/averages.csv: the Table 4.1 rider's averages
inputs: str = "uncertainty_inputs.csv"  # the input table in data/ (config uncertainty.inputs)
excluded_csv: str = "../scratch/uncertainty/excluded.csv"  # what the sampling rule left out
rpm: float = 64  # crank speed of the nominal rider (section 4.5's optimum) [rpm]
reference_saddle_pct: float = 75  # saddle height of the nominal rider (section 4.10) [%]

# %%
from cyclimb.app.notebook_params import check_parameters

check_parameters("uncertainty", globals())  # a bad value stops here, named in one line

from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from cyclimb.figures import save_figure
from cyclimb.figures import uncertainty as fu
from cyclimb.figures.style import COLUMN_WIDTH_IN, FULL_WIDTH_IN, model_name
from cyclimb.studies import uncertainty

plt.style.use("cyclimb.figures.paper")
uq, figs = Path(uq_dir), Path(fig_dir)
model_list = models.split(",")
saddles = [float(s) for s in saddle_pct.split(",")]
claims = pd.concat([pd.read_csv(uq / m / "claims.csv") for m in model_list])
dists = pd.concat([pd.read_csv(uq / m / "distributions.csv") for m in model_list])
sobol = pd.concat([pd.read_csv(uq / m / "sobol.csv") for m in model_list])
samples = {m: np.load(uq / m / "samples.npy") for m in model_list}
# The Table 4.1 rider under each model's defaults at rpm, 0 m/s^2 and reference_saddle_pct
# (the sweeps).
nominal = {m: pd.read_csv(Path(sweeps_dir) / m / "averages.csv").query(
    "cadence_rpm == @rpm and accel_m_s2 == 0 and saddle_pct == @reference_saddle_pct "
    "and friction_coeff == 0") for m in model_list}

# %% [markdown]
# ## What the sampling rule left out
# Option choices under which the Table 4.1 rider's linkage does not close at 72 and 75 %
# are not sampled; `share_excluded` is the equal-weight share of the option grid they
# make up. `share_undefined_samples` is what is still undefined at the claims' height (a
# sampled rider whose own linkage cannot close there).

# %%
specs = uncertainty.read_inputs(inputs)
excluded = pd.concat([uncertainty.admissible(specs, m).table for m in model_list],
                     ignore_index=True)
undefined = {m: float(1 - samples[m]["reachable_cad"].mean()) for m in model_list}
excluded["share_undefined_samples"] = excluded["model"].map(undefined)
Path(excluded_csv).parent.mkdir(parents=True, exist_ok=True)
excluded.to_csv(excluded_csv, index=False)
excluded

# %% [markdown]
# ## Probability that each claim holds
# `n_undefined` counts samples whose linkage cannot reach the saddle height the claim needs;
# `probability` is over the rest, `probability_all` counts them as failures.

# %%
claims.drop(columns="statement")

# %% [markdown]
# **Figure 7.1.** Probability that each claim holds (exact 95 % interval).

# %%
fig, ax = plt.subplots(figsize=(COLUMN_WIDTH_IN, 2.8))
fu.plot_claim_probabilities(ax, claims)
save_figure(fig, "fig7_01", figs, formats=formats.split(","))

# %% [markdown]
# ## Distributions of the averages and optima

# %%
dists.round(3)

# %% [markdown]
# **Figure 7.2.** Knee and hip averages at 64 rpm (75 % saddle height) over the inputs;
# dashed: the Table 4.1 rider under each model's defaults.

# %%
fig, axes = plt.subplots(1, 2, figsize=(FULL_WIDTH_IN, 2.4), sharey=True, layout="constrained")
for ax, joint in zip(axes, ("knee", "hip"), strict=True):
    for m in model_list:
        ref = float(nominal[m][f"{joint}_mean_abs_Nm"].iloc[0])
        fu.plot_distribution(ax, samples[m][f"{joint}_mean_abs_Nm_ref"], reference=ref,
                             label=model_name(m))
    ax.set_xlabel(f"Average |{joint} moment| [N m]")
axes[0].set_ylabel("Density")
fig.legend(*axes[0].get_legend_handles_labels(), loc="outside right upper", fontsize=6,
           title="dashed: Table 4.1 rider", title_fontsize=6)
save_figure(fig, "fig7_02", figs, formats=formats.split(","))

# %% [markdown]
# ## Sobol indices (Saltelli design, SALib)

# %%
sobol.pivot_table(index=["model", "input"], columns="output", values="ST").round(3)

# %% [markdown]
# The claims hinge on a sign: the signed gaps (knee or hip minus ankle at the claimed
# crossing speed) and the claim indicators. An output that never varies (`constant`) has
# all indices 0; its `mean` is then the share of runs where the claim holds.

# %%
hinge = [o for o in ("knee_minus_ankle_at_claim_Nm_ref", "hip_minus_ankle_at_claim_Nm_ref",
                     "knee_crosses_near_claim_ref", "hip_crosses_near_claim_ref")
         if o in set(sobol["output"])]
top = sobol[sobol["output"].isin(hinge)].sort_values("ST", ascending=False, kind="stable")
top.groupby(["model", "output"]).first()[["constant", "mean", "min", "max", "input", "ST"]]

# %% [markdown]
# **Figure 7.3.** Total- and first-order Sobol indices of the knee average, the hip average
# and the knee-ankle gap at 64 rpm, 75 %.

# %%
outs = ["knee_mean_abs_Nm_ref", "hip_mean_abs_Nm_ref", "knee_minus_ankle_Nm_ref"]
fig, axes = plt.subplots(len(model_list), len(outs), squeeze=False, sharey=True,
                         figsize=(FULL_WIDTH_IN, 3.0 * len(model_list)), layout="constrained")
for (i, m), (j, o) in ((a, b) for a in enumerate(model_list) for b in enumerate(outs)):
    ax = fu.plot_sobol(axes[i, j], sobol[sobol["model"] == m], output=o)
    ax.set_title(f"{model_name(m)}: {ax.get_title()}", fontsize=7)
fig.legend(*axes[0, 0].get_legend_handles_labels(), loc="outside lower center", ncol=2,
           fontsize=6)
save_figure(fig, "fig7_03", figs, formats=formats.split(","))

# %% [markdown]
# **Figure 7.4.** Saddle height of the least and greatest knee average at 64 rpm.

# %%
fig, axes = plt.subplots(1, len(model_list), squeeze=False, layout="constrained",
                         figsize=(FULL_WIDTH_IN, 2.2))
for ax, m in zip(axes[0], model_list, strict=True):
    fu.plot_saddle_optima(ax, samples[m], saddle_pct=saddles, label=m)
save_figure(fig, "fig7_04", figs, formats=formats.split(","))
