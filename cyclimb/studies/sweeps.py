"""Parameter sweeps as tidy tables: one row per condition and crank angle.

The pipeline writes these tables once (``results/sweeps/<model>/<family>.csv``); figures,
statistics, claims and the report read them instead of recomputing.

Columns: ``model``, ``options`` (``key=value;...`` of the resolved options),
``saddle_definition``, ``cadence_rpm``, ``accel_m_s2``, ``saddle_pct``,
``saddle_computed_pct``, ``friction_coeff``, ``reachable``, ``crank_angle_deg``,
``ankle_Nm``, ``knee_Nm``, ``hip_Nm`` and the components ``<joint>_torque_Nm``,
``<joint>_vertical_Nm``, ``<joint>_horizontal_Nm``, ``knee_ankle_Nm``, ``hip_knee_Nm``
(see :meth:`cyclimb.model.solver.Result.to_frame`).

``saddle_pct`` is the thesis's condition a row stands for; ``saddle_computed_pct`` the
height the linkage was solved at. They are equal unless the sweep was asked to
substitute (``substitute=True``) and the thesis height cannot close the linkage under the
sweep's options: then the row is computed at the nearest reachable height on the 0.1 %
grid inside the reachable range (:meth:`cyclimb.model.reach.ReachRange.nearest`; e.g.
100 % -> 99.4 % under the consistent default, erratum E-REACH).
"""

from __future__ import annotations

from dataclasses import fields

import numpy as np
import pandas as pd

from cyclimb.model import bicycle
from cyclimb.model.params import Options, thesis_bike, thesis_rider
from cyclimb.model.solver import JOINTS, reachable_saddle, solve

CONDITION_COLUMNS = ["cadence_rpm", "accel_m_s2", "saddle_pct", "friction_coeff"]


def grid(*, start: float, stop: float, step: float) -> np.ndarray:
    """Values ``start, start + step, ..., stop`` of a config grid (e.g. crank speeds [rpm],
    Table 4.1 row 12: 5-130; powers [W]; crank lengths [mm]).

    Raises
    ------
    ValueError
        If ``start >= stop``, if the step leaves fewer than two points, or if
        ``(stop - start) / step`` is not a whole number (the grid would not end at
        ``stop``).
    """
    start, stop, step = float(start), float(stop), float(step)
    if not np.isfinite([start, stop, step]).all() or step <= 0:
        raise ValueError(f"start, stop and a positive step must be finite numbers, not "
                         f"{start:g}, {stop:g}, {step:g}")
    if not start < stop:
        raise ValueError(f"start {start:g} must be below stop {stop:g}")
    n = (stop - start) / step
    if n < 1 - 1e-9:
        raise ValueError(f"a step of {step:g} leaves fewer than two points between "
                         f"{start:g} and {stop:g}")
    if abs(n - round(n)) > 1e-9 * max(1.0, n):
        raise ValueError(f"(stop - start) / step = {n:g} is not a whole number, so the grid "
                         f"would not end at {stop:g}")
    return np.round(start + step * np.arange(int(round(n)) + 1), 10)


def options_string(opts: Options) -> str:
    """Stable ``key=value;...`` text of resolved options (fixed printed options as 'fixed')."""
    return ";".join(f"{f.name}={getattr(opts, f.name) or 'as_printed'}" for f in fields(opts))


def substitutes(model, saddle_pct, *, options: Options | None = None, rider=None, bike=None,
                n_angles=72) -> np.ndarray:
    """Height [%] to compute each thesis saddle height at: itself where the linkage closes
    under the resolved options, else the nearest reachable height (0.1 % grid, inside the
    range); NaN where it stays unreachable.

    A computed height stands for one thesis height only: where several unreachable
    heights share the nearest reachable one, only the closest of them takes it, and none
    takes a height that a reachable thesis height already is (e.g. under
    ``saddle_definition='vertical'``, 1.00-82.89 %, 85 % is computed at 82.8 % while 90,
    95 and 100 % stay unreachable).
    """
    opts = (options or Options()).resolve(model)
    rng = reachable_saddle(model, opts, rider, bike, n_angles=n_angles)
    thesis = np.atleast_1d(np.asarray(saddle_pct, dtype=float))
    out = np.array([rng.nearest(float(p)) for p in thesis])
    own = thesis[np.isclose(out, thesis)]  # reachable thesis heights
    for c in np.unique(out[~np.isnan(out)]):
        takers = np.flatnonzero(np.isclose(out, c) & ~np.isclose(out, thesis))
        if takers.size == 0:
            continue
        keep = takers[np.argmin(np.abs(thesis[takers] - c))]
        for i in takers:
            if i != keep or np.isclose(own, c).any():
                out[i] = np.nan
    return out


