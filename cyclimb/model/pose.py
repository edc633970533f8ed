"""The rider's leg at given crank angles: joint positions of the five-bar linkage.

Glossary (bicycle frame, origin ``O`` at the crank axis, x forward, y up; SI units):

- ``q1``: crank angle from +y, clockwise [rad] (0 = top dead centre, pi = bottom);
- points ``O`` crank axis, ``P`` pedal, ``A`` ankle, ``K`` knee, ``H`` hip [m];
- ``phi_f``: foot angle from +x (the ankle is at ``P + l_f (cos phi_f, sin phi_f)``),
  ``theta1``: shank angle (``K = A + l_s (cos theta1, sin theta1)``), ``theta2``: thigh angle
  (``K = H + l_t (cos theta2, sin theta2)``) [rad].

The positions solve the loop equation 3.17 (:func:`cyclimb.model.kinematics.linkage`) with
the hip height of the options' saddle-height reading
(:func:`cyclimb.model.reach.hip_height_or_nan`).
The printed model's angle equations do not close the loop (erratum E-3.26), so they give no
joint positions; a printed-model pose is the loop equation's, under the printed model's
resolved options (saddle-height reading, knee branch, foot reference).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

from cyclimb.model import kinematics, reach
from cyclimb.model.params import Bike, Options, Rider, thesis_bike, thesis_rider
from cyclimb.model.solver import geometry

#: The points of :class:`Pose`, in drawing order (crank, foot, shank, thigh).
POINTS = ("O", "P", "A", "K", "H")


@dataclass(frozen=True)
class Pose:
    """Joint positions and segment angles at each crank angle.

    ``S`` is the shape of the saddle heights asked for (``()`` for one height).

    Attributes
    ----------
    q1 : ndarray, shape (n,)
        Crank angles [rad].
    points : ndarray, shape S + (n, 5, 2)
        Positions [m] of ``O, P, A, K, H`` (:data:`POINTS`); NaN where the linkage cannot
        close at that crank angle.
    phi_f, theta1, theta2 : ndarray, shape S + (n,)
        Foot, shank and thigh angles from +x [rad].
    l_y : float or ndarray, shape S
        Hip height above the crank axis [m] (NaN if the reading puts no hip at this height).
    closes : ndarray of bool, shape S + (n,)
        Whether the linkage closes at each crank angle.
    """

    q1: np.ndarray
    points: np.ndarray
    phi_f: np.ndarray
    theta1: np.ndarray
    theta2: np.ndarray
    l_y: float | np.ndarray
    closes: np.ndarray

    def point(self, name: str) -> np.ndarray:
        """Positions of one point [m], shape S + (n, 2)."""
        return self.points[..., POINTS.index(name), :]

    @property
    def knee_flexion_deg(self) -> np.ndarray:
        """Angle between thigh (hip -> knee) and shank (knee -> ankle) [deg], S + (n,);
        0 for a straight leg, NaN where the linkage cannot close."""
        thigh = self.point("K") - self.point("H")
        shank = self.point("A") - self.point("K")
        with np.errstate(invalid="ignore"):
            c = (thigh * shank).sum(-1) / (np.linalg.norm(thigh, axis=-1)
                                           * np.linalg.norm(shank, axis=-1))
            return np.degrees(np.arccos(np.clip(c, -1.0, 1.0)))

    def to_frame(self) -> pd.DataFrame:
        """Tidy table: one row per crank angle and point (``crank_angle_deg, point, x_m, y_m``);
        one saddle height only."""
        if self.points.ndim != 3:
            raise ValueError("to_frame needs the pose at one saddle height; this one has "
                             f"heights of shape {self.points.shape[:-3]}")
        n = len(self.q1)
        return pd.DataFrame({
            "crank_angle_deg": np.repeat(np.degrees(self.q1), len(POINTS)),
            "point": np.tile(POINTS, n),
            "x_m": self.points[..., 0].ravel(),
            "y_m": self.points[..., 1].ravel(),
        })


def pose(crank_angle_deg, *, saddle_pct, model: str = "consistent",
         options: Options | None = None, rider: Rider | None = None,
         bike: Bike | None = None) -> Pose:
    """Joint positions of the leg at the given crank angles (static: zero rates).

    Parameters
    ----------
    crank_angle_deg : array_like, shape (n,) or scalar
        Crank angles [deg] from top dead centre, clockwise.
    saddle_pct : array_like, shape S
        Saddle height(s) [% of l_f + l_s + l_t] under the options' saddle-height reading.
    model : {'consistent', 'printed'}
        Whose resolved options (defaults) apply; positions are the loop equation's (see the
        module notes).
    options, rider, bike : optional
        Defaults: the model's options, Table 4.1's rider and bicycle.

    Returns
    -------
    Pose
        Arrays of shape S + (n, ...); ``l_y`` a float for one height.
    """
    opts = (options or Options()).resolve(model)
    rider = rider or thesis_rider()
    bike = bike or thesis_bike()
    seg = geometry(rider, bike, opts)
    q1 = np.radians(np.atleast_1d(np.asarray(crank_angle_deg, dtype=float)))
    l_y = reach.hip_height_or_nan(np.asarray(saddle_pct, dtype=float), L=float(seg.L),
                                  l_x=bike.l_x, l_c=bike.l_c,
                                  saddle_definition=opts.saddle_definition)
    with np.errstate(invalid="ignore"):
        lk = kinematics.linkage(q1, 0.0, 0.0, l_c=bike.l_c, l_f=float(seg.l_f),
                                l_s=float(seg.l_s), l_t=float(seg.l_t), l_x=bike.l_x,
                                l_y=np.asarray(l_y)[..., None],
                                foot_reference=opts.foot_reference,
                                knee_branch=opts.knee_branch)
    shape = np.shape(l_y) + (len(q1),)
    vec = lambda v: np.broadcast_to(v, shape + (2,))  # noqa: E731
    points = np.stack([vec(0.0), vec(lk.P), vec(lk.A), vec(lk.K), vec(lk.Hp)], axis=-2)
    closes = np.isfinite(lk.theta1) & np.isfinite(lk.theta2)
    points = np.where(closes[..., None, None], points, np.nan)
    return Pose(q1=q1, points=points,
                phi_f=np.broadcast_to(np.asarray(lk.phi_f, dtype=float), shape),
                theta1=np.where(closes, lk.theta1, np.nan),
                theta2=np.where(closes, lk.theta2, np.nan),
                l_y=float(l_y) if np.ndim(l_y) == 0 else l_y, closes=closes)


def crank_side_branch(saddle_pct, *, foot_reference: str, saddle_definition: str,
                      rider: Rider | None = None, bike: Bike | None = None) -> str:
    """Knee branch of the consistent model that puts the knee on the crank-axis side of the
    hip-ankle line.

    Evaluated at top dead centre with the thesis's foot angle (eq. 3.72): the branch whose
    knee K and the crank axis O lie on the same side of the line from ankle A to hip H
    (same sign of ``(H - A) x (K - A)`` and ``(H - A) x (O - A)``).

    Raises
    ------
    ValueError
        If neither branch does (or the linkage cannot close at this height).
    """
    for branch in ("plus", "minus"):
        p = pose(0.0, saddle_pct=saddle_pct, model="consistent",
                 options=Options(foot_reference=foot_reference,
                                 saddle_definition=saddle_definition, knee_branch=branch),
                 rider=rider, bike=bike)
        A, K, H = (p.point(name)[0] for name in ("A", "K", "H"))
        d = H - A
        if np.sign(kinematics.cross(d, K - A)) == np.sign(kinematics.cross(d, -A)):
            return branch
    raise ValueError(f"no knee branch on the crank side at saddle {saddle_pct:g} % "
                     f"({foot_reference} foot, {saddle_definition} saddle)")
