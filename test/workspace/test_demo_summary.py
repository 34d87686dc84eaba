"""The demo's summary: what pose_estimator ran (from its own reports), and why a run without a
valid estimate had none, on synthetic runs (no live system)."""
from __future__ import annotations

from types import SimpleNamespace

import numpy as np

from tplatform_core import bagio
from tplatform_core import topics
from tplatform_estimation.cli import demo
from tplatform_estimation.cli.demo import NodeExit, RunRecord, Status

STARTUP = ('[INFO] [1.0] [pose_estimator]: estimating [q; q_dot] with EKF3, rk4 at 1000 Hz; '
           'noise: parameters (uncalibrated appendix values)')
RAN_VALUES = {
    'model': 'EKF3', 'integrator': 'rk4', 'update_rate [Hz]': '1000',
    'calibration': 'config/calibration', 'calibration_files': 'a.yaml,b.yaml',
    'noise_source': 'calibration EKF2_rk4_1000Hz (tuned, widened)', 'configuration_warnings': '',
}
NODES = ('amplifier_sim', 'capacitance_estimator', 'pose_estimator', 'recorder')
ALL_TOPICS = (topics.ELECTRICAL_TOPIC, topics.ACTUATOR_STATE_TOPIC, topics.STATE_TOPIC,
              topics.POSE_TOPIC, topics.GROUND_TRUTH_TOPIC, demo.DIAGNOSTICS_TOPIC)


def _logs(**override: str) -> dict[str, str]:
    logs = {n: f'[INFO] [1.0] [{n}]: running' for n in NODES}
    logs['pose_estimator'] = STARTUP
    logs.update(override)
    return logs


def _exits(**died: int) -> list[NodeExit]:
    return [NodeExit(n, died.get(n, 0), n in died) for n in NODES]


def _record(statuses=(), counts=None, valid=0, exits=None, logs=None) -> RunRecord:
    counts = {t: 100 for t in ALL_TOPICS} if counts is None else counts
    return RunRecord(counts, valid, {s.name: s for s in statuses},
                     _exits() if exits is None else exits, _logs() if logs is None else logs)


def _filter(level: int, message: str, **values: str) -> Status:
    return Status('pose_estimator: filter', level, message, {**RAN_VALUES, **values})


def _text(lines: list[str]) -> str:
    return '\n'.join(lines)


def test_what_ran_comes_from_the_filter_status_and_the_startup_line():
    text = _text(demo.ran_lines(_record([_filter(0, 'ok')], valid=10)))
    assert 'its /diagnostics' in text
    for value in ('EKF3', 'rk4', '1000', 'config/calibration', 'a.yaml,b.yaml',
                  'calibration EKF2_rk4_1000Hz (tuned, widened)'):
        assert value in text
    assert 'configuration warnings: none' in text     # reported empty
    assert 'estimating [q; q_dot] with EKF3, rk4 at 1000 Hz' in text
    assert '[INFO]' not in text


def test_missing_keys_and_missing_diagnostics_say_not_reported():
    partial = Status('pose_estimator: filter', 0, 'ok', {'model': 'EKF2'})
    lines = demo.ran_lines(_record([partial]))
    assert 'EKF2' in lines[1] and all(demo.NOT_REPORTED in ln for ln in lines[2:-1])
    counts = {t: 1 for t in ALL_TOPICS if t != demo.DIAGNOSTICS_TOPIC}
    lines = demo.ran_lines(_record(counts=counts, logs=_logs(pose_estimator='')))
    assert 'no /diagnostics in the bag' in lines[0]
    assert all(demo.NOT_REPORTED in ln for ln in lines[1:])


def test_invalid_filter_is_explained_by_its_last_status_and_recoveries():
    status = _filter(1, 'diverged: NIS above limit', recoveries_total='4',
                     last_recovery='divergence -> length map', messages_total='5000')
    rec = _record([status], counts={**{t: 100 for t in ALL_TOPICS}, topics.POSE_TOPIC: 0})
    text = _text(demo.explain_no_estimate(rec))
    assert '100 /tplatform/state messages, 0 of them valid; 0 /tplatform/pose messages' in text
    assert "pose_estimator's last status: WARN: diverged: NIS above limit" in text
    assert 'recoveries_total: 4' in text and 'last_recovery: divergence -> length map' in text
    assert 'never received' not in text and 'died' not in text


def test_missing_input_is_explained_by_the_capacitance_estimator():
    statuses = [_filter(1, 'not initialised', messages_total='0'),
                Status('capacitance_estimator: input /tplatform/electrical', 2, 'no input for 9 s'),
                Status('capacitance_estimator: actuator 1', 1, 'excitation too small')]
    counts = {**{t: 100 for t in ALL_TOPICS}, topics.ACTUATOR_STATE_TOPIC: 0}
    text = _text(demo.explain_no_estimate(_record(statuses, counts=counts)))
    assert 'pose_estimator never received /tplatform/actuator_state' in text
    assert 'capacitance_estimator: input /tplatform/electrical: ERROR: no input for 9 s' in text
    assert 'capacitance_estimator: actuator 1: WARN: excitation too small' in text
    assert 'amplifier_sim published nothing' not in text


