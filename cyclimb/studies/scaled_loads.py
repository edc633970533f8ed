"""Pedal loads scaled to a mean crank power: the thesis load and measured load shapes.

A load shape (:class:`cyclimb.studies.measured.MeasuredLoad`: force components over crank
angle, and a pedal angle where measured) is held fixed in shape and scaled by one factor per
condition so that the mean crank power of the modelled leg equals a chosen power:

    k(rpm) = P / P_shape(rpm),  P_shape(rpm) = mean over the crank angles of F . v_P

with ``F`` the shape's force on the pedal at k = 1 and ``v_P = l_c q1_d (cos q1, -sin q1)``.
Both force components are multiplied by ``k`` at the study's cadence; the foot angle
(measured pedal angle, or eq. 3.72) is not changed. P_shape is linear in the cadence (the
foot angle does not depend on it), so for the thesis load F_R tangent to the crank (eq.
3.1) k F_R = P / (l_c q1_d), the consistent-model scaling of
:mod:`cyclimb.studies.constant_power`.

The moments come from :func:`cyclimb.model.solve` (``pedal=``). A factor that differs from
condition to condition is applied by superposition: the Newton-Euler equations are linear
in the pedal load (the static/kinematic partition of eq. A.4), so
``M(k) = M(0) + k (M(1) - M(0))``, from two solves of the whole grid (the load with zero
forces, and as given; one linkage for both, :func:`cyclimb.model.solver.solve_forces`),
exact to round-off.

The mean is taken over the same evenly spaced crank angles as the joint moments, so the
power is held to round-off. Glossary: ``P`` mean crank power of the one modelled leg [W];
``rpm`` crank speed [rpm]; ``saddle_pct`` [%]; averages ``sum |M| / n`` [N m] (section 4.1).
"""

from __future__ import annotations

from dataclasses import dataclass, fields, replace
from functools import cached_property

import numpy as np

from cyclimb.model import JOINTS, Result, geometry
from cyclimb.model.dynamics import JointMoment
from cyclimb.model.params import Options, rpm_to_rad_s, thesis_bike, thesis_rider
from cyclimb.model.power import crank_power_at
from cyclimb.model.solver import solve_forces
from cyclimb.studies import measured

TWO_PI = 2.0 * np.pi


def scaled_load(load: measured.MeasuredLoad, factor: float) -> measured.MeasuredLoad:
    """``load`` with both force components times ``factor`` (the pedal angle unchanged).

    The interpolants are linear in their samples, so this is the load times ``factor`` at
    every crank angle.
    """
    f = float(factor)
    return replace(load, c1=replace(load.c1, values=f * load.c1.values),
                   c2=replace(load.c2, values=f * load.c2.values))


def shape_power(load: measured.MeasuredLoad, rpm, *, options: Options | None = None,
                rider=None, bike=None, n_angles=72):
    """Mean crank power of ``load`` at scale 1 [W], shape of ``rpm``.

    Steady pedalling (q1_dd = 0). Uses the crank length of ``bike`` and the foot length
    and foot reference of ``options`` (the pedal-frame forces of a load without a measured
    pedal angle are resolved with the foot angle of eq. 3.72).
    """
    opts = (options or Options()).resolve("consistent")
    rider = rider or thesis_rider()
    bike = bike or thesis_bike()
    seg = geometry(rider, bike, opts)
    rpm = np.asarray(rpm, dtype=float)
    q1 = np.arange(n_angles) * (TWO_PI / n_angles)
    q1_d = rpm_to_rad_s(rpm)[..., None]
    foot = load.foot(q1, q1_d, 0.0, l_c=bike.l_c, l_f=seg.l_f,
                     foot_reference=opts.foot_reference)
    F = load.on_pedal(q1, foot)
    return np.mean(crank_power_at(q1, q1_d, F, l_c=bike.l_c), axis=-1)


def force_scale(load: measured.MeasuredLoad, *, power, rpm, options: Options | None = None,
                rider=None, bike=None, n_angles=72):
    """Factor k = P / P_shape(rpm) on the load's forces [1] (see the module docstring).

    Raises
    ------
    ValueError
        If the shape delivers no positive mean power (it cannot be scaled to a power).
    """
    p1 = shape_power(load, rpm, options=options, rider=rider, bike=bike, n_angles=n_angles)
    if np.any(p1 <= 0):
        raise ValueError(f"load {load.label!r} delivers no positive mean crank power "
                         f"({np.min(p1):.3g} W at scale 1): it cannot be scaled to a power")
    return np.asarray(power, dtype=float) / p1


def _unit_and_zero(load, rpm, saddle_pct, *, options, rider, bike, n_angles):
    """Moments under ``load`` as given and with zero forces (the two ends of the
    superposition), from one linkage: scaling the forces leaves the foot angle as it is."""
    return solve_forces(rpm, 0.0, saddle_pct, 0.0, pedal=load,
                        forces=(load, scaled_load(load, 0.0)), options=options, rider=rider,
                        bike=bike, n_angles=n_angles, on_unreachable="mask")