def sweep(model, *, rpm, accel, saddle_pct, mu=(0.0,), options: Options | None = None,
          rider=None, bike=None, n_angles=72, substitute=False) -> pd.DataFrame:
    """Full-factorial sweep over the four condition lists, as one tidy table.

    Unreachable conditions are kept with ``reachable=False`` and NaN moments, so a figure
    can say so instead of silently dropping them; with ``substitute=True`` a thesis height
    that cannot close is computed at the nearest reachable one instead (:func:`substitutes`,
    column ``saddle_computed_pct``). The whole grid is one vectorised call.
    """
    thesis = np.atleast_1d(np.asarray(saddle_pct, dtype=float))
    computed = thesis
    if substitute:
        computed = substitutes(model, thesis, options=options, rider=rider, bike=bike,
                               n_angles=n_angles)
        computed = np.where(np.isnan(computed), thesis, computed)  # nothing closes: keep
    grids = np.ix_(*(np.atleast_1d(np.asarray(v, dtype=float))
                     for v in (rpm, accel, computed, mu)))
    res = solve(*grids, model=model, options=options, rider=rider, bike=bike, n_angles=n_angles,
                on_unreachable="mask")
    df = res.to_frame()
    # the grid axes are (rpm, accel, saddle, mu, crank angle): the thesis height per row
    nominal = np.broadcast_to(thesis[None, None, :, None, None], res.ankle.total.shape)
    df["saddle_computed_pct"] = df["saddle_pct"]
    df["saddle_pct"] = np.ravel(nominal)
    df.insert(1, "options", options_string(res.options))
    df.insert(2, "saddle_definition", res.options.saddle_definition)
    cols = list(df.columns)
    cols.insert(cols.index("saddle_pct") + 1, cols.pop(cols.index("saddle_computed_pct")))
    return df[cols]


def averages(df: pd.DataFrame) -> pd.DataFrame:
    """Thesis averages per condition: mean of |M| over the crank angles (section 4.1).

    Returns one row per model, options and condition with ``<joint>_mean_abs_Nm``.
    """
    keys = ["model", "options", "saddle_definition", *CONDITION_COLUMNS, "reachable"]
    if "saddle_computed_pct" in df:
        keys.insert(keys.index("saddle_pct") + 1, "saddle_computed_pct")
    abs_cols = {f"{j}_mean_abs_Nm": df[f"{j}_Nm"].abs() for j in JOINTS}
    # a text key with one value in the whole table (one sweep's model and options) does
    # not split or order the groups: it is put back after grouping by the others (hashing
    # its text for every row is most of the grouping's time)
    fixed = {k: df[k].iloc[0] for k in keys if _one_text(df[k])}
    varying = [k for k in keys if k not in fixed]
    out = df[varying].assign(**abs_cols).groupby(varying, sort=True, dropna=False).mean()
    out = out.reset_index()
    for k, value in fixed.items():
        out.insert(keys.index(k), k, pd.Series([value] * len(out), dtype=df[k].dtype))
    for j in JOINTS:  # a NaN anywhere in the revolution makes the average undefined
        out.loc[~out["reachable"], f"{j}_mean_abs_Nm"] = np.nan
    return out


def _one_text(column: pd.Series) -> bool:
    """Whether ``column`` holds text and one value (no missing values) in every row."""
    if column.dtype.kind not in "OT" or len(column) == 0:
        return False
    first = column.iloc[0]
    return isinstance(first, str) and bool((column.to_numpy(dtype=object) == first).all())


def friction_table(*, mu, accel, rider=None, bike=None) -> pd.DataFrame:
    """Horizontal pedal load M_BR (xdd + mu g) [N] against friction (eq. 3.15, Fig 4.65)."""
    rider = rider or thesis_rider()
    bike = bike or thesis_bike()
    M_BR = bicycle.bicycle_rider_mass(bike.M_B, rider.M_R)
    mu_g, a_g = np.meshgrid(np.asarray(mu, float), np.asarray(accel, float), indexing="ij")
    F = bicycle.propulsive_force(a_g, mu_g, M_BR=M_BR, g=bike.g)
    return pd.DataFrame({"friction_coeff": mu_g.ravel(), "accel_m_s2": a_g.ravel(),
                         "propulsive_force_N": F.ravel()})
