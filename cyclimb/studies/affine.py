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
