"""Figures 4.66-4.71 (thesis section 4.10) and the validation plots.

Figs 4.66-4.68: model ankle/knee/hip moments over crank angle at 0, 3 and 5 m/s^2
(4.66 at 10 rpm, as its caption says; 4.67-4.68 at 64 rpm). Figs 4.69a-4.71a: at 10, 80
and 130 rpm, 100 % saddle height. Figs 4.69b-4.71b: the published curves of Redfield &
Hull (1986), drawn only from a digitised file (:mod:`cyclimb.evidence.reference`); until one
exists the panel says so. Nothing here draws, fits or synthesises a published curve.

Plot functions take ``ax`` and data, return ``ax``; :func:`draw_validation_figure` also
returns the figure status (``ok``, ``reference_pending``, ``substituted: ...`` where the
100 % of Figs 4.69a-4.71a is drawn at the nearest reachable height, ``not_reachable: <why>``).
"""

from __future__ import annotations

import re

import numpy as np
import pandas as pd
from matplotlib.axes import Axes

from cyclimb.evidence import curve_comparison, reference
from cyclimb.figures.chapter4 import substitution_status, substitutions
from cyclimb.figures.registry import FigureSpec
from cyclimb.figures.style import (
    crank_angle_axis,
    legend_outside,
    model_name,
    not_reachable_panel,
    pending_panel,
    substitution_note,
)

JOINT_LABEL = {"ankle": "Ankle", "knee": "Knee", "hip": "Hip"}


def load_label(label: str) -> str:
    """A measured-load label of :mod:`cyclimb.studies.measured` in words.

    ``thesis_500N`` -> "thesis: 500 N tangent to the crank"; ``park_caldwell_seam_kept``
    -> "Park & Caldwell, seam kept"; ``kautz_low_level_offset10deg`` -> "Kautz et al.
    1991, low, level pedal, offset 10 deg".
    """
    m = re.fullmatch(r"(.*?)(?:_offset(-?[\d.]+)deg)?", label)
    base, offset = m.group(1), m.group(2)
    words = {"thesis_500N": "thesis: 500 N tangent to the crank",
             "park_caldwell": "Park & Caldwell", "park_caldwell_seam_kept":
             "Park & Caldwell, seam kept"}.get(base)
    if words is None and base.startswith("kautz_"):
        group, _, rule = base.removeprefix("kautz_").partition("_")
        words = f"Kautz et al. 1991, {group}" + (f", {rule} pedal" if rule else "")
    words = words or base.replace("_", " ")
    return words + (f", offset {offset} deg" if offset else "")


def reachable_text(reach: pd.DataFrame, profiles: pd.DataFrame, model: str) -> str:
    """The reachable range of ``results/sweeps/reach.csv`` under the options ``profiles``
    was computed with (its ``options`` column), e.g. ``'21.78-103.14 %'``."""
    opts = dict(kv.split("=") for kv in str(profiles["options"].iloc[0]).split(";"))
    keep = reach["model"] == model
    for col in ("saddle_definition", "foot_reference", "knee_branch", "quadratic_constant"):
        if col in reach and model == "consistent" and col == "quadratic_constant":
            continue
        want = opts.get(col, "")
        keep &= reach[col].fillna("").astype(str).replace("as_printed", "") == (
            "" if want == "as_printed" else want)
    rows = reach[keep]
    if len(rows) != 1:
        raise ValueError(f"reach table has {len(rows)} rows for model={model} and options "
                         f"{profiles['options'].iloc[0]}; expected 1")
    return str(rows["reachable"].iloc[0])


def unreachable_reason(model, saddle_pct, reachable: str) -> str:
    """Why a saddle height cannot be drawn: the reachable range under the model's options."""
    return (f"saddle {saddle_pct:g} % under model={model} (Table 4.1 geometry; "
            f"reachable {reachable})")


