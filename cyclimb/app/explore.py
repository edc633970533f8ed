"""The interactive explorer behind ``notebooks/explore.py``, testable without a browser.

One name space for the notebook and the command line, over three modules with one job
each:

- :mod:`cyclimb.app.explore_view`: what the controls set (:class:`State`) and what that
  shows (:func:`update` gives a :class:`View`: moments over one revolution, the pose at
  the chosen crank angle), and the controls' words;
- :mod:`cyclimb.app.explore_widgets`: the ipywidgets controls (:class:`Explorer`) drawing
  one :class:`cyclimb.figures.explorer.ExplorerFigure`;
- :mod:`cyclimb.app.explore_animation`: the one-revolution GIF (:func:`write_animation`).

``python -m cyclimb.app.explore --out figures/animation/linkage_consistent.gif ...`` writes
the animation (:func:`cyclimb.app.explore_animation.main`).
"""

from __future__ import annotations

from cyclimb.figures.explorer import colour_name, figure_key

from .explore_animation import main, write_animation
from .explore_view import (
    MODEL_WORDS,
    OPTION_WORDS,
    SLIDERS,
    State,
    View,
    describe_options,
    option_choices,
    revolution_points,
    update,
)
from .explore_widgets import Explorer, has_frontend

__all__ = ["MODEL_WORDS", "OPTION_WORDS", "SLIDERS", "Explorer", "State", "View",
           "colour_name", "describe_options", "figure_key", "has_frontend", "main",
           "option_choices", "revolution_points", "update", "write_animation"]

if __name__ == "__main__":
    raise SystemExit(main())
