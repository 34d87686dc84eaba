"""Consistency of the published covariance: 2-sigma coverage and NEES (evaluation/metrics.py)
on synthetic data with known answers, their table (evaluation/report.py), and the fit of
the covariance's numbers (calibration/consistency.py) on a simulated run."""
from __future__ import annotations

import csv
import io
import math

import numpy as np
import pytest

from tplatform_estimation.calibration.consistency import (constraint_error,
                                                          fit_covariance_scale,
                                                          unit_variance_factor)
from tplatform_estimation.ekf.config import PoseEstimatorConfig
from tplatform_estimation.ekf.covariance import full_covariances
from tplatform_estimation.ekf.estimator import PoseEstimator
from tplatform_estimation.ekf.models import platform_p
from tplatform_estimation.ekf.simulation import synthetic_run
from tplatform_estimation.evaluation.metrics import (GAUSS_2SIGMA, CameraNoise, coverage_2sigma,
                                                     nees, pose_consistency)
from tplatform_estimation.evaluation.report import (check_consistency, consistency_csv,
                                                    consistency_markdown, write_tables)


def test_coverage_counts_errors_within_two_sigma():
    err = np.array([[0.5, 0.0], [1.5, 0.0], [2.5, 0.0], [-3.0, 2.0]])
    var = np.array([[1.0, 1.0], [1.0, 1.0], [1.0, 1.0], [1.0, 1.0]])
    np.testing.assert_array_equal(coverage_2sigma(err, var), [0.5, 1.0])
    assert coverage_2sigma(np.array([[2.0]]), np.array([[1.0]]))[0] == 1.0   # on the edge: in


def test_nees_known_values_and_not_positive_definite():
    C = np.array([[4.0, 0.0], [0.0, 1.0]])
    values, bad = nees(np.array([[2.0, 1.0], [0.0, 3.0]]), np.stack([C, C]))
    np.testing.assert_allclose(values, [2.0, 9.0])
    assert bad == 0
    corr = np.array([[1.0, 0.5], [0.5, 1.0]])
    values, _ = nees(np.array([[1.0, 1.0]]), corr[None])
    assert values[0] == pytest.approx(np.array([1.0, 1.0]) @ np.linalg.solve(corr, [1.0, 1.0]))
    singular = np.array([[1.0, 1.0], [1.0, 1.0]]) - 1e-3 * np.eye(2)
    values, bad = nees(np.array([[1.0, 0.0], [1.0, 0.0]]), np.stack([C, singular]))
    assert bad == 1 and values[0] == pytest.approx(0.25) and math.isinf(values[1])


def _synthetic(seed: int, C: np.ndarray, cam: CameraNoise | None, frames: int = 20000):
    """Estimates at 1 kHz with constant covariance C and errors drawn from C (plus the
    camera noise) at the camera frames (120 Hz), the truth on a smooth trajectory."""
    rng = np.random.default_rng(seed)
    t_camera = np.arange(frames) / 120.0
    t_est = np.arange(int(t_camera[-1] * 1000) + 2) * 1e-3

    def traj(t):
        return np.stack([0.01 * np.sin(t), 0.001 * np.cos(t), 0.3 * np.sin(0.5 * t)], 1)

    q_est = traj(t_est)
    total = C + (np.diag(cam.variance) if cam is not None else 0.0)
    e = rng.multivariate_normal(np.zeros(3), total, size=frames)
    # truth = estimate (interpolated) - error; the trajectory is smooth, interpolation exact
    # to far below the error
    q_truth = traj(t_camera) - e
    cov = np.broadcast_to(C, (t_est.shape[0], 3, 3)).copy()
    return t_camera, q_truth, t_est, q_est, cov


def test_consistent_covariance_gives_95_percent_and_nees_3():
    C = np.array([[4e-8, 1e-9, 2e-6], [1e-9, 1e-9, 1e-8], [2e-6, 1e-8, 1e-4]])
    cam = CameraNoise()
    t_camera, q_truth, t_est, q_est, cov = _synthetic(1, C, cam)
    c = pose_consistency(t_camera, q_truth, t_est, q_est, cov, camera_noise=cam)
    for value in (c.coverage_q_x, c.coverage_q_y, c.coverage_alpha):
        assert value == pytest.approx(GAUSS_2SIGMA, abs=0.01)   # binomial sd 0.0015
    assert c.nees_mean == pytest.approx(3.0, abs=0.1)         # sd sqrt(6 / 20000) = 0.017
    np.testing.assert_allclose(c.normalised_variance, 1.0, atol=0.05)
    assert c.samples == t_camera.shape[0] and c.not_positive_definite == 0
    # the camera's noise left out of the prediction: the errors look too large
    c0 = pose_consistency(t_camera, q_truth, t_est, q_est, cov, camera_noise=None)
    assert c0.nees_mean > c.nees_mean + 0.5
    # a covariance four times too large: coverage of 2 sigma -> P(|z| < 4), NEES 3/4
    c4 = pose_consistency(t_camera, q_truth, t_est, q_est,
                          4.0 * cov + 3.0 * np.diag(cam.variance), camera_noise=cam)
    assert c4.coverage_alpha == pytest.approx(math.erf(4.0 / math.sqrt(2.0)), abs=0.001)
    assert c4.nees_mean == pytest.approx(0.75, abs=0.03)


