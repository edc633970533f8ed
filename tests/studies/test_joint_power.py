"""Joint powers: the linkage's power balance, work per revolution, the extensor/flexor split."""

from dataclasses import replace

import numpy as np
import pytest

from cyclimb.io import external
from cyclimb.model import kinematics, mass_centres, power
from cyclimb.model.params import Options
from cyclimb.studies import joint_power as jp
from cyclimb.studies import measured as me
from tests.studies.mirror import external_mirror as _mirror

READINGS = [  # (options, saddle %): both foot readings, both knee branches, both saddle readings
    (Options(), 75.0),
    (Options(saddle_definition="hypotenuse", knee_branch="minus"), 80.0),
    (Options(foot_reference="horizontal", knee_branch="minus"), 50.0),
    (Options(foot_reference="horizontal", saddle_definition="hypotenuse"), 50.0),
]


def _peak_crank(st):
    return np.max(np.abs(power.crank_power(st.F_on_pedal, st.linkage.P_d)))


@pytest.mark.parametrize(("opts", "pct"), READINGS)
@pytest.mark.parametrize("accel", [0.0, 4.0])
def test_joint_powers_sum_to_crank_power_plus_energy_rate(opts, pct, accel):
    # sum P_joint = F_on_pedal . v_P + dE/dt - P_frame at every crank angle. Round-off is
    # ~1e-13 W; 1e-9 of the peak crank power (~600 W) fails on any wrong sign, lever arm,
    # inertia or frame term (a wrong knee sign misses by 4 x the peak, test below).
    st = jp.leg(me.thesis_load(), saddle_pct=pct, rpm=[40.0, 90.0], accel=accel,
                options=opts, n_angles=72)
    assert st.reachable.all()
    res = jp.balance_residual(st)
    assert np.max(np.abs(res)) < 1e-9 * _peak_crank(st)


def test_balance_holds_with_a_measured_pedal_angle():
    # Park & Caldwell: the foot follows the measured pedal angle (here with its 13 deg
    # offset), not eq. 3.72; the moments come from solve(pedal=...).
    park = me.park_caldwell_load(external.load_park_caldwell(
        external.fetch("park_caldwell_mat", mirror=_mirror())))
    st = jp.leg(replace(park, offset=np.deg2rad(13.0)), saddle_pct=[72.0, 80.0], rpm=60.0,
                n_angles=360)
    assert st.reachable.all()
    assert np.max(np.abs(jp.balance_residual(st))) < 1e-9 * _peak_crank(st)


def test_a_wrong_knee_sign_fails_the_balance():
    st = jp.leg(me.thesis_load(), saddle_pct=75.0, rpm=64.0, n_angles=72)
    M_a, M_k, M_h = st.moments()
    p = power.joint_powers(st.linkage, M_a, -M_k, M_h)
    rhs = (power.crank_power(st.F_on_pedal, st.linkage.P_d)
           + power.segment_energy_rate(st.linkage, st.centres, st.segments, g=st.g))
    # measured: the residual peaks at 3.95 x the peak crank power (570 W)
    assert np.max(np.abs(sum(p.power.values()) - rhs)) > 1.0 * _peak_crank(st)


def test_energy_rate_is_the_time_derivative_of_the_energy(geo, seg):
    # Analytic dE/dt against np.gradient of E along q1 = omega t: the central-difference
    # error is ~(omega dt)^2 / 6 ~ 1e-8 of the rate; 1e-5 of its peak (~100 W) is generous.
    w = 2 * np.pi * 90 / 60
    t = np.linspace(0.0, 0.7, 14001)
    lk = kinematics.linkage(w * t, w, 0.0, **geo)
    mc = mass_centres.mass_centres(lk, c_f=0.5, c_s=0.5, c_t=0.5)
    parts = ((seg.m_f, seg.I_fcg, mc.G_f, mc.G_f_d, lk.q2_d),
             (seg.m_s, seg.I_scg, mc.G_s, mc.G_s_d, lk.theta1_d),
             (seg.m_t, seg.I_tcg, mc.G_t, mc.G_t_d, lk.theta2_d))
    g = 9.80665
    E = sum(0.5 * m * np.sum(v**2, -1) + 0.5 * I_cg * om**2 + m * g * G[..., 1]
            for m, I_cg, G, v, om in parts)
    rate = power.segment_energy_rate(lk, mc, seg, g=g)
    fd = np.gradient(E, t, edge_order=2)
    assert np.max(np.abs((fd - rate)[5:-5])) < 1e-5 * np.max(np.abs(rate))


