"""The fused kernel (engine='numba') against the numpy reference (engine='numpy').

Same equations evaluated two ways: per-section numpy modules in blocks, and one compiled
pass per crank-angle point with the angles' sines and cosines from exact identities
(cyclimb/model/kernel.py). They must agree to round-off in every option combination.
"""

from dataclasses import fields

import numpy as np
import pytest

from cyclimb.model import bicycle, printed, reach
from cyclimb.model.dynamics import JointMoment
from cyclimb.model.params import (
    OPTION_CHOICES,
    PRINTED_FIXED,
    Options,
    Rider,
    option_grid,
    rpm_to_rad_s,
    thesis_bike,
    thesis_rider,
    with_values,
)
from cyclimb.model.solver import JOINTS, geometry, reachable_saddle, solve, solve_reduced

# 1e-12 relative: the kernel's identities differ from arcsin/atan2-then-sin by a few ulp
# (~1e-16), amplified by 1/sin(theta2 - theta1)^2 near the singular Jacobian of eq. 3.53;
# measured worst case 1.7e-15 in the consistent model. Relative to the largest magnitude of
# the joint's moment and components over the revolution, since a value crossing zero has no
# relative error of its own.
RTOL = 1e-12

# Thesis ranges (Table 4.1 rows 5, 6, 12; friction 0-0.05 as config/config.yaml) plus
# heights outside the consistent model's reach, so masking is compared too.
CONDITIONS = dict(zip(("rpm", "accel", "saddle_pct", "mu"), np.ix_(
    [5.0, 64.0, 130.0], [0.0, 2.5, 5.0], [40.0, 60.0, 72.0, 78.0, 82.0, 90.0, 100.0], [0.0, 0.05]),
    strict=True))

# Every option each model lets vary: quadratic_constant exists only in the printed model,
# which fixes the options of PRINTED_FIXED.
NAMES = {"consistent": [n for n in OPTION_CHOICES if n != "quadratic_constant"],
         "printed": [n for n in OPTION_CHOICES if n not in PRINTED_FIXED]}
CASES = [(model, opts) for model in ("consistent", "printed")
         for opts in option_grid(model, NAMES[model])]


def printed_long_double(res, idx):
    """Moments of the printed equations at condition ``idx`` of ``res``, evaluated in
    80-bit long double from the same float64 inputs (the numpy path with longdouble
    arrays): {joint: {field: (n,)}}."""
    LD = np.longdouble
    opts, q1 = res.options, res.q1.astype(LD)
    rider, bike = thesis_rider(), thesis_bike()
    seg = geometry(rider, bike, opts)
    rpm, accel, mu = (float(np.asarray(getattr(res, k))[idx]) for k in ("rpm", "accel", "mu"))
    q1_d = LD(rpm_to_rad_s(rpm))
    q1_dd = LD(bicycle.crank_acceleration(accel, r_bw=bike.r_bw, T_wheel=bike.T_wheel,
                                          T_cog=bike.T_cog))
    geo = {k: LD(v) for k, v in dict(l_c=bike.l_c, l_f=seg.l_f, l_s=seg.l_s, l_t=seg.l_t,
                                      l_x=bike.l_x, l_y=float(res.l_y[idx])).items()}
    kin = printed.printed_kinematics(q1, q1_d, q1_dd, knee_branch=opts.knee_branch,
                                     quadratic_constant=opts.quadratic_constant, **geo)
    loads = printed.printed_loads(
        q1, LD(accel), LD(mu), kin, l_f=geo["l_f"], l_s=geo["l_s"], l_t=geo["l_t"],
        **{k: LD(getattr(seg, k)) for k in ("m_f", "m_s", "m_t", "I_fcg", "I_scg", "I_tcg")},
        F_R=LD(bike.F_R), M_BR=LD(bicycle.bicycle_rider_mass(bike.M_B, rider.M_R)),
        g=LD(bike.g))
    return {j: {f.name: getattr(getattr(loads, j), f.name).astype(float)
                for f in fields(JointMoment)} for j in JOINTS}


