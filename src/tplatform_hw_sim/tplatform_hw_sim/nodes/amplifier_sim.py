"""amplifier_sim: the simulated two-channel HV amplifier driver with the T-Platform behind it.

Stands in for the real hardware: publishes 10 kHz voltage/current monitor samples
in blocks on tplatform/electrical (ElectricalSamples, sensor-data QoS), the drive
actually applied on tplatform/applied_voltage, and the camera's ground truth on
tplatform/ground_truth; follows tplatform/voltage_command when
scenario:=external. The names are relative to the node's namespace (/tplatform/... in the
root namespace, /robot_a/tplatform/... with ``-r __ns:=/robot_a``), as a real driver's are,
so that each platform's driver publishes into its own namespace. The simulation itself is
tplatform_hw_sim.simulator (no rclpy); this node only paces it on the node clock and
translates.

Pacing: a thread produces block k when the node clock passes the time its last
sample is complete (start + (k + 1) N T_s) and publishes it at once; it never
skips a block (a late block is published late, the lag is measured and reported
on /diagnostics with p50/p99/max every diagnostics_period, and on events:
command clamped, rejected or timed out).

Example:
    ros2 run tplatform_hw_sim amplifier_sim --ros-args \\
        --params-file config/hw_sim/amplifier_sim.yaml -p scenario:=steps
"""
from __future__ import annotations

import collections
import sys
import threading
import time

import numpy as np
import rclpy
from diagnostic_msgs.msg import DiagnosticStatus
from rcl_interfaces.msg import SetParametersResult
from rclpy._rclpy_pybind11 import RCLError
from rclpy.node import Node
from rclpy.parameter import Parameter
from rclpy.qos import QoSProfile, ReliabilityPolicy, qos_profile_sensor_data
from rclpy.qos_overriding_options import QoSOverridingOptions

from tplatform_core import topics
from tplatform_core.cdr import MessageTemplate
from tplatform_core.params import ParameterError
from tplatform_core.ros.cli import run_node
from tplatform_core.ros.diagnostics import (DiagnosticsReporter, NumericsTimer, PeriodSummary,
                                            key_values)
from tplatform_core.ros.parameters import DeclaredParameters
from tplatform_hw_sim.camera import CameraFrame
from tplatform_hw_sim.messages import BASE_FRAME
from tplatform_hw_sim.parameters import AMPLIFIER_SIM_PARAMS, NODE_NAME, check_rating
from tplatform_hw_sim.simulator import BlockOutput, HardwareSimulator
from tplatform_interfaces.msg import CameraMeasurement, ElectricalSamples, VoltageCommand

NS = 1_000_000_000
#: Lag above which the diagnostics level is WARN / ERROR [s] (the service aims at p99 < 5 ms).
LAG_WARN_S = 5e-3
LAG_ERROR_S = 50e-3


SAMPLE_FIELDS = ('voltage_1', 'current_1', 'voltage_2', 'current_2')


def _plain(value):
    return value.tolist() if hasattr(value, 'tolist') else value


