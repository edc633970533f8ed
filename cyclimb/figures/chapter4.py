"""Figures 4.1-4.65 drawn from the pipeline's sweep tables.

Each registry row (``data/figures.csv``) has a ``kind``; :func:`select` picks its rows out
of one model's tables and says whether they can be drawn (:class:`Selection`), and
:func:`draw` draws them on new axes and returns the figure with its status: ``"ok"``,
``"substituted: <height> % ..."`` (a thesis saddle height the linkage cannot close was
computed at the nearest reachable one, and the figure says so on its face) or
``"not_reachable: <why>"`` (the figure then says so on its face, with no curve). Both
models on one set of axes: :mod:`cyclimb.figures.overlay`.

Plot functions take ``ax`` and tables and return ``ax``; none sets rcParams.
"""

from __future__ import annotations

import textwrap
from dataclasses import dataclass, field

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from matplotlib.transforms import Bbox

from .registry import FigureSpec
from .style import (
    crank_angle_axis,
    legend_outside,
    model_name,
    not_reachable_panel,
    substitution_note,
)

JOINT_LABEL = {"ankle": "Ankle", "knee": "Knee", "hip": "Hip"}
COMPONENT_LABEL = {"torque": "inertial torque", "vertical": "vertical force",
                   "horizontal": "horizontal force"}
DISTAL = {"knee": "ankle", "hip": "knee"}
#: Curve style per model when both share axes: the printed model dashed.
MODEL_LINE = {"printed": "--", "consistent": "-"}


#: What each figure family shows, for the chapter-4 notebook (thesis sections).
FAMILY_INTRO = {
    "profiles": "**Joint moments over one revolution** (sections 4.1-4.3, 4.5): ankle, knee "
                "and hip moments and their components against crank angle at 10, 50, 64, 80, "
                "110 and 130 rpm (Figs 4.1-4.5, 4.11-4.15, 4.21-4.25, 4.37-4.39).",
    "acceleration": "**Average moments against acceleration** (sections 4.1-4.5): mean |M| "
                    "over the revolution (sum of the 72 values / 72) against 0-5 m/s^2 "
                    "(Figs 4.6-4.10, 4.16-4.20, 4.26-4.35, 4.40).",
    "cadence": "**Joint moments against crank speed** (section 4.5, Fig 4.36): the thesis "
               "reads its optimum of 64 rpm where the hip average crosses the ankle's, and "
               "50 rpm where the knee's does.",
    "saddle": "**Saddle height at 64 rpm** (sections 4.6-4.8): moments and components at "
              "100-72 % of the lower-limb length (Figs 4.41-4.47, 4.49-4.55, 4.57-4.63) and "
              "averages against saddle height (4.48, 4.56, 4.64). A height a model cannot "
              "reach is drawn at the nearest reachable one and the figure says so.",
    "friction": "**Effect of friction** (section 4.9, Fig 4.65): the horizontal pedal load "
                "M_BR (xdd + mu g) of eq. 3.15 against the friction coefficient.",
}


@dataclass(frozen=True)
class Defaults:
    """Conditions the thesis does not state for a figure (from the pipeline config)."""

    saddle_pct: float
    accel_m_s2: float
    friction_coeff: float = 0.0


@dataclass(frozen=True)
class Selection:
    """The rows one model draws for a figure, and whether it can draw them.

    ``rows``: profile or average rows (empty when nothing can be drawn); ``status``:
    ``ok``, ``substituted: ...`` or ``not_reachable: ...``; ``substituted``: pairs
    (thesis height, computed height) [%]; ``title``: the conditions, for the axes title,
    with the saddle height the rows were computed at (`saddle_title`); ``conditions``:
    (crank speed [rpm], thesis saddle height [%], acceleration [m/s^2]) of the title, None
    where it names none; ``drawn``: ``{model: saddle height [%] computed at}`` where the
    figure is drawn at one saddle height.
    """

    spec: FigureSpec
    model: str
    rows: pd.DataFrame
    status: str
    title: str = ""
    substituted: tuple[tuple[float, float], ...] = ()
    missing: tuple[float, ...] = field(default=())
    conditions: tuple = ()
    drawn: dict = field(default_factory=dict)

    @property
    def drawable(self) -> bool:
        return not self.status.startswith("not_reachable")


