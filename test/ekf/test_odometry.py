"""ekf.odometry: the plate's twist in its own frame (O1) and its covariance by first-order
propagation (O2), against a finite-difference Jacobian and a Monte Carlo sample."""
from __future__ import annotations

import math

import numpy as np
import pytest

from tplatform_estimation.ekf.covariance import UNOBSERVED_VARIANCE, ros_twist_covariance
from tplatform_estimation.ekf.odometry import body_twist, ros_body_twist_covariance

IDX = (0, 1, 5)        # v_x, v_y, w_z in the ROS 6x6


def twist_of(x: np.ndarray) -> np.ndarray:
    out = np.empty(3)
    body_twist(x[:3], x[3:], out)
    return out


def random_covariance(rng, scale) -> np.ndarray:
    a = rng.normal(size=(6, 6)) * np.asarray(scale)[:, None]
    return a @ a.T + np.diag(np.asarray(scale) ** 2) * 1e-3


def test_body_twist_rotates_into_the_plate_axes():
    # plate turned by +90 deg: its x' axis is the base's +y, so base +x motion is -y'
    assert twist_of(np.array([0.0, 0.0, math.pi / 2, 1.0, 0.0, 0.3])) == pytest.approx(
        [0.0, -1.0, 0.3], abs=1e-15)
    # moving along its own x' axis: v' = (speed, 0) whatever alpha
    a = 0.52
    v = twist_of(np.array([0.01, -0.003, a, 2.0 * math.cos(a), 2.0 * math.sin(a), -1.0]))
    assert v == pytest.approx([2.0, 0.0, -1.0], abs=1e-15)
    # a rotation keeps the speed
    x = np.array([0.0, 0.0, -0.7, 0.03, -0.04, 0.0])
    assert np.hypot(*twist_of(x)[:2]) == pytest.approx(0.05, rel=1e-14)


def test_covariance_is_J_C_JT_with_the_alpha_column():
    rng = np.random.default_rng(4)
    x = np.array([-0.012, -0.003, 0.52, 0.02, -0.01, 0.8])
    C = random_covariance(rng, [1e-4, 1e-5, 1e-2, 1e-2, 1e-3, 1e-1])
    J = np.empty((3, 6))                              # central differences of (O1)
    for j in range(6):
        h = 1e-6 * max(1.0, abs(x[j]))
        e = np.zeros(6)
        e[j] = h
        J[:, j] = (twist_of(x + e) - twist_of(x - e)) / (2 * h)
    want = J @ C @ J.T
    out = np.empty(36)
    ros_body_twist_covariance(x[:3], x[3:], C, out)
    ros6 = out.reshape(6, 6)
    np.testing.assert_allclose(ros6[np.ix_(IDX, IDX)], want, rtol=1e-8, atol=1e-20)
    np.testing.assert_array_equal(ros6, ros6.T)
    assert [ros6[k, k] for k in (2, 3, 4)] == [UNOBSERVED_VARIANCE] * 3
    mask = np.ones((6, 6), bool)
    mask[np.ix_(IDX, IDX)] = False
    mask[[2, 3, 4], [2, 3, 4]] = False
    assert not ros6[mask].any()
    # alpha's variance matters only through the velocity: at rest it drops out, and at
    # alpha = 0 the covariance is that of the base-frame twist
    rest = np.empty(36)
    ros_body_twist_covariance(np.array([0.0, 0.0, 0.0]), np.zeros(3), C, rest)
    base = np.empty(36)
    ros_twist_covariance(C, base)
    np.testing.assert_allclose(rest, base, rtol=1e-15, atol=0.0)


def test_covariance_matches_a_monte_carlo_sample():
    rng = np.random.default_rng(11)
    x = np.array([0.0, 0.0, 0.4, 0.05, 0.02, 0.5])
    C = random_covariance(rng, [1e-4, 1e-4, 1e-3, 1e-3, 1e-3, 1e-2])   # small: linear regime
    samples = rng.multivariate_normal(x, C, size=20_000)
    twists = np.array([twist_of(s) for s in samples])
    out = np.empty(36)
    ros_body_twist_covariance(x[:3], x[3:], C, out)
    sigma = out.reshape(6, 6)[np.ix_(IDX, IDX)]
    np.testing.assert_allclose(np.cov(twists.T), sigma, rtol=0.05, atol=1e-3 * sigma.max())
