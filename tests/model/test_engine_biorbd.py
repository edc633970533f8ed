"""The consistent model against an independent rigid-body engine: RBDL through biorbd.

The thigh, shank and foot are built as an open chain in biorbd
(``tests/model/engines/biorbd_chain.py``: pelvis at the hip with two translations, then
hip, knee and ankle revolute joints, all about z) with the package's segment lengths,
masses, centres of mass and inertias (``cyclimb.model.geometry``). The chain is driven by
the package's joint kinematics and loaded by the package's pedal force at the engine's own
pedal point, both taken from the state ``solve(..., keep_state=True)`` returns; RBDL's
inverse dynamics then gives generalised forces, compared with the joint moments of
``cyclimb.model.solve`` and the hip force of ``dynamics.joint_loads``:

    tau = [F_Hx, F_Hy, -M_h, -M_k, -M_a]

(the thesis's joint moment acts as -M on the distal segment; biorbd's joint torque acts
on the child). The bicycle's acceleration goes in two ways: the thesis's accelerating
frame (pelvis fixed, gravity tilted to (-s xdd, -g)) and the world frame (plain gravity,
pelvis translations carrying the bicycle's speed and acceleration s xdd). Both must agree
with the package to 1e-9 of the peak moment (and of the peak hip force); the negative
control, the frame term with the wrong sign, must miss by at least NEGATIVE_CONTROL_GAP.

The numbers are printed in the terminal summary ("recorded summaries", tests/conftest.py)
and kept as ``record_property`` entries. ``tests/model/engines/README.md`` explains them.
"""

from __future__ import annotations

import functools

import numpy as np
import pytest

try:  # not importorskip: a broken install (ImportError, not only ModuleNotFoundError) skips too
    import biorbd  # noqa: F401  (engines/biorbd_chain.py uses it)
except ImportError as exc:
    pytest.skip(f"biorbd (RBDL) cannot be imported ({exc}): it is a test-only dependency, "
                "pip install -r environment/requirements-test.txt (make test does this)",
                allow_module_level=True)

from cyclimb.model import (  # noqa: E402
    JOINTS,
    bicycle,
    dynamics,
    geometry,
    solve,
)
from cyclimb.model.params import (  # noqa: E402
    Options,
    option_grid,
    rpm_to_rad_s,
    thesis_bike,
    thesis_rider,
)
from tests.model.engines import biorbd_chain as chain  # noqa: E402

RPM = (10.0, 64.0, 130.0)
ACCEL = (-2.5, 0.0, 5.0)  # m/s^2; nonzero both ways so the frame term is exercised
MU = 0.01
N_ANGLES = 72
#: Saddle heights [% of L] inside each foot reference's reachable range (vertical
#: definition, both knee branches): 1-82.9 % (vertical q2), 1-54.8 % (horizontal q2).
SADDLE = {"vertical": 75.0, "horizontal": 50.0}
TOL = 1e-9
#: The wrong-sign frame term must miss by at least this fraction of the peak moment at
#: every nonzero acceleration. Measured with biorbd 1.12.4: 0.034 at the least (vertical,
#: tangential, +x, minus, 130 rpm, -2.5 m/s^2), up to 0.154; tests/model/engines/README.md.
NEGATIVE_CONTROL_GAP = 0.01
#: Tolerance of the engine's positions against the package's [m].
POSITION_TOL = 1e-12

OPTION_NAMES = ("foot_reference", "pedal_load", "travel_direction", "knee_branch")
COMBOS = option_grid("consistent", OPTION_NAMES)
JOINT_COL = {"hip": 2, "knee": 3, "ankle": 4}


def _label(opts):
    return "-".join(str(getattr(opts, n)) for n in OPTION_NAMES)


def test_the_grid_covers_every_combination():
    assert len(COMBOS) == 2**4
    assert len({_label(o) for o in COMBOS}) == 16


def test_building_the_chain_leaves_the_locale_alone(tmp_path):
    # biorbd.Model() sets LC_ALL to "C" (Python's default encoding becomes ASCII); the
    # helper restores it, or every later read_text() of a UTF-8 file in the session fails.
    import locale

    before = locale.setlocale(locale.LC_ALL, None), locale.getpreferredencoding(False)
    seg = geometry(thesis_rider(), thesis_bike(), Options().resolve("consistent"))
    chain.build(tmp_path / "limb.bioMod", **chain.segment_params(seg))
    assert (locale.setlocale(locale.LC_ALL, None), locale.getpreferredencoding(False)) == before


