"""Whole figures of the validation notebook (thesis section 4.10), each a matplotlib Figure.

The panels are drawn by :mod:`cyclimb.figures.validation`; here they are laid out:

- :func:`optimum_cadence_figure`: fig8_01, the cadence of least knee, hip and summed
  average against the modelled leg's mean crank power, three panels;
- :func:`registered_figure`: one of Figs 4.66-4.71 on its own axes, with its status;
- :func:`make_figures`: every registered figure of the notebook, saved, with the status
  table ``figure, status`` for ``figures/index.csv``;
- :func:`constant_power_figure` and :func:`measured_loads_figure`: the two validation
  plots that are no thesis figure (``constant_power.png``, ``measured_loads.png``).

Like :func:`cyclimb.figures.chapter4.draw`, each takes the model and the ``tables`` that
:func:`load_tables` reads from the pipeline's output. Nothing here sets rcParams: the
notebook calls ``plt.style.use("cyclimb.figures.paper")`` first.
"""

from __future__ import annotations

from pathlib import Path

import matplotlib.pyplot as plt
import pandas as pd
from matplotlib.figure import Figure

from cyclimb import io
from cyclimb.evidence import published, reference

from . import validation
from .chapter4 import Defaults
from .registry import FigureSpec, figures_for, get_figure
from .style import FULL_WIDTH_IN, not_reachable_panel, save_figure

#: Ids of the published values fig8_01 marks: MacIntosh et al. (2000)'s optimal cadences.
MACINTOSH_PREFIX = "macintosh_2000"
#: The measured-load plot draws the main loads only; these variants are in the tables.
MEASURED_VARIANTS = "seam_kept|_level"
#: The columns of ``published_summary.csv`` a reader needs first.
SUMMARY_COLUMNS = ["verdict_unit", "comparison_kind", "power", "model_value", "verdict"]
__all__ = ["Defaults", "MACINTOSH_PREFIX", "MEASURED_VARIANTS", "SUMMARY_COLUMNS",
           "constant_power_figure", "load_tables", "make_figures", "measured_loads_figure",
           "minima_table", "optimum_cadence_figure", "registered_figure"]


def load_tables(sweeps_dir, tables_dir, model: str, *, published_csv) -> dict:
    """The tables the validation notebook shows and draws, as the pipeline wrote them.

    Parameters
    ----------
    sweeps_dir : path-like
        The sweep tables: ``<model>/profiles.csv`` and ``reach.csv``.
    tables_dir : path-like
        The model's validation tables (``results/validation/<model>``): the published
        study's, the constant-power study's, the verdict step's and, for the consistent
        model, the measured-load study's.
    model : str
        ``"printed"`` or ``"consistent"``; only the consistent model has measured loads.
    published_csv : path-like
        ``data/published_values.csv`` (the values fig8_01 marks).

    Returns
    -------
    dict
        DataFrames named after their files (``profiles``, ``published_summary``,
        ``optimum_cadence_vs_power``, ``optimum_cadence_bands``, ``reference_comparison``,
        ``constant_power_curves``, ``constant_power_minima``, ``status``, and
        ``measured_profiles``, ``measured_peaks`` -- empty for the printed model), plus
        ``published`` (the published values) and ``reachable`` (the reachable saddle
        heights under the profiles' options, :func:`~cyclimb.figures.validation.reachable_text`).
    """
    sweeps, d = Path(sweeps_dir), Path(tables_dir)
    profiles = pd.read_csv(sweeps / model / "profiles.csv")
    tables = {"profiles": profiles, "published": published.load_published(published_csv),
              "reachable": validation.reachable_text(pd.read_csv(sweeps / "reach.csv"),
                                                     profiles, model)}
    for name in ("published_summary", "optimum_cadence_vs_power", "optimum_cadence_bands",
                 "reference_comparison", "constant_power_curves", "constant_power_minima",
                 "status"):
        tables[name] = pd.read_csv(d / f"{name}.csv")
    for name in ("measured_profiles", "measured_peaks"):
        tables[name] = (pd.read_csv(d / f"{name}.csv") if model == "consistent"
                        else pd.DataFrame())
    return tables


def optimum_cadence_figure(tables: dict) -> Figure:
    """fig8_01: cadence of least knee, hip and summed average against power, three panels.

    Draws ``tables["optimum_cadence_vs_power"]`` (either model's: the published study
    drives the consistent model) and marks the MacIntosh et al. (2000) rows of
    ``tables["published"]``; one legend under the panels
    (:func:`~cyclimb.figures.validation.plot_optimum_cadence_map`).
    """
    fig, axes = plt.subplots(1, 3, figsize=(7.5, 3.8), layout="constrained", sharex=True,
                             sharey=True)
    values = tables["published"]
    marked = values[values["id"].str.startswith(MACINTOSH_PREFIX)]
    for ax, joint in zip(axes, ("knee", "hip", "sum"), strict=True):
        validation.plot_optimum_cadence_map(ax, tables["optimum_cadence_vs_power"], joint=joint,
                                            published=marked, legend=False)
    fig.legend(*axes[0].get_legend_handles_labels(), loc="outside lower center", ncols=3,
               fontsize="x-small")
    return fig


