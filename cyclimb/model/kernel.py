"""Fused compiled kernel of :func:`cyclimb.model.solve` (numba): the same equations, one pass.

The numpy path (:mod:`~cyclimb.model.kinematics`, :mod:`~cyclimb.model.mass_centres`,
:mod:`~cyclimb.model.dynamics`, :mod:`~cyclimb.model.printed`) stays the tested reference;
this module evaluates the same expressions, in the same order, one crank-angle point at a
time, so no temporary arrays are made (``tests/model/test_kernel.py`` checks agreement to
1e-12 relative in every option combination).

Glossary as in :mod:`cyclimb.model.kinematics` (``q1, q2, theta1, theta2, phi_f``, lengths
``l_c, l_f, l_s, l_t``, hip position ``l_x, l_y``), :mod:`cyclimb.model.dynamics` and
:mod:`cyclimb.model.printed`. ``s, c`` are sin q1 and cos q1.

Only the angles' sines and cosines enter the joint moments, so the kernel takes them from
exact identities instead of evaluating inverse trigonometric functions and then their
sines (every identity holds on the branch the numpy path takes):

- q2 = arcsin(s2) in [-pi/2, pi/2] (eq. 3.72): cos q2 = sqrt(1 - s2^2); the vertical foot
  reference phi_f = q2 + pi/2 has (cos, sin) phi_f = (-sin q2, cos q2);
- consistent theta2 = atan2(Y, X) + sign arccos(A/R) (eq. 3.29 re-derived): cos and sin
  from the angle sum with (X, Y)/hypot(X, Y) and (A/R, sqrt(1 - (A/R)^2));
- consistent theta1 = atan2(v, u) (eq. 3.18): (cos, sin) = (u, v)/hypot(u, v);
- printed theta2 = 2 arctan t (eq. 3.46): cos = (1 - t^2)/(1 + t^2), sin = 2t/(1 + t^2);
- printed theta1 = arctan(num/den) (eq. 3.19, principal value, cos >= 0):
  (cos, sin) = (|den|, num sgn den)/hypot(num, den);
- sines and cosines of sums and differences (eqs 3.53, 3.59, 3.69) by the addition
  theorems.

These agree with the numpy path to round-off (about 1e-16 relative, amplified by
1/|sin(theta2 - theta1)| near the singular Jacobian of eq. 3.53). A condition within a
few ulp of the edge of the reachable range may be classified differently by the two
engines; none of the thesis's condition grids is that close.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit, prange

from cyclimb.model import bicycle
from cyclimb.model.params import rpm_to_rad_s

#: Per-condition parameters, the columns of the kernel's parameter matrix.
PARAMS = ("q1_d", "q1_dd", "xdd", "mu", "l_y", "M_BR", "l_c", "l_f", "l_s", "l_t", "l_x",
          "m_f", "m_s", "m_t", "c_f", "c_s", "c_t", "I_fcg", "I_scg", "I_tcg", "F_R", "g")
#: Output fields per joint, in the order of :class:`cyclimb.model.dynamics.JointMoment`.
FIELDS = ("total", "torque", "vertical", "horizontal", "distal")
#: Relative margin of the reach checks, as :func:`cyclimb.model.reach.closes`.
MARGIN = 1e-9


def parameter_matrix(p: dict, N: int) -> np.ndarray:
    """Parameter matrix (N, len(PARAMS)) from the flat per-condition arrays of ``solve``.

    q1_d, q1_dd and M_BR are computed exactly as the numpy path computes them (eqs 3.11
    and 3.12), so both engines start from bit-identical inputs.
    """
    derived = {
        "q1_d": rpm_to_rad_s(p["rpm"]),
        "q1_dd": bicycle.crank_acceleration(p["accel"], r_bw=p["r_bw"], T_wheel=p["T_wheel"],
                                            T_cog=p["T_cog"]),
        "xdd": p["accel"],
        "M_BR": bicycle.bicycle_rider_mass(p["M_B"], p["M_R"]),
    }
    P = np.empty((len(PARAMS), N)).T  # column-major: each parameter fills one contiguous run
    for k, name in enumerate(PARAMS):
        P[:, k] = derived[name] if name in derived else p[name]
    return P


def _by_parameter(P) -> np.ndarray:
    """The parameter matrix as the compiled functions take it: (len(PARAMS), N), C order.

    A view of :func:`parameter_matrix`'s column-major matrix. One memory layout for every
    N (an (N, 22) column-major matrix is C-contiguous too when N = 1, so numba would type
    it differently from N > 1), so each compiled function has one specialisation.
    """
    return np.ascontiguousarray(P.T)


def closes(model: str, opts, q1, P) -> np.ndarray:
    """Boolean (N, n): True where the linkage closes (as :func:`cyclimb.model.reach.closes`)."""
    sq, cq = np.sin(q1), np.cos(q1)
    ok = np.empty((P.shape[0], len(q1)), dtype=np.bool_)
    if model == "consistent":
        _closes_consistent(sq, cq, _by_parameter(P), opts.foot_reference == "vertical", ok)
    else:
        _closes_printed(sq, cq, _by_parameter(P), opts.quadratic_constant == "eq3.40", ok)
    return ok


#: What :func:`moments` returns: every field, the totals only, or the totals' thesis averages.
REDUCTIONS = (None, "total", "mean_abs")
_MODE = {None: 0, "total": 1, "mean_abs": 2}
#: numpy's PW_BLOCKSIZE: above this many angles numpy sums halves recursively, which the
#: in-kernel average does not reproduce; ``mean_abs`` then averages the totals in numpy.
PAIRWISE_BLOCK = 128
#: Conditions per parallel work item (each item allocates one (3, n) buffer).
CHUNK = 64


def moments(model: str, opts, q1, P, keep, *, reduce=None, parallel=False) -> np.ndarray:
    """Joint moments [N m]; NaN where ``keep`` is False. Joints are ankle, knee, hip.

    ``reduce=None``: shape (3 joints, 5 fields, N, n), fields as :data:`FIELDS`;
    ``reduce='total'``: the totals only, (3, N, n); ``reduce='mean_abs'``: the thesis
    average of each total (section 4.1: sum of |M| over the n angles divided by n), (3, N),
    bit-identical to ``np.mean(np.abs(total), axis=-1)`` (summed in numpy's pairwise order)
    without the profiles being stored. ``parallel`` spreads the conditions over numba's
    threads (``prange``); every condition is computed by the same code either way, so the
    results do not depend on it.
    """
    if reduce not in REDUCTIONS:
        raise ValueError(f"reduce={reduce!r} is not allowed; choose None, 'total' or 'mean_abs'")
    sq, cq = np.sin(q1), np.cos(q1)
    N, n = P.shape[0], len(q1)
    if reduce == "mean_abs" and n > PAIRWISE_BLOCK:
        tot = moments(model, opts, q1, P, keep, reduce="total", parallel=parallel)
        return np.mean(np.abs(tot), axis=-1)
    mode = _MODE[reduce]
    shape = {0: (3, len(FIELDS), N, n), 1: (3, 1, N, n), 2: (3, 1, N, 1)}[mode]
    out = np.empty(shape)
    knee_sign = {"plus": 1.0, "minus": -1.0}[opts.knee_branch]
    if model == "consistent":
        travel_sign = {"+x": 1.0, "-x": -1.0}[opts.travel_direction]
        if opts.pedal_load not in ("tangential", "propulsive"):
            raise ValueError(f"pedal_load={opts.pedal_load!r} is not allowed; "
                             "choose tangential or propulsive")
        run = _run_consistent_parallel if parallel else _run_consistent
        run(sq, cq, _by_parameter(P), keep, opts.foot_reference == "vertical", knee_sign,
            opts.pedal_load == "tangential", travel_sign, mode, out)
    else:
        run = _run_printed_parallel if parallel else _run_printed
        run(sq, cq, _by_parameter(P), keep, knee_sign, opts.quadratic_constant == "eq3.40",
            mode, out)
    if mode == 1:
        return out[:, 0]
    if mode == 2:
        return out[:, 0, :, 0]
    return out


@njit(cache=True, nogil=True, error_model="numpy")
def _foot(s, k, vertical):
    """sin q2 = k sin q1 (eq. 3.71), cos q2 and the foot direction (cos, sin) phi_f."""
    s2 = k * s
    c2 = math.sqrt(1.0 - s2 * s2)
    if vertical:
        return s2, c2, -s2, c2
    return s2, c2, c2, s2


@njit(cache=True, nogil=True, error_model="numpy")
def _closes_consistent(sq, cq, Q, vertical, ok):
    for i in range(Q.shape[1]):
        l_y, l_c, l_f, l_s, l_t, l_x = Q[4, i], Q[6, i], Q[7, i], Q[8, i], Q[9, i], Q[10, i]
        k = l_c / l_f
        hi = (l_s + l_t) * (1 - MARGIN)
        lo = abs(l_s - l_t) * (1 + MARGIN)
        row = ok[i]  # a contiguous row: the angle loop is vectorised
        for j in range(sq.shape[0]):
            s, c = sq[j], cq[j]
            _, _, efx, efy = _foot(s, k, vertical)
            dx, dy = l_x - (l_c * s + l_f * efx), l_y - (l_c * c + l_f * efy)
            d = math.sqrt(dx * dx + dy * dy)  # hypot to 1 ulp; the margin is 1e-9
            row[j] = (d < hi) and (d > lo)


@njit(cache=True, nogil=True, error_model="numpy")
def _printed_terms(s, c, l_y, l_c, l_f, l_s, l_t, l_x, eq340):
    """sin q2, cos q2, A, B, C (eqs 3.26-3.28, 3.72) and the discriminant of eq. 3.44."""
    sq2 = l_c * s / l_f
    cq2 = math.sqrt(1.0 - sq2 * sq2)
    Xp = l_x + l_c * s - l_f * cq2
    Yp = l_y + l_c * c - l_f * sq2
    A = Yp**2 + Xp**2 + l_t**2 - l_s**2
    B = 2.0 * Xp * l_t
    C = 2.0 * Yp * l_t
    cc = A - C if eq340 else A - B
    disc = 4.0 * C**2 - 4.0 * (A + B) * cc
    return sq2, cq2, A, B, C, disc


@njit(cache=True, nogil=True, error_model="numpy")
def _closes_printed(sq, cq, Q, eq340, ok):
    for i in range(Q.shape[1]):
        l_y, l_c, l_f, l_s, l_t, l_x = Q[4, i], Q[6, i], Q[7, i], Q[8, i], Q[9, i], Q[10, i]
        row = ok[i]
        for j in range(sq.shape[0]):
            _, _, A, B, _, disc = _printed_terms(sq[j], cq[j], l_y, l_c, l_f, l_s, l_t, l_x,
                                                 eq340)
            row[j] = (disc >= 0) and (abs(A + B) > MARGIN)



@njit(cache=True, nogil=True, error_model="numpy")
def _row(Q, i):
    """Parameters of condition ``i`` as a tuple, in the order of :data:`PARAMS`."""
    return (Q[0, i], Q[1, i], Q[2, i], Q[3, i], Q[4, i], Q[5, i], Q[6, i], Q[7, i], Q[8, i],
            Q[9, i], Q[10, i], Q[11, i], Q[12, i], Q[13, i], Q[14, i], Q[15, i], Q[16, i],
            Q[17, i], Q[18, i], Q[19, i], Q[20, i], Q[21, i])


@njit(cache=True, nogil=True, error_model="numpy")
def _pairwise_abs_sum(a, n):
    """sum_i |a[i]| for i < n <= 128, in numpy's pairwise order (``pairwise_sum`` of
    numpy/_core/src/umath/loops_utils.h.src: eight running sums)."""
    if n < 8:
        res = 0.0
        for i in range(n):
            res += abs(a[i])
        return res
    r0, r1, r2, r3 = abs(a[0]), abs(a[1]), abs(a[2]), abs(a[3])
    r4, r5, r6, r7 = abs(a[4]), abs(a[5]), abs(a[6]), abs(a[7])
    i = 8
    end = n - n % 8
    while i < end:
        r0 += abs(a[i])
        r1 += abs(a[i + 1])
        r2 += abs(a[i + 2])
        r3 += abs(a[i + 3])
        r4 += abs(a[i + 4])
        r5 += abs(a[i + 5])
        r6 += abs(a[i + 6])
        r7 += abs(a[i + 7])
        i += 8
    res = ((r0 + r1) + (r2 + r3)) + ((r4 + r5) + (r6 + r7))
    while i < n:
        res += abs(a[i])
        i += 1
    return res


@njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _field_rows(out, i):
    """The 15 output rows of condition ``i`` (mode 0), joint by joint in :data:`FIELDS`
    order: contiguous 1-D views, so the angle loops that fill them are vectorised."""
    return (out[0, 0, i], out[0, 1, i], out[0, 2, i], out[0, 3, i], out[0, 4, i],
            out[1, 0, i], out[1, 1, i], out[1, 2, i], out[1, 3, i], out[1, 4, i],
            out[2, 0, i], out[2, 1, i], out[2, 2, i], out[2, 3, i], out[2, 4, i])


@njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _store_fields(w, j, r):
    """Write the 12 values of one point (:func:`_consistent_point`) to every field of
    :func:`_field_rows`: the ankle has no distal part, the knee's is the ankle's total and
    the hip's the knee's."""
    w[0][j], w[1][j], w[2][j], w[3][j], w[4][j] = r[0], r[1], r[2], r[3], 0.0
    w[5][j], w[6][j], w[7][j], w[8][j], w[9][j] = r[4], r[5], r[6], r[7], r[0]
    w[10][j], w[11][j], w[12][j], w[13][j], w[14][j] = r[8], r[9], r[10], r[11], r[4]


@njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _total_rows(out, buf, mode, i):
    """The three totals' rows of condition ``i``: in ``out`` (mode 1) or in the
    condition's buffer for the average (mode 2)."""
    if mode == 1:
        return out[0, 0, i], out[1, 0, i], out[2, 0, i]
    return buf[0], buf[1], buf[2]


@njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _finish(out, buf, mode, i, n):
    """Mode 2: the thesis average of each joint's total over the condition's n angles."""
    if mode == 2:
        for a in range(3):
            out[a, 0, i, 0] = _pairwise_abs_sum(buf[a], n) / n


@njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _nan_condition(out, i):
    for a in range(out.shape[0]):
        for b in range(out.shape[1]):
            for j in range(out.shape[3]):
                out[a, b, i, j] = np.nan


@njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _consistent_point(s, c, p, vertical, knee_sign, tangential, travel_sign):
    """Consistent model at one crank angle (s, c = sin q1, cos q1) and condition ``p``
    (:func:`_row`): kinematics.linkage, mass_centres, dynamics.pedal_load, joint_loads.

    Returns (ankle, torque, vertical, horizontal) of the ankle, then of the knee, then of
    the hip [N m]; the distal parts are the ankle's (knee) and knee's (hip) totals.
    """
    q1_d, q1_dd, xdd, mu, l_y, M_BR = p[0], p[1], p[2], p[3], p[4], p[5]
    l_c, l_f, l_s, l_t, l_x = p[6], p[7], p[8], p[9], p[10]
    m_f, m_s, m_t, c_f, c_s, c_t = p[11], p[12], p[13], p[14], p[15], p[16]
    I_fcg, I_scg, I_tcg, F_R, g = p[17], p[18], p[19], p[20], p[21]
    k = l_c / l_f
    gy = -1.0 * g  # g_vec = (0, -g)
    ax_frame = travel_sign * xdd  # absolute_acceleration: + s xdd e_x
    F_prop = M_BR * (xdd + mu * g) * 1.0  # eq. 3.15
    # foot_angle (eqs 3.71-3.72 and their exact derivatives)
    s2, c2f, efx, efy = _foot(s, k, vertical)
    q2_d = k * q1_d * c / c2f
    q2_dd = (k * (q1_dd * c - q1_d**2 * s) + q2_d**2 * s2) / c2f
    # pedal, eq. 3.17 first terms
    Px, Py = l_c * s, l_c * c
    lcq = l_c * q1_d
    Pdx, Pdy = lcq * c, lcq * -s
    lcqq, lcq2 = l_c * q1_dd, l_c * q1_d**2
    Pddx, Pddy = lcqq * c - lcq2 * s, lcqq * -s - lcq2 * c
    # ankle = pedal + foot vector
    Ax, Ay = Px + l_f * efx, Py + l_f * efy
    w, wdd, w2 = l_f * q2_d, l_f * q2_dd, l_f * q2_d**2
    Adx, Ady = Pdx + w * -efy, Pdy + w * efx
    Addx = Pddx + wdd * -efy - w2 * efx
    Addy = Pddy + wdd * efx - w2 * efy
    # thigh and shank (eq. 3.29 re-derived, eq. 3.18)
    X, Y = l_x - Ax, l_y - Ay
    A_ = X**2 + Y**2 + l_t**2 - l_s**2
    r = math.sqrt(X * X + Y * Y)
    cd = A_ / (2.0 * l_t * r)
    sd = math.sqrt(1.0 - cd * cd)
    cph, sph = X / r, Y / r
    c2 = cph * cd - knee_sign * sph * sd
    sn2 = sph * cd + knee_sign * cph * sd
    u, v = X - l_t * c2, Y - l_t * sn2
    h = math.sqrt(u * u + v * v)
    c1, s1 = u / h, v / h
    # velocity and acceleration loops, eqs 3.49, 3.53, 3.62 (Cramer's rule)
    det = l_s * l_t * (sn2 * c1 - c2 * s1)
    b0, b1 = -Adx, -Ady
    t1d = (l_t * c2 * b0 + l_t * sn2 * b1) / det
    t2d = (-l_s * c1 * b0 - l_s * s1 * b1) / det
    b0 = -Addx + l_s * t1d**2 * c1 + l_t * t2d**2 * c2
    b1 = -Addy + l_s * t1d**2 * s1 + l_t * t2d**2 * sn2
    t1dd = (l_t * c2 * b0 + l_t * sn2 * b1) / det
    t2dd = (-l_s * c1 * b0 - l_s * s1 * b1) / det
    Kx, Ky = Ax + l_s * c1, Ay + l_s * s1
    ka, kc = l_s * t1dd, l_s * t1d**2
    Kddx = Addx + ka * -s1 - kc * c1
    Kddy = Addy + ka * c1 - kc * s1
    # centres of mass (eqs 3.82-3.90 as vectors)
    Gfx, Gfy = Ax + c_f * (Px - Ax), Ay + c_f * (Py - Ay)
    Gsx, Gsy = Kx + c_s * (Ax - Kx), Ky + c_s * (Ay - Ky)
    Gtx, Gty = l_x + c_t * (Kx - l_x), l_y + c_t * (Ky - l_y)
    afx = Addx + c_f * (Pddx - Addx) + ax_frame
    afy = Addy + c_f * (Pddy - Addy) + 0.0
    asx = Kddx + c_s * (Addx - Kddx) + ax_frame
    asy = Kddy + c_s * (Addy - Kddy) + 0.0
    atx = (0.0 + c_t * (Kddx - 0.0)) + ax_frame
    aty = (0.0 + c_t * (Kddy - 0.0)) + 0.0
    # pedal load (eqs 3.1-3.2, 3.15, 3.91a-b) and Newton-Euler, distal to proximal
    FPx = -(F_R * c) if tangential else -F_prop
    FPy = F_R * s
    FAx, FAy = m_f * (afx - 0.0) - FPx, m_f * (afy - gy) - FPy
    FKx, FKy = m_s * (asx - 0.0) + FAx, m_s * (asy - gy) + FAy
    FHx, FHy = m_t * (atx - 0.0) + FKx, m_t * (aty - gy) + FKy
    # ankle: (A - G_f) x F_A + (P - G_f) x F_P, split vertical/horizontal
    a_v = (Ax - Gfx) * FAy + (Px - Gfx) * FPy
    a_h = -(Ay - Gfy) * FAx + -(Py - Gfy) * FPx
    a_t = -(I_fcg * q2_dd)
    ankle = a_t + a_v + a_h + 0.0
    # knee: (K - G_s) x F_K + (A - G_s) x (-F_A)
    k_v = (Kx - Gsx) * FKy + (Ax - Gsx) * -FAy
    k_h = -(Ky - Gsy) * FKx + -(Ay - Gsy) * -FAx
    k_t = -(I_scg * t1dd)
    knee = k_t + k_v + k_h + ankle
    # hip: (Hp - G_t) x F_H + (K - G_t) x (-F_K)
    h_v = (l_x - Gtx) * FHy + (Kx - Gtx) * -FKy
    h_h = -(l_y - Gty) * FHx + -(Ky - Gty) * -FKx
    h_t = -(I_tcg * t2dd)
    return (ankle, a_t, a_v, a_h, knee, k_t, k_v, k_h, h_t + h_v + h_h + knee, h_t, h_v, h_h)


@njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _chunk_consistent(sq, cq, Q, keep, vertical, knee_sign, tangential, travel_sign, mode,
                      out, t):
    """Conditions t*CHUNK .. (t+1)*CHUNK of the consistent model into ``out``."""
    n = sq.shape[0]
    buf = np.empty((3, n if mode == 2 else 0))
    for i in range(t * CHUNK, min(Q.shape[1], (t + 1) * CHUNK)):
        if not keep[i]:
            _nan_condition(out, i)
            continue
        p = _row(Q, i)
        if mode == 0:
            w = _field_rows(out, i)
            for j in range(n):
                r = _consistent_point(sq[j], cq[j], p, vertical, knee_sign, tangential,
                                      travel_sign)
                _store_fields(w, j, r)
            continue
        t0, t1, t2 = _total_rows(out, buf, mode, i)
        for j in range(n):
            r = _consistent_point(sq[j], cq[j], p, vertical, knee_sign, tangential, travel_sign)
            t0[j], t1[j], t2[j] = r[0], r[4], r[8]
        _finish(out, buf, mode, i, n)


@njit(cache=True, nogil=True, error_model="numpy")
def _run_consistent(sq, cq, Q, keep, vertical, knee_sign, tangential, travel_sign, mode, out):
    for t in range(-(-Q.shape[1] // CHUNK)):
        _chunk_consistent(sq, cq, Q, keep, vertical, knee_sign, tangential, travel_sign, mode,
                          out, t)


@njit(cache=True, nogil=True, error_model="numpy", parallel=True)
def _run_consistent_parallel(sq, cq, Q, keep, vertical, knee_sign, tangential, travel_sign,
                             mode, out):
    for t in prange(-(-Q.shape[1] // CHUNK)):
        _chunk_consistent(sq, cq, Q, keep, vertical, knee_sign, tangential, travel_sign, mode,
                          out, t)


@njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _printed_point(s, c, p, knee_sign, eq340):
    """Printed model at one crank angle and condition ``p``: printed.printed_kinematics and
    printed.printed_loads; returns as :func:`_consistent_point`."""
    q1_d, q1_dd, xdd, mu, l_y, M_BR = p[0], p[1], p[2], p[3], p[4], p[5]
    l_c, l_f, l_s, l_t, l_x = p[6], p[7], p[8], p[9], p[10]
    m_f, m_s, m_t = p[11], p[12], p[13]
    I_fcg, I_scg, I_tcg, F_R, g = p[17], p[18], p[19], p[20], p[21]
    k = l_c / l_f
    sq2, cq2, A, B, C, disc = _printed_terms(s, c, l_y, l_c, l_f, l_s, l_t, l_x, eq340)
    root = math.sqrt(1.0 - (k * s) ** 2)
    q2_d = -l_c * q1_d * c / (l_f * root)  # eq. 3.74
    v = l_f * root  # eq. 3.76
    u_d = l_c * (q1_d**2 * s - q1_dd * c)
    q2_dd = (v * u_d + (l_c * q1_d * c) ** 2 / root) / (l_f**2 * root**2)  # eq. 3.78
    t = (2.0 * C + knee_sign * math.sqrt(disc)) / (2.0 * (A + B))  # eq. 3.44
    ct2, st2 = (1.0 - t * t) / (1.0 + t * t), 2.0 * t / (1.0 + t * t)  # eq. 3.46
    num = l_y + l_c * c - l_f * sq2 - l_t * st2  # eq. 3.19
    den = l_f * cq2 + l_t * ct2 - l_c * s - l_x
    hyp = math.sqrt(num * num + den * den)
    ct1, st1 = abs(den) / hyp, num * math.copysign(1.0, den) / hyp
    d21 = st2 * ct1 - ct2 * st1
    t1d = (q2_d * l_f * (sq2 * ct2 - cq2 * st2) - q1_d * l_c * (ct2 * c - st2 * s)) / (
        l_s * d21)  # eq. 3.59a
    t2d = (q1_d * l_c * (ct1 * c - st1 * s) + q2_d * l_f * (st1 * cq2 - ct1 * sq2)) / (
        l_t * d21)  # eq. 3.59b
    c21 = ct2 * ct1 + st2 * st1
    t1dd = (  # eq. 3.69a
        q1_d**2 * l_c * (st2 * c + ct2 * s) + q2_d**2 * l_f * (ct2 * cq2 + st2 * sq2)
        + t1d**2 * l_s * c21 - t2d**2 * l_t
        - q1_dd * l_c * (ct2 * c + st2 * s) + q2_dd * l_f * (sq2 * ct2 - cq2 * st2)
    ) / (l_s * d21)
    t2dd = (  # eq. 3.69b
        -q1_d**2 * l_c * (st1 * c + ct1 * s) - q2_d**2 * l_f * (cq2 * ct1 + sq2 * st1)
        - t1d**2 * l_s + t2d**2 * l_t * c21
        + q1_dd * l_c * (ct1 * c + st1 * s) + q2_dd * l_f * (st1 * cq2 - ct1 * sq2)
    ) / (l_t * d21)
    crank_x = l_c * (-q1_d**2 * s + q1_dd * c)
    crank_y = l_c * (q1_d**2 * c + q1_dd * s)
    foot_x = q2_d**2 * cq2 + q2_dd * sq2
    foot_y = -q2_d**2 * sq2 + q2_dd * cq2
    shank_x = t1d**2 * ct1 + t1dd * st1
    shank_y = -t1d**2 * st1 + t1dd * ct1
    thigh_x = t2d**2 * ct2 + t2dd * st2
    thigh_y = -t2d**2 * st2 + t2dd * ct2
    X_f = crank_x - 0.5 * l_f * foot_x  # eq. 3.84a
    Y_f = -crank_y + 0.5 * l_f * foot_y  # eq. 3.84b
    X_s = crank_x - l_f * foot_x - 0.5 * l_s * shank_x  # eq. 3.87a
    Y_s = -crank_y + l_f * foot_y + 0.5 * l_s * shank_y  # eq. 3.87b
    X_t = crank_x - l_f * foot_x - l_s * shank_x - 0.5 * l_t * thigh_x  # eq. 3.90a
    Y_t = +crank_y + l_f * foot_y + l_s * shank_y + 0.5 * l_t * thigh_y  # eq. 3.90b
    F_ay = F_R * s - m_f * (g + Y_f)  # eq. 3.94
    F_ax = M_BR * (xdd + mu * g) + m_f * (X_f - xdd)  # eq. 3.96
    F_ky = F_ay - m_s * (Y_s + g)  # eq. 3.97
    F_kx = F_ax + m_s * (X_s - xdd)  # eq. 3.98
    a_t = -I_fcg * q2_dd  # eq. 3.104
    a_v = 0.5 * l_f * (2 * F_R * s - m_f * (g + Y_f)) * sq2
    a_h = -0.5 * l_f * (2 * F_R * c + m_f * (X_f - xdd)) * cq2
    ankle = a_t + a_v + a_h
    k_t = -I_scg * t1dd  # eq. 3.108
    k_v = 0.5 * l_s * (2 * F_ay - m_s * (Y_s + g)) * st1
    k_h = -0.5 * l_s * (2 * F_ax + m_s * (X_s - xdd)) * ct1
    knee = k_t + k_v + k_h + ankle
    h_t = -I_tcg * t2dd  # eq. 3.112
    h_v = 0.5 * l_t * (2 * F_ky - m_t * (Y_t + g)) * st2
    h_h = -0.5 * l_t * (2 * F_kx + m_t * (X_t - xdd)) * ct2
    return (ankle, a_t, a_v, a_h, knee, k_t, k_v, k_h, h_t + h_v + h_h + knee, h_t, h_v, h_h)


@njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _chunk_printed(sq, cq, Q, keep, knee_sign, eq340, mode, out, t):
    """Conditions t*CHUNK .. (t+1)*CHUNK of the printed model into ``out``."""
    n = sq.shape[0]
    buf = np.empty((3, n if mode == 2 else 0))
    for i in range(t * CHUNK, min(Q.shape[1], (t + 1) * CHUNK)):
        if not keep[i]:
            _nan_condition(out, i)
            continue
        p = _row(Q, i)
        if mode == 0:
            w = _field_rows(out, i)
            for j in range(n):
                _store_fields(w, j, _printed_point(sq[j], cq[j], p, knee_sign, eq340))
            continue
        t0, t1, t2 = _total_rows(out, buf, mode, i)
        for j in range(n):
            r = _printed_point(sq[j], cq[j], p, knee_sign, eq340)
            t0[j], t1[j], t2[j] = r[0], r[4], r[8]
        _finish(out, buf, mode, i, n)


@njit(cache=True, nogil=True, error_model="numpy")
def _run_printed(sq, cq, Q, keep, knee_sign, eq340, mode, out):
    for t in range(-(-Q.shape[1] // CHUNK)):
        _chunk_printed(sq, cq, Q, keep, knee_sign, eq340, mode, out, t)


@njit(cache=True, nogil=True, error_model="numpy", parallel=True)
def _run_printed_parallel(sq, cq, Q, keep, knee_sign, eq340, mode, out):
    for t in prange(-(-Q.shape[1] // CHUNK)):
        _chunk_printed(sq, cq, Q, keep, knee_sign, eq340, mode, out, t)
