"""Step 5: tune_noise lowers the estimator's error and reports diverging configurations."""
from __future__ import annotations

import numpy as np
import pytest

from tplatform_estimation.calibration.tuning import (STANDARD_SET, TABLE_TUNING_SET, NoiseTuning,
                                                     missing_start,
                                                     TuningData, estimator_model, evaluate_noise,
                                                     most_active_window, tune_noise,
                                                     tuning_start)
from tplatform_estimation.ekf.config import PoseEstimatorConfig


@pytest.fixture(scope='module')
def signals(experiment):
    """What the pose estimator sees at 1 kHz: l_DE with 40 um noise (the length map's
    residual), u = drive^2, and the camera."""
    rng = np.random.default_rng(11)
    t = experiment.t[::10]
    z = experiment.length[::10] + 40e-6 * rng.standard_normal((t.size, 2))
    u = experiment.drive[::10] ** 2
    return t, z, u, np.ones_like(z, dtype=bool), experiment.t_camera, experiment.q_camera


def test_tuning_lowers_the_error_of_ekf2(truth, signals):
    cfg = PoseEstimatorConfig.from_values({'model': 'EKF2', 'integrator': 'rk4',
                                           'update_rate': 1000.0, 'ekf2_d_y': 0.0})
    model = estimator_model(truth, 'EKF2', 0.0)
    res = tune_noise(cfg, *signals, model=model, S_h0=(1e-7, 1e-7), max_evaluations=20)
    assert res.status == 'ok' and res.recoveries == 0
    assert res.cost < 0.7 * res.cost_start, (res.cost, res.cost_start)
    assert res.evaluations <= 20 + 5
    assert res.config.S_f_ekf2 == res.S_f and res.config.S_h == res.S_h
    # the tuned values are what the estimator scores with
    data = TuningData(*signals)
    ev = evaluate_noise(res.config, model, data, res.S_f, res.S_h, skip_s=1.0)
    assert ev.cost == pytest.approx(res.cost, rel=1e-9)


def test_unstable_integrator_is_reported_as_diverged(truth, signals):
    """FWE on the stiff full model at 400 Hz (paper Section V-E) cannot be tuned."""
    cfg = PoseEstimatorConfig.from_values({'model': 'EKF3', 'integrator': 'fwe',
                                           'update_rate': 400.0})
    res = tune_noise(cfg, *signals, model=estimator_model(truth, 'EKF3'), max_evaluations=10)
    assert res.status == 'diverged'
    assert 'diverges in the first' in res.message and res.recoveries > 0
    assert res.to_dict()['status'] == 'diverged'


def test_most_active_window_holds_the_largest_motion():
    t = np.arange(0.0, 20.0, 1e-3)
    t_camera = np.arange(0.0, 20.0, 1.0 / 120.0)
    q = np.zeros((t_camera.size, 3))
    q[:, 2] = np.where((t_camera > 12.0) & (t_camera < 14.0), np.sin(20 * t_camera), 0.0)
    data = TuningData(t, np.zeros((t.size, 2)), np.zeros((t.size, 2)),
                      np.ones((t.size, 2), bool), t_camera, q)
    t0, t1 = most_active_window(data, 4.0)
    assert t0 <= 12.0 and t1 >= 14.0 and t1 - t0 == pytest.approx(4.0)


def test_standard_set_covers_fig8():
    for rate in (400.0, 1000.0, 3200.0, 25600.0):
        for model in ('EKF2', 'EKF3'):
            for integ in ('fwe', 'rk4', 'rk45'):
                assert (model, integ, rate) in STANDARD_SET
        assert ('EKF3', 'rosenbrock', rate) in STANDARD_SET
    assert set(TABLE_TUNING_SET) <= set(STANDARD_SET)


def _tuned(model, integrator, rate, status='ok', cost=1.0):
    return NoiseTuning(model=model, integrator=integrator, update_rate=rate, status=status,
                       S_f=(1.0,), S_h=(1.0, 1.0), cost=cost, rms=np.zeros(3), recoveries=0,
                       evaluations=1, seconds=0.0)


