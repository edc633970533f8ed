"""Both models on the same axes: ``figures/both/<id>.png`` for every chapter-4 figure part.

A reader sees at once what the printed equations change. Figures with one curve per
joint share one set of axes (printed dashed, consistent solid; each label names the
model); figures with many curves per model (the components of Figs 4.xb, the averages
against saddle height at six accelerations, Figs 4.66-4.71) get one panel per model with
identical axes. The claims tied to a figure part are marked on it
(:mod:`cyclimb.figures.claimed`, e.g. the 50 and 64 rpm crossings of Fig 4.36), and a
thesis saddle height drawn at the nearest reachable one says so on the face.

:func:`draw_overlay` returns the figure and its status for ``figures/index.csv``
(model ``both``): ``ok``, ``substituted: <model>: ...``, ``not_reachable: <model>: ...``
or ``reference_pending``.
"""

from __future__ import annotations

import matplotlib.pyplot as plt
import pandas as pd

from . import chapter4, claimed, validation
from .registry import FigureSpec
from .style import legend_outside, not_reachable_panel, note_under, substitution_note

#: Colour of each model where a figure has one curve per model.
MODEL_COLOR = {"printed": "C3", "consistent": "C0"}
JOINT_COLOR = {"ankle": "C0", "knee": "C1", "hip": "C2"}
#: Kinds drawn as one panel per model (identical axes); the others share one axes.
PANEL_KINDS = frozenset({"components", "average_vs_saddle", "validation_model"})
MARK_AXIS = {"moment": "angle", "components": "angle", "validation_model": "angle",
             "moment_vs_cadence": "rpm", "average_vs_saddle": "saddle"}
SINGLE_SIZE = (4.2, 3.0)
PANEL_SIZE = (7.2, 2.9)


def _selection(spec, model, tables, defaults, reach_text):
    """A chapter-4 :class:`~cyclimb.figures.chapter4.Selection`, or the validation rows."""
    if spec.kind != "validation_model":
        return chapter4.select(spec, model, tables, defaults, reach_text)
    rows, _ = validation.model_rows(spec, tables["profiles"], saddle_pct=defaults.saddle_pct,
                                    accel_m_s2=defaults.accel_m_s2,
                                    friction_coeff=defaults.friction_coeff)
    pairs = chapter4.substitutions(rows)
    status = ("not_reachable: the figure's saddle height cannot close the linkage"
              if not rows["reachable"].all() else
              chapter4.substitution_status(pairs) if pairs else "ok")
    return chapter4.Selection(spec, model, rows, status, "", pairs)


def _plot(ax, sel, model, *, single_axes):
    spec = sel.spec
    if spec.kind == "validation_model":
        by = "accel_m_s2" if sel.rows["accel_m_s2"].nunique() > 1 else "cadence_rpm"
        validation.plot_profiles(ax, sel.rows, joint=spec.joint, by=by, model=model,
                                 linestyle=chapter4.MODEL_LINE[model])
        return
    one_curve = spec.kind == "moment" or (spec.kind == "average_vs_accel"
                                          and len(chapter4.joints_of(spec)) == 1)
    drawn = len(ax.lines)
    chapter4.plot_selection(ax, sel, model_label=model,
                            linestyle=chapter4.MODEL_LINE[model] if single_axes else "-",
                            colors=JOINT_COLOR,
                            single_color=MODEL_COLOR[model] if one_curve else None)
    if single_axes and chapter4.MODEL_LINE[model] != "-":
        for line in ax.lines[drawn:]:  # dashed over solid: where the models agree, both show
            line.set_zorder(2.5)


def _panel_legend(axes) -> None:
    """One legend for side-by-side panels, right of the last one: every panel draws the same
    curves (its title names the model), and a legend inside an axes covers some of them."""
    drawn = [ax for ax in axes if ax.lines]
    if drawn:
        legend_outside(axes[-1], entries_from=drawn[-1], fontsize="x-small")


def _status(selections) -> str:
    bad = [f"{s.model}: {s.status.split(': ', 1)[1]}" for s in selections if not s.drawable]
    if bad:
        return "not_reachable: " + "; ".join(bad)
    subs = [f"{s.model}: {s.status.split(': ', 1)[1]}" for s in selections
            if s.status.startswith("substituted")]
    return "substituted: " + "; ".join(subs) if subs else "ok"


def shared_title(sels) -> str:
    """The title of one axes that holds every model's curves: the conditions, with the
    saddle height each drawn model was computed at (`chapter4.saddle_title`)."""
    drawn = {m: h for s in sels if s.drawable and not s.rows.empty for m, h in s.drawn.items()}
    if not sels[0].conditions or not drawn:
        return sels[0].title
    rpm, saddle, accel = sels[0].conditions
    return chapter4.condition_text(rpm, saddle, accel, drawn)


