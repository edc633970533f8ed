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

import functools
import itertools
import warnings
from dataclasses import dataclass

import numpy as np
import pandas as pd
from scipy.special import expit
from statsmodels.discrete.discrete_model import Logit
from statsmodels.miscmodels.ordinal_model import OrderedModel
from statsmodels.tools.tools import add_constant

from cyclimb.evidence.subject_data import SADDLE_PCT
from cyclimb.evidence.tidy import TidyResult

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


# ------------------------------------------------------------------ fit diagnostics
def separation_direction(X: np.ndarray, y: np.ndarray) -> np.ndarray | None:
    """A slope direction along which a cumulative (or binary) logit's likelihood keeps
    rising, or None if there is none.

    Solves the linear program: maximise sum over pairs (i, j) with y_i > y_j of
    (x_i - x_j) b subject to (x_i - x_j) b >= 0 for every such pair and -1 <= b <= 1
    (``scipy.optimize.linprog``, HiGHS). A positive optimum is quasi-complete separation:
    the maximum-likelihood estimate does not exist (the thresholds absorb the intercept, so
    a binary logit with an intercept is the case of two categories).

    Parameters
    ----------
    X : ndarray, shape (n, p)
        Design matrix without intercept.
    y : ndarray, shape (n,)
        Ordered responses.

    Returns
    -------
    ndarray of shape (p,), or None
    """
    from scipy.optimize import linprog

    X, y = np.asarray(X, float), np.asarray(y, float)
    i, j = np.nonzero(y[:, None] > y[None, :])
    if i.size == 0:
        return None
    D = np.unique(X[i] - X[j], axis=0)
    D = D[np.any(D != 0, axis=1)]
    if D.size == 0:
        return None
    res = linprog(-D.sum(axis=0), A_ub=-D, b_ub=np.zeros(len(D)),
                  bounds=[(-1.0, 1.0)] * X.shape[1], method="highs")
    if res.status != 0 or -res.fun <= 1e-9:
        return None
    return res.x