def assert_same(a, b):
    """Reachability identical; every moment and component within RTOL of its joint's scale.

    Printed model only: where the two engines differ by more (the plus root of eq. 3.44
    passes within |sin(theta2 - theta1)| = 4e-5 of the singular Jacobian at 90 % saddle),
    the kernel must be within RTOL of the long-double evaluation and no further from it
    than the numpy path (measured there: numpy 1.2e-11, kernel 3.4e-13).
    """
    np.testing.assert_array_equal(a.reachable, b.reachable)
    ok = a.reachable
    for j in JOINTS:
        ma, mb = getattr(a, j), getattr(b, j)
        scale = np.max([np.max(np.abs(getattr(ma, f.name)), axis=-1)
                        for f in fields(JointMoment)], axis=0)[..., None]
        for f in fields(JointMoment):
            x, y = getattr(ma, f.name), getattr(mb, f.name)
            assert np.isnan(y[~ok]).all(), f"{j}.{f.name}: unreachable conditions not NaN"
            err = np.where(ok[..., None], np.abs(x - y) / scale, 0.0)
            bad = np.argwhere(err.max(axis=-1) > RTOL)
            assert a.model == "printed" or not len(bad), (j, f.name, float(err.max()))
            for idx in map(tuple, bad):
                ref = printed_long_double(a, idx)[j][f.name]
                e_numba = np.max(np.abs(y[idx] - ref)) / scale[idx][0]
                e_numpy = np.max(np.abs(x[idx] - ref)) / scale[idx][0]
                assert e_numba <= RTOL and e_numba <= e_numpy, (j, f.name, idx, e_numba,
                                                                e_numpy)


def test_every_option_combination_of_both_models_is_compared():
    counts = {m: sum(1 for model, _ in CASES if model == m) for m in ("consistent", "printed")}
    expected = {m: int(np.prod([len(OPTION_CHOICES[n]) for n in NAMES[m]])) for m in NAMES}
    assert counts == expected
    assert expected["consistent"] >= 2**7 and expected["printed"] >= 2**4


def test_the_grids_include_reachable_and_unreachable_conditions():
    res = solve(**CONDITIONS, on_unreachable="mask")
    assert res.reachable.any() and not res.reachable.all()


@pytest.mark.parametrize("model,opts", CASES,
                         ids=[f"{m}-{'-'.join(str(getattr(o, f.name)) for f in fields(o))}"
                              for m, o in CASES])
def test_kernel_matches_numpy_in_every_option_combination(model, opts):
    kw = dict(CONDITIONS, model=model, options=opts, on_unreachable="mask")
    assert_same(solve(**kw, engine="numpy"), solve(**kw, engine="numba"))


def test_kernel_matches_numpy_with_array_riders_and_bikes_and_other_angle_counts():
    rider = Rider(H=np.array([1.6, 1.78, 1.95])[:, None], M_R=np.array([60.0, 75.0, 95.0])[:, None])
    bike = with_values(thesis_bike(), l_c=np.array([0.165, 0.175])[:, None, None])
    for model in ("consistent", "printed"):
        for n in (4, 73, 360):
            kw = dict(rpm=[10.0, 90.0], saddle_pct=74.0, model=model, rider=rider, bike=bike,
                      n_angles=n, on_unreachable="mask")
            a, b = solve(**kw, engine="numpy"), solve(**kw, engine="numba")
            assert a.ankle.total.shape == (2, 3, 2, n)
            assert_same(a, b)


def test_unreachable_heights_raise_the_same_error_under_both_engines():
    messages = []
    top = reachable_saddle("consistent", Options().resolve("consistent")).intervals[-1][1]
    for engine in ("numpy", "numba"):
        with pytest.raises(reach.SaddleHeightUnreachable) as e:
            solve(saddle_pct=top + 0.5, engine=engine)
        messages.append(str(e.value))
    assert messages[0] == messages[1]


def test_unknown_engine_names_the_choices():
    with pytest.raises(ValueError, match=r"engine='fortran' is not allowed; choose numba or numpy"):
        solve(engine="fortran")


# The reduced path (solve_reduced) and the threaded kernel (parallel=True): the kernel
# evaluates every point by the same code whatever it stores and however the conditions are
# spread over threads, so they must give what solve gives under the same engine bit for bit.


def _totals_and_averages(res):
    return (np.stack([getattr(res, j).total for j in JOINTS]),
            np.stack([res.mean_abs(j) for j in JOINTS]))


REDUCED_CASES = CASES[::7] + CASES[-3:]


