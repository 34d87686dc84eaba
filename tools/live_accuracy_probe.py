#!/usr/bin/env python3
"""The measuring process of tools/live_accuracy.py: a plain subscriber of the live service.

Knows only what a user of the running system sees: tplatform/pose
(geometry_msgs/PoseWithCovarianceStamped, reliable) and the camera tplatform/ground_truth
(tplatform_interfaces/CameraMeasurement, sensor-data QoS: header stamp = exposure time,
q = [q_x, q_y, alpha] [m, m, rad]). It keeps every message with its header stamp and ends
by the stamps (the nodes' clocks, which run slower than the wall clock on a loaded
machine), never by a sleep. The names are relative: the probe watches the platform of its
namespace (``--namespace``, default the root: /tplatform/pose):

* ``ok``: the camera stamps reach t_end = first pose + settle + duration [s], and the
  poses reach t_end as well (or they stop: they are given ``--pose-lag`` seconds of camera
  time beyond t_end, then the run ends and ``poses_stopped`` says so);
* ``no_pose``: the camera covers settle + duration + ``--no-pose-grace`` seconds and no
  pose has arrived;
* ``timeout``: ``--timeout`` wall-clock seconds passed first; ``interrupted``: SIGINT or
  SIGTERM (the harness stops the probe when a node dies).

Then it interpolates the pose at the camera stamps in [first pose + settle, t_end] inside
the span of received poses and prints one JSON line (keys: see :func:`summarise`): RMS
errors q_x, q_y [mm], alpha [deg], counts, and the gaps of the pose stream (consecutive
stamps more than ``--gap-factor`` median periods apart). It also keeps the latest
/diagnostics values (diagnostic_msgs, standard) of the three nodes, so that the harness can
say what each node ran and whether a pose gap was lost inside the pipeline. Progress goes to
stderr.

Examples (with a pipeline running on the same ROS_DOMAIN_ID):
    ./tplatform exec python tools/live_accuracy_probe.py --duration 15 --settle 2
    ./tplatform exec python tools/live_accuracy_probe.py --namespace /robot_a --save a.npz
"""
from __future__ import annotations

import argparse
import json
import math
import signal
import sys
import time
from dataclasses import dataclass, field

import numpy as np
import rclpy
from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import PoseWithCovarianceStamped
from rclpy.qos import HistoryPolicy, QoSProfile, ReliabilityPolicy
from rclpy.signals import SignalHandlerOptions
from tplatform_estimation.evaluation.metrics import pose_rms_errors
from tplatform_core.ros.diagnostics import qualified_node_name
from tplatform_core.ros.executor import LeanExecutor
from tplatform_core.topics import normalise_namespace
from tplatform_interfaces.msg import CameraMeasurement

POSE_TOPIC = 'tplatform/pose'
CAMERA_TOPIC = 'tplatform/ground_truth'
DIAGNOSTICS_TOPIC = '/diagnostics'
#: Nodes whose latest /diagnostics values the result carries (what they ran, what they
#: counted), to tell the harness where pose gaps come from.
DIAGNOSED_NODES = ('amplifier_sim', 'capacitance_estimator', 'pose_estimator')
NS = 1_000_000_000
#: Queue depth of both subscriptions: 1 s of poses at 1 kHz, so a briefly starved probe
#: does not lose messages of the reliable pose stream.
QUEUE_DEPTH = 1000


def yaw_of_quaternion(x: float, y: float, z: float, w: float) -> float:
    """Rotation about z of a unit quaternion [rad] (alpha of a planar pose)."""
    return math.atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z))


@dataclass
class Streams:
    """Every received message as (stamp [ns], q_x [m], q_y [m], alpha [rad])."""

    poses: list[tuple[int, float, float, float]] = field(default_factory=list)
    frames: list[tuple[int, float, float, float]] = field(default_factory=list)
    #: latest key/value strings of each diagnosed status, by status name
    diagnostics: dict[str, dict[str, str]] = field(default_factory=dict)

    def first_pose_ns(self) -> int | None:
        return self.poses[0][0] if self.poses else None

    def last_pose_ns(self) -> int | None:
        return self.poses[-1][0] if self.poses else None

    def camera_span_ns(self) -> tuple[int, int] | None:
        return (self.frames[0][0], self.frames[-1][0]) if self.frames else None


@dataclass(frozen=True)
class Window:
    """The stamps that decide the end of a run [s]."""

    settle_s: float
    duration_s: float
    pose_lag_s: float
    no_pose_grace_s: float

    def end_ns(self, first_pose_ns: int) -> int:
        """t_end [ns]: the last camera stamp compared."""
        return first_pose_ns + int((self.settle_s + self.duration_s) * NS)

    def status(self, streams: Streams) -> str | None:
        """'ok', 'poses_stopped' or 'no_pose' once the stamps decide the run; None: go on."""
        span = streams.camera_span_ns()
        if span is None:
            return None
        first = streams.first_pose_ns()
        if first is None:
            limit = (self.settle_s + self.duration_s + self.no_pose_grace_s) * NS
            return 'no_pose' if span[1] - span[0] >= limit else None
        t_end = self.end_ns(first)
        if span[1] < t_end:
            return None
        if streams.last_pose_ns() >= t_end:
            return 'ok'
        return 'poses_stopped' if span[1] >= t_end + self.pose_lag_s * NS else None


