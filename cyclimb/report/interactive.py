"""The explorer page of the report: the sweep tables as a standalone, offline Bokeh page.

`explorer_document` turns the pipeline's tables -- per model the crank-cycle profiles
(``results/sweeps/<model>/profiles.csv``), the averages against crank speed
(``averages.csv``) and the linkage's joint positions (``results/explore/<model>/poses.csv``)
-- into sliders and plots that redraw in the browser by slicing the tables (a CustomJS
callback; nothing is computed in the page). `write_page` writes one HTML file with BokehJS
inline, so it opens from the file system with no kernel, server or network.

The grid is the tables' own: crank speeds, accelerations and saddle heights of the
profiles (config ``sweep.profile_rpm``, ``sweep.profile_accel_m_s2``, ``sweep.saddle_pct``),
every crank speed of the averages (``sweep.cadence_rpm``). A thesis height computed at
another one is labelled as on the figures; an unreachable one shows a message instead of
curves.

Named models the browser test reads back: ``cycle_<model>`` (the plotted crank cycle),
``averages_<model>`` (the plotted averages), ``linkage`` (the drawn points), ``status``
(the message), the widgets ``rpm``, ``accel``, ``saddle``, ``angle``, ``model``.
"""

from __future__ import annotations

import hashlib
import json
import re
from collections.abc import Mapping
from pathlib import Path

import numpy as np
import pandas as pd

JOINTS = ("ankle", "knee", "hip")
#: Components of each joint's moment as the sweep tables name them, and how the page does.
COMPONENTS = {
    "ankle": {"torque": "pedal torque", "vertical": "vertical force",
              "horizontal": "horizontal force"},
    "knee": {"torque": "pedal torque", "vertical": "vertical force",
             "horizontal": "horizontal force", "ankle": "ankle moment"},
    "hip": {"torque": "pedal torque", "vertical": "vertical force",
            "horizontal": "horizontal force", "knee": "knee moment"},
}
POINTS = ("crank", "pedal", "ankle", "knee", "hip")
KEYS = ["cadence_rpm", "accel_m_s2", "saddle_pct"]
#: The colours of ``paper.mplstyle``'s cycle, joints first.
JOINT_COLORS = {"ankle": "#0C5DA5", "knee": "#00B945", "hip": "#FF9500"}
COMPONENT_COLORS = ["#FF2C00", "#845B97", "#474747", "#9e9e9e"]
WARN, QUIET = "#B00020", "#474747"  # the figures' colour for a substitution; plain text
MODEL_DASH = {"consistent": "solid", "printed": "dashed"}


def moment_columns() -> list[str]:
    """Columns of a profiles table the page carries: each joint's total and components."""
    return [c for j in JOINTS for c in [f"{j}_Nm", *(f"{j}_{k}_Nm" for k in COMPONENTS[j])]]


def _axis(df: pd.DataFrame, col: str) -> list[float]:
    return sorted(float(v) for v in df[col].unique())


def _full_grid(df: pd.DataFrame, keys: list[str], what: str) -> pd.DataFrame:
    """``df`` sorted by ``keys``, checked to hold each combination of their values once."""
    n = int(np.prod([df[k].nunique() for k in keys]))
    if len(df.drop_duplicates(keys)) != len(df) or len(df) != n:
        raise ValueError(f"{what}: expected one row for each of the {n} combinations of "
                         f"{', '.join(keys)}, found {len(df)} rows")
    return df.sort_values(keys, kind="stable").reset_index(drop=True)


def status_text(model: str, nominal: float, computed: float, reachable: bool,
                reach_range: str = "") -> str:
    """What the page says about one model at one thesis saddle height ('' when drawn as is).

    >>> status_text("consistent", 100, 99.4, True)
    'Consistent model: drawn at 99.4 %, the nearest the linkage reaches to 100 % (E-REACH).'
    """
    name = f"{model.capitalize()} model"
    if not reachable:
        where = f" (it closes from {reach_range})" if reach_range else ""
        return (f"{name}: {nominal:g} % is not reachable, the linkage cannot close at every "
                f"crank angle{where}; nothing is drawn.")
    if not np.isclose(nominal, computed):
        return (f"{name}: drawn at {computed:g} %, the nearest the linkage reaches to "
                f"{nominal:g} % (E-REACH).")
    return ""