def select_profiles(profiles: pd.DataFrame, *, cadence_rpm, accel_m_s2, saddle_pct,
                    friction_coeff=0.0) -> pd.DataFrame:
    """Rows of a profiles table at the given conditions (lists allowed); raises if absent."""
    want = {"cadence_rpm": cadence_rpm, "accel_m_s2": accel_m_s2, "saddle_pct": saddle_pct,
            "friction_coeff": friction_coeff}
    want = {k: np.atleast_1d(np.asarray(v, dtype=float)) for k, v in want.items()}
    keep = np.ones(len(profiles), bool)
    for col, values in want.items():
        keep &= np.isclose(profiles[col].to_numpy()[:, None], values[None, :]).any(axis=1)
    sub = profiles[keep]
    for col, values in want.items():
        missing = set(np.round(values, 9)) - set(np.round(sub[col].unique(), 9))
        if missing:
            raise KeyError(f"profiles table has no rows at {col}={sorted(missing)}; "
                           f"check the sweep config (sweep.profile_rpm, profile_accel_m_s2, "
                           f"saddle_pct)")
    return sub


def plot_profiles(ax: Axes, rows: pd.DataFrame, *, joint, by, model: str = "",
                  linestyle="-") -> Axes:
    """Joint moment over crank angle, one line per value of ``by`` (a condition column);
    ``model`` is named in each label (two models on one axes)."""
    unit = {"accel_m_s2": "m/s$^2$", "cadence_rpm": "rpm"}[by]
    for k, (value, g) in enumerate(rows.groupby(by, sort=True)):
        g = g.sort_values("crank_angle_deg")
        label = f"{value:g} {unit}" + (f", {model}" if model else "")
        ax.plot(g["crank_angle_deg"], g[f"{joint}_Nm"], color=f"C{k}", ls=linestyle,
                label=label)
    crank_angle_axis(ax)
    ax.axhline(0.0, color="0.6", lw=0.5)
    ax.set_ylabel(f"{JOINT_LABEL[joint]} moment [N m]")
    return ax


def plot_reference_curves(ax: Axes, curves) -> Axes:
    """Digitised reference curves (:class:`~cyclimb.evidence.reference.ReferenceCurve`)."""
    for c in curves:
        ax.plot(c.crank_angle_deg, c.value, "k--", lw=1.0,
                label=f"{c.metadata.source.split('(')[0].strip()} {c.metadata.condition}")
    crank_angle_axis(ax)
    if curves:
        ax.set_ylabel(f"{JOINT_LABEL.get(curves[0].metadata.joint, '')} moment "
                      f"[{curves[0].metadata.units}]")
    return ax


def _curves_for(fid, status: pd.DataFrame):
    rows = status[(status["thesis_figure"] == fid) & (status["status"] == "available")]
    paths = [p for s in rows["paths"] for p in s.split(";") if p]
    return [reference.load_curve(p) for p in paths]


def _pending_text(fid, pending: pd.DataFrame) -> str:
    """What the placeholder of a published curve says: whose curve, and that no digitised
    copy is held (how to add one is in data/reference_curves/README.md, not on a figure)."""
    row = pending[pending["thesis_figure"] == fid]
    if row.empty:
        return "published curve not available"
    source = str(row["source"].iloc[0]).split(").")[0] + ")"
    return (f"published curve not available: {source}, {row['joint'].iloc[0]} moment; "
            "no digitised copy is held")


def draw_validation_figure(ax: Axes, spec: FigureSpec, profiles: pd.DataFrame | None, *, model,
                           saddle_pct, accel_m_s2, friction_coeff=0.0,
                           ref_status: pd.DataFrame | None = None,
                           pending: pd.DataFrame | None = None, reachable: str = ""):
    """Draw one registered figure of section 4.10 on ``ax``; return ``(ax, status)``.

    Model figures (kind ``validation_model``) read ``profiles`` at the figure's conditions
    (saddle and, where the figure gives none, acceleration from the pipeline defaults);
    a condition the model cannot reach gives :func:`not_reachable_panel`, naming the
    ``reachable`` range (:func:`reachable_text`). Reference
    figures (``validation_reference``) draw the digitised curves, else
    :func:`pending_panel`.
    """
    ref_status = reference.reference_status() if ref_status is None else ref_status
    joint = spec.joint
    params = spec.parameters()
    if spec.kind == "validation_reference":
        curves = _curves_for(spec.figure, ref_status)
        if not curves:
            if pending is None:
                pending = pd.read_csv(reference.reference_dir() / "pending.csv", dtype=str)
            pending_panel(ax, _pending_text(spec.figure, pending))
            if len(ax.figure.axes) == 1:  # a figure of its own: as wide as a model panel
                ax.set_position((0.0, 0.0, 1.0, 1.0))
            return ax, "reference_pending"
        plot_reference_curves(ax, curves)
        legend_outside(ax, title="published", fontsize="x-small", title_fontsize="x-small")
        return ax, "ok"
    rows, by = model_rows(spec, profiles, saddle_pct=saddle_pct, accel_m_s2=accel_m_s2,
                          friction_coeff=friction_coeff)
    if not rows["reachable"].all():
        why = unreachable_reason(model, (params.get("saddle_pct") or (saddle_pct,))[0],
                                 reachable)
        not_reachable_panel(ax, f"not reachable: {why}")
        return ax, f"not_reachable: {why}"
    plot_profiles(ax, rows, joint=joint, by=by)
    curves = _curves_for(spec.figure, ref_status)
    if curves:
        plot_reference_curves(ax, curves)
    legend_outside(ax, title=model_name(model), fontsize="x-small", title_fontsize="x-small")
    pairs = substitutions(rows)
    if pairs:
        substitution_note(ax, pairs)
        return ax, substitution_status(pairs)
    return ax, "ok"


