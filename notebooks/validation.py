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
# **What to change.** `model` (`"printed"`: the equations as printed; `"consistent"`: the
# re-derived model) and, with it, the paths of its tables; `saddle_pct` or `accel_m_s2`. Run
# from JupyterLab, everything it writes goes to `scratch/` at the top of the project (git
# ignores it, the pipeline never reads it); only the pipeline (`snakemake`), which passes
# its own output paths, writes `figures/` and `results/`.
#
# **Words used below.** A *reading* is one way of taking something the thesis leaves open
# (how saddle height is measured, which way the foot angle is counted); each model has a
# default reading and the others are options. *Saddle height* is a percentage of the leg's
# length, foot + shank + thigh (eq. 3.117); a height the leg cannot reach all round is
# replaced by the nearest one it reaches and marked *substituted*. Ids such as `E-REACH`
# name errata of the printed thesis (`data/errata.csv`).

# %% tags=["parameters"]
model = "consistent"  # "printed" or "consistent"
profiles_csv = "../results/sweeps/consistent/profiles.csv"  # per-angle sweep table
out_dir = "../scratch/validation/consistent"  # CSV tables and the validation plots
fig_dir = "../scratch/figures/consistent"  # registered figures fig4_66 ... fig4_71b
formats = "png"  # their files: png, or png,pdf for vector copies too
status_csv = "../scratch/figstatus/consistent/validation.csv"  # figure,status for the index
reach_csv = "../results/sweeps/reach.csv"  # reachable saddle heights per model and reading
saddle_pct = 100.0  # Figs 4.66-4.68: not stated (pipeline default); 4.69-4.71: 100 %
accel_m_s2 = 0.0  # Figs 4.69-4.71: not stated; zero is constant crank speed (Hull and Jorge)
friction_coeff = 0.0  # not given in the thesis
# measured_{profiles,peaks,status}.csv of the measured-load study (consistent model only;
# workflow/rules/validation.smk, rule measured_loads)
measured_dir = "../results/validation/consistent"
published_csv = "../data/published_values.csv"  # published values, quotes and rules
# the primary comparison of each published value, declared before computing
protocol_csv = "../data/validation_protocol.csv"
# model values per published value, load and reading (rule published_study)
model_values_csv = "../results/validation/consistent/published_model_values.csv"
# optimum cadence against power (rule published_study)
cadence_map_csv = "../results/validation/consistent/optimum_cadence_vs_power.csv"
# powers at which those optima cross 95, 100 and 105 rpm (rule published_study)
bands_csv = "../results/validation/consistent/optimum_cadence_bands.csv"
only = ""  # comma-separated figure ids to draw (a reduced run); "" all, "none" none

# %%
from cyclimb.app.notebook_params import check_parameters

check_parameters("validation", globals())  # a bad value stops here, named in one line

from pathlib import Path

import matplotlib.pyplot as plt
import pandas as pd

from cyclimb import io
from cyclimb.evidence import published, reference
from cyclimb.figures import figures_for, get_figure, load_registry, save_figure
from cyclimb.figures import validation as vfig
from cyclimb.figures.style import FULL_WIDTH_IN, not_reachable_panel

plt.style.use("cyclimb.figures.paper")
out, figs = Path(out_dir), Path(fig_dir)
out.mkdir(parents=True, exist_ok=True)
profiles = pd.read_csv(profiles_csv)
reachable = vfig.reachable_text(pd.read_csv(reach_csv), profiles, model)
ref_status = reference.reference_status()
keep = {f for f in only.split(",") if f}
drawn = [f for f in figures_for("validation") if not keep or f in keep]
checks = []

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
pub = published.load_published(published_csv)
protocol = published.load_protocol(protocol_csv, pub)
values = published.compare(pub, pd.read_csv(model_values_csv))
io.write_csv(values, out / "published_values.csv")
summary = published.primary(values, protocol)
io.write_csv(summary, out / "published_summary.csv")
sensitivity = published.sensitivity(values, protocol)
io.write_csv(sensitivity, out / "published_sensitivity.csv")
same, analogue = (published.headline_counts(summary, k) for k in published.COMPARISON_KINDS)
checks.append(("published_values", "ok", "primary comparison, same quantity: "
               + ", ".join(f"{n} {w}" for w, n in same.items()) + "; analogues: "
               + ", ".join(f"{n} {w}" for w, n in analogue.items())))