class _CumulativeLogit:
    """Firth-penalised log-likelihood of the cumulative logit on grouped responses.

    Parameters
    ----------
    patterns : ndarray, shape (m, p)
        Distinct covariate rows x_i.
    counts : ndarray, shape (m, K)
        Responses n_ic of each category c (columns) at each pattern (rows).

    Notes
    -----
    theta = (c_1 < ... < c_{K-1}, b); F_ik = expit(c_k - x_i b) with F_i0 = 0, F_iK = 1;
    pi_ic = F_ic - F_i,c-1. With a_ik the gradient of c_k - x_i b (the unit vector of c_k,
    then -x_i): dF_ik = f_ik a_ik and d2F_ik = f'_ik a_ik a_ik^T, where f = F (1 - F) and
    f' = f (1 - 2 F). So G_ic = d pi_ic = f_ic a_ic - f_i,c-1 a_i,c-1 and
    dG_ic = f'_ic a_ic a_ic^T - f'_i,c-1 a_i,c-1 a_i,c-1^T, which give the gradient of
    log det I and the observed information in closed form.
    """

    def __init__(self, patterns: np.ndarray, counts: np.ndarray):
        m, p = patterns.shape
        self.K = K = counts.shape[1]
        self.P = P = K - 1 + p
        self.patterns, self.counts = patterns, counts
        self.n = counts.sum(axis=1)[:, None]
        a = np.empty((m, K + 1, P))  # a_ik of each cut k = 0..K (the two ends have f = 0)
        a[:, :, :K - 1] = np.eye(K + 1)[:, 1:K]
        a[:, :, K - 1:] = -patterns[:, None, :]
        self.a, self.cut = a, a[:, 1:K]  # the interior cuts' a_ik
        self.cut_outer = (a[:, 1:K, :, None] * a[:, 1:K, None, :]).reshape(-1, P * P)

    def terms(self, theta: np.ndarray) -> tuple:
        """Penalised log-likelihood, modified score, expected and observed information.

        Returns
        -------
        value : float
            l(theta) + 0.5 log det I(theta), l = sum n_ic log pi_ic (pi floored at 1e-300);
            -inf where I is not positive definite (then the other three are None).
        score : ndarray, shape (P,)
            Its gradient dl/dtheta + 0.5 tr(I^-1 dI/dtheta) (Firth 1993, Eq. 4).
        info : ndarray, shape (P, P)
            Expected Fisher information I = sum_i n_i sum_c G_ic G_ic^T / pi_ic.
        observed : ndarray, shape (P, P)
            Observed information of l: -d2l/dtheta2.
        """
        K, P, a = self.K, self.P, self.a
        F = np.zeros((len(a), K + 1))
        F[:, K] = 1.0
        F[:, 1:K] = expit(theta[:K - 1] - (self.patterns @ theta[K - 1:])[:, None])
        f = F * (1 - F)
        fp = f * (1 - 2 * F)
        pi = np.maximum(F[:, 1:] - F[:, :-1], 1e-300)
        dF = f[:, :, None] * a
        G = (dF[:, 1:] - dF[:, :-1]).reshape(-1, P)  # rows (i, c)
        wp = (self.n / pi).reshape(-1)
        info = (G * wp[:, None]).T @ G
        lam, V = np.linalg.eigh(info)
        if not lam[0] > 0:
            return -np.inf, None, None, None
        inv = (V / lam) @ V.T
        value = float((self.counts * np.log(pi)).sum() + 0.5 * np.log(lam).sum())
        u = G @ inv  # I^-1 G_ic
        q = (u * G).sum(axis=1)
        # 0.5 tr(I^-1 dI/dtheta) = sum_ic n_i / pi_ic (u_ic . dG_ic - q_ic G_ic / 2 pi_ic),
        # u_ic . dG_ic = f'_c (u_ic . a_c) a_c - f'_c-1 (u_ic . a_c-1) a_c-1: at cut k the
        # categories c = k (below) and c = k + 1 (above)
        u3, wp2, cut = u.reshape(-1, K, P), wp.reshape(-1, K), self.cut
        below = wp2[:, :K - 1] * (u3[:, :K - 1] * cut).sum(axis=2)
        above = wp2[:, 1:] * (u3[:, 1:] * cut).sum(axis=2)
        pi1 = pi.reshape(-1)
        r = self.counts.reshape(-1) / pi1
        score = (r - 0.5 * wp * q / pi1) @ G
        score += (fp[:, 1:K] * (below - above)).reshape(-1) @ cut.reshape(-1, P)
        # -d2l = sum_ic n_ic (G G^T / pi^2 - dG_ic / pi)
        r2 = r.reshape(-1, K)
        observed = (G * (r / pi1)[:, None]).T @ G
        observed -= ((fp[:, 1:K] * (r2[:, :K - 1] - r2[:, 1:])).reshape(-1)
                     @ self.cut_outer).reshape(P, P)
        return value, score, info, observed