def page_data(profiles: Mapping[str, pd.DataFrame], averages: Mapping[str, pd.DataFrame],
              poses: Mapping[str, pd.DataFrame], *,
              reach_ranges: Mapping[str, str] | None = None) -> dict:
    """The tables cut to the page's grid: flat arrays in a fixed order, plus the grid.

    Profiles are ordered by crank speed, acceleration, saddle height and crank angle;
    averages by acceleration, saddle height and crank speed; poses by saddle height and
    crank angle; so the page finds a condition's rows by arithmetic on grid indices.
    Every model must share the grid. Rows at a friction other than the tables' first are
    left out (the page has no friction control).
    """
    models = list(profiles)
    ref = None
    out = {"models": models, "profiles": {}, "averages": {}, "poses": {}, "status": {}}
    for m in models:
        prof = profiles[m]
        prof = prof[prof["friction_coeff"] == prof["friction_coeff"].min()]
        avg = averages[m]
        avg = avg[avg["friction_coeff"] == avg["friction_coeff"].min()]
        prof = _full_grid(prof, [*KEYS, "crank_angle_deg"], f"{m} profiles")
        grid = {"rpm": _axis(prof, "cadence_rpm"), "accel": _axis(prof, "accel_m_s2"),
                "saddle": _axis(prof, "saddle_pct"), "angles": _axis(prof, "crank_angle_deg")}
        avg = avg[avg["saddle_pct"].isin(grid["saddle"])]
        avg = _full_grid(avg, ["accel_m_s2", "saddle_pct", "cadence_rpm"], f"{m} averages")
        grid["cadence"] = _axis(avg, "cadence_rpm")
        grid["avg_accel"] = _axis(avg, "accel_m_s2")
        missing = sorted(set(grid["accel"]) - set(grid["avg_accel"]))
        if missing:
            raise ValueError(f"{m} averages: no rows at acceleration {missing} m/s^2")
        pose = poses[m][poses[m]["saddle_pct"].isin(grid["saddle"])]
        pose = _full_grid(pose, ["saddle_pct", "crank_angle_deg"], f"{m} poses")
        if _axis(pose, "crank_angle_deg") != grid["angles"] or \
                _axis(pose, "saddle_pct") != grid["saddle"]:
            raise ValueError(f"{m} poses: saddle heights or crank angles differ from the "
                             "profiles'")
        if ref is None:
            ref = grid
        elif grid != ref:
            raise ValueError(f"{m}: the tables' grid differs from {models[0]}'s")
        out["profiles"][m] = {c: prof[c].to_numpy(float) for c in moment_columns()}
        out["averages"][m] = {f"{j}_mean_abs_Nm": avg[f"{j}_mean_abs_Nm"].to_numpy(float)
                              for j in JOINTS}
        out["poses"][m] = {f"{p}_{a}_m": pose[f"{p}_{a}_m"].to_numpy(float)
                           for p in POINTS for a in "xy"}
        per = prof.groupby("saddle_pct", sort=True).agg(
            computed=("saddle_computed_pct", "first"), reachable=("reachable", "all"))
        out["status"][m] = [status_text(m, s, float(r.computed), bool(r.reachable),
                                        (reach_ranges or {}).get(m, ""))
                            for s, r in per.iterrows()]
    out["grid"] = ref
    return out


def _index(values: list[float], wanted, default: int = 0) -> int:
    hits = [i for i, v in enumerate(values) if wanted is not None and np.isclose(v, wanted)]
    return hits[0] if hits else default


