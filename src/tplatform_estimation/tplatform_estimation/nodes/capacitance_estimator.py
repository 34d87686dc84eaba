"""capacitance_estimator: actuator-level self-sensing (Section IV-A), eqs. (18), (19), (25).

Subscribes tplatform/electrical (ElectricalSamples, blocks of 10 kHz samples, sensor-data
QoS); for every accepted block publishes one tplatform/actuator_state (ActuatorState,
stamped at the block's last sample: first stamp + (n-1) T_s) with the RLS capacitance and
resistance of both DEAs, the drive voltage and the length from the calibrated map (25).
/diagnostics carries one status per actuator and one for the input stream (fault
counters, rate, processing time, latency from the block's last sample to the published
state p50/p99/max, CPU share), every diagnostics_period and when a fault
occurs. All numerics are in tplatform_estimation.rls; this node only translates.
Topic names are relative to the node's namespace (/tplatform/... in the root namespace,
/robot_a/tplatform/... with ``-r __ns:=/robot_a``); /diagnostics is absolute, and the status
names carry the node's namespace (robot_a/capacitance_estimator: actuator 1).

Staleness: when no block arrives for STALE_BLOCK_PERIODS block periods (block_length x
sample_period, 3 ms at the defaults) a timer re-armed by every block fires, and every
status on /diagnostics goes to STALE with the silence, published at once (unless another
event went out less than EVENT_MIN_INTERVAL ago: a flapping stream must not flood
/diagnostics); the first block after it reports 'resumed' with the length of the silence, in
every report until a periodic one has carried it (the longest, if several silences end
before one does), and counts it in resumes_total, last_silence [s] and longest_silence [s]
(counters survive a lost or rate-limited report); last_resume_age [s] is the time from the
end of last_silence to the report's stamp. The input queue
holds INPUT_QUEUE_DEPTH blocks (best effort), so that a pause of the node of up to
100 ms loses no samples; depth and reliability can be overridden by parameters
(qos_overrides.<resolved topic>.subscription.*, e.g.
qos_overrides./tplatform/electrical.subscription.depth in the root namespace).

Time: staleness is judged on the steady clock and latency on the system clock; with
use_sim_time true (a replay with bag_player --clock), both on the ROS clock that /clock
drives, resolved to its step (tplatform_core.ros.node_time). Stamps far from the node clock
(a replay without use_sim_time) give no latency sample and one warning.

Example:
    ros2 run tplatform_estimation capacitance_estimator --ros-args \\
        --params-file config/estimation/capacitance_estimator.yaml \\
        -p length_map_file:=config/calibration/length_map.yaml
"""
from __future__ import annotations

import sys
import time
from functools import partial
from pathlib import Path

from diagnostic_msgs.msg import DiagnosticStatus
from rclpy.node import Node
from rclpy.parameter import Parameter
from rclpy.qos import QoSProfile, ReliabilityPolicy, qos_profile_sensor_data
from rclpy.qos_overriding_options import QoSOverridingOptions
from rcl_interfaces.msg import SetParametersResult
from tplatform_interfaces.msg import ActuatorState, ElectricalSamples

from tplatform_core import topics
from tplatform_core.cdr import CdrError, MessageReader, MessageTemplate
from tplatform_core.params import ParameterError, Value
from tplatform_estimation.rls import (CAPACITANCE_ESTIMATOR_PARAMS, BlockResult,
                                      CapacitanceEstimator, ChannelStatus, CapacitanceEstimatorConfig,
                                      LengthMap, LengthMapError)
from tplatform_estimation.rls.parameters import NODE_NAME
from tplatform_core.ros.cli import run_node
from tplatform_core.ros.intra_process import IntraProcess
from tplatform_core.ros.diagnostics import (DiagnosticsReporter, NodeDiagnostics, NumericsTimer,
                                            OneShotTimer, PeriodSummary, StaleWatch, key_values)
from tplatform_core.ros.node_time import NodeTime
from tplatform_core.ros.parameters import DeclaredParameters, plain_value