def firth_cumulative_logit(X: np.ndarray, y: np.ndarray | None,
                           start: np.ndarray | None = None, *,
                           counts: np.ndarray | None = None,
                           start_thresholds: np.ndarray | None = None,
                           ) -> tuple[np.ndarray, np.ndarray, bool]:
    """Firth-penalised cumulative-logit (proportional-odds) fit.

    Maximises l(theta) + 0.5 log det I(theta) (Firth 1993; the Jeffreys-prior penalty),
    with the model P(y <= j) = expit(c_j - x b) of :func:`fit_proportional_odds`. The
    penalty keeps the estimates finite under separation. For a binary response and one
    dummy (a 2 x 2 table) the estimate of b is the log odds ratio with 0.5 added to every
    cell.

    Parameters
    ----------
    X : ndarray, shape (n, p)
        Design without intercept; columns must not be constant.
    y : ndarray, shape (n,), or None
        Ordered responses; the categories are the distinct values present.
    start : ndarray, shape (p,), optional
        Starting slopes (default 0); the thresholds start at the empirical cumulative logits.
    counts : ndarray, shape (n, K), optional
        In place of ``y``: the responses of each category (columns, every one occurring)
        at each row of ``X`` (distinct rows).
    start_thresholds : ndarray, shape (K - 1,), optional
        Starting thresholds (increasing) in place of the empirical cumulative logits.

    Returns
    -------
    thresholds : ndarray, shape (K - 1,)
    slopes : ndarray, shape (p,)
    converged : bool
        The estimate is finite and the largest component of the penalised log-likelihood's
        gradient in the coordinates (c_1, log threshold gaps, b) is at most
        :data:`FIRTH_GTOL`.

    Notes
    -----
    Quasi-Newton steps on the modified score (:class:`_CumulativeLogit`: gradient and
    information in closed form) with the observed information of l (the penalty's
    curvature left out), or Fisher scoring (the expected information) where the observed
    one is not positive definite. Each step is shortened to at most
    :data:`FIRTH_MAX_STEP` in every parameter and then halved until the thresholds stay
    ordered and the penalised log-likelihood does not fall. It stops when the gradient is
    below 1e-10 or no step helps, after at most :data:`FIRTH_MAXITER` steps.
    """
    X = np.asarray(X, float)
    if counts is None:
        cats, yi = np.unique(np.asarray(y), return_inverse=True)
        # Rows with equal covariates share their probabilities: fit on the distinct patterns.
        X, pat = np.unique(X, axis=0, return_inverse=True)
        counts = np.zeros((len(X), cats.size))
        np.add.at(counts, (pat.ravel(), yi.ravel()), 1.0)
    counts = np.asarray(counts, float)
    K = counts.shape[1]
    if start_thresholds is None:
        cum = np.cumsum(counts.sum(axis=0))[:-1] / counts.sum()
        c0 = np.log(cum / (1 - cum))
        c0 = c0[0] + np.concatenate([[0.0], np.cumsum(np.maximum(np.diff(c0), 1e-3))])
    else:
        c0 = np.asarray(start_thresholds, float)
    theta = np.concatenate([c0, np.zeros(X.shape[1]) if start is None
                            else np.asarray(start, float)])
    with np.errstate(over="ignore", under="ignore", divide="ignore", invalid="ignore"):
        theta, grad = _maximise(_CumulativeLogit(X, counts), theta)
    if grad is None:
        return theta[:K - 1], theta[K - 1:], False
    # d theta / d (log gap j) is gap j for c_j+1 .. c_K-1: the gradient in (c_1, log gaps, b)
    g_thr = np.cumsum(grad[:K - 1][::-1])[::-1]
    g_z = np.concatenate([g_thr[:1], g_thr[1:] * np.diff(theta[:K - 1]), grad[K - 1:]])
    ok = bool(np.all(np.isfinite(theta)) and np.max(np.abs(g_z)) <= FIRTH_GTOL)
    return theta[:K - 1], theta[K - 1:], ok


#: Convergence of :func:`firth_cumulative_logit`: largest gradient component allowed.
FIRTH_GTOL = 1e-6
#: Most steps of :func:`firth_cumulative_logit`.
FIRTH_MAXITER = 200
#: Largest change of any parameter in one step of :func:`firth_cumulative_logit` (logits):
#: a longer Newton step from far away tends to land where the information underflows.
FIRTH_MAX_STEP = 5.0


def _maximise(model: _CumulativeLogit, theta: np.ndarray) -> tuple[np.ndarray, np.ndarray | None]:
    """Maximise the penalised log-likelihood from ``theta``: (estimate, modified score).

    The score is None where the information is singular at the start.
    """
    K = model.K
    value, grad, info, observed = model.terms(theta)
    if grad is None:
        return theta, None
    for _ in range(FIRTH_MAXITER):
        if np.max(np.abs(grad)) <= 1e-10:
            break
        try:
            np.linalg.cholesky(observed)  # raises unless positive definite
            step = np.linalg.solve(observed, grad)  # Newton
        except np.linalg.LinAlgError:
            step = np.linalg.solve(info, grad)  # Fisher scoring
        step *= min(1.0, FIRTH_MAX_STEP / np.max(np.abs(step)))
        t = 1.0
        for _ in range(40):
            cand = theta + t * step
            if np.all(np.diff(cand[:K - 1]) > 0):
                v, g, i, o = model.terms(cand)
                if g is not None and v >= value - 1e-12 * abs(value):
                    break
            t *= 0.5
        else:
            break  # no step keeps the thresholds ordered and the objective up
        theta, value, grad, info, observed = cand, v, g, i, o
    return theta, grad


