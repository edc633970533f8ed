"""Order-based analyses of the subject responses (thesis Tables 3.1-3.6, section 4.10).

Glossary
--------
- cumulative-logit proportional-odds (PO) model: P(response <= j) =
  expit(theta_j - x beta), j = 1..4, with x the dummies ``saddle_95``,
  ``saddle_40`` (reference 75 %), ``joint_knee``, ``joint_hip`` (reference
  ankle) and ``athletic`` (reference non-athletic). beta > 0 means higher
  (worse) ratings. The rating scale is undefined in the thesis and treated as
  ordinal.
- ``saddle_pct``: saddle height, % of total lower-limb length, Eq. (3.116)-(3.118).


"""

from __future__ import annotations

import itertools
import warnings
from dataclasses import dataclass

import numpy as np
import pandas as pd
import statsmodels.api as sm
from scipy import stats as sps
from scipy.special import expit
from statsmodels.miscmodels.ordinal_model import OrderedModel

from cyclimb.evidence.subject_data import SADDLE_PCT, _Frame

TERMS = ("saddle_95", "saddle_40", "joint_knee", "joint_hip", "athletic")
_BIG = 15.0  # |logit coefficient| beyond this (odds ratio > 3e6) signals (quasi-)separation


def design(responses: pd.DataFrame) -> pd.DataFrame:
    """Dummy-coded design matrix (columns ``TERMS``, no intercept) for the PO model."""
    r = responses
    return pd.DataFrame({"saddle_95": r["saddle_pct"] == 95.0, "saddle_40": r["saddle_pct"] == 40.0,
                         "joint_knee": r["joint"] == "knee", "joint_hip": r["joint"] == "hip",
                         "athletic": r["group"] == "athletic"}, index=r.index).astype(float)


def limitations_statement(po_verdict: str) -> str:
    """Plain-text statement of what n = 10 subjects can and cannot support.

    ``po_verdict`` is :attr:`POCheck.verdict`, quoted in the statement.
    """
    return (
        "Ten subjects (8 non-athletic, 2 athletic), one rating per joint and saddle height, on "
        "an undefined ordinal scale, with no stated condition order, rpm only for Tables "
        "3.1-3.2, and ratings recorded after the session. This can support: a descriptive, "
        "within-subject statement that 75 % was rated lowest and 40 % highest by these ten "
        "people (Friedman/Wilcoxon, exact conditional p-values). It cannot support: estimates "
        "that generalise to a population (the sample is ten students of unstated selection); "
        "any athletic vs non-athletic claim (n = 2 athletes); reliable cluster-robust errors "
        "(10 clusters); subject random effects; order or carry-over effects (order not "
        "reported); or a dose-response in saddle height (three levels; 40 % lies outside the "
        f"model's 72-100 %). Proportional-odds check: {po_verdict}.")


@dataclass(frozen=True)
class OrdinalFit(_Frame):
    """Proportional-odds fit; array fields have shape (n_terms,), the rest are scalars.

    ``se_cluster``/``p_cluster`` are cluster-robust by subject. ``flags`` lists
    non-convergence or separation symptoms ("" if none).
    """

    term: np.ndarray
    coef: np.ndarray
    se_model: np.ndarray
    se_cluster: np.ndarray
    p_cluster: np.ndarray
    odds_ratio: np.ndarray
    converged: bool
    llf: float
    n_obs: int
    n_clusters: int
    flags: str
    method: str
    thresholds: tuple[float, ...] = ()


def _flags(params: np.ndarray, bse: np.ndarray, converged: bool, caught: list,
           extra: tuple[str, ...] = ()) -> str:
    """Collect convergence/separation symptoms of one fit as text."""
    out = ([] if converged else ["did not converge"]) + list(extra)
    if np.any(np.abs(params) > _BIG):
        out.append(f"|coef| > {_BIG:g} (quasi-separation)")
    if not np.all(np.isfinite(bse)) or np.any(bse > 100):
        out.append("non-finite or huge standard errors")
    out += sorted({type(w.message).__name__ for w in caught})
    return "; ".join(out)


