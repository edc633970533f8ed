"""Every check kind of the claims catalogue can say "false".

For each check of ``cyclimb.evidence.claims_checks.CHECKS`` a small table is built on
which one claim of ``data/claims.csv`` that uses the check is false by construction, and
the claim's own criterion, as the ledger states it, must give "does not". A check kind
without a case here fails ``test_every_check_kind_has_a_can_fail_case``
(``data/claims_README.md``, "Claims that cannot fail"). The saddle-height extremum is also
shown "at the grid edge" and found on constructed tables.
"""

import numpy as np
import pandas as pd
import pytest

from cyclimb.evidence import claims
from cyclimb.evidence.claims import parse_arguments, parse_criterion, verdict
from cyclimb.evidence.claims_checks import CHECKS
from tests.evidence.test_claims import LEDGER

A = np.arange(72) * 5.0  # crank angles [deg]
RPM_PROFILES = [10.0, 50.0, 64.0, 80.0, 110.0, 130.0]
RPM_AVERAGES = np.arange(5.0, 131.0)
ACCEL = [0.0, 1.0, 2.0, 3.0, 4.0, 5.0]
SADDLE = [72.0, 75.0, 80.0, 85.0, 90.0, 95.0, 100.0]
OPTIONS = ("foot_reference=vertical;saddle_definition=hip_to_pedal;pedal_load=tangential;"
           "travel_direction=+x;knee_branch=plus;com_location=midpoint;"
           "anthropometry=winter2009;quadratic_constant=eq3.39")
COMPONENTS = ("total", "torque", "vertical", "horizontal", "distal")
COLUMNS = {("ankle", "total"): "ankle_Nm", ("knee", "total"): "knee_Nm",
           ("hip", "total"): "hip_Nm", ("knee", "distal"): "knee_ankle_Nm",
           ("hip", "distal"): "hip_knee_Nm"}


def cos(deg):
    return np.cos(np.radians(deg))


def profiles(fn) -> pd.DataFrame:
    """Profile table with ``fn(joint, component, angle, rpm, accel, saddle)`` [N m]."""
    a, r, x, s = (g.ravel() for g in np.meshgrid(A, RPM_PROFILES, ACCEL, SADDLE,
                                                  indexing="ij"))
    df = pd.DataFrame({"model": "consistent", "options": OPTIONS, "crank_angle_deg": a,
                       "cadence_rpm": r, "accel_m_s2": x, "saddle_pct": s,
                       "saddle_computed_pct": s, "friction_coeff": 0.0, "reachable": True})
    for joint in ("ankle", "knee", "hip"):
        for comp in COMPONENTS:
            if comp == "distal" and joint == "ankle":
                continue
            name = COLUMNS.get((joint, comp), f"{joint}_{comp}_Nm")
            df[name] = fn(joint, comp, a, r, x, s)
    return df


def averages(fn, *, rpm=RPM_AVERAGES, accel=ACCEL, saddle=SADDLE) -> pd.DataFrame:
    """Averages table with ``fn(joint, rpm, accel, saddle)`` [N m]."""
    r, x, s = (g.ravel() for g in np.meshgrid(rpm, accel, saddle, indexing="ij"))
    df = pd.DataFrame({"model": "consistent", "options": OPTIONS, "cadence_rpm": r,
                       "accel_m_s2": x, "saddle_pct": s, "saddle_computed_pct": s,
                       "friction_coeff": 0.0, "reachable": True})
    for joint in ("ankle", "knee", "hip"):
        df[f"{joint}_mean_abs_Nm"] = fn(joint, r, x, s)
    return df


def scan(fn):
    return averages(fn, rpm=[64.0], accel=[0.0], saddle=[30.0, 40.0, 45.0, 50.0, 60.0, 72.0,
                                                         75.0, 90.0, 100.0])


def reach(low, high):
    return pd.DataFrame({"model": ["consistent"], "saddle_definition": ["hip_to_pedal"],
                         "foot_reference": ["vertical"], "knee_branch": ["plus"],
                         "quadratic_constant": [""], "low_pct": [low], "high_pct": [high]})


BASE_PROFILE = profiles(lambda j, c, a, r, x, s: cos(a))
BASE_AVERAGES = averages(lambda j, r, x, s: np.full_like(r, 100.0))


def tables(*, prof=None, avg=None, **kw):
    prof = BASE_PROFILE if prof is None else prof
    avg = BASE_AVERAGES if avg is None else avg
    return claims.Tables("consistent", prof, avg, **kw)


