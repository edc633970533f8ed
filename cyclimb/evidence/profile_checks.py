"""Claim checks on the shape of joint-moment profiles over the crank cycle (Figs 4.1-4.5,
4.11-4.15, 4.21-4.25, 4.37-4.64): extrema, zero crossings, components, similarity across
conditions. Each is ``check(tables, **arguments)`` (:mod:`cyclimb.evidence.claims_checks`).
"""

from __future__ import annotations

import functools

import numpy as np

from cyclimb.evidence import curve_features
from cyclimb.evidence.claim_tables import (
    CheckValue,
    Collector,
    as_list,
    column,
    conditions,
    label,
    memo,
    rows_at,
)


def _profile(t, cond):
    """(angles, rows) of one condition, or (None, reason)."""
    return memo(t, "profile", rows_at(t, t.profiles, cond), _sorted_profile)


def _sorted_profile(rows):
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
        out = Collector()
        for joint in as_list(args["joint"]):
            for cond in conditions(args):
                a, rows = _profile(t, cond)
                if a is None:
                    out.skip(label(joint, cond), rows)
                else:
                    out.add(label(joint, cond), **fn(a, rows, joint, args))
        return out.result()
    return check


def _y(rows, joint, args, component=None):
    return rows[column(joint, component or args.get("component", "total"))].to_numpy(float)


def _crossings(a, y, args):
    return curve_features.zero_crossings(a, y, direction=args.get("direction", "any"))



@_profile_check
def dominant_harmonic(a, rows, joint, args):
    """Cycles per revolution of the curve's largest harmonic."""
    return {"harmonic": curve_features.dominant_cycles(_y(rows, joint, args))}


@_profile_check
def extremum_angle(a, rows, joint, args):
    """Crank angle of the maximum or minimum [deg]."""
    y = _y(rows, joint, args)
    return {"angle_deg": curve_features.peak_angle(a, y, feature=args["feature"])}


@_profile_check
def extrema_angles(a, rows, joint, args):
    """Crank angles of the maximum and of the minimum [deg]."""
    y = _y(rows, joint, args)
    return {"max_deg": curve_features.peak_angle(a, y, feature="max"),
            "min_deg": curve_features.peak_angle(a, y, feature="min")}


@_profile_check
def zero_crossings_at(a, rows, joint, args):
    """Number of crossings and largest miss of the target angles [deg]."""
    c = _crossings(a, _y(rows, joint, args), args)
    return {"n_crossings": c.size, "max_miss_deg": curve_features.nearest_miss(c, args["targets"])}


@_profile_check
def extremum_and_crossing(a, rows, joint, args):
    """Angle of the extremum [deg] and largest miss of the target crossings [deg]."""
    y = _y(rows, joint, args)
    return {"angle_deg": curve_features.peak_angle(a, y, feature=args["feature"]),
            "max_miss_deg": curve_features.nearest_miss(_crossings(a, y, args), args["targets"])}


@_profile_check
def start_and_crossing(a, rows, joint, args):
    """|y(0 deg)| as % of max|y| and largest miss of the target crossings [deg]."""
    y = _y(rows, joint, args)
    return {"start_pct": abs(y[0]) / np.max(np.abs(y)) * 100,
            "max_miss_deg": curve_features.nearest_miss(_crossings(a, y, args), args["targets"])}


@_profile_check
def common_zero_crossings(a, rows, joint, args):
    """Crossings of the first component matched by one of the second within tol_deg."""
    first, second = (curve_features.zero_crossings(a, _y(rows, joint, args, c))
                     for c in args["components"])
    n = sum(1 for x in first if second.size and np.min(curve_features.circular_distance(second, x))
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
    return {"angle_deg": curve_features.steepest_fall(a, _y(rows, joint, args))}


@_profile_check
def stroke_ratio(a, rows, joint, args):
    """Mean |M| over 0-180 deg / mean |M| over 180-360 deg."""
    return {"ratio": curve_features.stroke_ratio(a, _y(rows, joint, args))}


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
    out = Collector()
    key = {"cadence_rpm": "rpm", "saddle_pct": "saddle_pct", "accel_m_s2": "accel_m_s2"}[vary]
    for joint in as_list(args["joint"]):
        for cond in conditions(args, drop=(vary,)):
            curves = []
            for v in as_list(args[key]):
                a, rows = _profile(t, {**cond, vary: float(v)})
                if a is None:
                    out.skip(label(joint, {**cond, vary: float(v)}), rows)
                else:
                    curves.append(_y(rows, joint, args))
            if len(curves) < 2:
                continue
            ref = curves[0]
            out.add(label(joint, cond) if cond else joint,
                    min_correlation=min(curve_features.correlation(ref, c) for c in curves[1:]),
                    spread_pct=max(np.max(np.abs(c - ref)) for c in curves[1:])
                    / np.max(np.abs(ref)) * 100,
                    rel_change_pct=curve_features.relative_change(np.max(np.abs(ref)),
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
