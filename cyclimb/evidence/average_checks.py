"""Claim checks on the averages |M| against acceleration, crank speed and saddle height
(Figs 4.6-4.10, 4.16-4.20, 4.26-4.36, 4.40, 4.48, 4.56, 4.64): trends, crossings, orderings.
Each is ``check(tables, **arguments)`` (:mod:`cyclimb.evidence.claims_checks`).
"""

from __future__ import annotations

import functools

import numpy as np

from cyclimb.evidence.claim_tables import (
    DISTAL,
    Collector,
    as_list,
    conditions,
    label,
    memo,
    reach_limits,
    rows_at,
)
from cyclimb.evidence.curve_features import (
    crossing_speed,
    linear_fit,
    relative_change,
    saddle_shape,
)


def _averages(t, cond, joint):
    """(x rows sorted, values) of the averages table at a condition, or (None, reason)."""
    rows = rows_at(t, t.averages, cond)
    if rows.empty:
        return None, "not in the sweep table"
    return rows, rows[f"{joint}_mean_abs_Nm"].to_numpy(float)


def _reachable(rows) -> bool:
    return bool(rows["reachable"].astype(bool).all())


def _curve(t, cond, joint, x):
    rows, y = _averages(t, cond, joint)
    if rows is None:
        return None, y
    if not memo(t, "reachable", rows, _reachable):
        return None, "unreachable"
    order = np.argsort(rows[x].to_numpy(float))
    return rows[x].to_numpy(float)[order], y[order]