def draw_overlay(spec: FigureSpec, tables_by_model: dict, defaults: chapter4.Defaults,
                 reach_texts: dict | None = None, *, ref_status=None, pending=None):
    """Draw figure part ``spec`` with every model of ``tables_by_model`` (model -> tables
    as :func:`cyclimb.figures.chapter4.load_tables`). Returns ``(fig, status)``."""
    reach_texts = reach_texts or {}
    models = list(tables_by_model)
    if spec.kind == "validation_reference":
        fig, ax = plt.subplots(figsize=SINGLE_SIZE)
        _, status = validation.draw_validation_figure(
            ax, spec, None, model="both", saddle_pct=defaults.saddle_pct,
            accel_m_s2=defaults.accel_m_s2, ref_status=ref_status, pending=pending)
        return fig, status
    if spec.kind == "friction":  # eq. 3.15 does not involve the linkage: one curve set
        fig, ax = plt.subplots(figsize=SINGLE_SIZE)
        chapter4.friction_lines(ax, tables_by_model[models[0]]["friction"])
        ax.set_title(f"the same for {' and '.join(models)}: eq. 3.15 does not involve the "
                     "linkage", fontsize="x-small")
        return fig, "ok"
    sels = [_selection(spec, m, tables_by_model[m], defaults, reach_texts.get(m, ""))
            for m in models]
    panels = spec.kind in PANEL_KINDS
    if panels:
        fig, axes = plt.subplots(1, len(models), sharex=True, sharey=True, figsize=PANEL_SIZE)
        axes = list(axes)
    else:
        fig, ax = plt.subplots(figsize=SINGLE_SIZE)
        axes = [ax] * len(models)
    marks = claimed.marks_for(spec)
    notes = {id(ax): [] for ax in axes}
    for i, (ax, sel) in enumerate(zip(axes, sels, strict=True)):
        if not sel.drawable or sel.rows.empty:
            if panels:
                not_reachable_panel(ax, f"{sel.model}: {sel.status}")
            else:
                ax.text(0.5, 0.06 + 0.08 * i, f"{sel.model}: not reachable", color="#B00020",
                        transform=ax.transAxes, ha="center", fontsize="x-small",
                        gid="not_reachable")
            continue
        _plot(ax, sel, sel.model, single_axes=not panels)
        if sel.substituted:
            notes[id(ax)].append(sel)
        if panels:
            ax.set_title(f"{sel.model}: {sel.title}" if sel.title else sel.model,
                         fontsize="small", pad=8)
    key = ""
    for ax in dict.fromkeys(axes):  # each distinct axes once
        if ax.lines and spec.kind in MARK_AXIS:
            key = claimed.draw_marks(ax, marks, axis=MARK_AXIS[spec.kind]) or key
    y = -0.22
    for ax in dict.fromkeys(axes):
        for sel in notes[id(ax)]:
            substitution_note(ax, sel.substituted, model=sel.model, y=y if not panels else -0.22)
            y -= 0.11
    if key:
        note_under(axes[0], key, y=y if notes[id(axes[0])] or not panels else -0.22,
                   width=64 if panels else 80)
    if not panels and sels[0].title:
        axes[0].set_title(shared_title(sels), fontsize="small", pad=8)
    if panels:
        for ax in axes[1:]:
            ax.set_ylabel("")
        _panel_legend(axes)
    else:  # both models' curves on one axes: the legend beside it, covering none of them
        legend_outside(axes[0], fontsize="x-small")
    return fig, _status(sels)


def make_overlays(notebook: str, tables_by_model: dict, defaults: chapter4.Defaults, out_dir,
                  *, registry=None, only: str = "",
                  formats=("png",)) -> pd.DataFrame:
    """Draw and save the overlay of every registered thesis figure of ``notebook`` (figures
    with a thesis number; compendium figures such as fig8_01 have no per-model pair);
    returns the ``figure, status`` table for ``figures/index.csv`` (model ``both``).
    ``formats``: the files written per figure (`cyclimb.figures.style.save_figure`)."""
    from .registry import figures_for, get_figure
    from .style import save_figure

    texts = {}
    for m, t in tables_by_model.items():
        sd = str(t["profiles"]["saddle_definition"].iloc[0])
        texts[m] = chapter4.reach_text(t["reach"], m, sd)
    keep = {f for f in only.split(",") if f}
    rows = []
    for fid in figures_for(notebook, registry):
        spec = get_figure(fid, registry)
        if (keep and fid not in keep) or not spec.thesis_number:
            continue
        fig, status = draw_overlay(spec, tables_by_model, defaults, texts)
        save_figure(fig, fid, out_dir, registry=registry, formats=formats)
        plt.close(fig)
        rows.append({"figure": fid, "status": status})
    return pd.DataFrame(rows, columns=["figure", "status"])