@functools.cache
def _chain(opts, directory):
    seg = geometry(thesis_rider(), thesis_bike(), opts)
    return chain.build(directory / f"limb-{_label(opts)}.bioMod", **chain.segment_params(seg))


def package_state(opts, rpm, accel):
    """The package's solution for one condition: the ``solve`` result and the linkage,
    centres of mass, pedal load and joint loads it is made from (``keep_state=True``,
    1-D over crank angle). The kernel's moments (the default engine) must equal them."""
    res = solve(rpm, accel, SADDLE[opts.foot_reference], MU, model="consistent",
                options=opts, n_angles=N_ANGLES, keep_state=True)
    kernel = solve(rpm, accel, SADDLE[opts.foot_reference], MU, model="consistent",
                   options=opts, n_angles=N_ANGLES)
    st = res.state
    for j in JOINTS:
        np.testing.assert_allclose(getattr(st.loads, j).total, getattr(kernel, j).total,
                                   rtol=0, atol=1e-12 * np.max(np.abs(kernel.hip.total)))
    return res, st.linkage, st.centres, st.loads.F_P, st.loads


def _sign(opts):
    return {"+x": 1.0, "-x": -1.0}[opts.travel_direction]


def engine_forces(model, opts, lk, F_P, rpm, accel, *, frame, frame_sign=1.0):
    """biorbd's generalised forces ``(n, 5)`` for the package's motion, in either frame.

    ``frame_sign=-1`` flips the frame term (the negative control)."""
    bike = thesis_bike()
    s = _sign(opts) * frame_sign
    mo = chain.motion_from_linkage(lk)
    if frame == "world":
        speed = bicycle.bicycle_speed(rpm_to_rad_s(rpm), r_bw=bike.r_bw, T_wheel=bike.T_wheel,
                                      T_cog=bike.T_cog)
        mo = chain.in_world(mo, s=s, xdd=accel, speed=speed)
    return chain.inverse_dynamics(model, mo, F_P,
                                  gravity_vector=chain.gravity(frame, s=s, xdd=accel, g=bike.g))


def disagreement(tau, res, loads):
    """Largest |engine - package| over crank angle and joints, over the peak |moment|; and
    the same for the hip force over the peak |F_H|."""
    peak = max(np.max(np.abs(getattr(res, j).total)) for j in JOINTS)
    moment = max(np.max(np.abs(-tau[:, JOINT_COL[j]] - getattr(res, j).total)) for j in JOINTS)
    force = np.max(np.abs(tau[:, :2] - loads.F_H)) / np.max(np.abs(loads.F_H))
    return moment / peak, force


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    """Every combination x condition x frame, and the negative control: relative numbers."""
    directory = tmp_path_factory.mktemp("biorbd")
    out = {}
    for opts in COMBOS:
        model = _chain(opts, directory)
        rows = []
        for rpm in RPM:
            for accel in ACCEL:
                res, lk, _, F_P, loads = package_state(opts, rpm, accel)
                row = {"rpm": rpm, "accel": accel}
                for frame in ("bicycle", "world"):
                    tau = engine_forces(model, opts, lk, F_P, rpm, accel, frame=frame)
                    row[frame] = disagreement(tau, res, loads)
                if accel != 0.0:
                    tau = engine_forces(model, opts, lk, F_P, rpm, accel, frame="bicycle",
                                        frame_sign=-1.0)
                    row["wrong_sign"] = disagreement(tau, res, loads)[0]
                rows.append(row)
        out[_label(opts)] = rows
    return out


@pytest.mark.parametrize("opts", COMBOS, ids=_label)
def test_engine_agrees_with_the_package(runs, opts, record_property):
    rows = runs[_label(opts)]
    worst = {f: max(r[f][0] for r in rows) for f in ("bicycle", "world")}
    worst_force = {f: max(r[f][1] for r in rows) for f in ("bicycle", "world")}
    record_property("max_rel_moment_bicycle_frame", worst["bicycle"])
    record_property("max_rel_moment_world_frame", worst["world"])
    record_property("max_rel_hip_force", max(worst_force.values()))
    for r in rows:
        for frame in ("bicycle", "world"):
            m, f = r[frame]
            assert m < TOL, (f"{frame} frame, {r['rpm']} rpm, {r['accel']} m/s^2: moments "
                             f"differ by {m:.2e} of the peak")
            assert f < TOL, (f"{frame} frame, {r['rpm']} rpm, {r['accel']} m/s^2: hip force "
                             f"differs by {f:.2e} of the peak")


