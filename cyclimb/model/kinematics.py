"""Kinematics of the five-bar linkage, consistent with the loop equation 3.17.

Glossary (origin at the crank axis, x horizontal, y up; angles counter-clockwise from +x
unless stated):

- ``q1``: crank angle from +y, clockwise [rad]; the pedal is at l_c (sin q1, cos q1).
- ``q2``: foot angle [rad], from the horizontal (eq. 3.17) or from the vertical (Fig 3.8),
  set by ``foot_reference``; in both readings l_f sin q2 = l_c sin q1 (eq. 3.71).
- ``phi_f``: direction of the foot vector pedal -> ankle from +x [rad]; phi_f = q2
  (horizontal reading) or q2 + pi/2 (vertical reading), so phi_f_d = q2_d.
- ``theta1, theta2``: shank (ankle -> knee) and thigh (knee -> hip) angles from the
  horizontal [rad] (section 3.1.2.1).
- ``l_c, l_f, l_s, l_t``: crank, foot, shank, thigh lengths [m]; ``l_x, l_y``: hip position [m].
- ``_d``, ``_dd``: first and second time derivatives.

Positions are ``(..., 2)`` arrays; angles ``(...,)``. Inputs broadcast.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


def unit(angle):
    """Unit vector (cos a, sin a), shape ``(..., 2)``."""
    return np.stack([np.cos(angle), np.sin(angle)], axis=-1)


def perp(v):
    """Rotate planar vectors by +90 deg: (x, y) -> (-y, x)."""
    return np.stack([-v[..., 1], v[..., 0]], axis=-1)


def cross(r, F):
    """Planar cross product r_x F_y - r_y F_x (the z component)."""
    return r[..., 0] * F[..., 1] - r[..., 1] * F[..., 0]


@dataclass(frozen=True)
class FootAngle:
    """Foot angle and its rates; arrays of shape ``(...,)`` [rad, rad/s, rad/s^2]."""

    q2: np.ndarray
    q2_d: np.ndarray
    q2_dd: np.ndarray
    phi_f: np.ndarray


def foot_angle(q1, q1_d, q1_dd, *, l_c, l_f, foot_reference="vertical") -> FootAngle:
    """Foot angle from l_f sin q2 = l_c sin q1 and its exact time derivatives.

    Implements eq. 3.72 for q2. The rates are the derivatives of eq. 3.71,
    ``q2_d cos q2 = k q1_d cos q1`` and
    ``q2_dd cos q2 = k (q1_dd cos q1 - q1_d^2 sin q1) + q2_d^2 sin q2`` with k = l_c / l_f;
    eq. 3.74 prints the opposite sign and eq. 3.78 a different second derivative (errata
    E-3.74, E-3.76).

    Parameters
    ----------
    q1, q1_d, q1_dd : array_like
        Crank angle [rad] (from +y, clockwise) and its rates.
    l_c, l_f : array_like
        Crank and foot lengths [m].
    foot_reference : {'vertical', 'horizontal'}
        Whether q2 is measured from the vertical (Fig 3.8: the ankle stays on the vertical
        through the crank axis) or from the horizontal (eq. 3.17).
    """
    k = l_c / l_f
    s2 = k * np.sin(q1)
    q2 = np.arcsin(s2)
    c2 = np.cos(q2)
    q2_d = k * q1_d * np.cos(q1) / c2
    q2_dd = (k * (q1_dd * np.cos(q1) - q1_d**2 * np.sin(q1)) + q2_d**2 * s2) / c2
    if foot_reference == "vertical":
        phi_f = q2 + np.pi / 2
    elif foot_reference == "horizontal":
        phi_f = q2
    else:
        raise ValueError(
            f"foot_reference={foot_reference!r} is not allowed; choose vertical or horizontal"
        )
    return FootAngle(q2=q2, q2_d=q2_d, q2_dd=q2_dd, phi_f=phi_f)


@dataclass(frozen=True)
class Linkage:
    """Positions [m], velocities [m/s] and accelerations [m/s^2] of the five-bar linkage.

    Points (``(..., 2)``): ``P`` pedal, ``A`` ankle, ``K`` knee, ``Hp`` hip, in the frame of
    the bicycle (origin at the crank axis). Angles (``(...,)``): foot ``phi_f`` and ``q2``,
    shank ``theta1``, thigh ``theta2``, with ``_d`` and ``_dd`` rates.
    """

    q1: np.ndarray
    q1_d: np.ndarray
    q1_dd: np.ndarray
    q2: np.ndarray
    phi_f: np.ndarray
    q2_d: np.ndarray
    q2_dd: np.ndarray
    theta1: np.ndarray
    theta2: np.ndarray
    theta1_d: np.ndarray
    theta2_d: np.ndarray
    theta1_dd: np.ndarray
    theta2_dd: np.ndarray
    P: np.ndarray
    A: np.ndarray
    K: np.ndarray
    Hp: np.ndarray
    P_d: np.ndarray
    A_d: np.ndarray
    K_d: np.ndarray
    P_dd: np.ndarray
    A_dd: np.ndarray
    K_dd: np.ndarray

    @property
    def omega(self):
        """Angular velocities of foot, shank, thigh [rad/s], shape ``(..., 3)``."""
        return np.stack(np.broadcast_arrays(self.q2_d, self.theta1_d, self.theta2_d), axis=-1)


def hip_ankle_distance(q1, *, l_c, l_f, l_x, l_y, foot_reference="vertical",
                       foot: FootAngle | None = None):
    """Distance from ankle to hip [m]: the span that shank and thigh must bridge (eq. 3.17).

    ``foot`` replaces the foot angle of eq. 3.72 (e.g. a measured pedal angle).
    """
    q1 = np.asarray(q1, dtype=float)
    fa = foot if foot is not None else foot_angle(q1, 0.0, 0.0, l_c=l_c, l_f=l_f,
                                                  foot_reference=foot_reference)
    A = _scale(l_c, np.stack([np.sin(q1), np.cos(q1)], axis=-1)) + _scale(l_f, unit(fa.phi_f))
    return np.hypot(l_x - A[..., 0], l_y - A[..., 1])


def _scale(s, v):
    """Multiply ``(..., 2)`` vectors by a broadcastable scalar array."""
    return np.asarray(s)[..., None] * v


def pedal_velocity(q1, q1_d, *, l_c):
    """Velocity of the pedal, ``l_c q1_d (cos q1, -sin q1)`` [m/s], shape ``(..., 2)``.

    The first terms of eq. 3.17, l_c (sin q1, cos q1), differentiated in time; the
    ``P_d`` of :func:`linkage`.

    Parameters
    ----------
    q1 : array_like
        Crank angle [rad] (from +y, clockwise).
    q1_d : array_like
        Crank speed [rad/s], broadcasting with ``q1``.
    l_c : array_like
        Crank length [m].
    """
    q1 = np.asarray(q1, dtype=float)
    return _scale(l_c * q1_d, np.stack([np.cos(q1), -np.sin(q1)], axis=-1))


def linkage(q1, q1_d, q1_dd, *, l_c, l_f, l_s, l_t, l_x, l_y, foot_reference="vertical",
            knee_branch="plus", foot: FootAngle | None = None) -> Linkage:
    """Solve the loop equation 3.17 and its first two time derivatives.

    Positions: the ankle follows from the crank and the foot angle (eq. 3.72); the thigh
    angle solves ``C sin theta2 + B cos theta2 = A`` (eq. 3.29) with A, B, C of eqs
    3.26-3.28 re-derived from eq. 3.17 (the printed A, B, C flip the sign of the crank
    terms: erratum E-3.26); the shank closes the loop (eq. 3.18 with atan2).
    Velocities and accelerations: the linear systems 3.49 and 3.62 (with the q1_dd sign of
    the second row corrected, erratum E-3.62), solved by Cramer's rule with
    det J = l_s l_t sin(theta2 - theta1) (eq. 3.53).

    Parameters
    ----------
    q1, q1_d, q1_dd : array_like
        Crank angle [rad], speed [rad/s], acceleration [rad/s^2].
    l_c, l_f, l_s, l_t, l_x, l_y : array_like
        Lengths [m] and hip position [m].
    foot_reference : {'vertical', 'horizontal'}
        Reference of q2, see :func:`foot_angle`.
    knee_branch : {'plus', 'minus'}
        Root of eq. 3.44: 'plus' is theta2 = atan2(C, B) + arccos(A / sqrt(B^2 + C^2)).
    foot : FootAngle, optional
        A foot angle given from outside (e.g. a measured pedal angle); replaces eq. 3.72.

    Returns
    -------
    Linkage
        Where the linkage cannot close (hip-ankle distance beyond l_s + l_t or below
        |l_s - l_t|) angles are NaN; :mod:`cyclimb.model.reach` checks this before solving.
    """
    q1 = np.asarray(q1, dtype=float)
    fa = foot if foot is not None else foot_angle(q1, q1_d, q1_dd, l_c=l_c, l_f=l_f,
                                                   foot_reference=foot_reference)
    # Pedal (eq. 3.17 first terms): l_c (sin q1, cos q1) and its derivatives.
    e_c = np.stack([np.sin(q1), np.cos(q1)], axis=-1)
    e_c_perp = np.stack([np.cos(q1), -np.sin(q1)], axis=-1)  # d e_c / d q1
    P = _scale(l_c, e_c)
    P_d = pedal_velocity(q1, q1_d, l_c=l_c)
    P_dd = _scale(l_c * q1_dd, e_c_perp) - _scale(l_c * q1_d**2, e_c)
    # Ankle = pedal + foot vector.
    e_f = unit(fa.phi_f)
    A = P + _scale(l_f, e_f)
    A_d = P_d + _scale(l_f * fa.q2_d, perp(e_f))
    A_dd = P_dd + _scale(l_f * fa.q2_dd, perp(e_f)) - _scale(l_f * fa.q2_d**2, e_f)
    # Thigh and shank from C sin theta2 + B cos theta2 = A (eq. 3.29), re-derived.
    X = l_x - A[..., 0]
    Y = l_y - A[..., 1]
    A_ = X**2 + Y**2 + l_t**2 - l_s**2
    R = 2.0 * l_t * np.hypot(X, Y)
    with np.errstate(invalid="ignore"):
        delta = np.arccos(A_ / R)
    sign = {"plus": 1.0, "minus": -1.0}[knee_branch]
    theta2 = np.arctan2(Y, X) + sign * delta
    theta1 = np.arctan2(Y - l_t * np.sin(theta2), X - l_t * np.cos(theta2))
    # Velocity loop, eq. 3.49: J [theta1_d, theta2_d] = -A_d.
    s1, c1, s2, c2 = np.sin(theta1), np.cos(theta1), np.sin(theta2), np.cos(theta2)
    det = l_s * l_t * np.sin(theta2 - theta1)
    b = -A_d
    theta1_d = (l_t * c2 * b[..., 0] + l_t * s2 * b[..., 1]) / det
    theta2_d = (-l_s * c1 * b[..., 0] - l_s * s1 * b[..., 1]) / det
    # Acceleration loop, eq. 3.62: J [theta1_dd, theta2_dd] = -A_dd + centripetal terms.
    b = (-A_dd + _scale(l_s * theta1_d**2, np.stack([c1, s1], -1))
         + _scale(l_t * theta2_d**2, np.stack([c2, s2], -1)))
    theta1_dd = (l_t * c2 * b[..., 0] + l_t * s2 * b[..., 1]) / det
    theta2_dd = (-l_s * c1 * b[..., 0] - l_s * s1 * b[..., 1]) / det
    e_s = np.stack([c1, s1], -1)
    K = A + _scale(l_s, e_s)
    K_d = A_d + _scale(l_s * theta1_d, perp(e_s))
    K_dd = A_dd + _scale(l_s * theta1_dd, perp(e_s)) - _scale(l_s * theta1_d**2, e_s)
    Hp = np.stack(np.broadcast_arrays(np.asarray(l_x, float), np.asarray(l_y, float)), axis=-1)
    shape = np.broadcast_shapes(theta1.shape)
    return Linkage(
        q1=np.broadcast_to(q1, shape), q1_d=np.broadcast_to(q1_d, shape),
        q1_dd=np.broadcast_to(q1_dd, shape), q2=fa.q2, phi_f=fa.phi_f, q2_d=fa.q2_d,
        q2_dd=fa.q2_dd, theta1=theta1, theta2=theta2, theta1_d=theta1_d, theta2_d=theta2_d,
        theta1_dd=theta1_dd, theta2_dd=theta2_dd, P=P, A=A, K=K, Hp=Hp, P_d=P_d, A_d=A_d,
        K_d=K_d, P_dd=P_dd, A_dd=A_dd, K_dd=K_dd,
    )