def fit_proportional_odds(responses: pd.DataFrame) -> OrdinalFit:
    """Fit the cumulative-logit PO model: response ~ saddle height + joint + group.

    Notes
    -----
    statsmodels ``OrderedModel(distr='logit')`` by BFGS. Model-based and
    cluster-robust (by subject, ``cov_type='cluster'``, with statsmodels'
    small-sample correction) standard errors are both reported; with only 10
    clusters the robust errors are themselves imprecise and usually too small.
    The 90 rows are not independent (9 per subject); no random effect is fitted
    because statsmodels has no mixed ordinal model.
    """
    X = design(responses)
    y = pd.Series(pd.Categorical(responses["response"], ordered=True), index=responses.index)
    groups = pd.factorize(responses["subject"])[0]
    mod = OrderedModel(y, X, distr="logit")
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        res = mod.fit(method="bfgs", maxiter=5000, disp=False)
        rob = mod.fit(method="bfgs", maxiter=5000, disp=False, cov_type="cluster",
                      cov_kwds={"groups": groups})
    k = len(TERMS)
    coef, se = res.params.to_numpy()[:k], res.bse.to_numpy()[:k]
    se_c = rob.bse.to_numpy()[:k]
    converged = bool(res.mle_retvals["converged"])
    return OrdinalFit(
        term=np.asarray(TERMS), coef=coef, se_model=se, se_cluster=se_c,
        p_cluster=2 * sps.norm.sf(np.abs(coef / se_c)), odds_ratio=np.exp(coef),
        converged=converged, llf=float(res.llf), n_obs=int(res.nobs),
        n_clusters=int(groups.max() + 1), flags=_flags(coef, se, converged, caught),
        method="cumulative-logit proportional odds (statsmodels OrderedModel, BFGS); "
               "p from cluster-robust (subject) Wald z, no multiplicity correction",
        thresholds=tuple(mod.transform_threshold_params(res.params.to_numpy())[1:-1]))


@dataclass(frozen=True)
class POCheck(_Frame):
    """Separate binary logits P(response > j) at each cut-point j vs the PO slopes.

    Fields have shape (n_cutpoints * n_terms,). Under PO each ``coef_binary``
    estimates the same ``coef_po``. ``usable`` is False where that logit
    failed to converge or is (quasi-)separated; ``verdict`` summarises.
    """

    cutpoint: np.ndarray
    term: np.ndarray
    coef_po: np.ndarray
    coef_binary: np.ndarray
    se_binary: np.ndarray
    usable: np.ndarray
    flags: np.ndarray
    verdict: str


def check_proportional_odds(responses: pd.DataFrame, fit: OrdinalFit) -> POCheck:
    """Compare the PO slopes with separate binary logits at each cut-point.

    Notes
    -----
    ``statsmodels.api.Logit`` of 1[response > j] on a constant plus ``TERMS``,
    j = 1..4. A formal Brant-type test is not attempted: it needs the binary
    fits, which separate here. If no cut-point fit is usable, the verdict says
    that proportional odds cannot be checked with these data.
    """
    X = sm.add_constant(design(responses))
    rows, n_ok = [], 0
    for j in range(1, int(responses["response"].max())):
        yb = (responses["response"] > j).astype(float)
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            err: tuple[str, ...] = ()
            try:
                r = sm.Logit(yb, X).fit(disp=False, maxiter=200)
                b, s, conv = r.params.to_numpy()[1:], r.bse.to_numpy()[1:], r.mle_retvals[
                    "converged"]
            except Exception as exc:  # statsmodels raises on exact separation in some versions
                b = s = np.full(len(TERMS), np.nan)
                conv, err = False, (type(exc).__name__,)
        fl = _flags(b, s, bool(conv), caught, err)
        ok = fl == ""
        n_ok += ok
        rows += [(f"> {j}", t, fit.coef[i], b[i], s[i], ok, fl) for i, t in enumerate(TERMS)]
    verdict = ("proportional odds cannot be checked: every cut-point logit is non-convergent or "
               "separated" if n_ok == 0 else
               f"{n_ok} usable cut-point logit(s); compare coef_binary with coef_po by eye "
               "(no formal test)")
    return POCheck(*(np.asarray(c) for c in zip(*rows, strict=True)), verdict=verdict)