def test_singular_published_covariance_is_reported():
    """The rank-2 EKF2 block of before: without the camera's noise it cannot be factorised."""
    J = np.array([[1.0, 0.0], [0.1, 0.003], [0.0, 1.0]])
    C = J @ np.diag([4e-8, 1e-4]) @ J.T
    t_camera, q_truth, t_est, q_est, cov = _synthetic(2, C, CameraNoise(), frames=200)
    c = pose_consistency(t_camera, q_truth, t_est, q_est, cov, camera_noise=None)
    assert c.not_positive_definite > 0 or c.nees_mean > 1e3


def test_valid_mask_and_skip_leave_frames_out():
    C = np.diag([1e-8, 1e-9, 1e-5])
    t_camera, q_truth, t_est, q_est, cov = _synthetic(3, C, None, frames=1200)
    valid = t_est >= 2.0
    c = pose_consistency(t_camera, q_truth, t_est, q_est, cov, valid=valid, camera_noise=None)
    assert c.samples == int(np.sum(t_camera >= 2.0))
    c = pose_consistency(t_camera, q_truth, t_est, q_est, cov, camera_noise=None, skip_s=1.0)
    assert c.samples == int(np.sum(t_camera >= 1.0))


def test_unit_variance_factor_known_answer():
    rng = np.random.default_rng(4)
    err = rng.normal(0.0, 3.0, 1000)
    s, note = unit_variance_factor(err, np.ones(1000), 0.0)
    assert note == 'ok' and s == pytest.approx(np.mean(err ** 2), rel=1e-8)
    s, _ = unit_variance_factor(err, np.full(1000, 2.0), np.mean(err ** 2) / 2.0)
    assert s == pytest.approx(np.mean(err ** 2) / 4.0, rel=1e-8)
    s, note = unit_variance_factor(err * 1e-6, np.ones(1000), 1.0)   # noise explains it all
    assert s == 1e-6 and 'lower bound' in note


# -- report ---------------------------------------------------------------------------------
def _records():
    base = {'bag': 'b', 'q_x_mm': 0.2, 'q_y_mm': 0.03, 'alpha_deg': 0.2, 'samples': 10}
    return [
        {**base, 'scenario': 'steps', 'estimator': 'EKF2', 'coverage_q_x': 0.95,
         'coverage_q_y': 0.96, 'coverage_alpha': 0.94, 'nees_mean': 2.9},
        {**base, 'scenario': 'manual_pushing', 'estimator': 'EKF3', 'coverage_q_x': 0.62,
         'coverage_q_y': 0.67, 'coverage_alpha': 0.99, 'nees_mean': 15.5},
        {**base, 'scenario': 'sine', 'estimator': 'EKF3', 'coverage_q_x': 0.95,
         'coverage_q_y': float('nan'), 'coverage_alpha': 0.95, 'nees_mean': 3.0},
        {**base, 'scenario': 'sine', 'estimator': 'Model'},              # no covariance
    ]


def test_consistency_table_rows_in_scenario_order():
    md = consistency_markdown(_records())
    rows = [ln for ln in md.splitlines() if ln.startswith('|')][2:]
    assert [r.split('|')[1].strip() for r in rows] == ['Sine', 'Steps', 'Manual Pushing']
    assert '| Steps | EKF2 | 95.0 | 96.0 | 94.0 | 2.90 |' in md
    assert 'n/a' in rows[0]
    assert consistency_markdown([{'scenario': 'sine', 'estimator': 'Model'}]) == ''
    lines = list(csv.reader(io.StringIO(consistency_csv(_records()))))
    assert lines[0] == ['scenario', 'estimator', 'coverage_q_x', 'coverage_q_y',
                        'coverage_alpha', 'nees_mean']
    assert lines[2] == ['steps', 'EKF2', '0.9500', '0.9600', '0.9400', '2.9000']


def test_consistency_checks():
    checks = dict(check_consistency(_records()))
    missed = sorted(k for k, ok in checks.items() if not ok)
    assert missed == ['manual_pushing EKF3 coverage_alpha = 99.0 % in [93, 98] %',
                      'manual_pushing EKF3 coverage_q_x = 62.0 % in [93, 98] %',
                      'manual_pushing EKF3 coverage_q_y = 67.0 % in [93, 98] %',
                      'manual_pushing EKF3 nees_mean = 15.50 in [2, 4]',
                      'sine EKF3 coverage_q_y = n/a % in [93, 98] %']


