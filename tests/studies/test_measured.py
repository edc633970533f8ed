"""Measured-load mode: interpolant, frames, and reproduction of solve()."""


import numpy as np
import pandas as pd
import pytest

from cyclimb.io import external
from cyclimb.model import kinematics
from cyclimb.model.params import Options, thesis_bike, thesis_rider
from cyclimb.model.solver import JOINTS, geometry, solve
from cyclimb.studies import measured as me
from tests.studies.mirror import external_mirror as _mirror


def _signal(method, n=90):
    deg = np.arange(n + 1) * 360.0 / n  # includes 360 = 0
    th = np.deg2rad(deg)
    y = 3.0 + np.sin(th) + 0.5 * np.cos(3 * th) - 0.2 * np.sin(5 * th)
    return deg, y, me.periodic_signal(deg, y, method=method)


@pytest.mark.parametrize("method", ["fourier", "spline"])
def test_interpolant_reproduces_nodes(method):
    deg, y, s = _signal(method)
    np.testing.assert_allclose(s(np.deg2rad(deg[:-1])), y[:-1], rtol=0, atol=1e-12)


@pytest.mark.parametrize("method,tol", [("fourier", 1e-7), ("spline", 1e-3)])
def test_interpolant_derivatives_match_finite_differences(method, tol):
    _, _, s = _signal(method)
    th = np.linspace(0.01, 6.2, 37)
    h = 1e-5
    # central differences: truncation h^2 ~ 1e-10, round-off 1e-16/h^2 ~ 1e-6 for nu=2
    np.testing.assert_allclose(s(th, 1), (s(th + h) - s(th - h)) / (2 * h), atol=tol)
    np.testing.assert_allclose(s(th, 2), (s(th + h, 1) - s(th - h, 1)) / (2 * h), atol=tol)


def test_fourier_derivative_is_exact_for_a_trig_polynomial():
    _, _, s = _signal("fourier")
    th = np.linspace(0, 2 * np.pi, 50)
    exact = np.cos(th) - 1.5 * np.sin(3 * th) - 1.0 * np.cos(5 * th)
    np.testing.assert_allclose(s(th, 1), exact, atol=1e-12)


@pytest.mark.parametrize("method", ["fourier", "spline"])
def test_grid_evaluation_and_memo_equal_elementwise_evaluation(method):
    """A (cadences, angles) grid, evaluated at once, again (remembered) and after the caller
    changed the first result, equals the angles evaluated one by one, bit for bit."""
    _, _, s = _signal(method)
    th = np.broadcast_to(np.linspace(0.0, 2 * np.pi, 72, endpoint=False), (5, 72)).copy()
    th[3] += 0.1  # one row at other angles
    one_by_one = np.array([[s(np.array([t]), 1)[0] for t in row] for row in th])
    first = s(th, 1)
    np.testing.assert_array_equal(first, one_by_one)
    first[:] = 0.0  # a caller writing into its result must not change the next one
    np.testing.assert_array_equal(s(th, 1), one_by_one)
    assert not np.array_equal(s(th, 0), s(th, 1))  # the derivative order is in the key


def test_mismatched_cycle_ends_raise():
    with pytest.raises(ValueError, match="differ"):
        me.periodic_signal([0, 120, 240, 360], [1.0, 2.0, 3.0, 1.5])


def test_foot_from_pedal_angle_rates_are_time_derivatives():
    deg, y, s = _signal("fourier")
    alpha = me.PeriodicSignal(s.theta, 0.2 * (s.values - 3.0))
    t = np.linspace(0, 0.5, 2001)
    q1_d0, q1_dd = 6.0, 2.0
    q1 = q1_d0 * t + 0.5 * q1_dd * t**2
    fa = me.foot_from_pedal_angle(q1, q1_d0 + q1_dd * t, q1_dd, alpha)
    dt = t[1] - t[0]
    # second-order differences on 2001 points: error ~ dt^2 |q2'''| < 1e-4 rad/s
    np.testing.assert_allclose(fa.q2_d[1:-1], np.gradient(fa.q2, dt)[1:-1], atol=1e-4)
    np.testing.assert_allclose(fa.q2_dd[2:-2], np.gradient(fa.q2_d, dt)[2:-2], atol=1e-3)


def test_frames_agree_for_the_tangential_load(angles):
    # F_R tangent to the crank, written in each frame, gives the same bicycle-frame force
    F_R, a = 500.0, 0.3 * np.sin(angles)
    crank = me.force_on_pedal("crank", F_R, 0.0, q1=angles)
    bike = me.force_on_pedal("bicycle", F_R * np.cos(angles), -F_R * np.sin(angles))
    np.testing.assert_allclose(crank, bike, atol=1e-12)
    t = crank[..., 0] * np.cos(a) - crank[..., 1] * np.sin(a)
    n = crank[..., 0] * np.sin(a) + crank[..., 1] * np.cos(a)
    np.testing.assert_allclose(me.force_on_pedal("pedal", t, n, alpha=a), crank, atol=1e-12)


def test_thesis_load_reproduces_solve():
    saddle = [72.0, 75.0, 80.0]
    res = me.solve_measured(me.thesis_load(), saddle_pct=saddle, rpm=64.0)
    ref = solve(64.0, 0.0, saddle, 0.0, model="consistent")
    for j in JOINTS:  # same equations, same arrays: round-off (1e-10 N m)
        np.testing.assert_allclose(getattr(res, j).total, getattr(ref, j).total, atol=1e-10)


