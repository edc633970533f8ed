"""The two figures the report leads with (tables -> axes; no thesis figure numbers).

- `plot_headline`: Fig 4.36 (average |M| against crank speed) for every model on shared
  axes, with the crank speeds at which the thesis says the knee and the hip cross the
  ankle (section 4.5: 50 and 64 rpm) marked, so a reader sees at once whether they do.
- `plot_linkage_diagram`: the five-bar linkage of section 3.1 (Fig 3.4, after Hull &
  Jorge 1985) at one crank angle, each segment and angle labelled with its thesis symbol.

Both take axes and tables (or points) computed upstream and return the axes; neither
solves anything (``cyclimb.app.pipeline report-figures`` computes the inputs).
"""

from __future__ import annotations

import textwrap

import numpy as np
import pandas as pd

from .style import legend_outside, model_name


def saddle_words(thesis_pct: float, computed_pct: float | None = None) -> str:
    """The height a curve was computed at, in words: ``"saddle 75 %"``, or where the
    thesis height could not close the linkage ``"saddle 99.4 %, the nearest the linkage
    reaches to 100 %"``."""
    if computed_pct is None or np.isclose(computed_pct, thesis_pct):
        return f"saddle {thesis_pct:g} %"
    return (f"saddle {computed_pct:g} %, the nearest the linkage reaches to "
            f"{thesis_pct:g} %")


JOINT_COLOR = {"ankle": "C0", "knee": "C1", "hip": "C2"}


def plot_headline(axes, averages: dict[str, pd.DataFrame], *, claimed: dict[str, float],
                  saddle: dict[str, float], computed: dict[str, float] | None = None):
    """Average |M| of each joint against crank speed, one panel per model.

    Parameters
    ----------
    axes : sequence of Axes, one per model (shared y axis recommended)
    averages : dict of str to DataFrame
        Model -> rows of ``results/sweeps/<model>/averages.csv`` at one saddle height,
        acceleration and friction (columns ``cadence_rpm``, ``<joint>_mean_abs_Nm``).
    claimed : dict of str to float
        Joint -> the crank speed [rpm] at which the thesis says it crosses the ankle
        (from the claims ledger, ``data/claims.csv`` C4.5-02, C4.5-03).
    saddle : dict of str to float
        Model -> the thesis saddle height [%] of its rows.
    computed : dict of str to float, optional
        Model -> the height [%] its rows were computed at (``saddle_computed_pct``); the
        panel title names it (`saddle_words`). Default: the thesis height.
    """
    computed = computed or {}
    for ax, (model, rows) in zip(axes, averages.items(), strict=True):
        rows = rows.sort_values("cadence_rpm")
        for joint, color in JOINT_COLOR.items():
            ax.plot(rows["cadence_rpm"], rows[f"{joint}_mean_abs_Nm"], color=color,
                    label=f"{joint.capitalize()}")
        for joint, rpm in claimed.items():
            ax.axvline(rpm, color=JOINT_COLOR.get(joint, "0.3"), ls=":", lw=1.0,
                       label=f"thesis: {joint} crosses ankle at {rpm:g} rpm")
        words = saddle_words(saddle[model], computed.get(model))
        ax.set_title(textwrap.fill(f"{model_name(model).capitalize()}, {words}", width=28),
                     fontsize="small")
        ax.set_xlabel("Crank speed [rpm]")
    axes[0].set_ylabel("Average |joint moment| [N m]")
    legend_outside(axes[-1], title="Fig 4.36, 0 m/s$^2$", fontsize="small",
                   title_fontsize="small")
    return axes


def _label(ax, xy, text, *, offset=(4, 4), ha="left", va="baseline"):
    ax.annotate(text, xy, xytext=offset, textcoords="offset points", fontsize="medium",
                ha=ha, va=va)


def _arc(ax, centre, r, start_deg, end_deg, text):
    t = np.radians(np.linspace(start_deg, end_deg, 30))
    ax.plot(centre[0] + r * np.cos(t), centre[1] + r * np.sin(t), color="0.35", lw=0.6)
    mid = np.radians((start_deg + end_deg) / 2)
    ax.annotate(text, (centre[0] + 1.45 * r * np.cos(mid), centre[1] + 1.45 * r * np.sin(mid)),
                ha="center", va="center", fontsize="medium")


