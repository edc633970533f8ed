"""Monte Carlo propagation of the unstated inputs to the thesis's averages and optima.

Glossary (SI units unless stated):

- ``H, M_R``: rider height [m] and mass [kg]; ``l_x``: hip offset [m]; ``F_R``: pedal force
  [N]; ``mu``: friction coefficient [1] (Table 4.1 symbols, :mod:`cyclimb.model.params`).
- ``mass_fraction_*, com_fraction_*, gyration_fraction_*``: segment mass, centre-of-mass and
  radius-of-gyration fractions [1] (the columns of ``data/anthropometry.csv``).
- ``cadence_saddle_pct``: saddle height [%] of the cadence and acceleration claims.
- discrete inputs: the options of :class:`cyclimb.model.params.Options`.

Every input has a row in ``data/uncertainty_inputs.csv`` naming its source. Samples are
drawn from the unit hypercube by *global sample index* (block ``b`` of :data:`BLOCK`
samples uses ``SeedSequence(seed, spawn_key=(b,))``, the ``b``-th child of
``SeedSequence(seed).spawn``), so a run split into chunks draws the same samples as one job.

The moments are exactly affine in q1_d^2 and in the bicycle acceleration with no cross
term (one-degree-of-freedom linkage; the kinematics give accelerations
``q1_dd J + q1_d^2 dJ/dq1`` and eqs 3.91-3.112 are linear in accelerations and loads), so
three linkage solves per saddle height give every cadence and acceleration exactly
(``tests/test_uncertainty.py`` checks this against :func:`cyclimb.model.solver.solve`).
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from functools import lru_cache
from itertools import product

import numpy as np

from cyclimb import io
from cyclimb.model import anthropometry, solve_reduced
from cyclimb.model.params import Options, Rider, rpm_to_rad_s, thesis_bike
from cyclimb.studies import affine

#: Samples per random block; blocks are the unit of reproducible random streams.
BLOCK = 1024

SEGMENTS = (("foot", "f"), ("shank", "s"), ("thigh", "t"))

#: Options each model lets vary (the printed equations fix the others, PRINTED_FIXED;
#: the printed model keeps its own knee_branch default, see data/uncertainty_README.md).
MODEL_OPTIONS = {
    "consistent": ("foot_reference", "saddle_definition", "pedal_load", "travel_direction",
                   "knee_branch", "com_location"),
    "printed": ("saddle_definition", "quadratic_constant"),
}
OPTION_INPUTS = ("foot_reference", "saddle_definition", "pedal_load", "travel_direction",
                 "knee_branch", "com_location", "quadratic_constant")


#: How an input's range is justified: taken from the named source, or chosen (reason given).
RANGE_KINDS = ("cited", "chosen")


@dataclass(frozen=True)
class InputSpec:
    """One uncertain input: ``uniform`` (low, high) or ``discrete`` (choices, equal weight).

    ``range_kind`` is ``cited`` (the range comes from ``source``) or ``chosen`` (no source
    gives it; ``source`` states the reason).
    """

    name: str
    distribution: str
    parameters: tuple
    unit: str
    source: str
    range_kind: str = "cited"

    @property
    def varies(self) -> bool:
        if self.distribution == "uniform":
            return self.parameters[1] > self.parameters[0]
        return len(self.parameters) > 1

    def from_unit(self, u):
        """Map unit-interval values ``u`` in [0, 1) to this input's values."""
        u = np.asarray(u, dtype=float)
        if self.distribution == "uniform":
            lo, hi = self.parameters
            return lo + u * (hi - lo)
        k = len(self.parameters)
        return np.minimum((u * k).astype(np.int64), k - 1)  # index into parameters


def read_inputs(name: str = "uncertainty_inputs.csv") -> tuple[InputSpec, ...]:
    """Input specifications from ``data/<name>`` (columns name, distribution, parameters,
    unit, source, range_kind); raises ``ValueError`` on an unknown distribution, a missing
    source or a range kind other than ``cited`` or ``chosen``."""
    t = io.read_csv(name).fillna("")
    specs = []
    for row in t.itertuples():
        parts = str(row.parameters).split("|")
        if row.distribution == "uniform":
            params = tuple(float(p) for p in parts)
            if len(params) != 2 or params[1] < params[0]:
                raise ValueError(f"input {row.name}: uniform needs low|high, got {row.parameters}")
        elif row.distribution == "discrete":
            params = tuple(parts)
        else:
            raise ValueError(f"input {row.name}: unknown distribution {row.distribution!r}")
        if not str(row.source).strip():
            raise ValueError(f"input {row.name} names no source")
        kind = str(getattr(row, "range_kind", ""))
        if kind not in RANGE_KINDS:
            raise ValueError(f"input {row.name}: range_kind must be one of "
                             f"{', '.join(RANGE_KINDS)}, got {kind!r}")
        specs.append(InputSpec(row.name, row.distribution, params, str(row.unit), row.source,
                               kind))
    return tuple(specs)