def _pick(spec_values, default):
    return spec_values[0] if spec_values else default


def _select(df, **conds):
    mask = np.ones(len(df), dtype=bool)
    for col, value in conds.items():
        mask &= np.isclose(df[col].to_numpy(dtype=float), value)
    return df[mask]


def saddle_title(saddle: float, drawn: dict[str, float] | None = None) -> str:
    """The saddle height of a figure's title: the height its curves were computed at.

    ``drawn`` maps a model to the height [%] its rows were computed at
    (``saddle_computed_pct``); where that is not the thesis height ``saddle`` (it cannot
    close the linkage, erratum E-REACH) the title gives the drawn height and says so:
    ``saddle 99.4 % (100 % does not close)`` for one model, and with several models on
    one axes ``saddle 100 % (consistent model: 99.4 %, 100 % does not close)``.
    """
    moved = {m: h for m, h in (drawn or {}).items() if not np.isclose(h, saddle)}
    if not moved:
        return f"saddle {saddle:g} %"
    if len(moved) == len(drawn) and len(set(moved.values())) == 1:
        return f"saddle {next(iter(moved.values())):g} % ({saddle:g} % does not close)"
    return (f"saddle {saddle:g} % ("
            + "; ".join(f"{m} model: {h:g} %" for m, h in moved.items())
            + f", {saddle:g} % does not close)")


def condition_text(rpm=None, saddle=None, accel=None, drawn=None) -> str:
    """The conditions of a figure for its title: ``64 rpm, saddle 75 %, 0 m/s$^2$``, any
    of them left out where None; ``drawn`` as `saddle_title`."""
    parts = []
    if rpm is not None:
        parts.append(f"{rpm:g} rpm")
    if saddle is not None:
        parts.append(saddle_title(saddle, drawn))
    if accel is not None:
        parts.append(f"{accel:g} m/s$^2$")
    return ", ".join(parts)


def _drawn(model, saddle, pairs) -> dict[str, float]:
    """``{model: height}`` the rows of thesis height ``saddle`` were computed at."""
    return {model: next((c for t, c in pairs if np.isclose(t, saddle)), saddle)}


def substitutions(rows: pd.DataFrame) -> tuple[tuple[float, float], ...]:
    """(thesis, computed) saddle heights [%] of the rows computed at another height."""
    if rows.empty or "saddle_computed_pct" not in rows:
        return ()
    pairs = rows[["saddle_pct", "saddle_computed_pct"]].drop_duplicates()
    diff = ~np.isclose(pairs["saddle_pct"], pairs["saddle_computed_pct"])
    return tuple(sorted((float(a), float(b)) for a, b in pairs[diff].itertuples(index=False)))


def substitution_status(pairs) -> str:
    """``substituted: 99.4 % for 100 % (E-REACH)`` for the index and the claims."""
    return "substituted: " + ", ".join(f"{c:g} % for {t:g} %" for t, c in pairs) + " (E-REACH)"


def _status(rows, pairs, what, reach_text):
    if rows.empty or not rows["reachable"].all():
        return f"not_reachable: {what} cannot close the linkage. {reach_text}".rstrip()
    return substitution_status(pairs) if pairs else "ok"


