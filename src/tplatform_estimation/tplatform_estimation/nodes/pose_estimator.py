"""pose_estimator: system-level self-sensing (Section IV-B), the EKF2/EKF3 of eqs. (20)-(24).

Topic names are relative to the node's namespace (tplatform_core.topics; /tplatform/... in
the root namespace, /robot_a/tplatform/... with ``-r __ns:=/robot_a``); only /diagnostics is
absolute, with the node's namespace in the status names.

Subscribes tplatform/actuator_state (ActuatorState, sensor-data QoS): the lengths l_DE
[m] and drive voltages v_DE [V] of both DEAs (u = v_DE^2), with their validity. For
every update-grid step that a message completes it publishes the estimate of
x = [q; q_dot], stamped at the (interpolated) measurement time:

* tplatform/state (PlatformState): q, q_dot, 6x6 covariance, innovation, NIS, validity
  (published for every estimate, valid or not);
* tplatform/pose (PoseWithCovarianceStamped, frame tplatform_base): position (q_x, q_y, 0),
  orientation = rotation alpha about z, covariance of (x, y, z, rot x, rot y, rot z), full
  rank (ekf.covariance: the filter's covariance made consistent by the calibration; z, rot x,
  rot y, which the planar platform does not move in, with a large documented variance);
* tplatform/twist (TwistWithCovarianceStamped, frame tplatform_base): (q_x_dot, q_y_dot, 0),
  (0, 0, alpha_dot);
* /tf (publish_tf, default on where tf2_msgs is installed): tplatform_base -> the plate frame
  (child_frame_id, default tplatform_plate), and tplatform/odom (nav_msgs/Odometry,
  publish_odom, default off) with the twist in the plate frame (nodes/frame_outputs.py).
Pose, twist, /tf and odometry are published only while the estimate is valid (initialised,
updated, not diverged or re-initialising; nothing is published without input): a consumer
never receives a diverged estimate as a pose.
Every valid -> invalid -> valid transition is logged with its cause and counted.

What runs is resolved by tplatform_estimation.ekf.calibrated: the calibration folder
(parameter 'calibration', default the installed one) supplies the identified platform,
the noise and the covariance scale of the running model, integrator and rate, unless a
parameter is given explicitly; 'integrator: auto' is the model's Table I integrator;
a configuration known to diverge is refused unless allow_unstable. The first log line
names the configuration and the calibration files; a WARN says when the values are
uncalibrated.

/diagnostics: input rate, staleness, NIS consistency (window mean against its
chi-square band), recoveries (re-initialisations since the node started, a reconfiguration
included; ERROR when recovery_alarm_count of them fall within recovery_alarm_window: the
model keeps failing the measurements), missing inputs (from last_sequence), processing time,
latency (measurement stamp -> pose published, p50/p99/max) and CPU share; every
diagnostics_period and on events. Services (private, so under the node's own name in any
namespace: /robot_a/pose_estimator/reset): ~/reset (std_srvs/Trigger) and
~/set_state (tplatform_interfaces/SetState). Changing model, integrator, rate or
platform file at run time re-initialises the filter cleanly. All numerics are in
tplatform_estimation.ekf; this node only translates.

Time: staleness is judged on the steady clock and latency on the system clock; with
use_sim_time true (a replay with bag_player --clock), both on the ROS clock that /clock
drives, resolved to its step (tplatform_core.ros.node_time). Stamps far from the node clock
(a replay without use_sim_time) give no latency sample and one warning.

Example:
    ros2 run tplatform_estimation pose_estimator --ros-args \\
        --params-file config/estimation/pose_estimator.yaml -p model:=EKF3
"""
from __future__ import annotations

import math
import sys
import time
from functools import partial

