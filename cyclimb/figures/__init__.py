"""Figures of the compendium: the figure registry and the one figure style.

- `cyclimb.figures.registry`: ``data/figures.csv``, one row per figure part of
  thesis chapter 4 (plus ``fig3_01``), loaded and validated; `figures_for` a
  notebook, and `write_index` for ``figures/index.csv``.
- `cyclimb.figures.validation_figures`: the validation notebook's whole figures (fig8_01,
  Figs 4.66-4.71 and its two plots), each returned as a Figure; the other notebooks'
  multi-panel figures are in `cyclimb.figures.uncertainty` and `cyclimb.figures.subjects`.
- `cyclimb.figures.linkage`: the stick figure of the five-bar linkage and the joint-moment
  curves; `cyclimb.figures.explorer`: the explorer's figure, built once and redrawn in
  layers for each control change; `cyclimb.figures.animation`: its one-revolution frames.
- `cyclimb.figures.style`: `save_figure` (byte-stable ``<id>.png``, and ``.pdf`` if asked),
  `crank_angle_axis`, and the placeholders `not_reachable_panel` and
  `pending_panel` that make a figure say on its face why it carries no curve.

The look comes from the packaged style file: ``plt.style.use("cyclimb.figures.paper")``.
Plot functions take ``ax`` and a result, return ``ax``, and never set rcParams
(STYLE.md section 6).
"""

from .registry import (
    FigureRegistryError,
    FigureSpec,
    UnknownFigureError,
    figure_ids,
    figures_by_notebook,
    figures_for,
    format_parameters,
    get_figure,
    load_registry,
    write_index,
)
from .style import crank_angle_axis, not_reachable_panel, pending_panel, save_figure

__all__ = [
    "FigureRegistryError",
    "FigureSpec",
    "UnknownFigureError",
    "crank_angle_axis",
    "figure_ids",
    "figures_by_notebook",
    "figures_for",
    "format_parameters",
    "get_figure",
    "load_registry",
    "not_reachable_panel",
    "pending_panel",
    "save_figure",
    "write_index",
]
