"""What a pose estimator runs: parameters, calibration and known divergence, resolved once
(tplatform_estimation.ekf.calibrated) for the node, evaluate and the tests."""
from __future__ import annotations

import pytest
import yaml

from tplatform_testing import ROOT
from tplatform_estimation.ekf.calibrated import (CALIBRATED_KEYS, ESTIMATOR_NOISE_FILE,
                                                 PLATFORM_FILE, TUNED_NOISE_FILE,
                                                 CalibrationFileError, ConfigurationRefused,
                                                 config_key, find_calibration, known_divergence,
                                                 load_calibration, resolve_config)
from tplatform_estimation.ekf.config import POSE_ESTIMATOR_PARAMS
from tplatform_core.params import read_ros_params_file

SF2 = [1e-9, 1e-7, 1e-3, 10.0]
SF3 = [1e-9, 1e-9, 1e-7, 1e-3, 1e-3, 1.0]


def _calibration(folder, *, widened: bool = True):
    (folder / PLATFORM_FILE).write_text((ROOT / 'config/platform/paper_appendix.yaml').read_text())
    entries = [
        {'model': 'EKF2', 'integrator': 'rk4', 'update_rate': 1000.0, 'diverged': False,
         'S_f_ekf2': SF2, 'S_h': [2e-9, 3e-9], 'ekf2_d_y': 0.0, 'origin': 'tuned, widened'},
        {'model': 'EKF3', 'integrator': 'rk45', 'update_rate': 1000.0, 'diverged': False,
         'S_f_ekf3': SF3, 'S_h': [4e-9, 5e-9], 'rk45_max_substeps': 700},
        {'model': 'EKF2', 'integrator': 'rk45', 'update_rate': 400.0, 'diverged': True,
         'message': 'diverged in the first 0.2 s'},
    ]
    if not widened:
        for e in entries:
            e.pop('origin', None)
    name = ESTIMATOR_NOISE_FILE if widened else TUNED_NOISE_FILE
    (folder / name).write_text(yaml.safe_dump({'configurations': entries}))
    return load_calibration(folder)


def test_config_key_and_the_fig8_table():
    assert config_key('EKF2', 'rk4', 1000.0) == 'EKF2_rk4_1000Hz'
    assert config_key('EKF3', 'rk45', 25600) == 'EKF3_rk45_25600Hz'
    assert 'Fig. 8' in known_divergence('EKF3', 'fwe', 25600.0)
    assert 'below 25.6 kHz' in known_divergence('EKF3', 'rk4', 1000.0)
    assert known_divergence('EKF3', 'rk4', 25600.0) is None
    assert 'below 3.2 kHz' in known_divergence('EKF2', 'fwe', 1000.0)
    assert known_divergence('EKF2', 'fwe', 3200.0) is None
    assert known_divergence('EKF2', 'rk4', 400.0) is None
    assert known_divergence('EKF3', 'rk45', 400.0) is None


def test_integrator_auto_is_the_table_i_integrator():
    assert resolve_config({'model': 'EKF2'}).config.integrator == 'rk4'
    assert resolve_config({'model': 'EKF3'}).config.integrator == 'rosenbrock'
    assert resolve_config({'model': 'EKF3', 'integrator': 'rk4', 'update_rate': 25600.0}
                          ).config.integrator == 'rk4'


def test_the_calibration_supplies_what_is_not_given(tmp_path):
    cal = _calibration(tmp_path)
    r = resolve_config({'model': 'EKF3', 'integrator': 'rk45'}, (), cal)
    assert r.config.S_f_ekf3 == tuple(SF3) and r.config.S_h == (4e-9, 5e-9)
    assert r.config.rk45_max_substeps == 700
    assert r.config.platform_file == str(tmp_path / PLATFORM_FILE)
    assert set(r.from_calibration) == {'platform_file', 'S_f_ekf3', 'S_h', 'rk45_max_substeps'}
    assert r.noise_source == 'calibration EKF3_rk45_1000Hz (tuned, widened)'
    assert not r.warnings
    assert str(tmp_path / ESTIMATOR_NOISE_FILE) in r.describe()
    # explicit values win over the calibration, and the source says so
    r = resolve_config({'model': 'EKF2', 'S_h': (1e-8, 1e-8)}, {'S_h'}, cal)
    assert r.config.S_h == (1e-8, 1e-8) and r.config.S_f_ekf2 == tuple(SF2)
    assert r.noise_source.startswith('parameters S_h over calibration EKF2_rk4_1000Hz')