def model_inputs(specs, model) -> tuple[InputSpec, ...]:
    """The inputs that ``model`` uses (options outside MODEL_OPTIONS[model] are dropped)."""
    return tuple(s for s in specs if s.name not in OPTION_INPUTS or s.name in MODEL_OPTIONS[model])


#: Saddle heights [%] every sampled option combination must close at for the Table 4.1
#: rider (conclusions (iii) recreation heights; 75 % is the sensitivity reference).
ADMISSIBLE_HEIGHTS_PCT = (72.0, 75.0)


@dataclass(frozen=True)
class Admissible:
    """The option combinations sampled, and what the sampling rule left out.

    Attributes
    ----------
    specs : tuple of InputSpec
        The model's inputs with each option's choices cut to the admissible ones.
    table : DataFrame
        One row per option choice: ``kept``, ``highest_closing_pct`` (the highest height
        the Table 4.1 rider's linkage closes under the combinations with that choice) and
        ``reason``; the scalar columns ``n_combinations``, ``n_excluded`` and
        ``share_excluded`` (equal-weight probability of the option grid left out).
    top_pct : dict
        Resolved combination (tuple of choice indices into the cut specs, in
        MODEL_OPTIONS order) -> highest height it closes at, capped at 100 %.
    """

    specs: tuple
    table: object
    top_pct: dict

    @property
    def share_excluded(self) -> float:
        return float(self.table["share_excluded"].iloc[0])


#: Options the reach of the linkage does not depend on (the loads, the travel direction, the
#: knee branch of the same closing triangle, where the centres of mass sit): combinations
#: that differ only in them share one reach computation
#: (``tests/studies/test_uncertainty.py`` checks the claim for every combination).
REACH_FREE_OPTIONS = ("pedal_load", "travel_direction", "knee_branch", "com_location")


@lru_cache(maxsize=256)
def _reach_intervals(model, opts) -> tuple:
    """Reach intervals [%] of the Table 4.1 rider under resolved ``opts``
    (:func:`cyclimb.model.solver.reachable_saddle`), once per reach-relevant choice."""
    from cyclimb.model.solver import reachable_saddle

    return tuple(reachable_saddle(model, opts).intervals)


def _reach(model, opts) -> tuple:
    free = {o: getattr(Options().resolve(model), o) for o in REACH_FREE_OPTIONS}
    return _reach_intervals(model, replace(opts, **free))


def _closing_top(model, opts, heights) -> float:
    """Highest height [%] of the reach interval holding every one of ``heights``; NaN if the
    Table 4.1 rider's linkage under ``opts`` does not close at all of them."""
    for lo, hi in _reach(model, opts):
        if all(lo <= h <= hi for h in heights):
            return float(hi)
    return float("nan")


def admissible(specs, model, *, heights=ADMISSIBLE_HEIGHTS_PCT) -> Admissible:
    """Cut the model's option choices to the combinations whose linkage closes at
    ``heights`` for the Table 4.1 rider (data/uncertainty_README.md, sampling rule).

    Raises
    ------
    ValueError
        If no combination is admissible, or the admissible ones are not the product of
        per-option choices (their weights would then need a joint rule nobody declared).
    """
    import pandas as pd

    specs = model_inputs(specs, model)
    by = {s.name: s for s in specs}
    names = [o for o in MODEL_OPTIONS[model] if o in by]
    grid = list(product(*(range(len(by[o].parameters)) for o in names)))
    top = {}
    for combo in grid:
        opts = Options(**{o: by[o].parameters[c] for o, c in zip(names, combo, strict=True)})
        top[combo] = _closing_top(model, opts.resolve(model), heights)
    ok = {c for c, t in top.items() if not np.isnan(t)}
    if not ok:
        raise ValueError(f"model {model}: no option combination closes the linkage at "
                         f"{', '.join(f'{h:g}' for h in heights)} % for the Table 4.1 rider")
    keep = {o: sorted({c[i] for c in ok}) for i, o in enumerate(names)}
    if len(ok) != int(np.prod([len(v) for v in keep.values()])):
        raise ValueError(f"model {model}: the option combinations that close at "
                         f"{', '.join(f'{h:g}' for h in heights)} % are not a product of "
                         "per-option choices; declare joint weights before sampling them")
    rows = []
    for i, o in enumerate(names):
        for c, choice in enumerate(by[o].parameters):
            tops = [t for combo, t in top.items() if combo[i] == c and not np.isnan(t)]
            kept = c in keep[o]
            hi = max(tops) if tops else max(
                (float(r[1]) for combo in grid if combo[i] == c
                 for r in _reach_of(model, by, names, combo)), default=float("nan"))
            rows.append({"model": model, "option": o, "choice": choice, "kept": kept,
                         "highest_closing_pct": hi,
                         "reason": ("closes at " if kept else "does not close at ")
                         + " and ".join(f"{h:g}" for h in heights)
                         + " % for the Table 4.1 rider"
                         + ("" if kept else f" (highest closing height {hi:.2f} %)"
                            if np.isfinite(hi) else " (closes at no height)")})
    table = pd.DataFrame(rows).assign(n_combinations=len(grid), n_excluded=len(grid) - len(ok),
                                      share_excluded=(len(grid) - len(ok)) / len(grid))
    cut = tuple(replace(s, parameters=tuple(s.parameters[c] for c in keep[s.name]))
                if s.name in keep else s for s in specs)
    top_cut = {tuple(keep[o].index(c) for o, c in zip(names, combo, strict=True)):
               min(100.0, top[combo]) for combo in ok}
    return Admissible(specs=cut, table=table, top_pct=top_cut)


