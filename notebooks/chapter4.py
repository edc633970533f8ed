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
# # The figures of thesis chapter 4, one family at a time
#
# **What it computes.** The thesis models the leg on a bicycle as four rigid bars joined by
# pins (crank, foot, shank and thigh) and computes the *joint moments*: the turning effect,
# in newton metres (N m), that the muscles must produce about the ankle, knee and hip to
# drive the pedal round. This notebook draws one family of the chapter-4 figures from the
# tables the pipeline computed (`results/sweeps/`): `profiles` (moments over one crank
# revolution, sections 4.1-4.3 and 4.5), `acceleration` (averages against the bicycle's
# acceleration), `cadence` (averages against crank speed, Fig 4.36), `saddle` (against
# saddle height, sections 4.6-4.8) or `friction` (section 4.9).
#
# **What to change.** In the parameters cell below set `family`, `model` (`"printed"`: the
# thesis's equations as printed; `"consistent"`: the same model re-derived so that it obeys
# its own mechanics) or a condition (`saddle_pct`, `accel_m_s2`, `friction_coeff`; the
# values the pipeline computed are listed under `sweep:` in `config/config.yaml`), then *Run
# > Run All Cells*. Run from JupyterLab, everything it writes goes to `scratch/` at the top
# of the project (git ignores it, the pipeline never reads it); only the pipeline
# (`snakemake`), which passes its own output paths, writes `figures/` and `results/`.
#
# **Words used below.** *Saddle height* is a percentage of the leg's length, foot + shank +
# thigh (eq. 3.117). At some heights the thesis uses, the model's leg cannot reach the pedal
# all the way round (at 100 % the straight leg is too short near the bottom of the stroke);
# such a figure is drawn at the nearest height the leg does reach, 99.4 %, and its status
# says *substituted* with both heights. Ids such as `E-REACH` or `E-3.26` name errata:
# mistakes in the printed thesis, each listed with what the two models do about it in
# `data/errata.csv` (`E-REACH`: the printed text sets the saddle anywhere from 72 to 100 %,
# but the model's leg cannot reach 100 %).

# %% tags=["parameters"]
family = "profiles"  # profiles, acceleration, cadence, saddle or friction
model = "consistent"  # "printed" or "consistent"
sweeps_dir = "../results/sweeps"  # tables written by the pipeline's sweep rule
fig_dir = "../scratch/figures/consistent"  # where the figures are saved
status_csv = "../scratch/figstatus/consistent/profiles.csv"  # figure status for the index
saddle_pct = 100.0  # saddle height where the thesis states none [%]: Figs 4.69-4.71 say 100
accel_m_s2 = 0.0  # bicycle acceleration where the thesis states none [m/s^2]
friction_coeff = 0.0  # not given in the thesis
only = ""  # comma-separated figure ids to draw (a reduced run); empty draws them all
compare_models = "printed,consistent"  # models whose figures share axis limits
formats = "png"  # figure files to write: png, or png,pdf for vector copies too

# %%
from cyclimb.app.notebook_params import check_parameters

check_parameters("chapter4", globals())  # a bad value stops here, named in one line

import matplotlib.pyplot as plt
from IPython.display import Markdown

from cyclimb import io
from cyclimb.figures import chapter4, figures_for, get_figure

plt.style.use("cyclimb.figures.paper")
tables = chapter4.load_tables(sweeps_dir, model)
others = {m: chapter4.load_tables(sweeps_dir, m) for m in compare_models.split(",")
          if m and m != model}
defaults = chapter4.Defaults(saddle_pct, accel_m_s2, friction_coeff)
Markdown(chapter4.FAMILY_INTRO[family])

# %% [markdown]
# The first figure of the family, drawn here so you can see what changing a parameter
# does; its caption is the thesis's.

# %%
first = get_figure(figures_for(family)[0])
fig, status = chapter4.draw(first, model, tables, defaults)
print(f"Figure {first.thesis_number}: {first.caption} [{status}]")

# %% [markdown]
# All figures of this family, saved as PNG (and PDF if `formats` asks), with their status
# for the index. Each
# figure gets the axis limits that hold both models' curves, so the two can be compared.

# %%
status = chapter4.make_family(family, model, tables, defaults, fig_dir, only=only,
                              others=others, formats=formats.split(","))
io.write_csv(status, status_csv)
status.value_counts("status")