def signed_rank_exact_p(d: np.ndarray) -> float:
    """Two-sided exact conditional p of the Wilcoxon signed-rank test (zeros dropped).

    The null distribution of T+ (sum of midranks of positive differences) over
    all 2^m equally likely sign assignments, by dynamic programming on doubled
    midranks; p = P(|T+ - E T+| >= |t_obs - E T+|). Returns 1.0 if all d are 0.
    """
    d = np.asarray(d, float)
    d = d[d != 0]
    if d.size == 0:
        return 1.0
    a = np.rint(2 * sps.rankdata(np.abs(d))).astype(int)  # midranks are multiples of 1/2
    counts = np.zeros(a.sum() + 1)
    counts[0] = 1.0
    for ai in a:
        counts[ai:] += counts[:-ai].copy()
    t = a[d > 0].sum()
    dev = np.abs(np.arange(counts.size) - a.sum() / 2)
    return float(counts[dev >= abs(t - a.sum() / 2) - 1e-9].sum() / counts.sum())


def _exact_p_rows(d: np.ndarray) -> np.ndarray:
    """`signed_rank_exact_p` of each row of ``d``, shape (rows,).

    p does not depend on the order of a row's values, and simulated integer ratings repeat
    the same sorted rows many times (2,000 datasets per sample size), so each distinct
    sorted row is evaluated once.
    """
    uniq, inverse = np.unique(np.sort(d, axis=1), axis=0, return_inverse=True)
    return np.array([signed_rank_exact_p(row) for row in uniq])[inverse.ravel()]


@dataclass(frozen=True)
class PowerResult(_Frame):
    """Power of the two-sided exact signed-rank test, knee 95 % vs 75 %, shape (n_rows,).

    ``n_required`` (scalar) is the smallest ``n_subjects`` with power >= the
    target for the first method (PO-model simulation), or -1 if none in the grid.
    """

    method: np.ndarray
    n_subjects: np.ndarray
    power: np.ndarray
    n_required: int
    statement: str


def _category_probs(thresholds: np.ndarray, eta: np.ndarray) -> np.ndarray:
    """PO category probabilities, shape eta.shape + (n_categories,)."""
    cdf = expit(np.asarray(thresholds)[None, :] - np.asarray(eta)[..., None])
    cdf = np.concatenate([np.zeros(cdf.shape[:-1] + (1,)), cdf, np.ones(cdf.shape[:-1] + (1,))], -1)
    return np.diff(cdf, axis=-1)


def power_knee_95_vs_75(responses: pd.DataFrame, fit: OrdinalFit, *, n_grid=range(4, 21),
                        n_sim: int = 2000, alpha: float = 0.05, target: float = 0.8,
                        rng: np.random.Generator | None = None) -> PowerResult:
    """Subjects needed to detect the knee 95 % vs 75 % difference (80 % power, alpha 0.05).

    Notes
    -----
    Method 1 ("PO simulation"): each simulated subject is athletic with the
    sample's proportion (2/10); knee ratings at 95 % and 75 % are drawn from the
    fitted PO model's category probabilities, independently given covariates
    (the PO fit has no subject effect, so within-subject correlation is
    ignored, which makes this conservative for a paired test). Method 2
    ("resample observed differences"): the ten observed paired differences are
    resampled with replacement. Each dataset is tested with
    :func:`signed_rank_exact_p`. Seeded with ``np.random.default_rng(0)`` by default.
    A floor holds for any method: with m non-zero differences the smallest
    attainable two-sided exact p is 2 / 2^m, so m >= 6 is needed at alpha = 0.05.
    """
    rng = np.random.default_rng(0) if rng is None else rng
    beta = dict(zip(fit.term, fit.coef, strict=True))
    p_ath = float((responses.drop_duplicates("subject")["group"] == "athletic").mean())
    knee = responses[responses["joint"] == "knee"].pivot(index="subject", columns="saddle_pct",
                                                         values="response")
    d_obs = (knee[95.0] - knee[75.0]).to_numpy(float)
    thr, cats = np.asarray(fit.thresholds), np.sort(responses["response"].unique())
    rows = []
    for n in n_grid:
        ath = rng.random((n_sim, n)) < p_ath
        base = beta["joint_knee"] + beta["athletic"] * ath
        u = rng.random((2, n_sim, n, 1))
        y95 = cats[(u[0] > np.cumsum(_category_probs(thr, base + beta["saddle_95"]), -1)).sum(-1)]
        y75 = cats[(u[1] > np.cumsum(_category_probs(thr, base), -1)).sum(-1)]
        boot = rng.choice(d_obs, size=(n_sim, n), replace=True)
        for name, d in (("PO simulation", y95 - y75), ("resample observed differences", boot)):
            pw = np.mean(_exact_p_rows(d) <= alpha)
            rows.append((name, n, pw))
    meth, ns, pws = (np.asarray(c) for c in zip(*rows, strict=True))
    ok = ns[(meth == "PO simulation") & (pws >= target)]
    n_req = int(ok.min()) if ok.size else -1
    statement = (f"Observed knee 95 % - 75 %: {int((d_obs > 0).sum())} of {d_obs.size} differences "
                 f"positive, median {np.median(d_obs):g}. Smallest n with power >= {target:g} at "
                 f"alpha {alpha:g} (two-sided exact signed-rank, PO simulation, {n_sim} datasets "
                 f"per n): {n_req if n_req > 0 else 'not reached in grid'}. The exact test "
                 "cannot reject with fewer than 6 non-zero differences (2/2^5 = 0.0625).")
    return PowerResult(method=meth, n_subjects=ns, power=pws, n_required=n_req,
                       statement=statement)