def test_uncalibrated_and_unknown_configurations_are_warned_about(tmp_path):
    r = resolve_config({'model': 'EKF2'})
    assert r.calibration is None and any('uncalibrated paper appendix' in w for w in r.warnings)
    cal = _calibration(tmp_path)
    r = resolve_config({'model': 'EKF2', 'update_rate': 2000.0}, (), cal)
    assert any('EKF2_rk4_2000Hz: no calibrated noise' in w for w in r.warnings)
    assert r.config.platform_file == str(tmp_path / PLATFORM_FILE)    # platform still calibrated
    tuned_only = tmp_path / 'tuned_only'
    tuned_only.mkdir()
    cal = _calibration(tuned_only, widened=False)
    r = resolve_config({'model': 'EKF2'}, (), cal)
    assert r.noise_source == 'calibration EKF2_rk4_1000Hz (tuned)'
    assert any('without the robust widening' in w for w in r.warnings)


def test_known_divergence_is_refused_with_its_reason(tmp_path):
    with pytest.raises(ConfigurationRefused, match=r'EKF3_rk4_1000Hz refused: RK4 .* \(Fig\. 8\)'):
        resolve_config({'model': 'EKF3', 'integrator': 'rk4'})
    cal = _calibration(tmp_path)
    with pytest.raises(ConfigurationRefused, match='calibration marks EKF2_rk45_400Hz diverged'):
        resolve_config({'model': 'EKF2', 'integrator': 'rk45', 'update_rate': 400.0}, (), cal)
    r = resolve_config({'model': 'EKF3', 'integrator': 'rk4', 'allow_unstable': True})
    assert any('known to diverge' in w for w in r.warnings)


def test_calibration_folders(tmp_path):
    assert find_calibration('none') is None
    with pytest.raises(CalibrationFileError, match='does not exist'):
        find_calibration(str(tmp_path / 'missing'))
    with pytest.raises(CalibrationFileError, match='holds neither'):
        find_calibration(str(tmp_path))
    _calibration(tmp_path)
    assert find_calibration(str(tmp_path)) == tmp_path.resolve()
    auto = find_calibration('auto')          # the installed (or source tree) calibration
    assert auto is not None and (auto / ESTIMATOR_NOISE_FILE).is_file()
    (tmp_path / ESTIMATOR_NOISE_FILE).write_text('configurations: 3\n')
    with pytest.raises(CalibrationFileError, match="needs a 'configurations' list"):
        load_calibration(tmp_path)


def test_the_node_file_leaves_the_calibrated_keys_to_the_calibration():
    path = ROOT / 'config' / 'estimation' / 'pose_estimator.yaml'
    given = set(read_ros_params_file(path, 'pose_estimator'))
    assert set(CALIBRATED_KEYS) >= {'platform_file', 'ekf2_d_y', 'S_f_ekf2', 'S_f_ekf3', 'S_h',
                                    'rk45_max_substeps', 'covariance_scale'}
    assert not given & set(CALIBRATED_KEYS)
    assert given | set(CALIBRATED_KEYS) == set(POSE_ESTIMATOR_PARAMS.names())
    text = path.read_text()
    for key in CALIBRATED_KEYS:
        assert f'# {key}: ' in text      # documented, commented out


def test_the_committed_calibration_runs_table_i_calibrated():
    """The node's defaults with the committed calibration: both Table I configurations
    calibrated and widened, nothing uncalibrated."""
    cal = load_calibration(ROOT / 'config' / 'calibration')
    for model, integ in (('EKF2', 'rk4'), ('EKF3', 'rosenbrock')):
        r = resolve_config({'model': model}, (), cal)
        assert r.config.integrator == integ
        assert r.noise_source.startswith(f'calibration {model}_{integ}_1000Hz (tuned, velocity')
        assert r.config.platform_file.endswith(PLATFORM_FILE) and not r.warnings
