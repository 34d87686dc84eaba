"""Two complete pipelines (amplifier_sim, capacitance_estimator, pose_estimator) at once, one in
/robot_a and one in /robot_b (every node started with ``--ros-args -r __ns:=NS``), on two
different scenarios: each pose_estimator estimates from its own namespace's stream and nothing
crosses.

* accuracy, measured from outside by one probe process per namespace
  (tools/live_accuracy_probe.py --namespace NS: the namespace's tplatform/pose against its
  tplatform/ground_truth, ending by the header stamps, never by a sleep): each pose agrees
  with its own camera and not with the other platform's, whose motion differs;
* the graph: every publisher and subscriber of a platform topic is a node of that topic's
  namespace, the root namespace has none, and the QoS overrides given by their resolved,
  namespaced names (qos_overrides./robot_a/tplatform/electrical...) took effect;
* the nodes' own /diagnostics: one shared topic, but every status carries its namespace in
  its name and hardware_id, reports its own scenario and input topic, and no filter dropped
  an out-of-order stamp (what a second, interleaved stream would cause).

Both pipelines run reliable deep queues into the estimators (the namespaced form of
RELIABLE_STREAM_PARAMS): six nodes share this machine's cores, and a starved best-effort
stream would make the accuracy a measure of the load, not of the separation.
"""
from __future__ import annotations

import json
import sys
import time
from pathlib import Path

import numpy as np
import pytest
from rclpy.qos import ReliabilityPolicy

from live_pipeline.monitor import Monitor
from live_pipeline.processes import (CONFIG, ROOT, LiveSystem, NodeRun, reliable_stream_params,
                                     workspace_env)
from tplatform_core import topics
from tplatform_core.ros.diagnostics import hardware_id, status_name
from tplatform_estimation.evaluation.metrics import pose_rms_errors

PROBE = ROOT / 'tools' / 'live_accuracy_probe.py'
#: namespace -> (scenario, seed): two motions that differ from the first second on.
PLATFORMS = {'/robot_a': ('steps', 3), '/robot_b': ('sine', 1)}
SETTLE_S = 2.0
DURATION_S = 8.0
#: Camera seconds the probe waits beyond the window for the poses: with reliable queues a
#: starved EKF lags instead of dropping, by seconds when six nodes share two cores.
POSE_LAG_S = 30.0
#: Own-camera bounds: generous against Table I (EKF2 alpha <= 0.6 deg, q_x <= 0.6 mm), since
#: two pipelines share the cores; the cross check needs a clear gap, not Table I.
OWN_ALPHA_DEG = 1.2
OWN_QX_MM = 1.2
#: The other platform's camera is this many times (and degrees) farther from a pose. A pose
#: fed by the other platform's stream would sit at that platform's own error (< OWN_ALPHA);
#: the two scenarios can pass close to each other for seconds, so the margin is 3x and OWN_ALPHA_DEG
#: (seen in a fresh-clone run: 1.53 deg against 0.41 deg own over 7 s).
CROSS_FACTOR = 3.0
CROSS_ALPHA_DEG = OWN_ALPHA_DEG
#: Wall-clock bound of a probe [s]: start-up (kernel cache loads on a busy machine) plus three
#: times the simulated span; the stamps, not this bound, end a normal run.
PROBE_TIMEOUT_S = 240.0 + 3.0 * (SETTLE_S + DURATION_S + POSE_LAG_S)


def _probe(ns: str, work: Path, env: dict[str, str]) -> NodeRun:
    argv = [sys.executable, str(PROBE), '--namespace', ns, '--duration', str(DURATION_S),
            '--settle', str(SETTLE_S), '--pose-lag', str(POSE_LAG_S),
            '--timeout', str(PROBE_TIMEOUT_S),
            '--save', str(work / 'streams.npz')]
    return NodeRun(f'probe{ns.replace("/", "_")}', argv, work / 'logs' / 'probe.log', env)


def _result(run: NodeRun) -> dict | None:
    for line in reversed(run.log().splitlines()):
        if line.startswith('{'):
            return json.loads(line)
    return None


def _logs(systems: dict[str, LiveSystem], probes: dict[str, NodeRun]) -> str:
    runs = [r for s in systems.values() for r in s.nodes.values()] + list(probes.values())
    return '\n'.join(f'--- {r.log_path}\n{r.log()[-1500:]}' for r in runs)