CALLBACK = """
const g = meta.grid, n = g.angles.length, nr = g.rpm.length, na = g.accel.length;
const ns = g.saddle.length, nc = g.cadence.length;
const ir = rpm.value, ia = accel.value, is = saddle.value;
const m = meta.models[model.active];
rpm.title = `Crank speed: ${g.rpm[ir]} rpm`;
accel.title = `Acceleration: ${g.accel[ia]} m/s\u00b2`;
saddle.title = `Saddle height: ${g.saddle[is]} % of leg length`;
const p0 = ((ir * na + ia) * ns + is) * n;
const iaa = g.avg_accel.indexOf(g.accel[ia]);
const a0 = (iaa * ns + is) * nc;
for (const name of meta.models) {
  const store = profiles[name].data, d = {crank_angle_deg: g.angles};
  for (const c of meta.columns) d[c] = store[c].slice(p0, p0 + n);
  cycle[name].data = d;
  const av = averages[name].data, e = {cadence_rpm: g.cadence};
  for (const j of meta.joints) e[`${j}_mean_abs_Nm`] = av[`${j}_mean_abs_Nm`].slice(a0, a0 + nc);
  avgview[name].data = e;
}
for (const r of comps[meta.models[0]]) r.visible = model.active == 0;
for (const r of comps[meta.models[1]] || []) r.visible = model.active == 1;
const k = Math.round(angle.value / (360 / n)) % n;
const pose = poses[m].data, x = [], y = [];
for (const pt of meta.points) {
  x.push(pose[`${pt}_x_m`][is * n + k]);
  y.push(pose[`${pt}_y_m`][is * n + k]);
}
linkage.data = {x: x, y: y, point: meta.points};
for (const s of angle_spans) s.location = angle.value;
rpm_span.location = g.rpm[ir];
const msgs = meta.models.map(name => meta.status[name][is]).filter(t => t);
if (x.some(v => !Number.isFinite(v)))
  msgs.push(`${m.charAt(0).toUpperCase() + m.slice(1)} model: the linkage cannot close at ` +
            `${angle.value} deg at this saddle height, so no pose is drawn.`);
status.styles = {color: msgs.length ? meta.warn : meta.quiet, "font-size": "13px"};
status.text = msgs.length ? msgs.map(t => `<p>${t}</p>`).join("") :
  "<p>Every model is drawn at the chosen conditions.</p>";
linkage_plot.title.text = `Linkage at ${angle.value} deg, ${m} model`;
window.cyclimbExplorerUpdated = (window.cyclimbExplorerUpdated || 0) + 1;
"""