def test_missing_input_without_diagnostics_uses_the_bag_counts():
    counts = {topics.STATE_TOPIC: 0, topics.ACTUATOR_STATE_TOPIC: 0, topics.ELECTRICAL_TOPIC: 0}
    text = _text(demo.explain_no_estimate(_record(counts=counts)))
    assert 'never received /tplatform/actuator_state' in text
    assert "capacitance_estimator's diagnostics are not in the bag" in text
    assert 'amplifier_sim published nothing' in text
    assert 'the bag has no /diagnostics' in text and 'estimating [q; q_dot]' in text   # log tail


def test_a_node_that_died_is_named_with_its_exit_code_and_log():
    log = '[INFO] [1.0] [capacitance_estimator]: running\nTraceback (most recent call last):\n' \
          'RuntimeError: length map is not monotonic'
    rec = _record([_filter(1, 'not initialised', messages_total='0')],
                  exits=_exits(capacitance_estimator=1), logs=_logs(capacitance_estimator=log))
    lines = demo.explain_no_estimate(rec)
    text = _text(lines)
    assert 'capacitance_estimator died during the run (exit code 1)' in text
    assert 'RuntimeError: length map is not monotonic' in text
    assert text.index('died during the run') < text.index("pose_estimator's last status")


def test_nodes_still_starting_are_named_not_blamed():
    logs = _logs(pose_estimator='Traceback\nKeyboardInterrupt', capacitance_estimator='')
    rec = _record(counts={t: 0 for t in ALL_TOPICS}, exits=_exits(), logs=logs)
    text = _text(demo.explain_no_estimate(rec))
    assert 'capacitance_estimator, pose_estimator had not finished starting' in text
    assert 'never received' not in text
    assert demo.stop_notes(RunRecord({}, 0, {}, [NodeExit('pose_estimator', -2, False)], logs)) == []


def test_stop_notes_name_nodes_that_failed_on_stop():
    rec = _record(exits=[NodeExit('capacitance_estimator', 1, False), NodeExit('recorder', 0, False)])
    assert demo.stop_notes(rec) == ['note: capacitance_estimator exited with code 1 when stopped '
                                    '(see its log)']


def test_startup_line_and_last_statuses():
    assert demo.startup_line('x\n' + STARTUP + '\n[INFO] later') == STARTUP[STARTUP.index('estimating'):]
    assert demo.startup_line('[INFO] nothing') is None
    kv = SimpleNamespace
    arrays = [SimpleNamespace(status=[kv(name='pose_estimator: filter', level=b'\x01'[0],
                                         message='first', values=[kv(key='model', value='EKF2')])]),
              SimpleNamespace(status=[kv(name='pose_estimator: filter', level=0, message='second',
                                         values=[kv(key='model', value='EKF3')])])]
    last = demo.last_statuses(arrays)
    assert last['pose_estimator: filter'] == Status('pose_estimator: filter', 0, 'second', {'model': 'EKF3'})


def _diagnostics(store, stamp: int, level: int, message: str):
    types = store.types
    status = types['diagnostic_msgs/msg/DiagnosticStatus'](
        level=level, name='pose_estimator: filter', message=message, hardware_id='tplatform',
        values=[types['diagnostic_msgs/msg/KeyValue'](key='model', value='EKF3'),
                types['diagnostic_msgs/msg/KeyValue'](key='messages_total', value='3')])
    return types['diagnostic_msgs/msg/DiagnosticArray'](header=bagio.header_msg(stamp), status=[status])


def _state(store, stamp: int, valid: bool):
    return store.types['tplatform_interfaces/msg/PlatformState'](
        header=bagio.header_msg(stamp, 'tplatform_base'), q=np.zeros(3), q_dot=np.zeros(3),
        covariance=np.zeros(36), model='EKF3', innovation=np.zeros(2), nis=float('nan'), valid=valid)


