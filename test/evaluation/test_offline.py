"""The offline path of ``evaluate``: bag slices, the node-equivalent chain, the CLI and bad input."""
from __future__ import annotations

import json

import numpy as np
import pytest

from tplatform_testing import ROOT, copy_into_namespaces
from tplatform_core import bagio
from tplatform_core import topics
from tplatform_estimation.cli import evaluate as evaluate_cli
from tplatform_estimation.ekf.estimator import EstimatorStatus, PoseEstimator
from tplatform_estimation.evaluation.chain import SelfSensingChain
from tplatform_estimation.evaluation.inputs import InputsError, load_inputs
from tplatform_estimation.evaluation.recording import (RecordingError, load_recording,
                                                       scenario_name, slice_bag)
from tplatform_estimation.evaluation.run import evaluate_recording, fit_length_map_on
from tplatform_estimation.rls import CapacitanceEstimator

BAGS = ROOT / 'bags'


@pytest.fixture(scope='module')
def inputs_and_map():
    inputs = load_inputs()
    lmap = inputs.length_map or fit_length_map_on(load_recording(BAGS / 'sine'), inputs)
    return inputs, lmap


@pytest.fixture(scope='module')
def steps_slice(tmp_path_factory):
    path = tmp_path_factory.mktemp('slice') / 'steps_slice'
    n = slice_bag(BAGS / 'steps', path, 2.5)
    return path, n


def test_slice_keeps_the_recorded_messages(steps_slice):
    path, n = steps_slice
    full = [m for _, m in zip(range(n + 50), bagio.read_messages(BAGS / 'steps'))]
    part = list(bagio.read_messages(path))
    assert len(part) == n and 0 < n < len(full)
    for a, b in zip(part, full):
        assert (a.topic, a.log_time_ns) == (b.topic, b.log_time_ns)
    assert part[-1].log_time_ns - part[0].log_time_ns < 2.5e9
    rec = load_recording(path)
    assert scenario_name(path) == 'steps' and rec.title == 'Steps'
    assert rec.blocks == len([m for m in part if m.topic == topics.ELECTRICAL_TOPIC])
    assert np.all(np.diff(rec.stamp_ns) == 1_000_000) and np.all(np.diff(rec.t_camera) > 0)
    assert rec.q_camera.shape == (rec.t_camera.shape[0], 3) and 2.4 < rec.duration <= 2.5


def test_a_bag_recorded_in_a_namespace_reads_like_the_root_one(steps_slice, tmp_path):
    root = load_recording(steps_slice[0])
    one = load_recording(copy_into_namespaces(steps_slice[0], tmp_path / 'steps_a', ['/robot_a']))
    assert one.blocks == root.blocks and np.array_equal(one.stamp_ns, root.stamp_ns)
    assert np.array_equal(one.q_camera, root.q_camera)
    two = copy_into_namespaces(steps_slice[0], tmp_path / 'steps_ab', ['/robot_a', 'robot_b'])
    with pytest.raises(RecordingError, match=r'several namespaces \(/robot_a, /robot_b\)'):
        load_recording(two)
    chosen = load_recording(two, namespace='robot_b')
    assert np.array_equal(chosen.stamp_ns, root.stamp_ns)
    with pytest.raises(RecordingError, match='no /robot_c/tplatform/electrical topic'):
        load_recording(two, namespace='/robot_c')


def test_chain_makes_the_node_calls_in_node_order(steps_slice, inputs_and_map):
    """Reference: the two nodes' callbacks written out by hand (capacitance_estimator
    ._on_samples, pose_estimator._on_actuator_state) on fresh core objects."""
    inputs, lmap = inputs_and_map
    rec = load_recording(steps_slice[0])
    cfg = inputs.table_estimators()['EKF2']
    chain = SelfSensingChain(inputs.rls, lmap, {'EKF2': cfg})
    chain.feed(rec)
    got = chain.estimate_trace('EKF2')

    rls = CapacitanceEstimator(inputs.rls, lmap)
    pose = PoseEstimator(cfg)
    origin = None
    stamps, qs, covs = [], [], []
    for b in range(rec.blocks):
        v, i = rec.voltage[b], rec.current[b]
        res = rls.process_block(v[0], i[0], v[1], i[1], int(rec.first_sequence[b]),
                                int(rec.stamp_ns[b]), float(rec.sample_period[b]))
        if not res.accepted:
            continue
        origin = res.stamp_ns if origin is None else origin
        d = np.asarray(res.drive_voltage)
        rep = pose.step((res.stamp_ns - origin) * 1e-9, np.asarray(res.length), d * d,
                        [bool(x) for x in res.valid])
        if rep.steps > 0 or rep.status in (EstimatorStatus.INITIALISED, EstimatorStatus.RECOVERED):
            e = pose.estimate()
            stamps.append(origin + int(round(e.t * 1e9)))
            qs.append(e.q)
            covs.append(e.covariance[:3, :3])
    np.testing.assert_array_equal(got.stamp_ns, np.array(stamps))
    # the trace's pose covariance is the one the node publishes
    np.testing.assert_array_equal(got.pose_covariance, np.array(covs))
    np.testing.assert_array_equal(got.q, np.array(qs))
    act = chain.actuator_trace()
    assert act.stamp_ns.shape[0] == rec.blocks and act.rejected_blocks == 0
    assert got.stamp_ns.shape[0] == rec.blocks          # 1 kHz filter, one estimate per block