def pose_gaps(stamps_ns: np.ndarray, gap_factor: float) -> dict[str, float | int | None]:
    """Gaps of the pose stream: consecutive stamps further apart than ``gap_factor`` times
    the median period. Returns the period [ms], the count, the largest gap [ms] and the
    time inside gaps [s]."""
    if stamps_ns.size < 3:
        return {'pose_period_ms': None, 'gaps': 0, 'max_gap_ms': None, 'gap_time_s': 0.0}
    d = np.diff(stamps_ns).astype(np.float64)
    period = float(np.median(d))
    big = d[d > gap_factor * period]
    return {'pose_period_ms': period * 1e-6, 'gaps': int(big.size),
            'max_gap_ms': float(d.max()) * 1e-6, 'gap_time_s': float(big.sum()) * 1e-9}


def _finite_or_none(value: float) -> float | None:
    return float(value) if math.isfinite(value) else None


def summarise(streams: Streams, window: Window, status: str, gap_factor: float,
              wall_s: float) -> dict:
    """The result record: RMS errors (q_x, q_y [mm], alpha [deg]) of the pose interpolated
    at the camera stamps in [first pose + settle, t_end], inside the span of the poses."""
    poses = np.array(sorted(set(streams.poses)), dtype=np.float64).reshape(-1, 4)
    frames = np.array(sorted(set(streams.frames)), dtype=np.float64).reshape(-1, 4)
    out: dict = {'status': status, 'poses': int(poses.shape[0]), 'frames_received': int(frames.shape[0]),
                 'frames': 0, 'compared': 0, 'q_x_mm': None, 'q_y_mm': None, 'alpha_deg': None,
                 'nonfinite_poses': int((~np.isfinite(poses[:, 1:])).any(axis=1).sum()),
                 'settle_s': window.settle_s, 'duration_s': window.duration_s,
                 'pose_span_s': None, 'first_pose_after_first_frame_s': None,
                 'wall_s': round(wall_s, 2), 'diagnostics': streams.diagnostics}
    stamps = poses[:, 0].astype(np.int64)
    out.update(pose_gaps(stamps, gap_factor))
    if poses.shape[0] == 0 or frames.shape[0] == 0:
        return out
    first = int(stamps[0])
    out['pose_span_s'] = (int(stamps[-1]) - first) * 1e-9
    out['first_pose_after_first_frame_s'] = (first - int(frames[0, 0])) * 1e-9
    t_end = window.end_ns(first)
    t_from = first + int(window.settle_s * NS)
    sel = (frames[:, 0] >= t_from) & (frames[:, 0] <= t_end)
    out['frames'] = int(sel.sum())
    finite = np.isfinite(poses[:, 1:]).all(axis=1)
    # stamps relative to the first pose, so that float64 seconds keep ns resolution
    err = pose_rms_errors((frames[sel, 0] - first) * 1e-9, frames[sel, 1:],
                          (poses[finite, 0] - first) * 1e-9, poses[finite, 1:])
    out.update(compared=err.samples, q_x_mm=_finite_or_none(err.q_x_mm),
               q_y_mm=_finite_or_none(err.q_y_mm), alpha_deg=_finite_or_none(err.alpha_deg))
    return out


class Probe:
    """The subscriber node; callbacks drain their queues (one executor wake-up per batch)."""

    def __init__(self, namespace: str = '/') -> None:
        self.streams = Streams()
        namespace = normalise_namespace(namespace)
        self.node = rclpy.create_node('live_accuracy_probe', namespace=namespace)
        # the nodes of this namespace (statuses carry the node's namespace in their names)
        self._diagnosed = {qualified_node_name(namespace, n) for n in DIAGNOSED_NODES}
        reliable = QoSProfile(depth=QUEUE_DEPTH, history=HistoryPolicy.KEEP_LAST,
                              reliability=ReliabilityPolicy.RELIABLE)
        sensor = QoSProfile(depth=QUEUE_DEPTH, history=HistoryPolicy.KEEP_LAST,
                            reliability=ReliabilityPolicy.BEST_EFFORT)
        self.node.create_subscription(PoseWithCovarianceStamped, POSE_TOPIC, self._on_pose,
                                      reliable)
        self.node.create_subscription(CameraMeasurement, CAMERA_TOPIC, self._on_frame, sensor)
        self.node.create_subscription(DiagnosticArray, DIAGNOSTICS_TOPIC, self._on_diagnostics,
                                      QoSProfile(depth=100, reliability=ReliabilityPolicy.RELIABLE))
        # drains every queue per wake-up (200 messages each at most)
        self.executor = LeanExecutor(batch_limit=200)
        self.executor.add_node(self.node)

    def _on_pose(self, msg) -> None:
        p = msg.pose.pose
        o = p.orientation
        self.streams.poses.append((msg.header.stamp.sec * NS + msg.header.stamp.nanosec,
                                   p.position.x, p.position.y,
                                   yaw_of_quaternion(o.x, o.y, o.z, o.w)))

    def _on_frame(self, msg) -> None:
        q = msg.q
        self.streams.frames.append((msg.header.stamp.sec * NS + msg.header.stamp.nanosec,
                                    float(q[0]), float(q[1]), float(q[2])))

    def _on_diagnostics(self, msg) -> None:
        for status in msg.status:
            if status.name.split(':')[0] in self._diagnosed:
                self.streams.diagnostics[status.name] = {kv.key: kv.value for kv in status.values}

    def close(self) -> None:
        self.executor.remove_node(self.node)
        self.node.destroy_node()


