"""Statistics on the subject responses of thesis Tables 3.1-3.6 (section 3.2, 4.10).

Glossary
--------
- ``response``: a subject's rating of one joint at one saddle height. The thesis
  never defines the scale (range, anchors, how it was elicited), so every
  method here treats it as **ordinal**: only its order is used. Section 4.10
  calls 40 % "most likely ... to give injury" and 75 % "most favourable"
  (thesis line 1505), and 40 % carries the highest ratings, so a higher
  rating is read as a worse experience.
- ``saddle_pct``: saddle height as a percentage of the total lower-limb
  length, Eq. (3.116)-(3.118). The tables print 95, 75, 40 %; section 4.10
  prints 90, 75, 40 % (see ``data/errata.csv (SUBJ-*)``).
- ``group``: ``non_athletic`` (A, B, C, D, E, G, H, I; Tables 3.1-3.3) or
  ``athletic`` (F, J; Tables 3.4-3.6).

Loading and the sha256 check are in :mod:`cyclimb.evidence.subject_data`; the ordinal
model, its proportional-odds check, the power calculation and the group comparison in
:mod:`cyclimb.evidence.stats_ordinal`; the comparison with the model's moment ordering in
:mod:`cyclimb.evidence.model_agreement`.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass

import numpy as np
import pandas as pd
from scipy import stats as sps
from statsmodels.stats.multitest import multipletests

from cyclimb.evidence.stats_ordinal import signed_rank_exact
from cyclimb.evidence.subject_data import (  # noqa: F401  (load_responses is public here too)
    JOINTS,
    SADDLE_PCT,
    SWEPT_RANGE_PCT,
    load_responses,
    validate_responses,
    verify_sha256,
)
from cyclimb.evidence.tidy import TidyResult


# ------------------------------------------------------------------ printed summaries
def _half_ulp(printed: str) -> float:
    """Half a unit in the last printed decimal place of ``printed``."""
    decimals = len(printed.split(".")[1]) if "." in printed else 0
    return 0.5 * 10.0 ** (-decimals) + 1e-9  # 1e-9: float noise on exact halves


@dataclass(frozen=True)
class SummaryCheck(TidyResult):
    """Recomputation of the printed "mean ± SD" rows (Tables 3.1-3.6).

    All fields have shape (n_rows,). ``sd_matches`` is one of ``sample``
    (ddof=1), ``population`` (ddof=0), ``both`` (equal at printed precision)
    or ``neither``; a value matches when it lies within half a unit of the
    printed last decimal. ``sd_matches_truncated`` flags printed SDs equal to
    the population SD truncated (not rounded) to the printed decimals.
    """

    table: np.ndarray
    column: np.ndarray
    printed_mean: np.ndarray
    printed_sd: np.ndarray
    mean: np.ndarray
    sd_sample: np.ndarray
    sd_population: np.ndarray
    mean_matches: np.ndarray
    sd_matches: np.ndarray
    sd_matches_truncated: np.ndarray

    def sd_kind_used(self) -> str:
        """Which SD the thesis used, judged on rows where the two kinds differ."""
        kinds = pd.Series(self.sd_matches)
        decisive = kinds[kinds.isin(["sample", "population"])]
        if decisive.empty:
            return "undetermined"
        counts = decisive.value_counts()
        return f"{counts.index[0]} ({counts.iloc[0]} of {len(decisive)} discriminating rows)"


def check_summary_rows(responses: pd.DataFrame, printed: pd.DataFrame) -> SummaryCheck:
    """Recompute each table's printed "mean ± SD" row from the transcribed data.

    Parameters
    ----------
    responses : DataFrame
        Output of :func:`load_responses`.
    printed : DataFrame
        ``data/table_summary_rows.csv`` read with ``dtype=str`` (columns
        ``table, column, printed_mean, printed_sd``; ``column`` is
        ``weight_kg``, ``height_m`` or a joint).

    Notes
    -----
    Weight and height are per subject, so each table's subjects are counted
    once. Mismatches are findings (see ``data/errata.csv (SUBJ-*)``), not errors.
    """
    out = {k: [] for k in ("mean", "sd_sample", "sd_population", "mean_matches",
                           "sd_matches", "sd_matches_truncated")}
    for t, col, pm, ps in printed[["table", "column", "printed_mean", "printed_sd"]].itertuples(
            index=False):
        sub = responses[responses["table"] == str(t)]
        if col in JOINTS:
            x = sub.loc[sub["joint"] == col, "response"].to_numpy(float)
        else:
            x = sub.drop_duplicates("subject")[col].to_numpy(float)
        m, s1, s0 = x.mean(), x.std(ddof=1), x.std(ddof=0)
        tol, p_sd = _half_ulp(ps), float(ps)
        ok1, ok0 = abs(s1 - p_sd) <= tol, abs(s0 - p_sd) <= tol
        scale = 10.0 ** (len(ps.split(".")[1]) if "." in ps else 0)
        out["mean"].append(m)
        out["sd_sample"].append(s1)
        out["sd_population"].append(s0)
        out["mean_matches"].append(bool(abs(m - float(pm)) <= _half_ulp(pm)))
        out["sd_matches"].append("both" if ok1 and ok0 else "sample" if ok1
                                 else "population" if ok0 else "neither")
        out["sd_matches_truncated"].append(bool(np.floor(s0 * scale + 1e-9) / scale == p_sd))
    return SummaryCheck(table=printed["table"].to_numpy(str),
                        column=printed["column"].to_numpy(str),
                        printed_mean=printed["printed_mean"].to_numpy(str),
                        printed_sd=printed["printed_sd"].to_numpy(str),
                        **{k: np.asarray(v) for k, v in out.items()})


@dataclass(frozen=True)
class Descriptives(TidyResult):
    """Per-group descriptives, fields of shape (n_rows,). ``iqr`` uses linear quantiles."""

    group_by: np.ndarray
    level: np.ndarray
    variable: np.ndarray
    n: np.ndarray
    median: np.ndarray
    iqr: np.ndarray
    mean: np.ndarray
    sd_sample: np.ndarray
    sd_population: np.ndarray


def describe(responses: pd.DataFrame, *, by: str = "table") -> Descriptives:
    """n, median, IQR, mean, sample and population SD of each response (and, by table,
    weight and height) per ``by`` level (``"table"`` or ``"saddle_pct"``)."""
    rows = []
    for level, sub in responses.groupby(by, sort=False):
        series = {j: sub.loc[sub["joint"] == j, "response"] for j in JOINTS}
        if by == "table":
            subj = sub.drop_duplicates("subject")
            series = {"weight_kg": subj["weight_kg"], "height_m": subj["height_m"], **series}
        for var, x in series.items():
            x = x.to_numpy(float)
            q1, q3 = np.percentile(x, [25, 75])
            rows.append((by, str(level), var, x.size, np.median(x), q3 - q1, x.mean(),
                         x.std(ddof=1), x.std(ddof=0)))
    cols = list(zip(*rows, strict=True))
    return Descriptives(*(np.asarray(c) for c in cols))


# ----------------------------------------------------------------- within-subject tests
def _wide(responses: pd.DataFrame, joint: str) -> pd.DataFrame:
    """Subjects x saddle_pct table of one joint's responses (columns in SADDLE_PCT order)."""
    w = responses[responses["joint"] == joint].pivot(index="subject", columns="saddle_pct",
                                                      values="response")
    return w.loc[:, [p for p in SADDLE_PCT if p in w.columns]]


