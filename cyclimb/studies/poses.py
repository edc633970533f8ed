"""The linkage's joint positions over one revolution, as a tidy table for drawings.

One row per saddle height and crank angle: the thesis height the row stands for
(``saddle_pct``), the height the linkage is drawn at (``saddle_computed_pct``, the same
substitution as the sweeps, :func:`cyclimb.studies.sweeps.substitutes`), whether the loop
closes at that angle (``closes``) and the points of :func:`cyclimb.model.pose.pose` as
``<name>_x_m``, ``<name>_y_m`` [m] (`POINT_NAMES`; crank centre at the origin, eq. 3.17).
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from cyclimb.model.params import Options
from cyclimb.model.pose import POINTS, pose
from cyclimb.studies.sweeps import options_string, substitutes

#: Column names of the model's points (crank axis O, pedal P, ankle A, knee K, hip H).
POINT_NAMES = dict(zip(POINTS, ("crank", "pedal", "ankle", "knee", "hip"), strict=True))


def poses(model: str, saddle_pct, *, options: Options | None = None, n_angles: int = 72,
          substitute: bool = True) -> pd.DataFrame:
    """Joint positions [m] at ``n_angles`` crank angles (0, 360/n, ... deg) per height.

    With ``substitute`` a thesis height that cannot close is drawn at the height the
    sweeps compute it at; a height that stays unreachable keeps NaN points and
    ``closes=False``.
    """
    if int(n_angles) < 1:
        raise ValueError(f"n_angles must be a positive whole number, not {n_angles!r}")
    opts = (options or Options()).resolve(model)
    thesis = np.atleast_1d(np.asarray(saddle_pct, dtype=float))
    computed = thesis
    if substitute:
        computed = substitutes(model, thesis, options=opts, n_angles=n_angles)
        computed = np.where(np.isnan(computed), thesis, computed)
    deg = np.arange(int(n_angles)) * (360.0 / int(n_angles))
    frames = []
    for nominal, drawn in zip(thesis, computed, strict=True):
        got = pose(deg, saddle_pct=float(drawn), model=model, options=opts)
        pts = got.points
        cols = {"model": model, "options": options_string(opts),
                "saddle_definition": opts.saddle_definition, "saddle_pct": nominal,
                "saddle_computed_pct": drawn, "crank_angle_deg": deg,
                "closes": got.closes & np.all(np.isfinite(pts), axis=(-2, -1))}
        for i, name in enumerate(POINT_NAMES.values()):
            cols[f"{name}_x_m"] = pts[:, i, 0]
            cols[f"{name}_y_m"] = pts[:, i, 1]
        frames.append(pd.DataFrame(cols))
    return pd.concat(frames, ignore_index=True)