@pytest.mark.parametrize("opts", COMBOS, ids=_label)
def test_wrong_frame_sign_fails(runs, opts, record_property):
    gaps = [r["wrong_sign"] for r in runs[_label(opts)] if "wrong_sign" in r]
    assert len(gaps) == len(RPM) * (len(ACCEL) - 1)
    record_property("min_negative_control_gap", min(gaps))
    assert min(gaps) > NEGATIVE_CONTROL_GAP


def test_agreement_summary(runs, record_property):
    """One line for the log: the worst agreement and the smallest negative-control gap."""
    rows = [r for rs in runs.values() for r in rs]
    moment = max(max(r["bicycle"][0], r["world"][0]) for r in rows)
    force = max(max(r["bicycle"][1], r["world"][1]) for r in rows)
    gap = min(r["wrong_sign"] for r in rows if "wrong_sign" in r)
    points = len(rows) * N_ANGLES
    summary = (f"biorbd {chain.BIORBD_VERSION} (RBDL) vs consistent model: {len(runs)} option "
               f"combinations x {len(RPM)} rpm x {len(ACCEL)} accelerations x {N_ANGLES} angles "
               f"({points} points, both frames): max |tau - M| = {moment:.1e} of the peak "
               f"moment, max |tau - F_H| = {force:.1e} of the peak hip force (tolerance "
               f"{TOL:g}); negative control (frame term with the wrong sign): misses by at "
               f"least {gap:.3f} of the peak moment (required > {NEGATIVE_CONTROL_GAP:g})")
    print(summary)
    record_property("summary", summary)
    record_property("biorbd_version", chain.BIORBD_VERSION)
    assert moment < TOL and force < TOL and gap > NEGATIVE_CONTROL_GAP


@pytest.mark.parametrize("anthropometry", ["winter2009", "deleva1996_male"])
def test_engine_agrees_with_tabulated_centres_of_mass(tmp_path, anthropometry):
    # com_location='anthropometric': c != 1/2 and another table's masses and inertias.
    opts = Options(com_location="anthropometric", anthropometry=anthropometry).resolve(
        "consistent")
    seg = geometry(thesis_rider(), thesis_bike(), opts)
    assert float(seg.c_s) != 0.5
    model = _chain(opts, tmp_path)
    for rpm in RPM:
        for accel in ACCEL:
            res, lk, _, F_P, loads = package_state(opts, rpm, accel)
            for frame in ("bicycle", "world"):
                tau = engine_forces(model, opts, lk, F_P, rpm, accel, frame=frame)
                m, f = disagreement(tau, res, loads)
                assert m < TOL and f < TOL, (frame, rpm, accel, m, f)


@pytest.mark.parametrize("opts", COMBOS, ids=_label)
def test_engine_kinematics_match_the_package(tmp_path, opts):
    # Pedal point, joints and centres of mass to 1e-12 m, in both frames; centre-of-mass
    # accelerations to 1e-12 of their peak (the engine differentiates its own chain).
    model = _chain(opts, tmp_path)
    rpm, accel = 64.0, 5.0
    _, lk, mc, _, _ = package_state(opts, rpm, accel)
    bike = thesis_bike()
    s = _sign(opts)
    speed = bicycle.bicycle_speed(rpm_to_rad_s(rpm), r_bw=bike.r_bw, T_wheel=bike.T_wheel,
                                  T_cog=bike.T_cog)
    frame_acc = np.array([s * accel, 0.0])
    for frame in ("bicycle", "world"):
        mo = chain.motion_from_linkage(lk)
        offset, acc = np.zeros(2), np.zeros(2)
        if frame == "world":
            mo = chain.in_world(mo, s=s, xdd=accel, speed=speed)
            offset, acc = chain.WORLD_OFFSET, frame_acc
        mk = chain.markers(model, mo.Q)
        for name, point in (("knee", lk.K), ("ankle", lk.A), ("pedal", lk.P)):
            err = np.max(np.abs(mk[name] - offset - point))
            assert err < POSITION_TOL, f"{frame}: {name} differs by {err:.1e} m"
        # the pedal marker is on the crank circle: the chain closes where the package says
        crank = bike.l_c * np.stack([np.sin(lk.q1), np.cos(lk.q1)], -1)
        assert np.max(np.abs(mk["pedal"] - offset - crank)) < POSITION_TOL
        com = chain.centres_of_mass(model, mo)
        for name, G, G_dd in (("foot", mc.G_f, mc.G_f_dd), ("shank", mc.G_s, mc.G_s_dd),
                              ("thigh", mc.G_t, mc.G_t_dd)):
            err = np.max(np.abs(com[name] - offset - G))
            assert err < POSITION_TOL, f"{frame}: {name} centre of mass differs by {err:.1e} m"
            a_err = np.max(np.abs(com[f"{name}_dd"] - (G_dd + acc)))
            assert a_err < 1e-12 * np.max(np.abs(G_dd)) + 1e-12


