"""capacitance_estimator: actuator-level self-sensing (Section IV-A), eqs. (18), (19), (25).

Subscribes /tplatform/electrical (ElectricalSamples, blocks of 10 kHz samples, sensor-data
QoS); for every accepted block publishes one /tplatform/actuator_state (ActuatorState,
stamped at the block's last sample: first stamp + (n-1) T_s) with the RLS capacitance and
resistance of both DEAs, the drive voltage and the length from the calibrated map (25).
/diagnostics carries one status per actuator and one for the input stream (fault
counters, rate, processing time, latency from the block's last sample to the published
state p50/p99/max, CPU share), every diagnostics_period and when a fault
occurs. All numerics are in tplatform_estimation.rls; this node only translates.

Staleness: when no block arrives for STALE_BLOCK_PERIODS block periods (block_length x
sample_period, 3 ms at the defaults) a timer re-armed by every block fires, and every
status on /diagnostics goes to STALE with the silence, published at once (unless another
event went out less than EVENT_MIN_INTERVAL ago: a flapping stream must not flood
/diagnostics); the first block after it reports 'resumed' with the length of the silence, in
every report until a periodic one has carried it, and counts it in resumes_total and
last_silence [s] (counters survive a lost or rate-limited report). The input queue
holds INPUT_QUEUE_DEPTH blocks (best effort), so that a pause of the node of up to
100 ms loses no samples; depth and reliability can be overridden by parameters
(qos_overrides./tplatform/electrical.subscription.*).

Example:
    ros2 run tplatform_estimation capacitance_estimator --ros-args \\
        --params-file config/estimation/capacitance_estimator.yaml \\
        -p length_map_file:=config/calibration/length_map.yaml
"""
from __future__ import annotations

import math
import sys
import time
from collections import deque
from pathlib import Path

import numpy as np
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from rclpy.node import Node
from rclpy.parameter import Parameter
from rclpy.qos import QoSProfile, ReliabilityPolicy, qos_profile_sensor_data
from rclpy.qos_overriding_options import QoSOverridingOptions
from rcl_interfaces.msg import SetParametersResult
from tplatform_interfaces.msg import ActuatorState, ElectricalSamples

from tplatform_core.topics import ACTUATOR_STATE_TOPIC, DIAGNOSTICS_TOPIC, ELECTRICAL_TOPIC
from tplatform_core.params import ParameterError, Value
from tplatform_estimation.rls import (CAPACITANCE_ESTIMATOR_PARAMS, BlockResult,
                                      CapacitanceEstimator, ChannelStatus, EstimatorConfig,
                                      LengthMap, LengthMapError)
from tplatform_estimation.rls.parameters import NODE_NAME
from tplatform_core.ros.cli import run_node
from tplatform_core.ros.queued import create_draining_subscription
from tplatform_core.ros.parameters import DeclaredParameters

PACKAGE = 'tplatform_estimation'
# A burst of bad blocks is reported at most this often on /diagnostics [s].
EVENT_MIN_INTERVAL = 0.1
# The input is stale after this many block periods without a block.
STALE_BLOCK_PERIODS = 3
# Blocks the input queue holds: 100 ms at 1 kHz. sensor-data QoS keeps 5, and a 5 ms
# pause of this process (GC, a busy CPU) then loses samples and restarts the regression.
INPUT_QUEUE_DEPTH = 100


def resolve_length_map_path(value: str) -> tuple[Path | None, str]:
    """The file named by parameter length_map_file: as given, else relative to the working
    directory, else relative to the package share folder. Returns (path or None, reason)."""
    if not value:
        return None, 'no length map configured (length_map_file is empty)'
    path = Path(value)
    if path.is_absolute():
        return (path, '') if path.is_file() else (None, f'length map file {path} not found')
    tried = [Path.cwd() / path]
    try:
        from ament_index_python.packages import get_package_share_directory
        tried.append(Path(get_package_share_directory(PACKAGE)) / path)
    except (ImportError, LookupError, ValueError):
        pass
    for cand in tried:
        if cand.is_file():
            return cand, ''
    return None, 'length map file not found: tried ' + ', '.join(str(p) for p in tried)


def _plain(value):
    return value.tolist() if hasattr(value, 'tolist') else value


