"""The published covariance (ekf/covariance.py): full rank for EKF2 and EKF3, the ROS 6x6
layouts, the scale, the NIS inflation, and that PoseEstimator.estimate() publishes it."""
from __future__ import annotations

import math

import numpy as np
import pytest

from tplatform_estimation.ekf.config import POSE_ESTIMATOR_PARAMS, PoseEstimatorConfig
from tplatform_estimation.ekf.covariance import (CONSTRAINT_INDEX, ROS_INDEX, ROS_UNOBSERVED,
                                                 UNOBSERVED_VARIANCE, CovarianceSettings,
                                                 nis_inflation, ros_pose_covariance,
                                                 ros_twist_covariance)
from tplatform_estimation.ekf.estimator import PoseEstimator
from tplatform_estimation.ekf.models import build_model

DEG = math.pi / 180.0
CONSTRAINT = (3e-11, 1.5e-11)     # [m^2, m^2/s^2], the order calibrate measures


@pytest.fixture(scope='module')
def models():
    return {name: build_model(name, 'paper_appendix.yaml') for name in ('EKF2', 'EKF3')}


def random_state(rng, model):
    """A state in the platform's working range and a random SPD covariance of it, with
    standard deviations of the size the filter reaches (um .. mm, mrad .. deg)."""
    q = np.array([-0.012, -0.003, 0.52]) + rng.uniform(-1, 1, 3) * [0.008, 0.0005, 20 * DEG]
    qd = rng.normal(0.0, 1.0, 3) * [0.01, 0.001, 0.5]
    x = model.state_from_full(np.concatenate([q, qd]))
    n = model.n
    sd = np.exp(rng.uniform(np.log(1e-6), np.log(1e-2), n))
    A = rng.normal(size=(n, n))
    corr = A @ A.T + 0.05 * np.eye(n)      # random, some strong correlations
    d = np.sqrt(np.diag(corr))
    P = sd[:, None] * (corr / d[:, None] / d[None, :]) * sd[None, :]
    return x, P


def config(model: str, **values) -> PoseEstimatorConfig:
    return PoseEstimatorConfig.from_values({'model': model, 'calibration': 'none', **values})


def test_new_parameters_are_declared_with_units_and_calibrated():
    for name in ('covariance_nis_reference', 'covariance_nis_state_share',
                 'ekf2_constraint_variance'):
        spec = next(s for s in POSE_ESTIMATOR_PARAMS.specs if s.name == name)
        assert spec.unit and spec.doc and spec.calibrated
    cfg = config('EKF2')
    assert cfg.covariance_nis_reference == 1.0 and cfg.covariance_nis_state_share == 1.0
    assert all(v > 0.0 for v in cfg.ekf2_constraint_variance)   # full rank by default


@pytest.mark.parametrize('name', ['EKF2', 'EKF3'])
def test_published_covariance_is_positive_definite_at_random_states(models, name):
    model = models[name]
    rng = np.random.default_rng(7 if name == 'EKF2' else 8)
    settings = CovarianceSettings.from_config(
        config(name, ekf2_constraint_variance=CONSTRAINT), name)
    pose = np.empty(36)
    twist = np.empty(36)
    for _ in range(200):
        x, P = random_state(rng, model)
        _, P6 = model.to_full(x, P)
        C = settings.apply(P6, 0.3)
        np.testing.assert_allclose(C, C.T, rtol=1e-12, atol=0.0)
        np.linalg.cholesky(C)                       # raises if not positive definite
        for fill, out in ((ros_pose_covariance, pose), (ros_twist_covariance, twist)):
            fill(C, out)
            R = out.reshape(6, 6)
            L = np.linalg.cholesky(R)               # a consumer can factorise it ...
            # ... and invert it accurately, block by block (block diagonal)
            Rinv = np.linalg.inv(R)
            np.testing.assert_allclose(Rinv @ R, np.eye(6), rtol=0, atol=1e-6)
            assert np.all(np.diag(L) > 0.0)


def test_ekf2_without_the_constraint_variance_is_singular_and_with_it_exactly_that(models):
    """The map through J_qr (15) has rank 2 in q: q_y is a function of (q_x, alpha). With the
    constraint variance, the variance of q_y given (q_x, alpha) is exactly that variance (and
    of q_y_dot given the other rates the rate variance), whatever the scale and inflation."""
    model = models['EKF2']
    rng = np.random.default_rng(11)
    x, P = random_state(rng, model)
    _, P6 = model.to_full(x, P)
    assert np.linalg.matrix_rank(P6[:3, :3], tol=1e-12 * np.abs(P6[:3, :3]).max()) == 2
    scale = (0.3, 0.4, 0.5, 0.3, 0.4, 0.5)
    settings = CovarianceSettings.from_config(
        config('EKF2', ekf2_constraint_variance=CONSTRAINT, covariance_scale=scale,
               covariance_nis_reference=0.3, covariance_nis_state_share=0.05), 'EKF2')
    C = settings.apply(P6, 0.9)                  # inflated
    assert settings.inflation(0.9) > 1.0
    for block, var in ((slice(0, 3), CONSTRAINT[0]), (slice(3, 6), CONSTRAINT[1])):
        B = C[block, block]
        other = [0, 2]
        cond = B[1, 1] - B[1, other] @ np.linalg.solve(B[np.ix_(other, other)], B[other, 1])
        assert cond == pytest.approx(var, rel=1e-6)