@lru_cache(maxsize=8)
def _admissible_once(specs: tuple, model: str) -> Admissible:
    """:func:`admissible` of ``specs`` and ``model``, computed once per process (a worker
    that runs several chunks of one model needs it for each; :func:`run` reads only its
    ``specs`` and ``top_pct``)."""
    return admissible(specs, model)


def _reach_of(model, by, names, combo):
    """Reach intervals [%] of one combination for the Table 4.1 rider."""
    opts = Options(**{o: by[o].parameters[c] for o, c in zip(names, combo, strict=True)})
    return _reach(model, opts.resolve(model))


def unit_samples(d: int, start: int, stop: int, *, seed: int) -> np.ndarray:
    """Unit-hypercube samples ``start:stop`` of the stream ``seed``, shape (stop-start, d).

    Sample ``i`` is the same whatever ``start`` and ``stop`` a caller asks for.
    """
    if not 0 <= start <= stop:
        raise ValueError(f"need 0 <= start <= stop, got {start}, {stop}")
    b0, b1 = start // BLOCK, -(-stop // BLOCK)
    blocks = [np.random.default_rng(np.random.SeedSequence(seed, spawn_key=(b,))).random((BLOCK, d))
              for b in range(b0, b1)]
    U = np.concatenate(blocks) if blocks else np.empty((0, d))
    return U[start - b0 * BLOCK: stop - b0 * BLOCK]


def cadence_heights(specs, U, x, top_pct: dict, model) -> np.ndarray:
    """Claims' saddle height [%] of each sample: uniform from the input's low end to the
    highest height its option combination closes at (``top_pct``, :class:`Admissible`),
    at most the input's high end. Same unit column as the plain uniform draw."""
    i = [s.name for s in specs].index("cadence_saddle_pct")
    lo, hi = specs[i].parameters
    names = [o for o in MODEL_OPTIONS[model] if o in x]
    by = {s.name: s for s in specs}
    table = np.full([len(by[o].parameters) for o in names], np.nan)
    for combo, t in top_pct.items():
        table[combo] = t
    top = table[tuple(np.asarray(x[o], np.int64) for o in names)] if names else \
        np.full(len(U), top_pct[()])
    return lo + U[:, i] * (np.minimum(hi, top) - lo)


def from_unit(specs, U) -> dict:
    """Input values from unit samples ``U`` (n, len(specs)): floats, or choice indices."""
    return {s.name: s.from_unit(U[:, i]) for i, s in enumerate(specs)}


@dataclass(frozen=True)
class Conditions:
    """Condition grids [rpm, m/s^2, %] of the claims (config/config.yaml ``uncertainty`` and
    ``sweep``, joined by ``cyclimb.app.config_check.uncertainty_settings``)."""

    rpm: np.ndarray
    claim_rpm: float
    accel: np.ndarray
    saddle_pct: np.ndarray
    saddle_accel: float
    cadence_accel: float
    sobol_saddle_pct: float
    n_angles: int = 72
    #: Section 4.5's knee and hip crossing speeds [rpm] and the claims' tolerance [rpm]: the
    #: signed gaps and claim indicators of the sensitivity analysis are taken there.
    claimed_crossing_rpm: tuple = (50.0, 64.0)
    crossing_tolerance_rpm: float = 5.0


