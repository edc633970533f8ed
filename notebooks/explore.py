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
# # Explorer: joint moments and the linkage (thesis chapters 3-4)
#
# Move the sliders: crank speed, bicycle acceleration, saddle height (% of the lower-limb
# length l_f + l_s + l_t, eq. 3.117), rider height and mass, the crank angle of the stick
# figure, the model (`printed` equations or the `consistent` re-derivation) and every option
# the thesis leaves open (`default` = the model's default; the line above the figure prints
# the resolved options). The curves are the ankle, knee and hip moments with their components
# (torque, vertical, horizontal, distal joint; Figures 4.xb). A saddle height the linkage
# cannot reach says so instead of drawing a broken leg.
#
# Without a Jupyter frontend (papermill in the pipeline, or `python explore.py`) the notebook
# draws the default state once and writes it to `fig_dir`.

# %% tags=["parameters"]
rpm: float = 64.0  # crank speed [rpm]; Table 5.1: 64 rpm for recreation
accel_m_s2: float = 0.0  # bicycle acceleration [m/s^2] (Table 4.1 row 6: 0-5)
saddle_pct: float = 75.0  # saddle height [% of l_f+l_s+l_t]; section 4.10: 75 % most favourable
height_m: float = 1.78  # rider height [m] (Table 4.1 row 1)
mass_kg: float = 75.0  # rider mass [kg] (Table 4.1 row 2)
crank_angle_deg: float = 90.0  # crank angle of the stick figure [deg from top dead centre]
model: str = "consistent"  # "consistent" or "printed"
interactive: bool = True  # show widgets when a frontend is there; the pipeline passes False
fig_dir: str = "../figures/explore"  # where the non-interactive run writes explorer.png

# %%
from cyclimb.app.notebook_params import check_parameters

check_parameters("explore", globals())  # a bad value stops here, named in one line

from pathlib import Path

import matplotlib.pyplot as plt

from cyclimb.app import explore

plt.style.use("cyclimb.figures.paper")
state = explore.State(rpm=rpm, accel=accel_m_s2, saddle_pct=saddle_pct, height=height_m,
                      mass=mass_kg, crank_angle_deg=crank_angle_deg, model=model)

# %% [markdown]
# **Explorer.** Left: crank (grey), foot (green), shank (blue), thigh (red) at the chosen
# crank angle, crank axis +, hip square. Right: ankle, knee and hip moments over one
# revolution and their components; the vertical line marks the stick figure's crank angle.

# %%
explorer = explore.Explorer(state)
print(explorer.view.summary())
if interactive and explore.has_frontend():
    display(explorer.widget())  # noqa: F821 (IPython builtin)
else:
    Path(fig_dir).mkdir(parents=True, exist_ok=True)
    explorer.fig.savefig(Path(fig_dir) / "explorer.png", metadata={"Software": None})