def progress_line(streams: Streams, wall_s: float) -> str:
    span = streams.camera_span_ns()
    cam = f'{(span[1] - span[0]) * 1e-9:.1f} s' if span else '-'
    first = streams.first_pose_ns()
    lead = (f', poses end {(streams.last_pose_ns() - first) * 1e-9:.1f} s after the first'
            if first is not None else '')
    return (f'probe: {wall_s:.0f} s wall: {len(streams.poses)} poses, {len(streams.frames)} '
            f'frames (camera span {cam}{lead})')


def save_streams(streams: Streams, path: str) -> None:
    """Every pose and frame as arrays (stamp [ns], q_x [m], q_y [m], alpha [rad]) in an .npz."""
    np.savez_compressed(path, poses=np.array(streams.poses, dtype=np.float64).reshape(-1, 4),
                        frames=np.array(streams.frames, dtype=np.float64).reshape(-1, 4))


def run(window: Window, timeout_s: float, gap_factor: float, save: str | None = None,
        namespace: str = '/') -> dict:
    """Subscribe until the stamps decide the run (or timeout / signal); the result record."""

    stop = {'signal': False}

    def on_signal(signum, frame) -> None:  # noqa: ARG001 - signal handler signature
        stop['signal'] = True

    rclpy.init(signal_handler_options=SignalHandlerOptions.NO)
    signal.signal(signal.SIGINT, on_signal)
    signal.signal(signal.SIGTERM, on_signal)
    probe = Probe(namespace)
    t0 = time.monotonic()
    next_report = 5.0
    status = None
    try:
        while status is None:
            probe.executor.spin_once(timeout_sec=0.05)
            wall = time.monotonic() - t0
            status = window.status(probe.streams)
            if status is None and stop['signal']:
                status = 'interrupted'
            elif status is None and wall > timeout_s:
                status = 'timeout'
            if wall >= next_report:
                print(progress_line(probe.streams, wall), file=sys.stderr, flush=True)
                next_report += 5.0
    finally:
        probe.close()
        rclpy.try_shutdown()
    if save:
        save_streams(probe.streams, save)
    return summarise(probe.streams, window, status, gap_factor, time.monotonic() - t0)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog='live_accuracy_probe', description=__doc__.split('\n\n')[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter,
                                 epilog='\n\n'.join(__doc__.split('\n\n')[1:]))
    ap.add_argument('--duration', type=float, default=15.0,
                    help='seconds of camera frames compared, after the settle time [s] (default 15)')
    ap.add_argument('--settle', type=float, default=2.0,
                    help='seconds after the first pose left out [s] (default 2)')
    ap.add_argument('--pose-lag', type=float, default=5.0,
                    help='camera seconds beyond t_end to wait for the poses [s] (default 5)')
    ap.add_argument('--no-pose-grace', type=float, default=30.0,
                    help='camera seconds beyond settle + duration without any pose that end '
                         'the run as no_pose [s] (default 30)')
    ap.add_argument('--timeout', type=float, default=300.0,
                    help='wall-clock bound of the whole run [s] (default 300)')
    ap.add_argument('--gap-factor', type=float, default=5.0,
                    help='a pose gap is more than this many median periods (default 5)')
    ap.add_argument('--save', default=None, metavar='NPZ',
                    help='also save every received pose and frame to this .npz file')
    ap.add_argument('--namespace', default='/', metavar='NS',
                    help='namespace of the platform watched (default: the root, /tplatform/...)')
    args = ap.parse_args(argv)
    window = Window(args.settle, args.duration, args.pose_lag, args.no_pose_grace)
    result = run(window, args.timeout, args.gap_factor, args.save, args.namespace)
    print(json.dumps(result), flush=True)
    return 0


if __name__ == '__main__':
    sys.exit(main())