def explorer_document(data: dict, *, claimed: Mapping[str, float] | None = None,
                      start: Mapping | None = None):
    """The page as a Bokeh document, from `page_data`.

    ``claimed``: joint -> crank speed [rpm] at which the thesis says it crosses the
    ankle average (section 4.5, Fig 4.36), drawn on the averages plot. ``start``: the
    first state (``rpm``, ``accel``, ``saddle``, ``angle``: the nearest grid values;
    ``model``: whose parts and linkage are shown). The page draws it when it opens, with
    the same callback as every later move.
    """
    from bokeh.document import Document
    from bokeh.events import DocumentReady
    from bokeh.layouts import column, gridplot, row
    from bokeh.models import (
        ColumnDataSource,
        CustomJS,
        Div,
        Label,
        Legend,
        RadioButtonGroup,
        Slider,
        Span,
    )
    from bokeh.plotting import figure

    g, models = data["grid"], data["models"]
    start = dict(start or {})
    ir = _index(g["rpm"], start.get("rpm"))
    ia = _index(g["accel"], start.get("accel"))
    is_ = _index(g["saddle"], start.get("saddle"), len(g["saddle"]) - 1)
    step = 360.0 / len(g["angles"])
    angle0 = float(g["angles"][_index(g["angles"], start.get("angle"))])

    store = {m: ColumnDataSource(data["profiles"][m], name=f"profiles_{m}") for m in models}
    avg_store = {m: ColumnDataSource(data["averages"][m], name=f"averages_table_{m}")
                 for m in models}
    pose_store = {m: ColumnDataSource(data["poses"][m], name=f"poses_{m}") for m in models}
    cycle = {m: ColumnDataSource({"crank_angle_deg": [], **{c: [] for c in moment_columns()}},
                                 name=f"cycle_{m}") for m in models}
    avgview = {m: ColumnDataSource({"cadence_rpm": [], **{f"{j}_mean_abs_Nm": [] for j in JOINTS}},
                                   name=f"averages_{m}") for m in models}
    linkage = ColumnDataSource({"x": [], "y": [], "point": []}, name="linkage")

    tools = "pan,wheel_zoom,box_zoom,reset,save"
    comps: dict[str, list] = {m: [] for m in models}
    spans, cycle_figs = [], []
    for j in JOINTS:
        f = figure(width=380, height=380, title=f"{j.capitalize()} moment over the crank cycle",
                   x_axis_label="crank angle (deg)", y_axis_label="moment (N m)",
                   x_range=(0, 360), tools=tools, name=f"plot_{j}")
        f.xaxis.ticker = list(range(0, 361, 90))
        items = []
        for m in models:
            r = f.line("crank_angle_deg", f"{j}_Nm", source=cycle[m], line_width=2.5,
                       color=JOINT_COLORS[j], line_dash=MODEL_DASH.get(m, "dotdash"))
            items.append((f"total, {m}", [r]))
        for m in models:
            for k, (comp, label) in enumerate(COMPONENTS[j].items()):
                r = f.line("crank_angle_deg", f"{j}_{comp}_Nm", source=cycle[m], line_width=1.2,
                           color=COMPONENT_COLORS[k], line_dash=MODEL_DASH.get(m, "dotdash"),
                           visible=(m == models[0]))
                comps[m].append(r)
                items.append((f"{label}, {m}", [r]))
        span = Span(location=angle0, dimension="height", line_color="#474747",
                    line_dash="dotted", line_width=1)
        f.add_layout(span)
        spans.append(span)
        f.add_layout(Legend(items=items, label_text_font_size="8pt", spacing=0, padding=2,
                            click_policy="hide", ncols=2, label_height=12, glyph_height=12,
                            margin=4), "below")
        cycle_figs.append(f)

    fa = figure(width=750, height=320, title="Average moment against crank speed (Fig 4.36)",
                toolbar_location="above",
                x_axis_label="crank speed (rpm)", y_axis_label="average |moment| (N m)",
                tools=tools, name="plot_averages")
    items = []
    for m in models:
        for j in JOINTS:
            r = fa.line("cadence_rpm", f"{j}_mean_abs_Nm", source=avgview[m], line_width=2,
                        color=JOINT_COLORS[j], line_dash=MODEL_DASH.get(m, "dotdash"))
            items.append((f"{j}, {m}", [r]))
    for joint, rpm in (claimed or {}).items():
        fa.add_layout(Span(location=rpm, dimension="height", line_color=JOINT_COLORS[joint],
                           line_dash="dotdash", line_width=1.5))
        fa.add_layout(Label(x=rpm, y=5, y_units="screen", x_offset=3, text_font_size="8pt",
                            text=f"thesis: {joint} crosses ankle at {rpm:g} rpm",
                            text_color=JOINT_COLORS[joint], angle=np.pi / 2))
    rpm_span = Span(location=g["rpm"][ir], dimension="height", line_color="#474747",
                    line_width=1, line_dash="dotted")
    fa.add_layout(rpm_span)
    fa.add_layout(Legend(items=items, label_text_font_size="8pt", spacing=0, padding=4,
                         click_policy="hide"), "right")

    # equal scales: 250 px per metre on both axes
    fl = figure(frame_width=300, frame_height=330, title="Linkage",
                x_axis_label="forward of the crank axis (m)", y_axis_label="height above the "
                "crank axis (m)", tools=tools, x_range=(-0.45, 0.75), y_range=(-0.3, 1.02),
                name="plot_linkage")
    t = np.linspace(0, 2 * np.pi, 73)
    l_c = float(np.nanmax(np.hypot(data["poses"][models[0]]["pedal_x_m"],
                                   data["poses"][models[0]]["pedal_y_m"])))
    fl.line(l_c * np.sin(t), l_c * np.cos(t), color="#9e9e9e", line_dash="dotted")
    fl.line("x", "y", source=linkage, line_width=4, color="#0C5DA5")
    fl.scatter("x", "y", source=linkage, size=8, color="#FF2C00")

    w_rpm = Slider(start=0, end=len(g["rpm"]) - 1, step=1, value=ir, show_value=False,
                   title="", name="rpm", width=370)
    w_acc = Slider(start=0, end=max(len(g["accel"]) - 1, 1), step=1, value=ia,
                   show_value=False, title="", name="accel", width=370,
                   disabled=len(g["accel"]) == 1)
    w_sad = Slider(start=0, end=len(g["saddle"]) - 1, step=1, value=is_, show_value=False,
                   title="", name="saddle", width=370)
    w_ang = Slider(start=0, end=360 - step, step=step, value=angle0,
                   title="Crank angle (deg), for the linkage", name="angle", width=370)
    first = models.index(start["model"]) if start.get("model") in models else 0
    w_mod = RadioButtonGroup(labels=[f"{m} model" for m in models], active=first,
                             name="model")
    status = Div(text="", width=750, name="status")
    meta = {"grid": g, "models": models, "columns": moment_columns(), "joints": list(JOINTS),
            "points": list(POINTS), "status": data["status"], "warn": WARN, "quiet": QUIET}
    cb = CustomJS(args=dict(meta=meta, profiles=store, averages=avg_store, poses=pose_store,
                            cycle=cycle, avgview=avgview, linkage=linkage, comps=comps,
                            angle_spans=spans, rpm_span=rpm_span, status=status, rpm=w_rpm,
                            accel=w_acc, saddle=w_sad, angle=w_ang, model=w_mod,
                            linkage_plot=fl), code=CALLBACK)
    for w in (w_rpm, w_acc, w_sad, w_ang):
        w.js_on_change("value", cb)
    w_mod.js_on_change("active", cb)
    model_label = Div(text="Components and linkage of:", name="model_label")
    controls = column(row(w_rpm, w_acc), row(w_sad, w_ang), row(model_label, w_mod), status)
    plots = gridplot([[cycle_figs[0], cycle_figs[1]], [cycle_figs[2], fl]],
                     toolbar_location="above", merge_tools=True)
    doc = Document()
    doc.add_root(column(controls, plots, fa, name="explorer"))
    doc.js_on_event(DocumentReady, cb)  # the first state, drawn as every later one
    return doc


