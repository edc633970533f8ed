"""Layer 4, figures of the compendium: tables to axes, one figure registry and one style.

The look comes from the packaged style file: ``plt.style.use("cyclimb.figures.paper")``.
Plot functions take ``ax`` and a result, return ``ax``, and never set rcParams
(STYLE.md section 6).

Modules
-------
- :mod:`~cyclimb.figures.registry`: ``data/figures.csv``, one row per figure part of
  thesis chapter 4 (plus ``fig3_01``), loaded and validated; `figures_for` a
  notebook, and `write_index` for ``figures/index.csv``.
- :mod:`~cyclimb.figures.style`: `save_figure` (byte-stable ``<id>.png``, and ``.pdf`` if
  asked), `crank_angle_axis`, and the placeholders `not_reachable_panel` and
  `pending_panel` that make a figure say on its face why it carries no curve.
- :mod:`~cyclimb.figures.chapter4`: Figures 4.1-4.65 from the sweep tables.
- :mod:`~cyclimb.figures.overlay`: both models on the same axes.
- :mod:`~cyclimb.figures.claimed`: the thesis's claimed features, marked on its figures.
- :mod:`~cyclimb.figures.validation`: Figures 4.66-4.71 and the validation plots.
- :mod:`~cyclimb.figures.validation_figures`: the validation notebook's whole figures
  (fig8_01, Figs 4.66-4.71 and its two plots), each returned as a Figure.
- :mod:`~cyclimb.figures.subjects`: the subjects' responses across saddle heights.
- :mod:`~cyclimb.figures.uncertainty`: the uncertainty and sensitivity figures.
- :mod:`~cyclimb.figures.linkage`: the stick figure of the linkage and moment curves.
- :mod:`~cyclimb.figures.explorer`: the explorer's figure, built once and redrawn in layers.
- :mod:`~cyclimb.figures.animation`: the explorer figure's one-revolution frames.
- :mod:`~cyclimb.figures.fit`: the one-page summary of ``cyclimb fit``.
- :mod:`~cyclimb.figures.report_figures`: the two figures the report leads with.

May import: :mod:`cyclimb.evidence`, :mod:`cyclimb.io`. Never the model or a study: figures
draw tables.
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