def kendalls_w(chi2: float, *, n: int, k: int) -> float:
    """Kendall's coefficient of concordance W = chi2_F / (n (k - 1)).

    With scipy's tie-corrected Friedman statistic this is the tie-corrected W.
    """
    return float(chi2) / (n * (k - 1))


def rank_biserial(d: np.ndarray) -> float:
    """Matched-pairs rank-biserial correlation r = (T+ - T-) / (T+ + T-) (Kerby 2014).

    Zero differences are dropped (as ``zero_method='wilcox'``); ties get midranks.
    Returns NaN if every difference is zero.
    """
    d = np.asarray(d, float)
    d = d[d != 0]
    if d.size == 0:
        return float("nan")
    r = sps.rankdata(np.abs(d))
    return float((r[d > 0].sum() - r[d < 0].sum()) / r.sum())


def holm(pvalues: np.ndarray) -> np.ndarray:
    """Holm step-down adjusted p-values (statsmodels ``multipletests(method='holm')``)."""
    return multipletests(np.asarray(pvalues, float), method="holm")[1]


def friedman_exact_p(x: np.ndarray) -> float:
    """Exact conditional p-value of the Friedman test, blocks x treatments ``x`` (n, k).

    Under the null every permutation of a block's midranks is equally likely, independently
    across blocks: (k!)^n arrangements. The tie-corrected Friedman statistic is an increasing
    function of S = sum_j R_j^2 (R_j: rank sum of treatment j; the tie correction depends
    only on each block's tie pattern, which a permutation keeps), so p = P(S >= S_obs). The
    distribution of the rank-sum vector is convolved block by block on doubled midranks
    (integers): no enumeration of the (k!)^n arrangements.

    Parameters
    ----------
    x : ndarray, shape (n_blocks, k_treatments)
        Responses (any ordinal values; only their order within a block is used).

    Returns
    -------
    float
        P(S >= S_obs) under the permutation null, with a relative slack of 1e-9.
    """
    x = np.asarray(x, float)
    r2 = np.rint(2 * np.apply_along_axis(sps.rankdata, 1, x)).astype(np.int64)
    dist = {(0,) * x.shape[1]: 1.0}
    for row in r2:
        perms = list(itertools.permutations(row))  # repeats under ties carry their weight
        new: dict[tuple, float] = {}
        for state, pr in dist.items():
            for perm in perms:
                key = tuple(a + b for a, b in zip(state, perm, strict=True))
                new[key] = new.get(key, 0.0) + pr / len(perms)
        dist = new
    obs = float(np.sum(r2.sum(axis=0).astype(float) ** 2))
    s = np.array([sum(v * v for v in key) for key in dist], float)
    pr = np.fromiter(dist.values(), float, len(dist))
    return float(min(1.0, pr[s >= obs * (1 - 1e-9)].sum()))