def model_rows(spec: FigureSpec, profiles: pd.DataFrame, *, saddle_pct, accel_m_s2,
               friction_coeff=0.0) -> tuple[pd.DataFrame, str]:
    """Rows of a ``validation_model`` figure and the condition column its lines vary."""
    params = spec.parameters()
    accel = params.get("accel_m_s2") or (accel_m_s2,)
    saddle = (params.get("saddle_pct") or (saddle_pct,))[0]
    rows = select_profiles(profiles, cadence_rpm=params.get("cadence_rpm") or (),
                           accel_m_s2=accel, saddle_pct=saddle, friction_coeff=friction_coeff)
    return rows, "accel_m_s2" if len(accel) > 1 else "cadence_rpm"


_RPM = re.compile(r"(\d+(?:\.\d+)?)\s*rpm", re.IGNORECASE)


def comparison_table(spec_by_id, profiles: pd.DataFrame | None, *, model, saddle_pct,
                     accel_m_s2, friction_coeff=0.0, ref_status=None) -> pd.DataFrame:
    """Metrics (:func:`~cyclimb.evidence.curve_comparison.compare_curves`) wherever a model
    curve meets a digitised reference; one ``pending`` row per reference without a curve."""
    ref_status = reference.reference_status() if ref_status is None else ref_status
    rows = []
    for rec in ref_status.to_dict(orient="records"):
        base = {"model": model, "reference_id": rec["reference_id"],
                "thesis_figure": rec["thesis_figure"], "joint": rec["joint"]}
        if rec["status"] != "available":
            rows.append({**base, "status": "pending", "reason": "no digitised curve"})
            continue
        spec = spec_by_id[rec["thesis_figure"]]
        model_fig = spec.figure.rstrip("b") + "a" if spec.figure.endswith("b") else spec.figure
        params = spec_by_id.get(model_fig, spec).parameters()
        for path in filter(None, rec["paths"].split(";")):
            curve = reference.load_curve(path)
            found = _RPM.search(curve.metadata.condition)
            rpm = float(found.group(1)) if found else (params.get("cadence_rpm") or (np.nan,))[0]
            try:
                sub = select_profiles(profiles, cadence_rpm=rpm, accel_m_s2=accel_m_s2,
                                      saddle_pct=(params.get("saddle_pct") or (saddle_pct,))[0],
                                      friction_coeff=friction_coeff)
            except KeyError as err:
                rows.append({**base, "curve": path, "status": "skipped", "reason": str(err)})
                continue
            if not sub["reachable"].all():
                rows.append({**base, "curve": path, "status": "skipped",
                             "reason": "model condition not reachable"})
                continue
            sub = sub.sort_values("crank_angle_deg")
            cmp = curve_comparison.compare_curves(np.deg2rad(sub["crank_angle_deg"]),
                                           sub[f"{rec['joint']}_Nm"], curve.theta, curve.value,
                                           units=curve.metadata.units)
            rows.append({**base, "curve": path, "cadence_rpm": rpm, "status": "ok",
                         "reason": "", **cmp.to_frame().iloc[0].to_dict()})
    return pd.DataFrame(rows)


