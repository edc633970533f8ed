"""The one-revolution GIF: `save_gif` writes the frames FuncAnimation.save would, byte for
byte, and renders each frame once."""

from dataclasses import replace

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from cyclimb import model as model_mod  # noqa: E402
from cyclimb.app import explore_view as ev  # noqa: E402
from cyclimb.figures.animation import revolution_frames, save_gif  # noqa: E402

N = 4


def _frames(state):
    view = ev.update(state)
    q1, pts = ev.revolution_points(state, N, open_frames=True)
    result = model_mod.solve(state.rpm, state.accel, state.saddle_pct, state.mu,
                             model=state.model, options=view.options,
                             rider=ev.rider_of(state), n_angles=N)
    return revolution_frames(state, q1, pts, result, None, limb_length_m=view.limb_length_m)


def test_save_gif_matches_funcanimation_and_renders_each_frame_once(tmp_path):
    """Printed model at 75 %: the loop closes at some frames and not at others, so both the
    moved and the redrawn frames are compared."""
    from matplotlib.animation import FuncAnimation, PillowWriter

    state = replace(ev.State(), model="printed")
    with plt.style.context("cyclimb.figures.paper"):
        fig, frame, n = _frames(state)
        renders = []
        fig.canvas.mpl_connect("draw_event", lambda event: renders.append(event))
        save_gif(fig, frame, n, tmp_path / "new.gif", fps=12, dpi=40)
        assert n == N and len(renders) == N
        plt.close(fig)
        fig, frame, n = _frames(state)
        FuncAnimation(fig, frame, frames=n, blit=False, repeat=False).save(
            tmp_path / "old.gif", writer=PillowWriter(fps=12), dpi=40)
        plt.close(fig)
    assert (tmp_path / "new.gif").read_bytes() == (tmp_path / "old.gif").read_bytes()