def test_evaluate_recording_scores_against_the_camera(steps_slice, inputs_and_map):
    inputs, lmap = inputs_and_map
    ev = evaluate_recording(load_recording(steps_slice[0]), inputs, lmap)
    assert set(ev.errors) == {'Model', 'EKF3', 'EKF2'}
    for label, err in ev.errors.items():
        assert err.samples > 250 and np.isfinite([err.q_x_mm, err.q_y_mm, err.alpha_deg]).all()
    recs = ev.records()
    assert {r['estimator'] for r in recs} == {'Model', 'EKF3', 'EKF2'}
    ekf2 = next(r for r in recs if r['estimator'] == 'EKF2')
    assert ekf2['model'] == 'EKF2' and ekf2['integrator'] == 'rk4' and ekf2['messages'] == 2500
    assert 0.0 < ekf2['real_time_factor'] < 10.0
    assert np.all(np.isfinite(ev.length_rms)) and np.all(ev.length_rms < 1e-3)


def test_cli_writes_table_json_and_figures(tmp_path, capsys):
    out = tmp_path / 'out'
    rc = evaluate_cli.main([str(BAGS / 'sine'), str(BAGS / 'steps'), '--max-duration', '3',
                            '--kinematic-stride', '6', '--out', str(out), '--quiet'])
    text = capsys.readouterr().out
    assert rc == 0, text
    assert '| Sine | q_x (mm) |' in text and '| Steps | q_x (mm) |' in text
    doc = json.loads((out / 'results.json').read_text())
    labels = sorted((r['scenario'], r['estimator']) for r in doc['records'])
    assert labels == sorted([(s, e) for s in ('sine', 'steps') for e in ('Model', 'EKF3', 'EKF2')]
                            + [('sine', 'Kinematic (from truth)'),
                               ('sine', 'Kinematic (from previous)')])
    assert doc['meta']['simulated'] is True and doc['meta']['max_duration_s'] == 3.0
    assert (out / 'table1.csv').read_text().startswith('scenario,dof,unit,Model,EKF3,EKF2')
    for name in ('fig5_sine.png', 'fig6_kinematic.png', 'fig7.png'):
        assert (out / name).read_bytes()[:8] == b'\x89PNG\r\n\x1a\n'


def test_cli_help_has_an_example(capsys):
    with pytest.raises(SystemExit) as exc:
        evaluate_cli.main(['--help'])
    assert exc.value.code == 0
    assert 'examples:' in capsys.readouterr().out


def test_bad_input_is_refused_with_a_clear_message(tmp_path, capsys, steps_slice):
    assert evaluate_cli.main([str(tmp_path / 'nope'), '--out', str(tmp_path / 'o')]) == 1
    assert 'does not exist' in capsys.readouterr().err
    no_camera = tmp_path / 'steps_no_camera'
    slice_bag(steps_slice[0], no_camera, 1.0, topics=(topics.ELECTRICAL_TOPIC,))
    with pytest.raises(RecordingError, match='/tplatform/ground_truth'):
        load_recording(no_camera)
    assert evaluate_cli.main([str(no_camera), '--out', str(tmp_path / 'o')]) == 1
    assert 'no /tplatform/ground_truth topic' in capsys.readouterr().err
    # a calibration folder without a calibration
    empty_cal = tmp_path / 'cal'
    empty_cal.mkdir()
    assert evaluate_cli.main([str(steps_slice[0]), '--calibration', str(empty_cal),
                              '--out', str(tmp_path / 'o'), '--quiet']) == 1
    assert 'holds neither estimator_noise.yaml nor noise_tuning.yaml' in capsys.readouterr().err
    # a calibration without a length map, and no bag to fit one on
    (empty_cal / 'noise_tuning.yaml').write_text('configurations: []\n')
    assert evaluate_cli.main([str(steps_slice[0]), '--calibration', str(empty_cal),
                              '--out', str(tmp_path / 'o'), '--quiet']) == 1
    assert 'no length_map.yaml' in capsys.readouterr().err
    with pytest.raises(InputsError, match='does not exist'):
        load_inputs(tmp_path / 'missing_cal')


