"""Checks of the claims ledger: each picks curves out of the sweep tables and returns a
:class:`CheckValue` (named values per tested condition).

Every check has the signature ``check(tables, **arguments)`` with the arguments of the
``arguments`` column of ``data/claims.csv`` (lists where comma-separated). ``CHECKS`` maps
the ``check`` column to the function. Profile columns: ``<joint>_Nm`` (component
``total``), ``<joint>_<component>_Nm`` (torque, vertical, horizontal) and
``knee_ankle_Nm`` / ``hip_knee_Nm`` (component ``distal``); averages:
``<joint>_mean_abs_Nm`` (:mod:`cyclimb.studies.sweeps`).
"""

from __future__ import annotations

import functools
from dataclasses import dataclass, field

import numpy as np
import pandas as pd

from cyclimb.evidence import curve_features as h

#: Distal neighbour of each joint in the sweep tables' column names
#: (``knee_ankle_Nm``, ``hip_knee_Nm``: :meth:`cyclimb.model.Result.to_frame`).
DISTAL = {"ankle": None, "knee": "ankle", "hip": "knee"}
SPECIAL_CHECKS = ("untestable", "external_data")


@dataclass(frozen=True, eq=False)
class Tables:
    """The pipeline tables one model's checks read (see :mod:`cyclimb.studies.sweeps`).

    profiles, averages : ``results/sweeps/{model}/profiles.csv`` and ``averages.csv``.
    friction, reach : ``results/sweeps/friction.csv`` and ``reach.csv``.
    saddle_scan : averages at saddle heights off the sweep grid (e.g. 40 %), or None
        (``results/sweeps/{model}/saddle_scan.csv``).
    responses : ``data/subject_responses.csv`` (model-free), or None.
    segments : ``results/sweeps/segments.csv`` (segment masses and inertias), or None.
    substituted : (thesis, computed) saddle heights [%] the rows read since the last
        ``substituted.clear()`` stand in for (filled by the checks; see ``evaluate``).
    """

    model: str
    profiles: pd.DataFrame
    averages: pd.DataFrame
    friction: pd.DataFrame | None = None
    reach: pd.DataFrame | None = None
    saddle_scan: pd.DataFrame | None = None
    responses: pd.DataFrame | None = None
    segments: pd.DataFrame | None = None
    substituted: set = field(default_factory=set, repr=False)
    #: Rows already looked up by `_rows`: (table id, condition) -> (table, rows, pairs).
    row_memo: dict = field(default_factory=dict, repr=False)


@dataclass(frozen=True)
class CheckValue:
    """What a check computed: per name, one value per tested condition (``labels``);
    ``untested``: conditions it could not test, each with the reason."""

    labels: tuple[str, ...]
    values: dict[str, np.ndarray] = field(default_factory=dict)
    untested: tuple[str, ...] = ()



COND = {"rpm": "cadence_rpm", "accel_m_s2": "accel_m_s2", "saddle_pct": "saddle_pct"}
UNIT = {"cadence_rpm": "rpm", "accel_m_s2": "m/s^2", "saddle_pct": "%"}


def _list(x):
    return [] if x is None else list(x) if isinstance(x, list) else [x]


def column(joint, component="total"):
    if component == "total":
        return f"{joint}_Nm"
    if component == "distal":
        return f"{joint}_{DISTAL[joint]}_Nm"
    return f"{joint}_{component}_Nm"


def _label(joint, cond):
    txt = ", ".join(f"{v:g} {UNIT[k]}" for k, v in cond.items())
    return f"{joint} {txt}" if joint else txt


class _Collector:
    """Accumulates named values per condition and the untested conditions."""

    def __init__(self):
        self.labels, self.values, self.untested = [], {}, []

    def add(self, label, **vals):
        self.labels.append(label)
        for k, v in vals.items():
            self.values.setdefault(k, []).append(v)

    def skip(self, label, why):
        self.untested.append(f"{label} ({why})")

    def result(self):
        return CheckValue(tuple(self.labels), {k: np.asarray(v, float) for k, v in
                                               self.values.items()}, tuple(self.untested))


def _conditions(args, *, drop=()):
    """Cartesian product of the listed conditions, as dicts of table columns -> value."""
    keys = [k for k in COND if k in args and COND[k] not in drop]
    grid = [{}]
    for k in keys:
        grid = [{**g, COND[k]: float(v)} for g in grid for v in _list(args[k])]
    return grid