PACKAGE = 'tplatform_estimation'
# The input is stale after this many block periods without a block.
STALE_BLOCK_PERIODS = 3
# Blocks the input queue holds: 100 ms at 1 kHz. sensor-data QoS keeps 5, and a 5 ms
# pause of this process (GC, a busy CPU) then loses samples and restarts the regression.
INPUT_QUEUE_DEPTH = 100
# The node's own counters of /diagnostics (<name>_total), since the node started; the fault
# counters are the estimator's (since its last reset).
COUNTERS = ('states_published', 'stale_events', 'resumes', 'undecodable_blocks')
SAMPLE_FIELDS = ('voltage_1', 'current_1', 'voltage_2', 'current_2')
NS = 1_000_000_000


def resolve_length_map_path(value: str) -> tuple[Path | None, str]:
    """The file named by parameter length_map_file: as given, else relative to the working
    directory, else relative to the package share folder. Returns (path or None, reason)."""
    if not value:
        return None, 'no length map configured (length_map_file is empty)'
    path = Path(value)
    if path.is_absolute():
        return (path, '') if path.is_file() else (None, f'length map file {path} not found')
    tried = [Path.cwd() / path]
    try:   # the ament index is there only where the package is installed
        from ament_index_python.packages import get_package_share_directory  # noqa: PLC0415
        tried.append(Path(get_package_share_directory(PACKAGE)) / path)
    except (ImportError, LookupError, ValueError):
        pass
    for cand in tried:
        if cand.is_file():
            return cand, ''
    return None, 'length map file not found: tried ' + ', '.join(str(p) for p in tried)