def test_calibration_noise_files_are_read_and_checked(tmp_path):
    """The noise files of a calibration folder, read by the code the node uses: the step 6
    file wins over step 5's; diverged entries give no noise; bad values name the file."""
    (tmp_path / 'noise_tuning.yaml').write_text(
        'configurations:\n'
        '  - {model: EKF2, integrator: rk4, update_rate: 1000.0, diverged: false,\n'
        '     S_f_ekf2: [1.0e-9, 1.0e-7, 1.0e-3, 10.0], S_h: [1.0e-9, 2.0e-9]}\n'
        '  - {model: EKF3, integrator: fwe, update_rate: 400.0, diverged: true,\n'
        '     S_f_ekf3: [1, 1, 1, 1, 1, 1], S_h: [1.0e-9, 1.0e-9]}\n')
    inputs = load_inputs(tmp_path)
    cfg = inputs.estimator('EKF2', 'rk4', 1000.0)
    assert cfg.S_f_ekf2 == (1e-9, 1e-7, 1e-3, 10.0) and inputs.has_tuned_noise('EKF2', 'rk4', 1000)
    assert not inputs.has_tuned_noise('EKF3', 'fwe', 400.0)
    assert any('without the robust widening' in n for n in inputs.notes)
    with pytest.raises(InputsError, match='diverged'):
        inputs.estimator('EKF3', 'fwe', 400.0)
    (tmp_path / 'estimator_noise.yaml').write_text(
        'configurations:\n'
        '  - {model: EKF2, integrator: rk4, update_rate: 1000.0, origin: widened,\n'
        '     S_f_ekf2: [1.0e-9, 1.0e-7, 1.0e-2, 100.0], S_h: [1.0e-9, 2.0e-9]}\n')
    inputs = load_inputs(tmp_path)
    assert inputs.estimator('EKF2', 'rk4', 1000.0).S_f_ekf2 == (1e-9, 1e-7, 1e-2, 100.0)
    (tmp_path / 'estimator_noise.yaml').write_text(
        'configurations:\n  - {model: EKF2, integrator: rk4, update_rate: 1000.0, '
        'S_h: [-1.0, 1.0]}\n')
    with pytest.raises(InputsError, match="estimator_noise.yaml.*'S_h'"):
        load_inputs(tmp_path)


def test_a_bags_numbers_do_not_depend_on_the_other_bags(steps_slice, tmp_path):
    """evaluate BAG gives the same numbers for BAG whatever other bags are on the line:
    the noise and the length map are the calibration's (as the nodes run them), nothing is
    re-tuned on a calibration bag among the inputs."""
    from tplatform_estimation.evaluation.run import evaluate_bags
    sine = tmp_path / 'sine'
    slice_bag(BAGS / 'sine', sine, 2.5)
    inputs = load_inputs()
    alone = evaluate_bags([steps_slice[0]], inputs, log=lambda _s: None)
    together = evaluate_bags([sine, steps_slice[0]], inputs, log=lambda _s: None)
    rows_alone = [r for r in alone.records() if r['scenario'] == 'steps']
    rows_together = [r for r in together.records() if r['scenario'] == 'steps']
    keys = ('estimator', 'q_x_mm', 'q_y_mm', 'alpha_deg', 'samples')
    assert [tuple(r[k] for k in keys) for r in rows_alone] == \
        [tuple(r[k] for k in keys) for r in rows_together]
    assert {r['estimator'] for r in rows_alone} >= {'Model', 'EKF3', 'EKF2'}
    for label, choice in alone.noise.items():
        assert choice.config == together.noise[label].config
        assert choice.source.startswith(f'calibration {label}_')