import numpy as np
from diagnostic_msgs.msg import DiagnosticStatus
from geometry_msgs.msg import PoseWithCovarianceStamped, TwistWithCovarianceStamped
from rcl_interfaces.msg import SetParametersResult
from rclpy.node import Node
from rclpy.parameter import Parameter
from rclpy.qos import QoSProfile, ReliabilityPolicy
from rclpy.qos_overriding_options import QoSOverridingOptions
from std_srvs.srv import Trigger
from tplatform_interfaces.msg import ActuatorState, PlatformState
from tplatform_interfaces.srv import SetState

from tplatform_core import topics
from tplatform_core.cdr import CdrError, MessageReader, MessageTemplate
from tplatform_estimation.ekf.calibrated import (Calibration, CalibrationFileError,
                                                 ConfigurationRefused, ResolvedConfig,
                                                 find_calibration, load_calibration,
                                                 resolve_config)
from tplatform_estimation.ekf.config import POSE_ESTIMATOR_PARAMS, resolve_platform_file
from tplatform_estimation.ekf.covariance import ros_pose_covariance, ros_twist_covariance
from tplatform_estimation.ekf.estimator import Estimate, EstimatorStatus, PoseEstimator
from tplatform_estimation.nodes.frame_outputs import FrameOutputs
from tplatform_core.params import ParameterError, Value
from tplatform_core.ros.cli import run_node
from tplatform_core.ros.intra_process import IntraProcess, LocalSubscription
from tplatform_core.ros.diagnostics import (DiagnosticsReporter, InputPeriod, NumericsTimer,
                                            NodeDiagnostics, OneShotTimer, PeriodSummary,
                                            StaleWatch, key_values)
from tplatform_core.ros.node_time import NodeTime
from tplatform_core.ros.parameters import DeclaredParameters, plain_value

NODE_NAME = 'pose_estimator'
# The input is stale after this many input periods without a message; the input
# period is learnt from the message stamps. staleness_timeout (re-initialise on a longer
# gap) is a separate, longer limit.
STALE_INPUT_PERIODS = 3
# Messages the input queue holds (best effort): 100 ms at 1 kHz; sensor-data QoS keeps 5,
# and a 5 ms pause of this process then loses measurements.
INPUT_QUEUE_DEPTH = 100
MODEL_KEYS = ('model', 'platform_file', 'ekf2_d_y')
FRAME_KEYS = ('frame_id', 'child_frame_id', 'publish_tf', 'publish_odom')
# The counters of /diagnostics (<name>_total), since the node started: a re-initialisation of
# the filter (reset, reconfigure) does not restart them.
COUNTERS = ('messages', 'estimates_published', 'poses_published', 'dropped_timestamps',
            'invalid_inputs', 'partial_inputs', 'no_valid_inputs', 'recoveries', 'stale_events',
            'input_gaps', 'input_missing', 'became_invalid', 'became_valid', 'undecodable_inputs')
# Validity changes are logged at most once a second each way (counted exactly on /diagnostics);
# the throttle is the node's own: rclpy's inspects the caller's frame on every call, also the
# suppressed ones, which costs milliseconds when the input flaps.
VALIDITY_LOG_PERIOD = 1.0
NS = 1_000_000_000
# Step outcomes that are counted (<counter>_total) and reported as events.
STATUS_COUNTERS = {
    EstimatorStatus.BAD_TIMESTAMP: 'dropped_timestamps',
    EstimatorStatus.RECOVERED: 'recoveries',
    EstimatorStatus.INVALID_INPUT: 'invalid_inputs',
    EstimatorStatus.PARTIAL_INPUT: 'partial_inputs',
    EstimatorStatus.NO_VALID_INPUT: 'no_valid_inputs',
}