def plot_constant_power(ax: Axes, curves: pd.DataFrame, *, joint, published_rpm) -> Axes:
    """Thesis average against cadence at constant power, one line per power factor.

    The reference power is 500 N x 0.17 m at 64 rpm (Table 4.1, section 4.5).
    """
    for k, (factor, g) in enumerate(curves.groupby("power_factor", sort=True)):
        g = g.sort_values("cadence_rpm")
        ax.plot(g["cadence_rpm"], g[f"{joint}_mean_abs_Nm"], color=f"C{k}",
                label=f"{factor:g} x reference power ({g['power_W'].iloc[0]:.0f} W)")
    ax.axvline(published_rpm, color="0.4", ls=":", label=f"published optimum {published_rpm:g} rpm")
    ax.set_xlabel("Cadence [rpm]")
    ax.set_ylabel(f"Average |{joint} moment| [N m]")
    return ax


def plot_measured(ax: Axes, frames: dict, *, joint, legend=True) -> Axes:
    """Joint moment over crank angle under each load (label -> tidy Result frame)."""
    for k, (label, df) in enumerate(frames.items()):
        df = df.sort_values("crank_angle_deg")
        rpm = df["cadence_rpm"].iloc[0]
        ax.plot(df["crank_angle_deg"], df[f"{joint}_Nm"], color=f"C{k}",
                label=f"{load_label(label)} ({rpm:.3g} rpm)")
    crank_angle_axis(ax)
    ax.axhline(0.0, color="0.6", lw=0.5)
    ax.set_ylabel(f"{JOINT_LABEL[joint]} moment [N m]")
    if legend:
        legend_outside(ax, title="consistent model, pedal load", fontsize="x-small",
                       title_fontsize="x-small")
    return ax


LOAD_LABEL = {"thesis": "thesis load", "park_caldwell": "Park & Caldwell",
              "kautz_low": "Kautz low", "kautz_high": "Kautz high"}
COST_LABEL = {"knee": "knee average", "hip": "hip average", "ankle": "ankle average",
              "sum": "sum of the three averages"}


def plot_optimum_cadence_map(ax: Axes, cadence_map: pd.DataFrame, *, joint,
                             published: pd.DataFrame | None = None,
                             saddle_definition="vertical", band=(95.0, 100.0),
                             line_rpm=105.0, legend=True) -> Axes:
    """Cadence of least thesis average against the modelled leg's mean crank power.

    Parameters
    ----------
    cadence_map : DataFrame
        ``optimum_cadence_vs_power.csv`` (:mod:`cyclimb.studies.published_study`): one line
        per load (colour) and foot reading (solid: vertical, dashed: horizontal) at
        ``saddle_definition``; optima at a grid edge are not drawn.
    published : DataFrame, optional
        Rows of ``published_values.csv`` to mark: MacIntosh et al.'s optimal cadences at
        the model-leg power ``model_power_W`` (half their two-leg power).
    band, line_rpm : optional
        Hull, Gonzalez & Redfield's 95-100 rpm (shaded) and Redfield & Hull's 105 rpm
        (dotted), drawn across the power axis (no power is stated for either).
    """
    sub = cadence_map[(cadence_map["joint"] == joint)
                      & (cadence_map["saddle_definition"] == saddle_definition)]
    if band is not None:
        ax.axhspan(*band, color="0.85", lw=0,
                   label=f"{band[0]:g}-{band[1]:g} rpm (Hull et al. 1988)")
    if line_rpm is not None:
        ax.axhline(line_rpm, color="0.3", ls=":", lw=1.0,
                   label=f"{line_rpm:g} rpm (Redfield & Hull)")
    loads = [k for k in LOAD_LABEL if k in set(sub["load"])]
    for k, load in enumerate(loads):
        for foot, ls in (("vertical", "-"), ("horizontal", "--")):
            g = sub[(sub["load"] == load) & (sub["foot_reference"] == foot)].sort_values("power_W")
            if g.empty:
                continue
            y = g["min_cadence_rpm"].where(g["min_location"] == "interior")
            ax.plot(g["power_W"], y, color=f"C{k}", ls=ls,
                    label=f"{LOAD_LABEL[load]}, {foot} foot")
    if published is not None and not published.empty:
        ax.plot(published["model_power_W"], published["value"], "ko", ms=4,
                label="MacIntosh et al. 2000 (at half their power)")
    ax.set_xlabel("Mean crank power, one leg [W]")
    ax.set_ylabel("Cadence of least average [rpm]")
    ax.set_title(COST_LABEL.get(joint, joint), fontsize="small")
    if legend:
        ax.legend(fontsize="xx-small", loc="upper left")
    return ax
