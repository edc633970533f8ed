"""Stick figure of the five-bar linkage and joint-moment curves: the explorer's axes
(:mod:`cyclimb.figures.explorer`) and the frames of the one-revolution animation
(:func:`cyclimb.app.explore_animation.write_animation`).

The stick figure joins the crank axis O, pedal P, ankle A, knee K and hip Hp of
:func:`cyclimb.model.kinematics.linkage` (eq. 3.17): crank O-P (l_c), foot P-A (l_f), shank A-K
(l_s), thigh K-Hp (l_t). For the printed model the positions come from the same loop
equation with the printed model's options (foot angle from the horizontal, minus knee
branch): the printed angle equations do not close the loop (erratum E-3.26).

Plot functions take ``ax`` and a view, return ``ax``, and never set rcParams (STYLE.md
section 6). An unreachable configuration gets a ``not_reachable_panel``, never a broken
linkage.
"""

from __future__ import annotations

import numpy as np

from .style import crank_angle_axis, not_reachable_panel

JOINTS = ("ankle", "knee", "hip")
SEGMENTS = (("crank", 0, 1, "0.3"), ("foot", 1, 2, "C2"), ("shank", 2, 3, "C0"),
            ("thigh", 3, 4, "C3"))
COMPONENTS = (("torque", "torque", ":"), ("vertical", "vertical", "--"),
              ("horizontal", "horizontal", "-."), ("distal", "distal joint", (0, (1, 3))))


def _limits(ax, L):
    ax.set_xlim(-0.45 * L, 0.65 * L)
    ax.set_ylim(-0.3 * L, 1.15 * L)
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    return ax


def plot_stick_figure(ax, points, *, limb_length_m, message=None, crank_radius_m=None):
    """Draw crank, foot, shank and thigh from ``points`` (O, P, A, K, Hp; (5, 2) [m]).

    If ``points`` is None, the axes say ``message`` instead (no linkage is drawn).
    """
    if points is None:
        return not_reachable_panel(ax, message or "the linkage cannot close")
    if crank_radius_m is not None:
        t = np.linspace(0.0, 2 * np.pi, 73)
        ax.plot(crank_radius_m * np.cos(t), crank_radius_m * np.sin(t), color="0.8", lw=0.6)
    for name, i, j, color in SEGMENTS:
        ax.plot(points[[i, j], 0], points[[i, j], 1], color=color, lw=2.0, label=name,
                solid_capstyle="round")
    ax.plot(points[1:4, 0], points[1:4, 1], "o", color="k", ms=3)
    ax.plot(*points[0], "+", color="k", ms=8, mew=1.2)
    ax.plot(*points[4], "s", color="k", ms=4)
    return _limits(ax, limb_length_m)


def moment_limits(m):
    """y limits [N m] of one joint's moment axes: its total and parts, 5 % padding."""
    fields = ("total", "torque", "vertical", "horizontal", "distal")
    lo = np.nanmin([np.nanmin(getattr(m, f)) for f in fields])
    hi = np.nanmax([np.nanmax(getattr(m, f)) for f in fields])
    pad = 0.05 * (hi - lo) if hi > lo else 1.0
    return lo - pad, hi + pad


def plot_moments(ax, result, joint, *, components=True, upto=None, marker_deg=None):
    """Moment of ``joint`` [N m] over crank angle, with its components (Figures 4.xb).

    ``upto`` (an index) draws the curves only up to that crank angle (animation);
    ``marker_deg`` draws a vertical line at the chosen crank angle.
    """
    m = getattr(result, joint)
    x = np.append(result.crank_angle_deg, 360.0)

    def closed(y):
        y = np.ravel(y)
        return np.append(y, y[0])

    n = len(x) if upto is None else upto + 1
    ax.plot(x[:n], closed(m.total)[:n], color="k", lw=1.5, label="total")
    if components:
        for field, label, ls in COMPONENTS:
            if field == "distal" and joint == "ankle":
                continue
            ax.plot(x[:n], closed(getattr(m, field))[:n], lw=0.9, ls=ls, label=label)
    ax.set_ylim(*moment_limits(m))
    if marker_deg is not None:
        ax.axvline(marker_deg, color="0.5", lw=0.8)
    ax.axhline(0.0, color="0.85", lw=0.6, zorder=0)
    ax.set_ylabel(f"{joint} [N m]")
    return crank_angle_axis(ax)


