"""The default-reading rule of :data:`cyclimb.model.params.DEFAULT_RULE`, applied.

For every combination of the options that change where the linkage closes
(``saddle_definition``, ``foot_reference``, ``knee_branch``, and ``quadratic_constant`` of
the printed model) this computes the share of the thesis's stated saddle-height range
(Table 4.1 row 5, ``data/table4_1_sweeps.csv``) at which the linkage closes at every crank
angle (step 2 of the rule), ranks the readings by it and breaks ties by
:data:`~cyclimb.model.params.LITERAL_ORDER` (step 3). Options that do not change the reach
are left to step 4 (the reason stated with each default).

Glossary: ``coverage_pct`` share of 72-100 % that is reachable [%]; ``saddle_pct`` saddle
height [% of L = l_f + l_s + l_t].
"""

from __future__ import annotations

from dataclasses import dataclass

from cyclimb import io
from cyclimb.model.params import (
    CONSISTENT_DEFAULTS,
    LITERAL_ORDER,
    PRINTED_DEFAULTS,
    PRINTED_FIXED,
    Options,
    option_grid,
)
from cyclimb.model.reach import ReachRange
from cyclimb.model.solver import reachable_saddle

#: Options whose value changes the reachable saddle heights, per model.
GEOMETRY_OPTIONS = {
    "consistent": ("saddle_definition", "foot_reference", "knee_branch"),
    "printed": ("saddle_definition", "knee_branch", "quadratic_constant"),
}


def stated_saddle_range() -> tuple[float, float]:
    """Table 4.1 row 5: the thesis's saddle heights, lowest and highest [% of L]."""
    t = io.read_csv("table4_1_sweeps.csv").set_index("quantity")
    values = [float(v) for v in str(t.loc["saddle_height", "values"]).split(";")]
    return min(values), max(values)


def coverage_pct(rng: ReachRange, low: float, high: float) -> float:
    """Share of [low, high] % inside the reachable intervals [%]."""
    inside = sum(max(0.0, min(hi, high) - max(lo, low)) for lo, hi in rng.intervals)
    return 100.0 * inside / (high - low)


@dataclass(frozen=True)
class RankedReading:
    """One combination of geometric options with its reach and rank (DEFAULT_RULE steps
    2-3)."""

    options: Options
    reach: ReachRange
    coverage_pct: float
    literal_rank: tuple[int, ...]


def _literal_rank(opts: Options, names) -> tuple[int, ...]:
    return tuple(LITERAL_ORDER[n].index(getattr(opts, n)) for n in names if n in LITERAL_ORDER)


def ranked_readings(model: str, *, n_angles: int = 72) -> list[RankedReading]:
    """Every geometric reading of ``model``, best first by steps 2-3 of DEFAULT_RULE.

    Coverage is compared at 0.01 % (the precision of the reach table); equal coverage and
    equal literal rank keep the order of :func:`cyclimb.model.params.option_grid`.
    """
    low, high = stated_saddle_range()
    names = GEOMETRY_OPTIONS[model]
    out = []
    for opts in option_grid(model, names):
        rng = reachable_saddle(model, opts, n_angles=n_angles)
        out.append(RankedReading(opts, rng, coverage_pct(rng, low, high),
                                 _literal_rank(opts, names)))
    return sorted(out, key=lambda r: (-round(r.coverage_pct, 2), r.literal_rank))


def rule_defaults(model: str, *, n_angles: int = 72) -> dict[str, set[str]]:
    """Option values DEFAULT_RULE steps 2-3 allow for ``model``: per geometric option, the
    values found in the best-ranked readings (more than one where step 4 must decide)."""
    ranked = ranked_readings(model, n_angles=n_angles)
    best = ranked[0]
    tied = [r for r in ranked if round(r.coverage_pct, 2) == round(best.coverage_pct, 2)
            and r.literal_rank == best.literal_rank]
    return {n: {getattr(r.options, n) for r in tied} for n in GEOMETRY_OPTIONS[model]}


def stated_defaults(model: str) -> dict[str, str]:
    """The defaults written in :mod:`cyclimb.model.params` for the geometric options."""
    table = CONSISTENT_DEFAULTS if model == "consistent" else {**PRINTED_DEFAULTS,
                                                              **PRINTED_FIXED}
    return {n: table[n][0] for n in GEOMETRY_OPTIONS[model]}