def test_interpolated_thesis_load_and_foot_reproduce_solve():
    # the thesis load and foot angle (eq. 3.72) given as 1-deg data, as Park & Caldwell's
    bike, opts = thesis_bike(), Options().resolve("consistent")
    l_f = geometry(thesis_rider(), bike, opts).l_f
    deg = np.arange(361.0)
    q = np.deg2rad(deg)
    q2 = kinematics.foot_angle(q, 0.0, 0.0, l_c=bike.l_c, l_f=l_f).q2
    data = pd.DataFrame({"crank_angle_deg": deg,
                         "ap_force_mean_N": bike.F_R * np.cos(q),
                         "vertical_force_mean_N": -bike.F_R * np.sin(q),
                         "pedal_angle_mean_deg": -np.degrees(q2)})
    data.iloc[-1, 1:] = data.iloc[0, 1:]  # 360 deg repeats 0 deg exactly, as in the data
    load = me.park_caldwell_load(data, seam="keep")
    rpm = np.array([[10.0], [64.0], [130.0]])
    res = me.solve_measured(load, saddle_pct=[72.0, 80.0], rpm=rpm)
    ref = solve(rpm, 0.0, [72.0, 80.0], 0.0)
    for j in JOINTS:
        # q2 = arcsin(k sin q1) is analytic in a strip |Im q1| < 1.05, so its 360-point
        # Fourier interpolant is exact to round-off; 1e-7 N m allows the q2'' amplification
        np.testing.assert_allclose(getattr(res, j).total, getattr(ref, j).total, atol=1e-7)


def test_unreachable_saddle_is_masked():
    res = me.solve_measured(me.thesis_load(), saddle_pct=[75.0, 100.0], rpm=64.0)
    assert res.reachable.tolist() == [True, False]
    assert np.isnan(res.knee.total[1]).all()


def test_park_caldwell_power_and_peaks():
    mirror = _mirror()
    load = me.park_caldwell_load(external.load_park_caldwell(external.fetch(
        "park_caldwell_mat", mirror=mirror)))
    assert load.cadence_rpm == pytest.approx(60 / 1.914)
    # the data do positive work on the crank (downstroke push): mean power > 0
    assert me.mean_crank_power(load) > 0
    res = me.solve_measured(load, saddle_pct=75.0)
    assert res.reachable
    table = me.peak_table(res, label=load.label)
    assert np.isfinite(table["max_Nm"]).all()


def test_kautz_loads_are_pedal_frame():
    mirror = _mirror()
    k = external.load_kautz(external.fetch("kautz1991_normal", mirror=mirror),
                            external.fetch("kautz1991_tangential", mirror=mirror))
    # a crank-tangential force doing the work would average P / (l_c q1_d) >> 15 N
    assert k.groupby("group")["tangential_force_N"].mean().abs().max() < 20.0
    load = me.kautz_load(k, group="high", cadence_rpm=64.0, cadence_source="test")
    np.testing.assert_allclose(load.c2(0.0), k[(k.group == "high") & (k["sample"] == 0)]
                               ["normal_force_N"].mean(), atol=1e-9)
    assert me.mean_crank_power(load, rpm=64.0) > 0


def test_spline_without_a_node_at_zero_is_periodic():
    # nodes 1..359 deg (no sample at 0): the closing interval 359 -> 361 deg is smooth
    deg = np.arange(1.0, 360.0)
    y = np.sin(np.deg2rad(deg))
    s = me.periodic_signal(deg, y, method="spline")
    th = np.deg2rad([359.0, 359.5, 0.0, 0.5, 1.0])
    # cubic spline error h^4 |f''''| / 384 ~ 1e-10 for h = 1 deg; f'' error ~ h^2 / 12 ~ 3e-5
    np.testing.assert_allclose(s(th), np.sin(th), atol=1e-8)
    np.testing.assert_allclose(s(th, 2), -np.sin(th), atol=1e-3)


def test_fourier_phases_are_shared_and_the_values_unchanged():
    """Signals with as many terms share exp(i m theta); a scaled copy evaluates to the direct
    sum bit for bit, before and after the shared table is full, and the table is read-only."""
    me._phase_table.cache_clear()
    _, _, s = _signal("fourier")
    n = s.values.size
    c = np.fft.rfft(2.5 * s.values) / n
    m = np.arange(c.size)
    w = np.full(c.size, 2.0)
    w[0] = 1.0
    if n % 2 == 0:
        w[-1] = 1.0
    scaled = me.PeriodicSignal(theta=s.theta, values=2.5 * s.values)
    for k in range(me.PHASES_SIZE + 2):  # more angle sets than the tables kept
        th = np.linspace(0.0, 2 * np.pi, 30 + k, endpoint=False)
        for nu in (0, 1, 2):
            direct = np.real(((w * c * (1j * m) ** nu) * np.exp(1j * m * th[:, None])).sum(-1))
            assert scaled(th, nu).tobytes() == direct.tobytes()
            s(th, nu)  # the unscaled signal uses the same table entry
    assert me._phase_table.cache_info().currsize == me.PHASES_SIZE
    table = me._phases(c.size, th)
    assert table is me._phases(c.size, th.copy())  # shared, not recomputed
    with pytest.raises(ValueError):
        table[0, 0] = 0.0
