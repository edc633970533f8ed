"""The solver's public state (``solve(..., keep_state=True)``) and :func:`cyclimb.model.pose`.

The state must be the one the moments come from (the kernel's moments, to round-off), a
closed linkage (segment lengths), with velocities that are the time derivatives of the
positions (central differences of :func:`pose`), and a crank power that closes the power
balance of the joint powers (:mod:`cyclimb.model.power`).
"""

from __future__ import annotations

import numpy as np
import pytest

from cyclimb.model import JOINTS, POINTS, geometry, pose, power, solve
from cyclimb.model.params import Options, rpm_to_rad_s, thesis_bike, thesis_rider

RPM = [10.0, 64.0, 130.0]
ACCEL = [[0.0], [5.0]]


@pytest.mark.parametrize("model", ["consistent", "printed"])
def test_state_moments_are_the_kernels(model):
    kernel = solve(RPM, ACCEL, [[[75.0]], [[99.0]]], 0.01, model=model, on_unreachable="mask")
    res = solve(RPM, ACCEL, [[[75.0]], [[99.0]]], 0.01, model=model, on_unreachable="mask",
                keep_state=True)
    assert res.state is not None and kernel.state is None
    np.testing.assert_array_equal(res.reachable, kernel.reachable)
    peak = np.nanmax(np.abs(kernel.hip.total))
    for j in JOINTS:
        np.testing.assert_allclose(getattr(res, j).total, getattr(kernel, j).total, rtol=0,
                                   atol=1e-12 * peak)
        np.testing.assert_allclose(getattr(res.state.loads, j).total[res.reachable],
                                   getattr(kernel, j).total[res.reachable], rtol=0,
                                   atol=1e-12 * peak)
    assert res.state.loads.ankle.total.shape == res.ankle.total.shape


def _lengths():
    opts = Options().resolve("consistent")
    seg = geometry(thesis_rider(), thesis_bike(), opts)
    return thesis_bike().l_c, float(seg.l_f), float(seg.l_s), float(seg.l_t)


def test_state_is_a_closed_linkage():
    res = solve(RPM, ACCEL, 80.0, model="consistent", keep_state=True)
    lk = res.state.linkage
    l_c, l_f, l_s, l_t = _lengths()
    dist = lambda a, b: np.linalg.norm(a - b, axis=-1)  # noqa: E731
    assert lk.P.shape == res.ankle.total.shape + (2,)
    np.testing.assert_allclose(np.linalg.norm(lk.P, axis=-1), l_c, rtol=1e-12)
    np.testing.assert_allclose(dist(lk.A, lk.P), l_f, rtol=1e-12)
    np.testing.assert_allclose(dist(lk.K, lk.A), l_s, rtol=1e-12)
    np.testing.assert_allclose(dist(lk.K, lk.Hp), l_t, rtol=1e-12)
    np.testing.assert_allclose(lk.Hp[..., 1], np.broadcast_to(res.l_y[..., None], lk.Hp.shape[:-1]),
                               rtol=1e-12)


def test_state_velocities_are_derivatives_of_the_pose():
    """Steady pedalling: d/dt = q1_d d/dq1; central differences of pose() over crank angle."""
    rpm, saddle = 64.0, 80.0
    res = solve(rpm, 0.0, saddle, model="consistent", keep_state=True, n_angles=36)
    lk = res.state.linkage
    deg = res.crank_angle_deg
    h = 1e-4  # deg
    plus = pose(deg + h, saddle_pct=saddle)
    minus = pose(deg - h, saddle_pct=saddle)
    scale = rpm_to_rad_s(rpm) / np.radians(2 * h)
    for name, v in (("P", lk.P_d), ("A", lk.A_d), ("K", lk.K_d)):
        fd = (plus.point(name) - minus.point(name)) * scale
        np.testing.assert_allclose(v, fd, rtol=0, atol=1e-6 * np.max(np.abs(v)))


