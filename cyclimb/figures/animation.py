"""The one-revolution animation of the explorer's figure: the stick figure turns with the
crank while the three moment curves trace alongside (drawn with
:mod:`cyclimb.figures.linkage`; written by :func:`cyclimb.app.explore_animation.write_animation`
through :func:`save_gif`).
"""

from __future__ import annotations

import numpy as np

from .linkage import JOINTS, explorer_figure, move_stick_figure, plot_moments, plot_stick_figure
from .style import not_reachable_panel


def revolution_frames(state, q1, pts, result, message, *, limb_length_m):
    """The frames of one revolution: the figure and a function that draws frame ``i`` on it.

    Parameters
    ----------
    state
        The explorer state (model, rpm, accel, saddle_pct) the titles name.
    q1 : ndarray, shape (n,)
        Crank angle of each frame [rad].
    pts : ndarray, shape (n, 5, 2)
        Joint positions O, P, A, K, H at each frame [m], NaN where the linkage cannot close
        (that frame says so in place of the stick figure).
    result : Result
        Moments at the same ``n`` crank angles.
    message : str or None
        If given, no moments (``q1``, ``pts`` and ``result`` may be None): a single frame
        saying ``message``.
    limb_length_m : float
        L = l_f + l_s + l_t [m], for the stick figure's fixed axis limits.

    Returns
    -------
    fig : Figure
    frame : callable
        ``frame(i)`` draws frame ``i`` (0 to ``n_frames - 1``, in order).
    n_frames : int
        ``len(q1)``, or 1 when ``message`` is given.
    """
    fig, axes = explorer_figure()
    # Lines of the last fully drawn frame (stick figure; each joint's curve and dot), moved
    # in place while the linkage stays closed; a frame after one where it did not close is
    # drawn anew.
    live = {}

    def title(deg):
        axes[0].set_title(f"{state.model} model: {deg:.0f} deg", fontsize="small")

    def redraw(i, deg, closed):
        for ax in axes:
            ax.clear()
        plot_stick_figure(axes[0], pts[i] if closed else None, limb_length_m=limb_length_m,
                          crank_radius_m=0.17,
                          message=f"the linkage (eq. 3.17) cannot close at {deg:.0f} deg "
                                  f"under the {state.model} model's options")
        title(deg)
        live.clear()
        if closed:
            live["stick"] = list(axes[0].lines)
        for ax, joint in zip(axes[1:], JOINTS, strict=True):
            plot_moments(ax, result, joint, components=False, upto=i)
            if joint != "hip":
                ax.set_xlabel("")
            (dot,) = ax.plot(deg, np.ravel(getattr(result, joint).total)[i], "o", color="C3",
                             ms=4)
            live[joint] = (ax.lines[0], dot)
        axes[1].set_title(f"{state.rpm:g} rpm, {state.accel:g} m/s^2, saddle "
                          f"{state.saddle_pct:g} %", fontsize="small")

    def frame(i):
        if message is not None:
            for ax in axes:
                ax.clear()
            not_reachable_panel(axes[0], message)
            for ax in axes[1:]:
                ax.set_axis_off()
            return []
        deg = np.degrees(q1[i])
        closed = bool(np.all(np.isfinite(pts[i])))
        if not (closed and "stick" in live):
            redraw(i, deg, closed)
            return []
        move_stick_figure(live["stick"], pts[i])
        title(deg)
        x = np.degrees(q1[: i + 1])
        for joint in JOINTS:
            curve, dot = live[joint]
            total = np.ravel(getattr(result, joint).total)
            curve.set_data(x, total[: i + 1])
            dot.set_data([deg], [total[i]])
        return []

    return fig, frame, 1 if message is not None else len(q1)


def save_gif(fig, frame, n_frames, path, *, fps, dpi):
    """Write frames ``frame(0)`` ... ``frame(n_frames - 1)`` of ``fig`` as an animated GIF
    (matplotlib's ``PillowWriter``) at ``dpi`` and ``fps`` frames per second.

    The same frames as ``FuncAnimation(fig, frame, frames=n_frames).save(path,
    writer=PillowWriter(fps=fps), dpi=dpi)``, byte for byte (including its first call of
    ``frame(0)`` before the frames are grabbed), with each frame rendered once: ``save``
    also redraws the whole figure on screen after every frame, which doubles the work.
    """
    from matplotlib.animation import PillowWriter

    writer = PillowWriter(fps=fps)
    with writer.saving(fig, path, dpi):
        frame(0)  # FuncAnimation's first draw, before the first grabbed frame
        for i in range(n_frames):
            frame(i)
            writer.grab_frame()