def test_write_tables_adds_the_consistency_table(tmp_path):
    paths = write_tables(_records(), tmp_path)
    assert paths['consistency_csv'].name == 'consistency.csv'
    md = paths['markdown'].read_text()
    assert 'Consistency of the published covariance' in md
    assert '- [x] steps EKF2 nees_mean = 2.90 in [2, 4]' in md


# -- the fit on a simulated run -------------------------------------------------------------
@pytest.fixture(scope='module')
def simulated():
    """A 3 s run of the full model (appendix platform) with a camera at 120 Hz: the truth plus
    the camera's noise."""
    run = synthetic_run(platform_p('paper_appendix.yaml', 'EKF3'), duration=3.0,
                        frequency=0.5, noise_std=1e-5, seed=5)
    cam = CameraNoise()
    t_camera = np.arange(0.0, run.t[-1], 1.0 / 120.0)
    q_true = np.stack([np.interp(t_camera, run.t, run.x[:, i]) for i in range(3)], 1)
    rng = np.random.default_rng(6)
    q_camera = q_true + rng.normal(size=q_true.shape) * np.sqrt(cam.variance)
    return run, t_camera, q_camera, q_true, cam


def test_constraint_error_matches_the_truth_of_the_run(simulated):
    """The simulated constraint error (14) along the full model equals that of the Radau truth
    of the run (same model, same input): the EKF2 floor has a known answer here."""
    from tplatform_core.model import J_qr, q_of_r
    run, t_camera, _, q_true, _ = simulated
    p_full = platform_p('paper_appendix.yaml', 'EKF3')
    p_red = platform_p('paper_appendix.yaml', 'EKF2')
    var_c, var_cd, _ = constraint_error(p_full, p_red, run.t, run.u, t_camera, q_true,
                                        skip_s=0.5)
    keep = run.t >= 0.5
    eps, eps_d = [], []
    qr, J = np.empty(3), np.empty((3, 2))
    for x in run.x[keep]:
        r = np.array([x[0], x[2]])
        q_of_r(r, p_red, qr)
        J_qr(r, p_red, J)
        eps.append(x[1] - qr[1])
        eps_d.append(x[4] - J[1] @ x[[3, 5]])
    assert var_c == pytest.approx(np.mean(np.square(eps)), rel=0.05)
    assert var_cd == pytest.approx(np.mean(np.square(eps_d)), rel=0.2)


@pytest.mark.parametrize('model, integrator', [('EKF2', 'rk4'), ('EKF3', 'rk45')])
def test_fit_makes_the_calibration_run_consistent(simulated, model, integrator):
    """The fitted numbers, run by the estimator as the node runs them, give unit normalised
    error variance per DoF on the calibration run, and parameters the table accepts."""
    run, t_camera, q_camera, _, cam = simulated
    cfg = PoseEstimatorConfig.from_values({'model': model, 'integrator': integrator,
                                           'calibration': 'none', 'rk45_max_substeps': 512,
                                           'initial_state': 'kinematic'})
    fit = fit_covariance_scale(cfg, run.t, run.z, run.u, None, t_camera, q_camera, cam, skip_s=0.5)
    params = fit.parameters()
    assert set(params) >= {'covariance_scale', 'covariance_nis_reference',
                           'covariance_nis_state_share'}
    assert ('ekf2_constraint_variance' in params) == (model == 'EKF2')
    s = np.array(fit.covariance_scale)
    assert np.all(s[3:] == s[:3])                       # rates: the factor of the position
    fitted = cfg.replace(**params)                      # validated by the parameter table
    est = PoseEstimator(fitted)
    res = est.run_offline(run.t, run.z, run.u, keep_covariance=True)
    C = est.covariance_settings.apply_many(full_covariances(est.model, res.x, res.P),
                                           res.nis_mean)
    c = pose_consistency(t_camera, q_camera, res.t, res.q, C[:, :3, :3], camera_noise=cam,
                         skip_s=0.5)
    # unit normalised variance, except where the camera noise and (EKF2, q_y) the constraint
    # variance alone are larger than the errors; then the scale is at its lower bound and
    # said so. On the appendix platform tau_y does not fit its full model and the constraint
    # error (14) is ~0.1 mm, which EKF2 partly compensates through the lengths (q_y). EKF3
    # runs the plant's own model from the plant's rest state: its q_x, q_y errors (~0.5 um)
    # are far below the camera's 20 um
    floor_limited = {'EKF2': {'q_y'}, 'EKF3': {'q_x', 'q_y'}}[model]
    for i, dof in enumerate(('q_x', 'q_y', 'alpha')):
        if dof in floor_limited:
            assert 'lower bound' in fit.report['scale_notes'][dof]
            assert c.normalised_variance[i] < 1.0
        else:
            assert fit.report['scale_notes'][dof] == 'ok'
            assert c.normalised_variance[i] == pytest.approx(1.0, rel=1e-6)
    assert c.not_positive_definite == 0
    assert fit.report['calibration_run_fitted']['normalised_variance'] == \
        pytest.approx(list(c.normalised_variance), rel=1e-9)
