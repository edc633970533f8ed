"""Loads scaled to a mean crank power: the thesis load and measured shapes."""


import numpy as np
import pytest

from cyclimb.io import external
from cyclimb.model import solve
from cyclimb.model.params import Options
from cyclimb.model.power import crank_power
from cyclimb.studies import constant_power as cp
from cyclimb.studies import joint_power as jp
from cyclimb.studies import measured as me
from cyclimb.studies import scaled_loads as sl
from tests.studies.mirror import external_mirror as _mirror


def _load(which):
    mirror = _mirror()
    if which == "park":
        return me.park_caldwell_load(external.load_park_caldwell(
            external.fetch("park_caldwell_mat", mirror=mirror)))
    table = external.load_kautz(external.fetch("kautz1991_normal", mirror=mirror),
                                external.fetch("kautz1991_tangential", mirror=mirror))
    return me.kautz_load(table, group=which.split("_")[1], cadence_rpm=64.0,
                         cadence_source="test")


@pytest.mark.parametrize("opts", [Options(), Options(foot_reference="horizontal",
                                                      knee_branch="minus")])
def test_scaled_thesis_load_is_the_constant_power_study(opts):
    # F_R tangent to the crank scaled by P / P_shape is F_R = P / (l_c q1_d): the same
    # averages as constant_power_curves, to round-off (1e-11 N m on ~10-100 N m).
    rpm = np.arange(40.0, 141.0, 5.0)
    pct = 50.0 if opts.foot_reference == "horizontal" else 75.0
    res = sl.scaled_result(me.thesis_load(), power=200.0, rpm=rpm, saddle_pct=pct,
                           options=opts)
    c = cp.constant_power_curves("consistent", power=200.0, rpm=rpm, saddle_pct=[pct],
                                 options=opts)
    av = sl.averages(res)
    for j in ("ankle", "knee", "hip"):
        np.testing.assert_allclose(av[j], getattr(c, j)[0], rtol=0, atol=1e-11)
    k = sl.force_scale(me.thesis_load(), power=200.0, rpm=rpm, options=opts)
    np.testing.assert_allclose(k * 500.0, c.F_R, rtol=1e-13)


def test_superposition_equals_solving_the_scaled_load():
    # M(k) = M(0) + k (M(1) - M(0)) is exact: the moments are linear in the pedal load.
    park = _load("park")
    for k in (0.4, 2.3):
        a = sl.solve_scaled(park, force_scale=k, rpm=[60.0, 90.0], saddle_pct=75.0)
        b = solve([60.0, 90.0], 0.0, 75.0, 0.0, pedal=sl.scaled_load(park, k),
                  on_unreachable="mask")
        for j in ("ankle", "knee", "hip"):
            np.testing.assert_allclose(getattr(a, j).total, getattr(b, j).total, rtol=0,
                                       atol=1e-10)


@pytest.mark.parametrize("which", ["park", "kautz_low", "kautz_high"])
def test_scaled_measured_load_holds_the_power(which):
    load = _load(which)
    rpm = np.array([50.0, 90.0, 130.0])
    k = sl.force_scale(load, power=[60.0, 150.0, 300.0], rpm=rpm)
    for P, r, kk in zip((60.0, 150.0, 300.0), rpm, k, strict=True):
        st = jp.leg(sl.scaled_load(load, kk), rpm=r, saddle_pct=75.0)
        mean = np.mean(crank_power(st.F_on_pedal, st.linkage.P_d), axis=-1)
        np.testing.assert_allclose(mean, P, rtol=1e-12)
    # the shape's power is linear in the cadence (its foot angle does not depend on it)
    p = sl.shape_power(load, rpm)
    np.testing.assert_allclose(p / rpm, p[0] / rpm[0], rtol=1e-12)


def test_a_shape_without_positive_power_cannot_be_scaled():
    load = me.thesis_load(F_R=0.0)
    with pytest.raises(ValueError, match="no positive mean crank power"):
        sl.force_scale(load, power=100.0, rpm=60.0)


def test_load_family_equals_solving_at_each_power():
    # two solves give the averages at any power: k = P / P_shape, M = m0 + k (m1 - m0)
    park = _load("park")
    rpm = np.array([45.0, 80.0, 120.0])
    fam = sl.load_family(park, rpm=rpm, saddle_pct=75.0)
    for P in (40.0, 250.0):
        want = sl.averages(sl.scaled_result(park, power=P, rpm=rpm, saddle_pct=75.0))
        got = fam.averages(P)
        for j in ("ankle", "knee", "hip", "sum"):
            np.testing.assert_allclose(got[j], want[j], rtol=1e-12, atol=1e-9)
    # and the averages do change with the power (a family that ignored it would fail)
    assert np.all(np.abs(fam.averages(250.0)["knee"] - fam.averages(40.0)["knee"]) > 1.0)


@pytest.mark.parametrize("which", ["park", "kautz_low", "thesis"])
def test_solve_forces_is_solve_under_each_scaled_load_bit_for_bit(which):
    """One linkage for several scalings of a load: each result is solve(..., pedal=that
    load) exactly, unreachable conditions (75 % under the horizontal-foot reading) and all."""
    from cyclimb.model.solver import solve_forces

    load = me.thesis_load() if which == "thesis" else _load(which)
    forces = [load, sl.scaled_load(load, 0.0), sl.scaled_load(load, 2.7)]
    opts = Options(foot_reference="horizontal", knee_branch="minus")
    kw = dict(options=opts, on_unreachable="mask")
    conditions = ([30.0, 64.0, 130.0], 0.0, np.array([[40.0], [50.0], [75.0]]), 0.0)
    got = solve_forces(*conditions, pedal=load, forces=forces, **kw)
    assert len(got) == len(forces)
    for res, force in zip(got, forces, strict=True):
        want = solve(*conditions, pedal=force, **kw)
        np.testing.assert_array_equal(res.reachable, want.reachable)
        assert not res.reachable.all() and res.reachable.any()
        for j in ("ankle", "knee", "hip"):
            for field in ("total", "torque", "vertical", "horizontal", "distal"):
                a, b = getattr(getattr(res, j), field), getattr(getattr(want, j), field)
                if a is None:
                    assert b is None
                    continue
                assert a.tobytes() == b.tobytes(), (j, field)
    assert not np.array_equal(got[0].knee.total, got[1].knee.total)  # the forces count
    with pytest.raises(ValueError, match="forces is empty"):
        solve_forces(64.0, pedal=load, forces=[])


def test_load_family_averages_are_the_superposition_bit_for_bit():
    park = _load("park")
    rpm = np.array([45.0, 80.0])
    fam = sl.load_family(park, rpm=rpm, saddle_pct=75.0)
    for P in (40.0, 250.0, 40.0):
        k = (P / fam.p1)[:, None]
        for j in ("ankle", "knee", "hip"):
            want = np.mean(np.abs(fam.m0[j] + k * (fam.m1[j] - fam.m0[j])), axis=-1)
            assert fam.averages(P)[j].tobytes() == want.tobytes()
