"""The Firth-penalised cumulative-logit fit and its subject bootstrap (Tables 3.1-3.6).

The closed-form gradient and informations are checked against finite differences, the
estimates against a plain reference (BFGS on finite-difference gradients of the same
penalised likelihood, the implementation the tables were first written with), and the
written intervals against the values of that implementation.
"""

import numpy as np
import pandas as pd
import pytest
from scipy.optimize import minimize
from scipy.special import expit

from cyclimb.evidence import stats_ordinal as co
from cyclimb.evidence.subject_data import load_responses
from cyclimb.io import data_dir

#: results/stats/ordinal_fit.csv as written at commit 0bf845f (BFGS on finite-difference
#: gradients, gtol 1e-6; 999 resamples, seed 0): coef_firth, odds_ratio_firth_low and _high
#: per term (TERMS order). That implementation left out resample 18 (its line search failed
#: at the first step from the full-sample slopes), so n_bootstrap_used was 998 (athletic 895).
WRITTEN_0BF845F = {
    "coef_firth": [4.697346933029722, 8.597877029806952, 2.3683545266307626,
                   3.0016283468687353, -2.365172205971697],
    "low": [62.070944203403386, 1352.8193972459892, 5.800013282271311, 11.133010005158688,
            0.003383070413649071],
    "high": [2168.3354394265793, 2662038.902162172, 81.48832649916442, 181.55659770878586,
             0.4965546832568762],
}


@pytest.fixture(scope="module")
def responses():
    d = data_dir()
    return load_responses(d / "subject_responses.csv",
                          sha256_path=d / "subject_responses.sha256")


def _grouped(X, y):
    patterns, pat = np.unique(np.asarray(X, float), axis=0, return_inverse=True)
    cats, yi = np.unique(y, return_inverse=True)
    counts = np.zeros((len(patterns), cats.size))
    np.add.at(counts, (pat.ravel(), yi.ravel()), 1.0)
    return patterns, counts


def _reference_fit(X, y, start=None):
    """Firth fit by BFGS on finite differences of the penalised log-likelihood (the
    implementation of 0bf845f): (thresholds, slopes, converged as it judged it)."""
    patterns, counts = _grouped(X, y)
    K, p = counts.shape[1], patterns.shape[1]
    n = counts.sum(axis=1)

    def unpack(z):
        return np.concatenate([z[0] + np.concatenate([[0.0], np.cumsum(np.exp(z[1:K - 1]))]),
                               z[K - 1:]])

    def objective(z):
        theta = unpack(z)
        c, b = theta[:K - 1], theta[K - 1:]
        F = np.concatenate([np.zeros((len(patterns), 1)),
                            expit(c[None, :] - (patterns @ b)[:, None]),
                            np.ones((len(patterns), 1))], axis=1)
        pi = np.maximum(np.diff(F, axis=1), 1e-300)
        f = F * (1 - F)  # I = sum_i n_i sum_c G G^T / pi, G = d pi_ic / d theta
        dF = np.concatenate([f[:, :, None] * np.eye(K + 1)[None, :, 1:K],
                             -f[:, :, None] * patterns[:, None, :]], axis=2)
        G = np.diff(dF, axis=1)
        info = np.einsum("nkp,nkq->pq", G * (n[:, None] / pi)[..., None], G)
        sign, logdet = np.linalg.slogdet(info)
        return np.inf if sign <= 0 else -(np.sum(counts * np.log(pi)) + 0.5 * logdet)

    cum = np.cumsum(counts.sum(axis=0))[:-1] / counts.sum()
    c0 = np.log(cum / (1 - cum))
    z0 = np.concatenate([[c0[0]], np.log(np.maximum(np.diff(c0), 1e-3)),
                         np.zeros(p) if start is None else start])
    with np.errstate(invalid="ignore", over="ignore"):
        res = minimize(objective, z0, method="BFGS", options={"gtol": 1e-6, "maxiter": 2000})
    theta = unpack(res.x)
    return theta[:K - 1], theta[K - 1:], bool(res.success or np.max(np.abs(res.jac)) < 1e-4)


