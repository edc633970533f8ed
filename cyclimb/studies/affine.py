"""Thesis averages of a moment that is affine in a condition, without temporaries (numba).

Glossary: ``M0`` the moment over one revolution at a base condition [N m], shape (n, A);
``dM`` its exact rate with respect to the condition (q1_d^2 [N m s^2] or the bicycle
acceleration [N m/(m/s^2)]), same shape; ``coef`` the condition offsets from the base,
shape (C,). The average is the thesis's (section 4.1): sum of |M| over the A crank angles
divided by A.

:func:`mean_abs_affine` returns ``np.mean(np.abs(M0[:, None, :] + coef[None, :, None] *
dM[:, None, :]), axis=-1)`` bit for bit: the same products and sums, summed over the angles
in numpy's pairwise order (``pairwise_sum`` of numpy/_core/src/umath/loops_utils.h.src:
eight running sums for up to 128 values), then divided by A. Above 128 angles (numpy then
sums halves recursively, and numba's cache cannot hold a recursive function) the numpy
expression itself is evaluated. The numpy form
makes an (n, C, A) temporary (75 MB per joint for 1024 samples x 126 cadences x 72 angles);
this makes none.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

#: numpy's PW_BLOCKSIZE: pairwise summation switches to halves above this many values.
_PW_BLOCK = 128


@njit(cache=True, nogil=True, error_model="numpy")
def _pairwise_abs_sum(m0, dm, c, n):
    """sum_i |m0[i] + c dm[i]| for i < n <= 128, in numpy's pairwise order."""
    if n < 8:
        res = 0.0
        for i in range(n):
            res += abs(m0[i] + c * dm[i])
        return res
    r0 = abs(m0[0] + c * dm[0])
    r1 = abs(m0[1] + c * dm[1])
    r2 = abs(m0[2] + c * dm[2])
    r3 = abs(m0[3] + c * dm[3])
    r4 = abs(m0[4] + c * dm[4])
    r5 = abs(m0[5] + c * dm[5])
    r6 = abs(m0[6] + c * dm[6])
    r7 = abs(m0[7] + c * dm[7])
    i = 8
    end = n - n % 8
    while i < end:
        r0 += abs(m0[i] + c * dm[i])
        r1 += abs(m0[i + 1] + c * dm[i + 1])
        r2 += abs(m0[i + 2] + c * dm[i + 2])
        r3 += abs(m0[i + 3] + c * dm[i + 3])
        r4 += abs(m0[i + 4] + c * dm[i + 4])
        r5 += abs(m0[i + 5] + c * dm[i + 5])
        r6 += abs(m0[i + 6] + c * dm[i + 6])
        r7 += abs(m0[i + 7] + c * dm[i + 7])
        i += 8
    res = ((r0 + r1) + (r2 + r3)) + ((r4 + r5) + (r6 + r7))
    while i < n:
        res += abs(m0[i] + c * dm[i])
        i += 1
    return res


@njit(cache=True, nogil=True, error_model="numpy")
def _mean_abs_affine(M0, dM, coef, out):
    """Every offset of one sample at once: the innermost loop runs over the offsets, so
    the compiler evaluates several of them per vector instruction; each offset's eight
    running sums take the angles in the order of :func:`_pairwise_abs_sum`."""
    n, A = M0.shape
    C = coef.shape[0]
    if A < 8:
        for i in range(n):
            for j in range(C):
                out[i, j] = _pairwise_abs_sum(M0[i], dM[i], coef[j], A) / A
        return
    end = A - A % 8
    acc = np.empty((8, C))
    res = np.empty(C)
    for i in range(n):
        m0, dm = M0[i], dM[i]
        for t in range(8):
            a, b, r = m0[t], dm[t], acc[t]
            for j in range(C):
                r[j] = abs(a + coef[j] * b)
        for t in range(8, end):
            a, b, r = m0[t], dm[t], acc[t % 8]
            for j in range(C):
                r[j] += abs(a + coef[j] * b)
        for j in range(C):
            res[j] = (((acc[0, j] + acc[1, j]) + (acc[2, j] + acc[3, j]))
                      + ((acc[4, j] + acc[5, j]) + (acc[6, j] + acc[7, j])))
        for t in range(end, A):
            a, b = m0[t], dm[t]
            for j in range(C):
                res[j] += abs(a + coef[j] * b)
        for j in range(C):
            out[i, j] = res[j] / A


