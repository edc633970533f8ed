"""Saddle height and whether the linkage can close there (section 3.1.7, eqs 3.117-3.118).

Glossary: ``saddle_pct`` saddle height [% of L], ``L = l_f + l_s + l_t`` [m] (eq. 3.117),
``l_x, l_y`` hip position relative to the crank axis [m], ``l_c`` crank length [m].

Three readings of saddle height are in the thesis (option ``saddle_definition``,
:data:`SADDLE_DEFINITIONS`), with s = saddle_pct/100:

- ``'vertical'``: l_y = s L, the vertical hip to crank-axis distance (Table 4.1 row 5;
  section 1.6 "vertical distance between saddle surface and centreline of crank spindle");
- ``'hypotenuse'``: sqrt(l_x^2 + l_y^2) = s L, the straight hip to crank-axis line whose
  legs are l_x and l_y (section 3.1.7, the sentence's second half);
- ``'hip_to_pedal'``: sqrt(l_x^2 + (l_y + l_c)^2) = s L, the straight line from the hip
  joint to the pedal surface (section 3.1.7, the sentence's first half), taken with the
  pedal at bottom dead centre (0, -l_c): the lowest pedal position, where the knee-flexion
  rules of ``data/bikefit_rules.csv`` are measured (the sentence names no crank angle).

Every reading asks for a hip at or above the crank axis (l_y >= 0: a saddle below the
bottom bracket is not a bicycle), so each has a lowest saddle height
(:func:`lowest_saddle_pct`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from cyclimb.model import kinematics, printed

#: Each reading of saddle height: (the relation it states, where the thesis states it).
#: thesis.md line numbers refer to /work/shared/thesis/thesis.md.
SADDLE_DEFINITIONS: dict[str, tuple[str, str]] = {
    "vertical": (
        "l_y = saddle/100 (l_f+l_s+l_t)",
        "Table 4.1 row 5 'Rider's hip to the crank axis (vertical) - Saddle Height l_y "
        "72-100%' (thesis.md line 885); section 1.6 item 18 'the vertical distance between "
        "saddle surface and centerline of crank' (line 73)",
    ),
    "hypotenuse": (
        "sqrt(l_x^2+l_y^2) = saddle/100 (l_f+l_s+l_t)",
        "section 3.1.7 (thesis.md line 742): 'the limb forms the hypotenuse of a right angle "
        "triangle and the vertical and the horizontal distances of the hip joint to crank "
        "axis forming the two remaining sides'",
    ),
    "hip_to_pedal": (
        "sqrt(l_x^2+(l_y+l_c)^2) = saddle/100 (l_f+l_s+l_t), pedal at bottom dead centre",
        "section 3.1.7 (thesis.md line 742): 'a proportion of the total length of the lower "
        "limb segments measured from the hip joint to the surface of the pedal in a straight "
        "line'",
    ),
}


class SaddleHeightUnreachable(ValueError):  # noqa: N818 (reads as the condition it names)
    """The linkage cannot close at the requested saddle height."""


def _check_definition(saddle_definition):
    if saddle_definition not in SADDLE_DEFINITIONS:
        raise ValueError(f"saddle_definition={saddle_definition!r} is not allowed; choose one "
                         f"of {', '.join(SADDLE_DEFINITIONS)}")


def hip_height_or_nan(saddle_pct, *, L, l_x, l_c, saddle_definition="vertical"):
    """Vertical hip to crank-axis distance l_y [m] for a saddle height [% of L].

    Parameters
    ----------
    saddle_pct : array_like
        Saddle height [% of L] under ``saddle_definition``.
    L, l_x, l_c : array_like
        Lower-limb length (eq. 3.117), horizontal hip offset, crank length [m].
    saddle_definition : {'vertical', 'hypotenuse', 'hip_to_pedal'}
        Reading of saddle height, see :data:`SADDLE_DEFINITIONS`.

    Returns
    -------
    ndarray
        l_y [m], broadcast over the inputs; NaN where no hip at or above the crank axis
        has this saddle height (``saddle_pct < lowest_saddle_pct``).
    """
    _check_definition(saddle_definition)
    s = np.asarray(saddle_pct, dtype=float) / 100.0 * np.asarray(L, dtype=float)
    if saddle_definition == "vertical":
        return s
    sq = s**2 - np.asarray(l_x, dtype=float) ** 2
    with np.errstate(invalid="ignore"):
        root = np.sqrt(np.where(sq >= 0, sq, np.nan))
    l_y = root if saddle_definition == "hypotenuse" else root - l_c
    return np.where(l_y >= 0, l_y, np.nan)


def hip_height(saddle_pct, *, L, l_x, l_c, saddle_definition="vertical"):
    """:func:`hip_height_or_nan`, raising where the reading has no hip height.

    Raises
    ------
    SaddleHeightUnreachable
        Where saddle_pct is below :func:`lowest_saddle_pct` (the hip would sit below the
        crank axis, or the straight line would be shorter than the hip offset l_x).
    """
    l_y = hip_height_or_nan(saddle_pct, L=L, l_x=l_x, l_c=l_c,
                            saddle_definition=saddle_definition)
    if np.any(np.isnan(l_y)):
        low = np.max(lowest_saddle_pct(L=L, l_x=l_x, l_c=l_c,
                                       saddle_definition=saddle_definition))
        bad = np.asarray(saddle_pct, dtype=float)
        raise SaddleHeightUnreachable(
            f"saddle height {float(np.min(bad)):g} % is below {low:.2f} % under "
            f"saddle_definition='{saddle_definition}' "
            f"({SADDLE_DEFINITIONS[saddle_definition][0]}): the hip would sit below the crank "
            f"axis (l_x = {float(np.max(np.abs(l_x))):.3f} m, "
            f"l_c = {float(np.max(l_c)):.3f} m)")
    return l_y


def lowest_saddle_pct(*, L, l_x, l_c, saddle_definition="vertical"):
    """Lowest saddle height [% of L] with the hip at or above the crank axis (l_y = 0).

    vertical: 0; hypotenuse: 100 |l_x| / L; hip_to_pedal: 100 sqrt(l_x^2 + l_c^2) / L.
    """
    return saddle_pct_of_hip(0.0, L=L, l_x=l_x, l_c=l_c, saddle_definition=saddle_definition)


def saddle_pct_of_hip(l_y, *, L, l_x, l_c, saddle_definition="vertical"):
    """Inverse of :func:`hip_height_or_nan`: saddle height [% of L] of a hip at (l_x, l_y)."""
    _check_definition(saddle_definition)
    l_y = np.asarray(l_y, dtype=float)
    if saddle_definition == "vertical":
        s = l_y
    elif saddle_definition == "hypotenuse":
        s = np.hypot(l_x, l_y)
    else:
        s = np.hypot(l_x, l_y + l_c)
    return 100.0 * s / L


def crank_circle_saddle_pct(*, L, l_x, l_c, saddle_definition="vertical"):
    """Lowest physical saddle height [% of L]: the hip above the top of the crank circle.

    The saddle (hip) must be higher above the crank axis than the crank is long,
    ``l_y > l_c``; lower, the pedal at top dead centre would rise above the saddle surface
    (section 1.6 measures saddle height from the crank spindle). The linkage equations
    close below it (:func:`lowest_saddle_pct` is the geometric floor l_y = 0, and the scan
    of :func:`reachable_range` starts at 1 %), so this bound is physical, not geometric.

    Returns
    -------
    float or ndarray
        :func:`saddle_pct_of_hip` at l_y = l_c: ``100 l_c / L`` (vertical),
        ``100 sqrt(l_x^2 + l_c^2) / L`` (hypotenuse), ``100 sqrt(l_x^2 + 4 l_c^2) / L``
        (hip_to_pedal).
    """
    return saddle_pct_of_hip(l_c, L=L, l_x=l_x, l_c=l_c, saddle_definition=saddle_definition)


def closes(model, q1, *, l_c, l_f, l_s, l_t, l_x, l_y, opts, margin=1e-9, foot=None):
    """Boolean mask: True where the linkage closes at crank angle ``q1`` (broadcast).

    consistent: |l_s - l_t| < |hip - ankle| < l_s + l_t, strictly (at equality the
    Jacobian of eq. 3.53 is singular, assumption (vi)); ``foot`` (a
    :class:`~cyclimb.model.kinematics.FootAngle`) replaces the foot angle of eq. 3.72.
    printed: the discriminant of eq. 3.44 is non-negative and A + B is non-zero.
    NaN l_y (a saddle height with no hip above the crank axis) never closes.
    """
    if model == "consistent":
        d = kinematics.hip_ankle_distance(q1, l_c=l_c, l_f=l_f, l_x=l_x, l_y=l_y,
                                          foot_reference=opts.foot_reference, foot=foot)
        return (d < (l_s + l_t) * (1 - margin)) & (d > np.abs(l_s - l_t) * (1 + margin))
    disc, apb = printed.discriminant(q1, l_c=l_c, l_f=l_f, l_s=l_s, l_t=l_t, l_x=l_x, l_y=l_y,
                                     quadratic_constant=opts.quadratic_constant)
    return (disc >= 0) & (np.abs(apb) > margin)


@dataclass(frozen=True)
class ReachRange:
    """Reachable saddle heights [% of L] as closed intervals (low, high)."""

    intervals: tuple[tuple[float, float], ...]

    def __str__(self):
        if not self.intervals:
            return "none"
        return ", ".join(f"{lo:.2f}-{hi:.2f} %" for lo, hi in self.intervals)

    def contains(self, pct):
        return any(lo <= pct <= hi for lo, hi in self.intervals)

    def nearest(self, pct, *, step=0.1):
        """``pct`` itself if reachable, else the nearest reachable height on the ``step`` %
        grid inside the range (an upper edge rounded down, a lower edge up); NaN if none."""
        if self.contains(pct):
            return float(pct)
        best = np.nan
        for lo, hi in self.intervals:
            grid_lo, grid_hi = np.ceil(lo / step - 1e-9) * step, np.floor(hi / step + 1e-9) * step
            if grid_lo > grid_hi:
                continue
            cand = grid_hi if pct > hi else grid_lo
            if np.isnan(best) or abs(cand - pct) < abs(best - pct):
                best = cand
        return float(np.round(best, 6))


def above(rng: ReachRange, low: float) -> ReachRange:
    """The heights of ``rng`` at or above ``low`` [%]: ``rng`` clipped from below.

    With ``low`` the crank-circle bound (:func:`crank_circle_saddle_pct`) of the same
    rider and reading, this is the usable range (:func:`cyclimb.model.usable_saddle`).
    """
    low = float(low)
    return ReachRange(tuple((max(lo, round(low, 4)), hi) for lo, hi in rng.intervals
                            if hi >= low))


def reachable_range(model, *, l_c, l_f, l_s, l_t, l_x, L, opts, n_angles=72,
                    search=(1.0, 200.0), step=0.05, tol=1e-4) -> ReachRange:
    """Saddle heights at which the linkage closes at all ``n_angles`` crank angles.

    Scans ``search`` at ``step`` % and refines every edge by bisection to ``tol`` %.
    """
    q1 = np.arange(n_angles) * 2 * np.pi / n_angles

    def ok(pct):
        pct = np.atleast_1d(np.asarray(pct, dtype=float))
        l_y = hip_height_or_nan(pct, L=L, l_x=l_x, l_c=l_c,
                                saddle_definition=opts.saddle_definition)
        good = ~np.isnan(l_y)
        c = closes(model, q1[None, :], l_c=l_c, l_f=l_f, l_s=l_s, l_t=l_t, l_x=l_x,
                   l_y=np.where(good, l_y, 0.0)[:, None], opts=opts)
        return good & c.all(axis=-1)

    grid = np.arange(search[0], search[1] + step / 2, step)
    flags = ok(grid)
    intervals = []
    i = 0
    while i < len(grid):
        if not flags[i]:
            i += 1
            continue
        j = i
        while j + 1 < len(grid) and flags[j + 1]:
            j += 1
        lo = grid[i] if i == 0 else _edge(ok, grid[i - 1], grid[i], tol)
        hi = grid[j] if j == len(grid) - 1 else _edge(ok, grid[j + 1], grid[j], tol)
        intervals.append((round(float(lo), 4), round(float(hi), 4)))
        i = j + 1
    return ReachRange(tuple(intervals))


def _edge(ok, bad, good, tol):
    """Bisect between a failing and a closing saddle height; return the closing side."""
    while abs(good - bad) > tol:
        mid = 0.5 * (good + bad)
        if ok(mid)[0]:
            good = mid
        else:
            bad = mid
    return good


def angle_ranges(q1_deg_failing) -> str:
    """Compress failing crank angles [deg] (sorted, on a uniform grid) into 'a-b' runs."""
    a = np.asarray(q1_deg_failing, dtype=float)
    if a.size == 0:
        return ""
    step = np.min(np.diff(a)) if a.size > 1 else 0.0
    runs, start, prev = [], a[0], a[0]
    for x in a[1:]:
        if x - prev > step * 1.5:
            runs.append((start, prev))
            start = x
        prev = x
    runs.append((start, prev))
    return ", ".join(f"{lo:g}" if lo == hi else f"{lo:g}-{hi:g}" for lo, hi in runs) + " deg"