def select(spec: FigureSpec, model: str, tables: dict, defaults: Defaults,
           reach_text: str = "") -> Selection:
    """Rows of one model's tables for figure ``spec`` (kinds of Figs 4.1-4.65)."""
    saddle = _pick(spec.saddle_pct, defaults.saddle_pct)
    accel = _pick(spec.accel_m_s2, defaults.accel_m_s2)
    rpm = _pick(spec.cadence_rpm, 64.0)
    mu = defaults.friction_coeff
    if spec.kind in ("moment", "components"):
        rows = _select(tables["profiles"], cadence_rpm=rpm, saddle_pct=saddle, accel_m_s2=accel,
                       friction_coeff=mu)
        if rows.empty:
            raise ValueError(f"{spec.figure}: no rows in profiles for "
                             f"{condition_text(rpm, saddle, accel)}")
        pairs = substitutions(rows)
        drawn = _drawn(model, saddle, pairs)
        return Selection(spec, model, rows, _status(rows, pairs, f"saddle {saddle:g} %",
                                                    reach_text),
                         condition_text(rpm, saddle, accel, drawn), pairs,
                         conditions=(rpm, saddle, accel), drawn=drawn)
    if spec.kind == "average_vs_accel":
        rows = _select(tables["averages"], cadence_rpm=rpm, saddle_pct=saddle, friction_coeff=mu)
        pairs = substitutions(rows)
        drawn = _drawn(model, saddle, pairs)
        return Selection(spec, model, rows, _status(rows, pairs, f"saddle {saddle:g} %",
                                                    reach_text),
                         condition_text(rpm, saddle, None, drawn), pairs,
                         conditions=(rpm, saddle, None), drawn=drawn)
    if spec.kind == "average_vs_saddle":
        every = _select(tables["averages"], cadence_rpm=rpm, friction_coeff=mu)
        rows = every[every["reachable"].astype(bool)]
        missing = tuple(sorted(set(every["saddle_pct"]) - set(rows["saddle_pct"])))
        pairs = substitutions(rows)
        if rows.empty:
            status = (f"not_reachable: no swept saddle height closes the linkage. "
                      f"{reach_text}").rstrip()
        elif missing:
            status = ("not_reachable: saddle " + ", ".join(f"{m:g}" for m in missing)
                      + f" % cannot close the linkage (not drawn). {reach_text}").rstrip()
        else:
            status = substitution_status(pairs) if pairs else "ok"
        return Selection(spec, model, rows, status, condition_text(rpm), pairs, missing)
    if spec.kind == "moment_vs_cadence":
        rows = _select(tables["averages"], saddle_pct=saddle, accel_m_s2=accel,
                       friction_coeff=mu).sort_values("cadence_rpm")
        pairs = substitutions(rows)
        drawn = _drawn(model, saddle, pairs)
        return Selection(spec, model, rows, _status(rows, pairs, f"saddle {saddle:g} %",
                                                    reach_text),
                         condition_text(None, saddle, accel, drawn), pairs,
                         conditions=(None, saddle, accel), drawn=drawn)
    if spec.kind == "friction":
        return Selection(spec, model, tables["friction"], "ok")
    raise ValueError(f"{spec.figure}: kind {spec.kind!r} is not drawn by chapter4.draw")


# ---------------------------------------------------------------------- plot functions
def moment_profile(ax, rows: pd.DataFrame, joint: str, *, label: str, **line):
    """Joint moment against crank angle (Figures 4.xa)."""
    ax.plot(rows["crank_angle_deg"], rows[f"{joint}_Nm"], label=label, **line)
    ax.axhline(0.0, color="0.6", lw=0.5)
    crank_angle_axis(ax)
    ax.set_ylabel(f"{JOINT_LABEL[joint]} moment [N m]")
    return ax


def component_profile(ax, rows: pd.DataFrame, joint: str):
    """Components of a joint moment against crank angle (Figures 4.xb)."""
    x = rows["crank_angle_deg"]
    for comp, text in COMPONENT_LABEL.items():
        ax.plot(x, rows[f"{joint}_{comp}_Nm"], label=text)
    if joint in DISTAL:
        ax.plot(x, rows[f"{joint}_{DISTAL[joint]}_Nm"], label=f"{DISTAL[joint]} moment")
    ax.plot(x, rows[f"{joint}_Nm"], color="k", lw=1.2, label=f"{joint} moment")
    ax.axhline(0.0, color="0.6", lw=0.5)
    crank_angle_axis(ax)
    ax.set_ylabel(f"{JOINT_LABEL[joint]} moment parts [N m]")
    return ax


