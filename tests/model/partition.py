"""Test helper: the static and kinematic partition of the joint moments (appendix
A.1-A.15, after Hull & Jorge 1985).

``M_i = M_i^static + M_i^kinematic`` (eq. A.4), i = ankle, knee, hip, where the static part
is due to the pedal load alone on a massless limb (A.11-A.15) and the kinematic part is due
to motion and gravity with the pedal unloaded (A.5-A.10). In the consistent model the
joint moments are linear in the pedal load and in the segment masses, so the two parts
add up to the total exactly. The printed appendix cannot be evaluated as printed
(undefined b3, d1, d2, F_x, F_y; A.11 is dimensionally a force): errata E-A.5, E-A.11.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from cyclimb.model import dynamics
from cyclimb.model.dynamics import JointLoads
from cyclimb.model.kinematics import Linkage
from cyclimb.model.mass_centres import MassCentres


@dataclass(frozen=True)
class Partition:
    """Static and kinematic parts of each joint moment [N m], shape ``(...,)``."""

    static: JointLoads
    kinematic: JointLoads


def static_kinematic(lk: Linkage, mc: MassCentres, F_P, xdd, *, m_f, m_s, m_t, I_fcg, I_scg,
                     I_tcg, g, travel_direction="+x") -> Partition:
    """Split the consistent model's joint moments into static and kinematic parts.

    The static part uses the same posture with no mass, inertia or gravity (A.11-A.15);
    the kinematic part the full segment data with a zero pedal load (A.5-A.10).
    """
    zero = np.zeros_like(np.asarray(m_f, dtype=float))
    static = dynamics.joint_loads(lk, mc, F_P, xdd, m_f=zero, m_s=zero, m_t=zero, I_fcg=zero,
                                  I_scg=zero, I_tcg=zero, g=0.0 * np.asarray(g),
                                  travel_direction=travel_direction)
    kinematic = dynamics.joint_loads(lk, mc, np.zeros_like(F_P), xdd, m_f=m_f, m_s=m_s, m_t=m_t,
                                     I_fcg=I_fcg, I_scg=I_scg, I_tcg=I_tcg, g=g,
                                     travel_direction=travel_direction)
    return Partition(static=static, kinematic=kinematic)