def by_component(**funcs):
    """Profile with one function per component (default cos)."""
    return profiles(lambda j, c, a, r, x, s: funcs.get(c, lambda a, r, x, s: cos(a))(a, r, x, s))


def by_joint(**funcs):
    """Averages with one function per joint (default 100 N m)."""
    return averages(lambda j, r, x, s: funcs.get(j, lambda r, x, s: np.full_like(r, 100.0))(
        r, x, s))


def responses(worst_first):
    rows = [{"joint": j, "saddle_pct": p, "subject": k, "response": float(v)}
            for j in ("ankle", "knee", "hip") for p, v in zip(worst_first, (3, 2, 1), strict=True)
            for k in "AB"]
    return pd.DataFrame(rows)


#: check kind -> (claim id of data/claims.csv, tables on which the claim is false)
CASES = {
    "dominant_harmonic": ("C4.1-01", lambda: tables()),  # one cycle, claim says two
    "extremum_angle": ("C4.1-06", lambda: tables()),  # peak at 0 deg, claim 30
    "extrema_angles": ("C4.3-02", lambda: tables()),  # max 0, min 180; claim 130, 270
    "zero_crossings_at": ("C4.1-08", lambda: tables(
        prof=profiles(lambda j, c, a, r, x, s: 1.0 + 0.5 * cos(a)))),  # never crosses
    "extremum_and_crossing": ("C4.2-03", lambda: tables(
        prof=profiles(lambda j, c, a, r, x, s: cos(a - 90.0)))),  # min 270, up at 0
    "start_and_crossing": ("C4.3-01", lambda: tables()),  # starts at its peak, up at 270
    "common_zero_crossings": ("C4.1-03", lambda: tables(prof=by_component(
        vertical=lambda a, r, x, s: cos(a - 90.0)))),  # crossings 90/270 against 0/180
    "component_ratio": ("C4.1-04", lambda: tables()),  # torque as large as the moment
    "component_min_pct": ("C4.2-09", lambda: tables(prof=by_component(
        torque=lambda a, r, x, s: np.zeros_like(a)))),  # no trough
    "steepest_drop": ("C4.8-03", lambda: tables()),  # steepest fall at 90 deg, claim 345
    "stroke_ratio": ("C5.2-01", lambda: tables(
        prof=profiles(lambda j, c, a, r, x, s: 1.0 - np.sin(np.radians(a))))),  # back stroke
    "component_ranking": ("C4.8-05", lambda: tables(prof=by_component(
        torque=lambda a, r, x, s: 3 * cos(a), horizontal=lambda a, r, x, s: 2 * cos(a),
        distal=lambda a, r, x, s: 0.5 * cos(a)))),  # torque, horizontal lead
    "profile_similarity": ("C4.1-05", lambda: tables(
        prof=profiles(lambda j, c, a, r, x, s: cos(a - r)))),  # phase moves with speed
    "amplitude_change": ("C4.2-06", lambda: tables(
        prof=profiles(lambda j, c, a, r, x, s: r * cos(a)))),  # grows with speed
    "accel_shape_similarity": ("C4.10-03", lambda: tables(
        prof=profiles(lambda j, c, a, r, x, s: cos(a - 30.0 * x)))),  # 90 deg shift at 3
    "accel_trend": ("C4.3-09", lambda: tables(avg=by_joint(
        hip=lambda r, x, s: 100.0 - x))),  # falls with acceleration
    "crossing_cadence": ("C4.5-02", lambda: tables(avg=by_joint(
        knee=lambda r, x, s: 200.0 + r))),  # knee always above the ankle
    "below_at_start": ("C4.5-01", lambda: tables(avg=by_joint(
        knee=lambda r, x, s: 200.0 + r, hip=lambda r, x, s: 300.0 + r))),
    "rpm_slopes": ("C4.5-04", lambda: tables(avg=by_joint(
        knee=lambda r, x, s: 300.0 - r, hip=lambda r, x, s: 400.0 - r))),
    "rpm_change": ("T5.1-01", lambda: tables()),  # no change with speed
    "accel_change": ("T5.1-03", lambda: tables()),  # no change with acceleration
    "joint_ordering": ("C4.4-01", lambda: tables(avg=by_joint(
        ankle=lambda r, x, s: 300.0 + 0 * r, hip=lambda r, x, s: 50.0 + 0 * r))),
    "saddle_trend": ("C4.7-07", lambda: tables(avg=by_joint(
        knee=lambda r, x, s: 300.0 - s))),  # rises as the saddle is lowered
    "saddle_extreme": ("C4.7-10", lambda: tables(avg=by_joint(
        knee=lambda r, x, s: (s - 85.0) ** 2))),  # lowest at 85 %, inside the grid
    "knee_saddle_shape": ("C4.7-09", lambda: tables(avg=by_joint(
        knee=lambda r, x, s: (s - 85.0) ** 2))),  # falls 100->95, no bend at 75
    "saddle_ordering": ("C4.10-02", lambda: tables(saddle_scan=scan(
        lambda j, r, x, s: s))),  # rises with height: 40 < 75 < 90
    "below_saddle_excess": ("T5.1-04", lambda: tables(saddle_scan=scan(
        lambda j, r, x, s: s))),  # lower below 50 % than at 72 %
    "reach_lower_bound": ("C4.6-08", lambda: tables(reach=reach(23.71, 99.46))),
    "friction_linearity": ("C4.9-01", lambda: tables(friction=pd.DataFrame(
        [{"friction_coeff": m, "accel_m_s2": x, "propulsive_force_N": 100 * np.exp(-100 * m)}
         for m in np.linspace(0, 0.05, 6) for x in (0.0, 5.0)]))),  # falling, curved
    "subject_ordering": ("C4.10-01", lambda: tables(responses=responses([75.0, 95.0, 40.0]))),
    "segment_order": ("C4.4-02", lambda: tables(segments=pd.DataFrame({
        "anthropometry": "winter2009", "segment": ["foot", "shank", "thigh"],
        "mass_kg": [1.0, 9.0, 7.0], "inertia_kg_m2": [0.01, 0.2, 0.1]}))),  # shank heaviest
}