def _segments(col, anthropometric) -> anthropometry.Segments:
    """Segment parameters of one group of samples (eqs 3.113-3.115 and the sampled table
    fractions; centres of mass at mid-length except where ``anthropometric``, the samples
    with ``com_location='anthropometric'``), as (n, 1) columns that broadcast with the
    conditions; ``col(name)`` is the group's input ``name`` as such a column, and
    ``anthropometric`` a bool (n, 1) column."""
    H = col("H")
    l_t, l_s, l_f = anthropometry.segment_lengths(H)
    out = {"l_f": l_f, "l_s": l_s, "l_t": l_t}
    for seg, k in SEGMENTS:
        m = col(f"mass_fraction_{seg}") * col("M_R")
        out[f"m_{k}"] = m
        out[f"I_{k}cg"] = m * (col(f"gyration_fraction_{seg}") * out[f"l_{k}"]) ** 2
        out[f"c_{k}"] = np.where(anthropometric, col(f"com_fraction_{seg}"), 0.5)
    return anthropometry.Segments(**out)


def _option_values(specs, x, model, n):
    """Per-sample choice indices and the choices for each option ``model`` uses."""
    by = {s.name: s for s in specs}
    return {o: (np.broadcast_to(x[o], (n,)), by[o].parameters) for o in MODEL_OPTIONS[model]
            if o in by}


def moments(specs, x, *, model, rpm, accel, saddle_pct, n_angles=72):
    """Ankle, knee and hip moments [N m] of every sample at the given conditions.

    Parameters
    ----------
    specs : sequence of InputSpec
    x : dict
        Input values, each shape (n,) (choice indices for discrete inputs).
    rpm, accel, saddle_pct : array_like, shape (n, k) or (k,)
        Conditions per sample.

    Returns
    -------
    M : ndarray, shape (3, n, k, n_angles)
        Joint moments (ankle, knee, hip); NaN where the sample cannot reach.
    reachable : ndarray of bool, shape (n, k)
    """
    n = len(np.asarray(x["H"]))
    rpm, accel, pct = np.broadcast_arrays(
        *(np.broadcast_to(np.asarray(v, float), (n, np.shape(v)[-1]))
          for v in (rpm, accel, saddle_pct)))
    opts = _option_values(specs, x, model, n)
    M = np.empty((3, n) + rpm.shape[1:] + (n_angles,))  # every sample is in one combination
    ok_all = np.zeros(rpm.shape, dtype=bool)
    # Samples grouped by the options the solver reads (stable: each group in sample
    # order), so that every group's inputs are contiguous slices of one sorted copy; the
    # centre-of-mass location enters only through the segments' per-sample fractions
    # (_segments), so both of its choices share a group.
    names = [o for o in opts if o != "com_location"]
    code = np.zeros(n, dtype=np.int64)
    for o in names:
        code = code * len(opts[o][1]) + opts[o][0]
    order = np.argsort(code, kind="stable")
    edges = np.flatnonzero(np.diff(code[order])) + 1
    floats = {k: np.broadcast_to(np.asarray(v, float), (n,))[order] for k, v in x.items()
              if k not in opts}
    if "com_location" in opts:
        idx_com, choices = opts["com_location"]
        anthropometric = (np.asarray(choices)[idx_com] == "anthropometric")[order]
    else:
        fixed = Options().resolve(model).com_location
        anthropometric = np.full(n, fixed == "anthropometric")
    for a, b in zip(np.r_[0, edges], np.r_[edges, n], strict=True) if n else ():
        chosen = Options(**{o: opts[o][1][opts[o][0][order[a]]] for o in names})
        idx = order[a:b]
        M[:, idx], ok_all[idx] = _solve_group(
            model, chosen.resolve(model), lambda k, a=a, b=b: floats[k][a:b, None],
            anthropometric[a:b, None], rpm[idx], accel[idx], pct[idx], n_angles)
    return M, ok_all


@lru_cache(maxsize=1)
def _bike():
    """The Table 4.1 bicycle (read once per process; the samples replace l_x and F_R)."""
    return thesis_bike()


