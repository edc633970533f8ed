"""Work per revolution and the extensor/flexor split of the consistent model's joint powers.

The powers themselves (pedal velocity, crank power, joint powers, the segments' energy
rate and the frame's power; the extensor and flexor directions) are
:mod:`cyclimb.model.power`'s; this module runs the leg under a pedal load (:func:`leg`),
checks the power balance (:func:`balance_residual`) and integrates the powers over one
revolution per muscle group (:func:`group_work`).

Glossary (SI units; arrays ``(..., n)`` over ``n`` crank angles): joint power [W] and
extensor-positive moment [N m] as in :mod:`cyclimb.model.power`; work per revolution [J].
A group's positive (concentric) work is the joint power integrated where it is positive
while the moment is in that group's direction; its negative (eccentric) work where the
power is negative.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

from cyclimb.model import solve
from cyclimb.model.anthropometry import Segments
from cyclimb.model.kinematics import Linkage
from cyclimb.model.mass_centres import MassCentres
from cyclimb.model.params import Options, thesis_bike, thesis_rider
from cyclimb.model.power import crank_power, frame_power, joint_powers, segment_energy_rate
from cyclimb.model.solver import PedalLoad, Result, geometry

JOINTS = ("ankle", "knee", "hip")
#: Muscle group acting when the extensor-positive moment is positive / negative.
GROUPS = {"ankle": ("ankle_plantarflexor", "ankle_dorsiflexor"),
          "knee": ("knee_extensor", "knee_flexor"),
          "hip": ("hip_extensor", "hip_flexor")}


@dataclass(frozen=True)
class Leg:
    """Joint moments of :func:`cyclimb.model.solve` with the kinematics they belong to.

    Attributes
    ----------
    result : Result
        Moments [N m] from :func:`cyclimb.model.solve` (``pedal=load``), shape S + (n,);
        NaN where the linkage cannot close.
    linkage : Linkage
        Positions, angles and rates, shape S + (n,) (+ (2,) for points).
    centres : MassCentres
        Segment centres of mass and their rates.
    F_on_pedal : ndarray, shape S + (n, 2)
        Force of the foot on the pedal [N].
    segments : Segments
        Segment lengths [m], masses [kg] and inertias [kg m^2].
    options : Options
        Resolved options of the consistent model.
    g : float
        Gravity [m/s^2].
    """

    result: Result
    linkage: Linkage
    centres: MassCentres
    F_on_pedal: np.ndarray
    segments: Segments
    options: Options
    g: float

    @property
    def rpm(self):
        return self.result.rpm

    @property
    def accel(self):
        return self.result.accel

    @property
    def reachable(self):
        return self.result.reachable

    def moments(self):
        """Ankle, knee and hip moments [N m], each S + (n,)."""
        r = self.result
        return r.ankle.total, r.knee.total, r.hip.total


def leg(load: PedalLoad, *, rpm, saddle_pct, accel=0.0, options: Options | None = None,
        rider=None, bike=None, n_angles=72) -> Leg:
    """Moments of the consistent model under ``load`` and the kinematics they come from.

    Moments and the linkage state they are computed from both come from one
    :func:`cyclimb.model.solve` call (``pedal=load``, ``keep_state=True``, unreachable
    conditions masked): the load's foot angle, eq. 3.11 for q1_dd, eq. 3.17 and its rates,
    the centres of mass of eqs 3.79-3.90 and the pedal force. The power balance
    (:func:`balance_residual`) then checks the moments against that state.

    Parameters
    ----------
    load : PedalLoad
        E.g. a :class:`cyclimb.studies.measured.MeasuredLoad`.
    rpm, saddle_pct, accel : array_like
        Crank speed [rpm], saddle height [%], bicycle acceleration [m/s^2]; broadcast.
    options, rider, bike : optional
        Consistent-model options, Table 4.1 rider and bicycle by default.
    n_angles : int
        Crank angles per revolution.
    """
    opts = (options or Options()).resolve("consistent")
    rider = rider or thesis_rider()
    bike = bike or thesis_bike()
    res = solve(rpm, accel, saddle_pct, 0.0, model="consistent", options=opts, rider=rider,
                bike=bike, pedal=load, n_angles=n_angles, on_unreachable="mask",
                keep_state=True)
    st = res.state
    return Leg(result=res, linkage=st.linkage, centres=st.centres, F_on_pedal=-st.loads.F_P,
               segments=geometry(rider, bike, opts), options=opts, g=float(bike.g))


def balance_residual(state: Leg) -> np.ndarray:
    """``sum joint power - (crank power + dE/dt - P_frame)`` [W] of a :class:`Leg`,
    shape ``(..., n)``."""
    lk = state.linkage
    jp = joint_powers(lk, *state.moments())
    rhs = (crank_power(state.F_on_pedal, lk.P_d)
           + segment_energy_rate(lk, state.centres, state.segments, g=state.g)
           - frame_power(state.centres, state.segments, state.accel[..., None],
                         travel_direction=state.options.travel_direction))
    return sum(jp.power.values()) - rhs


def _period(rpm):
    return 60.0 / np.asarray(rpm, dtype=float)


def work_per_revolution(power, rpm, *, where=None):
    """Work over one revolution at constant crank speed [J], shape ``(...,)``.

    ``W = T mean(P)`` over evenly spaced crank angles (the rectangle rule, exact for a
    trigonometric polynomial of degree below n), ``T = 60 / rpm`` [s]; ``where`` (bool,
    like ``power``) restricts the integral to the angles where it is True.
    """
    p = np.asarray(power, dtype=float)
    if where is not None:
        p = np.where(where, p, 0.0)
    return _period(rpm) * np.mean(p, axis=-1)


def group_work(state: Leg) -> pd.DataFrame:
    """Positive and negative work and peak powers per muscle group, one row per condition.

    Steady pedalling only (``accel == 0``). Columns: condition index columns (``rpm``,
    ``saddle_pct``), ``joint``, ``group``, ``positive_work_J`` (concentric), ``negative_work_J``
    (eccentric, <= 0), ``peak_concentric_W``, ``peak_eccentric_W`` (>= 0, the largest power
    absorbed), ``share_of_positive_work_pct`` (of the sum over all six groups), and
    ``crank_work_J`` (the crank's work per revolution).
    """
    if np.any(np.asarray(state.accel) != 0):
        raise ValueError("group_work needs steady pedalling (accel = 0): work per revolution "
                         "at a changing crank speed is not one revolution's work")
    lk = state.linkage
    jp = joint_powers(lk, *state.moments())
    rpm = state.rpm
    crank_W = work_per_revolution(crank_power(state.F_on_pedal, lk.P_d), rpm)
    rows = []
    for idx in np.ndindex(rpm.shape):
        total_pos = 0.0
        block = []
        for j in JOINTS:
            P, M = jp.power[j][idx], jp.moment[j][idx]
            for g, sel in zip(GROUPS[j], (M > 0, M < 0), strict=True):
                pos, neg = sel & (P > 0), sel & (P < 0)
                w_pos = float(work_per_revolution(P, rpm[idx], where=pos))
                total_pos += w_pos
                block.append({
                    "cadence_rpm": float(rpm[idx]),
                    "saddle_pct": float(state.result.saddle_pct[idx]),
                    "reachable": bool(state.reachable[idx]), "joint": j, "group": g,
                    "positive_work_J": w_pos,
                    "negative_work_J": float(work_per_revolution(P, rpm[idx], where=neg)),
                    "peak_concentric_W": float(np.max(np.where(pos, P, 0.0))),
                    "peak_eccentric_W": float(np.max(np.where(neg, -P, 0.0))),
                    "crank_work_J": float(crank_W[idx])})
        for r in block:
            r["share_of_positive_work_pct"] = (100.0 * r["positive_work_J"] / total_pos
                                               if total_pos > 0 else np.nan)
            if not r["reachable"]:
                for k in ("positive_work_J", "negative_work_J", "peak_concentric_W",
                          "peak_eccentric_W", "share_of_positive_work_pct"):
                    r[k] = np.nan
        rows += block
    return pd.DataFrame(rows)


def flexor_onset_deg(q1, moment_ext, *, start_deg=0.0, stop_deg=180.0):
    """First crank angle in [start, stop] where an extensor-positive moment turns flexor [deg].

    The crossing from >= 0 to < 0 is placed by linear interpolation between samples. NaN
    if the moment does not turn from extensor to flexor inside the interval (flexor
    throughout, or never flexor there). ``q1`` [rad], shape (n,); ``moment_ext`` (..., n).
    """
    deg = np.degrees(np.asarray(q1, dtype=float))
    y = np.asarray(moment_ext, dtype=float)
    y0, y1 = y[..., :-1], y[..., 1:]
    inside = (deg[:-1] >= start_deg) & (deg[1:] <= stop_deg)
    turns = (y0 >= 0) & (y1 < 0) & inside
    i = np.argmax(turns, axis=-1)[..., None]
    a, b = np.take_along_axis(y0, i, -1)[..., 0], np.take_along_axis(y1, i, -1)[..., 0]
    d0, d1 = deg[:-1][i[..., 0]], deg[1:][i[..., 0]]
    with np.errstate(invalid="ignore", divide="ignore"):
        onset = d0 + (d1 - d0) * a / (a - b)
    return np.where(turns.any(axis=-1), onset, np.nan)