def _rows(t, df, cond):
    """Rows of ``df`` at ``cond`` (friction 0); records on ``t`` every thesis saddle height
    those rows were computed at another height (column ``saddle_computed_pct``).

    The claims look up the same few thousand conditions several times each; the rows (a
    read-only result: no check writes into them) and their substituted heights are kept in
    ``t.row_memo`` and replayed.
    """
    key = (id(df), tuple(cond.items()))
    hit = t.row_memo.get(key)
    if hit is None or hit[0] is not df:  # the table itself is kept, so its id is not reused
        m = np.ones(len(df), bool)
        for k, v in cond.items():
            m &= np.isclose(df[k].to_numpy(float), v)
        if "friction_coeff" in df:
            m &= df["friction_coeff"].to_numpy(float) == 0.0
        rows = df[m]
        pairs = set()
        if "saddle_computed_pct" in rows and len(rows):
            thesis = rows["saddle_pct"].to_numpy(float)
            computed = rows["saddle_computed_pct"].to_numpy(float)
            off = ~np.isclose(thesis, computed)
            pairs = set(zip(thesis[off].tolist(), computed[off].tolist(), strict=True))
        hit = t.row_memo[key] = (df, rows, frozenset(pairs))
    t.substituted.update(hit[2])
    return hit[1]


def _profile(t, cond):
    """(angles, rows) of one condition, or (None, reason)."""
    rows = _rows(t, t.profiles, cond)
    if rows.empty:
        return None, "not in the sweep table"
    if not rows["reachable"].astype(bool).all():
        return None, "unreachable"
    rows = rows.sort_values("crank_angle_deg")
    return rows["crank_angle_deg"].to_numpy(float), rows


def _profile_check(fn):
    """Wrap ``fn(a, rows, joint, args) -> dict`` into a check over every joint and
    condition; unreachable or missing conditions are recorded as untested."""
    @functools.wraps(fn)
    def check(t, **args):
        out = _Collector()
        for joint in _list(args["joint"]):
            for cond in _conditions(args):
                a, rows = _profile(t, cond)
                if a is None:
                    out.skip(_label(joint, cond), rows)
                else:
                    out.add(_label(joint, cond), **fn(a, rows, joint, args))
        return out.result()
    return check


def _y(rows, joint, args, component=None):
    return rows[column(joint, component or args.get("component", "total"))].to_numpy(float)


def _crossings(a, y, args):
    return h.zero_crossings(a, y, direction=args.get("direction", "any"))


# ----------------------------------------------------------------- profile checks
@_profile_check
def dominant_harmonic(a, rows, joint, args):
    """Cycles per revolution of the curve's largest harmonic."""
    return {"harmonic": h.dominant_cycles(_y(rows, joint, args))}


@_profile_check
def extremum_angle(a, rows, joint, args):
    """Crank angle of the maximum or minimum [deg]."""
    return {"angle_deg": h.peak_angle(a, _y(rows, joint, args), feature=args["feature"])}


@_profile_check
def extrema_angles(a, rows, joint, args):
    """Crank angles of the maximum and of the minimum [deg]."""
    y = _y(rows, joint, args)
    return {"max_deg": h.peak_angle(a, y, feature="max"),
            "min_deg": h.peak_angle(a, y, feature="min")}


@_profile_check
def zero_crossings_at(a, rows, joint, args):
    """Number of crossings and largest miss of the target angles [deg]."""
    c = _crossings(a, _y(rows, joint, args), args)
    return {"n_crossings": c.size, "max_miss_deg": h.nearest_miss(c, args["targets"])}


@_profile_check
def extremum_and_crossing(a, rows, joint, args):
    """Angle of the extremum [deg] and largest miss of the target crossings [deg]."""
    y = _y(rows, joint, args)
    return {"angle_deg": h.peak_angle(a, y, feature=args["feature"]),
            "max_miss_deg": h.nearest_miss(_crossings(a, y, args), args["targets"])}


@_profile_check
def start_and_crossing(a, rows, joint, args):
    """|y(0 deg)| as % of max|y| and largest miss of the target crossings [deg]."""
    y = _y(rows, joint, args)
    return {"start_pct": abs(y[0]) / np.max(np.abs(y)) * 100,
            "max_miss_deg": h.nearest_miss(_crossings(a, y, args), args["targets"])}


