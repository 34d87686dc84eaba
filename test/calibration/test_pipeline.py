"""The pipeline end to end on a short synthetic bag: records, assembled files, resume."""
from __future__ import annotations

import numpy as np
import pytest
import yaml

from tplatform_estimation.calibration.pipeline import (NOISE_FILE, PLATFORM_FILE, RECORD_FILES,
                                                       CalibrationError, calibrated_config,
                                                       parse_steps, run_pipeline)
from tplatform_estimation.ekf.calibrated import ESTIMATOR_NOISE_FILE
from tplatform_core.model import load_platform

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
    # the node's resolution of its defaults (EKF2, integrator auto) runs the same values
    from tplatform_estimation.ekf.calibrated import load_calibration, resolve_config
    cal = load_calibration(out)
    node = resolve_config({}, (), cal)
    assert node.config == cfg and node.calibration.files[-1].name == ESTIMATOR_NOISE_FILE
    assert 'widened' in node.noise_source


def test_step6_writes_the_noise_the_estimators_run(calibrated):
    out, _ = calibrated
    tuned = yaml.safe_load((out / NOISE_FILE).read_text())['configurations'][0]
    final = yaml.safe_load((out / ESTIMATOR_NOISE_FILE).read_text())
    entry = final['configurations'][0]
    assert tuned['diverged'] is False and entry['diverged'] is False
    assert entry['S_h'] == tuned['S_h']
    w = entry['widening']
    # the widened S_f is the tuned one times the chosen factors on the velocity entries
    assert entry['S_f_ekf2'] == pytest.approx([tuned['S_f_ekf2'][0], tuned['S_f_ekf2'][1],
                                               tuned['S_f_ekf2'][2] * w['velocity_noise_factors'][0],
                                               tuned['S_f_ekf2'][3] * w['velocity_noise_factors'][1]])
    assert w['alpha_rms_widened_deg'] <= w['alpha_rms_tuned_deg'] * 1.05 + 1e-12
    from tplatform_estimation.ekf.calibrated import file_digest
    assert final['calibration']['noise_tuning_sha256'] == file_digest(out / NOISE_FILE)


def test_step6_fits_the_covariance_of_the_configuration_the_node_runs(calibrated,
                                                                       experiment_bag):
    """The covariance numbers of step 6 are those of the filter the node runs (widened S_f,
    tuned S_h, identified platform): fitted again on the same signals with the node's own
    resolution of the calibration, they come out the same."""
    from tplatform_estimation.calibration.bagdata import load_calibration_bag
    from tplatform_estimation.calibration.consistency import fit_covariance_scale
    from tplatform_estimation.calibration.length_map_step import actuator_signals
    from tplatform_estimation.ekf.calibrated import load_calibration, resolve_config
    from tplatform_estimation.rls import LengthMap
    out, _ = calibrated
    node = resolve_config({}, (), load_calibration(out)).config
    data = load_calibration_bag(experiment_bag, {'min_duration': 2.0, 'min_frames': 100,
                                                 'min_alpha_span': 0.5})
    sig = actuator_signals(data, LengthMap.load(out / 'length_map.yaml'))
    z = sig.length.T.copy()
    fit = fit_covariance_scale(node, sig.t, z, sig.drive_voltage.T ** 2,
                               sig.valid.T & np.isfinite(z), data.t_camera, data.q_camera)
    # (the platform went through its YAML file: last digits may differ)
    assert fit.covariance_scale == pytest.approx(node.covariance_scale, rel=1e-4)
    assert fit.covariance_nis_reference == pytest.approx(node.covariance_nis_reference, rel=1e-4)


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
    assert computed == {'reduced', 'noise', 'estimator_noise'}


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
    assert parse_steps(['6']) == ['estimator_noise']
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


def test_calibrate_tunes_the_configurations_of_table_one_and_the_sweep_on_request(
        experiment_bag, tmp_path):
    """calibrate: steps 5 and 6 for Table I's estimators (what evaluate, a study and the
    nodes' defaults use); --standard-set or its selectors: Fig. 8's sweep, or a part of it."""
    from tplatform_estimation.calibration.tuning import STANDARD_SET, TABLE_SET, TABLE_TUNING_SET
    from tplatform_estimation.cli import calibrate as calibrate_cli
    from tplatform_estimation.ekf.calibrated import config_key
    from tplatform_estimation.evaluation.inputs import TABLE_ESTIMATORS
    assert TABLE_SET == tuple((s['model'], s['integrator'], s['update_rate'])
                              for s in TABLE_ESTIMATORS.values())

    def configs(*argv):
        return calibrate_cli.tuning_configs(calibrate_cli.build_parser().parse_args(
            [str(experiment_bag), *argv]))
    assert configs() == list(TABLE_TUNING_SET)
    assert configs('--standard-set') == list(STANDARD_SET)
    assert configs('--models', 'EKF2', '--rates', '1000') == \
        [('EKF2', i, 1000.0) for i in ('fwe', 'rk4', 'rk45')]
    assert configs('--standard-set', '--integrators', 'rosenbrock', '--models', 'EKF3') == \
        [('EKF3', 'rosenbrock', r) for r in (400.0, 1000.0, 3200.0, 25600.0)]
    params = tmp_path / 'fast.yaml'
    params.write_text(yaml.safe_dump({'calibrate': {'ros__parameters': FAST}}))
    out = tmp_path / 'cal'
    assert calibrate_cli.main([str(experiment_bag), '--params', str(params),
                               '--out', str(out), '--quiet']) == 0
    step5 = yaml.safe_load((out / 'step5_noise.yaml').read_text())['calibration_step']
    # each Table I configuration with its own integrator at 400 Hz, which it starts from as
    # in the standard set; a fallback start (RK45 for the Rosenbrock EKF3) only on demand
    from tplatform_estimation.calibration.tuning import tuning_starts
    assert set(TABLE_SET) < set(TABLE_TUNING_SET) <= set(STANDARD_SET)
    assert {(m, i, r) for m, i, r in TABLE_TUNING_SET if r != 1000.0} == \
        {(m, i, 400.0) for m, i, _ in TABLE_SET}
    assert sorted(step5['settings']['configurations']) == \
        sorted(config_key(*c) for c in TABLE_TUNING_SET)
    tuned = {(e['model'], e['integrator'], e['update_rate']): e['status']
             for e in step5['result']['configurations']}
    fallbacks = {(m, s, 400.0) for m, i, _ in TABLE_SET for s in tuning_starts(m, i)[1:]}
    assert set(TABLE_TUNING_SET) <= set(tuned) <= set(TABLE_TUNING_SET) | fallbacks
    for m, i, _ in TABLE_SET:
        for s in tuning_starts(m, i)[1:]:
            # tuned exactly when the own start was not usable
            assert ((m, s, 400.0) in tuned) == (tuned[(m, i, 400.0)] != 'ok')
    step6 = yaml.safe_load((out / ESTIMATOR_NOISE_FILE).read_text())
    assert {(e['model'], e['integrator'], e['update_rate'])
            for e in step6['configurations']} == set(tuned)