def average_lines(ax, avg: pd.DataFrame, x: str, joints, *, hue=None, xlabel: str,
                  model: str = "", linestyle="-", colors=None):
    """Average |M| (sum over the revolution / number of points) against ``x``.

    ``x='saddle_pct'`` plots at ``saddle_computed_pct`` where the table has it (the
    height each average was computed at). ``model`` is added to each label; ``colors``
    maps a joint (or hue value) to a colour.
    """
    xcol = "saddle_computed_pct" if x == "saddle_pct" and "saddle_computed_pct" in avg else x
    groups = [(None, avg)] if hue is None else list(avg.groupby(hue, sort=True))
    k = 0
    for value, rows in groups:
        rows = rows.sort_values(xcol)
        for j in joints:
            label = JOINT_LABEL[j] if value is None else f"{JOINT_LABEL[j]}, {hue_text(hue, value)}"
            if model:
                label = f"{label}, {model}"
            color = (colors or {}).get(j if value is None else value, f"C{k}")
            ax.plot(rows[xcol], rows[f"{j}_mean_abs_Nm"], marker="o" if len(rows) <= 12 else None,
                    ms=2, label=label, ls=linestyle, color=color)
            k += 1
    ax.set_xlabel(xlabel)
    ax.set_ylabel("Average |moment| [N m]")
    return ax


def change_lines(ax, rows: pd.DataFrame, joints, *, model: str = "", linestyle="-",
                 colors=None):
    """Fig 4.36b: the averages as percent change from the lowest crank speed."""
    base = rows.iloc[0]
    for k, j in enumerate(joints):
        col = f"{j}_mean_abs_Nm"
        label = JOINT_LABEL[j] + (f", {model}" if model else "")
        ax.plot(rows["cadence_rpm"], 100 * (rows[col] / base[col] - 1), label=label,
                ls=linestyle, color=(colors or {}).get(j, f"C{k}"))
    ax.set_xlabel("Crank speed [rpm]")
    ax.set_ylabel(f"Change from {base['cadence_rpm']:g} rpm [%]")
    ax.legend(loc="best", fontsize="small")
    return ax


def friction_lines(ax, fr: pd.DataFrame):
    """Fig 4.65: the eq. 3.15 load against friction, one line per acceleration."""
    for a, rows in fr.groupby("accel_m_s2", sort=True):
        ax.plot(rows["friction_coeff"], rows["propulsive_force_N"], marker="o", ms=2,
                label=f"{a:g} m/s$^2$")
    ax.set_xlabel("Coefficient of friction [1]")
    ax.set_ylabel("Horizontal pedal load [N]")
    ax.legend(loc="best", fontsize="x-small", title="acceleration")
    return ax


def hue_text(hue, value):
    return {"accel_m_s2": f"{value:g} m/s$^2$", "saddle_pct": f"{value:g} %",
            "cadence_rpm": f"{value:g} rpm"}.get(hue, f"{value:g}")


def joints_of(spec: FigureSpec):
    return ("ankle", "knee", "hip") if spec.joint in ("all", "") else (spec.joint,)