@pytest.fixture(scope='module')
def two_platforms(rclpy_context, tmp_path_factory):
    """Both pipelines and their probes run until both probes have decided (by the stamps);
    yields (systems, probe results, saved streams, last statuses by name, monitor)."""
    env = workspace_env()
    length_map = CONFIG / 'calibration' / 'length_map.yaml'
    systems, probes, works = {}, {}, {}
    for ns, (scenario, seed) in PLATFORMS.items():
        works[ns] = tmp_path_factory.mktemp(ns.strip('/'))
        systems[ns] = LiveSystem(works[ns], length_map, scenario=scenario, seed=seed, ekf=True,
                                 recorder=False, params=reliable_stream_params(ns),
                                 env=env, namespace=ns)
        probes[ns] = _probe(ns, works[ns], env)
    monitor = Monitor('namespaces_monitor', topics=('diagnostics',))
    try:
        for ns in PLATFORMS:
            probes[ns].start()
            systems[ns].start()
        deadline = time.monotonic() + PROBE_TIMEOUT_S + 30.0
        while any(p.alive() for p in probes.values()) and time.monotonic() < deadline:
            dead = {ns: s.dead() for ns, s in systems.items() if s.dead()}
            assert not dead, f'nodes died: {dead}\n' + _logs(systems, probes)
            time.sleep(0.5)        # polling the probes' exit, not a wait for the result
        results = {ns: _result(p) for ns, p in probes.items()}
        assert all(r is not None for r in results.values()), \
            f'a probe gave no result: {results}\n' + _logs(systems, probes)
        streams = {ns: np.load(works[ns] / 'streams.npz') for ns in PLATFORMS}
        last: dict[str, tuple] = {}
        for row in monitor.snapshot().diagnostics:
            last[row[1]] = row
        yield systems, results, streams, last, monitor
    finally:
        for p in probes.values():
            p.stop()
        for s in systems.values():
            s.stop()
        monitor.close()


def _short(ns: str) -> str:
    return ns.strip('/')


@pytest.mark.parametrize('ns', list(PLATFORMS))
def test_each_pose_agrees_with_its_own_camera(two_platforms, ns):
    _, results, _, _, _ = two_platforms
    r = results[ns]
    brief = {k: v for k, v in r.items() if k != 'diagnostics'}
    assert r['status'] == 'ok' and r['poses'] > 0 and not r['nonfinite_poses'], brief
    assert r['compared'] >= 0.9 * r['frames'] > 0, brief
    assert r['alpha_deg'] <= OWN_ALPHA_DEG and r['q_x_mm'] <= OWN_QX_MM, brief
    print(f'\n{ns} ({PLATFORMS[ns][0]}): alpha {r["alpha_deg"]:.3f} deg, q_x {r["q_x_mm"]:.3f} mm, '
          f'{r["poses"]} poses, {r["compared"]} frames compared')


def test_no_pose_follows_the_other_platform(two_platforms):
    _, results, streams, _, _ = two_platforms
    (a, b) = PLATFORMS
    t0 = min(streams[a]['frames'][0, 0], streams[b]['frames'][0, 0])

    def rms(poses_of: str, camera_of: str):
        poses, frames = streams[poses_of]['poses'], streams[camera_of]['frames']
        return pose_rms_errors((frames[:, 0] - t0) * 1e-9, frames[:, 1:],
                               (poses[:, 0] - t0) * 1e-9, poses[:, 1:], skip_s=SETTLE_S)

    own = {ns: rms(ns, ns) for ns in (a, b)}
    cross = {a: rms(a, b), b: rms(b, a)}
    for ns in (a, b):
        assert cross[ns].samples > 100, (ns, cross[ns])
        print(f'\n{ns} poses: alpha {own[ns].alpha_deg:.2f} deg against its camera, '
              f'{cross[ns].alpha_deg:.2f} deg against the other platform\'s')
        assert cross[ns].alpha_deg >= max(CROSS_FACTOR * own[ns].alpha_deg, CROSS_ALPHA_DEG), \
            (ns, own[ns], cross[ns])


