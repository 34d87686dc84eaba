"""The amplifier_sim node over ROS: commands above the rating are clamped and reported on
/diagnostics, a stale command ramps the drive to 0 V, and a parameter change that would let the
output exceed the rating is rejected (a valid one is accepted).

Needs the built workspace: ./tplatform exec python -m pytest test/hw_sim/test_node_safety.py
"""
from __future__ import annotations

import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
PLANT = ROOT / 'config' / 'platform' / 'paper_appendix.yaml'


def test_node_clamps_times_out_and_rejects_parameters(rclpy_context, start_node):
    rclpy = rclpy_context
    from diagnostic_msgs.msg import DiagnosticArray
    from rcl_interfaces.msg import Parameter, ParameterType, ParameterValue
    from rcl_interfaces.srv import SetParameters
    from rclpy.qos import QoSProfile, ReliabilityPolicy
    from tplatform_interfaces.msg import VoltageCommand

    proc = start_node('tplatform_hw_sim', 'amplifier_sim', '--ros-args', '-p', 'autostart:=true',
                      '-p', 'scenario:=external',
                      '-p', f'plant_file:={PLANT}', '-p', 'command_timeout:=0.3',
                      '-p', 'diagnostics_period:=0.5')
    node = rclpy.create_node('test_hw_sim_safety')
    applied: list = []
    diags: list = []
    # times are the messages' stamps (node clock): a busy subscriber may lag behind the stream
    node.create_subscription(VoltageCommand, '/tplatform/applied_voltage',
                             lambda m: applied.append((m.header.stamp.sec * 10**9
                                                       + m.header.stamp.nanosec, list(m.voltage))),
                             QoSProfile(depth=1000, reliability=ReliabilityPolicy.BEST_EFFORT))
    node.create_subscription(DiagnosticArray, '/diagnostics', lambda m: diags.extend(m.status), 10)
    pub = node.create_publisher(VoltageCommand, '/tplatform/voltage_command', 10)
    client = node.create_client(SetParameters, '/amplifier_sim/set_parameters')

    def spin(seconds: float) -> None:
        end = time.monotonic() + seconds
        while time.monotonic() < end:
            rclpy.spin_once(node, timeout_sec=0.02)

    def now_ns() -> int:
        return node.get_clock().now().nanoseconds

    def spin_past(t_ns: int, timeout: float = 30.0) -> None:
        """Spin until an applied_voltage stamped after t_ns has arrived."""
        end = time.monotonic() + timeout
        while not (applied and applied[-1][0] > t_ns) and time.monotonic() < end:
            rclpy.spin_once(node, timeout_sec=0.02)
        assert applied and applied[-1][0] > t_ns, 'applied_voltage stream stalled'

    def set_param(name: str, value: float):
        req = SetParameters.Request(parameters=[Parameter(name=name, value=ParameterValue(
            type=ParameterType.PARAMETER_DOUBLE, double_value=value))])
        fut = client.call_async(req)
        end = time.monotonic() + 10
        while not fut.done() and time.monotonic() < end:
            rclpy.spin_once(node, timeout_sec=0.05)
        return fut.result().results[0]

    try:
        end = time.monotonic() + 90
        while not applied and time.monotonic() < end:
            spin(0.1)
            assert proc.proc.poll() is None, proc.stop()
        assert applied and applied[-1][1] == [120.0, 120.0]     # bias only, no command yet
        t_cmd = 0
        # 1. above the rating: clamped to 2900 V and reported
        for _ in range(10):                                     # keep it fresh (timeout 0.3 s)
            pub.publish(VoltageCommand(voltage=[3500.0, 1000.0]))
            t_cmd = now_ns()
            spin(0.05)
        spin_past(t_cmd + 100_000_000)
        held = [pair for t, pair in applied if t_cmd < t < t_cmd + 250_000_000]
        assert held and all(pair == [2900.0, 1000.0] for pair in held)
        assert max(v for _, pair in applied for v in pair) <= 2900.0
        # 2. no further command: after 0.3 s the drive ramps at 5 kV/s to the bias (0.56 s)
        spin_past(t_cmd + 1_100_000_000)
        after = [pair for t, pair in applied if t > t_cmd + 950_000_000]
        assert after and all(pair == [120.0, 120.0] for pair in after)
        ramp = [pair[0] for t, pair in applied if t_cmd + 350_000_000 < t < t_cmd + 800_000_000]
        assert ramp and all(120.0 <= v < 2900.0 for v in ramp)
        assert all(b <= a for a, b in zip(ramp, ramp[1:]))     # monotone descent
        spin(1.0)                                               # diagnostics (0.5 s period)
        assert any('clamped' in s.message for s in diags), [s.message for s in diags]
        assert any('timeout' in s.message for s in diags), [s.message for s in diags]
        # 3. parameters: beyond the rating rejected with the reason, a valid one accepted
        assert client.wait_for_service(timeout_sec=10)
        res = set_param('drive_voltage_limit', 2950.0)
        assert not res.successful and 'amplifier_rating' in res.reason
        res = set_param('excitation_amplitude', 150.0)
        assert not res.successful
        assert set_param('scenario_peak_voltage', 2000.0).successful
        res = set_param('drive_voltage_limit', 2000.0)
        assert res.successful, res.reason
        for _ in range(5):
            pub.publish(VoltageCommand(voltage=[2500.0, 0.0]))
            t_cmd = now_ns()
            spin(0.05)
        spin_past(t_cmd + 100_000_000)
        assert applied[-1][1] == [2000.0, 120.0]
    finally:
        node.destroy_node()
        proc.stop()