def test_over_a_revolution_the_joints_do_the_crank_work():
    # dE/dt of a periodic motion averages to zero over a revolution, so the joints' net work
    # equals the crank's; the rectangle rule over 360 angles is spectrally accurate (1e-9).
    st = jp.leg(me.thesis_load(), saddle_pct=[72.0, 80.0], rpm=64.0, n_angles=360)
    p = power.joint_powers(st.linkage, *st.moments())
    joints = jp.work_per_revolution(sum(p.power.values()), st.rpm)
    crank = jp.work_per_revolution(power.crank_power(st.F_on_pedal, st.linkage.P_d), st.rpm)
    np.testing.assert_allclose(joints, crank, rtol=1e-9)
    # 500 N tangent to a 0.17 m crank: 500 x 0.17 x 2 pi J per revolution
    np.testing.assert_allclose(crank, 500 * 0.17 * 2 * np.pi, rtol=1e-12)


def test_group_work_sums_to_each_joint_and_shares_to_100():
    st = jp.leg(me.thesis_load(), saddle_pct=75.0, rpm=60.0, n_angles=360)
    w = jp.group_work(st)
    assert list(w["group"]) == [g for j in jp.JOINTS for g in jp.GROUPS[j]]
    p = power.joint_powers(st.linkage, *st.moments())
    for j in jp.JOINTS:
        rows = w[w["joint"] == j]
        net = float(jp.work_per_revolution(p.power[j], 60.0))
        total = rows["positive_work_J"].sum() + rows["negative_work_J"].sum()
        np.testing.assert_allclose(total, net, rtol=0, atol=1e-9 * abs(w["crank_work_J"][0]))
        assert (rows["positive_work_J"] >= 0).all() and (rows["negative_work_J"] <= 0).all()
    np.testing.assert_allclose(w["share_of_positive_work_pct"].sum(), 100.0, rtol=1e-12)
    net_all = w["positive_work_J"].sum() + w["negative_work_J"].sum()
    np.testing.assert_allclose(net_all, w["crank_work_J"][0], rtol=1e-9)


def test_power_is_extensor_moment_times_extension_rate_and_defaults_face_forward():
    st = jp.leg(me.thesis_load(), saddle_pct=75.0, rpm=64.0, n_angles=72)
    M_a, M_k, M_h = st.moments()
    p = power.joint_powers(st.linkage, M_a, M_k, M_h)
    assert (p.facing == 1).all()  # Fig 3.8 foot, '+' knee: the knee on the +x side
    for j in jp.JOINTS:
        np.testing.assert_allclose(p.moment[j] * p.rate[j], p.power[j], atol=1e-12)
    # rider facing +x: positive thesis ankle moment plantar flexor, knee flexor, hip extensor
    np.testing.assert_array_equal(p.moment["ankle"], M_a)
    np.testing.assert_array_equal(p.moment["knee"], -M_k)
    np.testing.assert_array_equal(p.moment["hip"], M_h)


def test_static_hip_moment_direction_from_the_lever_arm(geo, seg):
    # Static, massless, at 90 deg: the foot pushes straight down on the pedal at
    # x = l_c = 0.17 m, behind the hip (l_x = 0.212 m); the pedal's reaction (up) turns the
    # leg clockwise about the hip (foot backwards: extension for a rider facing +x), which
    # the hip must hold with a flexor moment of 0.042 m x F.
    q1 = np.array([np.pi / 2])
    lk = kinematics.linkage(q1, 0.0, 0.0, **geo)
    F = 300.0
    M_h = (lk.P[..., 0] - lk.Hp[..., 0]) * F  # (P - Hp) x (0, F)
    p = power.joint_powers(lk, np.zeros(1), np.zeros(1), M_h)
    np.testing.assert_allclose(p.moment["hip"], -(geo["l_x"] - geo["l_c"]) * F, rtol=1e-12)
    assert p.moment["hip"][0] < 0  # flexor


def test_flexor_onset_interpolates_the_sign_change():
    q1 = np.deg2rad(np.arange(0, 360, 10.0))
    m = np.cos(q1 - np.deg2rad(10.0))  # extensor until 100 deg, then flexor
    np.testing.assert_allclose(jp.flexor_onset_deg(q1, m), 100.0, atol=0.5)
    assert np.isnan(jp.flexor_onset_deg(q1, -np.ones_like(q1)))  # flexor throughout
    assert np.isnan(jp.flexor_onset_deg(q1, np.ones_like(q1)))  # never flexor
    both = jp.flexor_onset_deg(q1, np.stack([m, np.cos(q1 - np.deg2rad(40.0))]))
    np.testing.assert_allclose(both, [100.0, 130.0], atol=0.5)


def test_group_work_refuses_an_accelerating_crank():
    st = jp.leg(me.thesis_load(), saddle_pct=75.0, rpm=64.0, accel=2.0)
    with pytest.raises(ValueError, match="steady pedalling"):
        jp.group_work(st)