@dataclass(frozen=True)
class OrdinalFit(TidyResult):
    """Proportional-odds fit; array fields have shape (n_terms,), the rest are scalars.

    Maximum likelihood (``coef``, ``se_model``, ``odds_ratio``) with its diagnostics
    (``converged`` from statsmodels' ``mle_retvals``, ``hessian_condition``, ``separated``
    from :func:`separation_direction`, ``flags``), and the Firth-penalised odds ratios
    with subject-bootstrap percentile intervals that replace a p-value (``n_bootstrap``
    resamples drawn, ``n_bootstrap_used`` of them estimable per term). ``pvalue`` is
    NaN by rule (``pvalue_note`` says why; data/subject_responses.README.md).
    """

    term: np.ndarray
    coef: np.ndarray
    se_model: np.ndarray
    odds_ratio: np.ndarray
    coef_firth: np.ndarray
    odds_ratio_firth: np.ndarray
    odds_ratio_firth_low: np.ndarray
    odds_ratio_firth_high: np.ndarray
    n_bootstrap_used: np.ndarray
    pvalue: np.ndarray
    converged: bool
    hessian_condition: float
    separated: bool
    llf: float
    n_obs: int
    n_clusters: int
    n_bootstrap: int
    flags: str
    pvalue_note: str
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


#: Condition number of the negative log-likelihood Hessian above which a fit is flagged.
MAX_HESSIAN_CONDITION = 1e8

PVALUE_NOTE = (
    "not reported by rule: Wald z from ten subject clusters (cluster-robust errors need tens "
    "of clusters) or from model errors that treat a subject's nine ratings as independent; "
    "see the Firth odds ratios and their subject-bootstrap intervals, and the exact "
    "Friedman and Wilcoxon tests")


def hessian_condition(model, params: np.ndarray) -> float:
    """Condition number of the negative log-likelihood Hessian; inf if not positive definite."""
    ev = np.linalg.eigvalsh(-np.asarray(model.hessian(params), float))
    return float(ev.max() / ev.min()) if ev.min() > 0 else float("inf")


def bootstrap_firth_estimates(responses: pd.DataFrame, *, n_boot: int = 999,
                              seed: int = 0) -> np.ndarray:
    """Firth slopes of each subject-bootstrap resample, shape (n_boot, n_terms).

    The subjects are resampled with replacement (``np.random.default_rng(seed)``, one
    ``choice`` of all subjects per resample); each resample is refitted by
    :func:`firth_cumulative_logit` from the full sample's slopes (and thresholds, where
    every response category was drawn). NaN where a term's column is constant in the
    resample (e.g. no athlete drawn: not estimable there) and in every term of a resample
    whose fit does not converge.
    """
    rng = np.random.default_rng(seed)
    subjects = responses["subject"].unique()
    est = np.full((n_boot, len(TERMS)), np.nan)
    X0, y0 = design(responses).to_numpy(), responses["response"].to_numpy()
    thr_full, full, _ = firth_cumulative_logit(X0, y0)
    # A resample's fit needs only its count of each response at each covariate pattern:
    # the sum of the drawn subjects' counts.
    patterns, pat = np.unique(X0, axis=0, return_inverse=True)
    _, yi = np.unique(y0, return_inverse=True)
    position = {s: i for i, s in enumerate(subjects)}
    per_subject = np.zeros((subjects.size, len(patterns), yi.max() + 1))
    np.add.at(per_subject, (responses["subject"].map(position).to_numpy(), pat.ravel(),
                            yi.ravel()), 1.0)
    for b in range(n_boot):
        draw = [position[s] for s in rng.choice(subjects, subjects.size)]
        counts = per_subject[draw].sum(axis=0)
        rows, cats = counts.sum(axis=1) > 0, counts.sum(axis=0) > 0
        X = patterns[rows]
        keep = np.ptp(X, axis=0) > 0
        _, slopes, ok = firth_cumulative_logit(
            X[:, keep], None, start=full[keep], counts=counts[rows][:, cats],
            start_thresholds=thr_full if cats.all() else None)
        if ok:
            est[b, keep] = slopes
    return est