def solve_scaled(load: measured.MeasuredLoad, *, force_scale, rpm, saddle_pct,
                 options: Options | None = None, rider=None, bike=None,
                 n_angles=72) -> Result:
    """Moments of the consistent model under ``force_scale`` x ``load`` (steady pedalling).

    ``force_scale`` [1], ``rpm`` [rpm] and ``saddle_pct`` [%] broadcast; a factor per
    condition is applied by superposition (module docstring). Unreachable conditions are
    masked (NaN, ``reachable=False``).
    """
    k, rpm, saddle = np.broadcast_arrays(*(np.asarray(v, float) for v in
                                           (force_scale, rpm, saddle_pct)))
    r1, r0 = _unit_and_zero(load, rpm, saddle, options=options, rider=rider, bike=bike,
                            n_angles=n_angles)
    kk = k[..., None]
    moments = {j: JointMoment(**{f.name: getattr(getattr(r0, j), f.name) + kk * (
        getattr(getattr(r1, j), f.name) - getattr(getattr(r0, j), f.name))
        for f in fields(JointMoment)}) for j in JOINTS}
    return replace(r1, **moments)


def scaled_result(load: measured.MeasuredLoad, *, power, rpm, saddle_pct,
                  options: Options | None = None, rider=None, bike=None,
                  n_angles=72) -> Result:
    """:func:`solve_scaled` with the forces scaled to mean crank power ``power`` [W]."""
    power, rpm, saddle = np.broadcast_arrays(*(np.asarray(v, float) for v in
                                               (power, rpm, saddle_pct)))
    k = force_scale(load, power=power, rpm=rpm, options=options, rider=rider, bike=bike,
                    n_angles=n_angles)
    return solve_scaled(load, force_scale=k, rpm=rpm, saddle_pct=saddle, options=options,
                        rider=rider, bike=bike, n_angles=n_angles)


def averages(result: Result) -> dict:
    """Thesis averages sum|M|/n per joint and their sum ``'sum'`` [N m], NaN if unreachable."""
    out = {j: result.mean_abs(j) for j in JOINTS}
    out["sum"] = out["ankle"] + out["knee"] + out["hip"]
    return out


@dataclass(frozen=True)
class LoadFamily:
    """The moments under ``k`` x a load shape for every ``k`` at once (superposition).

    ``M(k) = m0 + k (m1 - m0)`` per joint, with ``m0`` the moments under zero forces and
    ``m1`` under the shape as given, over a grid of cadences; ``p1`` is the shape's mean
    crank power at scale 1 [W] per cadence. :meth:`averages` gives the thesis averages at
    any mean crank power from the two solves.

    Attributes
    ----------
    rpm : ndarray, shape (n,)
        Cadences [rpm].
    m0, m1 : dict of ndarray, shape (n, n_angles)
        Total joint moments [N m] per joint, at zero forces and at scale 1.
    p1 : ndarray, shape (n,)
        Mean crank power of the shape at scale 1 [W].
    """

    rpm: np.ndarray
    m0: dict
    m1: dict
    p1: np.ndarray

    @cached_property
    def _slope(self) -> dict:
        """``m1 - m0`` per joint [N m], computed once for every power."""
        return {j: self.m1[j] - self.m0[j] for j in JOINTS}

    def averages(self, power) -> dict:
        """Thesis averages sum|M|/n [N m] per joint and ``'sum'`` at mean crank power
        ``power`` [W] (scalar), per cadence; NaN where the linkage does not close."""
        k = (float(power) / self.p1)[:, None]
        slope = self._slope
        out = {j: np.mean(np.abs(self.m0[j] + k * slope[j]), axis=-1) for j in JOINTS}
        out["sum"] = out["ankle"] + out["knee"] + out["hip"]
        return out


def load_family(load: measured.MeasuredLoad, *, rpm, saddle_pct, options: Options | None = None,
                rider=None, bike=None, n_angles=72) -> LoadFamily:
    """:class:`LoadFamily` of ``load`` over the cadences ``rpm`` at one saddle height.

    Raises
    ------
    ValueError
        If the shape delivers no positive mean power at some cadence.
    """
    rpm = np.asarray(rpm, dtype=float)
    p1 = np.asarray(shape_power(load, rpm, options=options, rider=rider, bike=bike,
                                n_angles=n_angles), dtype=float)
    if np.any(p1 <= 0):
        raise ValueError(f"load {load.label!r} delivers no positive mean crank power "
                         f"({np.min(p1):.3g} W at scale 1): it cannot be scaled to a power")
    r1, r0 = _unit_and_zero(load, rpm, float(saddle_pct), options=options, rider=rider,
                            bike=bike, n_angles=n_angles)
    return LoadFamily(rpm=rpm, m0={j: getattr(r0, j).total for j in JOINTS},
                      m1={j: getattr(r1, j).total for j in JOINTS}, p1=p1)
