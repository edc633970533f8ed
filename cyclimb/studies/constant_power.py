"""Joint moments at constant mean crank power: the cadence check of Redfield & Hull (1986).

Redfield & Hull (ISBS abstract "Joint moments and pedalling rates in bicycling"; J Biomech
1986, 19:317-329) held the mean crank power constant while cadence and pedal force varied
inversely, and report that both the hip and the knee average joint moments are minimum
near 105 rpm for cruising cycling. This module runs the thesis's models the same way: at
each cadence the pedal force F_R is scaled so that the mean crank power of the load the
model applies equals the chosen power, and the cadence minimising the thesis average
(sum |M| / n over the crank angles, section 4.1) is located.

Glossary (SI units):

- ``P``: mean crank power over one revolution [W]; ``P_ref = F_R l_c q1_d`` at the thesis
  condition F_R = 500 N (Table 4.1 row 11), 64 rpm (section 4.5), l_c = 0.17 m (row 3).
- ``F_on_pedal``: force the foot applies to the pedal, ``(..., 2)`` [N] = minus the pedal
  load on the foot of :func:`cyclimb.model.dynamics.pedal_load`.
- ``v_P = l_c q1_d (cos q1, -sin q1)``: pedal velocity [m/s] (eq. 3.17 differentiated).
- crank power = F_on_pedal . v_P [W] (both from :mod:`cyclimb.model.power`).

How F_R is scaled (``power_load``):

- consistent, ``pedal_load='tangential'``: the foot pushes F_R along v_P, so the power is
  F_R l_c q1_d at every angle and F_R = P / (l_c q1_d) exactly.
- consistent, ``pedal_load='propulsive'``: horizontal M_BR (xdd + mu g), vertical
  F_R sin q1; the mean power is F_R l_c q1_d / 2 (the horizontal part averages to zero
  over evenly spaced angles), so F_R = 2 P / (l_c q1_d).
- printed: the printed model mixes two loads. ``power_load='force_balance'`` (default)
  uses the load of its force equations 3.94 and 3.96 (vertical F_R sin q1, horizontal
  M_BR (xdd + mu g)), which reaches the knee and hip; ``'ankle_moment'`` uses the load of
  its ankle equation 3.104 (F_R cos q1, F_R sin q1, tangential). The first gives twice
  the F_R of the second at the same power.

In every case the mean power is linear in F_R, P(F_R) = p0 + p1 F_R, and F_R is solved
from the two evaluations P(0) and P(1), so the power is held to round-off.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

from cyclimb.model import bicycle, dynamics
from cyclimb.model.params import (
    OPTION_CHOICES,
    Options,
    rpm_to_rad_s,
    thesis_bike,
    thesis_rider,
    with_values,
)
from cyclimb.model.power import crank_power_at
from cyclimb.model.solver import JOINTS, solve
from cyclimb.studies.sweeps import options_string

#: Reference condition: F_R [N] (Table 4.1 row 11) at q1_d [rpm] (section 4.5, Figs 4.37-4.64).
REFERENCE_RPM = 64.0
#: Cadence at which Redfield & Hull report minimum hip and knee average moments [rpm].
PUBLISHED_OPTIMUM_RPM = 105.0
PUBLISHED_SOURCE = ("Redfield R, Hull ML, ISBS abstract 'Joint moments and pedalling rates "
                    "in bicycling' (J Biomech 1986, 19:317-329): hip and knee average moments "
                    "minimum near 105 rpm at constant power")
POWER_LOADS = ("force_balance", "ankle_moment")


def reference_power(bike=None) -> float:
    """P_ref = F_R l_c q1_d at F_R = 500 N, l_c = 0.17 m, 64 rpm (Table 4.1; section 4.5) [W].

    With the tangential load of eq. 3.1 the crank power is F_R l_c q1_d at every crank
    angle; at the thesis condition this is 500 * 0.17 * 2 pi 64 / 60 = 569.7 W.
    """
    bike = bike or thesis_bike()
    return float(bike.F_R * bike.l_c * rpm_to_rad_s(REFERENCE_RPM))


def applied_load(model, q1, *, F_R, xdd=0.0, mu=0.0, M_BR, g, options: Options | None = None,
                 power_load="force_balance"):
    """Force of the foot on the pedal for the load a model applies [N], shape (..., 2).

    consistent: minus :func:`cyclimb.model.dynamics.pedal_load` under ``options.pedal_load``.
    printed: ``power_load='force_balance'`` is the load of eqs 3.94 and 3.96 (the
    ``propulsive`` pedal load); ``'ankle_moment'`` that of eq. 3.104 (``tangential``).
    """
    opts = (options or Options()).resolve(model)
    if model == "consistent":
        kind = opts.pedal_load
    elif power_load in POWER_LOADS:
        kind = "propulsive" if power_load == "force_balance" else "tangential"
    else:
        raise ValueError(f"power_load={power_load!r} is not allowed; choose one of "
                         f"{', '.join(POWER_LOADS)}")
    return -dynamics.pedal_load(q1, xdd, mu, F_R=F_R, M_BR=M_BR, g=g, pedal_load=kind)


def force_for_power(power, rpm, *, model="consistent", options: Options | None = None,
                    rider=None, bike=None, accel=0.0, mu=0.0, n_angles=72,
                    power_load="force_balance"):
    """Pedal force F_R [N] that gives mean crank power ``power`` at crank speed ``rpm``.

    Parameters
    ----------
    power : array_like
        Mean crank power over one revolution [W].
    rpm : array_like
        Crank speed [rpm]; broadcasts with ``power``, ``accel``, ``mu``.
    n_angles : int
        Crank angles of the mean (the thesis's 72, section 4.1).

    Returns
    -------
    ndarray
        F_R = (P - p0) / p1, where p0 and p1 are the mean power at F_R = 0 and its
        increment per newton (the mean power is linear in F_R).
    """
    rider = rider or thesis_rider()
    bike = bike or thesis_bike()
    M_BR = bicycle.bicycle_rider_mass(bike.M_B, rider.M_R)
    q1 = np.arange(n_angles) * (2.0 * np.pi / n_angles)
    power, rpm, accel, mu = np.broadcast_arrays(*(np.asarray(v, float)
                                                  for v in (power, rpm, accel, mu)))
    q1_d = rpm_to_rad_s(rpm)[..., None]

    def mean_power(F_R):
        F = applied_load(model, q1, F_R=F_R, xdd=accel[..., None], mu=mu[..., None], M_BR=M_BR,
                         g=bike.g, options=options, power_load=power_load)
        return np.mean(crank_power_at(q1, q1_d, F, l_c=bike.l_c), axis=-1)

    p0 = mean_power(0.0)
    p1 = mean_power(1.0) - p0
    return (power - p0) / p1


@dataclass(frozen=True)
class ConstantPowerCurves:
    """Thesis averages against cadence at one mean crank power.

    Attributes
    ----------
    model : str
    variant : str
        Label of the option set (``'default'`` or ``'<option>=<value>'``).
    options : Options
        Resolved options.
    power_load : str
        How F_R was scaled for the printed model (ignored by the consistent model).
    power_W : float
        Mean crank power held [W].
    rpm : ndarray, shape (n,)
        Crank speeds [rpm].
    saddle_pct : ndarray, shape (m,)
        Saddle heights [%].
    F_R : ndarray, shape (n,)
        Pedal force at each cadence [N].
    reachable : ndarray of bool, shape (m, n)
    ankle, knee, hip : ndarray, shape (m, n)
        Thesis averages sum |M| / n_angles [N m]; NaN where unreachable.
    """

    model: str
    variant: str
    options: Options
    power_load: str
    power_W: float
    rpm: np.ndarray
    saddle_pct: np.ndarray
    F_R: np.ndarray
    reachable: np.ndarray
    ankle: np.ndarray
    knee: np.ndarray
    hip: np.ndarray

    def to_frame(self) -> pd.DataFrame:
        """One row per saddle height and cadence, unit-suffixed columns."""
        m, n = self.reachable.shape
        cols = {"model": self.model, "variant": self.variant,
                "options": options_string(self.options),
                "power_load": self.power_load if self.model == "printed" else "",
                "power_W": self.power_W,
                "saddle_pct": np.repeat(self.saddle_pct, n),
                "cadence_rpm": np.tile(self.rpm, m),
                "pedal_force_N": np.tile(self.F_R, m),
                "reachable": self.reachable.ravel()}
        for j in JOINTS:
            cols[f"{j}_mean_abs_Nm"] = getattr(self, j).ravel()
        return pd.DataFrame(cols)


def constant_power_curves(model, *, power, rpm, saddle_pct, options: Options | None = None,
                          variant="default", rider=None, bike=None, n_angles=72,
                          power_load="force_balance") -> ConstantPowerCurves:
    """Run ``model`` at constant mean crank power over ``rpm`` and ``saddle_pct``.

    Steady pedalling (accel = 0, mu = 0), as in Redfield & Hull. Unreachable saddle
    heights are kept with NaN averages and ``reachable=False``.
    """
    bike = bike or thesis_bike()
    rpm = np.atleast_1d(np.asarray(rpm, dtype=float))
    saddle = np.atleast_1d(np.asarray(saddle_pct, dtype=float))
    F_R = force_for_power(power, rpm, model=model, options=options, rider=rider, bike=bike,
                          n_angles=n_angles, power_load=power_load)
    res = solve(rpm[None, :], 0.0, saddle[:, None], 0.0, model=model, options=options,
                rider=rider, bike=with_values(bike, F_R=F_R[None, :]), n_angles=n_angles,
                on_unreachable="mask")
    return ConstantPowerCurves(
        model=model, variant=variant, options=res.options, power_load=power_load,
        power_W=float(power), rpm=rpm, saddle_pct=saddle, F_R=F_R,
        reachable=np.broadcast_to(res.reachable, (saddle.size, rpm.size)),
        **{j: res.mean_abs(j) for j in JOINTS})


@dataclass(frozen=True)
class CadenceMinimum:
    """Where a sampled curve is least.

    Attributes
    ----------
    grid_rpm : float
        Grid cadence of the smallest value [rpm] (NaN if no finite value).
    refined_rpm : float
        Vertex of the parabola through the minimum and its two neighbours [rpm]; equal to
        ``grid_rpm`` at a bound.
    value : float
        Smallest grid value.
    location : {'interior', 'lower_bound', 'upper_bound', 'undefined'}
    """

    grid_rpm: float
    refined_rpm: float
    value: float
    location: str


def locate_minimum(rpm, values) -> CadenceMinimum:
    """Minimum of ``values`` over an evenly spaced, increasing ``rpm`` grid.

    An interior minimum is refined by the vertex of the parabola through the three grid
    points around it, x* = x1 + h (y0 - y2) / (2 (y0 - 2 y1 + y2)). A minimum at the first
    or last grid point is reported as a bound: the true minimum may lie outside.
    """
    rpm = np.asarray(rpm, dtype=float)
    y = np.asarray(values, dtype=float)
    if not np.isfinite(y).all():
        return CadenceMinimum(np.nan, np.nan, np.nan, "undefined")
    i = int(np.argmin(y))
    if i == 0 or i == y.size - 1:
        where = "lower_bound" if i == 0 else "upper_bound"
        return CadenceMinimum(float(rpm[i]), float(rpm[i]), float(y[i]), where)
    h = rpm[i + 1] - rpm[i]
    y0, y1, y2 = y[i - 1], y[i], y[i + 1]
    curv = y0 - 2.0 * y1 + y2
    shift = 0.5 * h * (y0 - y2) / curv if curv > 0 else 0.0
    return CadenceMinimum(float(rpm[i]), float(rpm[i] + shift), float(y1), "interior")


def minima_table(curves: ConstantPowerCurves, *, power_factor=1.0) -> pd.DataFrame:
    """Cadence minimising each joint's average, per saddle height, as a tidy table."""
    rows = []
    for k, pct in enumerate(curves.saddle_pct):
        for j in JOINTS:
            mn = locate_minimum(curves.rpm, getattr(curves, j)[k])
            rows.append({
                "model": curves.model, "variant": curves.variant,
                "power_load": curves.power_load if curves.model == "printed" else "",
                "power_factor": power_factor, "power_W": curves.power_W, "saddle_pct": pct,
                "reachable": bool(curves.reachable[k].all()), "joint": j,
                "rpm_low": curves.rpm[0], "rpm_high": curves.rpm[-1],
                "min_cadence_grid_rpm": mn.grid_rpm, "min_cadence_rpm": mn.refined_rpm,
                "min_location": mn.location, "min_mean_abs_Nm": mn.value,
                "published_rpm": PUBLISHED_OPTIMUM_RPM,
                "difference_rpm": mn.refined_rpm - PUBLISHED_OPTIMUM_RPM,
            })
    return pd.DataFrame(rows)


def option_variants(model) -> list[tuple[str, Options, str]]:
    """One-at-a-time departures from the model defaults: (label, options, power_load).

    Options varied: saddle_definition, pedal_load and foot_reference (consistent only;
    the printed equations fix them), knee_branch, anthropometry; for the printed model
    also the reading of its mixed load used to scale F_R (``power_load``).
    """
    base = Options().resolve(model)
    out = [("default", Options(), "force_balance")]
    names = ["saddle_definition", "knee_branch", "anthropometry"]
    if model == "consistent":
        names = ["saddle_definition", "pedal_load", "foot_reference", "knee_branch",
                 "anthropometry"]
    for name in names:
        for value in OPTION_CHOICES[name]:
            if value != getattr(base, name):
                out.append((f"{name}={value}", Options(**{name: value}), "force_balance"))
    if model == "printed":
        out.append(("power_load=ankle_moment", Options(), "ankle_moment"))
    return out


def constant_power_study(model, *, rpm, saddle_pct, power_factors=(0.5, 1.0, 2.0),
                         variants=None, rider=None, bike=None, n_angles=72):
    """All variants at every power factor x :func:`reference_power`.

    Returns
    -------
    curves, minima : DataFrame
        :meth:`ConstantPowerCurves.to_frame` rows and :func:`minima_table` rows of every run.
    """
    p_ref = reference_power(bike)
    curves, minima = [], []
    for label, opts, power_load in (variants or option_variants(model)):
        for factor in power_factors:
            c = constant_power_curves(model, power=factor * p_ref, rpm=rpm, saddle_pct=saddle_pct,
                                      options=opts, variant=label, rider=rider, bike=bike,
                                      n_angles=n_angles, power_load=power_load)
            curves.append(c.to_frame().assign(power_factor=factor))
            minima.append(minima_table(c, power_factor=factor))
    return pd.concat(curves, ignore_index=True), pd.concat(minima, ignore_index=True)
