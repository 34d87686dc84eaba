"""Bags that cannot calibrate are refused with a message that names the reason."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from tplatform_testing import copy_into_namespaces
from tplatform_estimation.calibration.bagdata import BadBagError, load_calibration_bag
from tplatform_estimation.calibration.length_map_step import fit_length_map_step
from tplatform_estimation.calibration.pipeline import CalibrationError, resolve_start_file


def _flat_bag(synth, path: Path, duration: float, *, drive_v: float = 120.0,
              moving: bool = False):
    """Constant drive, camera at a fixed pose (or sweeping alpha when ``moving``)."""
    t = np.arange(int(round(duration / synth.TS))) * synth.TS
    exc = 100.0 * np.sin(2 * np.pi * 1000.0 * t)
    v = np.stack([drive_v + exc, drive_v + exc])
    i = np.stack([1.7e-9 * 2 * np.pi * 1000.0 * 100.0 * np.cos(2 * np.pi * 1000.0 * t)] * 2)
    drive = np.full((2, t.size), drive_v)
    t_camera = np.arange(0.0, t[-1], 1.0 / 120.0)
    q = np.tile([0.004, -0.0003, -0.13], (t_camera.size, 1))
    if moving:
        q[:, 2] = -0.13 + 0.2 * np.sin(2 * np.pi * 0.5 * t_camera)
    l_cam = np.tile([0.037, 0.039], (t_camera.size, 1))
    return synth.write_bag(path, t, v, i, drive, t_camera, q, l_cam)


def test_bag_without_camera_is_refused(experiment, tmp_path, short_checks, synth):
    bag = synth.write_experiment_bag(tmp_path / 'no_camera', experiment, camera=False)
    with pytest.raises(BadBagError, match=r'no /tplatform/ground_truth topic; calibration needs '
                                          r"the camera's q"):
        load_calibration_bag(bag, short_checks)


def test_too_short_bag_is_refused(tmp_path, synth):
    bag = _flat_bag(synth, tmp_path / 'short', 1.0, moving=True)
    with pytest.raises(BadBagError, match=r'too short: 1\.00 s .* at least min_duration = 8 s'):
        load_calibration_bag(bag)


def test_bag_without_drive_is_refused(tmp_path, synth):
    bag = _flat_bag(synth, tmp_path / 'no_drive', 1.2)
    with pytest.raises(BadBagError, match=r'no excitation: the drive of actuator 1 spans 0 V'):
        load_calibration_bag(bag, {'min_duration': 1.0, 'min_frames': 50})


def test_bag_where_the_platform_does_not_move_is_refused(experiment, tmp_path, short_checks,
                                                        synth):
    t, v, i, drive = synth.electrical_samples(experiment)
    q = np.tile(experiment.q_camera[0], (experiment.t_camera.size, 1))
    bag = synth.write_bag(tmp_path / 'still', t, v, i, drive, experiment.t_camera, q, experiment.l_cam)
    with pytest.raises(BadBagError, match=r'no excitation: the camera angle alpha spans 0\.00 deg'):
        load_calibration_bag(bag, short_checks)


def test_bag_without_sensing_excitation_is_refused_by_step_1(experiment, tmp_path, short_checks,
                                                            synth):
    bag = synth.write_experiment_bag(tmp_path / 'no_sensing', experiment, excitation=False)
    data = load_calibration_bag(bag, short_checks)
    with pytest.raises(BadBagError, match=r'no sensing excitation on actuator 1: only 0\.0 %'):
        fit_length_map_step(data)


def test_bag_of_two_namespaces_needs_one_chosen(experiment, tmp_path, short_checks, synth):
    root = synth.write_experiment_bag(tmp_path / 'root', experiment)
    two = copy_into_namespaces(root, tmp_path / 'two', ['/robot_a', '/robot_b'])
    with pytest.raises(BadBagError, match=r'several namespaces \(/robot_a, /robot_b\)'):
        load_calibration_bag(two, short_checks)
    data = load_calibration_bag(two, short_checks, namespace='robot_a')
    assert np.array_equal(data.t_camera, load_calibration_bag(root, short_checks).t_camera)


def test_missing_bag_is_refused(tmp_path):
    with pytest.raises(BadBagError, match='does not exist'):
        load_calibration_bag(tmp_path / 'nothing')


def test_cli_reports_a_bad_bag_and_fails(tmp_path, capsys, synth):
    from tplatform_estimation.cli.calibrate import main
    bag = _flat_bag(synth, tmp_path / 'short', 1.0, moving=True)
    assert main([str(bag), '--out', str(tmp_path / 'out'), '--quiet']) == 1
    err = capsys.readouterr().err
    assert 'calibrate: calibration bag short is too short' in err
    assert not (tmp_path / 'out').exists()


def test_the_simulators_plant_file_is_never_a_start():
    with pytest.raises(CalibrationError, match="simulator's plant file"):
        resolve_start_file('plant_default.yaml')
    assert resolve_start_file('paper_appendix.yaml').name == 'paper_appendix.yaml'
