"""The live self-sensing chain, offline: the same core calls as the two nodes, in the same order.

Live, ``bag_player`` publishes the recorded ElectricalSamples in bag order;
``capacitance_estimator`` makes one ``CapacitanceEstimator.process_block`` call
per message and publishes an ActuatorState for every accepted block;
``pose_estimator`` makes one ``PoseEstimator.step`` call per ActuatorState and
publishes a PlatformState for every call that reached an update-grid time.
:class:`SelfSensingChain` makes exactly those calls with exactly those values
(:func:`actuator_measurement` is the message-to-core translation of the pose
node), so that a replay through the live nodes and the offline evaluation give
the same numbers; ``test/evaluation/test_bag_replay.py`` checks it.

No rclpy.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import time

from tplatform_estimation.ekf.config import PoseEstimatorConfig
from tplatform_estimation.ekf.estimator import EstimatorStatus, PoseEstimator, RecoveryEvent
from tplatform_estimation.evaluation.recording import Recording
from tplatform_estimation.rls import (BlockResult, CapacitanceEstimator, CapacitanceEstimatorConfig,
                                      LengthMap)

NS = 1_000_000_000


def measurement_time(stamp_ns: int, origin_ns: int) -> float:
    """Core time of a header stamp, as the pose node computes it: seconds since the first
    actuator measurement's stamp ``origin_ns`` [s] (keeps full float resolution)."""
    return (int(stamp_ns) - int(origin_ns)) * 1e-9


def estimate_stamp_ns(t: float, origin_ns: int) -> int:
    """Header stamp [ns] the pose node gives an estimate at core time ``t`` [s]."""
    return int(origin_ns) + int(round(t * 1e9))


def estimate_stamps_ns(t: np.ndarray, origin_ns: int) -> np.ndarray:
    """:func:`estimate_stamp_ns` of every core time t [s] (K,), as int64 [ns]; equal to
    it element by element (np.rint rounds half to even as round does)."""
    return int(origin_ns) + np.rint(np.asarray(t, dtype=np.float64) * 1e9).astype(np.int64)


def actuator_measurement(stamp_ns: int, origin_ns: int, length, drive_voltage, valid
                         ) -> tuple[float, np.ndarray, np.ndarray, list[bool]]:
    """ActuatorState fields -> the arguments of ``PoseEstimator.step`` as the pose node
    builds them: (t [s] since ``origin_ns``, z = l_DE [m], u = v_DE^2 [V^2] (eq. (8)), valid)."""
    v = np.asarray(drive_voltage, dtype=np.float64)
    return (measurement_time(stamp_ns, origin_ns), np.asarray(length, dtype=np.float64), v * v,
            [bool(b) for b in valid])


#: Step outcomes after which the pose node publishes although no grid step was taken.
PUBLISH_WITHOUT_STEP = (EstimatorStatus.INITIALISED, EstimatorStatus.RECOVERED)


@dataclass
class ActuatorTrace:
    """What ``capacitance_estimator`` publishes, one row per accepted block (SI)."""

    stamp_ns: np.ndarray        # (K,) int64, stamp of the block's last sample
    capacitance: np.ndarray     # (K, 2) [F]
    resistance: np.ndarray      # (K, 2) [Ohm]
    length: np.ndarray          # (K, 2) [m]
    drive_voltage: np.ndarray   # (K, 2) [V]
    valid: np.ndarray           # (K, 2) bool
    rejected_blocks: int = 0

    @property
    def t(self) -> np.ndarray:
        """Stamps [s] (absolute; for plots and alignment, not for the filter)."""
        return self.stamp_ns.astype(np.float64) * 1e-9


@dataclass
class EstimateTrace:
    """What ``pose_estimator`` publishes on /tplatform/state, one row per message."""

    model: str
    stamp_ns: np.ndarray        # (K,) int64 header stamp of each message [ns]
    stamp: np.ndarray           # (K,) the same in s
    q: np.ndarray               # (K, 3) [m, m, rad]
    q_dot: np.ndarray           # (K, 3) [m/s, m/s, rad/s]
    valid: np.ndarray           # (K,) bool
    #: (K, 3, 3) published covariance of q = [q_x, q_y, alpha] [m^2, m rad, rad^2]
    #: (Estimate.covariance[:3, :3], the block the node puts in /tplatform/pose)
    pose_covariance: np.ndarray = field(default_factory=lambda: np.zeros((0, 3, 3)))
    status: list[str] = field(default_factory=list)
    recoveries: list[RecoveryEvent] = field(default_factory=list)
    compute_s: float = 0.0      # time spent in the estimator's step calls [s]


class _Growing:
    """Rows appended into a preallocated array that doubles when full (no per-row allocation
    beyond the row itself)."""

    def __init__(self, width: int, dtype=np.float64, capacity: int = 4096) -> None:
        self.a = np.empty((capacity, width), dtype=dtype)
        self.n = 0

    def append(self, row) -> None:
        if self.n == self.a.shape[0]:
            self.a = np.concatenate([self.a, np.empty_like(self.a)])
        self.a[self.n] = row
        self.n += 1

    def array(self) -> np.ndarray:
        return self.a[: self.n].copy()


