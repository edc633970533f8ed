"""What the claim checks read, and how they look rows up.

:class:`Tables` holds one model's pipeline tables for :mod:`cyclimb.evidence.claims_checks`;
:class:`CheckValue` is what a check returns; :func:`rows_at` picks the rows of a condition
(remembered per table) and records the saddle heights computed in place of a thesis height;
:class:`Collector` accumulates a check's values per condition.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import pandas as pd

#: Distal neighbour of each joint in the sweep tables' column names
#: (``knee_ankle_Nm``, ``hip_knee_Nm``: :meth:`cyclimb.model.Result.to_frame`).
DISTAL = {"ankle": None, "knee": "ankle", "hip": "knee"}
SPECIAL_CHECKS = ("untestable", "external_data")


@dataclass(frozen=True, eq=False)
class Tables:
    """The pipeline tables one model's checks read (see :mod:`cyclimb.studies.sweeps`).

    profiles, averages : ``results/sweeps/{model}/profiles.csv`` and ``averages.csv``.
    friction, reach : ``results/sweeps/friction.csv`` and ``reach.csv``.
    saddle_scan : averages at saddle heights off the sweep grid (e.g. 40 %), or None
        (``results/sweeps/{model}/saddle_scan.csv``).
    responses : ``data/subject_responses.csv`` (model-free), or None.
    segments : ``results/sweeps/segments.csv`` (segment masses and inertias), or None.
    substituted : (thesis, computed) saddle heights [%] the rows read since the last
        ``substituted.clear()`` stand in for (filled by the checks; see ``evaluate``).
    """

    model: str
    profiles: pd.DataFrame
    averages: pd.DataFrame
    friction: pd.DataFrame | None = None
    reach: pd.DataFrame | None = None
    saddle_scan: pd.DataFrame | None = None
    responses: pd.DataFrame | None = None
    segments: pd.DataFrame | None = None
    substituted: set = field(default_factory=set, repr=False)
    #: Rows already looked up by `rows_at`: (table id, condition) -> (table, rows, pairs);
    #: also each column's mask at a value and what `memo` derived from the rows.
    row_memo: dict = field(default_factory=dict, repr=False)


@dataclass(frozen=True)
class CheckValue:
    """What a check computed: per name, one value per tested condition (``labels``);
    ``untested``: conditions it could not test, each with the reason."""

    labels: tuple[str, ...]
    values: dict[str, np.ndarray] = field(default_factory=dict)
    untested: tuple[str, ...] = ()



COND = {"rpm": "cadence_rpm", "accel_m_s2": "accel_m_s2", "saddle_pct": "saddle_pct"}
UNIT = {"cadence_rpm": "rpm", "accel_m_s2": "m/s^2", "saddle_pct": "%"}


def as_list(x):
    return [] if x is None else list(x) if isinstance(x, list) else [x]


def column(joint, component="total"):
    if component == "total":
        return f"{joint}_Nm"
    if component == "distal":
        return f"{joint}_{DISTAL[joint]}_Nm"
    return f"{joint}_{component}_Nm"


def label(joint, cond):
    txt = ", ".join(f"{v:g} {UNIT[k]}" for k, v in cond.items())
    return f"{joint} {txt}" if joint else txt


class Collector:
    """Accumulates named values per condition and the untested conditions."""

    def __init__(self):
        self.labels, self.values, self.untested = [], {}, []

    def add(self, label, **vals):
        self.labels.append(label)
        for k, v in vals.items():
            self.values.setdefault(k, []).append(v)

    def skip(self, label, why):
        self.untested.append(f"{label} ({why})")

    def result(self):
        return CheckValue(tuple(self.labels), {k: np.asarray(v, float) for k, v in
                                               self.values.items()}, tuple(self.untested))


def conditions(args, *, drop=()):
    """Cartesian product of the listed conditions, as dicts of table columns -> value."""
    keys = [k for k in COND if k in args and COND[k] not in drop]
    grid = [{}]
    for k in keys:
        grid = [{**g, COND[k]: float(v)} for g in grid for v in as_list(args[k])]
    return grid


def rows_at(t, df, cond):
    """Rows of ``df`` at ``cond`` (friction 0); records on ``t`` every thesis saddle height
    those rows were computed at another height (column ``saddle_computed_pct``).

    The claims look up the same few thousand conditions several times each; the rows (a
    read-only result: no check writes into them) and their substituted heights are kept in
    ``t.row_memo`` and replayed.
    """
    key = (id(df), tuple(cond.items()))
    hit = t.row_memo.get(key)
    if hit is None or hit[0] is not df:  # the table itself is kept, so its id is not reused
        m = np.ones(len(df), bool)
        for k, v in cond.items():
            m &= _matching(t, df, k, v)
        if "friction_coeff" in df:
            m &= _matching(t, df, "friction_coeff", 0.0, exact=True)
        rows = df[m]
        pairs = set()
        if "saddle_computed_pct" in rows and len(rows):
            thesis = rows["saddle_pct"].to_numpy(float)
            computed = rows["saddle_computed_pct"].to_numpy(float)
            off = ~np.isclose(thesis, computed)
            pairs = set(zip(thesis[off].tolist(), computed[off].tolist(), strict=True))
        hit = t.row_memo[key] = (df, rows, frozenset(pairs))
    t.substituted.update(hit[2])
    return hit[1]


def _matching(t, df, column, value, *, exact=False):
    """Rows of ``df`` whose ``column`` is ``np.isclose`` to ``value`` (``exact``: equal),
    as a boolean mask kept in ``t.row_memo`` (a few dozen per table)."""
    key = (id(df), "matching", column, float(value), exact)
    hit = t.row_memo.get(key)
    if hit is None or hit[0] is not df:
        x = df[column].to_numpy(float)
        hit = t.row_memo[key] = (df, x == value if exact else np.isclose(x, value))
    return hit[1]


def memo(t, name, rows, make):
    """``make(rows)`` for rows :func:`rows_at` returned, kept in ``t.row_memo`` (the rows
    are kept, so their id is not reused): a sorted copy, a reachability test."""
    key = (id(rows), name)
    hit = t.row_memo.get(key)
    if hit is None or hit[0] is not rows:
        hit = t.row_memo[key] = (rows, make(rows))
    return hit[1]


def options_of(t) -> dict:
    """The model options of the sweep tables, ``{name: value}``."""
    return dict(kv.split("=") for kv in t.profiles["options"].iloc[0].split(";"))


def reach_limits(t) -> tuple[float, float] | None:
    """(lowest, highest) saddle height [%] the linkage closes at under the options of the
    sweep tables (``results/sweeps/reach.csv``), or None without a reach table."""
    if t.reach is None or t.profiles is None or t.profiles.empty:
        return None
    opts = options_of(t)
    r = t.reach[t.reach["model"] == t.model]
    for key in ("saddle_definition", "foot_reference", "knee_branch", "quadratic_constant"):
        if key in r and opts.get(key, "as_printed") != "as_printed":
            col = r[key].fillna("").astype(str)
            if (col == opts[key]).any():  # printed rows leave unused options empty
                r = r[col == opts[key]]
    if r.empty:
        return None
    return float(r["low_pct"].iloc[0]), float(r["high_pct"].iloc[0])
