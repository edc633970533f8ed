"""The animation step: the linkage over one revolution as a GIF
(:func:`cyclimb.app.explore_animation.write_animation`)."""

from __future__ import annotations

from cyclimb.app.explore_animation import write_animation
from cyclimb.app.explore_view import State


def animation(settings, inputs, outputs) -> None:
    """``frames`` frames of model ``model`` at ``rpm`` [rpm], ``accel_m_s2`` [m/s^2] and
    ``saddle_pct`` [%], at ``dpi`` and ``fps`` frames per second."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    plt.style.use("cyclimb.figures.paper")
    state = State(rpm=float(settings["rpm"]), accel=float(settings["accel_m_s2"]),
                  saddle_pct=float(settings["saddle_pct"]), model=settings["model"])
    write_animation(state, outputs["gif"], n_frames=int(settings["frames"]),
                    dpi=int(settings["dpi"]), fps=int(settings["fps"]))