class CapacitanceEstimatorNode(Node):
    """Thin adapter: ElectricalSamples -> CapacitanceEstimator.process_block -> ActuatorState."""

    def __init__(self) -> None:
        super().__init__(NODE_NAME)
        self._params = DeclaredParameters(self, CAPACITANCE_ESTIMATOR_PARAMS, self._on_change)
        # Cross-parameter checks (Nyquist, ordered ranges, bounds): refuse a bad start ...
        config = EstimatorConfig.from_params(self._params.values)
        # ... and a bad change (the table checks each value; this checks them together).
        self.add_on_set_parameters_callback(self._check_together)
        self._estimator = CapacitanceEstimator(config)
        self._estimator.warm_up()      # compile before the first block arrives, not during it
        self._map_status = ''
        self._map_path: Path | None = None
        self._load_length_map(str(self._params['length_map_file']))

        # QoS overridable by parameters (qos_overrides./tplatform/actuator_state.publisher.*)
        # so that a bag replay can run lossless into a reliable pose_estimator subscription
        self._pub = self.create_publisher(
            ActuatorState, ACTUATOR_STATE_TOPIC, qos_profile_sensor_data,
            qos_overriding_options=QoSOverridingOptions.with_default_policies())
        self._diag_pub = self.create_publisher(DiagnosticArray, DIAGNOSTICS_TOPIC, 10)
        # callback drains its queue (ros.queued: one executor wake-up per batch when behind)
        self._sub = create_draining_subscription(
            self, ElectricalSamples, ELECTRICAL_TOPIC, self._on_samples,
            QoSProfile(depth=INPUT_QUEUE_DEPTH, reliability=ReliabilityPolicy.BEST_EFFORT),
            qos_overriding_options=QoSOverridingOptions.with_default_policies())
        self._last: BlockResult | None = None
        self._state_msg = ActuatorState()
        self._recent_messages: deque[str] = deque(maxlen=5)
        self._period_blocks = 0
        self._period_faulty = 0
        self._period_latency: list[float] = []
        # measurement time (the output's stamp: the block's last sample) -> actuator_state
        # published, on the node clock [s]: driver, transport, queue and RLS together
        self._period_age: list[float] = []
        self._published = 0
        self._last_event = 0.0
        self._period_start = time.monotonic()
        self._cpu_start = time.process_time()
        self._diag_timer = self.create_timer(float(self._params['diagnostics_period']),
                                             self._publish_diagnostics)
        self._stale = False
        self._stale_events = 0
        self._stale_note = ''
        self._resume_note = ''
        self._resumes = 0
        self._last_silence = math.nan
        self._last_arrival = math.nan
        self._stale_timer = self.create_timer(self._stale_timeout(), self._on_stale)
        self._stale_timer.cancel()        # armed by the first block
        self.get_logger().info(
            f'estimating C, R of both DEAs from {ELECTRICAL_TOPIC}; '
            f'f_e = {config.excitation_frequency:g} Hz, T_s = {config.sample_period:g} s, '
            f'lambda = {config.forgetting_factor:g}; '
            + (f'length map {self._map_path}' if self._map_path else self._map_status))

    # ----------------------------------------------------------------------- parameters
    def _check_together(self, params: list[Parameter]) -> SetParametersResult:
        merged = dict(self._params.values)
        try:
            for p in params:
                if p.name in CAPACITANCE_ESTIMATOR_PARAMS:
                    merged[p.name] = CAPACITANCE_ESTIMATOR_PARAMS[p.name].validate(_plain(p.value))
            EstimatorConfig.from_params(merged)
        except ParameterError as exc:
            return SetParametersResult(successful=False, reason=str(exc))
        return SetParametersResult(successful=True)

    def _on_change(self, changed: dict[str, Value]) -> None:
        if 'length_map_file' in changed:
            self._load_length_map(str(changed['length_map_file']))
        if 'diagnostics_period' in changed:
            self._diag_timer.cancel()
            self.destroy_timer(self._diag_timer)
            self._diag_timer = self.create_timer(float(changed['diagnostics_period']),
                                                 self._publish_diagnostics)
        rest = {k: v for k, v in changed.items() if k != 'length_map_file'}
        if rest and self._estimator.reconfigure(rest):
            self.get_logger().info(f'estimator reset after change of {sorted(rest)}')

    def _load_length_map(self, value: str) -> None:
        path, why = resolve_length_map_path(value)
        lmap = None
        if path is not None:
            try:
                lmap = LengthMap.load(path)
            except LengthMapError as exc:
                why = str(exc)
        self._estimator.set_length_map(lmap)
        self._map_path = path if lmap is not None else None
        self._map_status = why if lmap is None else f'loaded {path} ({lmap.date}, {lmap.source})'
        if lmap is None:
            self.get_logger().warning(f'{why}: lengths are published as NaN')

    # ------------------------------------------------------------------------ streaming
    def _stale_timeout(self, block_length: int = 0) -> float:
        """STALE_BLOCK_PERIODS block periods [s] (the configured block length, else the last one's)."""
        n = int(self._params['block_length']) or block_length or 1
        return STALE_BLOCK_PERIODS * n * float(self._params['sample_period'])

    def _on_stale(self) -> None:
        """No block for _stale_timeout(): every status to STALE, at once unless an event was
        reported less than EVENT_MIN_INTERVAL ago (a flapping stream would flood
        /diagnostics; the flag and the count still show in the next report)."""
        self._stale_timer.cancel()        # the next block re-arms it
        if self._stale or self._last is None:
            return
        self._stale = True
        self._stale_events += 1
        self._stale_note = (f'input stale: no block for '
                            f'{(time.monotonic() - self._last_arrival) * 1e3:.1f} ms '
                            f'(timeout {self._stale_timeout() * 1e3:g} ms)')
        now = time.monotonic()
        if now - self._last_event >= EVENT_MIN_INTERVAL:
            self._last_event = now
            self._publish_diagnostics(event=True)

    def _on_samples(self, msg: ElectricalSamples) -> None:
        t0 = time.perf_counter()
        now = time.monotonic()
        resumed = self._stale
        if resumed:
            self._stale = False
            self._resumes += 1
            self._last_silence = now - self._last_arrival
            self._resume_note = f'input resumed after {self._last_silence * 1e3:.1f} ms of silence'
        self._last_arrival = now
        timeout = self._stale_timeout(len(msg.voltage_1))
        if abs(self._stale_timer.timer_period_ns - timeout * 1e9) > 1.0:
            self.destroy_timer(self._stale_timer)
            self._stale_timer = self.create_timer(timeout, self._on_stale)
        else:
            self._stale_timer.reset()
        stamp_ns = msg.header.stamp.sec * 1_000_000_000 + msg.header.stamp.nanosec
        res = self._estimator.process_block(
            np.asarray(msg.voltage_1, dtype=np.float64), np.asarray(msg.current_1, dtype=np.float64),
            np.asarray(msg.voltage_2, dtype=np.float64), np.asarray(msg.current_2, dtype=np.float64),
            msg.first_sequence, stamp_ns, msg.sample_period)
        if res.accepted:
            self._pub.publish(self._to_message(res, self._state_msg))
            self._published += 1
            self._period_age.append((self.get_clock().now().nanoseconds - res.stamp_ns) * 1e-9)
        self._period_latency.append(time.perf_counter() - t0)
        self._period_blocks += 1
        self._last = res
        if res.messages:
            self._period_faulty += 1
            self._recent_messages.extend(res.messages)
        if res.messages or resumed:       # a fault, or the end of a silence
            now = time.monotonic()
            if now - self._last_event >= EVENT_MIN_INTERVAL:
                self._last_event = now
                self._publish_diagnostics(event=True)

    @staticmethod
    def _to_message(res: BlockResult, out: ActuatorState | None = None) -> ActuatorState:
        """Fill ``out`` (reused: publish serialises at once, and building a message costs
        ~4x filling one) or a new ActuatorState from ``res``."""
        out = ActuatorState() if out is None else out
        out.header.stamp.sec, out.header.stamp.nanosec = divmod(res.stamp_ns, 1_000_000_000)
        out.last_sequence = max(0, res.last_sequence)
        out.capacitance = res.capacitance
        out.resistance = res.resistance
        out.length = res.length
        out.drive_voltage = res.drive_voltage
        out.excitation_amplitude = res.excitation_amplitude
        out.valid = [bool(res.valid[0]), bool(res.valid[1])]
        return out

    # ---------------------------------------------------------------------- diagnostics
    def _publish_diagnostics(self, event: bool = False) -> None:
        now = time.monotonic()
        elapsed = max(now - self._period_start, 1e-9)
        cpu = time.process_time() - self._cpu_start
        arr = DiagnosticArray()
        arr.header.stamp = self.get_clock().now().to_msg()
        arr.status = [self._actuator_status(j) for j in range(2)]
        arr.status.append(self._input_status(elapsed, cpu))
        self._diag_pub.publish(arr)
        if not event:
            self._period_start = now
            self._cpu_start = time.process_time()
            self._period_blocks = 0
            self._period_faulty = 0
            self._period_latency = []
            self._period_age = []
            self._resume_note = ''

    def _actuator_status(self, j: int) -> DiagnosticStatus:
        st = DiagnosticStatus(name=f'{NODE_NAME}: actuator {j + 1}', hardware_id=f'tplatform/dea{j + 1}')
        res = self._last
        if res is None:
            st.level, st.message = DiagnosticStatus.WARN, 'no electrical samples received yet'
            return st
        status = res.channel_status[j]
        if self._stale:
            st.level = DiagnosticStatus.STALE
            st.message = (f'stale: no input for {(time.monotonic() - self._last_arrival) * 1e3:.1f} ms; '
                          'last estimate held, nothing published')
        elif res.valid[j]:
            st.level, st.message = DiagnosticStatus.OK, 'valid'
        elif ChannelStatus.OUT_OF_RANGE in status:
            st.level = DiagnosticStatus.ERROR
            st.message = 'invalid: ' + ', '.join(status.describe())
        else:
            st.level = DiagnosticStatus.WARN
            st.message = 'invalid: ' + (', '.join(status.describe()) or 'input fault')
        if self._map_path is None:
            st.message += '; no length map'
        values = {
            'capacitance [F]': res.capacitance[j], 'resistance [Ohm]': res.resistance[j],
            'length [m]': res.length[j], 'drive_voltage [V]': res.drive_voltage[j],
            'excitation_rms [V]': res.excitation_amplitude[j],
            'excitation_current_rms [A]': res.excitation_current[j],
            'covariance_max_eigenvalue [A^-2]': res.covariance_max_eig[j],
            'invalid_samples_total': self._estimator.counters.invalid_samples[j],
            'status': ', '.join(status.describe()) or 'ok',
        }
        st.values = [KeyValue(key=k, value=_text(v)) for k, v in values.items()]
        return st

    def _input_status(self, elapsed: float, cpu: float) -> DiagnosticStatus:
        c = self._estimator.counters
        st = DiagnosticStatus(name=f'{NODE_NAME}: input {ELECTRICAL_TOPIC}', hardware_id='tplatform')
        if self._last is None:
            st.level, st.message = DiagnosticStatus.WARN, 'no electrical samples received yet'
        elif self._stale:
            st.level, st.message = DiagnosticStatus.STALE, self._stale_note
            if self._period_faulty:       # faults before the silence are still reported
                st.message += (f'; before it, {self._period_faulty} faulty blocks: '
                               + ' | '.join(self._recent_messages))
        elif self._period_faulty:
            st.level = DiagnosticStatus.WARN
            st.message = f'{self._period_faulty} faulty blocks: ' + ' | '.join(self._recent_messages)
        else:
            st.level, st.message = DiagnosticStatus.OK, 'ok'
        if self._resume_note:
            # kept until a periodic report has carried it: an event report may be rate-limited
            # or lost, and a new silence must not hide that the last one ended
            st.message += ('; earlier: ' if self._stale else '; ') + self._resume_note
        lat = np.array(self._period_latency) if self._period_latency else np.array([np.nan])
        age = np.array(self._period_age) if self._period_age else np.array([np.nan])
        values = {
            'block_rate [1/s]': self._period_blocks / elapsed,
            'blocks_total': c.blocks, 'blocks_rejected_total': c.blocks_rejected,
            'states_published_total': self._published,
            'lost_samples_total': c.lost_samples,
            'invalid_samples_total': sum(c.invalid_samples),
            'processing_time_p50 [s]': float(np.median(lat)),
            'processing_time_max [s]': float(np.max(lat)),
            'latency_p50 [s]': float(np.median(age)),
            'latency_p99 [s]': float(np.percentile(age, 99)),
            'latency_max [s]': float(np.max(age)),
            'cpu_share': cpu / elapsed,
            'stale': self._stale,
            'stale_timeout [s]': self._stale_timeout(),
            'input_age [s]': time.monotonic() - self._last_arrival,
            'stale_events_total': self._stale_events,
            'resumes_total': self._resumes,
            'last_silence [s]': self._last_silence,
            'length_map': str(self._map_path) if self._map_path else self._map_status,
        }
        for name, count in sorted(c.by_fault.items()):
            values[f'fault_{name}_total'] = count
        st.values = [KeyValue(key=k, value=_text(v)) for k, v in values.items()]
        return st


def _text(value) -> str:
    if isinstance(value, (float, np.floating)):
        return f'{float(value):.6g}'
    return str(value)


def main(argv: list[str] | None = None) -> int:
    return run_node(CapacitanceEstimatorNode, __doc__, argv, name=NODE_NAME,
                    startup_errors=(ParameterError,))


if __name__ == '__main__':
    sys.exit(main())
