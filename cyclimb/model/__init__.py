"""Layer 1, the model: thesis chapter 3 and the appendix, from conditions to joint moments.

Modules
-------
- :mod:`~cyclimb.model.params`: rider, bicycle and the options the thesis leaves open.
- :mod:`~cyclimb.model.bicycle`: bicycle motion and pedal load (eqs 3.1-3.16).
- :mod:`~cyclimb.model.kinematics`: the five-bar linkage (3.17-3.78).
- :mod:`~cyclimb.model.mass_centres`: segment centres of mass (3.79-3.90).
- :mod:`~cyclimb.model.dynamics`: joint loads of the consistent model (3.91-3.112).
- :mod:`~cyclimb.model.anthropometry`: segment lengths and inertias (3.113-3.118).
- :mod:`~cyclimb.model.printed`: eqs 3.19-3.112 as printed.
- :mod:`~cyclimb.model.reach`: whether a saddle height closes the linkage.
- :mod:`~cyclimb.model.solver`: the one assembly, :func:`solve`, used by every study; with
  ``keep_state=True`` it also returns the linkage state (:class:`State`) it solved.
- :mod:`~cyclimb.model.pose`: joint positions at given crank angles, :func:`pose`, and the
  knee branch on the crank-axis side, :func:`crank_side_branch`.
- :mod:`~cyclimb.model.power`: pedal velocity, crank power and joint powers.
- :mod:`~cyclimb.model.readings`: the default-reading rule applied to the options that
  change the reach (:data:`~cyclimb.model.readings.GEOMETRY_OPTIONS`).
- :mod:`~cyclimb.model.kernel`: the same equations fused into one compiled pass (numba),
  ``solve(..., engine='numba')``, the default; ``engine='numpy'`` is the reference;
  :func:`solve_reduced` returns only the totals or their averages.

May import: :mod:`cyclimb.io`. Never a study, evidence, figure, report or app module.
"""

from .pose import POINTS, Pose, crank_side_branch, pose
from .solver import (
    CONDITION_RANGES,
    DISTAL,
    ENGINES,
    JOINTS,
    Reduced,
    Result,
    State,
    check_condition,
    geometry,
    reachable_saddle,
    solve,
    solve_reduced,
    usable_saddle,
)

__all__ = [
    "CONDITION_RANGES",
    "DISTAL",
    "ENGINES",
    "JOINTS",
    "POINTS",
    "Pose",
    "Reduced",
    "Result",
    "State",
    "check_condition",
    "crank_side_branch",
    "geometry",
    "pose",
    "reachable_saddle",
    "solve",
    "solve_reduced",
    "usable_saddle",
]