@_profile_check
def common_zero_crossings(a, rows, joint, args):
    """Crossings of the first component matched by one of the second within tol_deg."""
    first, second = (h.zero_crossings(a, _y(rows, joint, args, c)) for c in args["components"])
    n = sum(1 for x in first if second.size and np.min(h.circular_distance(second, x))
            <= args["tol_deg"])
    return {"n_shared": n}


@_profile_check
def component_ratio(a, rows, joint, args):
    """max |component| / max |total moment| [%]."""
    return {"ratio_pct": np.max(np.abs(_y(rows, joint, args))) /
            np.max(np.abs(_y(rows, joint, args, "total"))) * 100}


@_profile_check
def component_min_pct(a, rows, joint, args):
    """min(component) / max |total moment| [%]."""
    return {"min_pct": np.min(_y(rows, joint, args)) /
            np.max(np.abs(_y(rows, joint, args, "total"))) * 100}


@_profile_check
def steepest_drop(a, rows, joint, args):
    """Crank angle of the largest one-step fall [deg]."""
    return {"angle_deg": h.steepest_fall(a, _y(rows, joint, args))}


@_profile_check
def stroke_ratio(a, rows, joint, args):
    """Mean |M| over 0-180 deg / mean |M| over 180-360 deg."""
    return {"ratio": h.stroke_ratio(a, _y(rows, joint, args))}


@_profile_check
def component_ranking(a, rows, joint, args):
    """1 if the named components rank first and second by RMS among the components."""
    comps = ["torque", "vertical", "horizontal", "distal"]
    rms = [np.sqrt(np.mean(_y(rows, joint, args, c) ** 2)) for c in comps]
    rank = [comps[i] for i in np.argsort(rms)[::-1]]
    return {"first_ok": rank[0] == args["first"], "second_ok": rank[1] == args["second"]}


def _similarity(t, args, vary):
    """Per joint and group of the other conditions: smallest correlation with the
    reference profile (first reachable value of ``vary``) and largest deviation [% of its
    max |y|]; also the relative change of max |y| from the reference to the last one."""
    out = _Collector()
    key = {"cadence_rpm": "rpm", "saddle_pct": "saddle_pct", "accel_m_s2": "accel_m_s2"}[vary]
    for joint in _list(args["joint"]):
        for cond in _conditions(args, drop=(vary,)):
            curves = []
            for v in _list(args[key]):
                a, rows = _profile(t, {**cond, vary: float(v)})
                if a is None:
                    out.skip(_label(joint, {**cond, vary: float(v)}), rows)
                else:
                    curves.append(_y(rows, joint, args))
            if len(curves) < 2:
                continue
            ref = curves[0]
            out.add(_label(joint, cond) if cond else joint,
                    min_correlation=min(h.correlation(ref, c) for c in curves[1:]),
                    spread_pct=max(np.max(np.abs(c - ref)) for c in curves[1:])
                    / np.max(np.abs(ref)) * 100,
                    rel_change_pct=h.relative_change(np.max(np.abs(ref)),
                                                     np.max(np.abs(curves[-1]))))
    return out.result()


def profile_similarity(t, **args):
    """Shape and size agreement of the profiles along ``vary``."""
    cv = _similarity(t, args, args["vary"])
    return CheckValue(cv.labels, {k: cv.values[k] for k in ("min_correlation", "spread_pct")
                                  if k in cv.values}, cv.untested)


def amplitude_change(t, **args):
    """Relative change of max |component| along ``vary`` [%] and smallest correlation."""
    cv = _similarity(t, args, args["vary"])
    return CheckValue(cv.labels, {k: cv.values[k] for k in ("rel_change_pct", "min_correlation")
                                  if k in cv.values}, cv.untested)


def accel_shape_similarity(t, **args):
    """Figs 4.66-4.68: ankle at 10 rpm, knee and hip at 64 rpm, 0 vs 3 and 5 m/s^2."""
    parts = [_similarity(t, {**args, "joint": j, "rpm": r, "accel_m_s2": [0.0, 3.0, 5.0],
                             "component": "total"}, "accel_m_s2")
             for j, r in (("ankle", 10.0), ("knee", 64.0), ("hip", 64.0))]
    return CheckValue(sum((p.labels for p in parts), ()),
                      {"min_correlation": np.concatenate([p.values.get("min_correlation", [])
                                                          for p in parts])},
                      sum((p.untested for p in parts), ()))


