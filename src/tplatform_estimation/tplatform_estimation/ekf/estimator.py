"""The pose estimator: EKF2/EKF3 state, health checks and recovery (no rclpy).

:class:`PoseEstimator` owns one filter (model, preallocated workspace, state
x, P) and offers

* :meth:`PoseEstimator.step` for the online path: one actuator measurement
  (time [s], l_DE [m], u = v_DE^2 [V^2], validity) -> every update-grid step up
  to that time, in ONE call into compiled code;
* :meth:`PoseEstimator.run_offline` for a whole recorded trajectory (the loop
  runs in compiled code; Python only re-enters to recover from divergence);
* :meth:`PoseEstimator.reset`, :meth:`PoseEstimator.set_state`,
  :meth:`PoseEstimator.reconfigure` and :meth:`PoseEstimator.estimate`.

Bad input never raises on the step path: it is reported in :class:`StepReport`
(status + text) and handled as documented on :class:`EstimatorStatus`.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from enum import Enum

import numpy as np

from tplatform_estimation.ekf import kernels as kn
from tplatform_estimation.ekf.config import PoseEstimatorConfig
from tplatform_estimation.ekf.covariance import (CovarianceSettings, ros_pose_covariance,
                                                 ros_twist_covariance)
from tplatform_estimation.ekf.models import EstimatorModel, build_model, full_trajectory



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
    """Outcome of one :meth:`PoseEstimator.step` call."""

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
class RecoveryEvent:
    """A re-initialisation: when, why and from what."""

    t: float
    reason: str
    source: str  # 'kinematic', 'last_good' or 'x0'
    index: int = -1  # grid index (offline runs)


@dataclass
class OfflineResult:
    """Output of :meth:`PoseEstimator.run_offline` on the update grid."""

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


def u_from_voltage(v_DE: np.ndarray) -> np.ndarray:
    """Model input u = [v_DE1^2, v_DE2^2] [V^2] from drive voltages [V] (eq. (8))."""
    v = np.asarray(v_DE, dtype=np.float64)
    return v * v


def chi2_band(dof: int, window: int, probability: float) -> tuple[float, float]:
    """Two-sided band of the window mean of NIS/dof for a consistent filter [-]."""
    from scipy.stats import chi2  # noqa: PLC0415
    k = dof * window
    lo = chi2.ppf(0.5 * (1.0 - probability), k) / k
    hi = chi2.ppf(0.5 * (1.0 + probability), k) / k
    return float(lo), float(hi)


class PoseEstimator:
    """Continuous-discrete EKF of Section IV-B on the EKF2 or EKF3 model.

    ``model`` defaults to the one named by ``config.model`` built from
    ``config.platform_file``; tests pass stand-in models.
    """

    def __init__(self, config: PoseEstimatorConfig, model: EstimatorModel | None = None) -> None:
        self.config = config
        self.model = model if model is not None else build_model(
            config.model, config.platform_file, config.ekf2_d_y)
        self._setup()

    # -- configuration ----------------------------------------------------------------
    def _setup(self) -> None:
        cfg = self.config
        n, m = self.model.n, self.model.m
        self.ws = kn.FilterWorkspace.allocate(n, m, cfg.nis_window)
        self._ws_args = self.ws.arrays()
        self.x = np.zeros(n)
        self.P = np.eye(n)
        self._w = np.zeros(3)
        self._u_last = np.zeros(2)
        self._t_prev = math.nan
        self._z_prev = np.zeros(m)
        self._u_prev = np.zeros(2)
        self._m_prev = np.zeros(m)
        self._z_new = np.zeros(m)
        self._u_new = np.zeros(2)
        self._m_new = np.zeros(m)
        self._zi = np.zeros(m)
        self._mi = np.zeros(m)
        self._ui = np.zeros(2)
        self._cand_x = np.zeros(n)
        self._cand_P = np.zeros((n, n))
        self._good_x = np.zeros(n)
        self._good_P = np.zeros((n, n))
        self._apply_numbers()
        self.recoveries: list[RecoveryEvent] = []
        self.reset()

    def _apply_numbers(self) -> None:
        cfg = self.config
        n = self.model.n
        sf = np.asarray(self._model_sf(), dtype=np.float64)
        if sf.shape[0] != n:
            raise ValueError(f'S_f has {sf.shape[0]} entries, model {self.model.name} has {n} '
                             'states')
        self.Sf = sf
        self.Sh = np.asarray(cfg.S_h, dtype=np.float64)[: self.model.m].copy()
        self.h = 1.0 / cfg.update_rate
        nis_steps = max(1, int(round(cfg.nis_alarm_duration * cfg.update_rate)))
        self.cfg = kn.make_cfg(cfg.integrator, substeps=cfg.substeps, rtol=cfg.rk45_rtol,
                               atol_x=cfg.rk45_atol_x, atol_P=cfg.rk45_atol_P,
                               max_substeps=cfg.rk45_max_substeps,
                               nis_level=cfg.nis_alarm_level, nis_steps=nis_steps)
        self.x0 = self.model.state_from_full(np.asarray(cfg.x0))
        self.P0 = self.model.cov_from_full_diag(np.asarray(cfg.P0))
        self.nis_band = chi2_band(self.model.m, cfg.nis_window, cfg.nis_band_probability)
        self.covariance_settings = CovarianceSettings.from_config(cfg, self.model.name,
                                                                   self.nis_band[1])

    def _model_sf(self) -> tuple[float, ...]:
        if self.model.name in ('EKF2', 'EKF3'):
            return self.config.S_f_ekf2 if self.model.name == 'EKF2' else self.config.S_f_ekf3
        # generic (test) models: the first n entries of the EKF3 diagonal
        return self.config.S_f_ekf3[: self.model.n]

    def reconfigure(self, config: PoseEstimatorConfig) -> str:
        """Apply new parameters; returns a sentence saying what was re-initialised.

        Model / platform changes rebuild the model and carry the current [q; q_dot]
        over with covariance P0; integrator, rate and substep changes keep (x, P)
        but restart the NIS monitor and the update grid; noise changes take effect
        at the next step.
        """
        old = self.config
        self.config = config
        model_changed = (config.model != old.model or config.platform_file != old.platform_file
                         or config.ekf2_d_y != old.ekf2_d_y)
        if model_changed and self.model.name in ('EKF2', 'EKF3'):
            had = self.initialised
            x6 = self.estimate().q.tolist() + self.estimate().q_dot.tolist() if had else None
            t_prev = self._t_prev
            self.model = build_model(config.model, config.platform_file, config.ekf2_d_y)
            self._setup()
            if had and x6 is not None and all(math.isfinite(v) for v in x6):
                self.x[:] = self.model.state_from_full(np.asarray(x6))
                self.P[:, :] = self.P0
                self._restore_anchor(t_prev)
            return f're-initialised: model {old.model} -> {config.model}, state carried over'
        structural = (config.nis_window != old.nis_window)
        if structural:
            x, P, t_prev, had = self.x.copy(), self.P.copy(), self._t_prev, self.initialised
            self._setup()
            if had:
                self.x[:] = x
                self.P[:, :] = P
                self._restore_anchor(t_prev)
            return 're-initialised: NIS window changed, state kept'
        self._apply_numbers()
        if (config.integrator, config.update_rate, config.substeps) != \
                (old.integrator, old.update_rate, old.substeps):
            self.ws.reset_monitor()
            if self.initialised:
                # the new grid starts at the time of the current estimate
                self._anchor_grid(self.t if math.isfinite(self.t) else self._t_prev)
            return (f're-initialised integrator {config.integrator} at '
                    f'{config.update_rate:g} Hz, state kept')
        return 'parameters updated'

    def _restore_anchor(self, t_prev: float) -> None:
        """After _setup: continue from the previous measurement time (state already set)."""
        self._t_prev = t_prev
        self.initialised = True
        self.t = t_prev
        self._anchor_grid(t_prev)

    def warm_up(self) -> None:
        """Compile (or load from the numba cache) the kernels of the online and the offline
        path now, on a scratch estimator with x0, so that no measurement waits for
        compilation; this estimator's state is untouched."""
        est = PoseEstimator(self.config.replace(initial_state='x0'), self.model)
        z = np.zeros(est.model.m)
        est.model.raw[2](np.ascontiguousarray(est.x0), est.model.p, z)     # h(x0) [m]
        h = 1.0 / est.config.update_rate
        est.step(0.0, z, (0.0, 0.0))
        est.step(h, z, (0.0, 0.0))
        cov = est.estimate().covariance
        if cov.shape == (6, 6):   # the ROS layouts of the published covariance (node)
            ros_pose_covariance(cov, np.empty(36))
            ros_twist_covariance(cov, np.empty(36))
        t = h * np.arange(3)
        est.run_offline(t, np.tile(z, (3, 1)), np.zeros((3, 2)), x_init=est.x0)

    # -- state ---------------------------------------------------------------------------
    def reset(self) -> None:
        """Back to the start: x0/P0, no measurement seen; the next one initialises."""
        self.x[:] = self.x0
        self.P[:, :] = self.P0
        self.ws.reset_monitor()
        self.ws.info[:] = 0.0
        self.ws.info[kn.INFO_NIS] = np.nan
        self.ws.innov[:] = np.nan
        self.initialised = False
        self.t = math.nan
        self._t_prev = math.nan
        self._has_cand = False
        self._has_good = False
        self._cand_t = -math.inf
        self.status = EstimatorStatus.WAITING
        self.status_text = 'waiting for the first actuator measurement'

    def set_state(self, q, q_dot, var=None) -> tuple[bool, str]:
        """Set [q [m, m, rad]; q_dot [m/s, m/s, rad/s]] and the diagonal of its covariance.

        ``var`` all zeros (or None) means P0. EKF2 keeps q_x, alpha and their rates
        (q_y follows from (14)). Returns (accepted, message); a rejected request
        leaves the filter unchanged.
        """
        try:
            q = np.asarray(q, dtype=np.float64).reshape(3)
            qd = np.asarray(q_dot, dtype=np.float64).reshape(3)
            v = np.zeros(6) if var is None else np.asarray(var, dtype=np.float64).reshape(6)
        except (TypeError, ValueError):
            return False, 'q, q_dot need 3 numbers and variance 6 numbers'
        if not (np.all(np.isfinite(q)) and np.all(np.isfinite(qd)) and np.all(np.isfinite(v))):
            return False, 'rejected: q, q_dot and variance must be finite'
        for name, value, bound in zip(('q_x', 'q_y', 'alpha'), q, self.model.workspace):
            if abs(value) > bound:
                return False, (f'rejected: {name} = {value:g} outside the workspace '
                               f'(|{name}| <= {bound:g})')
        if np.any(v < 0.0):
            return False, 'rejected: variances must not be negative'
        x6 = np.concatenate([q, qd])
        x = self.model.state_from_full(x6)
        if np.all(v == 0.0):
            P = self.P0.copy()
        else:
            P = self.model.cov_from_full_diag(v)
            if np.any(np.diag(P) <= 0.0):
                return False, 'rejected: the variances of the estimated states must be positive'
        self.x[:] = x
        self.P[:, :] = P
        self.ws.reset_monitor()
        self._has_cand = False
        note = ' (EKF2: q_y, q_y_dot follow from (14))' if self.model.name == 'EKF2' else ''
        self.status_text = 'state set' + note
        return True, 'ok' + note

    def estimate(self) -> Estimate:
        """The current estimate as [q; q_dot] [m, m, rad, m/s, m/s, rad/s] and the published
        6x6 covariance [SI^2] (:mod:`tplatform_estimation.ekf.covariance`: the filter's P
        mapped to [q; q_dot], scaled, inflated by the windowed NIS, EKF2's constraint
        variance added)."""
        x6, P6 = self.model.to_full(self.x, self.P)
        cov = self.covariance_settings.apply(P6, self.nis_mean)
        return Estimate(t=self.t, q=x6[:3].copy(), q_dot=x6[3:6].copy(), covariance=cov,
                        model=self.model.name, innovation=self.ws.innov.copy(),
                        nis=float(self.ws.info[kn.INFO_NIS]),
                        valid=self.initialised and self.status.valid)

    @property
    def nis_mean(self) -> float:
        """Windowed mean of NIS/dof [-] (expected 1 for a consistent filter)."""
        return float(self.ws.aux[kn.AUX_NIS_MEAN])

    @property
    def nis_window_filled(self) -> bool:
        return int(self.ws.aux[kn.AUX_NIS_COUNT]) >= self.ws.ring.shape[0]

    def is_stale(self, now: float) -> bool:
        """True when the last measurement is older than staleness_timeout at ``now`` [s]."""
        return (not self.initialised) or (now - self._t_prev > self.config.staleness_timeout)

    # -- online ----------------------------------------------------------------------------
    def _anchor_grid(self, t: float) -> None:
        self.ws.aux[kn.AUX_GRID_T0] = t
        self.ws.aux[kn.AUX_GRID_K] = 1.0

    def _clean_input(self, z, u, valid) -> tuple[bool, str]:
        """Copy into _z_new/_u_new/_m_new; returns (u was bad, text). Plain float code:
        this runs once per measurement on the online path."""
        m = self.model.m
        notes = []
        lo, hi = self.model.z_low, self.model.z_high
        try:
            zz = [float(v) for v in z]
        except (TypeError, ValueError):
            zz = []
        try:
            vv = [bool(v) for v in valid] if valid is not None else [True] * m
        except TypeError:
            vv = []
        for r in range(m):
            zr = zz[r] if r < len(zz) else math.nan
            ok = vv[r] if r < len(vv) else False
            if ok and not (lo < zr < hi):  # False for NaN too
                notes.append(f'l_DE{r + 1} = {zr!r} not plausible')
                ok = False
            self._z_new[r] = zr if math.isfinite(zr) else 0.0
            self._m_new[r] = 1.0 if ok else 0.0
        try:
            uu = [float(v) for v in u]
        except (TypeError, ValueError):
            uu = []
        bad_u = len(uu) != 2 or not all(math.isfinite(v) and v >= 0.0 for v in uu)
        if bad_u:
            notes.append(f'input u = {uu!r} invalid, previous input held')
            self._u_new[:] = self._u_prev if self.initialised else 0.0
        else:
            self._u_new[0] = uu[0]
            self._u_new[1] = uu[1]
        return bad_u, '; '.join(notes)

    def _commit_measurement(self, t: float) -> None:
        self._t_prev = t
        self._z_prev[:] = self._z_new
        self._u_prev[:] = self._u_new
        self._m_prev[:] = self._m_new

    def _initial_state(self, z: np.ndarray, mask: np.ndarray) -> tuple[np.ndarray, str]:
        if self.config.initial_state == 'kinematic' and self.model.kinematic is not None \
                and np.all(mask > 0.5):
            x = self.model.kinematic(z.copy(), self.x0.copy())
            if x is not None and np.all(np.isfinite(x)):
                return np.asarray(x, dtype=np.float64), 'kinematic'
        return self.x0.copy(), 'x0'

    def step(self, t: float, z, u, valid=None) -> StepReport:
        """Process one actuator measurement.

        t: measurement time [s]; z: l_DE [m] (2,); u: [v_DE1^2, v_DE2^2] [V^2];
        valid: per-actuator validity (default all valid). Never raises on bad
        values: the report says what happened.
        """
        if not isinstance(t, (int, float)) or not math.isfinite(t):
            return self._report(EstimatorStatus.BAD_TIMESTAMP, f'measurement time {t!r} '
                                'not finite: dropped')
        bad_u, note = self._clean_input(z, u, valid)
        if not self.initialised:
            x, source = self._initial_state(self._z_new, self._m_new)
            self.x[:] = x
            self.P[:, :] = self.P0
            self.ws.reset_monitor()
            self._anchor_grid(t)
            self._u_last[:] = self._u_new
            self._commit_measurement(t)
            self.initialised = True
            self.t = t
            return self._report(EstimatorStatus.INITIALISED, f'initialised from {source}'
                                + (f'; {note}' if note else ''), stamp=t)
        dt = t - self._t_prev
        if not dt > 0.0:
            return self._report(EstimatorStatus.BAD_TIMESTAMP,
                                f'measurement time {t:.6f} s not after the previous '
                                f'{self._t_prev:.6f} s: dropped')
        if dt > self.config.staleness_timeout:
            reason = (f'input gap of {dt:.3f} s > staleness_timeout '
                      f'{self.config.staleness_timeout:g} s')
            self._recover(t, reason)
            self._commit_measurement(t)
            return self._report(EstimatorStatus.RECOVERED, reason + ': re-initialised from '
                                + self.recoveries[-1].source, stamp=t)
        try:
            steps, flags, t_last = self.model.kernels.advance(
                self.x, self.P, self.h, self._t_prev, self._u_prev, self._z_prev, self._m_prev,
                t, self._u_new, self._z_new, self._m_new, self._u_last, self._w, self.Sf,
                self.Sh, self.model.p, self.cfg, kn.FLAGS_FATAL, *self._ws_args, self._zi,
                self._mi, self._ui)
        except ArithmeticError:
            # a model kernel compiled with Python's error model raised (e.g. 1/0 at a
            # diverged state): same as a non-finite state
            steps, flags, t_last = 1, kn.FLAG_NONFINITE, t
        self._commit_measurement(t)
        if steps == 0:
            return self._report(self.status, 'decimated: no update-grid time reached',
                                steps=0, stamp=self.t)
        self.t = t_last
        if flags & kn.FLAGS_FATAL:
            reason = describe_flags(flags & kn.FLAGS_FATAL)
            self._recover(t, reason)
            return self._report(EstimatorStatus.RECOVERED, f'{reason}: re-initialised from '
                                f'{self.recoveries[-1].source}', steps=steps, flags=flags,
                                stamp=t)
        self._remember_good(t_last)
        if bad_u:
            status = EstimatorStatus.INVALID_INPUT
        elif flags & kn.FLAG_NO_MEASUREMENT:
            status = EstimatorStatus.NO_VALID_INPUT
        elif flags & kn.FLAG_PARTIAL_MEASUREMENT:
            status = EstimatorStatus.PARTIAL_INPUT
        elif flags & kn.FLAG_RK45_LIMIT:
            status = EstimatorStatus.RK45_LIMIT
        else:
            status = EstimatorStatus.OK
        text = note or describe_flags(flags) or 'ok'
        return self._report(status, text, steps=steps, flags=flags, stamp=t_last)

    def _report(self, status: EstimatorStatus, text: str, steps: int = 0, flags: int = 0,
                stamp: float = math.nan) -> StepReport:
        if status is not EstimatorStatus.BAD_TIMESTAMP:
            self.status = status
            self.status_text = text
        return StepReport(status=status, text=text, steps=steps, flags=flags, stamp=stamp)

    def _remember_good(self, t: float) -> None:
        # two stages: a healthy state becomes "last good" only after last_good_interval,
        # so a divergence that is just starting does not poison the fallback
        if self.ws.aux[kn.AUX_NIS_RUN] > 0.0:
            return
        if t - self._cand_t >= self.config.last_good_interval:
            if self._has_cand:
                self._good_x[:] = self._cand_x
                self._good_P[:, :] = self._cand_P
                self._has_good = True
            self._cand_x[:] = self.x
            self._cand_P[:, :] = self.P
            self._cand_t = t
            self._has_cand = True

    def _recover(self, t: float, reason: str) -> None:
        source = ''
        guess = self.x.copy() if np.all(np.isfinite(self.x)) else self.x0.copy()
        if self.config.recovery == 'kinematic' and self.model.kinematic is not None \
                and np.all(self._m_new > 0.5):
            x = self.model.kinematic(self._z_new.copy(), guess)
            if x is not None and np.all(np.isfinite(x)):
                self.x[:] = x
                self.P[:, :] = self.P0
                source = 'kinematic'
        if not source and self._has_good:
            self.x[:] = self._good_x
            self.P[:, :] = self._good_P
            source = 'last_good'
        if not source:
            self.x[:] = self.x0
            self.P[:, :] = self.P0
            source = 'x0'
        self.ws.reset_monitor()
        self._anchor_grid(t)
        self._u_last[:] = self._u_new
        self._has_cand = False
        self._cand_t = -math.inf
        self.t = t
        self.recoveries.append(RecoveryEvent(t=t, reason=reason, source=source))

    # -- offline -------------------------------------------------------------------------
    def run_offline(self, t, z, u, valid=None, *, correct: bool = True,
                    keep_covariance: bool = False, x_init=None, P_init=None) -> OfflineResult:
        """Filter a recorded trajectory; the loop runs in compiled code.

        t: measurement times [s] (N,), strictly increasing; z: l_DE [m] (N, 2);
        u: [v_DE1^2, v_DE2^2] [V^2] (N, 2); valid: (N, 2) bool or None. The
        update grid starts at t[0] with step 1/update_rate; z, u are interpolated
        linearly onto it. ``correct=False`` gives the open-loop model (same model
        and integrator, no update). The initial state is ``x_init`` or, as in
        :meth:`step`, from ``initial_state``. Divergence is recovered from as online.
        The estimator's own online state is left untouched except its config use.
        """
        t = np.asarray(t, dtype=np.float64).reshape(-1)
        z = np.asarray(z, dtype=np.float64).reshape(t.shape[0], -1)
        u = np.asarray(u, dtype=np.float64).reshape(t.shape[0], 2)
        m, n = self.model.m, self.model.n
        if t.shape[0] < 2 or not np.all(np.diff(t) > 0.0) or not np.all(np.isfinite(t)):
            raise ValueError('run_offline: t needs at least 2 finite, strictly increasing times')
        mask = np.ones((t.shape[0], m), dtype=bool) if valid is None else \
            np.asarray(valid, dtype=bool).reshape(t.shape[0], m).copy()
        with np.errstate(invalid='ignore'):
            mask &= np.isfinite(z[:, :m]) & (z[:, :m] > self.model.z_low) \
                & (z[:, :m] < self.model.z_high)
        zc = np.where(mask, z[:, :m], 0.0)
        uc = _forward_fill(u)
        h = self.h
        K = int(math.floor((t[-1] - t[0]) / h * (1.0 + 1e-12) + 1e-9)) + 1
        grid = t[0] + h * np.arange(K)
        Zg = np.ascontiguousarray(np.stack([np.interp(grid, t, zc[:, r]) for r in range(m)], 1))
        Ug = np.ascontiguousarray(np.stack([np.interp(grid, t, uc[:, i]) for i in range(2)], 1))
        Mg = np.ascontiguousarray(np.stack(
            [(np.interp(grid, t, mask[:, r].astype(float)) > 1.0 - 1e-12).astype(float)
             for r in range(m)], 1))
        ws = kn.FilterWorkspace.allocate(n, m, self.config.nis_window)
        args = ws.arrays()
        x = np.empty(n)
        P = np.empty((n, n))
        events: list[RecoveryEvent] = []
        if x_init is not None:
            x[:] = np.asarray(x_init, dtype=np.float64).reshape(n)
        else:
            x[:], source = self._initial_state(Zg[0], Mg[0])
        P[:, :] = self.P0 if P_init is None else np.asarray(P_init, dtype=np.float64)
        X_out = np.empty((K, n))
        P_out = np.empty((K if keep_covariance else 0, n, n))
        info_out = np.zeros((K, kn.INFO_SIZE))
        innov_out = np.full((K, m), np.nan)
        X_out[0] = x
        if keep_covariance:
            P_out[0] = P
        info_out[0, kn.INFO_NIS] = np.nan
        cfg = self.cfg.copy()
        cfg[kn.CFG_CORRECT] = 1.0 if correct else 0.0
        stop_mask = kn.FLAGS_FATAL if correct else (kn.FLAG_NONFINITE | kn.FLAG_P_NOT_PD)
        lag = max(1, int(round(self.config.last_good_interval / h)))
        k = 1
        while k < K:
            ws.aux[kn.AUX_PROGRESS] = k - 1
            try:
                k_stop = self.model.kernels.run(x, P, h, Ug, Zg, Mg, self._w, self.Sf, self.Sh,
                                                self.model.p, cfg, k, stop_mask, *args, X_out,
                                                P_out, info_out, innov_out)
            except ArithmeticError:
                # a model kernel raised (1/0 at a diverged state): that step is non-finite
                k_stop = int(ws.aux[kn.AUX_PROGRESS]) + 1
                info_out[k_stop, kn.INFO_FLAGS] = kn.FLAG_NONFINITE
                info_out[k_stop, kn.INFO_NIS] = np.nan
            if k_stop >= K:
                break
            reason = describe_flags(int(info_out[k_stop, kn.INFO_FLAGS]) & stop_mask)
            source = self._recover_offline(x, P, Zg[k_stop], Mg[k_stop], X_out, P_out,
                                           info_out, k_stop, lag, correct)
            ws.reset_monitor()
            events.append(RecoveryEvent(t=float(grid[k_stop]), reason=reason, source=source,
                                        index=k_stop))
            X_out[k_stop] = x
            if keep_covariance:
                P_out[k_stop] = P
            k = k_stop + 1
        flags = info_out[:, kn.INFO_FLAGS].astype(np.int64)
        return OfflineResult(t=grid, x=X_out, full=full_trajectory(self.model, X_out),
                             flags=flags, nis=info_out[:, kn.INFO_NIS],
                             nis_mean=info_out[:, kn.INFO_NIS_MEAN],
                             substeps=info_out[:, kn.INFO_SUBSTEPS], innovation=innov_out,
                             P=P_out if keep_covariance else None, events=events,
                             model=self.model.name)

    def _recover_offline(self, x, P, z, mask, X_out, P_out, info_out, k, lag,
                         correct) -> str:
        if correct and self.config.recovery == 'kinematic' and self.model.kinematic is not None \
                and np.all(mask > 0.5):
            guess = X_out[k - 1] if np.all(np.isfinite(X_out[k - 1])) else self.x0
            xk = self.model.kinematic(z.copy(), guess.copy())
            if xk is not None and np.all(np.isfinite(xk)):
                x[:] = xk
                P[:, :] = self.P0
                return 'kinematic'
        j = k - lag
        while j >= 0:
            fl = int(info_out[j, kn.INFO_FLAGS])
            if not (fl & kn.FLAGS_FATAL) and np.all(np.isfinite(X_out[j])):
                x[:] = X_out[j]
                P[:, :] = P_out[j] if P_out.shape[0] > j else self.P0
                return 'last_good'
            j -= lag
        x[:] = self.x0
        P[:, :] = self.P0
        return 'x0'