#: Relative bound used for the rounding error of a computed average (about 100 times the
#: worst case of summing 128 terms in any order: (128 + 4) * 2^-53 = 1.5e-14).
_ROUND = 1e-12


@njit(cache=True, nogil=True, error_model="numpy")
def _mean_abs(m0, dm, c, A):
    return _pairwise_abs_sum(m0, dm, c, A) / A


@njit(cache=True, nogil=True, error_model="numpy")
def _first_upward_crossings(M0r, dMr, M0s, dMs, coef, first, d0, d1):
    """:func:`first_upward_crossings` for 1 <= A <= 128 (see there)."""
    K, n, A = M0s.shape
    C = coef.shape[0]
    span = abs(coef[C - 1] - coef[0]) if C else 0.0
    cmax = max(abs(coef[0]), abs(coef[C - 1])) if C else 0.0
    for k in range(K):
        for i in range(n):
            first[k, i] = -1
            m0, dm, r0, dr = M0s[k, i], dMs[k, i], M0r[i], dMr[i]
            L = 0.0  # mean |dM| of both: d(c) changes by at most L |dc| (exactly)
            S = 0.0  # mean |M0| of both
            for t in range(A):
                L += abs(dm[t]) + abs(dr[t])
                S += abs(m0[t]) + abs(r0[t])
            if math.isnan(L + S):  # a NaN term: every average is NaN, d never crosses
                continue
            finite = math.isfinite(L + S)  # else an infinite term: evaluate every offset
            L = L / A * (1.0 + _ROUND)
            # bound of |computed d - exact d| at any offset of the grid, four times over
            err = 4.0 * _ROUND * (S / A + cmax * L) + 1e-300
            j = 0
            dj = _mean_abs(m0, dm, coef[0], A) - _mean_abs(r0, dr, coef[0], A)
            while j < C - 1:
                # offsets within reach of dj keep its sign: |d(c) - dj| < |dj| there
                jn = j + 1
                if finite and L * span > 0.0:
                    reach = (abs(dj) - err) / L * (1.0 - _ROUND)
                    while jn < C and abs(coef[jn] - coef[j]) < reach:
                        jn += 1
                    jn = max(j + 1, jn - 1)  # the last offset known to keep the sign
                elif finite and abs(dj) > err:  # d does not vary over the grid
                    break
                if jn > j + 1:
                    # coef[j + 1 .. jn] keep dj's sign: no crossing starts before jn
                    j = jn
                    dj = _mean_abs(m0, dm, coef[j], A) - _mean_abs(r0, dr, coef[j], A)
                    continue
                dn = _mean_abs(m0, dm, coef[j + 1], A) - _mean_abs(r0, dr, coef[j + 1], A)
                if dj < 0 and dn >= 0:
                    first[k, i], d0[k, i], d1[k, i] = j, dj, dn
                    break
                j, dj = j + 1, dn


def first_upward_crossings(M0r, dMr, M0s, dMs, coef):
    """Where each family's average first rises through the reference's, over a grid.

    Parameters
    ----------
    M0r, dMr : array_like, shape (n, A)
        Reference moment and its rate (see the module glossary).
    M0s, dMs : array_like, shape (K, n, A)
        K other families of moments and rates.
    coef : array_like, shape (C,)
        Offsets, in the order searched (monotonic).

    Returns
    -------
    first : ndarray of int, shape (K, n)
        First j with d[j] < 0 and d[j + 1] >= 0, where d = ``mean_abs_affine(M0s[k],
        dMs[k], coef) - mean_abs_affine(M0r, dMr, coef)`` (NaN compares false); -1 if none.
    d0, d1 : ndarray, shape (K, n)
        d[j] and d[j + 1] there, bit for bit (0 where ``first`` is -1).

    Notes
    -----
    d is evaluated exactly (the averages' own operations) only where its sign could change:
    each average changes by at most mean|dM| per unit offset, so from a computed d[j] the
    offsets closer than |d[j]| / (mean|dM_k| + mean|dM_ref|) keep its sign (with a margin of
    about 100 times the worst rounding error of the averages). A NaN input makes every
    average NaN (no crossing); with an infinite one every offset is evaluated. A family far
    from the reference costs two averages instead of a grid of them; the index and the
    values found are those of the full grid.
    """
    M0r, dMr, M0s, dMs, coef = (np.ascontiguousarray(v, dtype=float)
                                for v in (M0r, dMr, M0s, dMs, coef))
    if M0s.ndim != 3 or M0r.shape != M0s.shape[1:] or dMr.shape != M0r.shape or (
            dMs.shape != M0s.shape or coef.ndim != 1):
        raise ValueError(f"M0r, dMr must be (n, A), M0s, dMs (K, n, A) and coef (C,); got "
                         f"{M0r.shape}, {dMr.shape}, {M0s.shape}, {dMs.shape}, {coef.shape}")
    K, n, A = M0s.shape
    first = np.full((K, n), -1, dtype=np.int64)
    d0, d1 = np.zeros((K, n)), np.zeros((K, n))
    if A > _PW_BLOCK:  # numpy's recursive halves: every average, as mean_abs_affine
        ref = mean_abs_affine(M0r, dMr, coef)
        for k in range(K):
            d = mean_abs_affine(M0s[k], dMs[k], coef) - ref
            up = (d[:, :-1] < 0) & (d[:, 1:] >= 0)
            has = up.any(axis=1)
            j = np.argmax(up, axis=1)
            r = np.arange(n)[has]
            first[k, has] = j[has]
            d0[k, has], d1[k, has] = d[r, j[has]], d[r, j[has] + 1]
        return first, d0, d1
    if A and coef.shape[0] > 1:
        _first_upward_crossings(M0r, dMr, M0s, dMs, coef, first, d0, d1)
    return first, d0, d1


