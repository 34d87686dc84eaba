"""The capacitance_estimator node as its own process: synthetic ElectricalSamples in,
ActuatorState and /diagnostics out, parameters validated (issue 5, 'Node')."""
from __future__ import annotations

import math
import subprocess
import threading
import time

import numpy as np
import pytest

from tplatform_estimation.rls import LengthMap, synthetic

TS = 1e-4
N = 10
STAMP0 = 1_765_000_000_000_000_000


def sample_length_map(path):
    coeffs = np.zeros((2, 2, 4))
    coeffs[:, 0, 0] = [0.001, 0.002]
    coeffs[:, 1, 0] = [0.0217, 0.0322]      # ~ l_DE per nF
    coeffs[:, 1, 1] = [1e-4, -1e-4]
    return LengthMap(coeffs, date='2026-12-14', source='test').save(path)


@pytest.fixture
def node_env(repo_root, tmp_path, start_node):
    from tplatform_testing import installed_executable
    exe = installed_executable('tplatform_estimation', 'capacitance_estimator')
    if not exe.exists():
        pytest.fail(f'{exe} is missing: build the workspace (./tplatform exec ...)')
    lmap_path = sample_length_map(tmp_path / 'length_map.yaml')
    proc = start_node('tplatform_estimation', 'capacitance_estimator', '--ros-args',
                      '--params-file', str(repo_root / 'config/estimation/capacitance_estimator.yaml'),
                      '-p', f'length_map_file:={lmap_path}', '-p', 'diagnostics_period:=0.2')
    return proc, LengthMap.load(lmap_path)


def make_message(rec, b, first_sequence=None):
    from tplatform_interfaces.msg import ElectricalSamples
    s = b * N
    msg = ElectricalSamples()
    seq = s if first_sequence is None else first_sequence
    msg.header.stamp.sec, msg.header.stamp.nanosec = divmod(STAMP0 + round(seq * TS * 1e9), 10**9)
    msg.sample_period = TS
    msg.first_sequence = seq
    msg.voltage_1 = rec.voltage[0, s:s + N].tolist()
    msg.current_1 = rec.current[0, s:s + N].tolist()
    msg.voltage_2 = rec.voltage[1, s:s + N].tolist()
    msg.current_2 = rec.current[1, s:s + N].tolist()
    return msg


