"""Power in the linkage: pedal velocity, crank power and joint powers (consistent model).

Glossary (SI units; arrays ``(..., n)`` over ``n`` crank angles, planar vectors ``(..., 2)``):

- ``v_P``: pedal velocity [m/s], ``l_c q1_d (cos q1, -sin q1)`` (eq. 3.17 differentiated;
  :func:`pedal_velocity`, the ``P_d`` of :class:`cyclimb.model.kinematics.Linkage`).
- ``F_on_pedal``: force the foot applies to the pedal [N], minus the pedal load on the
  foot ``F_P`` of :func:`cyclimb.model.dynamics.joint_loads`.
- crank power [W]: ``F_on_pedal . v_P``, the power the foot delivers to the pedal
  (:func:`crank_power`).
- ``M_a, M_k, M_h``: ankle, knee and hip joint moments [N m] in the thesis's sense
  (:mod:`cyclimb.model.dynamics`): counter-clockwise positive, acting as ``-M`` on the distal
  segment and ``+M`` on the proximal one (eqs 3.91c, 3.92c, 3.93c).
- ``w_f, w_s, w_t``: angular velocities of foot (``q2_d``), shank (``theta1_d``) and thigh
  (``theta2_d``) [rad/s], counter-clockwise positive; the pelvis is fixed in the bicycle
  frame (the hip at ``(l_x, l_y)``, eq. 3.17).
- joint power [W]: the power the joint moment delivers to the two segments it joins,
  ``P_a = M_a (w_s - w_f)``, ``P_k = M_k (w_t - w_s)``, ``P_h = M_h (0 - w_t)``.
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
a positive hip moment extensor.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from cyclimb.model.kinematics import Linkage, cross, pedal_velocity

__all__ = ["JointPowers", "crank_power", "crank_power_at", "facing", "frame_power",
           "joint_powers", "pedal_velocity", "segment_energy_rate"]


def crank_power(F_on_pedal, v_P):
    """Power the foot delivers to the pedal, ``F_on_pedal . v_P`` [W], shape ``(...,)``.

    Parameters
    ----------
    F_on_pedal : array_like, shape (..., 2)
        Force of the foot on the pedal in the bicycle frame [N].
    v_P : array_like, shape (..., 2)
        Pedal velocity [m/s] (:func:`pedal_velocity`, or ``Linkage.P_d``).
    """
    F = np.asarray(F_on_pedal, dtype=float)
    v = np.asarray(v_P, dtype=float)
    return F[..., 0] * v[..., 0] + F[..., 1] * v[..., 1]


def crank_power_at(q1, q1_d, F_on_pedal, *, l_c):
    """:func:`crank_power` of a force on the pedal at crank states, before any linkage is
    solved (the pedal velocity depends on the crank alone) [W].

    Parameters
    ----------
    q1 : array_like, shape (...)
        Crank angle from +y, clockwise [rad].
    q1_d : array_like
        Crank speed [rad/s], broadcasting with ``q1``.
    F_on_pedal : array_like, shape (..., 2)
        Force of the foot on the pedal in the bicycle frame [N].
    l_c : float
        Crank length [m].
    """
    return crank_power(F_on_pedal, pedal_velocity(q1, q1_d, l_c=l_c))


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
        The linkage state (``solve(..., keep_state=True).state.linkage``).
    M_a, M_k, M_h : array_like, shape (..., n)
        Ankle, knee and hip moments [N m] (:attr:`JointLoads.ankle.total` etc.).
    """
    w_f, w_s, w_t = lk.q2_d, lk.theta1_d, lk.theta2_d
    f = facing(lk)[..., None]
    power = {"ankle": M_a * (w_s - w_f), "knee": M_k * (w_t - w_s), "hip": -M_h * w_t}
    moment = {"ankle": f * M_a, "knee": -f * M_k, "hip": f * M_h}
    rate = {"ankle": f * (w_s - w_f), "knee": f * (w_s - w_t), "hip": -f * w_t}
    return JointPowers(power=power, moment=moment, rate=rate, facing=f[..., 0])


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
