"""Global sensitivity: Sobol indices of the averages and optima to each uncertain input.

Saltelli's scheme as implemented by SALib (``SALib.sample.sobol.sample``, scrambled Sobol'
sequence, ``N (d + 2)`` model runs without second-order terms) over the unit hypercube;
each unit column is mapped to its input by :meth:`cyclimb.studies.uncertainty.InputSpec.from_unit`
(a discrete input with k choices takes choice ``floor(k u)``). ``SALib.analyze.sobol``
gives first-order ``S1`` and total ``ST`` indices with bootstrap confidence half-widths
(``S1_conf``, ``ST_conf``).

Reference: Saltelli A et al. (2010) Variance based sensitivity analysis of model output.
Comput Phys Commun 181:259-270 (the estimators SALib uses).
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np
import pandas as pd
from numba import njit

from cyclimb.studies import uncertainty as uq

#: Outputs analysed: name in :func:`cyclimb.studies.uncertainty.outcomes` -> label.
OUTPUTS = {
    "knee_mean_abs_Nm_ref": "knee average at 64 rpm [N m]",
    "hip_mean_abs_Nm_ref": "hip average at 64 rpm [N m]",
    "knee_minus_ankle_Nm_ref": "knee - ankle average at 64 rpm [N m]",
    "hip_minus_ankle_Nm_ref": "hip - ankle average at 64 rpm [N m]",
    "knee_accel_slope_Nm_per_m_s2_ref": "knee average slope with acceleration [N m/(m/s^2)]",
    "knee_argmin_saddle_pct": "saddle height of least knee average [%]",
    "knee_minus_ankle_at_claim_Nm_ref": "knee - ankle average at the claimed knee crossing "
                                        "speed [N m] (signed)",
    "hip_minus_ankle_at_claim_Nm_ref": "hip - ankle average at the claimed hip crossing "
                                       "speed [N m] (signed)",
    "knee_crosses_near_claim_ref": "claim indicator: knee crosses the ankle near its claimed "
                                   "speed [1 or 0]",
    "hip_crosses_near_claim_ref": "claim indicator: hip crosses the ankle near its claimed "
                                  "speed [1 or 0]",
}


@dataclass(frozen=True)
class SobolResult:
    """Sobol indices of each output to each varying input.

    Attributes
    ----------
    table : DataFrame
        One row per output and input: ``S1, S1_conf, ST, ST_conf`` (confidence half-widths
        at ``conf_level``), ``n_nan`` (model runs with an undefined output; indices are NaN
        when it is non-zero), ``constant`` (the output never varies over the design, so
        every index is 0), ``mean`` (the output's mean over the design: for an
        indicator, the share of runs where the claim holds), ``min`` and ``max`` (for a
        signed gap: whether its sign ever changes).
    n_runs : int
        Model evaluations, N (d + 2).
    """

    table: pd.DataFrame
    n_runs: int

    def to_frame(self) -> pd.DataFrame:
        return self.table.copy()


def problem(specs) -> dict:
    """SALib problem over the unit hypercube of the varying inputs."""
    names = [s.name for s in specs if s.varies]
    return {"num_vars": len(names), "names": names, "bounds": [[0.0, 1.0]] * len(names)}


def fix_inputs(specs, fixed: dict) -> tuple:
    """Specs with the discrete inputs in ``fixed`` held at one choice (name -> choice)."""
    out = []
    for s in specs:
        if s.name in fixed:
            if fixed[s.name] not in s.parameters:
                raise ValueError(f"{s.name}={fixed[s.name]!r} is not one of {s.parameters}")
            s = replace(s, parameters=(fixed[s.name],))
        out.append(s)
    return tuple(out)


def design(specs, n_base: int, *, seed: int) -> tuple[dict, np.ndarray, dict]:
    """Saltelli design: the problem, unit samples (N (d + 2), d) and all input values.

    Constant inputs are added at their only value so the model sees every input.
    """
    prob = problem(specs)
    U = saltelli_sample(prob, n_base, seed=seed)
    n = len(U)
    col = {name: U[:, i] for i, name in enumerate(prob["names"])}
    x = {s.name: s.from_unit(col[s.name]) if s.varies else s.from_unit(np.zeros(n)) for s in specs}
    return prob, U, x


def saltelli_sample(prob, n_base: int, *, seed: int) -> np.ndarray:
    """``SALib.sample.sobol.sample(prob, n_base, calc_second_order=False, seed=seed)`` bit
    for bit, shape (N (d + 2), d), without SALib's Python loop over the rows.

    The same scrambled Sobol' base sequence (``scipy.stats.qmc.Sobol(2 d, seed=seed)``,
    columns A = the first d, B = the last d) laid out in Saltelli's order: per base row
    i, the row A_i, then for each input j the row A_i with column j taken from B_i, then
    B_i; then SALib's ``scale_samples`` to the bounds. Ungrouped problems only.
    ``tests/studies/test_uncertainty.py`` compares it with SALib.
    """
    from SALib.util import scale_samples
    from scipy.stats import qmc

    if prob.get("groups"):
        raise ValueError("saltelli_sample handles ungrouped problems only")
    D = prob["num_vars"]
    base = qmc.Sobol(d=2 * D, scramble=True, seed=seed).random(n_base)
    A, B = base[:, :D], base[:, D:]
    S = np.empty((n_base, D + 2, D))
    S[:, 0] = A
    S[:, 1:D + 1] = A[:, None, :]
    j = np.arange(D)
    S[:, 1 + j, j] = B
    S[:, D + 1] = B
    return scale_samples(S.reshape(-1, D), prob)


def analyze(prob, Y, *, num_resamples=200, conf_level=0.95, seed=0) -> pd.DataFrame:
    """First-order and total indices of one output ``Y`` (N (d + 2),), NaN if ``Y`` has NaN."""
    from SALib.analyze import sobol as sobol_analyze

    n_nan = int(np.isnan(Y).sum())
    if n_nan:
        nan = np.full(prob["num_vars"], np.nan)
        si = {"S1": nan, "S1_conf": nan, "ST": nan, "ST_conf": nan}
    elif np.ptp(Y) == 0:
        zero = np.zeros(prob["num_vars"])
        si = {"S1": zero, "S1_conf": zero, "ST": zero, "ST_conf": zero}
    elif seed:
        si = saltelli_indices(prob, Y, num_resamples=num_resamples, conf_level=conf_level,
                              seed=seed)
    else:  # SALib then draws the resamples from numpy's global generator
        si = sobol_analyze.analyze(prob, Y, calc_second_order=False, num_resamples=num_resamples,
                                   conf_level=conf_level, seed=seed)
    return pd.DataFrame({"input": prob["names"], "S1": si["S1"], "S1_conf": si["S1_conf"],
                         "ST": si["ST"], "ST_conf": si["ST_conf"], "n_nan": n_nan,
                         "constant": bool(not n_nan and np.ptp(Y) == 0),
                         "mean": float(np.mean(Y)) if not n_nan else np.nan,
                         "min": float(np.min(Y)) if not n_nan else np.nan,
                         "max": float(np.max(Y)) if not n_nan else np.nan})


def saltelli_indices(prob, Y, *, num_resamples, conf_level, seed) -> dict:
    """``SALib.analyze.sobol.analyze(prob, Y, calc_second_order=False, ...)`` with a seed,
    bit for bit: S1, S1_conf, ST, ST_conf.

    The same estimators (Saltelli et al. 2010; SALib's ``first_order`` and ``total_order``)
    on the same bootstrap draws (``default_rng(seed).integers(N, size=(N, resamples))``),
    evaluated by the same operations in the same order; only what does not depend on the
    input ``j`` (the resampled A and B, their variance and range) is computed once instead
    of once per input and estimator, and the resampled estimators' sums are taken without
    the resampled arrays (:func:`_bootstrap_sums`). ``tests/studies/test_uncertainty.py``
    compares it with SALib.
    """
    from warnings import warn

    from SALib.analyze import sobol as sobol_analyze
    from scipy.stats import norm

    if not seed:
        raise ValueError("saltelli_indices needs a non-zero seed (SALib uses numpy's global "
                         "generator without one)")
    D = prob["num_vars"]
    if Y.size % (D + 2):
        raise ValueError(f"{Y.size} model runs are not N (d + 2) for d = {D}")
    N = Y.size // (D + 2)
    eps = np.finfo(float).eps
    Y = (Y - Y.mean()) / Y.std()
    A, B, AB, _ = sobol_analyze.separate_output_values(Y, D, N, False)
    r = np.random.default_rng(seed).integers(N, size=(N, num_resamples))
    Z = norm.ppf(0.5 + conf_level / 2)
    y_r = np.r_[A[r], B[r]]
    range_r = np.ptp(y_r)
    var_r = np.var(y_r, axis=0)
    del y_r
    AB_cols = np.ascontiguousarray(AB.T)
    A, B = np.ascontiguousarray(A), np.ascontiguousarray(B)
    sum_s1, sum_st = np.empty(num_resamples), np.empty(num_resamples)
    S = {k: np.zeros(D) for k in ("S1", "S1_conf", "ST", "ST_conf")}
    for j in range(D):
        S["S1"][j] = sobol_analyze.first_order(A, AB[:, j], B)
        S["ST"][j] = sobol_analyze.total_order(A, AB[:, j], B)
        if range_r <= eps:  # SALib's estimators return zeros for constant resamples
            warn(sobol_analyze.CONST_RESULT_MSG, stacklevel=2)
            s1 = st = np.zeros(var_r.shape, dtype=np.float64)
        else:
            _bootstrap_sums(A, B, AB_cols[j], r, sum_s1, sum_st)
            s1 = np.divide(sum_s1 / N, var_r,
                           out=np.zeros_like(var_r, dtype=np.float64), where=var_r > eps)
            st = np.divide(0.5 * (sum_st / N), var_r,
                           out=np.zeros_like(var_r, dtype=np.float64), where=var_r > eps)
        S["S1_conf"][j] = Z * s1.std(ddof=1) if range_r != 0.0 else 0.0
        S["ST_conf"][j] = Z * st.std(ddof=1) if range_r != 0.0 else 0.0
    return S


@njit(cache=True, nogil=True, error_model="numpy")
def _bootstrap_sums(A, B, AB_j, r, sum_s1, sum_st):
    """Sums over the rows of SALib's resampled estimators, for each resample k:
    ``sum_s1[k] = sum_i B[r[i, k]] (AB_j[r[i, k]] - A[r[i, k]])`` and ``sum_st[k] =
    sum_i (A[r[i, k]] - AB_j[r[i, k]])^2``, added row by row in the order numpy's
    ``sum(axis=0)`` of the (N, resamples) arrays takes (the first row, then each next),
    so that divided by N they are SALib's ``np.mean(..., axis=0)`` bit for bit."""
    N, R = r.shape
    for k in range(R):
        m = r[0, k]
        a, ab = A[m], AB_j[m]
        sum_s1[k] = B[m] * (ab - a)
        d = a - ab
        sum_st[k] = d * d
    for i in range(1, N):
        for k in range(R):
            m = r[i, k]
            a, ab = A[m], AB_j[m]
            sum_s1[k] += B[m] * (ab - a)
            d = a - ab
            sum_st[k] += d * d


def _outputs(specs, x, cond, model, outputs, batch):
    """Outputs (n, len(outputs)) of the design rows ``x``, ``batch`` rows at a time."""
    n = len(next(iter(x.values())))
    parts = []
    for b0 in range(0, n, batch):
        xb = {k: v[b0:b0 + batch] for k, v in x.items()}
        out = uq.outcomes(specs, xb, cond, model=model, cadence=False)
        parts.append(np.stack([out[o] for o in outputs], axis=-1))
    return np.concatenate(parts) if parts else np.empty((0, len(outputs)))


def evaluate(specs, x, cond, *, model, outputs=tuple(OUTPUTS), batch=1024, jobs=1,
             progress=False) -> np.ndarray:
    """Model outputs of every design row, shape (n, len(outputs)).

    Rows are independent, so ``jobs`` worker processes each take contiguous pieces of
    ``batch`` rows and the pieces are put back in row order: the result does not depend on
    ``jobs`` or ``batch``. ``progress`` shows a tqdm bar over the rows.
    """
    from concurrent.futures import ProcessPoolExecutor

    from tqdm.auto import tqdm

    n = len(next(iter(x.values())))
    edges = list(range(0, n, batch)) + [n]
    pieces = [{k: v[a:b] for k, v in x.items()} for a, b in zip(edges[:-1], edges[1:],
                                                                 strict=True)]
    bar = tqdm(total=n, disable=not progress, unit="run", desc=f"sobol {model}")
    if jobs <= 1:
        out = []
        for piece in pieces:
            out.append(_outputs(specs, piece, cond, model, outputs, batch))
            bar.update(len(out[-1]))
    else:
        with ProcessPoolExecutor(jobs) as pool:
            futures = [pool.submit(_outputs, specs, piece, cond, model, outputs, batch)
                       for piece in pieces]
            out = []
            for f in futures:  # in row order
                out.append(f.result())
                bar.update(len(out[-1]))
    bar.close()
    return np.concatenate(out) if out else np.empty((0, len(outputs)))


def sobol(specs, cond, *, model, n_base, seed, fixed=None, num_resamples=200, conf_level=0.95,
          batch=1024, outputs=tuple(OUTPUTS), jobs=1, progress=False) -> SobolResult:
    """Sobol indices of ``outputs`` of :func:`cyclimb.studies.uncertainty.outcomes` for ``model``.

    Parameters
    ----------
    specs : sequence of InputSpec
    cond : cyclimb.studies.uncertainty.Conditions
    n_base : int
        Saltelli base sample size N (a power of 2); N (d + 2) model runs.
    fixed : dict, optional
        Discrete inputs held at one choice, on top of the sampling rule: only the option
        combinations :func:`cyclimb.studies.uncertainty.admissible` keeps are sampled.
    jobs : int
        Worker processes for the model runs (:func:`evaluate`) and the bootstraps, one per
        output; results do not depend on it.
    progress : bool
        tqdm bars over the model runs and the bootstrap analyses.

    Raises
    ------
    ValueError
        If some design sample cannot close the linkage at ``cond.sobol_saddle_pct``: the
        indices of every reference output would be undefined (NaN), so no table is made.
    """
    from tqdm.auto import tqdm

    specs = fix_inputs(uq.admissible(specs, model).specs, fixed or {})
    prob, U, x = design(specs, n_base, seed=seed)
    n = len(U)
    Y = evaluate(specs, x, cond, model=model, outputs=(*outputs, "reachable_ref"), batch=batch,
                 jobs=jobs, progress=progress)
    Y, reachable = Y[:, :-1], Y[:, -1].astype(bool)
    if not reachable.all():
        raise ValueError(f"sobol_saddle_pct={cond.sobol_saddle_pct:g}: "
                         f"{int((~reachable).sum())} of {n} Sobol samples of model {model} "
                         f"cannot close the linkage there, so their indices would be undefined; "
                         f"choose a lower height")
    # One seeded bootstrap per output (SALib.analyze.sobol), in ``jobs`` processes: the
    # tables do not depend on where each is computed.
    kw = dict(num_resamples=num_resamples, conf_level=conf_level, seed=seed)
    bar = tqdm(total=len(outputs), disable=not progress, unit="output", desc=f"bootstrap {model}")
    if jobs <= 1:
        tables = []
        for i in range(len(outputs)):
            tables.append(analyze(prob, Y[:, i], **kw))
            bar.update()
    else:
        from concurrent.futures import ProcessPoolExecutor

        with ProcessPoolExecutor(min(jobs, len(outputs))) as pool:
            futures = [pool.submit(analyze, prob, Y[:, i].copy(), **kw)
                       for i in range(len(outputs))]
            tables = []
            for f in futures:
                tables.append(f.result())
                bar.update()
    bar.close()
    for o, t in zip(outputs, tables, strict=True):
        t.insert(0, "output", o)
    table = pd.concat(tables, ignore_index=True)
    table.insert(0, "model", model)
    table["n_base"] = n_base
    return SobolResult(table=table, n_runs=n)


def ishigami(X, *, a=7.0, b=0.1):
    """Ishigami function on X in [-pi, pi]^3, shape (n, 3) -> (n,) (Saltelli et al. 2010)."""
    return np.sin(X[:, 0]) + a * np.sin(X[:, 1]) ** 2 + b * X[:, 2] ** 4 * np.sin(X[:, 0])


def ishigami_indices(*, a=7.0, b=0.1) -> tuple[np.ndarray, np.ndarray]:
    """Analytic first-order and total Sobol indices of :func:`ishigami`."""
    V1 = 0.5 * (1 + b * np.pi**4 / 5) ** 2
    V2 = a**2 / 8
    V13 = b**2 * np.pi**8 * (1 / 18 - 1 / 50)
    V = V1 + V2 + V13
    return np.array([V1, V2, 0.0]) / V, np.array([V1 + V13, V2, V13]) / V