def accel_trend(t, **args):
    """Straight-line fit of mean |M| against acceleration per joint and condition."""
    out = Collector()
    for joint in as_list(args["joint"]):
        for cond in conditions(args, drop=("accel_m_s2",)):
            x, y = _curve(t, cond, joint, "accel_m_s2")
            if x is None:
                out.skip(label(joint, cond), y)
                continue
            f = linear_fit(x, y)
            out.add(label(joint, cond), slope=f.slope, rel_change_pct=f.rel_change_pct,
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
        out = Collector()
        cond, x, why = _vs_rpm(t, args, "ankle", args["accel_m_s2"])
        if x is None:
            out.skip(label("", cond), why)
        else:
            curves = {j: _vs_rpm(t, args, j, args["accel_m_s2"])[2] for j in DISTAL}
            out.add(label("", cond), **fn(x, curves, args))
        return out.result()
    return check


@_rpm_check
def crossing_cadence(x, curves, args):
    """Crank speed where mean |M| of ``joint`` (all listed: the last to) rises through
    ``other``'s [rpm], and the fewest upward crossings."""
    speeds, counts = zip(*(crossing_speed(x, curves[j], curves[args["other"]])
                           for j in as_list(args["joint"])), strict=True)
    return {"cadence_rpm": max(speeds), "n_crossings": min(counts)}


@_rpm_check
def below_at_start(x, curves, args):
    """1 if every listed joint's mean |M| is below the ankle's at the lowest crank speed."""
    return {"below": all(curves[j][0] < curves["ankle"][0] for j in as_list(args["joints"]))}


@_rpm_check
def rpm_slopes(x, curves, args):
    """Smallest least-squares slope of mean |M| against crank speed [N m/rpm]."""
    return {"min_slope": min(linear_fit(x, curves[j]).slope for j in as_list(args["joints"]))}


def rpm_change(t, **args):
    """Largest and smallest relative change of mean |M| from the lowest to the highest
    crank speed over the listed joints and accelerations [%]."""
    out, ch = Collector(), []
    for joint in as_list(args["joints"]):
        for acc in as_list(args["accel_m_s2"]):
            cond, x, y = _vs_rpm(t, args, joint, acc)
            if x is None:
                out.skip(label(joint, cond), y)
            else:
                ch.append(relative_change(y[0], y[-1]))
    if ch:
        out.add(f"saddle {args['saddle_pct']:g} %", max_rel_change_pct=max(ch),
                min_rel_change_pct=min(ch))
    return out.result()


def accel_change(t, **args):
    """Largest relative change of mean |M| from the lowest to the highest acceleration
    over every crank speed of the averages table [%]."""
    out = Collector()
    rows = rows_at(t, t.averages, {"saddle_pct": float(args["saddle_pct"])})
    if rows.empty or not rows["reachable"].astype(bool).all():
        out.skip(f"saddle {args['saddle_pct']:g} %", "unreachable" if len(rows) else
                 "not in the sweep table")
        return out.result()
    w = rows.pivot_table(index="cadence_rpm", columns="accel_m_s2",
                         values=f"{args['joint']}_mean_abs_Nm")
    ch = relative_change(w.iloc[:, 0].to_numpy(), w.iloc[:, -1].to_numpy())
    out.add(f"saddle {args['saddle_pct']:g} %", max_rel_change_pct=np.max(ch))
    return out.result()


def joint_ordering(t, **args):
    """1 where the mean |M| of the joints follow ``order`` (largest first)."""
    out = Collector()
    for cond in conditions(args):
        rows = rows_at(t, t.averages, cond)
        if rows.empty or not rows["reachable"].astype(bool).all():
            out.skip(label("", cond), "unreachable" if len(rows) else "not in the sweep table")
            continue
        v = [rows[f"{j}_mean_abs_Nm"].iloc[0] for j in args["order"]]
        out.add(label("", cond), ordered=all(np.diff(v) < 0))
    return out.result()


def _vs_saddle(t, args, joint, acc, table=None):
    cond = {"cadence_rpm": float(args["rpm"]), "accel_m_s2": float(acc)}
    rows = rows_at(t, t.averages if table is None else table, cond)
    want = [float(p) for p in as_list(args.get("saddle_pct"))] or sorted(rows["saddle_pct"])
    got = {float(p): (bool(r), y) for p, r, y in
           zip(rows["saddle_pct"], rows["reachable"], rows[f"{joint}_mean_abs_Nm"], strict=True)}
    pct = np.array(sorted(want, reverse=True))
    y = np.array([got[p][1] if p in got and got[p][0] else np.nan for p in pct])
    return cond, pct, y


def saddle_trend(t, **args):
    """Relative change of mean |M| from the highest reachable to the lowest saddle height
    [%], and 1 if it falls at every step of lowering."""
    out = Collector()
    for acc in as_list(args["accel_m_s2"]):
        cond, pct, y = _vs_saddle(t, args, args["joint"], acc)
        for p in pct[np.isnan(y)]:
            out.skip(label(args["joint"], {**cond, "saddle_pct": p}), "unreachable")
        ok = ~np.isnan(y)
        if ok.sum() >= 2:
            out.add(label(args["joint"], cond), change_lowering_pct=relative_change(
                y[ok][0], y[ok][-1]), monotone=all(np.diff(y[ok]) < 0))
    return out.result()


#: How far [percentage points of the leg length] the linkage must close beyond the edge
#: of the heights computed for an extremum there to count as "at the grid edge": the step
#: at which the pipeline picks the nearest reachable height (data/claims_README.md).
EDGE_STEP_PCT = 0.1


def _heights(t, table, cond, joint, want=None):
    """(thesis height, computed height, mean |M|) of the reachable rows at ``cond``,
    ascending; ``want`` keeps the listed thesis heights only."""
    rows = rows_at(t, table, cond)
    rows = rows[rows["reachable"].astype(bool)]
    if want is not None:
        rows = rows[np.isin(rows["saddle_pct"].to_numpy(float), want)]
    pct = rows["saddle_pct"].to_numpy(float)
    comp = rows["saddle_computed_pct"].to_numpy(float) if "saddle_computed_pct" in rows \
        else pct
    order = np.argsort(pct)
    return pct[order], comp[order], rows[f"{joint}_mean_abs_Nm"].to_numpy(float)[order]


def _edge(i, n, computed, limits) -> bool:
    """True if index ``i`` of ``n`` ascending heights is an edge the linkage closes beyond."""
    if i not in (0, n - 1):
        return False
    if limits is None:  # no reach table: whether the model goes further is unknown
        return True
    low, high = limits
    return (i == 0 and computed - low > EDGE_STEP_PCT) or \
        (i == n - 1 and high - computed > EDGE_STEP_PCT)


def saddle_extreme(t, **args):
    """Saddle height of the largest (or smallest) mean |M|; NaN if a height is missing.

    An extremum at the lowest or highest listed height, where the linkage closes beyond
    it, is located again over the listed heights and the saddle scan (same crank speed
    and acceleration); ``at_grid_edge`` is 1 where it still lies at an edge the linkage
    closes beyond (or the scan holds no heights for the condition), so it is not found.
    """
    out = Collector()
    pick = np.argmax if args["feature"] == "max" else np.argmin
    limits = reach_limits(t)
    for acc in as_list(args["accel_m_s2"]):
        cond, pct, y = _vs_saddle(t, args, args["joint"], acc)
        if np.isnan(y).any():
            out.skip(label(args["joint"], cond), "saddle heights " + ", ".join(
                f"{p:g}" for p in pct[np.isnan(y)]) + " % unreachable")
            continue
        want = [float(p) for p in as_list(args["saddle_pct"])]
        pct, comp, y = _heights(t, t.averages, cond, args["joint"], want)
        i = int(pick(y))
        edge = _edge(i, len(y), comp[i], limits)
        if edge and t.saddle_scan is not None:
            sp, sc, sy = _heights(t, t.saddle_scan, cond, args["joint"])
            new = ~np.isin(sp, pct)
            pct, comp, y = (np.concatenate([a, b[new]]) for a, b in
                            ((pct, sp), (comp, sc), (y, sy)))
            order = np.argsort(pct)
            pct, comp, y = pct[order], comp[order], y[order]
            i = int(pick(y))
            edge = _edge(i, len(y), comp[i], limits)
        out.add(label(args["joint"], cond), saddle_pct=pct[i], at_grid_edge=float(edge))
    return out.result()


def knee_saddle_shape(t, **args):
    """Fig 4.56 shape test of mean |M_knee| against saddle height, per acceleration."""
    out = Collector()
    for acc in as_list(args["accel_m_s2"]):
        cond, pct, y = _vs_saddle(t, {**args, "saddle_pct": None}, "knee", acc)
        for p in pct[np.isnan(y)]:
            out.skip(label("knee", {**cond, "saddle_pct": p}), "unreachable")
        out.add(label("knee", cond), **saddle_shape(pct, y))
    return out.result()


def _scan(t, args, joint):
    if t.saddle_scan is None:
        return None, None, None
    return _vs_saddle(t, {**args, "saddle_pct": None}, joint, args["accel_m_s2"], t.saddle_scan)


def saddle_ordering(t, **args):
    """1 per joint if mean |M| at the ``order`` saddle heights falls in that order."""
    out = Collector()
    for joint in as_list(args["joints"]):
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
    out = Collector()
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
    out.add(label(args["joint"], cond), excess_pct=relative_change(ref[0], lo.max()))
    return out.result()