def _solve_group(model, opts, col, anthropometric, rpm, accel, pct, n_angles):
    """Total moments of one group of samples under one combination of the options the
    solver reads (``col(name)``: the group's input as an (m, 1) column; ``anthropometric``:
    which samples place the centres of mass by the table), by
    :func:`cyclimb.model.solve_reduced` (bit-identical to :func:`cyclimb.model.solve`'s)."""
    bike = replace(_bike(), l_x=col("l_x"), F_R=col("F_R"))
    rider = Rider(H=col("H"), M_R=col("M_R"))
    # Only the totals, on one thread: the samples are already spread over processes.
    res = solve_reduced(rpm, accel, pct, col("mu"), reduce="total", model=model,
                        options=opts, rider=rider, bike=bike,
                        segments=_segments(col, anthropometric),
                        n_angles=n_angles, on_unreachable="mask", parallel=False)
    return res.values, res.reachable


def _averages(M0, dM, coef):
    """mean over angles of |M0 + c dM| for every c: (n, 72) x (C,) -> (n, C) [N m].

    Fused (:func:`cyclimb.studies.affine.mean_abs_affine`, bit-identical to the numpy
    expression ``np.mean(np.abs(M0[:, None] + coef[:, None] * dM[:, None]), axis=-1)``).
    """
    return affine.mean_abs_affine(M0, dM, coef)


def _first_upward_crossing(grid, first, d0, d1):
    """Grid value where a difference d first goes from d0 < 0 at ``grid[first]`` to d1 >= 0
    at the next grid value (linear interpolation); NaN where ``first`` is -1 (none)."""
    has = first >= 0
    i = np.where(has, first, 0)
    x = grid[i] + (grid[i + 1] - grid[i]) * d0 / np.where(has, d0 - d1, 1.0)
    return np.where(has, x, np.nan)


def _cadence_family(M, cond: Conditions, a1: float, tag: str, *, crossings=True,
                    at_claims=False) -> dict:
    """Cadence and acceleration outputs from the three solves (r1, a0), (r2, a0), (r1, a0+a1).

    ``crossings=False`` skips the cadence grid (the costly part) and returns no crossing.
    ``at_claims=True`` adds, for knee and hip, the signed gap to the ankle average at the
    joint's claimed crossing speed (``*_minus_ankle_at_claim_Nm``) and the claim indicator
    (``*_crosses_near_claim``: 1 if the average first rises through the ankle's within the
    tolerance of that speed, 0 if not, NaN if unreachable; needs ``crossings``).
    """
    w1, w2 = rpm_to_rad_s(cond.claim_rpm) ** 2, rpm_to_rad_s(cond.rpm[-1]) ** 2
    w = rpm_to_rad_s(cond.rpm) ** 2
    out, avg_acc, slope_w = {}, {}, {}
    for j, name in enumerate(("ankle", "knee", "hip")):
        base = M[j, :, 0]
        Mw, Mx = (M[j, :, 1] - base) / (w2 - w1), (M[j, :, 2] - base) / a1
        slope_w[name] = (base, Mw)
        avg_acc[name] = _averages(base, Mx, cond.accel - cond.cadence_accel)
        out[f"{name}_mean_abs_Nm_{tag}"] = np.mean(np.abs(base), axis=-1)
    if crossings:
        # knee and hip averages against the ankle's over the cadence grid: the first upward
        # crossing of the grid's averages, each evaluated only where its sign could change
        first, d0, d1 = affine.first_upward_crossings(
            *slope_w["ankle"], np.stack([slope_w["knee"][0], slope_w["hip"][0]]),
            np.stack([slope_w["knee"][1], slope_w["hip"][1]]), w - w1)
    for k, (name, claimed) in enumerate(zip(("knee", "hip"), cond.claimed_crossing_rpm,
                                            strict=True)):
        if crossings:
            out[f"{name}_crossing_rpm_{tag}"] = _first_upward_crossing(cond.rpm, first[k],
                                                                       d0[k], d1[k])
        if at_claims:
            dw = np.array([rpm_to_rad_s(claimed) ** 2 - w1])
            gap = (_averages(*slope_w[name], dw) - _averages(*slope_w["ankle"], dw))[:, 0]
            out[f"{name}_minus_ankle_at_claim_Nm_{tag}"] = gap
            x = np.nan_to_num(out[f"{name}_crossing_rpm_{tag}"], nan=np.inf)
            out[f"{name}_crosses_near_claim_{tag}"] = np.where(
                np.isnan(gap), np.nan, np.abs(x - claimed) <= cond.crossing_tolerance_rpm)
        out[f"{name}_minus_ankle_Nm_{tag}"] = (out[f"{name}_mean_abs_Nm_{tag}"]
                                               - out[f"ankle_mean_abs_Nm_{tag}"])
        out[f"{name}_accel_slope_Nm_per_m_s2_{tag}"] = (
            (avg_acc[name][:, -1] - avg_acc[name][:, 0]) / (cond.accel[-1] - cond.accel[0]))
    inc = np.all(np.diff(avg_acc["knee"], axis=1) > 0, axis=1) & np.all(
        np.diff(avg_acc["hip"], axis=1) > 0, axis=1)
    out[f"accel_increases_knee_hip_{tag}"] = np.where(np.isnan(avg_acc["knee"][:, 0]), np.nan, inc)
    return out