def bootstrap_firth(responses: pd.DataFrame, *, n_boot: int = 999, seed: int = 0,
                    conf_level: float = 0.95) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Subject-level bootstrap of the Firth odds ratios: percentile interval per term.

    From the resamples of :func:`bootstrap_firth_estimates`; a term is left out of a
    resample where it is not estimable there or the fit does not converge.

    Returns
    -------
    low, high : ndarray, shape (n_terms,)
        Percentile interval of the odds ratio.
    n_used : ndarray of int, shape (n_terms,)
        Resamples that gave the term an estimate.
    """
    est = bootstrap_firth_estimates(responses, n_boot=n_boot, seed=seed)
    a = (1 - conf_level) / 2
    low = np.array([np.exp(np.quantile(c[~np.isnan(c)], a)) for c in est.T])
    high = np.array([np.exp(np.quantile(c[~np.isnan(c)], 1 - a)) for c in est.T])
    return low, high, (~np.isnan(est)).sum(axis=0)


def fit_proportional_odds(responses: pd.DataFrame, *, n_boot: int = 999,
                          seed: int = 0) -> OrdinalFit:
    """Fit the cumulative-logit PO model: response ~ saddle height + joint + group.

    Notes
    -----
    Maximum likelihood: statsmodels ``OrderedModel(distr='logit')`` by BFGS, with the
    diagnostics of data/subject_responses.README.md (rule 3): ``mle_retvals['converged']``
    and convergence warnings, the Hessian's condition number, the separation linear
    program and the size of the coefficients. No p-value is reported (rule 4). Firth-
    penalised odds ratios (:func:`firth_cumulative_logit`) with subject-bootstrap
    percentile intervals (:func:`bootstrap_firth`, ``n_boot`` resamples, ``seed``) replace
    it. The 90 rows are not independent (9 per subject); no random effect is fitted
    because statsmodels has no mixed ordinal model.
    """
    X = design(responses)
    y = pd.Series(pd.Categorical(responses["response"], ordered=True), index=responses.index)
    groups = pd.factorize(responses["subject"])[0]
    mod = OrderedModel(y, X, distr="logit")
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        res = mod.fit(method="bfgs", maxiter=5000, disp=False)
    k = len(TERMS)
    coef, se = res.params.to_numpy()[:k], res.bse.to_numpy()[:k]
    converged = bool(res.mle_retvals["converged"])
    cond = hessian_condition(mod, res.params.to_numpy())
    sep = separation_direction(X.to_numpy(), responses["response"].to_numpy())
    extra = ((f"Hessian condition {cond:.3g} > {MAX_HESSIAN_CONDITION:g}",)
             if cond > MAX_HESSIAN_CONDITION else ())
    if sep is not None:
        extra += ("separation: the likelihood rises along slopes "
                  + ", ".join(f"{t} {v:+.2g}" for t, v in zip(TERMS, sep, strict=True)
                              if abs(v) > 1e-9),)
    thr_f, coef_f, ok_f = firth_cumulative_logit(X.to_numpy(), responses["response"].to_numpy())
    if not ok_f:
        extra += ("Firth fit did not converge",)
    low, high, used = bootstrap_firth(responses, n_boot=n_boot, seed=seed)
    return OrdinalFit(
        term=np.asarray(TERMS), coef=coef, se_model=se, odds_ratio=np.exp(coef),
        coef_firth=coef_f, odds_ratio_firth=np.exp(coef_f), odds_ratio_firth_low=low,
        odds_ratio_firth_high=high, n_bootstrap_used=used, pvalue=np.full(k, np.nan),
        converged=converged, hessian_condition=cond, separated=sep is not None,
        llf=float(res.llf), n_obs=int(res.nobs), n_clusters=int(groups.max() + 1),
        n_bootstrap=int(n_boot),
        flags=_flags(coef, se, converged, caught, extra), pvalue_note=PVALUE_NOTE,
        method="cumulative-logit proportional odds: maximum likelihood (statsmodels "
               "OrderedModel, BFGS) with diagnostics; odds ratios Firth-penalised, 95 % "
               f"percentile intervals from {n_boot} subject-bootstrap resamples (seed {seed})",
        thresholds=tuple(thr_f))


@dataclass(frozen=True)
class POCheck(TidyResult):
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
    statsmodels' ``Logit`` of 1[response > j] on a constant plus ``TERMS``,
    j = 1..4, each checked for separation by :func:`separation_direction`. Coefficients
    only: no p-value is computed from these fits. A formal Brant-type test is not
    attempted: it needs the binary fits, which separate here. If no cut-point fit is
    usable, the verdict says that proportional odds cannot be checked with these data.
    """
    X = add_constant(design(responses))
    rows, n_ok = [], 0
    for j in range(1, int(responses["response"].max())):
        yb = (responses["response"] > j).astype(float)
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            err: tuple[str, ...] = ()
            try:
                r = Logit(yb, X).fit(disp=False, maxiter=200)
                b, s, conv = r.params.to_numpy()[1:], r.bse.to_numpy()[1:], r.mle_retvals[
                    "converged"]
            except Exception as exc:  # statsmodels raises on exact separation in some versions
                b = s = np.full(len(TERMS), np.nan)
                conv, err = False, (type(exc).__name__,)
        if separation_direction(X.to_numpy()[:, 1:], yb.to_numpy()) is not None:
            err += ("separation (linear program)",)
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
    return _signed_rank_p(*_signed_rank_key(np.asarray(d, float).tolist()))