def _thesis_model(responses):
    return co._CumulativeLogit(*_grouped(co.design(responses).to_numpy(),
                                         responses["response"].to_numpy()))


def _theta(rng, K=5, p=5):
    return np.concatenate([np.sort(rng.normal(1.0, 2.0, K - 1)), rng.normal(0.0, 2.0, p)])


def test_modified_score_is_the_gradient_of_the_penalised_loglik(responses):
    model, rng = _thesis_model(responses), np.random.default_rng(1)
    for _ in range(5):
        theta = _theta(rng)
        _, score, _, _ = model.terms(theta)
        h = 1e-6 * np.eye(theta.size)
        fd = np.array([(model.terms(theta + e)[0] - model.terms(theta - e)[0]) / 2e-6
                       for e in h])
        np.testing.assert_allclose(score, fd, rtol=1e-6, atol=1e-6 * np.abs(fd).max())


def test_observed_information_is_minus_the_hessian_of_the_loglik(responses):
    model, rng = _thesis_model(responses), np.random.default_rng(2)

    def loglik(theta):  # the penalised value less its penalty 0.5 log det I
        value, _, info, _ = model.terms(theta)
        return value - 0.5 * np.linalg.slogdet(info)[1]

    theta = _theta(rng)
    h = 1e-4 * np.eye(theta.size)
    hess = np.array([[(loglik(theta + a + b) - loglik(theta + a - b) - loglik(theta - a + b)
                       + loglik(theta - a - b)) / 4e-8 for b in h] for a in h])
    observed = model.terms(theta)[3]
    np.testing.assert_allclose(observed, -hess, atol=1e-5 * np.abs(observed).max())


def test_expected_information_is_the_observed_one_at_expected_counts(responses):
    # E[-d2l] = I: with each pattern's counts replaced by n_i pi_ic the observed
    # information is the expected one (the second-derivative term sums to 0 over c).
    model, rng = _thesis_model(responses), np.random.default_rng(3)
    theta = _theta(rng)
    F = np.concatenate([np.zeros((len(model.patterns), 1)),
                        expit(theta[:4] - (model.patterns @ theta[4:])[:, None]),
                        np.ones((len(model.patterns), 1))], axis=1)
    expected = co._CumulativeLogit(model.patterns, model.counts.sum(axis=1)[:, None]
                                   * np.diff(F, axis=1))
    _, _, info, observed = expected.terms(theta)
    np.testing.assert_allclose(observed, info, rtol=1e-9, atol=1e-12 * np.abs(info).max())


def test_fit_on_the_thesis_tables_matches_the_reference_and_the_written_values(responses):
    X, y = co.design(responses).to_numpy(), responses["response"].to_numpy()
    thr, slopes, ok = co.firth_cumulative_logit(X, y)
    thr_ref, slopes_ref, ok_ref = _reference_fit(X, y)
    assert ok and ok_ref
    # the reference stops at gradient 1e-6: its estimates are good to a few 1e-6
    np.testing.assert_allclose(slopes, slopes_ref, atol=1e-5)
    np.testing.assert_allclose(thr, thr_ref, atol=1e-5)
    np.testing.assert_allclose(slopes, WRITTEN_0BF845F["coef_firth"], atol=1e-5)
    model = co._CumulativeLogit(*_grouped(X, y))
    assert np.max(np.abs(model.terms(np.concatenate([thr, slopes]))[1])) < 1e-8
    # the optimum does not depend on where the steps start
    thr_w, slopes_w, ok_w = co.firth_cumulative_logit(X, y, start=np.full(5, 3.0),
                                                      start_thresholds=[-3.0, -1.0, 1.0, 3.0])
    assert ok_w
    np.testing.assert_allclose(np.r_[thr_w, slopes_w], np.r_[thr, slopes], atol=1e-8)


@pytest.mark.parametrize("cells", [(7, 3, 2, 8), (5, 0, 2, 6), (4, 4, 1, 9), (0, 6, 6, 0)])
def test_two_by_two_is_the_log_odds_ratio_with_half_added(cells):
    a, b, c, d = cells
    x = np.repeat([1.0, 1.0, 0.0, 0.0], [a, b, c, d])[:, None]
    y = np.repeat([2, 1, 2, 1], [a, b, c, d])
    _, slope, ok = co.firth_cumulative_logit(x, y)
    assert ok
    assert slope[0] == pytest.approx(np.log((a + .5) * (d + .5) / ((b + .5) * (c + .5))),
                                     abs=1e-9)