def outcomes(specs, x, cond: Conditions, *, model, cadence=True) -> dict:
    """Averages, optima and raw claim flags of every sample, each array shape (n,).

    ``*_cad``: at ``cadence_saddle_pct`` (the claims); ``*_ref``: at ``sobol_saddle_pct``
    (a fixed reference height for the sensitivity analysis, with the signed gaps and claim
    indicators at the claimed crossing speeds). NaN
    marks unreachable samples. ``cadence=False`` skips the ``*_cad`` outputs (and claims).
    """
    n = len(np.asarray(x["H"]))
    a1 = 1.0  # any non-zero step identifies the (exactly) linear acceleration term
    r1, r2, a0 = cond.claim_rpm, cond.rpm[-1], cond.cadence_accel
    s_cad = np.broadcast_to(np.asarray(x["cadence_saddle_pct"], float), (n,))
    # Columns: the three cadence solves at the claims' height (only with ``cadence``), the
    # three at the reference height, then one per saddle height.
    # A saddle height at the reference condition is the reference column itself (same
    # crank speed, acceleration and height): solved once, read twice.
    k = 3 if cadence else 0
    same_ref = [bool(cond.saddle_accel == a0 and sp == cond.sobol_saddle_pct)
                for sp in cond.saddle_pct]
    solved = [sp for sp, dup in zip(cond.saddle_pct, same_ref, strict=True) if not dup]
    col_of = np.cumsum([not dup for dup in same_ref]) + 2  # saddle j -> column - k
    col_of = np.where(same_ref, 0, col_of).astype(np.intp)
    rpm = np.array([r1, r2, r1][:k] + [r1, r2, r1] + [r1] * len(solved))
    accel = np.array([a0, a0, a0 + a1][:k] + [a0, a0, a0 + a1]
                     + [cond.saddle_accel] * len(solved))
    pct = np.concatenate([np.repeat(s_cad[:, None], k, axis=1),
                          np.full((n, 3), cond.sobol_saddle_pct),
                          np.broadcast_to(np.asarray(solved, float), (n, len(solved)))], axis=1)
    M, ok = moments(specs, x, model=model, rpm=np.broadcast_to(rpm, pct.shape),
                    accel=np.broadcast_to(accel, pct.shape), saddle_pct=pct, n_angles=cond.n_angles)
    out = {"reachable_ref": ok[:, k]}
    if cadence:
        out = {"reachable_cad": ok[:, 0]} | out | _cadence_family(M[:, :, 0:3], cond, a1, "cad")
    out |= _cadence_family(M[:, :, k:k + 3], cond, a1, "ref", at_claims=True)
    avg = affine.mean_abs_columns(M, k + col_of)  # (3, n, S)
    ok_s = ok[:, k:][:, col_of]
    order = np.argsort(cond.saddle_pct)
    sp = np.asarray(cond.saddle_pct, float)[order]
    knee, hip = avg[1][:, order], avg[2][:, order]
    any_ok = ok_s.any(axis=1)
    with np.errstate(invalid="ignore"):
        i_min = np.argmin(np.where(np.isnan(knee), np.inf, knee), axis=1)
        i_max = np.argmax(np.where(np.isnan(knee), -np.inf, knee), axis=1)
        kmin, kmax = np.where(any_ok, sp[i_min], np.nan), np.where(any_ok, sp[i_max], np.nan)
    out |= {"saddle_reachable_count": ok_s.sum(axis=1).astype(float),
            "knee_argmin_saddle_pct": kmin, "knee_argmax_saddle_pct": kmax}
    dh = np.diff(hip, axis=1)
    valid = ~np.isnan(dh)
    out["hip_rises_with_saddle"] = np.where(valid.sum(axis=1) >= 1,
                                            np.all(np.where(valid, dh > 0, True), axis=1), np.nan)
    return out


