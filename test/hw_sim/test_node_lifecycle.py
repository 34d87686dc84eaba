"""amplifier_sim as a lifecycle node, as its own process: no high voltage until configured and
activated over ~/change_state, the drive ramps to its floor on deactivate before the streams
stop, a command given while inactive does not act on activation, and Ctrl-C ends the process
with 0 in every state.

Judged by the node's own reports (/diagnostics: lifecycle_state, blocks_published) and by the
applied-voltage stream made reliable by a QoS override, so that every block it published is
seen here. Needs the built workspace.
"""
from __future__ import annotations

import time
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
PLANT = ROOT / 'config' / 'platform' / 'paper_appendix.yaml'
FLOOR_V = 120.0          # excitation_bias: the lowest low-frequency output with the excitation on
RAMP_V_PER_BLOCK = 5.0   # timeout_ramp_rate 5 kV/s x 1 ms blocks


class Driver:
    """Client side of one amplifier_sim process: its lifecycle services, its driver status
    and its applied voltage, all spun from one test node."""

    def __init__(self, rclpy, node, ns: str = '') -> None:
        from diagnostic_msgs.msg import DiagnosticArray
        from lifecycle_msgs.srv import ChangeState, GetState
        from rclpy.qos import QoSProfile, ReliabilityPolicy
        from tplatform_interfaces.msg import ElectricalSamples, VoltageCommand

        self.rclpy, self.node = rclpy, node
        self.status_name = f"{ns.strip('/') + '/' if ns else ''}amplifier_sim: driver"
        self.applied: list[list[float]] = []
        self.electrical = 0
        self.reports: list[tuple[bytes, str, dict[str, str]]] = []   # (level, message, values)
        reliable = QoSProfile(depth=5000, reliability=ReliabilityPolicy.RELIABLE)
        node.create_subscription(VoltageCommand, f'{ns}/tplatform/applied_voltage',
                                 lambda m: self.applied.append(list(m.voltage)), reliable)
        node.create_subscription(ElectricalSamples, f'{ns}/tplatform/electrical',
                                 self._on_electrical, reliable)
        node.create_subscription(DiagnosticArray, '/diagnostics', self._on_diagnostics, 50)
        self.commands = node.create_publisher(VoltageCommand, f'{ns}/tplatform/voltage_command', 10)
        self.change = node.create_client(ChangeState, f'{ns}/amplifier_sim/change_state')
        self.get = node.create_client(GetState, f'{ns}/amplifier_sim/get_state')

    def _on_electrical(self, _msg) -> None:
        self.electrical += 1

    def _on_diagnostics(self, msg) -> None:
        for s in msg.status:
            if s.name == self.status_name:
                self.reports.append((s.level, s.message, {kv.key: kv.value for kv in s.values}))

    def spin_until(self, predicate, timeout: float, what: str) -> None:
        deadline = time.monotonic() + timeout
        while not predicate():
            assert time.monotonic() < deadline, f'timed out waiting for {what}'
            self.rclpy.spin_once(self.node, timeout_sec=0.05)

    def report_after(self, count: int, state: str, timeout: float = 30.0):
        """The first driver report after the ``count`` seen so far that is in ``state``."""
        def found():
            return next((r for r in self.reports[count:] if r[2].get('lifecycle_state') == state),
                        None)
        self.spin_until(lambda: found() is not None, timeout, f'a {state!r} driver report')
        return found()

    def call(self, client, request, timeout: float = 30.0):
        assert client.wait_for_service(timeout_sec=timeout), f'{client.srv_name} not offered'
        future = client.call_async(request)
        self.spin_until(future.done, timeout, f'{client.srv_name} to answer')
        return future.result()

    def transition(self, transition_id: int) -> bool:
        from lifecycle_msgs.msg import Transition
        from lifecycle_msgs.srv import ChangeState
        request = ChangeState.Request(transition=Transition(id=transition_id))
        return self.call(self.change, request).success

    def state(self) -> str:
        from lifecycle_msgs.srv import GetState
        return self.call(self.get, GetState.Request()).current_state.label


def _argv(ns: str = '', *extra: str) -> list[str]:
    """The driver in ``ns``, its streams made reliable (the overrides take resolved names)."""
    return ['--ros-args', *(['-r', f'__ns:={ns}'] if ns else []), '-p', 'scenario:=external',
            '-p', f'plant_file:={PLANT}', '-p', 'command_timeout:=60.0',
            '-p', 'diagnostics_period:=0.3',
            '-p', f'qos_overrides.{ns}/tplatform/applied_voltage.publisher.reliability:=reliable',
            '-p', f'qos_overrides.{ns}/tplatform/electrical.publisher.reliability:=reliable', *extra]


def _stopped_cleanly(proc) -> None:
    out = proc.stop(timeout=20.0)
    assert proc.proc.returncode == 0, out