# ----------------------------------------------------------------- average checks
def _averages(t, cond, joint):
    """(x rows sorted, values) of the averages table at a condition, or (None, reason)."""
    rows = _rows(t, t.averages, cond)
    if rows.empty:
        return None, "not in the sweep table"
    return rows, rows[f"{joint}_mean_abs_Nm"].to_numpy(float)


def _curve(t, cond, joint, x):
    rows, y = _averages(t, cond, joint)
    if rows is None:
        return None, y
    if not rows["reachable"].astype(bool).all():
        return None, "unreachable"
    order = np.argsort(rows[x].to_numpy(float))
    return rows[x].to_numpy(float)[order], y[order]


def accel_trend(t, **args):
    """Straight-line fit of mean |M| against acceleration per joint and condition."""
    out = _Collector()
    for joint in _list(args["joint"]):
        for cond in _conditions(args, drop=("accel_m_s2",)):
            x, y = _curve(t, cond, joint, "accel_m_s2")
            if x is None:
                out.skip(_label(joint, cond), y)
                continue
            f = h.linear_fit(x, y)
            out.add(_label(joint, cond), slope=f.slope, rel_change_pct=f.rel_change_pct,
                    abs_rel_change_pct=abs(f.rel_change_pct), nonlinearity_pct=f.nonlinearity_pct)
    return out.result()


def _vs_rpm(t, args, joint, accel):
    cond = {"accel_m_s2": float(accel), "saddle_pct": float(args["saddle_pct"])}
    return cond, *_curve(t, cond, joint, "cadence_rpm")


def _rpm_check(fn):
    """Wrap ``fn(x, curves, args) -> dict`` into a check of mean |M| against crank speed
    at one acceleration and saddle height; ``curves`` maps ankle, knee, hip to arrays."""
    @functools.wraps(fn)
    def check(t, **args):
        out = _Collector()
        cond, x, why = _vs_rpm(t, args, "ankle", args["accel_m_s2"])
        if x is None:
            out.skip(_label("", cond), why)
        else:
            curves = {j: _vs_rpm(t, args, j, args["accel_m_s2"])[2] for j in DISTAL}
            out.add(_label("", cond), **fn(x, curves, args))
        return out.result()
    return check


@_rpm_check
def crossing_cadence(x, curves, args):
    """Crank speed where mean |M| of ``joint`` (all listed: the last to) rises through
    ``other``'s [rpm], and the fewest upward crossings."""
    speeds, counts = zip(*(h.crossing_speed(x, curves[j], curves[args["other"]])
                           for j in _list(args["joint"])), strict=True)
    return {"cadence_rpm": max(speeds), "n_crossings": min(counts)}


@_rpm_check
def below_at_start(x, curves, args):
    """1 if every listed joint's mean |M| is below the ankle's at the lowest crank speed."""
    return {"below": all(curves[j][0] < curves["ankle"][0] for j in _list(args["joints"]))}


@_rpm_check
def rpm_slopes(x, curves, args):
    """Smallest least-squares slope of mean |M| against crank speed [N m/rpm]."""
    return {"min_slope": min(h.linear_fit(x, curves[j]).slope for j in _list(args["joints"]))}


def rpm_change(t, **args):
    """Largest and smallest relative change of mean |M| from the lowest to the highest
    crank speed over the listed joints and accelerations [%]."""
    out, ch = _Collector(), []
    for joint in _list(args["joints"]):
        for acc in _list(args["accel_m_s2"]):
            cond, x, y = _vs_rpm(t, args, joint, acc)
            if x is None:
                out.skip(_label(joint, cond), y)
            else:
                ch.append(h.relative_change(y[0], y[-1]))
    if ch:
        out.add(f"saddle {args['saddle_pct']:g} %", max_rel_change_pct=max(ch),
                min_rel_change_pct=min(ch))
    return out.result()