summary[["verdict_unit", "comparison_kind", "power", "model_value", "verdict"]]

# %% [markdown]
# **fig8_01**: cadence of least knee, hip and summed average against the modelled leg's mean
# crank power (solid: vertical foot, dashed: horizontal foot; vertical saddle reading), with
# MacIntosh et al. (2000) at half their two-leg power and the published 95-100 and 105 rpm.

# %%
cadence_map = pd.read_csv(cadence_map_csv)
fig, axes = plt.subplots(1, 3, figsize=(7.5, 3.8), layout="constrained", sharex=True,
                         sharey=True)
macintosh = pub[pub["id"].str.startswith("macintosh_2000")]
for ax, joint in zip(axes, ("knee", "hip", "sum"), strict=True):
    vfig.plot_optimum_cadence_map(ax, cadence_map, joint=joint, published=macintosh,
                                  legend=False)
fig.legend(*axes[0].get_legend_handles_labels(), loc="outside lower center", ncols=3,
           fontsize="x-small")
fig_status = []
if "fig8_01" in drawn:
    save_figure(fig, "fig8_01", figs, formats=formats.split(","))
    fig_status.append({"figure": "fig8_01", "status": "ok"})
plt.close(fig)

# %% [markdown]
# Where the knee and hip optima reach 95, 100 and 105 rpm (Hull et al. 1988: 95-100 rpm;
# Redfield & Hull: near 105 rpm; neither states a power): the modelled leg's power at each
# crossing, per load and reading (empty: not reached within the power sweep).

# %%
bands = pd.read_csv(bands_csv)
bands[bands["joint"].isin(["knee", "hip"])].drop(columns="model")

# %% [markdown]
# ## Figures 4.66-4.71
# **Figs 4.66-4.68**: ankle (10 rpm), knee and hip (64 rpm) moments at 0, 3, 5 m/s^2.
# **Figs 4.69a-4.71a**: 10, 80, 130 rpm at 100 % saddle height. **Figs 4.69b-4.71b**:
# Redfield & Hull (1986), drawn only from a digitised file.

# %%
for fid in drawn:
    if get_figure(fid).kind == "validation_map":
        continue  # fig8_01, drawn above
    fig, ax = plt.subplots()
    _, status = vfig.draw_validation_figure(ax, get_figure(fid), profiles, model=model,
                                            saddle_pct=saddle_pct, accel_m_s2=accel_m_s2,
                                            friction_coeff=friction_coeff, ref_status=ref_status,
                                            reachable=reachable)
    save_figure(fig, fid, figs, formats=formats.split(","))
    plt.close(fig)
    fig_status.append({"figure": fid, "status": status})
io.write_csv(pd.DataFrame(fig_status), status_csv)
pd.DataFrame(fig_status)

# %% [markdown]
# ## Comparison metrics (model vs digitised reference; pending until a curve exists)

# %%
comparison = vfig.comparison_table(load_registry(), profiles, model=model, saddle_pct=saddle_pct,
                                   accel_m_s2=accel_m_s2, friction_coeff=friction_coeff,
                                   ref_status=ref_status)
io.write_csv(comparison, out / "reference_comparison.csv")
n_ok = int((comparison["status"] == "ok").sum())
checks.append(("reference_comparison", "ok" if n_ok else "pending",
               f"{n_ok} of {len(comparison)} references compared; no digitised curve for the rest"))
