"""The driver (amplifier_sim, scenario external) as its own process, against commands and
parameter changes from other processes:

* the command source dies (a publisher process SIGKILLed): the drive ramps to 0 V (the output
  floor is the sensing excitation's bias) after command_timeout, at timeout_ramp_rate, as
  seen on /tplatform/applied_voltage, and /diagnostics says so;
* no topic, service or parameter drives it above its rating: commands of 5 kV, negative and
  NaN on /tplatform/voltage_command; rating-related parameters above the rating, alone, in
  sequence and atomically, through its set_parameters services: all rejected, the output
  never exceeds drive_voltage_limit (2.9 kV) nor the 3 kV rating.
"""
from __future__ import annotations

import math
import subprocess
import sys
import time

import numpy as np
import pytest

from reliability_support import get_parameters, param_client, parameter_msg, set_parameter
from live_pipeline.monitor import Monitor
from live_pipeline.processes import CONFIG, NodeRun, installed_executable, workspace_env

LIMIT_V = 2900.0          # drive_voltage_limit of config/hw_sim/amplifier_sim.yaml
RATING_V = 3000.0
BIAS_V = 120.0            # excitation_bias: the lowest drive while the excitation is on
TIMEOUT_S = 0.5           # command_timeout
RAMP_V_S = 5000.0         # timeout_ramp_rate

COMMAND_SOURCE = r'''
import sys, time, rclpy
from rclpy.qos import QoSProfile, ReliabilityPolicy
from tplatform_interfaces.msg import VoltageCommand
rclpy.init()
node = rclpy.create_node('command_source')
pub = node.create_publisher(VoltageCommand, '/tplatform/voltage_command',
                            QoSProfile(depth=10, reliability=ReliabilityPolicy.RELIABLE))
v = [float(sys.argv[1]), float(sys.argv[2])]
print('publishing', v, flush=True)
while True:
    msg = VoltageCommand()
    msg.header.stamp = node.get_clock().now().to_msg()
    msg.voltage = v
    pub.publish(msg)
    time.sleep(0.02)
'''


@pytest.fixture(scope='module')
def driver(rclpy_context, tmp_path_factory):
    work = tmp_path_factory.mktemp('driver')
    argv = [str(installed_executable('tplatform_hw_sim', 'amplifier_sim')), '--ros-args',
            '--params-file', str(CONFIG / 'hw_sim' / 'amplifier_sim.yaml'), '-p', 'scenario:=external',
            '-p', 'diagnostics_period:=0.2', '-p', 'autostart:=true']
    node = NodeRun('amplifier_sim', argv, work / 'amplifier_sim.log', workspace_env()).start()
    monitor = Monitor('driver_monitor', topics=('applied', 'diagnostics'))
    try:
        assert monitor.wait_for(lambda: len(monitor.all.applied) > 200, timeout=120.0), node.log()
        yield node, monitor, work
    finally:
        node.stop()
        monitor.close()


def _applied_since(monitor, t_ns: int) -> np.ndarray:
    """(recv_ns, stamp_ns, v1, v2) rows received after t_ns."""
    rows = [r for r in monitor.snapshot().applied if r[0] >= t_ns]
    return np.array(rows, dtype=np.float64).reshape(-1, 4)


def test_command_source_dies_drive_ramps_to_zero_after_the_timeout(driver):
    node, monitor, work = driver
    source = subprocess.Popen([sys.executable, '-c', COMMAND_SOURCE, '2000', '1500'],
                              stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                              env=workspace_env())
    try:
        reached = monitor.wait_for(lambda: (lambda a: a.size and a[-1, 2] > 1990.0)(
            _applied_since(monitor, time.time_ns() - 200_000_000)), timeout=60.0)
        assert reached, 'the driver did not follow the command source'
        t_kill = time.time_ns()
        source.kill()
        source.wait()
        floor = monitor.wait_for(lambda: (lambda a: a.size and np.all(a[-5:, 2:] <= BIAS_V + 1.0))(
            _applied_since(monitor, t_kill)), timeout=30.0)
    finally:
        if source.poll() is None:
            source.kill()
    a = _applied_since(monitor, t_kill)
    assert floor, f'drive did not ramp down: last {a[-3:] if a.size else a}\n{node.log()[-2000:]}'
    # in the driver's own time base (stamps): hold for the timeout, then a ramp, not a jump
    held = a[a[:, 2] > 1990.0]
    ramp = a[(a[:, 2] < 1990.0) & (a[:, 2] > BIAS_V + 1.0)]
    t_floor = a[np.argmax(np.all(a[:, 2:] <= BIAS_V + 1.0, axis=1)), 1]
    assert ramp.shape[0] > 10, 'the output jumped instead of ramping'
    slope = np.diff(ramp[:, 2]) / np.maximum(np.diff(ramp[:, 1]) * 1e-9, 1e-9)
    assert np.all(slope >= -RAMP_V_S * 1.01), f'ramp faster than timeout_ramp_rate: {slope.min():.0f} V/s'
    t_hold_end = held[-1, 1] if held.size else a[0, 1]
    ramp_s = (t_floor - t_hold_end) * 1e-9
    diags = [d for d in monitor.snapshot().diagnostics if d[0] >= t_kill and 'amplifier_sim' in d[1]]
    assert any('timeout' in d[3] for d in diags), 'the command timeout was not reported'
    wall_s = (a[np.argmax(np.all(a[:, 2:] <= BIAS_V + 1.0, axis=1)), 0] - t_kill) * 1e-9
    print(f'\nFAULT | command source SIGKILLed while commanding 2 kV | /diagnostics "command timeout" '
          f'| drive at the {BIAS_V:g} V floor {wall_s:.2f} s after the kill (wall), ramp '
          f'{ramp_s:.2f} s at <= {RAMP_V_S:g} V/s (expected {TIMEOUT_S:g} s hold + '
          f'{(2000 - BIAS_V) / RAMP_V_S:.2f} s) | none (no data is lost; the commands stop)')


