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
# # Model validation (thesis section 4.10): published values, Figs 4.66-4.71, constant power and measured loads
#
# **What it computes.** Whether the model's *joint moments* (the turning effect, in N m, the
# muscles must produce about ankle, knee and hip) agree with what others measured. First the
# numbers published cycling studies state in their abstracts (`data/published_values.csv`,
# each with the sentence that states it and a comparison rule written before any model value
# was computed), beside the model's values under the thesis's pedal load and under measured
# loads scaled to each study's power, for every reading of saddle height and foot angle;
# then the cadence of least average moment against power. Figs 4.66-4.71 put the model
# beside Hull & Jorge (1985) and Redfield & Hull (1986): no digitised copy of their curves
# exists, so those panels say "reference pending". Last, the constant-power check over the
# section 4.6 saddle heights and the model driven by measured pedal loads (Park & Caldwell;
# Kautz et al. 1991). Assumptions: `data/validation_README.md`,
# `data/published_values_README.md`.
#
# **Where the numbers come from.** The notebook computes no verdict: the pipeline's steps
# wrote the tables it shows (`results/validation/<model>/`: rule `published_study` the
# model's values, rule `validation_tables` the verdicts and the status table, rules
# `constant_power` and `measured_loads` their studies); the notebook reads them, draws the
# figures with `cyclimb.figures` and explains them.
#
# **What to change.** `model` (`"printed"`: the equations as printed; `"consistent"`: the
# re-derived model) and, with it, `tables_dir`; `saddle_pct` or `accel_m_s2` for the
# figures. Run from JupyterLab, everything it writes goes to `scratch/` at the top of the
# project (git ignores it, the pipeline never reads it); only the pipeline (`snakemake`),
# which passes its own output paths, writes `figures/` and `results/`.
#
# **Words used below.** A *reading* is one way of taking something the thesis leaves open
# (how saddle height is measured, which way the foot angle is counted); each model has a
# default reading and the others are options. *Saddle height* is a percentage of the leg's
# length, foot + shank + thigh (eq. 3.117); a height the leg cannot reach all round is
# replaced by the nearest one it reaches and marked *substituted*. Ids such as `E-REACH`
# name errata of the printed thesis (`data/errata.csv`).

# %% tags=["parameters"]
model = "consistent"  # "printed" or "consistent"
sweeps_dir = "../results/sweeps"  # <model>/profiles.csv (per-angle sweep table), reach.csv
# the model's validation tables: published_study, constant_power, validation_tables and
# (consistent model only) measured_loads rules (workflow/rules/validation.smk)
tables_dir = "../results/validation/consistent"
published_csv = "../data/published_values.csv"  # published values, quotes and rules
out_dir = "../scratch/validation/consistent"  # the plots constant_power and measured_loads
fig_dir = "../scratch/figures/consistent"  # registered figures fig8_01, fig4_66 ... fig4_71b
formats = "png"  # their files: png, or png,pdf for vector copies too
status_csv = "../scratch/figstatus/consistent/validation.csv"  # figure,status for the index
saddle_pct = 100.0  # Figs 4.66-4.68: not stated (pipeline default); 4.69-4.71: 100 %
accel_m_s2 = 0.0  # Figs 4.69-4.71: not stated; zero is constant crank speed (Hull and Jorge)
friction_coeff = 0.0  # not given in the thesis
only = ""  # comma-separated figure ids to draw (a reduced run); "" all, "none" none

# %%
from cyclimb.app.notebook_params import check_parameters

check_parameters("validation", globals())  # a bad value stops here, named in one line

import matplotlib.pyplot as plt

from cyclimb.figures import save_figure
from cyclimb.figures import validation_figures as vfig

plt.style.use("cyclimb.figures.paper")
tables = vfig.load_tables(sweeps_dir, tables_dir, model, published_csv=published_csv)

# %% [markdown]
# ## Published values beside the model
# One verdict per published value (values stated as one optimum share one), from the one
# comparison `data/validation_protocol.csv` declared before computing: its primary reading
# and load, at the study's stated power. Where the source states no power the verdict is
# "undetermined: the source states no power", with the powers per leg at which the rule
# would pass and fail. Analogues (EMG, muscle stress) are counted apart. Every value under
# every load, reading and power: `published_values.csv`; one row per verdict:
# `published_summary.csv`; every other load and reading, and whether it flips the
# verdict: `published_sensitivity.csv`.

# %%
tables["published_summary"][vfig.SUMMARY_COLUMNS]

# %% [markdown]
# Where the knee and hip optima reach 95, 100 and 105 rpm (Hull et al. 1988: 95-100 rpm;
# Redfield & Hull: near 105 rpm; neither states a power): the modelled leg's power at each
# crossing, per load and reading (empty: not reached within the power sweep).

# %%
tables["optimum_cadence_bands"].query("joint in ('knee', 'hip')").drop(columns="model")

# %% [markdown]
# ## The registered figures
# **fig8_01**: cadence of least knee, hip and summed average against the modelled leg's mean
# crank power (solid: vertical foot, dashed: horizontal foot; vertical saddle reading), with
# MacIntosh et al. (2000) at half their two-leg power and the published 95-100 and 105 rpm.
#
# **Figs 4.66-4.68**: ankle (10 rpm), knee and hip (64 rpm) moments at 0, 3, 5 m/s^2.
# **Figs 4.69a-4.71a**: 10, 80, 130 rpm at 100 % saddle height. **Figs 4.69b-4.71b**:
# Redfield & Hull (1986), drawn only from a digitised file; none exists yet, so those
# panels say "reference pending". Each figure's status (`ok`, `substituted: ...`,
# `not_reachable: ...`, `reference_pending`) goes to the figure index.

# %%
vfig.make_figures(model, tables, vfig.Defaults(saddle_pct, accel_m_s2, friction_coeff), fig_dir,
                  only=only, formats=formats.split(","), status_csv=status_csv)

# %% [markdown]
# ## Comparison metrics (model vs digitised reference; pending until a curve exists)

# %%
tables["reference_comparison"][["reference_id", "thesis_figure", "status", "reason"]]

# %% [markdown]
# ## Constant power: cadence minimising the knee and hip averages (published: ~105 rpm)
# The cadence of least average per variant, saddle height and power factor; then the
# averages against cadence (default options, highest reachable height).

# %%
vfig.minima_table(tables["constant_power_minima"])

# %%
save_figure(vfig.constant_power_figure(model, tables), "constant_power", out_dir, registered=False)

# %% [markdown]
# ## Measured loads (consistent model only) beside the thesis's 500 N
# Peak moments under each load, then the moments under each load at the highest reachable
# height (own cadences, no offset).

# %%
tables["measured_peaks"].head(60)

# %%
save_figure(vfig.measured_loads_figure(model, tables), "measured_loads", out_dir, registered=False)

# %% [markdown]
# ## Status of every check
# One row per check (rule `validation_tables`): the published values, the reference
# comparison, the constant-power check and the measured loads.

# %%
tables["status"]
