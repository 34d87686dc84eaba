"""Step 2: the kinematic fit of (2)-(3) recovers a, b, v, w from noisy camera data."""
from __future__ import annotations

import numpy as np
import pytest

from tplatform_estimation.calibration.kinematics import (KinematicsOfLcr, fit_kinematics,
                                                         lengths_and_jacobian, shift_for_b_top)
from tplatform_core.model import l_DE

LENGTH_SIGMA = 30e-6


def random_poses(n: int, seed: int) -> np.ndarray:
    """Poses spanning the paper's calibration range: q_x +-10 mm, q_y -3..0 mm, alpha -15..25 deg."""
    rng = np.random.default_rng(seed)
    return np.stack([rng.uniform(-10e-3, 10e-3, n), rng.uniform(-3e-3, 0.0, n),
                     np.radians(rng.uniform(-15.0, 25.0, n))], axis=1)


def model_lengths(params, q: np.ndarray) -> np.ndarray:
    p = params.to_array()
    out = np.empty((q.shape[0], 2))
    buf = np.empty(2)
    for k in range(q.shape[0]):
        l_DE(np.ascontiguousarray(q[k]), p, buf)
        out[k] = buf
    return out


def test_lengths_match_the_model_kernel_and_jacobian_matches_finite_differences(truth):
    q = random_poses(50, 1)
    ref = model_lengths(truth, q)
    for j in range(2):
        th = np.array([truth.a[j], truth.b[j], truth.v[j], truth.w[j]])
        l, jac = lengths_and_jacobian(th, j, q, truth.l_b, truth.b_top, truth.l_cr[j])
        np.testing.assert_allclose(l, ref[:, j], rtol=0, atol=1e-15)
        for k in range(4):
            d = np.zeros(4)
            d[k] = 1e-7
            fd = (lengths_and_jacobian(th + d, j, q, truth.l_b, truth.b_top)[0]
                  - lengths_and_jacobian(th - d, j, q, truth.l_b, truth.b_top)[0]) / 2e-7
            np.testing.assert_allclose(jac[:, k], fd, rtol=1e-6, atol=1e-9)


def test_fit_recovers_the_geometry_from_noisy_camera_data(appendix, truth):
    """l_cr = 0 in the truth too (step 2's assumption), appendix start: a, b, v, w within
    0.1 mm (and within 5 standard errors); residual RMS at the camera noise."""
    truth0 = truth.replace(l_cr=(0.0, 0.0))
    q = random_poses(1500, 2)
    rng = np.random.default_rng(3)
    l = model_lengths(truth0, q) + LENGTH_SIGMA * rng.standard_normal((q.shape[0], 2))
    q_noisy = q + np.array([20e-6, 20e-6, 1.5e-3]) * rng.standard_normal(q.shape)
    fit = fit_kinematics(q_noisy, l, appendix.replace(b_top=truth.b_top))
    true_theta = np.array([[truth.a[j], truth.b[j], truth.v[j], truth.w[j]] for j in range(2)])
    err = np.abs(fit.theta - true_theta)
    assert np.all(err < 0.1e-3), err
    assert np.all(err < 5.0 * fit.std_error + 5e-6), (err, fit.std_error)
    assert np.all(fit.residual_rms < 1.5 * np.hypot(LENGTH_SIGMA, 20e-6)), fit.residual_rms


def test_b_top_shift_leaves_the_lengths_unchanged(truth):
    q = random_poses(30, 4)
    for j in range(2):
        th = np.array([truth.a[j], truth.b[j], truth.v[j], truth.w[j]])
        l0, _ = lengths_and_jacobian(th, j, q, truth.l_b, truth.b_top)
        th2 = shift_for_b_top(th, truth.b_top, truth.b_top + 1.7e-3)
        l1, _ = lengths_and_jacobian(th2, j, q, truth.l_b, truth.b_top + 1.7e-3)
        np.testing.assert_allclose(l1, l0, rtol=0, atol=1e-15)


def test_kinematics_of_l_cr_keeps_matching_the_camera(appendix, truth):
    """Refit at any l_cr in [0, 6 mm] keeps the length residual within a few camera noise
    levels (l_cr is nearly invisible to the camera, as the paper says: a, b, v, w absorb
    it); at the true l_cr the true geometry comes back."""
    q = random_poses(1500, 5)
    rng = np.random.default_rng(6)
    l = model_lengths(truth, q) + LENGTH_SIGMA * rng.standard_normal((q.shape[0], 2))
    start = appendix.replace(b_top=truth.b_top)
    base = fit_kinematics(q, l, start)
    kin = KinematicsOfLcr(q, l, start, base)
    assert np.all(kin.rms < 3.0 * LENGTH_SIGMA)
    assert np.all(kin.rms.min(axis=0) < 1.2 * LENGTH_SIGMA)
    th = kin.theta(truth.l_cr, truth.b_top)
    true_theta = np.array([[truth.a[j], truth.b[j], truth.v[j], truth.w[j]] for j in range(2)])
    assert np.all(np.abs(th - true_theta) < 0.15e-3), th - true_theta


def test_too_few_frames_is_an_error(appendix):
    q = random_poses(5, 7)
    with pytest.raises(ValueError, match='usable camera frames'):
        fit_kinematics(q, model_lengths(appendix, q), appendix)
