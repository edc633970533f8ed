"""The animation of one revolution: ``python -m cyclimb.app.explore --out x.gif``.

:func:`write_animation` writes the stick figure turning with the crank while the three
moment curves trace alongside, as an animated GIF (the pipeline's
``figures/animation/linkage_<model>.gif``); :func:`main` is its command line.
"""

from __future__ import annotations

import argparse
import sys

import numpy as np

from cyclimb import io
from cyclimb import model as model_mod
from cyclimb.model import reach
from cyclimb.model.params import MODELS

from .explore_view import State, revolution_points, rider_of, update


def write_animation(state, path, *, n_frames=36, dpi=80, fps=12):
    """Write one revolution as an animated GIF (matplotlib PillowWriter), byte-stably.

    The stick figure turns with the crank while the three moment curves trace alongside.
    At a crank angle where the loop equation 3.17 cannot close (the printed model's
    equations still give moments there, eq. 3.44), that frame says so in place of the
    stick figure; only when there are no moments at all is there a single frame saying why.
    Fixed size, dpi and frame count, no metadata: the same inputs give the same bytes.
    Written under a temporary name and renamed.
    """
    import matplotlib.pyplot as plt
    from matplotlib.animation import FuncAnimation, PillowWriter

    from cyclimb.figures.linkage import (
        JOINTS,
        explorer_figure,
        move_stick_figure,
        plot_moments,
        plot_stick_figure,
    )
    from cyclimb.figures.style import not_reachable_panel

    view = update(state)
    try:
        if not view.reachable:
            raise reach.SaddleHeightUnreachable(view.message or "no result")
        q1, pts = revolution_points(state, n_frames, open_frames=True)
        result = model_mod.solve(state.rpm, state.accel, state.saddle_pct, state.mu,
                                 model=state.model, options=view.options,
                                 rider=rider_of(state), n_angles=n_frames)
        message = None
    except reach.SaddleHeightUnreachable as err:
        message = str(err)
    fig, axes = explorer_figure()
    # Lines of the last fully drawn frame (stick figure; each joint's curve and dot), moved
    # in place while the linkage stays closed: clearing and redrawing the axes for every
    # frame made new ticks each time and took most of the animation's time.
    live = {}

    def title(deg):
        axes[0].set_title(f"{state.model} model: {deg:.0f} deg", fontsize="small")

    def redraw(i, deg, closed):
        for ax in axes:
            ax.clear()
        plot_stick_figure(axes[0], pts[i] if closed else None, limb_length_m=view.limb_length_m,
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

    anim = FuncAnimation(fig, frame, frames=1 if message else n_frames, blit=False,
                         repeat=False)
    try:
        with io.atomic_path(path, parents=True) as tmp:
            anim.save(tmp, writer=PillowWriter(fps=fps), dpi=dpi)
    finally:
        plt.close(fig)
    return message


def main(argv=None) -> int:
    """``python -m cyclimb.app.explore --out x.gif``: write the one-revolution animation."""
    p = argparse.ArgumentParser(prog="python -m cyclimb.app.explore",
                                description="Animated linkage of one revolution (GIF).")
    p.add_argument("--out", required=True, help="output .gif path")
    p.add_argument("--model", choices=MODELS, default="consistent")
    p.add_argument("--rpm", type=float, default=State.rpm, help="crank speed [rpm]")
    p.add_argument("--accel", type=float, default=State.accel, help="acceleration [m/s^2]")
    p.add_argument("--saddle", type=float, default=State.saddle_pct,
                   help="saddle height [%% of L]")
    p.add_argument("--frames", type=int, default=36, help="frames per revolution")
    p.add_argument("--dpi", type=int, default=80, help="resolution [dots per inch]")
    p.add_argument("--fps", type=int, default=12, help="frames per second")
    args = p.parse_args(argv)
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    plt.style.use("cyclimb.figures.paper")
    state = State(rpm=args.rpm, accel=args.accel, saddle_pct=args.saddle, model=args.model)
    try:
        write_animation(state, args.out, n_frames=args.frames, dpi=args.dpi, fps=args.fps)
    except ValueError as err:
        print(f"cyclimb.app.explore: error: {err}", file=sys.stderr)
        return 2
    return 0


__all__ = ["main", "write_animation"]