def test_a_tuning_starts_from_its_integrators_tuning_at_the_next_lower_rate():
    done = [_tuned('EKF2', 'fwe', 400.0, 'diverged'), _tuned('EKF2', 'fwe', 1000.0, 'diverged'),
            _tuned('EKF2', 'rk4', 400.0), _tuned('EKF2', 'rk4', 1000.0),
            _tuned('EKF3', 'rk45', 400.0), _tuned('EKF3', 'rosenbrock', 400.0, 'diverged')]
    assert tuning_start('EKF2', 'rk4', 3200.0, done) is done[3]
    assert tuning_start('EKF2', 'rk4', 400.0, done) is None            # the lowest: cold
    # the same integrator diverged below: cold, however good the others are there
    assert tuning_start('EKF2', 'fwe', 3200.0, done) is None
    # Rosenbrock falls back to RK45 at that rate, and only there
    assert tuning_start('EKF3', 'rosenbrock', 1000.0, done) is done[4]
    assert tuning_start('EKF3', 'rosenbrock', 1000.0, done[:4] + done[5:]) is None
    # what calibrate tunes by default holds the own-integrator start of Table I's configurations;
    # a fallback start is tuned on demand, only when the own one is not usable
    assert ('EKF3', 'rosenbrock', 400.0) in TABLE_TUNING_SET
    assert ('EKF2', 'rk4', 400.0) in TABLE_TUNING_SET
    assert ('EKF3', 'rk45', 400.0) not in TABLE_TUNING_SET
    own_failed = [_tuned('EKF3', 'rosenbrock', 400.0, 'diverged')]
    assert missing_start('EKF3', 'rosenbrock', 1000.0, own_failed) == ('EKF3', 'rk45', 400.0)
    assert missing_start('EKF3', 'rosenbrock', 1000.0,
                         own_failed + [_tuned('EKF3', 'rk45', 400.0, 'diverged')]) is None
    assert missing_start('EKF3', 'rosenbrock', 1000.0, done) is None          # has its start
    assert missing_start('EKF3', 'rosenbrock', 1000.0, [_tuned('EKF3', 'rosenbrock', 400.0)]) \
        is None
    assert missing_start('EKF3', 'rosenbrock', 400.0, own_failed) is None     # nothing below
    assert missing_start('EKF2', 'fwe', 3200.0, done) is None                 # no fallback


def test_widening_stops_at_the_range_of_s_f(truth, signals):
    """Step 6 multiplies the velocity noise by decades; a factor that would take S_f beyond
    the range the node accepts ends the search there (it used to raise ParameterError and
    end the calibration): the result stays inside the range and runs."""
    from tplatform_estimation.calibration.widening import widen
    from tplatform_estimation.ekf.config import POSE_ESTIMATOR_PARAMS
    cfg = PoseEstimatorConfig.from_values({'model': 'EKF2', 'integrator': 'rk4',
                                           'update_rate': 1000.0, 'ekf2_d_y': 0.0})
    model = estimator_model(truth, 'EKF2', 0.0)
    high = POSE_ESTIMATOR_PARAMS['S_f_ekf2'].high
    # alpha_dot's noise two decades below the bound: x1000 and more would exceed it
    sf = (1e-9, 1e-8, 1e-3, high / 100.0)
    lines = []
    w = widen(cfg, model, TuningData(*signals), sf, (1e-7, 1e-7), tolerance=10.0,
              log=lines.append)
    assert max(w.S_f) <= high
    assert w.factors[1] <= 100.0
    assert any('beyond its range' in line for line in lines), lines
    cfg.replace(S_f_ekf2=w.S_f)        # the node accepts it


def test_covariance_fit_never_writes_a_state_share_the_node_refuses(truth, signals, monkeypatch):
    """A filter whose P loses definiteness along the calibration run gives a negative median
    state share (P^- rebuilt from a P that is not definite); step 6 wrote it, and the node and
    evaluate then refused the whole calibration file. The share falls back to the NIS
    reference, inside the parameter's range, and the report says why."""
    from tplatform_estimation.calibration import consistency
    from tplatform_estimation.ekf.config import POSE_ESTIMATOR_PARAMS
    cfg = PoseEstimatorConfig.from_values({'model': 'EKF2', 'integrator': 'rk4',
                                           'update_rate': 1000.0, 'ekf2_d_y': 0.0,
                                           'S_h': (1e-7, 1e-7)})
    monkeypatch.setattr(consistency, 'state_share',
                        lambda *args, **kw: np.full(len(args[1]), -26.4))
    fit = consistency.fit_covariance_scale(cfg, *signals)
    assert fit.covariance_nis_state_share >= POSE_ESTIMATOR_PARAMS[
        'covariance_nis_state_share'].low
    assert fit.covariance_nis_state_share == max(fit.covariance_nis_reference,
                                                 consistency.SHARE_LOW)
    assert 'not positive' in fit.report['state_share_note']
    cfg.replace(**fit.parameters())       # the node accepts every fitted value