def registered_figure(spec: FigureSpec, model: str, tables: dict, defaults: Defaults,
                      ref_status: pd.DataFrame | None = None) -> tuple[Figure, str]:
    """One of Figs 4.66-4.71 (a ``validation_model`` or ``validation_reference`` figure)
    on its own axes; returns ``(fig, status)``
    (:func:`~cyclimb.figures.validation.draw_validation_figure`)."""
    fig, ax = plt.subplots()
    _, status = validation.draw_validation_figure(
        ax, spec, tables["profiles"], model=model, saddle_pct=defaults.saddle_pct,
        accel_m_s2=defaults.accel_m_s2, friction_coeff=defaults.friction_coeff,
        ref_status=ref_status, reachable=tables["reachable"])
    return fig, status


def make_figures(model: str, tables: dict, defaults: Defaults, fig_dir, *, only: str = "",
                 formats=("png",), status_csv=None, registry=None) -> pd.DataFrame:
    """Draw and save every registered figure of the validation notebook.

    fig8_01 first, then Figs 4.66-4.71 in registry order. ``only``: comma-separated
    figure ids to restrict to (a reduced run), ``"none"`` for none, empty for all;
    ``formats``: the files written per figure (:func:`~cyclimb.figures.style.save_figure`);
    ``status_csv``: where to write the returned table too (:func:`cyclimb.io.write_csv`).

    Returns
    -------
    DataFrame
        ``figure, status`` of each figure saved, for ``figures/index.csv``.
    """
    keep = {f for f in only.split(",") if f}
    drawn = [f for f in figures_for("validation", registry) if not keep or f in keep]
    ref_status = reference.reference_status()
    rows = []
    for fid in sorted(drawn, key=lambda f: get_figure(f, registry).kind != "validation_map"):
        spec = get_figure(fid, registry)
        if spec.kind == "validation_map":
            fig, status = optimum_cadence_figure(tables), "ok"
        else:
            fig, status = registered_figure(spec, model, tables, defaults, ref_status)
        save_figure(fig, fid, fig_dir, registry=registry, formats=formats)
        plt.close(fig)
        rows.append({"figure": fid, "status": status})
    table = pd.DataFrame(rows, columns=["figure", "status"])
    if status_csv is not None:
        io.write_csv(table, status_csv)
    return table


def constant_power_figure(model: str, tables: dict) -> Figure:
    """Knee and hip averages against cadence at constant power (section 4.5), two panels.

    The default options at the highest reachable saddle height of
    ``tables["constant_power_curves"]``, with the published optimum of
    ``tables["constant_power_minima"]`` (column ``published_rpm``: Redfield & Hull 1986).
    """
    curves = tables["constant_power_curves"]
    ok = curves.query("variant == 'default' and reachable")
    top = ok["saddle_pct"].max()
    published_rpm = float(tables["constant_power_minima"]["published_rpm"].iloc[0])
    fig, axes = plt.subplots(1, 2, figsize=(FULL_WIDTH_IN, 2.6), layout="constrained")
    for ax, joint in zip(axes, ("knee", "hip"), strict=True):
        validation.plot_constant_power(ax, ok[ok["saddle_pct"] == top], joint=joint,
                                       published_rpm=published_rpm)
    fig.legend(*axes[0].get_legend_handles_labels(), loc="outside lower center", ncol=2,
               title=f"{model} model, saddle {top:g} %", fontsize="x-small")
    return fig


def minima_table(minima: pd.DataFrame) -> pd.DataFrame:
    """Cadence of least knee and hip average per variant, saddle height and power factor
    (``constant_power_minima.csv``, reachable rows), for reading beside the published
    optimum."""
    return minima.query("joint != 'ankle' and reachable").pivot_table(
        index=["variant", "saddle_pct"], columns=["joint", "power_factor"],
        values="min_cadence_rpm")


def measured_loads_figure(model: str, tables: dict) -> Figure:
    """Ankle, knee and hip moments under each pedal load, three panels.

    ``tables["measured_profiles"]`` (``measured_profiles.csv``): the main loads (not the
    variants `MEASURED_VARIANTS`) at the highest reachable saddle height, each at its own
    (lowest) cadence, with no pedal offset. The printed model has no measured-load mode:
    its figure says so on its face.
    """
    if model != "consistent":
        fig, ax = plt.subplots(figsize=(FULL_WIDTH_IN, 2.6), layout="constrained")
        not_reachable_panel(ax, "measured loads drive the consistent model only: the printed "
                            "equations fix the pedal load (eqs 3.94, 3.96, 3.104)")
        return fig
    profiles = tables["measured_profiles"]
    main = ~profiles["load"].str.contains(MEASURED_VARIANTS)
    sel = profiles[main & profiles["reachable"] & (profiles["pedal_offset_deg"] == 0)]
    sel = sel[sel["saddle_pct"] == sel["saddle_pct"].max()]
    own = sel.groupby("load")["cadence_rpm"].transform("min") == sel["cadence_rpm"]
    frames = {k: g for k, g in sel[own].groupby("load", sort=False)}
    fig, axes = plt.subplots(1, 3, figsize=(FULL_WIDTH_IN, 2.6), layout="constrained")
    for ax, joint in zip(axes, ("ankle", "knee", "hip"), strict=True):
        validation.plot_measured(ax, frames, joint=joint, legend=False)
    fig.legend(*axes[0].get_legend_handles_labels(), loc="outside lower center", ncol=2,
               title="consistent model, pedal load", fontsize="x-small")
    return fig
