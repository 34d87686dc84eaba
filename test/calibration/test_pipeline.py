"""The pipeline end to end on a short synthetic bag: records, assembled files, resume."""
from __future__ import annotations

import yaml
import pytest

from tplatform_estimation.calibration.pipeline import (NOISE_FILE, PLATFORM_FILE, RECORD_FILES,
                                                       CalibrationError, calibrated_config,
                                                       parse_steps, run_pipeline)
from tplatform_estimation.model import load_platform

#: Settings small enough for a test (the defaults are for the 40 s calibration bag).
FAST = {'screen_points': 0, 'starts': 1, 'max_nfev': 2, 'tuning_window': 3.0,
        'tuning_max_evals': 3, 'tuning_min_evals': 2, 'min_duration': 2.0, 'min_frames': 100,
        'min_alpha_span': 0.5}
CONFIGS = [('EKF2', 'rk4', 1000.0)]


@pytest.fixture(scope='module')
def calibrated(experiment_bag, tmp_path_factory):
    out = tmp_path_factory.mktemp('calibration')
    result = run_pipeline(experiment_bag, out, values=FAST, configs=CONFIGS, progress=False,
                          log=lambda _m: None)
    return out, result


def test_every_step_writes_its_record_and_the_files_the_nodes_read(calibrated, experiment_bag):
    out, result = calibrated
    assert [s.name for s in result.steps] == list(RECORD_FILES)
    assert all(s.computed for s in result.steps)
    for name, fname in RECORD_FILES.items():
        rec = yaml.safe_load((out / fname).read_text())['calibration_step']
        assert rec['name'] == name and rec['bag'] == experiment_bag.name
        assert len(rec['bag_sha256']) == 64 and rec['date'] and 'fit' in rec
    fit1 = yaml.safe_load((out / RECORD_FILES['length_map']).read_text())['calibration_step']
    assert len(fit1['fit']['residual_rms_m']) == 2
    fit3 = yaml.safe_load((out / RECORD_FILES['dynamics']).read_text())['calibration_step']
    assert set(fit3['fit']['rms_error']) == {'q_x_mm', 'q_y_mm', 'alpha_deg'}
    # the assembled platform loads with the model's loader and carries step 4's tau_y
    params = load_platform(out / PLATFORM_FILE)
    rec4 = yaml.safe_load((out / RECORD_FILES['reduced']).read_text())['calibration_step']
    assert params.tau_y == pytest.approx(rec4['result']['tau_y'])
    assert (out / 'length_map.yaml').is_file()
    cfg = calibrated_config('EKF2', 'rk4', 1000.0, out)
    assert cfg.platform_file.endswith(PLATFORM_FILE) and cfg.ekf2_d_y == 0.0
    # the pose estimator's parameter file for the default configuration is loadable
    from tplatform_estimation.ekf.config import PoseEstimatorConfig
    pose = PoseEstimatorConfig.from_yaml(out / 'pose_estimator_EKF2_rk4_1000Hz.yaml')
    assert pose.S_f_ekf2 == cfg.S_f_ekf2 and pose.S_h == cfg.S_h


def test_evaluation_reads_the_tuned_noise(calibrated):
    from tplatform_estimation.evaluation.inputs import tuned_noise
    out, _ = calibrated
    noise = tuned_noise(out)
    assert 'EKF2_rk4_1000Hz' in noise and 'S_f_ekf2' in noise['EKF2_rk4_1000Hz']
    doc = yaml.safe_load((out / NOISE_FILE).read_text())
    assert doc['configurations'][0]['diverged'] is False


def test_resume_skips_valid_steps_and_redoes_invalidated_ones(calibrated, experiment_bag):
    out, _ = calibrated
    again = run_pipeline(experiment_bag, out, values=FAST, configs=CONFIGS, resume=True,
                         progress=False, log=lambda _m: None)
    assert not any(s.computed for s in again.steps)
    # a record from another bag (other SHA-256) is not reused; its dependants are redone
    path = out / RECORD_FILES['reduced']
    text = path.read_text()
    rec = yaml.safe_load(text)
    rec['calibration_step']['bag_sha256'] = '0' * 64
    path.write_text(yaml.safe_dump(rec))
    third = run_pipeline(experiment_bag, out, values=FAST, configs=CONFIGS, resume=True,
                         progress=False, log=lambda _m: None)
    computed = {s.name for s in third.steps if s.computed}
    assert computed == {'reduced', 'noise'}


def test_selected_steps_load_their_inputs_and_leave_later_steps(calibrated, experiment_bag):
    out, _ = calibrated
    res = run_pipeline(experiment_bag, out, steps=['2'], values=FAST, configs=CONFIGS,
                       progress=False, log=lambda _m: None)
    assert [(s.name, s.computed) for s in res.steps] == [('kinematics', True)]


def test_a_step_without_its_inputs_is_refused(experiment_bag, tmp_path):
    with pytest.raises(CalibrationError, match=r'step 2 \(kinematics\) is needed'):
        run_pipeline(experiment_bag, tmp_path, steps=['dynamics'], values=FAST,
                     configs=CONFIGS, progress=False, log=lambda _m: None)


def test_step_names_and_numbers():
    assert parse_steps(['5', 'kinematics', '1']) == ['length_map', 'kinematics', 'noise']
    with pytest.raises(CalibrationError, match='unknown step'):
        parse_steps(['7'])


def test_holdout_check_scores_model_and_estimators(calibrated, experiment_bag):
    """The hold-out function runs the open-loop identified model and each calibrated
    estimator on a bag and scores them against its camera (here the calibration bag itself;
    with the test's two-evaluation fit the model is rough, so the bounds are loose)."""
    from tplatform_estimation.calibration.holdout import evaluate_on_bags, format_rows
    out, _ = calibrated
    rows = evaluate_on_bags([experiment_bag], out, configs=CONFIGS, skip_s=0.5)
    assert [r.estimator for r in rows] == ['Model', 'EKF2_rk4_1000Hz']
    for r in rows:
        assert r.bag == experiment_bag.name
        assert 0.0 < r.alpha_deg < 3.0 and 0.0 < r.q_x_mm < 5.0, r
    assert '| synthetic_sine | Model |' in format_rows(rows)