# ------------------------------------------------------------------ group comparison
def exact_label_permutation(values: np.ndarray, labels: np.ndarray) -> tuple[float, float, int]:
    """Exact two-sided permutation test of mean(labelled) - mean(unlabelled).

    Enumerates every way of choosing ``labels.sum()`` of the units as labelled.

    Returns
    -------
    observed, pvalue, n_relabelings
        p = fraction of relabelings with |stat| >= |observed| (1e-12 slack for
        float ties); the observed labelling is one of them.
    """
    values, labels = np.asarray(values, float), np.asarray(labels, bool)
    k = int(labels.sum())
    combos = np.array(list(itertools.combinations(range(values.size), k)))
    mask = np.zeros((len(combos), values.size), bool)
    mask[np.arange(len(combos))[:, None], combos] = True
    stat = (mask * values).sum(1) / k - (~mask * values).sum(1) / (values.size - k)
    obs = values[labels].mean() - values[~labels].mean()
    return float(obs), float(np.mean(np.abs(stat) >= abs(obs) - 1e-12)), len(combos)


@dataclass(frozen=True)
class GroupPermutationResult(_Frame):
    """Athletic vs non-athletic exact permutation tests, shape (n_rows,)."""

    scope: np.ndarray
    statistic: np.ndarray
    observed: np.ndarray
    pvalue: np.ndarray
    n_relabelings: np.ndarray
    min_attainable_p: np.ndarray
    method: np.ndarray
    statement: np.ndarray


GROUP_STATEMENT = (
    "Only two athletes (F, J): the smallest attainable two-sided p is 1/45, and any "
    "difference is confounded with everything else that distinguishes F and J (F is the "
    "heaviest subject, 98 kg; sex is not stated for either). Nothing can be concluded about "
    "athletes in general; the tables also differ in stated rpm (3.1-3.2 say 64 rpm, 3.4-3.6 "
    "state none).")


def group_permutation_test(responses: pd.DataFrame) -> GroupPermutationResult:
    """Exact permutation test (all C(10, 2) = 45 relabelings) of athletic vs non-athletic.

    Statistic: difference (athletic - non-athletic) in the mean over subjects of
    each subject's mean rating, over all heights and joints (``scope='all'``)
    and within each saddle height. Unadjusted for the four scopes.
    """
    rows = []
    for scope in ("all", *SADDLE_PCT):
        sub = responses if scope == "all" else responses[responses["saddle_pct"] == scope]
        per = sub.groupby("subject").agg(value=("response", "mean"), group=("group", "first"))
        obs, p, n = exact_label_permutation(per["value"].to_numpy(),
                                            (per["group"] == "athletic").to_numpy())
        rows.append((str(scope if scope == "all" else f"{scope:g}%"),
                     "mean(athletic) - mean(non_athletic) of per-subject mean rating",
                     obs, p, n, 1.0 / n,
                     f"exact permutation test, two-sided, all {n} relabelings; no multiplicity "
                     "correction", GROUP_STATEMENT))
    return GroupPermutationResult(*(np.asarray(c) for c in zip(*rows, strict=True)))