class AmplifierSim(Node):
    def __init__(self) -> None:
        super().__init__(NODE_NAME)
        self._lock = threading.Lock()
        self.params = DeclaredParameters(self, AMPLIFIER_SIM_PARAMS, on_change=self._on_change)
        values = dict(self.params.values)
        check_rating(values)          # a bad start-up file is a configuration error
        # warm up the compiled kernels on a throw-away copy, so that the first real block,
        # due one block after start, is not late by the numba cache load
        HardwareSimulator(values).next_block()
        start_ns = self.get_clock().now().nanoseconds
        self.sim = HardwareSimulator(values, start_ns=start_ns)
        self.add_on_set_parameters_callback(self._check_rating)
        # Sensor-data QoS by default, as a DAQ driver; overridable by parameters
        # (qos_overrides.<resolved name>.publisher.reliability etc., e.g.
        # qos_overrides./tplatform/electrical.publisher.depth in the root namespace) for
        # lossless runs.
        overridable = QoSOverridingOptions.with_default_policies()
        self.pub_electrical = self.create_publisher(ElectricalSamples, topics.ELECTRICAL,
                                                    qos_profile_sensor_data,
                                                    qos_overriding_options=overridable)
        self.pub_applied = self.create_publisher(VoltageCommand, topics.APPLIED_VOLTAGE,
                                                 qos_profile_sensor_data,
                                                 qos_overriding_options=overridable)
        self.pub_camera = self.create_publisher(CameraMeasurement, topics.GROUND_TRUTH,
                                                qos_profile_sensor_data,
                                                qos_overriding_options=overridable)
        self.create_subscription(VoltageCommand, topics.VOLTAGE_COMMAND, self._on_command,
                                 QoSProfile(depth=10, reliability=ReliabilityPolicy.RELIABLE))
        self._pending: collections.deque[CameraFrame] = collections.deque()
        # the outputs are CDR templates (tplatform_core.cdr) filled in place and published
        # raw: no message objects per block (the electrical one is rebuilt if n changes)
        self._out_electrical: MessageTemplate | None = None
        self._out_applied = MessageTemplate(VoltageCommand)
        self._out_camera = MessageTemplate(CameraMeasurement, {'header.frame_id': BASE_FRAME})
        self._numerics = NumericsTimer()        # measured in the pacing thread
        self._blocks = 0
        self._frames = 0
        self._max_lag = 0.0
        self._was_timed_out = False
        self._failure = ''
        # counted and sampled from the pacing thread, reported from the executor's
        self._diagnostics = DiagnosticsReporter(self, self._statuses,
                                                float(values['diagnostics_period']))
        self._running = True
        self._thread = threading.Thread(target=self._pace, name='amplifier_sim_pacing',
                                        daemon=True)
        self._thread.start()
        plant = values['plant_file'] or 'config/platform/plant_default.yaml'
        self.get_logger().info(
            f"simulating scenario {values['scenario']!r}, {1 / self.sim.ts:.0f} Hz in blocks of "
            f'{self.sim.n}, plant {plant}; rest state q = {np.round(self.sim.x0[:3], 5).tolist()}')

    # -- parameters ----------------------------------------------------------------------------
    def _check_rating(self, params: list[Parameter]) -> SetParametersResult:
        changes = {p.name: _plain(p.value) for p in params if p.name in AMPLIFIER_SIM_PARAMS}
        try:
            with self._lock:
                self.sim.check_update(changes)
        except ParameterError as exc:
            return SetParametersResult(successful=False, reason=str(exc))
        return SetParametersResult(successful=True)

    def _on_change(self, changed: dict) -> None:
        with self._lock:
            self.sim.reconfigure(changed)
        if 'diagnostics_period' in changed:
            self._diagnostics.set_period(float(changed['diagnostics_period']))
        self.get_logger().info(f'parameters changed: {changed}')

    # -- commands ----------------------------------------------------------------------------
    def _on_command(self, msg: VoltageCommand) -> None:
        with self._lock:
            # received at the amplifier's own time (its next sample), not the wall clock: the
            # command timeout then counts the amplifier's time even while the simulation lags
            # the wall clock on a starved machine (by the wall clock it would fire late by the lag)
            report = self.sim.command(np.asarray(msg.voltage, dtype=np.float64),
                                      self.sim.time_ns)
            ignored = self.sim.values['scenario'] != 'external'
        if not report.accepted or report.clamped or report.rate_limited:
            text = ('rejected: ' if not report.accepted else '') + report.reason
            if ignored:
                text += f" (ignored: scenario is {self.sim.values['scenario']!r})"
            self.get_logger().warning(f'voltage_command {list(msg.voltage)}: {text}',
                                      throttle_duration_sec=1.0)
            self._diagnostics.event(f'voltage_command: {text}')

    # -- pacing ----------------------------------------------------------------------------------
    def _pace(self) -> None:
        clock = self.get_clock()
        while self._running and rclpy.ok():
            with self._lock:
                ready = self.sim.time_ns + self.sim.n * self.sim.ts_ns
            wait = (ready - clock.now().nanoseconds) / NS
            if wait > 0.0:
                time.sleep(wait)
                continue
            try:
                with self._lock:
                    self._numerics.start()
                    out = self.sim.next_block()
                    self._numerics.stop()
                    timed_out = self.sim.timed_out
            except FloatingPointError as exc:
                # no more data: say so on /diagnostics (ERROR) rather than go quiet
                self.get_logger().fatal(f'simulation failed, publishing stopped: {exc}')
                self._failure = str(exc)
                self._running = False
                self._diagnostics.publish(event=True)
                break
            try:
                self._publish_block(out)
            except RCLError:
                if not rclpy.ok():       # shutting down: the context went away under us
                    break
                raise
            now = clock.now().nanoseconds
            lag = (now - out.electrical.ready_ns) / NS
            self._diagnostics.state.sample('lag', lag)
            self._max_lag = max(self._max_lag, lag)
            if timed_out != self._was_timed_out:
                self._was_timed_out = timed_out
                self._diagnostics.event('command timeout: drive ramping to 0 V' if timed_out
                                        else 'command timeout cleared')

    def _publish_block(self, out: BlockOutput) -> None:
        b = out.electrical
        n = b.voltage_1.shape[0]
        msg = self._out_electrical
        if msg is None or msg['voltage_1'].shape[0] != n:
            msg = self._out_electrical = MessageTemplate(
                ElectricalSamples, {name: n for name in SAMPLE_FIELDS})
        msg.set_stamp(b.stamp_ns)
        msg.set('sample_period', b.sample_period)
        msg.set('first_sequence', b.first_sequence)
        msg['voltage_1'][:] = b.voltage_1
        msg['current_1'][:] = b.current_1
        msg['voltage_2'][:] = b.voltage_2
        msg['current_2'][:] = b.current_2
        self.pub_electrical.publish(msg.tobytes())
        applied = self._out_applied
        applied.set_stamp(out.applied.stamp_ns)
        applied['voltage'][:] = out.applied.voltage
        self.pub_applied.publish(applied.tobytes())
        self._blocks += 1
        self._pending.extend(out.frames)
        now = self.get_clock().now().nanoseconds
        cam = self._out_camera
        while self._pending and self._pending[0].publish_ns <= now:
            frame = self._pending.popleft()
            cam.set_stamp(frame.stamp_ns)
            cam['q'][:] = frame.q
            cam['length'][:] = frame.length
            self.pub_camera.publish(cam.tobytes())
            self._frames += 1

    # -- diagnostics -------------------------------------------------------------------------
    def _statuses(self, period: PeriodSummary) -> list[DiagnosticStatus]:
        with self._lock:
            counters = self.sim.counters.as_dict()
            timed_out = self.sim.timed_out
            scenario = self.sim.values['scenario']
            sequence = self.sim.sequence
        # hardware: this platform's (simulated) amplifier, under the node's namespace
        status = DiagnosticStatus(name=self._diagnostics.status_name('driver'),
                                  hardware_id=self._diagnostics.hardware_id('tplatform/amplifier'))
        lag = period.spread('lag')
        level, message = DiagnosticStatus.OK, 'publishing on time'
        if lag.p99 > LAG_ERROR_S:          # NaN (no block this period) compares False
            level, message = DiagnosticStatus.ERROR, f'publishing late: lag p99 {lag.p99 * 1e3:.1f} ms'
        elif lag.p99 > LAG_WARN_S:
            level, message = DiagnosticStatus.WARN, f'publishing late: lag p99 {lag.p99 * 1e3:.1f} ms'
        if timed_out:
            level = max(level, DiagnosticStatus.WARN)
            message = 'command timeout: drive at/ramping to 0 V; ' + message
        if period.events:
            level = max(level, DiagnosticStatus.WARN)
            message = period.events[-1] + '; ' + message
        if self._failure:
            level = DiagnosticStatus.ERROR
            message = f'simulation failed, not publishing: {self._failure}'
        status.level = level
        status.message = message
        values = {'scenario': scenario, 'blocks_published': self._blocks,
                  'frames_published': self._frames, 'next_sequence': sequence,
                  'lag_p50_ms': lag.p50 * 1e3, 'lag_p99_ms': lag.p99 * 1e3,
                  'lag_max_ms_since_start': self._max_lag * 1e3, 'timed_out': timed_out,
                  'events_since_last_report': period.event_count,
                  'cpu_share': period.cpu_share, **self._numerics.values(), **counters}
        status.values = key_values(values)
        return [status]

    def stop(self) -> None:
        self._running = False
        if self._thread.is_alive():
            self._thread.join(timeout=2.0)


def main(argv: list[str] | None = None) -> int:
    return run_node(AmplifierSim, __doc__, argv, name='amplifier_sim',
                    startup_errors=(ParameterError, FileNotFoundError, ValueError),
                    on_stop=AmplifierSim.stop)


if __name__ == '__main__':
    sys.exit(main())
