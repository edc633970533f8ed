"""The explorer's controls: ipywidgets sliders and dropdowns bound to the view and figure.

:class:`Explorer` holds the controls' :class:`~cyclimb.app.explore_view.State`; each
control change recomputes the :class:`~cyclimb.app.explore_view.View`
(:func:`~cyclimb.app.explore_view.update`) and moves the artists of one
:class:`~cyclimb.figures.explorer.ExplorerFigure`, whose image the widget shows.
"""

from __future__ import annotations

import time
from dataclasses import replace

import numpy as np

from cyclimb.model.params import MODELS, OPTION_CHOICES

from .explore_view import MODEL_WORDS, OPTION_WORDS, SLIDERS, State, View, option_choices, update


class Explorer:
    """ipywidgets controls bound to :func:`~cyclimb.app.explore_view.update` and the figure.

    ``Explorer(state).widget()`` returns the box to display in Jupyter; every change of a
    control calls :meth:`set`, which recomputes the view and redraws the figure in place.

    Attributes
    ----------
    state : State
    view : View
    figure : ExplorerFigure
    fig, axes
        ``figure.fig`` and ``figure.axes``.
    last_seconds : float
        Wall time [s] of the last :meth:`set` (update, artists and, if rendered, the image).
    """

    def __init__(self, state: State | None = None):
        from cyclimb.figures.explorer import ExplorerFigure

        self.state = state or State()
        self.view = update(self.state)
        self.figure = ExplorerFigure(self.view)
        self.fig, self.axes = self.figure.fig, self.figure.axes
        self.last_seconds = float("nan")
        self.image: bytes | None = None

    def set(self, *, render=True, **changes) -> View:
        """Apply control values (option names, 'model', or State fields) and redraw.

        An option's value ``"default"`` means the model's own. ``render=False`` moves the
        artists but does not draw the image (saving the figure draws it anyway).
        """
        t0 = time.perf_counter()
        opt = {k: (None if v == "default" else v) for k, v in changes.items()
               if k in OPTION_CHOICES}
        rest = {k: v for k, v in changes.items() if k not in OPTION_CHOICES}
        new_opts = replace(self.state.options, **opt) if opt else self.state.options
        self.state = replace(self.state, options=new_opts, **rest)
        self.view = update(self.state)
        self.figure.show(self.view)
        if render:
            self.image = self.figure.png()
        self.last_seconds = time.perf_counter() - t0
        return self.view

    def time_changes(self, name, values, *, render=True) -> np.ndarray:
        """Wall time [s] of :meth:`set` for each value of control ``name``."""
        out = []
        for v in values:
            self.set(render=render, **{name: float(v) if name in SLIDERS else v})
            out.append(self.last_seconds)
        return np.asarray(out)

    def widget(self):
        """The controls and the figure (an image of it) as one ipywidgets box."""
        import html

        import ipywidgets as w

        controls = {}
        for name, (lo, hi, step, desc) in SLIDERS.items():
            controls[name] = w.FloatSlider(value=getattr(self.state, name), min=lo, max=hi,
                                           step=step, description=desc, tooltip=name,
                                           continuous_update=False,
                                           style={"description_width": "initial"})
        controls["model"] = w.Dropdown(options=[(MODEL_WORDS[m], m) for m in MODELS],
                                       value=self.state.model, description="model",
                                       tooltip="model", style={"description_width": "initial"})
        for name in OPTION_CHOICES:
            controls[name] = w.Dropdown(options=option_choices(name), value="default",
                                        description=OPTION_WORDS[name], tooltip=name,
                                        style={"description_width": "initial"})
        image = w.Image(format="png")
        label = w.HTML()

        def show(_=None):
            self.set(**{k: c.value for k, c in controls.items()})
            image.value = self.image
            label.value = (f"{html.escape(self.view.describe())} "
                           f"(update and redraw {1000 * self.last_seconds:.0f} ms)")

        for c in controls.values():
            c.observe(show, names="value")
        show()
        return w.VBox([w.HBox([w.VBox(list(controls.values())[:6]),
                               w.VBox(list(controls.values())[6:])]), label, image])


def has_frontend() -> bool:
    """True inside a Jupyter kernel (a frontend may show widgets), False in a script."""
    try:
        from IPython import get_ipython
    except ImportError:
        return False
    shell = get_ipython()
    return shell is not None and type(shell).__name__ == "ZMQInteractiveShell"


__all__ = ["Explorer", "has_frontend"]