def write_page(doc, path: str | Path, *, title: str = "Explore the model") -> Path:
    """One HTML file with BokehJS inline (no network request), byte-stable for one input.

    Bokeh gives the document and its div random ids, and its models ids that count up
    within a process; they are replaced by ids derived from the page's content and order,
    so the same tables give the same file.
    """
    from bokeh.embed import file_html
    from bokeh.resources import INLINE

    html = file_html(doc, INLINE, title=title)
    # model ids count up within a process: number them by first appearance instead
    order = list(dict.fromkeys(re.findall(r'(?<=")p\d+(?=")', html)))
    rename = {old: f"p{1000 + k}" for k, old in enumerate(order)}
    html = re.sub(r'(?<=")p\d+(?=")', lambda m: rename[m.group(0)], html)
    ids = list(dict.fromkeys(re.findall(
        r"[0-9a-f]{8}-[0-9a-f]{4}-[0-9a-f]{4}-[0-9a-f]{4}-[0-9a-f]{12}", html)))
    digest = hashlib.sha256(re.sub(r"[0-9a-f-]{36}", "", html).encode()).hexdigest()
    for k, old in enumerate(ids):
        h = hashlib.sha256(f"{digest}{k}".encode()).hexdigest()
        html = html.replace(old, f"{h[:8]}-{h[8:12]}-{h[12:16]}-{h[16:20]}-{h[20:32]}")
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_suffix(".tmp")
    tmp.write_text(html, encoding="utf-8")
    tmp.replace(path)
    return path


def grid_summary(data: dict) -> str:
    """The page's grid in one JSON line (for the pipeline's log)."""
    return json.dumps(data["grid"])