def _check_reduced(model, opts, parallels):
    for n in (4, 7, 72, 129):  # 129 > 128: the average falls back to numpy's own sum
        kw = dict(CONDITIONS, model=model, options=opts, on_unreachable="mask", n_angles=n)
        ref = solve(**kw, parallel=False)
        tot, avg = _totals_and_averages(ref)
        assert np.isfinite(avg).any()
        for parallel in parallels:
            t = solve_reduced(**kw, reduce="total", parallel=parallel)
            m = solve_reduced(**kw, reduce="mean_abs", parallel=parallel)
            assert t.values.shape == tot.shape and m.values.shape == avg.shape
            np.testing.assert_array_equal(t.values, tot)
            np.testing.assert_array_equal(m.values, avg)
            np.testing.assert_array_equal(t.reachable, ref.reachable)
            if parallel:
                full = solve(**kw, parallel=True)
                for j in JOINTS:
                    for f in fields(JointMoment):
                        np.testing.assert_array_equal(getattr(getattr(full, j), f.name),
                                                      getattr(getattr(ref, j), f.name))


@pytest.mark.parametrize("model,opts", REDUCED_CASES,
                         ids=lambda c: str(c) if isinstance(c, str) else "opts")
def test_reduced_kernel_gives_solve_s_totals_and_averages_bit_for_bit(model, opts):
    _check_reduced(model, opts, (False,))


# Slow only in a fresh clone: compiling the threaded kernel takes 10-25 s once (numba's
# cache then holds it); the serial reduced path above stays in make test.
@pytest.mark.slow
@pytest.mark.parametrize("model,opts", REDUCED_CASES,
                         ids=lambda c: str(c) if isinstance(c, str) else "opts")
def test_threaded_kernel_gives_the_serial_kernel_s_values_bit_for_bit(model, opts):
    _check_reduced(model, opts, (True,))


@pytest.mark.parametrize("model", ["consistent", "printed"])
def test_reduced_numpy_reference_agrees_with_the_reduced_kernel(model):
    kw = dict(CONDITIONS, model=model, on_unreachable="mask")
    for reduce in ("total", "mean_abs"):
        a = solve_reduced(**kw, reduce=reduce, engine="numpy")
        b = solve_reduced(**kw, reduce=reduce, engine="numba")
        ref = solve(**kw, engine="numpy")
        ref_tot, ref_avg = _totals_and_averages(ref)
        np.testing.assert_array_equal(a.values, ref_tot if reduce == "total" else ref_avg)
        np.testing.assert_array_equal(np.isnan(a.values), np.isnan(b.values))
        ok = ref.reachable
        scale = np.max(np.abs(ref_tot[:, ok]), axis=-1)  # per joint and condition [N m]
        err = np.abs(a.values[:, ok] - b.values[:, ok])
        if reduce == "total":
            err = np.max(err, axis=-1)
        assert ok.any() and np.max(err / scale) <= RTOL


def test_reduced_kernel_over_array_riders_keeps_the_condition_shape():
    rider = Rider(H=np.array([1.6, 1.78, 1.95])[:, None], M_R=np.array([60.0, 75.0, 95.0])[:, None])
    kw = dict(rpm=[10.0, 90.0], saddle_pct=74.0, rider=rider)
    res = solve(**kw)
    m = solve_reduced(**kw, reduce="mean_abs")
    assert m.values.shape == (3, 3, 2)
    np.testing.assert_array_equal(m.values, _totals_and_averages(res)[1])


def test_unknown_reduction_names_the_choices():
    with pytest.raises(ValueError,
                       match=r"reduce='median' is not allowed; choose total or mean_abs"):
        solve_reduced(reduce="median")


def test_each_compiled_kernel_function_has_one_specialisation_for_any_condition_count():
    # One condition and many, every output mode and both models: numba compiles (and a
    # fresh clone's cache holds) one machine-code version of each function, not one per
    # memory layout of the parameter matrix.
    from cyclimb.model import kernel

    for model in ("consistent", "printed"):
        for rpm in (64.0, [20.0, 64.0, 110.0]):
            solve(rpm, saddle_pct=75.0, model=model, parallel=False)
            for reduce in ("total", "mean_abs"):
                solve_reduced(rpm, saddle_pct=75.0, model=model, reduce=reduce, parallel=False)
    for f in (kernel._closes_consistent, kernel._closes_printed, kernel._run_consistent,
              kernel._run_printed):
        assert len(f.signatures) == 1, (f.__name__, f.signatures)