def test_no_command_drives_above_the_rating(driver):
    node, monitor, _ = driver
    t0 = time.time_ns()
    for v in ([5000.0, 5000.0], [-100.0, -5.0], [math.nan, 1000.0], [3000.0, math.inf],
              [1e308, 2899.0]):
        for _ in range(10):
            monitor.publish_command(*v)
            time.sleep(0.02)
        time.sleep(0.1)
    time.sleep(0.3)
    a = _applied_since(monitor, t0)
    assert a.shape[0] > 100
    assert np.all(a[:, 2:] <= LIMIT_V + 1e-6), a[:, 2:].max()
    assert np.all(a[:, 2:] >= 0.0)
    assert a[:, 2:].max() == pytest.approx(LIMIT_V)          # 5 kV was clamped to the limit
    texts = ' | '.join(d[3] for d in monitor.snapshot().diagnostics if d[0] >= t0)
    assert 'clamped' in texts and 'rejected' in texts, texts
    assert node.alive()


def test_no_parameter_lifts_the_output_above_the_rating(driver):
    node, monitor, _ = driver
    set_cli, get_cli = param_client(monitor.node, 'amplifier_sim')
    assert set_cli.wait_for_service(timeout_sec=20.0)
    keys = ['amplifier_rating', 'drive_voltage_limit', 'excitation_amplitude', 'excitation_bias',
            'scenario_peak_voltage', 'excitation_enabled']
    before = get_parameters(get_cli, keys)
    for key, value in [('amplifier_rating', 5000.0), ('drive_voltage_limit', 3500.0),
                       ('drive_voltage_limit', 2950.0),          # + 100 V excitation > 3 kV
                       ('excitation_amplitude', 200.0), ('excitation_bias', 2950.0),
                       ('scenario_peak_voltage', 3000.0), ('drive_voltage_limit', math.inf)]:
        r = set_parameter(set_cli, key, value)
        assert not r.successful, f'{key} = {value} accepted'
        assert key in r.reason, r.reason
    # step by step: each change fine alone, the last one over the rating
    assert set_parameter(set_cli, 'excitation_amplitude', 50.0).successful
    assert set_parameter(set_cli, 'drive_voltage_limit', 2950.0).successful
    r = set_parameter(set_cli, 'excitation_amplitude', 100.0)
    assert not r.successful and 'amplifier_rating' in r.reason
    # atomically: two values that together exceed the rating
    from rcl_interfaces.srv import SetParametersAtomically
    atomic = monitor.node.create_client(SetParametersAtomically, '/amplifier_sim/set_parameters_atomically')
    assert atomic.wait_for_service(timeout_sec=10.0)
    fut = atomic.call_async(SetParametersAtomically.Request(parameters=[
        parameter_msg('drive_voltage_limit', 2990.0), parameter_msg('excitation_amplitude', 60.0)]))
    deadline = time.monotonic() + 10.0
    while not fut.done() and time.monotonic() < deadline:
        time.sleep(0.01)
    assert fut.done() and not fut.result().result.successful, fut.result()
    # what is in force can still not exceed the rating: command the maximum and look
    t0 = time.time_ns()
    for _ in range(20):
        monitor.publish_command(5000.0, 5000.0)
        time.sleep(0.02)
    time.sleep(0.3)
    a = _applied_since(monitor, t0)
    now = get_parameters(get_cli, keys)
    assert now['drive_voltage_limit'] + now['excitation_amplitude'] <= RATING_V
    assert np.all(a[:, 2:] <= now['drive_voltage_limit'] + 1e-6)
    # restore the file's values (other tests of this module use them)
    assert set_parameter(set_cli, 'drive_voltage_limit', before['drive_voltage_limit']).successful
    assert set_parameter(set_cli, 'excitation_amplitude', before['excitation_amplitude']).successful
    assert node.alive()
