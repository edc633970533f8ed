"""The explorer's figure, built once and redrawn in layers: stick figure on the left,
ankle, knee and hip moments on the right (:mod:`cyclimb.figures.linkage` draws them).

:class:`ExplorerFigure` draws a view's artists once (:func:`~cyclimb.figures.linkage.
draw_explorer`) and shows each later view by moving them
(:func:`~cyclimb.figures.linkage.refresh_explorer`). Its screen image is kept in three
layers of the Agg canvas, each a saved copy of the pixels below it, so that a change
renders only what it moved:

- the still layer: everything that no view changes (axes frames of the moment curves'
  crank-angle axes with their tick labels, the legend);
- the scale layers: the stick figure's x and y axes with the crank circle and its frame
  (redrawn when the limb length, and with it the axes' limits, changes), then each
  moment axes' y axis and zero line (redrawn when a y limit changes);
- the moving layer: curves, crank-angle marker, stick figure, moment axes' frames and
  the titles (redrawn for every change).

Text is most of matplotlib's drawing time; a crank-angle change draws two titles, a
speed change adds the moment axes' y tick labels. A saved file (``savefig``) is drawn
whole, as without layers: the same figure, the same bytes. On screen the moment axes'
zero line is drawn above the crank-angle grid lines instead of below (the still layer
holds the grid), a few pixels where they cross.
"""

from __future__ import annotations

import numpy as np

from .linkage import SEGMENTS, draw_explorer, explorer_figure, refresh_explorer, refreshable

#: Layers, from the bottom: "still" (a full draw), "stick" (the stick figure's axes),
#: "moments" (the moment axes' y axes), "moving" (every change).
LAYERS = ("still", "stick", "moments", "moving")