def accel_change(t, **args):
    """Largest relative change of mean |M| from the lowest to the highest acceleration
    over every crank speed of the averages table [%]."""
    out = _Collector()
    rows = _rows(t, t.averages, {"saddle_pct": float(args["saddle_pct"])})
    if rows.empty or not rows["reachable"].astype(bool).all():
        out.skip(f"saddle {args['saddle_pct']:g} %", "unreachable" if len(rows) else
                 "not in the sweep table")
        return out.result()
    w = rows.pivot_table(index="cadence_rpm", columns="accel_m_s2",
                         values=f"{args['joint']}_mean_abs_Nm")
    ch = h.relative_change(w.iloc[:, 0].to_numpy(), w.iloc[:, -1].to_numpy())
    out.add(f"saddle {args['saddle_pct']:g} %", max_rel_change_pct=np.max(ch))
    return out.result()


def joint_ordering(t, **args):
    """1 where the mean |M| of the joints follow ``order`` (largest first)."""
    out = _Collector()
    for cond in _conditions(args):
        rows = _rows(t, t.averages, cond)
        if rows.empty or not rows["reachable"].astype(bool).all():
            out.skip(_label("", cond), "unreachable" if len(rows) else "not in the sweep table")
            continue
        v = [rows[f"{j}_mean_abs_Nm"].iloc[0] for j in args["order"]]
        out.add(_label("", cond), ordered=all(np.diff(v) < 0))
    return out.result()


def _vs_saddle(t, args, joint, acc, table=None):
    cond = {"cadence_rpm": float(args["rpm"]), "accel_m_s2": float(acc)}
    rows = _rows(t, t.averages if table is None else table, cond)
    want = [float(p) for p in _list(args.get("saddle_pct"))] or sorted(rows["saddle_pct"])
    got = {float(p): (bool(r), y) for p, r, y in
           zip(rows["saddle_pct"], rows["reachable"], rows[f"{joint}_mean_abs_Nm"], strict=True)}
    pct = np.array(sorted(want, reverse=True))
    y = np.array([got[p][1] if p in got and got[p][0] else np.nan for p in pct])
    return cond, pct, y


def saddle_trend(t, **args):
    """Relative change of mean |M| from the highest reachable to the lowest saddle height
    [%], and 1 if it falls at every step of lowering."""
    out = _Collector()
    for acc in _list(args["accel_m_s2"]):
        cond, pct, y = _vs_saddle(t, args, args["joint"], acc)
        for p in pct[np.isnan(y)]:
            out.skip(_label(args["joint"], {**cond, "saddle_pct": p}), "unreachable")
        ok = ~np.isnan(y)
        if ok.sum() >= 2:
            out.add(_label(args["joint"], cond), change_lowering_pct=h.relative_change(
                y[ok][0], y[ok][-1]), monotone=all(np.diff(y[ok]) < 0))
    return out.result()


def saddle_extreme(t, **args):
    """Saddle height of the largest (or smallest) mean |M|; NaN if a height is missing."""
    out = _Collector()
    for acc in _list(args["accel_m_s2"]):
        cond, pct, y = _vs_saddle(t, args, args["joint"], acc)
        if np.isnan(y).any():
            out.skip(_label(args["joint"], cond), "saddle heights " + ", ".join(
                f"{p:g}" for p in pct[np.isnan(y)]) + " % unreachable")
            continue
        i = np.argmax(y) if args["feature"] == "max" else np.argmin(y)
        out.add(_label(args["joint"], cond), saddle_pct=pct[i])
    return out.result()


def knee_saddle_shape(t, **args):
    """Fig 4.56 shape test of mean |M_knee| against saddle height, per acceleration."""
    out = _Collector()
    for acc in _list(args["accel_m_s2"]):
        cond, pct, y = _vs_saddle(t, {**args, "saddle_pct": None}, "knee", acc)
        for p in pct[np.isnan(y)]:
            out.skip(_label("knee", {**cond, "saddle_pct": p}), "unreachable")
        out.add(_label("knee", cond), **h.saddle_shape(pct, y))
    return out.result()


def _scan(t, args, joint):
    if t.saddle_scan is None:
        return None, None, None
    return _vs_saddle(t, {**args, "saddle_pct": None}, joint, args["accel_m_s2"], t.saddle_scan)


def saddle_ordering(t, **args):
    """1 per joint if mean |M| at the ``order`` saddle heights falls in that order."""
    out = _Collector()
    for joint in _list(args["joints"]):
        cond, pct, y = _scan(t, args, joint)
        val = {} if pct is None else dict(zip(pct, y, strict=True))
        v = [val.get(float(p), np.nan) for p in args["order"]]
        if np.isnan(v).any():
            gone = [f"{p:g}" for p, x in zip(args["order"], v, strict=True) if np.isnan(x)]
            out.skip(joint, f"saddle heights {', '.join(gone)} % unreachable or not scanned")
            continue
        out.add(joint, ordered=all(np.diff(v) < 0))
    return out.result()