def test_node_estimates_publishes_and_reports(rclpy_context, node_env):
    rclpy = rclpy_context
    import rclpy.executors
    from diagnostic_msgs.msg import DiagnosticArray
    from rclpy.qos import qos_profile_sensor_data
    from tplatform_interfaces.msg import ActuatorState, ElectricalSamples

    from tplatform_testing import spin_until

    proc, lmap = node_env
    rec = synthetic.simulate(0.6, (synthetic.ChannelSpec(),
                                   synthetic.ChannelSpec(capacitance=synthetic.constant(1.2e-9))),
                             seed=21)
    node = rclpy.create_node('capacitance_estimator_test')
    states: list = []
    diags: list = []
    try:
        pub = node.create_publisher(ElectricalSamples, '/tplatform/electrical', qos_profile_sensor_data)
        node.create_subscription(ActuatorState, '/tplatform/actuator_state', states.append,
                                 qos_profile_sensor_data)
        node.create_subscription(DiagnosticArray, '/diagnostics', diags.append, 10)
        assert spin_until(node, lambda: pub.get_subscription_count() > 0 and diags, timeout=30.0), \
            'node did not come up: ' + (proc.stop() if proc.proc.poll() is not None else '')
        n_blocks = rec.t.size // N
        messages = [make_message(rec, b) for b in range(n_blocks)]
        executor = rclpy.executors.SingleThreadedExecutor()
        executor.add_node(node)
        spinner = threading.Thread(target=executor.spin, daemon=True)
        spinner.start()
        try:
            next_time = time.monotonic()
            for msg in messages:                           # 1 kHz, as the driver would
                pub.publish(msg)
                next_time += 1e-3
                time.sleep(max(0.0, next_time - time.monotonic()))
            deadline = time.monotonic() + 5.0
            while time.monotonic() < deadline and not (
                    states and states[-1].last_sequence == rec.t.size - 1):
                time.sleep(0.05)
        finally:
            executor.shutdown()
            spinner.join(timeout=5.0)
            executor.remove_node(node)

        print(f'received {len(states)} of {n_blocks} actuator states')
        inputs = [st for arr in diags for st in arr.status if 'input' in st.name]
        print('node input diagnostics:', {v.key: v.value for v in inputs[-1].values})
        # Best effort on a shared, loaded machine: some blocks may be dropped on the way.
        assert len(states) > 0.5 * n_blocks
        for msg in states:
            stamp = msg.header.stamp.sec * 10**9 + msg.header.stamp.nanosec
            # stamped at the block's last sample
            assert stamp == STAMP0 + round((msg.last_sequence - (N - 1)) * TS * 1e9) + round((N - 1) * TS * 1e9)
            assert msg.last_sequence % N == N - 1
        last = states[-1]
        k = last.last_sequence
        assert list(last.valid) == [True, True]
        for j in range(2):
            assert last.capacitance[j] == pytest.approx(rec.capacitance[j, k], rel=0.005)
            assert last.resistance[j] == pytest.approx(rec.resistance[j, k], rel=0.1)
            assert last.drive_voltage[j] == pytest.approx(1500.0, abs=2.0)
            assert last.excitation_amplitude[j] == pytest.approx(100 / math.sqrt(2), rel=0.02)
            assert last.length[j] == pytest.approx(
                float(lmap.evaluate(j, last.capacitance[j], last.drive_voltage[j])), rel=1e-12)

        # A sequence gap and a duplicate: reported on /diagnostics with counters.
        diags.clear()
        pub.publish(make_message(rec, 5, first_sequence=rec.t.size + 50))
        pub.publish(make_message(rec, 5, first_sequence=rec.t.size + 50))

        gap_text = f'sequence gap: expected {rec.t.size}, got {rec.t.size + 50}'

        def input_values():
            inputs = [st for arr in diags for st in arr.status if 'input' in st.name]
            return {v.key: v.value for v in inputs[-1].values} if inputs else {}

        def reported():
            texts = [st.message for arr in diags for st in arr.status]
            # (the duplicate's text may be folded into a later report: its counter is certain)
            return (any(gap_text in t for t in texts)
                    and input_values().get('fault_duplicate_block_total') == '1')
        assert spin_until(node, reported, timeout=10.0), \
            [s.message for arr in diags for s in arr.status]
        kv = input_values()
        assert int(kv['fault_sequence_gap_total']) >= 1
        assert int(kv['fault_duplicate_block_total']) == 1
        assert int(kv['lost_samples_total']) >= 50
        print('node input diagnostics:', kv)
        names = {s.name for arr in diags for s in arr.status}
        assert {'capacitance_estimator: actuator 1', 'capacitance_estimator: actuator 2'} <= names
        assert float(kv['block_rate [1/s]']) >= 0.0 and 'processing_time_p50 [s]' in kv

        # Parameters: a value out of its range and an inconsistent pair are refused.
        from rcl_interfaces.srv import SetParameters
        from rclpy.parameter import Parameter
        cli = node.create_client(SetParameters, '/capacitance_estimator/set_parameters')
        assert cli.wait_for_service(timeout_sec=10.0)

        def set_param(name, value):
            req = SetParameters.Request(parameters=[Parameter(name, value=value).to_parameter_msg()])
            fut = cli.call_async(req)
            assert spin_until(node, fut.done, timeout=10.0)
            return fut.result().results[0]
        r = set_param('forgetting_factor', 1.5)
        assert not r.successful and 'forgetting_factor' in r.reason
        r = set_param('excitation_frequency', 6000.0)
        assert not r.successful and 'Nyquist' in r.reason
        r = set_param('forgetting_factor', 0.95)
        assert r.successful

        # A missing length map is accepted but said: lengths NaN, diagnostics explain.
        assert set_param('length_map_file', '/nonexistent/length_map.yaml').successful
        diags.clear()
        states.clear()
        seq0 = rec.t.size + 60
        for b in range(5):
            msg = make_message(rec, 10 + b, first_sequence=seq0 + b * N)
            pub.publish(msg)
        assert spin_until(node, lambda: len(states) == 5 and 'not found' in input_values().get(
            'length_map', ''), timeout=10.0)
        assert all(math.isnan(x) for m in states for x in m.length)
    finally:
        node.destroy_node()
    out = proc.stop()
    assert 'Traceback' not in out, out


def test_node_refuses_inconsistent_start_parameters(repo_root):
    from tplatform_testing import installed_executable
    exe = installed_executable('tplatform_estimation', 'capacitance_estimator')
    proc = subprocess.run([str(exe), '--ros-args', '-p', 'excitation_frequency:=6000.0'],
                          capture_output=True, text=True, timeout=60)
    assert proc.returncode == 2
    assert 'excitation_frequency' in proc.stderr and 'Nyquist' in proc.stderr


def test_node_help_has_example(repo_root):
    from tplatform_testing import installed_executable
    exe = installed_executable('tplatform_estimation', 'capacitance_estimator')
    proc = subprocess.run([str(exe), '--help'], capture_output=True, text=True, timeout=60)
    assert proc.returncode == 0
    assert 'Example:' in proc.stdout and '--params-file' in proc.stdout
