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

Lifecycle (a managed node, as a real HV driver should be): high voltage only while active.
Unconfigured and inactive it publishes nothing on the electrical, applied-voltage and camera
topics and drives nothing; configure builds the simulator and publishers, activate starts
the pacing (the sample clock starts then; an old voltage command is forgotten), deactivate
ramps the drive to its floor at timeout_ramp_rate, publishing, and then stops; cleanup
releases the simulator; shutdown, from any state, ramps down first. /diagnostics reports
the state in every state. autostart:=true (the launch file, the demo) configures and
activates at start-up; without it an operator brings the driver up by hand:
    ros2 lifecycle set /amplifier_sim configure
    ros2 lifecycle set /amplifier_sim activate

Example:
    ros2 run tplatform_hw_sim amplifier_sim --ros-args \\
        --params-file config/hw_sim/amplifier_sim.yaml -p scenario:=steps -p autostart:=true
"""
from __future__ import annotations

import collections
import functools
import sys
import threading
import time
import traceback
from collections.abc import Callable

import numpy as np
import rclpy
from diagnostic_msgs.msg import DiagnosticStatus
from rcl_interfaces.msg import SetParametersResult
from rclpy._rclpy_pybind11 import RCLError
from rclpy.lifecycle import LifecycleNode, LifecyclePublisher, LifecycleState, TransitionCallbackReturn
from rclpy.parameter import Parameter
from rclpy.qos import QoSProfile, ReliabilityPolicy, qos_profile_sensor_data
from rclpy.qos_overriding_options import QoSOverridingOptions
from rclpy.subscription import Subscription

from tplatform_core import topics
from tplatform_core.cdr import MessageTemplate
from tplatform_core.params import ParameterError
from tplatform_core.ros.cli import run_node
from tplatform_core.ros.diagnostics import (DiagnosticsReporter, NumericsTimer, PeriodSummary,
                                            key_values)
from tplatform_core.ros.node_time import NodeTime
from tplatform_core.ros.parameters import DeclaredParameters, plain_value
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



def _logged(callback: Callable[[AmplifierSim, LifecycleState], TransitionCallbackReturn]
            ) -> Callable[[AmplifierSim, LifecycleState], TransitionCallbackReturn]:
    """A transition callback whose exception is logged and kept: rclpy turns it into ERROR
    silently, which would leave an operator with 'transition failed' and no reason."""
    @functools.wraps(callback)
    def wrapper(self: AmplifierSim, state: LifecycleState) -> TransitionCallbackReturn:
        try:
            return callback(self, state)
        except Exception as exc:
            self._transition_error = exc
            self.get_logger().error(f'{callback.__name__} failed:\n{traceback.format_exc()}')
            raise
    return wrapper


class AmplifierSim(LifecycleNode):
    def __init__(self) -> None:
        super().__init__(NODE_NAME)
        self._lock = threading.Lock()
        self.params = DeclaredParameters(self, AMPLIFIER_SIM_PARAMS, on_change=self._on_change)
        values = dict(self.params.values)
        check_rating(values)          # a bad start-up file is a configuration error
        self.add_on_set_parameters_callback(self._check_rating)
        # built by configure, released by cleanup
        self.sim: HardwareSimulator | None = None
        self.pub_electrical: LifecyclePublisher | None = None
        self.pub_applied: LifecyclePublisher | None = None
        self.pub_camera: LifecyclePublisher | None = None
        self._command_sub: Subscription | None = None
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
        self._active = False                    # commands are taken only while active
        #: the lifecycle state /diagnostics reports: the goal of a transition once its callback
        #: succeeded (rclpy's state machine still says 'configuring' etc. inside the callback)
        self._lifecycle = 'unconfigured'
        self._transition_error: BaseException | None = None
        # counted and sampled from the pacing thread, reported from the executor's; in every
        # state, so that an operator sees the driver waiting
        self._diagnostics = DiagnosticsReporter(self, self._statuses,
                                                float(values['diagnostics_period']))
        self._running = False
        self._thread: threading.Thread | None = None
        # the pacing reads the node clock three times a block: a plain system-clock read
        # unless /clock drives it (use_sim_time)
        self._time = NodeTime.of(self)
        if values['autostart']:
            # a start-up that cannot come up is a configuration error: the reason (plant
            # file, value) ends the process, as a node without a lifecycle would
            for trigger in (self.trigger_configure, self.trigger_activate):
                if trigger() != TransitionCallbackReturn.SUCCESS:
                    raise self._transition_error or ValueError(f'{trigger.__name__} failed')
        else:
            self.get_logger().info('unconfigured, no high voltage: waiting for '
                                   f'`ros2 lifecycle set {self.get_fully_qualified_name()} '
                                   'configure` and `activate`')

    # -- lifecycle -----------------------------------------------------------------------------
    def _entered(self, label: str) -> TransitionCallbackReturn:
        """Record the state a transition reaches and report it at once on /diagnostics."""
        self._lifecycle = label
        self._diagnostics.publish(event=True)
        return TransitionCallbackReturn.SUCCESS

    @_logged
    def on_configure(self, state: LifecycleState) -> TransitionCallbackReturn:
        values = dict(self.params.values)
        try:
            check_rating(values)
            # warm up the compiled kernels on a throw-away copy, so that the first real block,
            # due one block after activation, is not late by the numba cache load
            HardwareSimulator(values).next_block()
            # the clock is set again at activation (resume): the sample clock starts there
            sim = HardwareSimulator(values, start_ns=self.get_clock().now().nanoseconds)
        except (ParameterError, FileNotFoundError, ValueError) as exc:
            # FAILURE keeps the node unconfigured, ready for another configure
            self._transition_error = exc
            self.get_logger().error(f'configure failed: {exc}')
            return TransitionCallbackReturn.FAILURE
        with self._lock:
            self.sim = sim
        # Sensor-data QoS by default, as a DAQ driver; overridable by parameters
        # (qos_overrides.<resolved name>.publisher.reliability etc., e.g.
        # qos_overrides./tplatform/electrical.publisher.depth in the root namespace) for
        # lossless runs. Lifecycle publishers: they drop what is published while not active.
        overridable = QoSOverridingOptions.with_default_policies()
        self.pub_electrical = self.create_lifecycle_publisher(
            ElectricalSamples, topics.ELECTRICAL, qos_profile_sensor_data,
            qos_overriding_options=overridable)
        self.pub_applied = self.create_lifecycle_publisher(
            VoltageCommand, topics.APPLIED_VOLTAGE, qos_profile_sensor_data,
            qos_overriding_options=overridable)
        self.pub_camera = self.create_lifecycle_publisher(
            CameraMeasurement, topics.GROUND_TRUTH, qos_profile_sensor_data,
            qos_overriding_options=overridable)
        self._command_sub = self.create_subscription(
            VoltageCommand, topics.VOLTAGE_COMMAND, self._on_command,
            QoSProfile(depth=10, reliability=ReliabilityPolicy.RELIABLE))
        plant = values['plant_file'] or 'config/platform/plant_default.yaml'
        self.get_logger().info(
            f"configured: scenario {values['scenario']!r}, {1 / sim.ts:.0f} Hz in blocks of "
            f'{sim.n}, plant {plant}; rest state q = {np.round(sim.x0[:3], 5).tolist()}')
        return self._entered('inactive')

    @_logged
    def on_activate(self, state: LifecycleState) -> TransitionCallbackReturn:
        assert self.sim is not None
        with self._lock:
            # the sample clock starts now; the ramp-down ends, and a command from before
            # cannot jump the drive (the external scenario holds 0 V until a new one)
            self.sim.resume(self.get_clock().now().nanoseconds)
            self._was_timed_out = False
            self._active = True
        self._pending.clear()
        self._failure = ''
        result = super().on_activate(state)       # enables the lifecycle publishers
        if result != TransitionCallbackReturn.SUCCESS:
            return result
        self._start_pacing()
        self.get_logger().info('active: high voltage on')
        return self._entered('active')

    @_logged
    def on_deactivate(self, state: LifecycleState) -> TransitionCallbackReturn:
        self._ramp_down_and_stop()
        result = super().on_deactivate(state)     # disables the lifecycle publishers
        self.get_logger().info('inactive: drive at its floor, high voltage off')
        return self._entered('inactive') if result == TransitionCallbackReturn.SUCCESS else result

    @_logged
    def on_cleanup(self, state: LifecycleState) -> TransitionCallbackReturn:
        self._release()
        result = super().on_cleanup(state)
        self.get_logger().info('unconfigured: simulator released')
        return self._entered('unconfigured') if result == TransitionCallbackReturn.SUCCESS else result

    @_logged
    def on_shutdown(self, state: LifecycleState) -> TransitionCallbackReturn:
        # ``state`` is the state shut down from: an active driver ramps down first
        if state.label == 'active':
            self._ramp_down_and_stop()
            super().on_deactivate(state)
        self._release()
        super().on_shutdown(state)
        self.get_logger().info('finalized: high voltage off')
        return self._entered('finalized')

    def on_error(self, state: LifecycleState) -> TransitionCallbackReturn:
        # a transition callback raised (rclpy swallows the exception: log it here), so leave
        # nothing driving and go back to unconfigured
        self.get_logger().error(f'transition from {state.label} failed; back to unconfigured')
        if self._running:
            self._ramp_down_and_stop()
        self._active = False
        for pub in (self.pub_electrical, self.pub_applied, self.pub_camera):
            if pub is not None:
                pub.on_deactivate(state)
        self._release()
        return self._entered('unconfigured')

    def _start_pacing(self) -> None:
        self._running = True
        self._thread = threading.Thread(target=self._pace, name='amplifier_sim_pacing',
                                        daemon=True)
        self._thread.start()

    def _ramp_down_and_stop(self) -> None:
        """Ramp the drive to the floor on the sample clock, publishing, and stop the pacing
        once a block at the floor is out. Blocks the executor for the ramp (0.6 s from 2.9 kV
        at the default rate): a transition completes only with the drive at its floor."""
        self._lifecycle = 'deactivating'
        with self._lock:
            self._active = False              # commands are ignored from now on
            if self.sim is not None:
                self.sim.ramp_down()
        thread = self._thread
        while thread is not None and thread.is_alive() and rclpy.ok():
            thread.join(timeout=0.1)
        self.stop()

    def _release(self) -> None:
        self.stop()
        for pub in (self.pub_electrical, self.pub_applied, self.pub_camera):
            if pub is not None:
                self.destroy_lifecycle_publisher(pub)
        self.pub_electrical = self.pub_applied = self.pub_camera = None
        if self._command_sub is not None:
            self.destroy_subscription(self._command_sub)
            self._command_sub = None
        with self._lock:
            self.sim = None
        self._pending.clear()

    # -- parameters ----------------------------------------------------------------------------
    def _check_rating(self, params: list[Parameter]) -> SetParametersResult:
        changes = {p.name: plain_value(p.value) for p in params if p.name in AMPLIFIER_SIM_PARAMS}
        try:
            with self._lock:
                if self.sim is not None:
                    self.sim.check_update(changes)
                else:                 # unconfigured: the values configure will build from
                    merged = dict(self.params.values)
                    merged.update(AMPLIFIER_SIM_PARAMS.validate(changes, partial=True))
                    check_rating(merged)
        except ParameterError as exc:
            return SetParametersResult(successful=False, reason=str(exc))
        return SetParametersResult(successful=True)

    def _on_change(self, changed: dict) -> None:
        with self._lock:
            if self.sim is not None:
                self.sim.reconfigure(changed)
        if 'diagnostics_period' in changed:
            self._diagnostics.set_period(float(changed['diagnostics_period']))
        self.get_logger().info(f'parameters changed: {changed}')

    # -- commands ----------------------------------------------------------------------------
    def _on_command(self, msg: VoltageCommand) -> None:
        with self._lock:
            if not self._active or self.sim is None:
                return        # not driving: a command now must not act on reactivation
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
        now_ns = self._time.ros_ns
        while self._running and rclpy.ok():
            with self._lock:
                assert self.sim is not None       # released only after this thread stopped
                ready = self.sim.time_ns + self.sim.n * self.sim.ts_ns
            wait = (ready - now_ns()) / NS
            if wait > 0.0:
                time.sleep(wait)
                continue
            try:
                with self._lock:
                    self._numerics.start()
                    out = self.sim.next_block()
                    self._numerics.stop()
                    timed_out = self.sim.timed_out
                    done = self.sim.ramping_down and self.sim.at_floor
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
            lag = (now_ns() - out.electrical.ready_ns) / NS
            self._diagnostics.state.sample('lag', lag)
            self._max_lag = max(self._max_lag, lag)
            if timed_out != self._was_timed_out:
                self._was_timed_out = timed_out
                self._diagnostics.event('command timeout: drive ramping to 0 V' if timed_out
                                        else 'command timeout cleared')
            if done:              # deactivating: the block at the floor is out, stop here
                self._running = False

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
        now = self._time.ros_ns()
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
        lifecycle = self._lifecycle
        with self._lock:
            sim = self.sim
            counters = sim.counters.as_dict() if sim is not None else {}
            timed_out = sim.timed_out if sim is not None else False
            scenario = (sim.values if sim is not None else self.params.values)['scenario']
            sequence = sim.sequence if sim is not None else 0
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
        if lifecycle != 'active':
            # not driving: lag and timeout do not apply; a WARN tells an operator why the
            # driver is quiet (the estimators downstream see no data)
            level, message = DiagnosticStatus.WARN, f'{lifecycle}: no high voltage'
        if self._failure:
            level = DiagnosticStatus.ERROR
            message = f'simulation failed, not publishing: {self._failure}'
        status.level = level
        status.message = message
        values = {'lifecycle_state': lifecycle, 'scenario': scenario, 'blocks_published': self._blocks,
                  'frames_published': self._frames, 'next_sequence': sequence,
                  'lag_p50_ms': lag.p50 * 1e3, 'lag_p99_ms': lag.p99 * 1e3,
                  'lag_max_ms_since_start': self._max_lag * 1e3, 'timed_out': timed_out,
                  'events_since_last_report': period.event_count,
                  'cpu_share': period.cpu_share, **self._numerics.values(), **counters}
        status.values = key_values(values)
        return [status]

    def stop(self) -> None:
        """Stop the pacing thread (no ramp: see :meth:`exit`)."""
        self._running = False
        thread = self._thread
        if thread is not None and thread.is_alive() and thread is not threading.current_thread():
            thread.join(timeout=2.0)
        self._thread = None

    def exit(self) -> None:
        """Process exit (Ctrl-C, SIGTERM): the context is gone, so nothing can be published;
        an active driver still ramps its drive to the floor before it stops (here the
        simulated amplifier, at the simulated rate, as fast as it computes)."""
        self.stop()
        self._active = False
        with self._lock:
            sim = self.sim
            if sim is None or sim.at_floor:      # unconfigured, inactive, or ramped already
                return
            sim.ramp_down()
            try:
                while not sim.at_floor:
                    sim.next_block()
            except FloatingPointError:
                pass                              # diverged: nothing left to drive


def main(argv: list[str] | None = None) -> int:
    return run_node(AmplifierSim, __doc__, argv, name='amplifier_sim',
                    startup_errors=(ParameterError, FileNotFoundError, ValueError),
                    on_stop=AmplifierSim.exit)


if __name__ == '__main__':
    sys.exit(main())