def test_read_bag_counts_states_and_keeps_the_last_diagnostics(tmp_path):
    store = bagio.typestore()
    path = tmp_path / 'bag'
    with bagio.BagWriter(path) as bag:
        bag.add_topic(topics.STATE_TOPIC, 'tplatform_interfaces/msg/PlatformState')
        bag.add_topic(demo.DIAGNOSTICS_TOPIC, 'diagnostic_msgs/msg/DiagnosticArray')
        for k in range(3):
            bag.write(topics.STATE_TOPIC, _state(store, 10**9 + k, valid=k == 2), 10**9 + k)
        bag.write(demo.DIAGNOSTICS_TOPIC, _diagnostics(store, 10**9, 1, 'initialising'), 10**9)
        bag.write(demo.DIAGNOSTICS_TOPIC, _diagnostics(store, 2 * 10**9, 1, 'diverged'), 2 * 10**9)
    content = demo.read_bag(path)
    assert content.counts == {topics.STATE_TOPIC: 3, demo.DIAGNOSTICS_TOPIC: 2}
    assert content.valid_states == 1 and not content.t_camera and not content.problems
    assert content.statuses['pose_estimator: filter'].message == 'diverged'
    assert content.statuses['pose_estimator: filter'].value('model') == 'EKF3'


def test_read_bag_of_a_run_that_wrote_none(tmp_path):
    content = demo.read_bag(tmp_path / 'bag')
    assert content.counts == {} and content.valid_states == 0
    assert 'was not written' in content.problems[0]
    text = _text(demo.explain_no_estimate(RunRecord(content.counts, 0, {}, _exits(), _logs(),
                                                    content.problems)))
    assert 'bag: ' in text and 'was not written' in text


# --------------------------------------------------------------------------- in a namespace

def test_a_run_in_a_namespace_reads_its_own_topics_and_statuses():
    ns_topics = [topics.qualified(t, 'robot_a') for t in
                 (topics.ELECTRICAL, topics.ACTUATOR_STATE, topics.STATE, topics.POSE,
                  topics.GROUND_TRUTH)]
    counts = {**{t: 100 for t in ns_topics}, demo.DIAGNOSTICS_TOPIC: 5,
              topics.qualified(topics.ACTUATOR_STATE, 'robot_a'): 0}
    statuses = [Status('robot_a/pose_estimator: filter', 1, 'not initialised', {'messages_total': '0'}),
                Status('robot_a/capacitance_estimator: input /robot_a/tplatform/electrical', 2,
                       'no input for 9 s'),
                # the other platform's, on the shared /diagnostics: not this run's
                Status('pose_estimator: filter', 0, 'ok', {'messages_total': '999'}),
                Status('capacitance_estimator: actuator 1', 0, 'valid')]
    rec = RunRecord(counts, 0, {s.name: s for s in statuses}, _exits(), _logs(), (), '/robot_a')
    assert rec.filter_status.message == 'not initialised'
    text = _text(demo.explain_no_estimate(rec))
    assert '100 /robot_a/tplatform/state messages' in text
    assert 'pose_estimator never received /robot_a/tplatform/actuator_state' in text
    assert 'robot_a/capacitance_estimator: input /robot_a/tplatform/electrical: ERROR' in text
    assert 'capacitance_estimator: actuator 1: OK' not in text
    assert '/robot_a/tplatform/pose 100' in demo.counts_line(rec)


def test_read_bag_takes_the_namespace_of_the_run(tmp_path):
    store = bagio.typestore()
    path = tmp_path / 'bag'
    mine, other = topics.qualified(topics.STATE, '/robot_a'), topics.qualified(topics.STATE)
    with bagio.BagWriter(path) as bag:
        for topic in (mine, other):
            bag.add_topic(topic, 'tplatform_interfaces/msg/PlatformState')
        bag.write(mine, _state(store, 10**9, valid=True), 10**9)
        for k in range(3):
            bag.write(other, _state(store, 10**9 + k, valid=True), 10**9 + k)
    assert demo.read_bag(path, '/robot_a').valid_states == 1
    assert demo.read_bag(path).valid_states == 3


def test_options_become_launch_arguments(tmp_path):
    args = demo.parser().parse_args(['--namespace', 'robot_a', '--no-sim', '--use-sim-time',
                                     '--integrator', 'rk45', '--seed', '3'])
    assert demo.launch_overrides(args, tmp_path / 'bag') == {
        'bag': str(tmp_path / 'bag'), 'record': 'true', 'seed': '3', 'integrator': 'rk45',
        'namespace': 'robot_a', 'sim': 'false', 'use_sim_time': 'true'}
    plain = demo.parser().parse_args([])
    assert demo.launch_overrides(plain, tmp_path / 'b') == {'bag': str(tmp_path / 'b'),
                                                            'record': 'true'}


def test_help_lists_the_launch_options_and_sim_time_needs_no_sim(capsys):
    text = demo.parser().format_help()
    for option in ('--namespace', '--no-sim', '--use-sim-time', '--integrator', '--seed',
                   'examples:', './tplatform demo --namespace robot_a'):
        assert option in text, option
    import pytest
    with pytest.raises(SystemExit):
        demo.main(['--use-sim-time'])
    assert '--use-sim-time needs --no-sim' in capsys.readouterr().err