def _forward_fill(u: np.ndarray) -> np.ndarray:
    """Replace non-finite rows of u by the last finite row (zeros before the first)."""
    out = np.array(u, dtype=np.float64)
    last = np.zeros(out.shape[1])
    for k in range(out.shape[0]):
        if np.all(np.isfinite(out[k])) and np.all(out[k] >= 0.0):
            last = out[k]
        else:
            out[k] = last
    return out


_FLAG_TEXT = (
    (kn.FLAG_NONFINITE, 'state or covariance not finite'),
    (kn.FLAG_P_NOT_PD, 'covariance not positive definite'),
    (kn.FLAG_NIS_ALARM, 'NIS above the alarm level for nis_alarm_duration'),
    (kn.FLAG_S_NOT_PD, 'innovation covariance not positive definite, update skipped'),
    (kn.FLAG_RK45_LIMIT, 'RK45 substep bound reached'),
    (kn.FLAG_NO_MEASUREMENT, 'no valid actuator length, prediction only'),
    (kn.FLAG_PARTIAL_MEASUREMENT, 'one actuator length invalid, updated with the other'),
)


def describe_flags(flags: int) -> str:
    """Human-readable text of a FLAG_* mask ('' for none)."""
    return '; '.join(text for bit, text in _FLAG_TEXT if flags & bit)


def run_offline(config: PoseEstimatorConfig, t, l_DE, u, valid=None, *,
                model: EstimatorModel | None = None, correct: bool = True,
                keep_covariance: bool = False, x_init=None) -> OfflineResult:
    """Evaluation entry point: filter a whole recording with the given configuration.

    t [s] (N,), l_DE [m] (N, 2), u = v_DE^2 [V^2] (N, 2), valid (N, 2) or None.
    ``correct=False`` runs the open-loop model baseline.
    """
    est = PoseEstimator(config, model)
    return est.run_offline(t, l_DE, u, valid, correct=correct, keep_covariance=keep_covariance,
                           x_init=x_init)