def test_high_voltage_only_while_active_and_ramp_down_on_deactivate(rclpy_context, start_node):
    rclpy = rclpy_context
    from diagnostic_msgs.msg import DiagnosticStatus
    from lifecycle_msgs.msg import Transition
    from tplatform_interfaces.msg import VoltageCommand

    proc = start_node('tplatform_hw_sim', 'amplifier_sim', *_argv())
    node = rclpy.create_node('test_amplifier_lifecycle')
    d = Driver(rclpy, node)
    try:
        # unconfigured: up (it reports), WARN, publishing nothing
        level, message, values = d.report_after(0, 'unconfigured', timeout=90.0)
        assert level == DiagnosticStatus.WARN and message == 'unconfigured: no high voltage'
        assert d.state() == 'unconfigured'
        assert values['blocks_published'] == '0' and d.electrical == 0 and not d.applied

        # configure: simulator and publishers built, still nothing published
        assert d.transition(Transition.TRANSITION_CONFIGURE)
        assert d.state() == 'inactive'
        seen = len(d.reports)
        level, message, values = d.report_after(seen, 'inactive')
        d.report_after(len(d.reports), 'inactive')      # one more period: still quiet
        assert level == DiagnosticStatus.WARN and message == 'inactive: no high voltage'
        assert values['blocks_published'] == '0' and d.electrical == 0 and not d.applied
        # a command while inactive is not taken: activation must not jump to it
        for _ in range(3):
            d.commands.publish(VoltageCommand(voltage=[2900.0, 2900.0]))
            rclpy.spin_once(node, timeout_sec=0.05)
        d.report_after(len(d.reports), 'inactive')      # the node has had time to take them

        # activate: the streams start, at the floor (the inactive command was ignored)
        assert d.transition(Transition.TRANSITION_ACTIVATE)
        assert d.state() == 'active'
        d.spin_until(lambda: len(d.applied) >= 50 and d.electrical >= 50, 30.0, 'the streams')
        assert all(v == pytest.approx([FLOOR_V, FLOOR_V]) for v in d.applied)
        level, _, values = d.report_after(len(d.reports), 'active')
        assert int(values['commands']) == 0
        d.commands.publish(VoltageCommand(voltage=[1500.0, 1000.0]))
        d.spin_until(lambda: d.applied[-1] == pytest.approx([1500.0, 1000.0]), 30.0,
                     'the drive to reach the command')
        at_command = len(d.applied)

        # deactivate: answered once the drive is at its floor; every block is out by then
        assert d.transition(Transition.TRANSITION_DEACTIVATE)
        assert d.state() == 'inactive'
        level, message, values = d.report_after(len(d.reports), 'inactive')
        published = int(values['blocks_published'])
        d.spin_until(lambda: len(d.applied) >= published, 30.0, 'every published block')
        assert len(d.applied) == published and d.electrical == published
        tail = [v[0] for v in d.applied[at_command - 1:]]
        falling = [a - b for a, b in zip(tail, tail[1:]) if b > FLOOR_V + 1.0]
        # 1500 V -> 120 V at 5 V per block (the message holds a block's first sample, so the
        # block the ramp starts in has fallen one sample's 0.5 V)
        ramp = [step for step in falling if step > 0.0]
        assert len(ramp) > 250
        assert all(step <= RAMP_V_PER_BLOCK + 1e-9 for step in ramp)
        assert sum(step == pytest.approx(RAMP_V_PER_BLOCK) for step in ramp) >= len(ramp) - 1
        assert all(b <= a + 1e-9 for a, b in zip(tail, tail[1:]))      # never up on the way
        assert d.applied[-1] == pytest.approx([FLOOR_V, FLOOR_V])       # ended at the floor
        # then quiet: a later report has published nothing more
        _, _, later = d.report_after(len(d.reports), 'inactive')
        assert int(later['blocks_published']) == published and len(d.applied) == published
        _stopped_cleanly(proc)                          # Ctrl-C while inactive
    finally:
        node.destroy_node()


def test_ctrl_c_ends_the_process_with_0_unconfigured_and_active(rclpy_context, start_node):
    rclpy = rclpy_context
    # both at once (two namespaces), to pay the start-up only once
    idle = start_node('tplatform_hw_sim', 'amplifier_sim', *_argv('/idle'))
    live = start_node('tplatform_hw_sim', 'amplifier_sim', *_argv('/live', '-p', 'autostart:=true'))
    node = rclpy.create_node('test_amplifier_lifecycle_exit')
    d_idle, d_live = Driver(rclpy, node, '/idle'), Driver(rclpy, node, '/live')
    try:
        d_idle.report_after(0, 'unconfigured', timeout=90.0)
        d_live.report_after(0, 'active', timeout=90.0)  # autostart: configured and activated
        d_live.spin_until(lambda: d_live.electrical >= 20, 30.0, 'the autostarted stream')
        assert d_idle.electrical == 0
        _stopped_cleanly(idle)
        _stopped_cleanly(live)
    finally:
        node.destroy_node()