def below_saddle_excess(t, **args):
    """Largest mean |M| below ``below`` % relative to the value at ``ref`` % [%]."""
    out = _Collector()
    cond, pct, y = _scan(t, args, args["joint"])
    if pct is None:
        out.skip(args["joint"], "no saddle scan table")
        return out.result()
    lo = y[(pct < args["below"]) & ~np.isnan(y)]
    ref = y[np.isclose(pct, args["ref"])]
    if lo.size == 0 or ref.size == 0 or np.isnan(ref[0]):
        out.skip(args["joint"], f"no reachable height below {args['below']:g} % or at "
                 f"{args['ref']:g} %")
        return out.result()
    out.add(_label(args["joint"], cond), excess_pct=h.relative_change(ref[0], lo.max()))
    return out.result()


# ------------------------------------------------------------- other tables
def reach_lower_bound(t, **args):
    """Lowest reachable saddle height under the options of the sweep tables [%]."""
    out = _Collector()
    opts = dict(kv.split("=") for kv in t.profiles["options"].iloc[0].split(";"))
    r = t.reach[t.reach["model"] == t.model]
    for key in ("saddle_definition", "foot_reference", "knee_branch", "quadratic_constant"):
        if key in r and opts.get(key, "as_printed") != "as_printed":
            col = r[key].fillna("").astype(str)
            if (col == opts[key]).any():  # printed rows leave unused options empty
                r = r[col == opts[key]]
    out.add(f"{t.model}, {opts['saddle_definition']}", min_reachable_pct=float(
        r["low_pct"].iloc[0]))
    return out.result()


def friction_linearity(t, **args):
    """Straight-line fit of the eq. 3.15 force against friction, per acceleration."""
    out = _Collector()
    for acc, g in t.friction.groupby("accel_m_s2", sort=True):
        f = h.linear_fit(g["friction_coeff"], g["propulsive_force_N"])
        out.add(f"{acc:g} m/s^2", slope=f.slope, nonlinearity_pct=f.nonlinearity_pct)
    return out.result()


def subject_ordering(t, **args):
    """1 per joint if the subjects' mean rating follows ``order`` (highest first)."""
    out = _Collector()
    mean = t.responses.groupby(["joint", "saddle_pct"])["response"].mean()
    for joint in ("ankle", "knee", "hip"):
        v = [mean.loc[(joint, float(p))] for p in args["order"]]
        out.add(joint, ordered=all(np.diff(v) < 0))
    return out.result()


def segment_order(t, **args):
    """1 if the thigh is the heaviest segment, 1 if its centroidal inertia is largest, under
    the anthropometric table of the sweep (``results/sweeps/segments.csv``)."""
    opts = dict(kv.split("=") for kv in t.profiles["options"].iloc[0].split(";"))
    out = _Collector()
    if t.segments is None:
        out.skip(opts["anthropometry"], "segments table not given")
        return out.result()
    s = t.segments[t.segments["anthropometry"] == opts["anthropometry"]].set_index("segment")
    m, inertia = s["mass_kg"], s["inertia_kg_m2"]
    out.add(opts["anthropometry"],
            thigh_heaviest=float(m["thigh"]) > max(float(m["shank"]), float(m["foot"])),
            thigh_most_inertia=float(inertia["thigh"]) > max(float(inertia["shank"]),
                                                            float(inertia["foot"])))
    return out.result()


CHECKS = {f.__name__: f for f in (
    dominant_harmonic, extremum_angle, extrema_angles, zero_crossings_at,
    extremum_and_crossing, start_and_crossing, common_zero_crossings, component_ratio,
    component_min_pct, steepest_drop, stroke_ratio, component_ranking, profile_similarity,
    amplitude_change, accel_shape_similarity, accel_trend, crossing_cadence, below_at_start,
    rpm_slopes, rpm_change, accel_change, joint_ordering, saddle_trend, saddle_extreme,
    knee_saddle_shape, saddle_ordering, below_saddle_excess, reach_lower_bound,
    friction_linearity, subject_ordering, segment_order)}
CHECKS = {**CHECKS, **{k: None for k in SPECIAL_CHECKS}}