def test_every_endpoint_of_a_platform_topic_is_in_that_namespace(two_platforms):
    _, _, _, _, monitor = two_platforms
    node = monitor.node
    for ns in PLATFORMS:
        for rel in (topics.ELECTRICAL, topics.ACTUATOR_STATE, topics.STATE, topics.POSE,
                    topics.GROUND_TRUTH):
            name = topics.qualified(rel, ns)
            infos = node.get_publishers_info_by_topic(name) + node.get_subscriptions_info_by_topic(name)
            assert infos, f'no endpoint on {name}'
            assert {i.node_namespace for i in infos} == {ns}, \
                (name, [(i.node_namespace, i.node_name) for i in infos])
        # one driver, one RLS and one EKF per namespace: none listens to the other's stream
        electrical = topics.qualified(topics.ELECTRICAL, ns)
        assert [i.node_name for i in node.get_publishers_info_by_topic(electrical)] == ['amplifier_sim']
        assert [i.node_name for i in node.get_subscriptions_info_by_topic(
            topics.qualified(topics.ACTUATOR_STATE, ns))] == ['pose_estimator']
    for rel in topics.PLATFORM_TOPICS:       # nothing is left in the root namespace
        name = topics.qualified(rel)
        infos = node.get_publishers_info_by_topic(name) + node.get_subscriptions_info_by_topic(name)
        # but the monitor's own command publisher (a root-namespace node of this process)
        assert [i.node_name for i in infos if i.node_name != node.get_name()] == [], name


def test_qos_overrides_by_resolved_name_took_effect(two_platforms):
    _, _, _, _, monitor = two_platforms
    node = monitor.node
    for ns in PLATFORMS:
        electrical = topics.qualified(topics.ELECTRICAL, ns)
        actuator = topics.qualified(topics.ACTUATOR_STATE, ns)
        endpoints = (node.get_publishers_info_by_topic(electrical)
                     + node.get_subscriptions_info_by_topic(electrical)
                     + node.get_publishers_info_by_topic(actuator)
                     + node.get_subscriptions_info_by_topic(actuator))
        for info in endpoints:
            assert info.qos_profile.reliability == ReliabilityPolicy.RELIABLE, \
                (info.node_name, info.topic_type, ns)


@pytest.mark.parametrize('ns', list(PLATFORMS))
def test_statuses_on_the_shared_diagnostics_name_their_namespace(two_platforms, ns):
    _, _, _, last, _ = two_platforms
    scenario = PLATFORMS[ns][0]
    electrical = topics.qualified(topics.ELECTRICAL, ns)
    expected = {
        status_name(ns, 'amplifier_sim', 'driver'): hardware_id(ns, 'tplatform/amplifier'),
        status_name(ns, 'capacitance_estimator', 'actuator 1'): hardware_id(ns, 'tplatform/dea1'),
        status_name(ns, 'capacitance_estimator', 'actuator 2'): hardware_id(ns, 'tplatform/dea2'),
        status_name(ns, 'capacitance_estimator', f'input {electrical}'): hardware_id(ns, 'tplatform'),
        status_name(ns, 'pose_estimator', 'filter'): hardware_id(ns, 'tplatform'),
    }
    assert set(expected) <= set(last), sorted(last)
    for name, hwid in expected.items():
        assert last[name][6] == hwid and hwid.startswith(_short(ns) + '/'), (name, last[name][6])
    assert last[status_name(ns, 'amplifier_sim', 'driver')][4]['scenario'] == scenario
    ekf = last[status_name(ns, 'pose_estimator', 'filter')][4]
    assert int(ekf['messages_total']) > 0
    assert ekf['dropped_timestamps_total'] == '0', ekf     # an interleaved stream goes backwards
    rls = last[status_name(ns, 'capacitance_estimator', f'input {electrical}')][4]
    assert rls['blocks_rejected_total'] == '0', rls


def test_no_status_is_left_without_a_namespace(two_platforms):
    _, _, _, last, _ = two_platforms
    prefixes = tuple(f'{_short(ns)}/' for ns in PLATFORMS)
    assert all(name.startswith(prefixes) for name in last), sorted(last)


def test_qos_override_names_are_the_resolved_topic_names():
    assert reliable_stream_params('robot_a')['amplifier_sim'] == {
        'qos_overrides./robot_a/tplatform/electrical.publisher.reliability': 'reliable',
        'qos_overrides./robot_a/tplatform/electrical.publisher.depth': '5000'}
    root = reliable_stream_params()
    assert root['pose_estimator'] == {
        'qos_overrides./tplatform/actuator_state.subscription.reliability': 'reliable',
        'qos_overrides./tplatform/actuator_state.subscription.depth': '5000'}
    assert set(root['capacitance_estimator']) == {
        f'qos_overrides./tplatform/{t}.{e}.{p}' for t, e in (('electrical', 'subscription'),
                                                             ('actuator_state', 'publisher'))
        for p in ('reliability', 'depth')}
