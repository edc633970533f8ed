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
# # Explorer: joint moments and the linkage (thesis chapters 3-4)
#
# **What it computes.** The thesis's leg on a bicycle, live: four rigid bars joined by pins
# (crank, foot, shank, thigh; the stick figure on the left) and the *joint moments* they
# need, the turning effect in N m that the muscles must produce about ankle, knee and hip to
# drive the pedal round, over one crank revolution with their parts (crank torque, vertical
# and horizontal pedal load, the joint below; the "b" Figures of chapter 4).
#
# **What to change.** Move the sliders (crank speed, the bicycle's acceleration, saddle
# height, rider height and mass, the crank angle the stick figure shows) and pick the model
# (the printed equations or the consistent re-derivation) and how to read each choice the
# thesis leaves open; hover over a control for its name in the code. A saddle height the leg
# cannot reach says so instead of drawing a broken leg. *Saddle height* is a percentage of
# the leg's length, foot + shank + thigh (eq. 3.117).
#
# Without a Jupyter frontend (papermill in the pipeline, or `python explore.py`) the
# notebook draws the default state once and writes it to `fig_dir`. Run from JupyterLab,
# everything it writes goes to `scratch/` at the top of the project (git ignores it, the
# pipeline never reads it); only the pipeline (`snakemake`), which passes its own output
# paths, writes `figures/explore/`.

# %% tags=["parameters"]
rpm: float = 64.0  # crank speed [rpm]; Table 5.1: 64 rpm for recreation
accel_m_s2: float = 0.0  # bicycle acceleration [m/s^2] (Table 4.1 row 6: 0-5)
saddle_pct: float = 75.0  # saddle height [% of l_f+l_s+l_t]; section 4.10: 75 % most favourable
height_m: float = 1.78  # rider height [m] (Table 4.1 row 1)
mass_kg: float = 75.0  # rider mass [kg] (Table 4.1 row 2)
crank_angle_deg: float = 90.0  # crank angle of the stick figure [deg from top dead centre]
model: str = "consistent"  # "consistent" or "printed"
interactive: bool = True  # show widgets when a frontend is there; the pipeline passes False
fig_dir: str = "../scratch/figures/explore"  # where the non-interactive run writes explorer.png

# %%
from cyclimb.app.notebook_params import check_parameters

check_parameters("explore", globals())  # a bad value stops here, named in one line

from pathlib import Path

import matplotlib.pyplot as plt
from IPython.display import Markdown

from cyclimb.app import explore
from cyclimb.figures import save_figure

plt.style.use("cyclimb.figures.paper")
state = explore.State(rpm=rpm, accel=accel_m_s2, saddle_pct=saddle_pct, height=height_m,
                      mass=mass_kg, crank_angle_deg=crank_angle_deg, model=model)

# %%
Markdown(explore.figure_key())  # the colours named from the ones drawn

# %%
explorer = explore.Explorer(state)
print(explorer.view.describe())
if interactive and explore.has_frontend():
    display(explorer.widget())  # noqa: F821 (IPython builtin)
else:
    Path(fig_dir).mkdir(parents=True, exist_ok=True)
    save_figure(explorer.fig, "explorer", fig_dir, registered=False)
    display(explorer.fig)  # noqa: F821 (IPython builtin)
