"""The catalogue of claim checks: ``CHECKS`` maps the ``check`` column of
``data/claims.csv`` to its function.

Every check has the signature ``check(tables, **arguments)`` with the arguments of the
``arguments`` column of ``data/claims.csv`` (lists where comma-separated) and returns a
:class:`~cyclimb.evidence.claim_tables.CheckValue` (named values per tested condition).
Profile shapes: :mod:`cyclimb.evidence.profile_checks`; averages against acceleration,
crank speed and saddle height: :mod:`cyclimb.evidence.average_checks`; the checks on other
tables (reach, friction, subjects, segments) are here. Profile columns: ``<joint>_Nm``
(component ``total``), ``<joint>_<component>_Nm`` (torque, vertical, horizontal) and
``knee_ankle_Nm`` / ``hip_knee_Nm`` (component ``distal``); averages:
``<joint>_mean_abs_Nm`` (:mod:`cyclimb.studies.sweeps`).
"""

from __future__ import annotations

import numpy as np

from cyclimb.evidence.average_checks import (
    accel_change,
    accel_trend,
    below_at_start,
    below_saddle_excess,
    crossing_cadence,
    joint_ordering,
    knee_saddle_shape,
    rpm_change,
    rpm_slopes,
    saddle_extreme,
    saddle_ordering,
    saddle_trend,
)
from cyclimb.evidence.claim_tables import (  # noqa: F401  (re-exported for claims)
    SPECIAL_CHECKS,
    CheckValue,
    Collector,
    Tables,
    options_of,
    reach_limits,
)
from cyclimb.evidence.curve_features import linear_fit
from cyclimb.evidence.profile_checks import (
    accel_shape_similarity,
    amplitude_change,
    common_zero_crossings,
    component_min_pct,
    component_ranking,
    component_ratio,
    dominant_harmonic,
    extrema_angles,
    extremum_and_crossing,
    extremum_angle,
    profile_similarity,
    start_and_crossing,
    steepest_drop,
    stroke_ratio,
    zero_crossings_at,
)


def reach_lower_bound(t, **args):
    """Lowest reachable saddle height under the options of the sweep tables [%]."""
    out = Collector()
    out.add(f"{t.model}, {options_of(t)['saddle_definition']}",
            min_reachable_pct=reach_limits(t)[0])
    return out.result()


def friction_linearity(t, **args):
    """Straight-line fit of the eq. 3.15 force against friction, per acceleration."""
    out = Collector()
    for acc, g in t.friction.groupby("accel_m_s2", sort=True):
        f = linear_fit(g["friction_coeff"], g["propulsive_force_N"])
        out.add(f"{acc:g} m/s^2", slope=f.slope, nonlinearity_pct=f.nonlinearity_pct)
    return out.result()


def subject_ordering(t, **args):
    """1 per joint if the subjects' mean rating follows ``order`` (highest first)."""
    out = Collector()
    mean = t.responses.groupby(["joint", "saddle_pct"])["response"].mean()
    for joint in ("ankle", "knee", "hip"):
        v = [mean.loc[(joint, float(p))] for p in args["order"]]
        out.add(joint, ordered=all(np.diff(v) < 0))
    return out.result()


def segment_order(t, **args):
    """1 if the thigh is the heaviest segment, 1 if its centroidal inertia is largest, under
    the anthropometric table of the sweep (``results/sweeps/segments.csv``)."""
    opts = options_of(t)
    out = Collector()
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