#: Claims: name -> (thesis statement, evaluation of the outcomes).
CLAIMS = {
    "knee_crosses_ankle_near_claim": "Knee average crosses the ankle's within tolerance of 50 rpm "
                                     "(section 4.5, Fig 4.36; ledger C4.5-02)",
    "hip_crosses_ankle_near_claim": "Hip average crosses the ankle's within tolerance of 64 rpm "
                                    "(section 4.5: optimum 64 rpm; ledger C4.5-03, C4.5-06)",
    "knee_crosses_before_hip": "Both cross the ankle, the knee at a lower cadence than the hip "
                               "(4.5)",
    "knee_min_saddle_in_recreation_range": "Knee average at 64 rpm is lowest at 72-75 % saddle "
                                           "height (conclusions iii; ledger C4.7-10 asks 72 %)",
    "knee_max_saddle_in_competition_range": "Knee average at 64 rpm is highest at 90-100 % "
                                            "(conclusions iii; ledger C4.7-11 asks 95 %)",
    "hip_falls_as_saddle_lowered": "Hip average at 64 rpm falls at every step as the saddle is "
                                   "lowered (ledger C4.8-08)",
    "moments_rise_with_accel": "Knee and hip averages at 64 rpm rise with acceleration 0-5 m/s^2 "
                               "(ledger C4.7-12, C4.8-09; premise of the 2 m/s^2 'balance')",
}


def claims(out: dict, claim_cfg: dict) -> dict:
    """Per-sample claim flags: 1.0 holds, 0.0 fails, NaN undefined (unreachable)."""
    tol = claim_cfg["cadence_tolerance_rpm"]
    reach_cad = out["reachable_cad"]

    def near(x, target):
        return np.where(reach_cad, np.abs(np.nan_to_num(x, nan=np.inf) - target) <= tol, np.nan)

    kx, hx = out["knee_crossing_rpm_cad"], out["hip_crossing_rpm_cad"]
    lo_r, hi_r = claim_cfg["recreation_saddle_pct"]
    lo_c, hi_c = claim_cfg["competition_saddle_pct"]
    kmin, kmax = out["knee_argmin_saddle_pct"], out["knee_argmax_saddle_pct"]
    with np.errstate(invalid="ignore"):
        return {
            "knee_crosses_ankle_near_claim": near(kx, claim_cfg["knee_crossing_rpm"]),
            "hip_crosses_ankle_near_claim": near(hx, claim_cfg["hip_crossing_rpm"]),
            "knee_crosses_before_hip": np.where(reach_cad, np.nan_to_num(kx, nan=np.inf)
                                                < np.nan_to_num(hx, nan=-np.inf), np.nan),
            "knee_min_saddle_in_recreation_range": np.where(np.isnan(kmin), np.nan,
                                                            (kmin >= lo_r) & (kmin <= hi_r)),
            "knee_max_saddle_in_competition_range": np.where(np.isnan(kmax), np.nan,
                                                             (kmax >= lo_c) & (kmax <= hi_c)),
            "hip_falls_as_saddle_lowered": out["hip_rises_with_saddle"],
            "moments_rise_with_accel": out["accel_increases_knee_hip_cad"],
        }


def conditions_from_config(cfg: dict) -> Conditions:
    """:class:`Conditions` from the ``conditions`` of the uncertainty settings.

    ``cfg`` is what ``cyclimb.app.config_check.uncertainty_settings`` returns (the rules pass
    it as JSON): every grid is read by name.
    """
    c = cfg["conditions"]
    r = c["cadence_rpm"]
    cl = cfg.get("claims") or {}
    claimed = (float(cl.get("knee_crossing_rpm", 50.0)), float(cl.get("hip_crossing_rpm", 64.0)))
    return Conditions(rpm=np.arange(r["start"], r["stop"] + r["step"] / 2, r["step"], dtype=float),
                      claim_rpm=float(c["claim_rpm"]), accel=np.asarray(c["accel_m_s2"], float),
                      saddle_pct=np.asarray(c["saddle_pct"], float),
                      saddle_accel=float(c["saddle_accel_m_s2"]),
                      cadence_accel=float(c["cadence_accel_m_s2"]),
                      sobol_saddle_pct=float(c["sobol_saddle_pct"]), n_angles=int(cfg["n_angles"]),
                      claimed_crossing_rpm=claimed,
                      crossing_tolerance_rpm=float(cl.get("cadence_tolerance_rpm", 5.0)))


def chunk_bounds(n_samples: int, n_chunks: int, chunk: int) -> tuple[int, int]:
    """Global sample range [start, stop) of chunk ``chunk`` of ``n_chunks`` (near-equal)."""
    if not 0 <= chunk < n_chunks:
        raise ValueError(f"chunk {chunk} is outside 0..{n_chunks - 1}")
    edges = np.linspace(0, n_samples, n_chunks + 1).round().astype(int)
    return int(edges[chunk]), int(edges[chunk + 1])