@pytest.mark.parametrize("accel", [0.0, 3.0])
def test_state_crank_power_closes_the_power_balance(accel):
    opts = Options().resolve("consistent")
    res = solve(RPM, accel, 80.0, 0.02, model="consistent", keep_state=True)
    st = res.state
    seg = geometry(thesis_rider(), thesis_bike(), opts)
    jp = power.joint_powers(st.linkage, res.ankle.total, res.knee.total, res.hip.total)
    rhs = (st.crank_power
           + power.segment_energy_rate(st.linkage, st.centres, seg, g=thesis_bike().g)
           - power.frame_power(st.centres, seg, accel,
                                     travel_direction=opts.travel_direction))
    residual = sum(jp.power.values()) - rhs
    assert np.max(np.abs(residual)) < 1e-8 * np.max(np.abs(st.crank_power))
    # and the crank power is not trivially zero: the thesis load drives the crank
    assert np.max(np.abs(st.crank_power)) > 10.0


def test_printed_state_has_no_positions():
    res = solve(64.0, 0.0, 75.0, model="printed", keep_state=True)
    assert res.state.centres is None
    assert res.state.linkage.theta1.shape == res.ankle.total.shape
    with pytest.raises(ValueError, match="printed equations give no pedal velocity"):
        res.state.crank_power  # noqa: B018


def test_pose_points_equal_the_state_and_close():
    res = solve(64.0, 0.0, 85.0, model="consistent", keep_state=True, n_angles=24)
    p = pose(res.crank_angle_deg, saddle_pct=85.0)
    lk = res.state.linkage
    for name, v in (("P", lk.P), ("A", lk.A), ("K", lk.K)):
        np.testing.assert_allclose(p.point(name), v, rtol=0, atol=1e-12)
    np.testing.assert_array_equal(p.point("O"), 0.0)
    assert p.closes.all()
    frame = p.to_frame()
    assert list(frame.columns) == ["crank_angle_deg", "point", "x_m", "y_m"]
    assert len(frame) == 24 * len(POINTS)


def test_pose_at_an_unreachable_height_is_nan():
    # above the consistent model's highest reachable height (99.46 % hip to pedal)
    p = pose([0.0, 180.0], saddle_pct=100.0)
    assert not p.closes[1]  # bottom dead centre cannot close
    assert np.isnan(p.point("K")[1]).all()


def test_pose_over_saddle_heights_is_the_pose_at_each():
    heights = np.array([60.0, 85.0, 100.0])
    deg = np.arange(0.0, 360.0, 30.0)
    many = pose(deg, saddle_pct=heights)
    assert many.points.shape == (3, len(deg), len(POINTS), 2)
    for i, pct in enumerate(heights):
        one = pose(deg, saddle_pct=pct)
        np.testing.assert_array_equal(many.points[i], one.points)
        np.testing.assert_array_equal(many.closes[i], one.closes)
        assert many.l_y[i] == one.l_y
    with pytest.raises(ValueError, match="one saddle height"):
        many.to_frame()


def test_knee_flexion_follows_the_law_of_cosines():
    # hip-ankle distance d closes the thigh-shank triangle: d^2 = l_s^2 + l_t^2 - 2 l_s l_t
    # cos(180 deg - flexion), the interior knee angle being 180 deg minus the flexion
    seg = geometry(thesis_rider(), thesis_bike(), Options().resolve("consistent"))
    p = pose(np.arange(0.0, 360.0, 5.0), saddle_pct=np.array([[70.0], [90.0]]))
    d = np.linalg.norm(p.point("H") - p.point("A"), axis=-1)
    interior = np.degrees(np.arccos((seg.l_s**2 + seg.l_t**2 - d**2) / (2 * seg.l_s * seg.l_t)))
    assert p.closes.all()
    np.testing.assert_allclose(p.knee_flexion_deg, 180.0 - interior, rtol=0, atol=1e-9)
    assert 10.0 < np.min(p.knee_flexion_deg) < np.max(p.knee_flexion_deg) < 170.0
