"""Joint powers, work per revolution and the extensor/flexor split of the consistent model.

Glossary (SI units; arrays ``(..., n)`` over ``n`` crank angles, planar vectors ``(..., 2)``):

- ``M_a, M_k, M_h``: ankle, knee and hip joint moments [N m] in the thesis's sense
  (:mod:`cyclimb.model.dynamics`): counter-clockwise positive, acting as ``-M`` on the distal
  segment and ``+M`` on the proximal one (eqs 3.91c, 3.92c, 3.93c).
- ``w_f, w_s, w_t``: angular velocities of foot (``q2_d``), shank (``theta1_d``) and thigh
  (``theta2_d``) [rad/s], counter-clockwise positive; the pelvis is fixed in the bicycle
  frame (the hip at ``(l_x, l_y)``, eq. 3.17).
- joint power [W]: the power the joint moment delivers to the two segments it joins,
  ``P_a = M_a (w_s - w_f)``, ``P_k = M_k (w_t - w_s)``, ``P_h = M_h (0 - w_t)``.
- crank power [W]: ``F_on_pedal . v_P``, the power the foot delivers to the pedal.
- ``E``: kinetic plus potential energy of foot, shank and thigh in the bicycle frame [J].

Power balance (the joint reaction forces do no net work, the hip does not move):
``P_a + P_k + P_h = crank power + dE/dt - P_frame``, where ``P_frame = -sum m s xdd v_Gx``
is the power of the accelerating frame's inertial force (zero in steady pedalling).

Extensor and flexor (thesis section 1.6, terms 7-8: flexion reduces, extension increases
the joint angle). The rider faces the side of the hip-ankle line on which the knee lies
(``facing = +1`` towards +x, ``-1`` towards -x): the knee flexes backwards. Then, with
``f = facing``:

- hip extension rate ``-f w_t`` (the thigh turns the knee down and back); hip extensor
  moment ``f M_h``;
- knee extension rate ``f (w_s - w_t)`` (the shank swings the foot forward relative to the
  thigh); knee extensor moment ``-f M_k``;
- ankle plantar flexion rate ``f (w_s - w_f)`` (the foot turns toe down relative to the
  shank); ankle plantar flexor moment ``f M_a``.

Each joint power is the extensor moment times the extension rate. For the consistent
model's defaults (``foot_reference='vertical'``, knee branch ``'plus'``) the rider faces
+x, so a positive thesis ankle moment is plantar flexor, a positive knee moment flexor and
a positive hip moment extensor. A group's positive (concentric) work is the joint power
integrated where it is positive while the moment is in that group's direction; its
negative (eccentric) work where the power is negative.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

from cyclimb.model import mass_centres, solve
from cyclimb.model.anthropometry import Segments
from cyclimb.model.kinematics import Linkage, cross
from cyclimb.model.params import Options, thesis_bike, thesis_rider
from cyclimb.model.solver import PedalLoad, Result, geometry

JOINTS = ("ankle", "knee", "hip")
#: Muscle group acting when the extensor-positive moment is positive / negative.
GROUPS = {"ankle": ("ankle_plantarflexor", "ankle_dorsiflexor"),
          "knee": ("knee_extensor", "knee_flexor"),
          "hip": ("hip_extensor", "hip_flexor")}


def facing(lk: Linkage):
    """Direction the rider faces, +1 (+x) or -1 (-x), shape ``(...,)``.

    The side of the ankle -> hip line on which the knee lies, at the first crank angle:
    ``-sign((Hp - A) x (K - A))``. It cannot change over a revolution: crossing the line
    needs the knee on it, i.e. a hip-ankle distance of ``l_s + l_t`` or ``|l_s - l_t|``,
    which the reach check excludes.
    """
    c = cross(lk.Hp - lk.A, lk.K - lk.A)[..., 0]
    return -np.sign(c)


@dataclass(frozen=True)
class JointPowers:
    """Joint powers and their parts, arrays of shape ``(..., n)``.

    Attributes
    ----------
    power : dict of str to ndarray
        Joint power [W] per joint (``'ankle', 'knee', 'hip'``).
    moment : dict of str to ndarray
        Extensor-positive moment [N m] (ankle: plantar flexor positive).
    rate : dict of str to ndarray
        Extension (ankle: plantar flexion) angular velocity [rad/s]; ``power = moment * rate``.
    facing : ndarray, shape (...,)
        +1 if the rider faces +x, -1 if -x.
    """

    power: dict
    moment: dict
    rate: dict
    facing: np.ndarray


def joint_powers(lk: Linkage, M_a, M_k, M_h) -> JointPowers:
    """Joint powers from the thesis moments and the consistent kinematics.

    Parameters
    ----------
    lk : Linkage
        :func:`cyclimb.model.kinematics.linkage` output.
    M_a, M_k, M_h : array_like, shape (..., n)
        Ankle, knee and hip moments [N m] (:attr:`JointLoads.ankle.total` etc.).
    """
    w_f, w_s, w_t = lk.q2_d, lk.theta1_d, lk.theta2_d
    f = facing(lk)[..., None]
    power = {"ankle": M_a * (w_s - w_f), "knee": M_k * (w_t - w_s), "hip": -M_h * w_t}
    moment = {"ankle": f * M_a, "knee": -f * M_k, "hip": f * M_h}
    rate = {"ankle": f * (w_s - w_f), "knee": f * (w_s - w_t), "hip": -f * w_t}
    return JointPowers(power=power, moment=moment, rate=rate, facing=f[..., 0])


def crank_power(lk: Linkage, F_on_pedal):
    """Power the foot delivers to the pedal, ``F_on_pedal . P_d`` [W], shape ``(..., n)``."""
    F = np.asarray(F_on_pedal, dtype=float)
    return F[..., 0] * lk.P_d[..., 0] + F[..., 1] * lk.P_d[..., 1]


def segment_energy_rate(lk: Linkage, mc, seg, *, g):
    """Rate of change of the segments' kinetic and potential energy, dE/dt [W].

    ``sum m v_G . a_G + I_cg w alpha + m g v_Gy`` over foot, shank and thigh, with the
    velocities and accelerations of the bicycle frame (:mod:`cyclimb.model.mass_centres`).
    """
    parts = ((seg.m_f, seg.I_fcg, mc.G_f_d, mc.G_f_dd, lk.q2_d, lk.q2_dd),
             (seg.m_s, seg.I_scg, mc.G_s_d, mc.G_s_dd, lk.theta1_d, lk.theta1_dd),
             (seg.m_t, seg.I_tcg, mc.G_t_d, mc.G_t_dd, lk.theta2_d, lk.theta2_dd))
    return sum(m * np.sum(v * a, axis=-1) + I_cg * w * w_d + m * g * v[..., 1]
               for m, I_cg, v, a, w, w_d in parts)


def frame_power(mc, seg, xdd, *, travel_direction="+x"):
    """Power of the inertial force ``-m s xdd e_x`` of the accelerating frame [W]."""
    s = {"+x": 1.0, "-x": -1.0}[travel_direction]
    xdd = np.asarray(xdd, dtype=float)
    return -sum(m * s * xdd * v[..., 0] for m, v in ((seg.m_f, mc.G_f_d), (seg.m_s, mc.G_s_d),
                                                      (seg.m_t, mc.G_t_d)))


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
    centres: mass_centres.MassCentres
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
    rhs = (crank_power(lk, state.F_on_pedal)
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
    crank_W = work_per_revolution(crank_power(lk, state.F_on_pedal), rpm)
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