class SelfSensingChain:
    """capacitance_estimator -> pose_estimator(s), as core calls.

    ``estimators`` maps a label (e.g. 'EKF2') to a configuration; each gets its own
    :class:`PoseEstimator` fed with the same actuator measurements.
    """

    def __init__(self, rls_config: CapacitanceEstimatorConfig, length_map: LengthMap | None,
                 estimators: dict[str, PoseEstimatorConfig]) -> None:
        self.rls = CapacitanceEstimator(rls_config, length_map)
        self.pose = {label: PoseEstimator(cfg) for label, cfg in estimators.items()}
        self._act = {k: _Growing(2) for k in ('capacitance', 'resistance', 'length', 'drive')}
        self._act_valid = _Growing(2, dtype=bool)
        self._act_stamp = _Growing(1, dtype=np.int64)
        self._rejected = 0
        self._est = {label: (_Growing(7), _Growing(1, dtype=bool), []) for label in self.pose}
        self._pose_cov = {label: _Growing(9) for label in self.pose}
        self._compute = {label: 0.0 for label in self.pose}
        self._stamp_ns = {label: _Growing(1, dtype=np.int64) for label in self.pose}
        self.origin_ns: int | None = None

    # -- the capacitance_estimator node's callback -----------------------------------------
    def on_electrical(self, v1, i1, v2, i2, first_sequence: int, stamp_ns: int,
                      sample_period: float) -> BlockResult:
        res = self.rls.process_block(v1, i1, v2, i2, first_sequence, stamp_ns, sample_period)
        if res.accepted:
            self._act['capacitance'].append(res.capacitance)
            self._act['resistance'].append(res.resistance)
            self._act['length'].append(res.length)
            self._act['drive'].append(res.drive_voltage)
            self._act_valid.append(res.valid)
            self._act_stamp.append(res.stamp_ns)
            self.on_actuator_state(res.stamp_ns, res.length, res.drive_voltage, res.valid)
        else:
            self._rejected += 1
        return res

    # -- the pose_estimator node's callback ------------------------------------------------
    def on_actuator_state(self, stamp_ns: int, length, drive_voltage, valid) -> None:
        if self.origin_ns is None:
            self.origin_ns = int(stamp_ns)
        t, z, u, ok = actuator_measurement(stamp_ns, self.origin_ns, length, drive_voltage, valid)
        for label, est in self.pose.items():
            t0 = time.perf_counter()
            report = est.step(t, z, u, ok)
            self._compute[label] += time.perf_counter() - t0
            if report.steps > 0 or report.status in PUBLISH_WITHOUT_STEP:
                e = est.estimate()
                rows, valids, status = self._est[label]
                self._stamp_ns[label].append(estimate_stamp_ns(e.t, self.origin_ns))
                rows.append((e.t, *e.q, *e.q_dot))
                self._pose_cov[label].append(e.covariance[:3, :3].ravel())
                valids.append(e.valid)
                status.append(report.status.value)

    # -- whole recordings --------------------------------------------------------------------
    def feed(self, rec: Recording, progress=None) -> None:
        """Every electrical block of ``rec`` in bag order; ``progress(n)`` after each 1000."""
        for b in range(rec.blocks):
            v, i = rec.voltage[b], rec.current[b]
            self.on_electrical(v[0], i[0], v[1], i[1], int(rec.first_sequence[b]),
                               int(rec.stamp_ns[b]), float(rec.sample_period[b]))
            if progress is not None and b % 1000 == 999:
                progress(1000)
        if progress is not None:
            progress(rec.blocks % 1000)

    def actuator_trace(self) -> ActuatorTrace:
        return ActuatorTrace(stamp_ns=self._act_stamp.array().reshape(-1),
                             capacitance=self._act['capacitance'].array(),
                             resistance=self._act['resistance'].array(),
                             length=self._act['length'].array(),
                             drive_voltage=self._act['drive'].array(),
                             valid=self._act_valid.array(), rejected_blocks=self._rejected)

    def estimate_trace(self, label: str) -> EstimateTrace:
        rows, valids, status = self._est[label]
        a = rows.array()
        stamp_ns = self._stamp_ns[label].array().reshape(-1)
        return EstimateTrace(model=self.pose[label].model.name, stamp_ns=stamp_ns,
                             stamp=stamp_ns.astype(np.float64) * 1e-9, q=a[:, 1:4],
                             q_dot=a[:, 4:7], valid=valids.array().reshape(-1),
                             pose_covariance=self._pose_cov[label].array().reshape(-1, 3, 3),
                             status=list(status), recoveries=list(self.pose[label].recoveries),
                             compute_s=self._compute[label])