def run(claim_id, t, **override):
    row = LEDGER.set_index("id").loc[claim_id]
    args = {**parse_arguments(row["arguments"]), **override}
    args = {k: (100.0 if v == "reading" else v) for k, v in args.items()}
    return verdict(parse_criterion(row["criterion"]), CHECKS[row["check"]](t, **args))


def test_every_check_kind_has_a_can_fail_case():
    kinds = {k for k, f in CHECKS.items() if f is not None}
    assert set(CASES) == kinds


@pytest.mark.parametrize("kind", sorted(CASES))
def test_the_check_says_false_on_a_table_where_the_claim_is_false(kind):
    claim_id, make = CASES[kind]
    assert LEDGER.set_index("id").loc[claim_id, "check"] == kind
    v, why = run(claim_id, make())
    assert v == "does not", why


# ------------------------------------------------------------- extremum at the grid edge
KNEE_RISING = by_joint(knee=lambda r, x, s: s)  # lowest at 72 %, the grid's lowest height


def test_an_extremum_at_the_edge_the_linkage_closes_beyond_is_not_found():
    # no scan below 72 %, the linkage closes from 23.71 %: the minimum is not found
    v, why = run("C4.7-10", tables(avg=KNEE_RISING, reach=reach(23.71, 99.46)))
    assert v == "at the grid edge" and "grid edge" in why
    # the scan goes lower and the moment keeps falling: still at the (scan's) edge
    t = tables(avg=KNEE_RISING, reach=reach(23.71, 99.46),
               saddle_scan=scan(lambda j, r, x, s: s))
    assert run("C4.7-10", t, accel_m_s2=0.0)[0] == "at the grid edge"


def test_an_extremum_the_scan_finds_is_judged():
    # the moment rises again below 72 % on the scan: the minimum is found at 72 %
    t = tables(avg=KNEE_RISING, reach=reach(23.71, 99.46),
               saddle_scan=scan(lambda j, r, x, s: 72.0 + np.abs(s - 72.0)))
    assert run("C4.7-10", t, accel_m_s2=0.0)[0] == "reproduces"
    # found below the thesis grid, at 60 %: the claim of 72 % does not hold
    t = tables(avg=KNEE_RISING, reach=reach(23.71, 99.46),
               saddle_scan=scan(lambda j, r, x, s: 60.0 + np.abs(s - 60.0)))
    v, why = run("C4.7-10", t, accel_m_s2=0.0)
    assert v == "does not", why


def test_an_extremum_at_the_end_of_the_linkage_reach_is_found():
    # the linkage closes from 71.95 % only: 72 % is the end of its reach, not a grid edge
    assert run("C4.7-10", tables(avg=KNEE_RISING, reach=reach(71.95, 99.46)))[0] == \
        "reproduces"