def explorer_figure():
    """The explorer's figure: stick figure on the left, ankle/knee/hip on the right."""
    import matplotlib.pyplot as plt

    fig = plt.figure(figsize=(7.0, 4.6), dpi=100)
    gs = fig.add_gridspec(3, 2, width_ratios=(1.0, 1.4), left=0.1, right=0.98, bottom=0.17,
                          top=0.93, wspace=0.28, hspace=0.35)
    axes = [fig.add_subplot(gs[:, 0])] + [fig.add_subplot(gs[i, 1]) for i in range(3)]
    return fig, axes


def explorer_titles(state):
    """The stick figure's and the moment curves' titles for an explorer state."""
    return (f"{state.model}, crank {state.crank_angle_deg:g} deg",
            f"{state.rpm:g} rpm, {state.accel:g} m/s^2, saddle {state.saddle_pct:g} %, "
            f"H {state.height:g} m, M {state.mass:g} kg")


def draw_explorer(axes, view):
    """Draw the explorer's four axes from an :class:`~cyclimb.app.explore_view.View`,
    clearing them first.

    Returns the line artists of each axes (for :func:`refresh_explorer`), or None when
    the view has no curves or no stick figure (a message is drawn instead).
    """
    s = view.state
    title0, title1 = explorer_titles(s)
    for ax in axes:
        ax.clear()
        ax.set_aspect("auto")  # clear() keeps the stick figure's equal aspect
    plot_stick_figure(axes[0], view.points, limb_length_m=view.limb_length_m or 1.0,
                      message=view.stick_message, crank_radius_m=0.17)
    axes[0].set_title(title0, fontsize="small")
    for ax, joint in zip(axes[1:], JOINTS, strict=True):
        if view.reachable:
            plot_moments(ax, view.result, joint, marker_deg=s.crank_angle_deg)
        elif joint == "knee":
            not_reachable_panel(ax, view.message or "no result")
            ax.set_axis_off()
        else:
            ax.set_axis_off()
        if joint != "hip":
            ax.set_xlabel("")
    fig = axes[0].figure
    for legend in list(fig.legends):
        legend.remove()
    if view.reachable:
        handles, labels = axes[2].get_legend_handles_labels()
        fig.legend(handles, labels, loc="lower center", ncol=5, fontsize="x-small")
    axes[1].set_title(title1, fontsize="small")
    ok = view.reachable and view.points is not None
    return [list(ax.lines) for ax in axes] if ok else None


def refreshable(view) -> bool:
    """Whether :func:`refresh_explorer` can show ``view`` (it has curves and a stick figure)."""
    return view.reachable and view.points is not None


def refresh_explorer(axes, view, lines):
    """Show ``view`` by moving the lines that :func:`draw_explorer` returned (``lines``)
    and setting limits and titles; no artist is made or removed.

    The figure is the one :func:`draw_explorer` would draw for ``view``; ``view`` must be
    :func:`refreshable`.
    """
    move_stick_figure(lines[0], view.points)
    _limits(axes[0], view.limb_length_m)
    res = view.result
    for ax, joint_lines, joint in zip(axes[1:], lines[1:], JOINTS, strict=True):
        m = getattr(res, joint)
        fields = ["total"] + [f for f, _, _ in COMPONENTS if not (f == "distal" and
                                                                   joint == "ankle")]
        for line, f in zip(joint_lines, fields, strict=False):
            y = np.ravel(getattr(m, f))
            line.set_ydata(np.append(y, y[0]))
        joint_lines[len(fields)].set_xdata([view.state.crank_angle_deg] * 2)
        ax.set_ylim(*moment_limits(m))
    title0, title1 = explorer_titles(view.state)
    axes[0].set_title(title0, fontsize="small")
    axes[1].set_title(title1, fontsize="small")
    return lines


def move_stick_figure(lines, points):
    """Move a stick figure drawn by `plot_stick_figure` (with the crank circle; ``lines`` are
    its axes' lines in drawing order) to ``points`` (O, P, A, K, Hp; (5, 2) [m]), in place."""
    for k, (_, i, j, _c) in enumerate(SEGMENTS):
        lines[k + 1].set_data(points[[i, j], 0], points[[i, j], 1])
    lines[5].set_data(points[1:4, 0], points[1:4, 1])
    lines[7].set_data([points[4, 0]], [points[4, 1]])
