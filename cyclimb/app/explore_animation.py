"""The animation of one revolution: ``python -m cyclimb.app.explore --out x.gif``.

:func:`write_animation` solves the revolution and writes the frames of
:func:`cyclimb.figures.animation.revolution_frames` (the stick figure turning with the
crank while the three moment curves trace alongside) as an animated GIF (the pipeline's
``figures/animation/linkage_<model>.gif``); :func:`main` is its command line.
"""

from __future__ import annotations

import argparse
import sys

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

    from cyclimb.figures.animation import revolution_frames, save_gif

    view = update(state)
    q1 = pts = result = None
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
    fig, frame, n = revolution_frames(state, q1, pts, result, message,
                                      limb_length_m=view.limb_length_m)
    try:
        with io.atomic_path(path, parents=True) as tmp:
            save_gif(fig, frame, n, tmp, fps=fps, dpi=dpi)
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