class ExplorerFigure:
    """The explorer's Matplotlib figure for successive views, with layered screen redraws.

    Parameters
    ----------
    view : View
        The first view (:class:`cyclimb.app.explore_view.View`).

    Attributes
    ----------
    fig : Figure
        The figure (Agg canvas, not registered with pyplot).
    axes : list of Axes
        Stick figure, ankle, knee, hip.
    lines : list of list of Line2D or None
        Each axes' lines as drawn (None while the view has no curves or stick figure).
    redrawn : str
        The lowest layer the last :meth:`render` redrew (one of :data:`LAYERS`).
    """

    def __init__(self, view):
        import matplotlib.pyplot as plt
        from matplotlib.backends.backend_agg import FigureCanvasAgg

        self.fig, self.axes = explorer_figure()
        # Shown as an image (or saved): a figure left open in pyplot would be drawn a second
        # time below the widget by the inline backend at the end of the cell.
        plt.close(self.fig)
        FigureCanvasAgg(self.fig)
        self.lines = None
        self.redrawn = "still"
        self._pending = "still"
        self._saved = {}
        self.show(view)

    def show(self, view) -> None:
        """Set the artists for ``view``: move them if both views have curves and a stick
        figure, else clear the axes and draw them anew."""
        if self.lines is not None and refreshable(view):
            before = self._limits()
            refresh_explorer(self.axes, view, self.lines)
            after = self._limits()
            if before[0] != after[0]:
                self._mark("stick")
            elif before[1:] != after[1:]:
                self._mark("moments")
            else:
                self._mark("moving")
        else:
            self._set_animated(False)
            self.lines = draw_explorer(self.axes, view)
            self._mark("still")
        self.view = view

    def render(self) -> np.ndarray:
        """Draw what changed since the last render onto the canvas; returns its RGBA
        pixels, shape (height, width, 4), a view of the canvas buffer."""
        canvas = self.fig.canvas
        level = LAYERS.index(self._pending)
        if self.lines is None:
            self._set_animated(False)
            canvas.draw()
            self.redrawn = self._pending = "still"
            self._saved.clear()
            return np.asarray(canvas.buffer_rgba())
        layers = self._layers()
        if level == 0 or any(name not in self._saved for name in LAYERS[:level]):
            level = 0
            self._set_animated(True)
            canvas.draw()
            self._saved = {"still": canvas.copy_from_bbox(self.fig.bbox)}
        else:
            canvas.restore_region(self._saved[LAYERS[level - 1]])
        renderer = canvas.get_renderer()
        for name in LAYERS[max(level, 1):]:
            for artist in layers[name]:
                artist.draw(renderer)
            if name != "moving":
                self._saved[name] = canvas.copy_from_bbox(self.fig.bbox)
        self.redrawn = LAYERS[level]
        self._pending = "moving"
        return np.asarray(canvas.buffer_rgba())

    def png(self, *, compress_level: int = 1) -> bytes:
        """The figure as shown on screen (:meth:`render`), PNG bytes."""
        import io

        from PIL import Image

        buf = io.BytesIO()
        rgb = Image.fromarray(self.render()).convert("RGB")  # the figure is opaque
        rgb.save(buf, format="png", compress_level=compress_level)
        return buf.getvalue()

    def _mark(self, layer: str) -> None:
        self._pending = LAYERS[min(LAYERS.index(layer), LAYERS.index(self._pending))]

    def _limits(self):
        return [(ax.get_xlim(), ax.get_ylim()) for ax in self.axes]

    def _layers(self):
        """The artists of each layer above the still one, in drawing order (within an axes
        by z-order as Axes.draw sorts them; axes in figure order)."""
        stick_ax, *moment_axes = self.axes
        stick = self.lines[0]
        layers = {
            "stick": _in_order(stick_ax, [stick_ax.xaxis, stick_ax.yaxis, stick[0],
                                          *stick_ax.spines.values()]),
            "moments": [a for ax, lines in zip(moment_axes, self.lines[1:], strict=True)
                        for a in _in_order(ax, [lines[-1], ax.yaxis])],
            "moving": _in_order(stick_ax, [*stick[1:], stick_ax.title]),
        }
        for ax, lines in zip(moment_axes, self.lines[1:], strict=True):
            layers["moving"] += _in_order(ax, [*lines[:-1], *ax.spines.values(), ax.title])
        return layers

    def _set_animated(self, on: bool) -> None:
        """Leave the layers above the still one out of a screen draw (``on``) or not."""
        for ax in self.axes:
            for artist in (ax.xaxis, ax.yaxis, ax.title, *ax.spines.values(), *ax.lines):
                artist.set_animated(False)
        if on:
            for artists in self._layers().values():
                for artist in artists:
                    artist.set_animated(True)


def _in_order(ax, artists):
    """``artists`` of ``ax`` in the order ``Axes.draw`` draws them (stable by z-order over
    the axes' children)."""
    rank = {id(a): i for i, a in enumerate(ax.get_children())}
    return sorted(artists, key=lambda a: (a.get_zorder(), rank[id(a)]))


#: How the figure key names a matplotlib colour (hue bands [deg], from HSV).
_HUE_NAMES = ((15, "red"), (45, "orange"), (70, "yellow"), (170, "green"), (260, "blue"),
              (330, "purple"), (360, "red"))


def colour_name(color) -> str:
    """Plain name of a matplotlib colour: grey or black for unsaturated ones, else its hue."""
    import colorsys

    from matplotlib.colors import to_rgb

    h, s, v = colorsys.rgb_to_hsv(*to_rgb(color))
    if s < 0.2:
        return "black" if v < 0.2 else "grey"
    deg = 360 * h
    return next(name for top, name in _HUE_NAMES if deg < top)


def figure_key() -> str:
    """The explorer's figure in words, colours named from the colours drawn."""
    from matplotlib.colors import to_rgb

    segs = ", ".join(f"{name} ({colour_name(to_rgb(c))})" for name, _, _, c in SEGMENTS)
    return (f"**Explorer.** Left: the leg and crank at the chosen crank angle: {segs}; the "
            "cross is the crank axis, the square the hip, the dots the pedal, ankle and knee. "
            "Right: ankle, knee and hip moments over one revolution, the total in black and "
            "its parts as the legend below names them (crank torque, vertical and horizontal "
            "pedal load, the joint below); the grey vertical line is the crank angle of the "
            "figure on the left.")