def _printed_case(model, opts, rpm, accel, pedal_load):
    """Printed moments vs the engine fed the printed kinematics (same motion, same load).

    Returns the largest |M_printed - M_engine| over the peak |M_engine|, the RMS of the
    difference over the peak, and how far the engine's pedal point (the chain built from
    the printed angles) lies from the crank pedal [m]."""
    rider, bike = thesis_rider(), thesis_bike()
    res = solve(rpm, accel, 75.0, 0.0, model="printed", options=opts, n_angles=N_ANGLES,
                keep_state=True)
    kin = res.state.linkage  # the printed angles and rates the printed moments come from
    # printed q2 is from the horizontal, the direction pedal -> ankle (eq. 3.17): phi_f = q2
    mo = chain.motion(np.array([bike.l_x, float(res.l_y)]), kin.theta2, kin.theta1, kin.q2,
                      kin.theta2_d, kin.theta1_d, kin.q2_d, kin.theta2_dd, kin.theta1_dd,
                      kin.q2_dd)
    F_P = dynamics.pedal_load(res.q1, accel, 0.0, F_R=bike.F_R,
                              M_BR=bicycle.bicycle_rider_mass(bike.M_B, rider.M_R), g=bike.g,
                              pedal_load=pedal_load)
    s = -1.0  # the printed equations fix travel towards -x (E-1.6)
    tau = chain.inverse_dynamics(model, mo, F_P,
                                 gravity_vector=chain.gravity("bicycle", s=s, xdd=accel,
                                                              g=bike.g))
    diff = np.stack([getattr(res, j).total + tau[:, JOINT_COL[j]] for j in JOINTS])
    peak = np.max(np.abs(tau[:, 2:]))
    pedal = chain.markers(model, mo.Q)["pedal"]
    crank = bike.l_c * np.stack([np.sin(res.q1), np.cos(res.q1)], -1)
    miss = float(np.max(np.hypot(*(pedal - crank).T)))
    return (float(np.max(np.abs(diff)) / peak), float(np.sqrt(np.mean(diff**2)) / peak),
            miss)


def test_printed_moments_differ_from_the_engine_on_the_printed_motion(tmp_path,
                                                                     record_property):
    """Documents (E-BAL) by how much the printed eqs 3.104/3.108/3.112 differ from what RBDL
    computes for the printed kinematics (eqs 3.19-3.78 as printed, knee_branch='minus',
    travel -x) at 64 rpm, 75 % saddle, 0 m/s^2, mu = 0 (the condition of E-BAL's power
    balance), and over RPM x ACCEL at 75 %, mu = 0. Not a pass/fail check of the
    engine: the printed model is expected to differ (errata E-3.26, E-3.69, E-3.74, E-3.104)."""
    opts = Options().resolve("printed")
    seg = geometry(thesis_rider(), thesis_bike(), opts)
    model = chain.build(tmp_path / "printed.bioMod", **chain.segment_params(seg))
    out = {}
    for pedal_load in ("tangential", "propulsive"):
        out[pedal_load] = _printed_case(model, opts, 64.0, 0.0, pedal_load)
    grid = [_printed_case(model, opts, rpm, accel, "tangential")[0]
            for rpm in RPM for accel in ACCEL]
    t, p = out["tangential"], out["propulsive"]
    summary = (f"printed model vs biorbd {chain.BIORBD_VERSION} on the printed kinematics "
               f"(64 rpm, 75 %, 0 m/s^2, mu = 0): max |M_printed - M_engine| = {t[0]:.2f} "
               f"(RMS {t[1]:.2f}) of the engine's peak moment with the tangential pedal load "
               f"F_R(-cos q1, sin q1), {p[0]:.2f} (RMS {p[1]:.2f}) with the propulsive "
               f"M_BR(xdd + mu g); {min(grid):.2f}-{max(grid):.2f} over {len(RPM)} rpm x "
               f"{len(ACCEL)} accelerations (tangential); the chain built from the printed "
               f"angles misses the crank pedal by up to {t[2]:.3f} m")
    print(summary)
    record_property("summary", summary)
    record_property("printed_max_rel_tangential", t[0])
    record_property("printed_max_rel_propulsive", p[0])
    # Measured 2026-12: see tests/model/engines/README.md and data/errata.csv (E-BAL).
    assert min(t[0], p[0]) > 0.1