class PoseEstimatorNode(Node):
    """Thin adapter: ActuatorState -> PoseEstimator.step -> PlatformState, pose, twist."""

    def __init__(self, intra_process: IntraProcess | None = None) -> None:
        """``intra_process``: the bus of a process that composes this node with the
        capacitance_estimator (self_sensing): the actuator states come from it in process,
        not from DDS."""
        super().__init__(NODE_NAME)
        self._params = DeclaredParameters(self, POSE_ESTIMATOR_PARAMS, self._on_change)
        self.add_on_set_parameters_callback(self._check_together)
        self._explicit = set(self._params.given)   # keys given: they override the calibration
        self._calibrations: dict[str, Calibration | None] = {}
        try:
            self._resolved = self._resolve(self._params.values)
        except ValueError as exc:
            raise ParameterError(f'{NODE_NAME}: {exc}') from None
        config = self._resolved.config
        self._estimator = PoseEstimator(config)
        self._warm_up()
        self._origin_ns: int | None = None   # stamps enter the core relative to the first one

        # the outputs are CDR templates (tplatform_core.cdr), filled in place and published
        # raw; rebuilt when the frame or the model name (their strings) change
        self._out_key: tuple[str, str] | None = None
        self._out_state = self._out_pose = self._out_twist = None
        self._reader = MessageReader(ActuatorState)
        self._z = np.zeros(2)            # l_DE [m]
        self._u = np.zeros(2)            # u = v_DE^2 [V^2]
        self._numerics = NumericsTimer()
        self._validity_logged = {True: -math.inf, False: -math.inf}
        self._state_pub = self.create_publisher(
            PlatformState, topics.STATE, 10,
            qos_overriding_options=QoSOverridingOptions.with_default_policies())
        self._pose_pub = self.create_publisher(PoseWithCovarianceStamped, topics.POSE, 10)
        self._twist_pub = self.create_publisher(TwistWithCovarianceStamped, topics.TWIST, 10)
        self._frames = FrameOutputs(self)       # /tf and odometry, publishers only while on
        self._frames.configure(config)
        # QoS overridable by parameters (qos_overrides.<resolved name>.subscription.*, e.g.
        # qos_overrides./tplatform/actuator_state.subscription.reliability in the root
        # namespace) so that a bag replay can run lossless (reliable, deep queue)
        # raw: read from its CDR bytes (tplatform_core.cdr), no message object per input;
        # composed with the RLS, its states are handed over in process (same bytes)
        subscribe = (partial(self.create_subscription, raw=True) if intra_process is None
                     else partial(intra_process.create_subscription, self))
        self._sub = subscribe(
            ActuatorState, topics.ACTUATOR_STATE, self._on_actuator_state,
            QoSProfile(depth=INPUT_QUEUE_DEPTH, reliability=ReliabilityPolicy.BEST_EFFORT),
            qos_overriding_options=QoSOverridingOptions.with_default_policies())
        self._input_topic = self._sub.topic_name     # resolved: for the log and /diagnostics
        self._reset_srv = self.create_service(Trigger, '~/reset', self._on_reset)
        self._set_srv = self.create_service(SetState, '~/set_state', self._on_set_state)

        self._last_seq: int | None = None
        self._seq_step: int | None = None     # learnt: the smallest forward step of last_sequence
        self._valid = False            # validity of the last published estimate
        # the last re-initialisation ('reason -> source'): kept here, since the estimator's
        # own list restarts when a reconfiguration rebuilds the model
        self._last_recovery = 'none'
        self._diagnostics = DiagnosticsReporter(
            self, self._statuses, float(self._params['diagnostics_period']),
            NodeDiagnostics(COUNTERS))
        # staleness and latency on the ROS clock under use_sim_time (a replay), else steady
        self._time = NodeTime.of(self)
        self._input = StaleWatch(self._time.now, self._time.age_slack)
        self._stale_timer = self.create_timer(0.05, self._check_staleness)
        self._input_period = InputPeriod(1.0 / config.update_rate)   # learnt from the stamps
        self._fast_stale_timer = OneShotTimer(self, self._on_fast_stale,
                                              STALE_INPUT_PERIODS * self._input_period.period)
        self.get_logger().info(f'estimating [q; q_dot] with {self._resolved.describe()}; '
                               f'input {self._input_topic}'
                               + (' (in process)' if isinstance(self._sub, LocalSubscription)
                                  else ''))
        self._log_warnings(self._resolved)

    # ---------------------------------------------------------------------- set-up
    def _warm_up(self) -> None:
        """Load/compile the kernels before the first message, not during it."""
        self._estimator.warm_up()

    def _calibration(self, spec: str) -> Calibration | None:
        """The calibration named by the 'calibration' parameter (read once per value)."""
        if spec not in self._calibrations:
            folder = find_calibration(spec)
            self._calibrations[spec] = load_calibration(folder) if folder is not None else None
        return self._calibrations[spec]

    def _resolve(self, values: dict[str, Value], explicit: set[str] | None = None
                 ) -> ResolvedConfig:
        """What runs for these parameter values (ValueError: refused, with the reason)."""
        try:
            resolved = resolve_config(values, self._explicit if explicit is None else explicit,
                                      self._calibration(str(values['calibration'])))
            resolve_platform_file(resolved.config.platform_file)
        except (ConfigurationRefused, CalibrationFileError, FileNotFoundError) as exc:
            raise ValueError(str(exc)) from None
        return resolved

    def _log_warnings(self, resolved: ResolvedConfig) -> None:
        for text in resolved.warnings:
            self.get_logger().warning(text)

    def _check_together(self, params: list[Parameter]) -> SetParametersResult:
        merged = dict(self._params.values)
        try:
            for p in params:
                if p.name in POSE_ESTIMATOR_PARAMS:
                    merged[p.name] = POSE_ESTIMATOR_PARAMS[p.name].validate(plain_value(p.value))
            self._resolve(merged, self._explicit | {p.name for p in params})
        except (ParameterError, ValueError) as exc:
            return SetParametersResult(successful=False, reason=str(exc))
        return SetParametersResult(successful=True)

    def _on_change(self, changed: dict[str, Value]) -> None:
        if 'diagnostics_period' in changed:
            self._diagnostics.set_period(float(changed['diagnostics_period']))
        self._explicit |= set(changed)
        try:
            self._resolved = self._resolve(self._params.values)
            self._log_warnings(self._resolved)
            text = self._estimator.reconfigure(self._resolved.config)
        except Exception as exc:  # noqa: BLE001 - a model that cannot be built: keep running
            self.get_logger().error(f'reconfiguration failed ({exc}); filter reset')
            self._estimator.reset()
            return
        if any(k in changed for k in MODEL_KEYS):
            self._warm_up()
        if any(k in changed for k in FRAME_KEYS):
            self._frames.configure(self._resolved.config)
        self.get_logger().info(f'{sorted(changed)}: {text}; now {self._resolved.describe()}')
        self._diagnostics.event(f'parameters {sorted(changed)} changed: {text}')

    # ---------------------------------------------------------------------- streaming
    def _on_actuator_state(self, data: bytes) -> None:
        """One ActuatorState, as its serialized (CDR) bytes."""
        t_cb = time.perf_counter()
        diag = self._diagnostics.state
        try:
            msg = self._reader.read_aligned(data)
        except CdrError as exc:
            diag.count('undecodable_inputs')
            self._diagnostics.event(f'actuator_state not decodable, dropped: {exc}')
            return
        self._input.arrived()
        diag.count('messages')
        stamp_ns = int(msg['header.stamp.sec'][0]) * NS + int(msg['header.stamp.nanosec'][0])
        self._rearm_stale_timer(stamp_ns)
        self._count_gaps(int(msg['last_sequence'][0]))
        if self._origin_ns is None:
            self._origin_ns = stamp_ns
        t = (stamp_ns - self._origin_ns) * 1e-9
        self._z[:] = msg['length']
        self._u[:] = msg['drive_voltage']
        with np.errstate(over='ignore', invalid='ignore'):
            # u = V^2 of (12); a non-finite u is the estimator's to report
            np.multiply(self._u, self._u, out=self._u)
        valid = msg['valid']
        self._numerics.start()
        rep = self._estimator.step(t, self._z, self._u, [bool(valid[0]), bool(valid[1])])
        self._numerics.stop()
        if rep.status is EstimatorStatus.RECOVERED:
            last = self._estimator.recoveries[-1]
            self._last_recovery = f'{last.reason} -> {last.source}'
        counter = STATUS_COUNTERS.get(rep.status)
        if counter is not None:
            diag.count(counter)
            self._diagnostics.event(rep.text)
        if rep.steps > 0 or rep.status in (EstimatorStatus.INITIALISED,
                                           EstimatorStatus.RECOVERED):
            self._numerics.start()
            est = self._estimator.estimate()       # the published covariance is computed here
            self._numerics.stop()
            self._publish_estimate(est, rep.text)
            # measurement time (actuator_state stamp: its block's last sample) -> pose
            # published, on the node clock [s]: the latency of the whole pipeline up to here
            self._time.sample_latency(diag, stamp_ns)
        diag.sample('processing_time', time.perf_counter() - t_cb)

    def _count_gaps(self, seq: int) -> None:
        """Missing actuator states from last_sequence (electrical sample index of each
        state's last sample; consecutive states differ by one block length, learnt)."""
        last, self._last_seq = self._last_seq, seq
        if last is None or seq <= last:
            return              # first, restarted RLS or reordered: the timestamp checks report it
        step = seq - last
        if self._seq_step is None or step < self._seq_step:
            self._seq_step = step
        elif step > self._seq_step:
            self._diagnostics.state.count('input_gaps')
            self._diagnostics.state.count('input_missing', step // self._seq_step - 1)

    def _stamp_ns(self, t: float) -> int:
        """Header stamp [ns] of estimator time t [s] (relative to the first input stamp)."""
        return (self._origin_ns or 0) + int(round(t * 1e9))

    def _track_validity(self, valid: bool, cause: str) -> None:
        """Log and count every change of validity of the published estimate."""
        if valid == self._valid:
            return
        self._valid = valid
        status = self._estimator.status.value
        # the counters are exact; the log lines at most one a second each (a flapping
        # input would flood the log), with the count so far
        now = time.monotonic()
        log = now - self._validity_logged[valid] >= VALIDITY_LOG_PERIOD
        if log:
            self._validity_logged[valid] = now
        if valid:
            n = self._diagnostics.state.count('became_valid')
            if log:
                self.get_logger().info(f'estimate valid ({status}): pose and twist published '
                                       f'[{n} times so far]')
            self._diagnostics.event(f'estimate valid ({status})')
        else:
            n = self._diagnostics.state.count('became_invalid')
            if log:
                self.get_logger().warning(f'estimate invalid ({status}: {cause}): pose and '
                                          f'twist not published until it recovers '
                                          f'[{n} times so far]')
            self._diagnostics.event(f'estimate invalid ({status}: {cause})')

    def _templates(self, frame: str, model: str) -> None:
        """The output templates for this frame id and model name (their only strings)."""
        if self._out_key == (frame, model):
            return
        self._out_key = (frame, model)
        self._out_state = MessageTemplate(PlatformState, {'header.frame_id': frame, 'model': model})
        self._out_pose = MessageTemplate(PoseWithCovarianceStamped, {'header.frame_id': frame})
        self._out_twist = MessageTemplate(TwistWithCovarianceStamped, {'header.frame_id': frame})
        # the ROS covariances are written straight into the messages (no copy)
        self._cov_pose = self._out_pose['pose.covariance']
        self._cov_twist = self._out_twist['twist.covariance']

    def _publish_estimate(self, est: Estimate, cause: str = '') -> None:
        # the three messages are CDR templates filled in place (1 kHz path: building and
        # converting message objects costs more than the filter step)
        self._templates(self._estimator.config.frame_id, est.model)
        st, pose, twist = self._out_state, self._out_pose, self._out_twist
        stamp_ns = self._stamp_ns(est.t)
        st.set_stamp(stamp_ns)
        st['q'][:] = est.q
        st['q_dot'][:] = est.q_dot
        st['covariance'][:] = est.covariance.ravel()
        st['innovation'][:] = est.innovation
        st.set('nis', est.nis)
        st.set('valid', bool(est.valid))
        self._state_pub.publish(st.tobytes())
        self._diagnostics.state.count('estimates_published')
        self._track_validity(bool(est.valid), cause or self._estimator.status_text)
        if not est.valid:
            return
        pose.set_stamp(stamp_ns)
        pose.set('pose.pose.position.x', est.q[0])
        pose.set('pose.pose.position.y', est.q[1])
        pose.set('pose.pose.orientation.z', math.sin(0.5 * est.q[2]))
        pose.set('pose.pose.orientation.w', math.cos(0.5 * est.q[2]))
        ros_pose_covariance(est.covariance, self._cov_pose)
        self._pose_pub.publish(pose.tobytes())
        twist.set_stamp(stamp_ns)
        twist.set('twist.twist.linear.x', est.q_dot[0])
        twist.set('twist.twist.linear.y', est.q_dot[1])
        twist.set('twist.twist.angular.z', est.q_dot[2])
        ros_twist_covariance(est.covariance, self._cov_twist)
        self._twist_pub.publish(twist.tobytes())
        if self._frames.active:
            sec, nanosec = divmod(stamp_ns, NS)
            self._frames.publish(sec, nanosec, est.q, est.q_dot, est.covariance, self._cov_pose)
        self._diagnostics.state.count('poses_published')

    # ---------------------------------------------------------------------- services
    def _on_reset(self, request: Trigger.Request, response: Trigger.Response):
        self._estimator.reset()
        response.success = True
        response.message = 'filter reset: the next actuator measurement initialises it'
        self._diagnostics.event(response.message)
        return response

    def _on_set_state(self, request: SetState.Request, response: SetState.Response):
        ok, text = self._estimator.set_state(np.asarray(request.q), np.asarray(request.q_dot),
                                             np.asarray(request.variance))
        response.success = bool(ok)
        response.message = text
        if ok and self._estimator.initialised:
            self._publish_estimate(self._estimator.estimate())
        self._diagnostics.event(f'set_state: {text}')
        return response

    # ---------------------------------------------------------------------- diagnostics
    def _rearm_stale_timer(self, stamp_ns: int) -> None:
        """Learn the input period from the stamps and re-arm the STALE_INPUT_PERIODS timer."""
        period = STALE_INPUT_PERIODS * self._input_period.update(stamp_ns)
        # 20 %: the learnt period creeps, and a rebuilt timer costs more than a reset
        self._fast_stale_timer.arm(period, tolerance=0.2)

    def _on_fast_stale(self) -> None:
        """No input for STALE_INPUT_PERIODS periods: mark the output stale on /diagnostics."""
        if not self._estimator.initialised or self._input.stale:
            return
        if self._time.sim and not self._input.age() >= self._fast_stale_timer.timeout:
            # a ROS clock driven by /clock jumps by whole steps, so the timer fires at a
            # step although input came within the timeout: look again one timeout later
            self._fast_stale_timer.arm(self._fast_stale_timer.timeout)
            return
        self._input.mark_stale()
        self._diagnostics.state.count('stale_events')
        self._diagnostics.event(
            f'input stale: no {self._input_topic} for {self._input.age() * 1e3:.1f} ms '
            f'({STALE_INPUT_PERIODS} input periods of {self._input_period.period * 1e3:.2f} ms)')

    def _check_staleness(self) -> None:
        """The slower check: no input for staleness_timeout (the fast timer may not have
        been armed, e.g. before the first stamp step)."""
        est = self._estimator
        if not est.initialised or self._input.stale:
            return
        age = self._input.age()
        if age > est.config.staleness_timeout and self._input.mark_stale():
            self._diagnostics.state.count('stale_events')
            self._diagnostics.event(f'input stale: no {self._input_topic} for {age:.3f} s')

    def _statuses(self, period: PeriodSummary) -> list[DiagnosticStatus]:
        return [self._filter_status(period)]

    def _filter_status(self, period: PeriodSummary) -> DiagnosticStatus:
        est = self._estimator
        cfg = est.config
        st = DiagnosticStatus(name=self._diagnostics.status_name('filter'),
                              hardware_id=self._diagnostics.hardware_id('tplatform'))
        staleness = self._input.age()
        lo, hi = est.nis_band
        nis_mean = est.nis_mean
        if not est.nis_window_filled:
            consistency = 'window filling'
        elif nis_mean > hi:
            consistency = 'above band (S_h, S_f too small or model mismatch)'
        elif nis_mean < lo:
            consistency = 'below band (noise matrices conservative)'
        else:
            consistency = 'consistent'
        if not est.initialised:
            st.level, st.message = DiagnosticStatus.WARN, est.status_text
        elif staleness > cfg.staleness_timeout or self._input.stale:
            st.level = DiagnosticStatus.STALE
            st.message = f'input stale for {staleness:.3f} s; estimate held, nothing published'
        elif est.status.valid:
            st.level = DiagnosticStatus.OK
            st.message = est.status.value
        else:
            st.level = DiagnosticStatus.WARN
            st.message = f'{est.status.value}: {est.status_text}'
        alarm = est.recovery_alarm() if est.initialised else ''
        if alarm and st.level != DiagnosticStatus.STALE:
            st.level, st.message = DiagnosticStatus.ERROR, alarm
        if period.events:
            st.message += ' | ' + period.event_text()
        processing = period.spread('processing_time')
        latency = period.spread('latency')
        calibration = self._resolved.calibration
        values = {
            'status': est.status.value, 'model': est.model.name,
            'integrator': cfg.integrator, 'update_rate [Hz]': cfg.update_rate,
            'valid': self._valid,
            'calibration': str(calibration.folder) if calibration else 'none',
            'calibration_files': (', '.join(str(f) for f in calibration.files)
                                  if calibration else 'none'),
            'noise_source': self._resolved.noise_source,
            'platform_file': cfg.platform_file,
            'configuration_warnings': ' | '.join(self._resolved.warnings) or 'none',
            'input_rate [1/s]': period.rate('messages'),
            'staleness [s]': staleness,
            'stale': self._input.stale,
            'stale_timeout [s]': STALE_INPUT_PERIODS * self._input_period.period,
            'nis_window_mean': nis_mean, 'nis_band_low': lo, 'nis_band_high': hi,
            'nis_consistency': consistency,
            'last_recovery': self._last_recovery,
            'recoveries_in_alarm_window': est.recent_recoveries() if est.initialised else 0,
            'processing_time_p50 [s]': processing.p50,
            'processing_time_p99 [s]': processing.p99,
            'latency_p50 [s]': latency.p50,
            'latency_p99 [s]': latency.p99,
            'latency_max [s]': latency.max,
            'cpu_share': period.cpu_share,
            **self._numerics.values(),
            **self._time.values(),
            **self._frames.values(),
            # the totals, recoveries_total among them: since the node started
            **period.total_values(),
        }
        st.values = key_values(values)
        return st


def main(argv: list[str] | None = None) -> int:
    return run_node(PoseEstimatorNode, __doc__, argv, name=NODE_NAME,
                    startup_errors=(ParameterError,))


if __name__ == '__main__':
    sys.exit(main())
