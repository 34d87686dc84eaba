"""What the pose estimator hands out, and how to read it (no rclpy).

* :class:`EstimatorStatus` and :class:`StepReport`: the outcome of one online step;
* :class:`Estimate`: the current estimate as [q; q_dot] with its published covariance;
* :class:`OfflineResult`: a whole recorded trajectory filtered on the update grid;
* :func:`describe_flags`: the text of the kernels' FLAG_* mask;
* :func:`chi2_band`: the consistency band of the windowed NIS (Section IV-B).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from enum import Enum

import numpy as np
from scipy.stats import chi2

from tplatform_estimation.ekf import constants as kc
from tplatform_estimation.ekf.recovery import RecoveryEvent


class EstimatorStatus(str, Enum):
    """What the last step did; the text of a :class:`StepReport` gives the details."""

    WAITING = 'waiting'                # no measurement yet (after start or reset)
    INITIALISED = 'initialised'        # first measurement: state set (kinematic or x0)
    OK = 'ok'                          # predicted and updated with both lengths
    PARTIAL_INPUT = 'partial_input'    # one length invalid: updated with the other
    NO_VALID_INPUT = 'no_valid_input'  # no valid length: prediction only (open loop)
    INVALID_INPUT = 'invalid_input'    # non-finite voltage: previous input held
    RK45_LIMIT = 'rk45_limit'          # RK45 substep bound hit (estimate still used)
    BAD_TIMESTAMP = 'bad_timestamp'    # measurement not after the previous one: dropped
    RECOVERED = 'recovered'            # diverged or input gap: re-initialised this step

    @property
    def valid(self) -> bool:
        """Whether an estimate produced with this status may be used downstream."""
        return self in (EstimatorStatus.OK, EstimatorStatus.PARTIAL_INPUT,
                        EstimatorStatus.RK45_LIMIT, EstimatorStatus.INVALID_INPUT)


@dataclass
class StepReport:
    """Outcome of one :meth:`~tplatform_estimation.ekf.estimator.PoseEstimator.step` call."""

    status: EstimatorStatus
    text: str
    steps: int = 0             # update-grid steps taken (0: nothing new to publish)
    flags: int = 0             # OR of the kernels' FLAG_* over the steps
    stamp: float = math.nan    # time of the estimate after the call [s]


@dataclass
class Estimate:
    """The current estimate as [q; q_dot] with its 6x6 covariance (SI)."""

    t: float
    q: np.ndarray
    q_dot: np.ndarray
    covariance: np.ndarray
    model: str
    innovation: np.ndarray
    nis: float
    valid: bool


@dataclass
class OfflineResult:
    """Output of :func:`~tplatform_estimation.ekf.offline.run_trajectory` on the update grid."""

    t: np.ndarray            # grid times [s], (K,)
    x: np.ndarray            # model states (K, n)
    full: np.ndarray         # [q; q_dot] (K, 6)
    flags: np.ndarray        # FLAG_* per step (K,), int
    nis: np.ndarray          # NIS per step (K,), NaN without update
    nis_mean: np.ndarray     # windowed mean NIS/dof (K,)
    substeps: np.ndarray     # integrator substeps per step (K,)
    innovation: np.ndarray   # (K, m)
    P: np.ndarray | None     # (K, n, n) if requested
    events: list[RecoveryEvent] = field(default_factory=list)
    model: str = ''

    @property
    def q(self) -> np.ndarray:
        return self.full[:, :3]

    @property
    def q_dot(self) -> np.ndarray:
        return self.full[:, 3:]


_FLAG_TEXT = (
    (kc.FLAG_NONFINITE, 'state or covariance not finite'),
    (kc.FLAG_P_NOT_PD, 'covariance not positive definite'),
    (kc.FLAG_NIS_ALARM, 'NIS above the alarm level for nis_alarm_duration'),
    (kc.FLAG_S_NOT_PD, 'innovation covariance not positive definite, update skipped'),
    (kc.FLAG_RK45_LIMIT, 'RK45 substep bound reached'),
    (kc.FLAG_NO_MEASUREMENT, 'no valid actuator length, prediction only'),
    (kc.FLAG_PARTIAL_MEASUREMENT, 'one actuator length invalid, updated with the other'),
)


def describe_flags(flags: int) -> str:
    """Human-readable text of a FLAG_* mask ('' for none)."""
    return '; '.join(text for bit, text in _FLAG_TEXT if flags & bit)


def chi2_band(dof: int, window: int, probability: float) -> tuple[float, float]:
    """Two-sided band of the window mean of NIS/dof for a consistent filter [-]."""
    k = dof * window
    lo = chi2.ppf(0.5 * (1.0 - probability), k) / k
    hi = chi2.ppf(0.5 * (1.0 + probability), k) / k
    return float(lo), float(hi)
