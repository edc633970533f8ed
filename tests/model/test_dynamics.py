"""Inverse dynamics: hand-derived statics, a second formulation, and a power balance."""

import numpy as np
import pytest

from cyclimb.model import dynamics, kinematics, mass_centres, printed
from cyclimb.model.kinematics import cross
from tests.model import second_formulation as dynamics_global
from tests.model.partition import static_kinematic
from tests.model.states import full_state

OMEGA = 2 * np.pi * 64 / 60
RATIO = 0.311 * 52 / 15  # r_bw T_wheel / T_cog [m], eq. 3.10


def test_static_pose_moments_are_force_times_lever_arm(geo, bike, seg, angles):
    # No motion, no gravity, massless limb: each joint moment is the pedal force's
    # moment about that joint, (P - J) x F_P (derived by hand from the segment FBDs).
    zero = dict(m_f=0.0, m_s=0.0, m_t=0.0, I_fcg=0.0, I_scg=0.0, I_tcg=0.0)
    lk = kinematics.linkage(angles, 0.0, 0.0, **geo)
    mc = mass_centres.mass_centres(lk, c_f=0.5, c_s=0.5, c_t=0.5)
    F_P = dynamics.pedal_load(angles, 0.0, 0.0, F_R=500.0, M_BR=90.0, g=9.80665)
    loads = dynamics.joint_loads(lk, mc, F_P, 0.0, g=0.0, **zero)
    for J, m in ((lk.A, loads.ankle), (lk.K, loads.knee), (lk.Hp, loads.hip)):
        np.testing.assert_allclose(m.total, cross(lk.P - J, F_P), atol=1e-10)


def test_static_gravity_hip_moment_is_weight_times_lever(geo, seg, mass, angles):
    # Static, pedal unloaded: M_h = -g sum m_i (x_Gi - x_hip) (weights about the hip).
    lk = kinematics.linkage(angles, 0.0, 0.0, **geo)
    mc = mass_centres.mass_centres(lk, c_f=0.5, c_s=0.5, c_t=0.5)
    F_P = np.zeros(angles.shape + (2,))
    loads = dynamics.joint_loads(lk, mc, F_P, 0.0, g=9.80665, **mass)
    lever = sum(m * (G[..., 0] - geo["l_x"]) for m, G in
                ((seg.m_f, mc.G_f), (seg.m_s, mc.G_s), (seg.m_t, mc.G_t)))
    np.testing.assert_allclose(loads.hip.total, -9.80665 * lever, atol=1e-10)


def test_components_sum_to_total(geo, mass, bike, seg, angles):
    *_, loads = full_state(angles, OMEGA, 1.0, 2.0, 0.01, geo, mass, bike, seg)
    for m in (loads.ankle, loads.knee, loads.hip):
        np.testing.assert_allclose(m.torque + m.vertical + m.horizontal + m.distal, m.total,
                                   atol=1e-12)
    np.testing.assert_array_equal(loads.knee.distal, loads.ankle.total)
    np.testing.assert_array_equal(loads.hip.distal, loads.knee.total)


@pytest.mark.parametrize("pedal", ["tangential", "propulsive"])
@pytest.mark.parametrize("travel", ["+x", "-x"])
@pytest.mark.parametrize("c", [0.5, 0.433])
def test_second_formulation_agrees(geo, mass, bike, seg, angles, pedal, travel, c):
    lk, mc, F_P, loads = full_state(angles, OMEGA, 4.6, 5.0, 0.02, geo, mass, bike, seg,
                                    pedal=pedal, travel=travel, c=c)
    u = dynamics_global.joint_loads_global(lk, mc, F_P, 5.0, g=bike.g, travel_direction=travel,
                                           **mass)
    scale = np.max(np.abs(loads.hip.total))
    for col, m in ((6, loads.ankle), (7, loads.knee), (8, loads.hip)):
        assert np.max(np.abs(u[..., col] - m.total)) < 1e-9 * scale
    np.testing.assert_allclose(u[..., 4:6], loads.F_H, rtol=0, atol=1e-9 * bike.F_R)


