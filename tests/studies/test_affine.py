"""The fused thesis average of an affine moment family equals the numpy expression bit for bit."""

import numpy as np
import pytest

from cyclimb.studies.affine import first_upward_crossings, mean_abs_affine, mean_abs_columns


@pytest.mark.parametrize("n_angles", [4, 7, 8, 13, 72, 128, 129, 360])
def test_mean_abs_affine_is_bit_identical_to_numpy(n_angles):
    rng = np.random.default_rng(0)
    M0 = rng.normal(scale=100.0, size=(20, n_angles))  # N m
    dM = rng.normal(size=(20, n_angles))
    coef = rng.uniform(-5.0, 5.0, 11)
    M0[3, 1] = np.nan  # an unreachable sample stays NaN
    ref = np.mean(np.abs(M0[:, None, :] + coef[None, :, None] * dM[:, None, :]), axis=-1)
    got = mean_abs_affine(M0, dM, coef)
    assert got.shape == (20, 11)
    np.testing.assert_array_equal(got, ref)  # exact: same products, same summation order


def test_mean_abs_affine_rejects_mismatched_shapes():
    with pytest.raises(ValueError, match="M0 and dM must be"):
        mean_abs_affine(np.zeros((2, 72)), np.zeros((3, 72)), [0.0])


@pytest.mark.parametrize("n_coef", [1, 3, 4, 126])
def test_mean_abs_affine_is_bit_identical_for_any_number_of_offsets(n_coef):
    """The offsets are evaluated side by side (vector lanes); each keeps numpy's order."""
    rng = np.random.default_rng(1)
    M0 = rng.normal(scale=100.0, size=(9, 72))
    dM = rng.normal(scale=1e-2, size=(9, 72))
    dM[2, 40] = np.nan  # NaN in the rate only: that sample's averages are NaN
    M0[5, 0] = -0.0
    coef = rng.uniform(-400.0, 1800.0, n_coef)
    ref = np.mean(np.abs(M0[:, None, :] + coef[None, :, None] * dM[:, None, :]), axis=-1)
    got = mean_abs_affine(M0, dM, coef)
    np.testing.assert_array_equal(got, ref)
    assert np.isnan(got[2]).all() and np.isfinite(np.delete(got, 2, axis=0)).all()


def _crossings_in_full(M0r, dMr, M0s, dMs, coef):
    """The first upward crossing from every average of the grid (numpy)."""
    ref = np.mean(np.abs(M0r[:, None, :] + coef[None, :, None] * dMr[:, None, :]), axis=-1)
    out = []
    for k in range(len(M0s)):
        avg = np.mean(np.abs(M0s[k][:, None, :] + coef[None, :, None] * dMs[k][:, None, :]),
                      axis=-1)
        d = avg - ref
        up = (d[:, :-1] < 0) & (d[:, 1:] >= 0)
        j = np.argmax(up, axis=1)
        has = up.any(axis=1)
        r = np.arange(len(d))
        jj = np.minimum(j + 1, d.shape[1] - 1)
        out.append((np.where(has, j, -1), np.where(has, d[r, j], 0.0),
                    np.where(has, d[r, jj], 0.0)))
    return out


@pytest.mark.parametrize("n_angles", [4, 8, 13, 72, 128, 129])
@pytest.mark.parametrize("seed", [2, 3])
def test_first_upward_crossings_are_those_of_the_full_grid_of_averages(n_angles, seed):
    """Families whose average crosses the reference's early, late, twice (the first
    counts), touches it, stays near it, never crosses, does not vary, or is NaN: the index
    and the two differences there are those of the full (n, C) averages, bit for bit."""
    rng = np.random.default_rng(seed)
    n, C = 60, 126
    coef = np.linspace(0.0, 1.0, C) ** 2 * 1.7e3  # (rad/s)^2 offsets, as the cadence grid
    M0r = rng.normal(scale=10.0, size=(n, n_angles))
    dMr = np.full((n, n_angles), 5e-3)
    M0s = np.stack([rng.normal(scale=2.0, size=(n, n_angles)) for _ in range(2)])
    dMs = np.stack([rng.uniform(0.0, 0.05, size=(n, 1)) * np.ones(n_angles) for _ in range(2)])
    M0s[0, 3, 0] = np.nan  # unreachable sample: no crossing
    dMr[7, 1] = np.nan
    M0s[1, 8:12] = M0r[8:12] + 1.0  # above the reference at every offset
    dMs[1, 8:12] = dMr[8:12]
    M0s[:, 12:16], dMs[:, 12:16] = M0r[12:16], dMr[12:16]  # equal to it: d = 0, no crossing
    M0s[:, 16:20] = M0r[16:20] * (1 + 1e-15)  # within rounding of it
    dMs[:, 16:20] = dMr[16:20]
    dMs[:, 20:24], dMr[20:24] = 0.0, 0.0  # averages that do not vary with the offset
    M0s[1, 30, 1], M0r[31, 2] = np.inf, np.inf  # infinite terms: every offset evaluated
    M0s[0, 24:30] = np.abs(M0r[24:30]) * 0.5  # below, then above (crossing in the grid)
    dMs[0, 24:30] = np.linspace(0.01, 0.5, 6)[:, None]
    first, d0, d1 = first_upward_crossings(M0r, dMr, M0s, dMs, coef)
    for k, (f, a, b) in enumerate(_crossings_in_full(M0r, dMr, M0s, dMs, coef)):
        np.testing.assert_array_equal(first[k], f)
        np.testing.assert_array_equal(d0[k], a)
        np.testing.assert_array_equal(d1[k], b)
    assert (first >= 0).sum() > 10 and (first == -1).sum() >= 10
    assert len(np.unique(first[first >= 0])) > 5  # crossings spread over the grid


def test_first_upward_crossings_with_one_offset_find_none():
    M = np.ones((3, 72))
    first, _, _ = first_upward_crossings(M, M, M[None] * 0, M[None], [0.5])
    assert (first == -1).all()


@pytest.mark.parametrize("n_angles", [4, 8, 13, 72, 128, 129])
def test_mean_abs_columns_is_numpy_s_average_of_those_columns_bit_for_bit(n_angles):
    rng = np.random.default_rng(4)
    M = rng.normal(scale=50.0, size=(3, 10, 9, n_angles))
    M[1, 2, 3] = np.nan  # an unreachable condition
    M[0, 3, 0, 0] = -0.0
    cols = [0, 3, 8, 3, 5]  # any order, repeats allowed
    ref = np.mean(np.abs(M[:, :, cols]), axis=-1)
    got = mean_abs_columns(M[:, :, :], cols)
    np.testing.assert_array_equal(got, ref)
    assert np.isnan(got[1, 2, [1, 3]]).all() and np.isfinite(got[0]).all()
    with pytest.raises(ValueError, match="cols indices below k"):
        mean_abs_columns(M, [9])