def test_ekf3_gets_no_constraint_variance(models):
    s = CovarianceSettings.from_config(config('EKF3', ekf2_constraint_variance=CONSTRAINT),
                                       'EKF3')
    assert np.all(s.floor == 0.0)
    s2 = CovarianceSettings.from_config(config('EKF2', ekf2_constraint_variance=CONSTRAINT),
                                        'EKF2')
    assert s2.floor[list(CONSTRAINT_INDEX)].tolist() == list(CONSTRAINT)
    assert np.count_nonzero(s2.floor) == 2


def test_ros_layout_entries_and_large_documented_unobserved_variance():
    rng = np.random.default_rng(3)
    A = rng.normal(size=(6, 6))
    C = A @ A.T
    out = np.full(36, np.nan)           # stale contents are overwritten everywhere
    ros_pose_covariance(C, out)
    R = out.reshape(6, 6)
    for a, ia in enumerate(ROS_INDEX):
        for b, ib in enumerate(ROS_INDEX):
            assert R[ia, ib] == C[a, b]
    for i in ROS_UNOBSERVED:
        assert R[i, i] == UNOBSERVED_VARIANCE
        assert np.count_nonzero(R[i]) == 1 and np.count_nonzero(R[:, i]) == 1
    out[:] = np.nan
    ros_twist_covariance(C, out)
    R = out.reshape(6, 6)
    assert R[5, 5] == C[5, 5] and R[0, 1] == C[3, 4] and R[1, 5] == C[4, 5]
    assert [R[i, i] for i in ROS_UNOBSERVED] == [UNOBSERVED_VARIANCE] * 3
    # "large": sigma of 1 m / 1 rad against a workspace of a few cm and +-90 deg
    assert UNOBSERVED_VARIANCE >= 1.0


def test_scale_is_applied_to_variances_and_keeps_correlations(models):
    model = models['EKF3']
    x, P = random_state(np.random.default_rng(5), model)
    _, P6 = model.to_full(x, P)
    scale = np.array([0.1, 0.2, 0.5, 2.0, 3.0, 10.0])
    C = CovarianceSettings.from_config(config('EKF3', covariance_scale=tuple(scale),
                                              covariance_nis_reference=0.0), 'EKF3').apply(P6, 5.0)
    np.testing.assert_allclose(np.diag(C), scale * np.diag(P6), rtol=1e-14)
    corr = lambda M: M / np.sqrt(np.outer(np.diag(M), np.diag(M)))  # noqa: E731
    np.testing.assert_allclose(corr(C), corr(P6), rtol=1e-12, atol=1e-15)


def test_nis_inflation_known_values():
    assert nis_inflation(0.3, 0.4, 0.05) == 1.0             # below the threshold
    assert nis_inflation(0.9, 0.4, 0.05) == pytest.approx(1.0 + 0.5 / 0.05)
    assert nis_inflation(math.nan, 0.4, 0.05) == 1.0        # before the first update
    assert nis_inflation(100.0, 0.0, 0.05) == 1.0           # reference 0: off
    s = CovarianceSettings.from_config(config('EKF3', covariance_nis_reference=0.3,
                                              covariance_nis_state_share=0.05), 'EKF3',
                                       band_high=1.2)
    assert s.nis_threshold == pytest.approx(0.36)
    assert s.inflation(0.46) == pytest.approx(3.0)
    P6 = np.diag([1e-8, 1e-10, 1e-6, 1e-4, 1e-6, 1e-2])
    np.testing.assert_allclose(s.apply(P6, 0.46), 3.0 * P6, rtol=1e-14)


@pytest.mark.parametrize('name', ['EKF2', 'EKF3'])
def test_estimate_returns_the_published_covariance(models, name):
    cfg = config(name, covariance_scale=(0.3, 0.4, 0.5, 0.6, 0.7, 0.8),
                 covariance_nis_reference=0.2, covariance_nis_state_share=0.05,
                 ekf2_constraint_variance=CONSTRAINT, initial_state='x0')
    est = PoseEstimator(cfg, models[name])
    z = np.empty(2)
    est.model.functions.h(np.ascontiguousarray(est.x0), est.model.p, z)
    rng = np.random.default_rng(2)
    for k in range(50):
        est.step(k * 1e-3, z + rng.normal(0.0, 2e-4, 2), (1e6, 0.0))
    e = est.estimate()
    _, P6 = est.model.to_full(est.x, est.P)
    expected = est.covariance_settings.apply(P6, est.nis_mean)
    np.testing.assert_array_equal(e.covariance, expected)
    assert e.covariance.shape == (6, 6)
    np.linalg.cholesky(e.covariance)
    assert est.covariance_settings.nis_threshold == pytest.approx(0.2 * est.nis_band[1])
