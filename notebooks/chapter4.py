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
# # The figures of thesis chapter 4, one family at a time
#
# One notebook draws each family of chapter-4 figures from the pipeline's sweep tables:
# `profiles` (moments over the crank cycle, sections 4.1-4.3, 4.5), `acceleration`
# (averages against acceleration), `cadence` (Fig 4.36), `saddle` (sections 4.6-4.8) and
# `friction` (section 4.9). Change `family`, `model` or the conditions below and rerun.

# %% tags=["parameters"]
family = "profiles"  # profiles, acceleration, cadence, saddle or friction
model = "consistent"  # "printed" or "consistent"
sweeps_dir = "../results/sweeps"  # tables written by the pipeline's sweep rule
fig_dir = "../figures/consistent"  # where the figures are saved
status_csv = "../results/figstatus/consistent/profiles.csv"  # figure status for the index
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