@dataclass(frozen=True)
class FriedmanResult(TidyResult):
    """Friedman test of saddle height per joint, fields of shape (n_joints,).

    ``pvalue`` is the exact conditional p (:func:`friedman_exact_p`); ``pvalue_asymptotic``
    the chi-square(k - 1) approximation, reported beside it.
    """

    joint: np.ndarray
    n_subjects: np.ndarray
    k_heights: np.ndarray
    chi2: np.ndarray
    pvalue: np.ndarray
    pvalue_asymptotic: np.ndarray
    kendalls_w: np.ndarray
    mean_ranks: np.ndarray
    method: np.ndarray


def friedman_by_joint(responses: pd.DataFrame) -> FriedmanResult:
    """Friedman test (subjects = blocks, saddle heights = treatments) per joint.

    Notes
    -----
    Statistic: ``scipy.stats.friedmanchisquare`` (tie-corrected). ``pvalue``: exact, over all
    (k!)^n within-subject permutations of the midranks (:func:`friedman_exact_p`);
    ``pvalue_asymptotic``: scipy's chi-square(k - 1) reference, labelled as such.
    """
    rows = []
    for j in JOINTS:
        w = _wide(responses, j)
        x = w.to_numpy(float)
        q, p_asym = sps.friedmanchisquare(*x.T)
        ranks = np.apply_along_axis(sps.rankdata, 1, x).mean(axis=0)
        mean_ranks = "; ".join(f"{c:g}%: {r:.2f}" for c, r in zip(w.columns, ranks, strict=True))
        n, k = x.shape
        rows.append((j, n, k, q, friedman_exact_p(x), p_asym, kendalls_w(q, n=n, k=k),
                     mean_ranks,
                     f"Friedman chi-square, tie-corrected; p exact over all ({k}!)^{n} "
                     "within-subject permutations of the midranks (pvalue_asymptotic: "
                     "chi2(k-1), asymptotic); no correction across the 3 joints"))
    return FriedmanResult(*(np.asarray(c) for c in zip(*rows, strict=True)))


@dataclass(frozen=True)
class PairwiseResult(TidyResult):
    """Pairwise Wilcoxon signed-rank tests between saddle heights, shape (n_tests,)."""

    joint: np.ndarray
    saddle_a_pct: np.ndarray
    saddle_b_pct: np.ndarray
    n_nonzero: np.ndarray
    median_diff: np.ndarray
    statistic: np.ndarray
    pvalue: np.ndarray
    pvalue_holm: np.ndarray
    rank_biserial: np.ndarray
    method: np.ndarray
    correction: np.ndarray


def pairwise_wilcoxon(responses: pd.DataFrame) -> PairwiseResult:
    """Two-sided Wilcoxon signed-rank tests for every saddle-height pair and joint.

    Notes
    -----
    Differences are a - b; zeros are dropped (``zero_method='wilcox'``). Without
    ties or zeros scipy's exact null is used; otherwise the exact conditional
    null of all 2^n sign flips of the n differences (zeros included, they do not move
    the statistic), by dynamic programming on the doubled midranks
    (:func:`~cyclimb.evidence.stats_ordinal.signed_rank_exact`; the same statistic and
    p as ``scipy.stats.wilcoxon(d, method=scipy.stats.PermutationMethod(
    n_resamples=2**n))``, which enumerates them). The ``method`` column says which.
    Holm's correction runs over all tests returned.
    """
    rows = []
    for j in JOINTS:
        w = _wide(responses, j)
        for a, b in itertools.combinations(w.columns, 2):
            d = (w[a] - w[b]).to_numpy(float)
            nz = d[d != 0]
            m = nz.size
            if m == 0:
                stat, p, how = np.nan, 1.0, "not computable: all differences zero (p set to 1)"
            elif np.unique(np.abs(nz)).size == m and m == d.size:
                res = sps.wilcoxon(d, method="exact")
                stat, p = res.statistic, res.pvalue
                how = "Wilcoxon signed-rank, exact null (no ties, no zeros)"
            else:
                stat, p = signed_rank_exact(d)
                how = (f"Wilcoxon signed-rank, zeros dropped, exact conditional null over all "
                       f"2^{d.size} sign flips (ties/zeros present), two-sided")
            rows.append([j, a, b, m, np.median(d), stat, p, how])
    p_adj = holm(np.array([r[6] for r in rows]))
    corr = f"Holm over {len(rows)} tests ({len(JOINTS)} joints x 3 height pairs)"
    cols = ("joint", "saddle_a_pct", "saddle_b_pct", "n_nonzero", "median_diff", "statistic",
            "pvalue", "method")
    data = {c: np.asarray([r[i] for r in rows]) for i, c in enumerate(cols)}
    rb = [rank_biserial((_wide(responses, r[0])[r[1]] - _wide(responses, r[0])[r[2]]).to_numpy())
          for r in rows]
    return PairwiseResult(**data, pvalue_holm=p_adj, rank_biserial=np.asarray(rb),
                          correction=np.full(len(rows), corr))