def plot_linkage_diagram(ax, points: pd.DataFrame, *, angles_deg: dict[str, float]):
    """The five-bar linkage at one crank angle with the symbols of thesis section 3.1.

    Parameters
    ----------
    ax : Axes
    points : DataFrame
        Index ``O, P, A, K, H`` (crank axis, pedal, ankle, knee, hip), columns ``x_m``,
        ``y_m`` [m] in the bicycle frame (origin at the crank axis, y up).
    angles_deg : dict of str to float
        ``q1`` (crank, clockwise from +y), ``phi_f`` (direction pedal -> ankle from +x),
        ``q2_reference`` (the direction q2 is measured from: 0 horizontal, 90 vertical),
        ``theta1`` (shank) and ``theta2`` (thigh), from the horizontal [deg].
    """
    xy = {k: points.loc[k, ["x_m", "y_m"]].to_numpy(float) for k in "OPAKH"}
    segments = [("O", "P", "$l_c$ (crank)", "0.4"), ("P", "A", "$l_f$ (foot)", "C1"),
                ("A", "K", "$l_s$ (shank)", "C0"), ("K", "H", "$l_t$ (thigh)", "C3")]
    centre = np.mean(list(xy.values()), axis=0)
    for a, b, text, color in segments:
        (x0, y0), (x1, y1) = xy[a], xy[b]
        ax.plot([x0, x1], [y0, y1], color=color, lw=2.5, solid_capstyle="round")
        mid = np.array([(x0 + x1) / 2, (y0 + y1) / 2])
        normal = np.array([y0 - y1, x1 - x0]) / np.hypot(x1 - x0, y1 - y0)
        if np.dot(normal, mid - centre) < 0:  # label on the side away from the linkage
            normal = -normal
        _label(ax, mid, text, offset=tuple(16 * normal), ha="left" if normal[0] >= 0
               else "right", va="center")
    names = {"O": ("O crank axis", (-6, -14), "right"), "P": ("P pedal", (8, -4), "left"),
             "A": ("A ankle", (-8, 0), "right"), "K": ("K knee", (8, -12), "left"),
             "H": ("H hip", (8, 0), "left")}
    for k, (x, y) in xy.items():
        ax.plot(x, y, "o", color="k", ms=4, zorder=3)
        text, off, ha = names[k]
        _label(ax, (x, y), text, offset=off, ha=ha)
    o, h = xy["O"], xy["H"]
    ax.plot([o[0], h[0]], [o[1], o[1]], color="0.5", ls="--", lw=0.8)
    ax.plot([h[0], h[0]], [o[1], h[1]], color="0.5", ls="--", lw=0.8)
    _label(ax, (o[0] + 0.8 * (h[0] - o[0]), o[1]), "$l_x$", offset=(0, -14), ha="center")
    _label(ax, (h[0], o[1] + 0.8 * (h[1] - o[1])), "$l_y$", offset=(-5, 0), ha="right")
    lc = float(np.hypot(*(xy["P"] - o)))
    ax.plot([o[0], o[0]], [o[1], o[1] + 0.7 * lc], color="0.5", ls=":", lw=0.8)
    _arc(ax, o, 0.45 * lc, 90 - angles_deg["q1"], 90, "$q_1$")
    arcs = (("P", "$q_2$", angles_deg.get("q2_reference", 0.0), angles_deg["phi_f"]),
            ("A", r"$\theta_1$", 0.0, angles_deg["theta1"]),
            ("K", r"$\theta_2$", 0.0, angles_deg["theta2"]))
    for at, text, start, end in arcs:
        c = xy[at]
        ref = np.radians(start)
        ax.plot([c[0], c[0] + 0.6 * lc * np.cos(ref)], [c[1], c[1] + 0.6 * lc * np.sin(ref)],
                color="0.5", ls=":", lw=0.8)
        _arc(ax, c, 0.4 * lc, min(start, end), max(start, end), text)
    allx = [p[0] for p in xy.values()]
    ally = [p[1] for p in xy.values()]
    ax.set_xlim(min(allx) - 0.2, max(allx) + 0.2)  # room for the labels [m]
    ax.set_ylim(min(ally) - 0.08, max(ally) + 0.06)
    ax.set_aspect("equal")
    ax.set_xlabel("Horizontal position [m]")
    ax.set_ylabel("Vertical position [m]")
    return ax