class CapacitanceEstimatorNode(Node):
    """Thin adapter: ElectricalSamples -> CapacitanceEstimator.process_block -> ActuatorState."""

    def __init__(self, intra_process: IntraProcess | None = None) -> None:
        """``intra_process``: the bus of a process that composes this node with the
        pose_estimator (self_sensing): the states also go to it in process."""
        super().__init__(NODE_NAME)
        self._params = DeclaredParameters(self, CAPACITANCE_ESTIMATOR_PARAMS, self._on_change)
        # Cross-parameter checks (Nyquist, ordered ranges, bounds): refuse a bad start ...
        config = CapacitanceEstimatorConfig.from_params(self._params.values)
        # ... and a bad change (the table checks each value; this checks them together).
        self.add_on_set_parameters_callback(self._check_together)
        self._estimator = CapacitanceEstimator(config)
        self._estimator.warm_up()      # compile before the first block arrives, not during it
        self._map_status = ''
        self._map_path: Path | None = None
        self._load_length_map(str(self._params['length_map_file']))

        # QoS overridable by parameters (qos_overrides.<resolved name>.publisher.*) so that a
        # bag replay can run lossless into a reliable pose_estimator subscription
        create_publisher = (self.create_publisher if intra_process is None else
                            partial(intra_process.create_publisher, self))
        self._pub = create_publisher(
            ActuatorState, topics.ACTUATOR_STATE, qos_profile_sensor_data,
            qos_overriding_options=QoSOverridingOptions.with_default_policies())
        self._local_out = None if intra_process is None else self._pub
        # raw: the block is read from its CDR bytes (tplatform_core.cdr),
        # and the state is published from a template's bytes; no message objects per block
        self._sub = self.create_subscription(
            ElectricalSamples, topics.ELECTRICAL, self._on_samples,
            QoSProfile(depth=INPUT_QUEUE_DEPTH, reliability=ReliabilityPolicy.BEST_EFFORT),
            qos_overriding_options=QoSOverridingOptions.with_default_policies(), raw=True)
        self._input_topic = self._sub.topic_name     # resolved: for the log and /diagnostics
        self._reader = MessageReader(ElectricalSamples)
        self._last: BlockResult | None = None
        self._state_out = MessageTemplate(ActuatorState)
        self._numerics = NumericsTimer()
        self._diagnostics = DiagnosticsReporter(
            self, self._statuses, float(self._params['diagnostics_period']),
            NodeDiagnostics(COUNTERS))
        # staleness and latency on the ROS clock under use_sim_time (a replay), else steady
        self._time = NodeTime.of(self)
        self._input = StaleWatch(self._time.now, self._time.age_slack)
        self._stale_note = ''
        self._resume_note = ''
        self._resume_silence = 0.0          # [s], of the pending resume note
        self._stale_timer = OneShotTimer(self, self._on_stale, self._stale_timeout())
        self.get_logger().info(
            f'estimating C, R of both DEAs from {self._input_topic}; '
            f'f_e = {config.excitation_frequency:g} Hz, T_s = {config.sample_period:g} s, '
            f'lambda = {config.forgetting_factor:g}; '
            + (f'length map {self._map_path}' if self._map_path else self._map_status))

    # ----------------------------------------------------------------------- parameters
    def _check_together(self, params: list[Parameter]) -> SetParametersResult:
        merged = dict(self._params.values)
        try:
            for p in params:
                if p.name in CAPACITANCE_ESTIMATOR_PARAMS:
                    merged[p.name] = CAPACITANCE_ESTIMATOR_PARAMS[p.name].validate(plain_value(p.value))
            CapacitanceEstimatorConfig.from_params(merged)
        except ParameterError as exc:
            return SetParametersResult(successful=False, reason=str(exc))
        return SetParametersResult(successful=True)

    def _on_change(self, changed: dict[str, Value]) -> None:
        if 'length_map_file' in changed:
            self._load_length_map(str(changed['length_map_file']))
        if 'diagnostics_period' in changed:
            self._diagnostics.set_period(float(changed['diagnostics_period']))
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
        if self._last is None or self._input.stale:
            return
        if self._time.sim and not self._input.age() >= self._stale_timer.timeout:
            # a ROS clock driven by /clock jumps by whole steps, so the timer fires at a
            # step although a block came within the timeout: look again one timeout later
            self._stale_timer.arm(self._stale_timer.timeout)
            return
        self._input.mark_stale()
        self._diagnostics.state.count('stale_events')
        self._stale_note = (f'input stale: no block for {self._input.age() * 1e3:.1f} ms '
                            f'(timeout {self._stale_timeout() * 1e3:g} ms)')
        self._diagnostics.report_if_due()

    def _on_samples(self, data: bytes) -> None:
        """One ElectricalSamples block, as its serialized (CDR) bytes; then the state goes
        to the in-process subscriptions (composed), once this node's work is counted."""
        self._handle_block(data)
        if self._local_out is not None:
            self._local_out.deliver()

    def _handle_block(self, data: bytes) -> None:
        t0 = time.perf_counter()
        diag = self._diagnostics.state
        try:
            # aligned views into the reader's buffer: the kernel reads them without a copy
            block = self._reader.read_aligned(data)
        except CdrError as exc:
            diag.count('undecodable_blocks')
            diag.tick('faulty_blocks')
            diag.event(f'block not decodable, dropped: {exc}')
            self._diagnostics.report_if_due()
            return
        silence = self._input.arrived()
        if silence is not None:
            diag.count('resumes')
            if not silence < self._resume_silence:
                # a short silence right after a long one must not hide the long one
                self._resume_silence = silence
                self._resume_note = f'input resumed after {silence * 1e3:.1f} ms of silence'
        samples = [block[name] for name in SAMPLE_FIELDS]   # unequal lengths: rejected
        self._stale_timer.arm(self._stale_timeout(samples[0].shape[0]))
        stamp_ns = int(block['header.stamp.sec'][0]) * NS + int(block['header.stamp.nanosec'][0])
        self._numerics.start()
        res = self._estimator.process_block(*samples, int(block['first_sequence'][0]), stamp_ns,
                                            float(block['sample_period'][0]))
        self._numerics.stop()
        if res.accepted:
            self._pub.publish(self._to_bytes(res))
            diag.count('states_published')
            # measurement time (the output's stamp: the block's last sample) -> actuator_state
            # published, on the node clock [s]: driver, transport, queue and RLS together
            self._time.sample_latency(diag, res.stamp_ns)
        diag.sample('processing_time', time.perf_counter() - t0)
        diag.tick('blocks')
        self._last = res
        if res.messages:
            diag.tick('faulty_blocks')
            for text in res.messages:
                diag.event(text)
        if res.messages or silence is not None:       # a fault, or the end of a silence
            self._diagnostics.report_if_due()

    def _to_bytes(self, res: BlockResult) -> bytes:
        """The ActuatorState of ``res`` as CDR bytes, from the reused template."""
        out = self._state_out
        out.set_stamp(res.stamp_ns)
        out.set('last_sequence', max(0, res.last_sequence))
        out['capacitance'][:] = res.capacitance
        out['resistance'][:] = res.resistance
        out['length'][:] = res.length
        out['drive_voltage'][:] = res.drive_voltage
        out['excitation_amplitude'][:] = res.excitation_amplitude
        out['valid'][:] = res.valid
        return out.tobytes()

    # ---------------------------------------------------------------------- diagnostics
    def _statuses(self, period: PeriodSummary) -> list[DiagnosticStatus]:
        statuses = [self._actuator_status(j) for j in range(2)]
        statuses.append(self._input_status(period))
        if not period.event:
            # a periodic report has carried it: an event report may be rate-limited or lost,
            # and a new silence must not hide that the last one ended
            self._resume_note = ''
            self._resume_silence = 0.0
        return statuses

    def _actuator_status(self, j: int) -> DiagnosticStatus:
        st = DiagnosticStatus(name=self._diagnostics.status_name(f'actuator {j + 1}'),
                              hardware_id=self._diagnostics.hardware_id(f'tplatform/dea{j + 1}'))
        res = self._last
        if res is None:
            st.level, st.message = DiagnosticStatus.WARN, 'no electrical samples received yet'
            return st
        status = res.channel_status[j]
        if self._input.stale:
            st.level = DiagnosticStatus.STALE
            st.message = (f'stale: no input for {self._input.age() * 1e3:.1f} ms; '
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
        st.values = key_values(values)
        return st

    def _input_status(self, period: PeriodSummary) -> DiagnosticStatus:
        c = self._estimator.counters
        st = DiagnosticStatus(name=self._diagnostics.status_name(f'input {self._input_topic}'),
                              hardware_id=self._diagnostics.hardware_id('tplatform'))
        faulty = period.counts.get('faulty_blocks', 0)
        if self._last is None:
            st.level, st.message = DiagnosticStatus.WARN, 'no electrical samples received yet'
        elif self._input.stale:
            st.level, st.message = DiagnosticStatus.STALE, self._stale_note
            if faulty:                    # faults before the silence are still reported
                st.message += f'; before it, {faulty} faulty blocks: ' + period.event_text()
        elif faulty:
            st.level = DiagnosticStatus.WARN
            st.message = f'{faulty} faulty blocks: ' + period.event_text()
        else:
            st.level, st.message = DiagnosticStatus.OK, 'ok'
        if self._resume_note:
            st.message += ('; earlier: ' if self._input.stale else '; ') + self._resume_note
        processing = period.spread('processing_time')
        latency = period.spread('latency')
        totals = period.totals
        values = {
            'block_rate [1/s]': period.rate('blocks'),
            'blocks_total': c.blocks, 'blocks_rejected_total': c.blocks_rejected,
            'states_published_total': totals['states_published'],
            'lost_samples_total': c.lost_samples,
            'invalid_samples_total': sum(c.invalid_samples),
            'processing_time_p50 [s]': processing.p50,
            'processing_time_max [s]': processing.max,
            'latency_p50 [s]': latency.p50,
            'latency_p99 [s]': latency.p99,
            'latency_max [s]': latency.max,
            'cpu_share': period.cpu_share,
            **self._numerics.values(),
            'undecodable_blocks_total': totals['undecodable_blocks'],
            **self._time.values(),
            'stale': self._input.stale,
            'stale_timeout [s]': self._stale_timeout(),
            'input_age [s]': self._input.age(),
            'stale_events_total': totals['stale_events'],
            'resumes_total': totals['resumes'],
            'last_silence [s]': self._input.last_silence,
            'last_resume_age [s]': self._input.resume_age(),
            'longest_silence [s]': self._input.longest_silence,
            'length_map': str(self._map_path) if self._map_path else self._map_status,
        }
        for name, count in sorted(c.by_fault.items()):
            values[f'fault_{name}_total'] = count
        st.values = key_values(values)
        return st


def main(argv: list[str] | None = None) -> int:
    return run_node(CapacitanceEstimatorNode, __doc__, argv, name=NODE_NAME,
                    startup_errors=(ParameterError,))


if __name__ == '__main__':
    sys.exit(main())