def plot_selection(ax, sel: Selection, *, model_label: str = "", linestyle="-", colors=None,
                   single_color=None):
    """Draw one model's :class:`Selection` on ``ax`` (kinds of Figs 4.1-4.65).

    ``model_label`` names the model in the legend; ``single_color`` colours a figure with
    one curve (so two models on one axes differ by colour and line style).
    """
    spec, rows, joints = sel.spec, sel.rows, joints_of(sel.spec)
    line = {"ls": linestyle, **({"color": single_color} if single_color else {})}
    if spec.kind == "moment":
        # with a model label (both models on one axes) the axes title gives the conditions
        # (a title that names a substituted saddle height takes two lines)
        label = model_name(model_label) if model_label else textwrap.fill(sel.title, 40)
        moment_profile(ax, rows, joints[0], label=label, **line)
    elif spec.kind == "components":
        component_profile(ax, rows, joints[0])
    elif spec.kind == "average_vs_accel":
        one = {joints[0]: single_color} if single_color and len(joints) == 1 else colors
        average_lines(ax, rows, "accel_m_s2", joints, model=model_label, linestyle=linestyle,
                      colors=one, xlabel="Horizontal acceleration [m/s$^2$]")
    elif spec.kind == "average_vs_saddle":
        average_lines(ax, rows, "saddle_pct", joints, hue="accel_m_s2", model=model_label,
                      linestyle=linestyle, xlabel="Saddle height [% of lower-limb length]")
    elif spec.kind == "moment_vs_cadence":
        if spec.figure.endswith("a"):
            average_lines(ax, rows, "cadence_rpm", joints, xlabel="Crank speed [rpm]",
                          model=model_label, linestyle=linestyle, colors=colors)
        else:
            change_lines(ax, rows, joints, model=model_label, linestyle=linestyle, colors=colors)
    elif spec.kind == "friction":
        friction_lines(ax, rows)
    return ax


def _draws_curves(sel: Selection) -> bool:
    """Whether `draw` plots ``sel``'s rows (else its axes say "not reachable")."""
    return not sel.rows.empty if sel.spec.kind == "average_vs_saddle" else sel.drawable


def draw(spec: FigureSpec, model: str, tables: dict, defaults: Defaults, reach_text: str = "",
         others: dict | None = None):
    """Draw one registered figure of chapter 4 for one model. Returns ``(fig, status)``.

    ``tables`` holds ``profiles`` (per crank angle), ``averages`` (per condition) and
    ``friction`` DataFrames as written by the sweep rule. ``others`` maps other models
    to their tables: the figure then gets the axis limits that hold every model's
    curves (`share_limits`, with the other models' `data_limits`), so the two models'
    figures can be compared by eye. The legend, outside the axes, names the model.
    """
    fig, ax = plt.subplots()
    sel = select(spec, model, tables, defaults, reach_text)
    if spec.kind == "average_vs_saddle" and _draws_curves(sel):
        plot_selection(ax, sel)
        ax.set_title(sel.title, fontsize="small")
        if sel.missing:
            ax.set_title("not reachable (not drawn): " + ", ".join(f"{m:g}" for m in sel.missing)
                         + " %", fontsize="x-small", color="C3")
    elif not _draws_curves(sel):
        not_reachable_panel(ax, f"not reachable under model '{model}': {sel.title}. "
                                f"{reach_text}")
    else:
        plot_selection(ax, sel)
        if spec.kind in ("components", "average_vs_accel", "moment_vs_cadence"):
            ax.set_title(sel.title, fontsize="small")
    if sel.substituted:
        substitution_note(ax, sel.substituted)
    title = model_name(model) if spec.kind != "friction" else \
        "Acceleration\n(either model: eq. 3.15)"
    legend_outside(ax, title=title, fontsize="x-small", title_fontsize="x-small")
    if others:
        share_limits(ax, [data_limits(spec, m, t, defaults) for m, t in others.items()])
    return fig, sel.status


#: One off-screen axes that `data_limits` plots on and empties again: a new figure per
#: call would cost about as much as drawing the figure itself.
_SCRATCH: dict[str, Axes] = {}


def _scratch_axes() -> Axes:
    ax = _SCRATCH.get("ax")
    if ax is None:
        ax = _SCRATCH["ax"] = Figure().add_subplot()
    for artist in [*ax.lines, *ax.texts]:
        artist.remove()
    if ax.legend_ is not None:
        ax.legend_.remove()
    ax.dataLim.set(Bbox.null())
    ax.ignore_existing_data_limits = True
    return ax