def _resample_rows(responses, n):
    """The rows of the first n resamples of seed 0, as bootstrap_firth_estimates draws them."""
    rng, subjects = np.random.default_rng(0), responses["subject"].unique()
    by = {s: g for s, g in responses.groupby("subject")}
    return [pd.concat([by[s] for s in rng.choice(subjects, subjects.size)], ignore_index=True)
            for _ in range(n)]


def test_bootstrap_resamples_equal_refits_on_their_rows(responses):
    est = co.bootstrap_firth_estimates(responses, n_boot=19)
    X0 = co.design(responses).to_numpy()
    thr, full, _ = co.firth_cumulative_logit(X0, responses["response"].to_numpy())
    for b, draw in enumerate(_resample_rows(responses, 19)):
        X = co.design(draw).to_numpy()
        keep = np.ptp(X, axis=0) > 0
        every = draw["response"].nunique() == responses["response"].nunique()
        _, slopes, ok = co.firth_cumulative_logit(X[:, keep], draw["response"].to_numpy(),
                                                  start=full[keep],
                                                  start_thresholds=thr if every else None)
        assert ok
        assert np.array_equal(est[b, keep], slopes)
        assert np.isnan(est[b, ~keep]).all()
        # and agree with the reference from a cold start (which converges on each)
        if b in (0, 1, 2, 18):
            _, ref, ok_ref = _reference_fit(X[:, keep], draw["response"].to_numpy())
            assert ok_ref
            np.testing.assert_allclose(slopes, ref, atol=1e-4)


def test_intervals_match_the_written_ones_but_for_the_resample_now_converged(responses):
    # The one change from 0bf845f beyond the reference's 1e-6 gradient tolerance: resample
    # 18 converges (its estimate is the reference's from a cold start, tested above) and
    # is used. Without it the intervals are the written ones.
    est = co.bootstrap_firth_estimates(responses, n_boot=999)
    assert list((~np.isnan(est)).sum(axis=0)) == [999, 999, 999, 999, 896]
    est[18] = np.nan
    for q, key in ((0.025, "low"), (0.975, "high")):
        got = np.exp([np.quantile(c[~np.isnan(c)], q) for c in est.T])
        np.testing.assert_allclose(got, WRITTEN_0BF845F[key], rtol=2e-5)


def test_a_fit_that_cannot_converge_says_so(monkeypatch):
    rng = np.random.default_rng(4)
    x = rng.integers(0, 2, (40, 1)).astype(float)
    y = rng.integers(1, 4, 40)
    # two equal columns: the information is singular everywhere
    assert co.firth_cumulative_logit(np.hstack([x, x]), y)[2] is False
    assert co.firth_cumulative_logit(x, y)[2] is True
    monkeypatch.setattr(co, "FIRTH_MAXITER", 1)  # one step from the start is not enough
    assert co.firth_cumulative_logit(x, y)[2] is False


def test_a_resample_that_does_not_converge_is_left_out(responses, monkeypatch):
    fit, calls = co.firth_cumulative_logit, []

    def failing_third(X, y, start=None, **kw):
        calls.append(1)
        thr, slopes, ok = fit(X, y, start, **kw)
        return thr, slopes, ok and len(calls) != 4  # the full-sample fit, then resample 2

    good = co.bootstrap_firth_estimates(responses, n_boot=10)
    monkeypatch.setattr(co, "firth_cumulative_logit", failing_third)
    est = co.bootstrap_firth_estimates(responses, n_boot=10)
    assert np.isnan(est[2]).all()
    np.testing.assert_array_equal(np.delete(est, 2, axis=0), np.delete(good, 2, axis=0))
    calls.clear()
    _, _, used = co.bootstrap_firth(responses, n_boot=10)
    assert list(used) == list((~np.isnan(good)).sum(axis=0) - ~np.isnan(good[2]))