comparison[["reference_id", "thesis_figure", "status", "reason"]]

# %% [markdown]
# ## Constant power: cadence minimising the knee and hip averages (published: ~105 rpm)

# %%
# the constant-power study's tables (rule constant_power)
cp_curves = pd.read_csv(out / "constant_power_curves.csv")
cp_minima = pd.read_csv(out / "constant_power_minima.csv")
PUBLISHED_OPTIMUM_RPM = float(cp_minima["published_rpm"].iloc[0])  # Redfield & Hull (1986)
checks.append(("constant_power", "ok", "Redfield R, Hull ML (1986): hip and knee average "
               "moments minimum near 105 rpm at constant power (data/published_values.csv)"))
cp_minima.query("joint != 'ankle' and reachable").pivot_table(
    index=["variant", "saddle_pct"], columns=["joint", "power_factor"], values="min_cadence_rpm")

# %% [markdown]
# Constant-power averages against cadence (default options, highest reachable height).

# %%
ok = cp_curves.query("variant == 'default' and reachable")
top = ok["saddle_pct"].max()
fig, axes = plt.subplots(1, 2, figsize=(FULL_WIDTH_IN, 2.6), layout="constrained")
for ax, joint in zip(axes, ("knee", "hip"), strict=True):
    vfig.plot_constant_power(ax, ok[ok["saddle_pct"] == top], joint=joint,
                             published_rpm=PUBLISHED_OPTIMUM_RPM)
fig.legend(*axes[0].get_legend_handles_labels(), loc="outside lower center", ncol=2,
           title=f"{model} model, saddle {top:g} %", fontsize="x-small")
save_figure(fig, "constant_power", out, registered=False)
plt.close(fig)

# %% [markdown]
# ## Measured loads (consistent model only) beside the thesis's 500 N

# %%
if model == "consistent":
    m_prof, m_peaks, m_status = (pd.read_csv(Path(measured_dir) / f"measured_{t}.csv")
                                 for t in ("profiles", "peaks", "status"))
    checks += list(m_status.itertuples(index=False, name=None))
else:
    m_peaks = pd.DataFrame()
    checks.append(("measured_loads", "skipped", "measured-load mode drives the consistent model "
                   "only; the printed equations fix the pedal load (eqs 3.94, 3.96, 3.104)"))
m_peaks.head(60)

# %% [markdown]
# Moments under each load at the highest reachable height (own cadences, no offset).

# %%
if model == "consistent":
    main = ~m_prof["load"].str.contains("seam_kept|_level")  # variants are in the tables
    sel = m_prof[main & m_prof["reachable"] & (m_prof["pedal_offset_deg"] == 0)]
    sel = sel[sel["saddle_pct"] == sel["saddle_pct"].max()]
    own = sel.groupby("load")["cadence_rpm"].transform("min") == sel["cadence_rpm"]
    frames = {k: g for k, g in sel[own].groupby("load", sort=False)}
    fig, axes = plt.subplots(1, 3, figsize=(FULL_WIDTH_IN, 2.6), layout="constrained")
    for ax, joint in zip(axes, ("ankle", "knee", "hip"), strict=True):
        vfig.plot_measured(ax, frames, joint=joint, legend=False)
    fig.legend(*axes[0].get_legend_handles_labels(), loc="outside lower center", ncol=2,
               title="consistent model, pedal load", fontsize="x-small")
else:
    fig, ax = plt.subplots(figsize=(FULL_WIDTH_IN, 2.6), layout="constrained")
    not_reachable_panel(ax, "measured loads drive the consistent model only: the printed "
                        "equations fix the pedal load (eqs 3.94, 3.96, 3.104)")
save_figure(fig, "measured_loads", out, registered=False)
plt.close(fig)

# %%
io.write_csv(pd.DataFrame(checks, columns=["check", "status", "reason"]), out / "status.csv")
pd.DataFrame(checks, columns=["check", "status", "reason"])