def data_limits(spec: FigureSpec, model: str, tables: dict, defaults: Defaults) -> Bbox | None:
    """The data limits of the axes `draw` gives figure ``spec`` for ``model`` (a copy of
    its ``ax.dataLim``), or None when that figure has no curve (it is not reachable).

    The curves are the same `plot_selection` draws, plotted on one reused off-screen
    axes instead of a new figure.
    """
    sel = select(spec, model, tables, defaults)
    if not _draws_curves(sel):
        return None
    ax = _scratch_axes()
    plot_selection(ax, sel)
    return ax.dataLim.frozen() if ax.lines else None


def share_limits(ax, boxes) -> None:
    """Give ``ax`` the union of its data limits and ``boxes``, the `data_limits` of the
    same figure under the other models (None for one with no curve), so every model's
    figure is drawn on identical axes."""
    boxes = [ax.dataLim] + [b for b in boxes if b is not None]
    if not ax.lines or len(boxes) < 2:
        return
    x0, x1 = min(b.x0 for b in boxes), max(b.x1 for b in boxes)
    y0, y1 = min(b.y0 for b in boxes), max(b.y1 for b in boxes)
    pad = 0.05 * (y1 - y0) if y1 > y0 else 0.05 * max(abs(y0), 1.0)
    if ax.get_xlabel() != "Crank angle [deg]":  # crank-angle axes are fixed at 0-360
        xpad = 0.03 * (x1 - x0) if x1 > x0 else 1.0
        ax.set_xlim(x0 - xpad, x1 + xpad)
    ax.set_ylim(y0 - pad, y1 + pad)


def load_tables(sweeps_dir, model) -> dict:
    """Sweep tables of one model as written by the pipeline's sweep rule."""
    from pathlib import Path

    d = Path(sweeps_dir)
    return {"profiles": pd.read_csv(d / model / "profiles.csv"),
            "averages": pd.read_csv(d / model / "averages.csv"),
            "friction": pd.read_csv(d / "friction.csv"),
            "reach": pd.read_csv(d / "reach.csv")}


def reach_text(reach: pd.DataFrame, model: str, saddle_definition: str) -> str:
    """'Reachable under ...: a-b %' for the model's default options."""
    rows = reach[(reach["model"] == model) & (reach["saddle_definition"] == saddle_definition)
                 & reach["is_default"]]
    if rows.empty:
        return ""
    r = rows.iloc[0]
    return (f"Reachable saddle heights ({saddle_definition} definition): {r['reachable']}")


def make_family(notebook: str, model: str, tables: dict, defaults: Defaults, out_dir,
                registry=None, only: str = "", others: dict | None = None,
                formats=("png",)) -> pd.DataFrame:
    """Draw and save every registered figure of one notebook family.

    ``only``: comma-separated figure ids to restrict to (a reduced run); empty for all.
    ``others``: other models' tables, for identical axes (see `draw`).
    ``formats``: the files written per figure (`cyclimb.figures.style.save_figure`).

    Returns a table ``figure, status`` for ``figures/index.csv``.
    """
    from .registry import figures_for, get_figure
    from .style import save_figure

    sd = str(tables["profiles"]["saddle_definition"].iloc[0])
    text = reach_text(tables["reach"], model, sd)
    rows = []
    keep = {f for f in only.split(",") if f}
    for fid in figures_for(notebook, registry):
        if keep and fid not in keep:
            continue
        fig, status = draw(get_figure(fid, registry), model, tables, defaults, text, others)
        save_figure(fig, fid, out_dir, registry=registry, formats=formats)
        plt.close(fig)
        rows.append({"figure": fid, "status": status})
    return pd.DataFrame(rows, columns=["figure", "status"])