def signed_rank_exact(d: np.ndarray) -> tuple[float, float]:
    """Wilcoxon signed-rank statistic min(T+, T-) (midranks, zeros dropped) and the
    two-sided exact conditional p of :func:`signed_rank_exact_p`.

    The p equals that of the full enumeration of the 2^n sign flips of all n differences
    (zeros included; each non-zero sign pattern occurs 2^zeros times), and both are
    multiples of 2^-n, so it is the same float.
    """
    a, t = _signed_rank_key(np.asarray(d, float).tolist())
    return min(t, sum(a) - t) / 2, _signed_rank_p(a, t)


def _signed_rank_key(d: list) -> tuple[tuple[int, ...], int]:
    """Doubled midranks of the non-zero |d| (ascending) and the doubled T+ of ``d``.

    A tie group at sorted positions s+1..s+c has midrank s + (c + 1) / 2.
    """
    nz = sorted((v for v in d if v != 0), key=abs)
    a, t, s = [], 0, 0
    while s < len(nz):
        c = 1
        while s + c < len(nz) and abs(nz[s + c]) == abs(nz[s]):
            c += 1
        a += [2 * s + c + 1] * c
        t += (2 * s + c + 1) * sum(v > 0 for v in nz[s:s + c])
        s += c
    return tuple(a), t


@functools.lru_cache(maxsize=65536)
def _signed_rank_p(a: tuple[int, ...], t: int) -> float:
    """p of :func:`signed_rank_exact_p` for doubled midranks ``a`` and doubled T+ ``t``."""
    if not a:
        return 1.0
    counts = _signed_rank_null(a)
    dev = np.abs(np.arange(counts.size) - sum(a) / 2)
    return float(counts[dev >= abs(t - sum(a) / 2) - 1e-9].sum() / counts.sum())


@functools.lru_cache(maxsize=4096)
def _signed_rank_null(a: tuple[int, ...]) -> np.ndarray:
    """Number of the 2^m sign assignments giving each doubled T+ = 0..sum(a), for the
    doubled midranks ``a`` (read-only)."""
    counts = np.zeros(sum(a) + 1)
    counts[0] = 1.0
    for ai in a:
        counts[ai:] += counts[:-ai].copy()
    counts.flags.writeable = False
    return counts


def _exact_p_rows(d: np.ndarray) -> np.ndarray:
    """`signed_rank_exact_p` of each row of ``d``, shape (rows,).

    p depends only on the doubled midranks of a row's non-zero |d| and its T+, and
    simulated integer ratings repeat them many times (2,000 datasets per sample size), so
    each distinct sorted row is ranked once and each (midranks, T+) evaluated once.
    """
    uniq, inverse = np.unique(np.sort(d, axis=1), axis=0, return_inverse=True)
    return np.array([_signed_rank_p(*_signed_rank_key(row))
                     for row in uniq.tolist()])[inverse.ravel()]


@dataclass(frozen=True)
class PowerResult(TidyResult):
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
    Firth-penalised PO model's category probabilities, independently given covariates
    (the PO fit has no subject effect, so within-subject correlation is
    ignored, which makes this conservative for a paired test). Method 2
    ("resample observed differences"): the ten observed paired differences are
    resampled with replacement. Each dataset is tested with
    :func:`signed_rank_exact_p`. Seeded with ``np.random.default_rng(0)`` by default.
    A floor holds for any method: with m non-zero differences the smallest
    attainable two-sided exact p is 2 / 2^m, so m >= 6 is needed at alpha = 0.05.
    """
    rng = np.random.default_rng(0) if rng is None else rng
    beta = dict(zip(fit.term, fit.coef_firth, strict=True))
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
class GroupPermutationResult(TidyResult):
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