def _energy_balance(moments, lk, mc, F_P, xdd, seg, t, travel="+x", g=9.80665):
    """Residual of P_joints + P_pedal + P_frame - d(KE + PE)/dt along a trajectory [W]."""
    M_a, M_k, M_h = moments
    w_f, w_s, w_t = lk.q2_d, lk.theta1_d, lk.theta2_d
    s = 1.0 if travel == "+x" else -1.0
    P_joint = M_a * (w_s - w_f) + M_k * (w_t - w_s) - M_h * w_t
    P_pedal = F_P[..., 0] * lk.P_d[..., 0] + F_P[..., 1] * lk.P_d[..., 1]
    parts = ((seg.m_f, seg.I_fcg, mc.G_f, mc.G_f_d, w_f),
             (seg.m_s, seg.I_scg, mc.G_s, mc.G_s_d, w_s),
             (seg.m_t, seg.I_tcg, mc.G_t, mc.G_t_d, w_t))
    P_frame = -sum(m * s * xdd * v[..., 0] for m, _, _, v, _ in parts)
    E = sum(0.5 * m * np.sum(v**2, -1) + 0.5 * I_cg * w**2 + m * g * G[..., 1]
            for m, I_cg, G, v, w in parts)
    dE = np.gradient(E, t, edge_order=2)
    return (P_joint + P_pedal + P_frame - dE)[3:-3], np.max(np.abs(P_pedal))


@pytest.mark.parametrize("xdd", [0.0, 5.0])
@pytest.mark.parametrize("travel", ["+x", "-x"])
def test_power_balance(geo, mass, bike, seg, xdd, travel):
    # Joint powers + pedal power + accelerating-frame power = d(KE + PE)/dt in the
    # bicycle frame, with d/dt taken by finite differences along q1(t).
    t = np.linspace(0, 0.9, 9001)
    alpha = xdd / RATIO  # eq. 3.11
    q1 = OMEGA * t + 0.5 * alpha * t**2
    lk, mc, F_P, L = full_state(q1, OMEGA + alpha * t, alpha, xdd, 0.0, geo, mass, bike, seg,
                                travel=travel)
    res, scale = _energy_balance((L.ankle.total, L.knee.total, L.hip.total), lk, mc, F_P, xdd,
                                 seg, t, travel)
    # The finite-difference error is ~(omega dt)^2 ~ 5e-7 of the power; 1e-5 of the pedal
    # power (~570 W here) fails on any wrong sign, lever arm or inertia term.
    assert np.max(np.abs(res)) < 1e-5 * scale


def test_power_balance_detects_a_wrong_frame_sign(geo, mass, bike, seg):
    # The balance is sensitive: moments computed for the wrong travel direction fail it.
    t = np.linspace(0, 0.9, 9001)
    alpha = 5.0 / RATIO
    q1 = OMEGA * t + 0.5 * alpha * t**2
    lk, mc, F_P, L = full_state(q1, OMEGA + alpha * t, alpha, 5.0, 0.0, geo, mass, bike, seg,
                                travel="-x")
    res, scale = _energy_balance((L.ankle.total, L.knee.total, L.hip.total), lk, mc, F_P, 5.0,
                                 seg, t, "+x")
    assert np.max(np.abs(res)) > 1e-3 * scale


def test_printed_moments_fail_the_power_balance(geo, mass, bike, seg):
    """Documents by how much the printed eqs 3.104/3.108/3.112 miss the energy balance of
    the linkage they describe (expected to fail: errata E-3.26, E-3.69, E-3.74, E-3.104)."""
    t = np.linspace(0, 0.9, 9001)
    q1 = OMEGA * t
    lk, mc, F_P, L = full_state(q1, OMEGA, 0.0, 0.0, 0.0, geo, mass, bike, seg)
    kin = printed.printed_kinematics(q1, OMEGA, 0.0, knee_branch="minus", **geo)
    pl = printed.printed_loads(q1, 0.0, 0.0, kin, l_f=geo["l_f"], l_s=geo["l_s"], l_t=geo["l_t"],
                               F_R=bike.F_R, M_BR=90.0, g=bike.g, **mass)
    res, scale = _energy_balance((pl.ankle.total, pl.knee.total, pl.hip.total), lk, mc, F_P,
                                 0.0, seg, t)
    rel = np.sqrt(np.mean(res**2)) / scale
    # Measured: RMS residual 1.16 x the peak pedal power (570 W) at 64 rpm, 75 %, 0 m/s^2
    # with knee_branch="minus" (data/errata.csv, E-BAL).
    assert rel > 0.1


def test_static_plus_kinematic_partition_is_the_total(geo, mass, bike, seg, angles):
    # eq. A.4, exact by linearity of the Newton-Euler equations in load and mass.
    lk, mc, F_P, L = full_state(angles, OMEGA, 4.6, 5.0, 0.0, geo, mass, bike, seg)
    p = static_kinematic(lk, mc, F_P, 5.0, g=bike.g, **mass)
    for j in ("ankle", "knee", "hip"):
        total = getattr(L, j).total
        parts = getattr(p.static, j).total + getattr(p.kinematic, j).total
        np.testing.assert_allclose(parts, total, atol=1e-10 * np.max(np.abs(total)))
    # the static ankle moment is the pedal load's moment about the ankle (A.11 corrected)
    np.testing.assert_allclose(p.static.ankle.total, cross(lk.P - lk.A, F_P), atol=1e-10)
