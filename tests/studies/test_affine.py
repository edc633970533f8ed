"""The fused thesis average of an affine moment family equals the numpy expression bit for bit."""

import numpy as np
import pytest

from cyclimb.studies.affine import mean_abs_affine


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