def run(specs, cond: Conditions, claim_cfg: dict, *, model, seed, start, stop, batch=1024,
        progress=False) -> np.ndarray:
    """Inputs, outcomes and claim flags of samples ``start:stop`` as one structured array.

    Only the admissible option combinations are sampled (:func:`admissible`), and the
    claims' saddle height is drawn up to the highest height each combination closes at
    (:func:`cadence_heights`).

    Evaluated ``batch`` samples at a time, so memory stays bounded (about
    ``batch * len(cond.rpm) * n_angles * 8`` bytes per temporary).
    """
    from tqdm.auto import tqdm

    adm = _admissible_once(tuple(specs), model)
    specs = adm.specs
    parts = []
    for b0 in tqdm(range(start, stop, batch), disable=not progress, unit="batch",
                   desc=f"{model} {start}:{stop}"):
        b1 = min(b0 + batch, stop)
        U = unit_samples(len(specs), b0, b1, seed=seed)
        x = from_unit(specs, U)
        x["cadence_saddle_pct"] = cadence_heights(specs, U, x, adm.top_pct, model)
        out = outcomes(specs, x, cond, model=model)
        cols = {"sample": np.arange(b0, b1)} | x | out | claims(out, claim_cfg)
        parts.append(_structured(cols))
    if not parts:
        return _structured({"sample": np.arange(0)})
    return np.concatenate(parts)


def _structured(cols: dict) -> np.ndarray:
    dtype = [(k, np.int64 if k == "sample" or np.asarray(v).dtype.kind in "iu" else np.float64)
             for k, v in cols.items()]
    arr = np.empty(len(next(iter(cols.values()))), dtype=dtype)
    for k, v in cols.items():
        arr[k] = v
    return arr


def merge(parts) -> np.ndarray:
    """Concatenate chunk arrays in sample order; raise if samples are missing or repeated."""
    arr = np.concatenate(list(parts))
    arr = arr[np.argsort(arr["sample"], kind="stable")]
    if not np.array_equal(arr["sample"], np.arange(len(arr))):
        raise ValueError("chunks do not cover samples 0..n-1 exactly once")
    return arr


def summarise_claims(arr: np.ndarray, *, model: str, conf_level: float = 0.95):
    """Probability that each claim holds, with exact (Clopper-Pearson) intervals.

    ``probability`` is over the samples where the claim is defined; ``n_undefined`` counts
    unreachable samples (not dropped: ``probability_all`` counts them as not holding).
    """
    import pandas as pd
    from scipy.stats import binomtest

    rows = []
    for name, text in CLAIMS.items():
        v = arr[name]
        defined = ~np.isnan(v)
        k, n = int(np.sum(v[defined] == 1)), int(defined.sum())
        ci = binomtest(k, n).proportion_ci(conf_level, method="exact") if n else None
        rows.append({"model": model, "claim": name, "statement": text, "n_samples": len(v),
                     "n_undefined": int((~defined).sum()), "n_defined": n, "n_holds": k,
                     "probability": k / n if n else np.nan,
                     "ci_low": ci.low if ci else np.nan, "ci_high": ci.high if ci else np.nan,
                     "probability_all": k / len(v) if len(v) else np.nan})
    return pd.DataFrame(rows)


#: Outcomes summarised as distributions (name -> unit).
DISTRIBUTIONS = ("ankle_mean_abs_Nm_cad", "knee_mean_abs_Nm_cad", "hip_mean_abs_Nm_cad",
                 "knee_crossing_rpm_cad", "hip_crossing_rpm_cad", "knee_argmin_saddle_pct",
                 "knee_argmax_saddle_pct", "knee_accel_slope_Nm_per_m_s2_cad",
                 "hip_accel_slope_Nm_per_m_s2_cad", "knee_mean_abs_Nm_ref", "hip_mean_abs_Nm_ref",
                 "saddle_reachable_count")


def summarise_distributions(arr: np.ndarray, *, model: str):
    """Count, NaN count and quantiles (5, 25, 50, 75, 95 %) of each outcome."""
    import pandas as pd

    rows = []
    for name in DISTRIBUTIONS:
        v = arr[name]
        f = v[~np.isnan(v)]
        q = np.quantile(f, [0.05, 0.25, 0.5, 0.75, 0.95]) if f.size else [np.nan] * 5
        rows.append({"model": model, "output": name, "n_finite": int(f.size),
                     "n_nan": int(v.size - f.size), "mean": f.mean() if f.size else np.nan,
                     "sd": f.std(ddof=1) if f.size > 1 else np.nan, "q05": q[0], "q25": q[1],
                     "q50": q[2], "q75": q[3], "q95": q[4]})
    return pd.DataFrame(rows)