@njit(cache=True, nogil=True, error_model="numpy")
def _mean_abs_columns(M, cols, out):
    J, n, _, A = M.shape
    zero = np.zeros(A)
    for a in range(J):
        for i in range(n):
            for s in range(cols.shape[0]):
                out[a, i, s] = _pairwise_abs_sum(M[a, i, cols[s]], zero, 0.0, A) / A


def mean_abs_columns(M, cols) -> np.ndarray:
    """Thesis averages of chosen columns: ``np.mean(np.abs(M[:, :, cols]), axis=-1)`` bit
    for bit, without the (J, n, len(cols), A) temporaries [N m].

    Parameters
    ----------
    M : array_like, shape (J, n, k, A)
        Moments over the A crank angles (joints, samples, conditions).
    cols : sequence of int
        Conditions to average, in the order returned.

    Returns
    -------
    ndarray, shape (J, n, len(cols))
    """
    M = np.ascontiguousarray(M, dtype=float)
    cols = np.asarray(cols, dtype=np.int64)
    if M.ndim != 4 or cols.ndim != 1 or ((cols < 0) | (cols >= M.shape[2])).any():
        raise ValueError(f"M must be (J, n, k, A) and cols indices below k; got {M.shape}, "
                         f"{cols.tolist()}")
    if M.shape[3] > _PW_BLOCK:
        return np.mean(np.abs(M[:, :, cols]), axis=-1)
    out = np.empty(M.shape[:2] + cols.shape)
    _mean_abs_columns(M, cols, out)
    return out


def mean_abs_affine(M0, dM, coef) -> np.ndarray:
    """Mean over the crank angles of |M0 + c dM| for every offset c [N m].

    Parameters
    ----------
    M0, dM : array_like, shape (n, A)
        Moment at the base condition and its rate (see the module glossary).
    coef : array_like, shape (C,)
        Offsets of the condition from the base.

    Returns
    -------
    ndarray, shape (n, C)
        Thesis averages (section 4.1), bit-identical to the numpy expression in the
        module docstring; NaN where M0 or dM is NaN (an unreachable sample).
    """
    M0 = np.ascontiguousarray(M0, dtype=float)
    dM = np.ascontiguousarray(dM, dtype=float)
    coef = np.ascontiguousarray(coef, dtype=float)
    if M0.ndim != 2 or dM.shape != M0.shape or coef.ndim != 1:
        raise ValueError(f"M0 and dM must be (n, A) of one shape and coef (C,); got "
                         f"{M0.shape}, {dM.shape}, {coef.shape}")
    if M0.shape[1] > _PW_BLOCK:  # numpy then sums halves recursively; keep its own form
        return np.mean(np.abs(M0[:, None, :] + coef[None, :, None] * dM[:, None, :]), axis=-1)
    out = np.empty((M0.shape[0], coef.shape[0]))
    _mean_abs_affine(M0, dM, coef, out)
    return out
