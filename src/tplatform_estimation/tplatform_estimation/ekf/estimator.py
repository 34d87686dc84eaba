"""The pose estimator: EKF2/EKF3 state, online step and reconfiguration (no rclpy).

:class:`PoseEstimator` owns one filter (model, preallocated workspace, state
x, P) and offers

* :meth:`PoseEstimator.step` for the online path: one actuator measurement
  (time [s], l_DE [m], u = v_DE^2 [V^2], validity) -> every update-grid step up
  to that time, in ONE call into compiled code;
* :meth:`PoseEstimator.run_offline` for a whole recorded trajectory
  (:mod:`tplatform_estimation.ekf.offline`);
* :meth:`PoseEstimator.reset`, :meth:`PoseEstimator.set_state`,
  :meth:`PoseEstimator.reconfigure` and :meth:`PoseEstimator.estimate`.

Re-initialisation (first measurement, divergence, input gap) follows the one rule
of :mod:`tplatform_estimation.ekf.recovery`. Bad input never raises on the step
path: it is reported in :class:`StepReport` (status + text) and handled as
documented on :class:`EstimatorStatus`. The report types live in
:mod:`tplatform_estimation.ekf.reports` and are importable from here.
"""
from __future__ import annotations

import math

import numpy as np

from tplatform_estimation.ekf import kernels as kn
from tplatform_estimation.ekf import offline
from tplatform_estimation.ekf.config import PoseEstimatorConfig
from tplatform_estimation.ekf.covariance import (CovarianceSettings, ros_pose_covariance,
                                                 ros_twist_covariance)
from tplatform_estimation.ekf.kernel_args import AdvanceCall, FilterSettings, OnlineMeasurements
from tplatform_estimation.ekf.models import EstimatorModel, build_model
from tplatform_estimation.ekf.odometry import body_twist, ros_body_twist_covariance
from tplatform_estimation.ekf.recovery import (FallbackState, LastGoodTracker, RecoveryEvent,
                                               kinematic_start, reinitialise, rest_state)
from tplatform_estimation.ekf.reports import (Estimate, EstimatorStatus, OfflineResult,
                                              StepReport, chi2_band, describe_flags)

__all__ = ['Estimate', 'EstimatorStatus', 'OfflineResult', 'PoseEstimator', 'RecoveryEvent',
           'StepReport', 'chi2_band', 'describe_flags', 'run_offline']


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
        """Allocate the arrays of the model's shape, derive the numbers, reset."""
        n, m = self.model.n, self.model.m
        self.ws = kn.FilterWorkspace.allocate(n, m, self.config.nis_window)
        self.x = np.zeros(n)
        self.P = np.eye(n)
        self._t_prev = math.nan       # time of the previous measurement [s]
        self.meas = OnlineMeasurements.allocate(m)
        self.last_good = LastGoodTracker(n)
        self._apply_numbers()
        self.recoveries: list[RecoveryEvent] = []
        self.reset()

    def _apply_numbers(self) -> None:
        """The numbers derived from the configuration (no array of the state replaced)."""
        config = self.config
        n = self.model.n
        sf = np.asarray(self._model_sf(), dtype=np.float64)
        if sf.shape[0] != n:
            raise ValueError(f'S_f has {sf.shape[0]} entries, model {self.model.name} has {n} '
                             'states')
        nis_steps = max(1, int(round(config.nis_alarm_duration * config.update_rate)))
        kernel_cfg = kn.make_cfg(config.integrator, substeps=config.substeps,
                                 rtol=config.rk45_rtol, atol_x=config.rk45_atol_x,
                                 atol_P=config.rk45_atol_P,
                                 max_substeps=config.rk45_max_substeps,
                                 nis_level=config.nis_alarm_level, nis_steps=nis_steps)
        Sh = np.asarray(config.S_h, dtype=np.float64)[: self.model.m].copy()
        self.settings = FilterSettings(w=np.zeros(3), Sf=sf, Sh=Sh, p=self.model.p,
                                       kernel_cfg=kernel_cfg)
        self.h = 1.0 / config.update_rate      # update-grid step [s]
        self.x0 = self.model.state_from_full(np.asarray(config.x0))
        self.P0 = self.model.cov_from_full_diag(np.asarray(config.P0))
        self.nis_band = chi2_band(self.model.m, config.nis_window, config.nis_band_probability)
        self.covariance_settings = CovarianceSettings.from_config(config, self.model.name,
                                                                   self.nis_band[1])
        self._advance = AdvanceCall(self.model.kernels.advance, self.x, self.P, self.h,
                                    self.meas, self.settings, kn.FLAGS_FATAL, self.ws)

    @property
    def Sf(self) -> np.ndarray:
        """Diagonal of the process noise S_f (21b) of the model state (n,)."""
        return self.settings.Sf

    @property
    def Sh(self) -> np.ndarray:
        """Diagonal of the measurement noise S_h (23) (m,) [m^2]."""
        return self.settings.Sh

    @property
    def kernel_cfg(self) -> np.ndarray:
        """The float vector of the compiled kernels (layout CFG_* of ekf.constants)."""
        return self.settings.kernel_cfg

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
        est.model.functions.h(np.ascontiguousarray(est.x0), est.model.p, z)     # h(x0) [m]
        h = 1.0 / est.config.update_rate
        est.step(0.0, z, (0.0, 0.0))
        est.step(h, z, (0.0, 0.0))
        cov = est.estimate().covariance
        if cov.shape == (6, 6):   # the ROS layouts of the published covariance (node)
            ros_pose_covariance(cov, np.empty(36))
            ros_twist_covariance(cov, np.empty(36))
            q, q_dot = est.estimate().q, est.estimate().q_dot     # the odometry (node)
            body_twist(q, q_dot, np.empty(3))
            ros_body_twist_covariance(q, q_dot, cov, np.empty(36))
        rest_state(est.model, z, np.zeros(2))       # the kinematic start's statics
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
        #: started from x0 only because the first measurement was not valid in every row:
        #: the first one that is re-initialises by the kinematic inversion
        self.kinematic_start_pending = False
        #: restarted after an input gap from a measurement not valid in every row: the first
        #: one that is restarts the filter at the rest state (see _recover)
        self.rest_restart_pending = False
        self.t = math.nan
        self._t_prev = math.nan
        self.last_good.clear()
        # the recovery alarm counts the re-initialisations after a reset only
        self._alarm_from = len(self.recoveries)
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
        self.last_good.drop_candidate()
        self.rest_restart_pending = False     # the state given replaces the pending restart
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
        """Copy into the new measurement of ``meas``; returns (u was bad, text). Plain
        float code: this runs once per measurement on the online path."""
        m = self.model.m
        meas = self.meas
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
            meas.z_new[r] = zr if math.isfinite(zr) else 0.0
            meas.m_new[r] = 1.0 if ok else 0.0
        try:
            uu = [float(v) for v in u]
        except (TypeError, ValueError):
            uu = []
        bad_u = len(uu) != 2 or not all(math.isfinite(v) and v >= 0.0 for v in uu)
        if bad_u:
            notes.append(f'input u = {uu!r} invalid, previous input held')
            meas.u_new[:] = meas.u_prev if self.initialised else 0.0
        else:
            meas.u_new[0] = uu[0]
            meas.u_new[1] = uu[1]
        return bad_u, '; '.join(notes)

    def _commit_measurement(self, t: float) -> None:
        self._t_prev = t
        self.meas.commit()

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
        kinematic = self.config.initial_state == 'kinematic'
        complete = bool(np.all(self.meas.m_new > 0.5))
        if not self.initialised:
            if kinematic and complete:
                source = self._kinematic_start(None)
            else:
                self.x[:] = self.x0
                self.P[:, :] = self.P0
                source = 'x0'
            self.kinematic_start_pending = kinematic and not complete
            return self._start(t, source, note)
        dt = t - self._t_prev
        if not dt > 0.0:
            return self._report(EstimatorStatus.BAD_TIMESTAMP,
                                f'measurement time {t:.6f} s not after the previous '
                                f'{self._t_prev:.6f} s: dropped')
        if self.kinematic_start_pending and complete:
            # the first measurement valid in every row: start there, as initial_state says
            self.kinematic_start_pending = False
            return self._start(t, self._kinematic_start(FallbackState(self.x.copy(),
                                                                      self.P.copy())),
                               note or 'first measurement valid in every row')
        if dt > self.config.staleness_timeout:
            reason = (f'input gap of {dt:.3f} s > staleness_timeout '
                      f'{self.config.staleness_timeout:g} s')
            self._recover(t, reason, after_gap=True)
            self._commit_measurement(t)
            return self._report(EstimatorStatus.RECOVERED, reason + ': re-initialised from '
                                + self.recoveries[-1].source, stamp=t)
        if self.rest_restart_pending and complete:
            self.rest_restart_pending = False
            rest = rest_state(self.model, self.meas.z_new, self.meas.u_new)
            if rest is not None:
                self.x[:] = rest
                self.P[:, :] = self.P0
                return self._start(t, 'rest state', note or 'the first measurement valid in '
                                   'every row after an input gap')
        try:
            steps, flags, t_last = self._advance(self._t_prev, t)
        except ArithmeticError:
            # a model kernel compiled with Python's error model raised (e.g. 1/0 at a
            # diverged state): same as a non-finite state
            steps, flags, t_last = 1, kn.FLAG_NONFINITE, t
        self._commit_measurement(t)
        return self._conclude(t, steps, flags, t_last, bad_u, note)

    def _conclude(self, t: float, steps: int, flags: int, t_last: float, bad_u: bool,
                  note: str) -> StepReport:
        """The rest of :meth:`step` after the grid steps up to measurement time t [s]
        (``steps`` taken, OR of their ``flags``, grid time ``t_last`` [s] of the last) and
        the commit of the measurement: recovery, last good state, status."""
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
        self.last_good.observe(t_last, self.x, self.P, self.config.last_good_interval,
                               nis_alarm_running=self.ws.aux[kn.AUX_NIS_RUN] > 0.0)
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

    def _kinematic_start(self, otherwise: FallbackState | None) -> str:
        """(x, P) from the current measurement by :func:`ekf.recovery.kinematic_start`."""
        return kinematic_start(self.x, self.P, model=self.model, z=self.meas.z_new,
                               mask=self.meas.m_new, u=self.meas.u_new, x0=self.x0,
                               P0=self.P0, otherwise=otherwise)

    def _start(self, t: float, source: str, note: str) -> StepReport:
        """The state was just set at measurement time t [s] from ``source``: restart the NIS
        monitor and the update grid there."""
        self.ws.reset_monitor()
        self._anchor_grid(t)
        self.meas.u_last[:] = self.meas.u_new
        self._commit_measurement(t)
        self.initialised = True
        self.t = t
        return self._report(EstimatorStatus.INITIALISED, f'initialised from {source}'
                            + (f'; {note}' if note else ''), stamp=t)

    def _report(self, status: EstimatorStatus, text: str, steps: int = 0, flags: int = 0,
                stamp: float = math.nan) -> StepReport:
        if status is not EstimatorStatus.BAD_TIMESTAMP:
            self.status = status
            self.status_text = text
        return StepReport(status=status, text=text, steps=steps, flags=flags, stamp=stamp)

    def recent_recoveries(self, t: float | None = None) -> int:
        """Re-initialisations in the recovery_alarm_window [s] up to measurement time ``t``
        [s] (default: the estimator's time)."""
        now = self.t if t is None else t
        if not math.isfinite(now):
            return 0
        since = now - self.config.recovery_alarm_window
        count = 0
        for event in reversed(self.recoveries[self._alarm_from:]):
            if event.t < since:
                break
            count += 1
        return count

    def recovery_alarm(self, t: float | None = None) -> str:
        """'' or, when recent_recoveries reaches recovery_alarm_count (not 0), why the
        estimate is not to be trusted."""
        limit = self.config.recovery_alarm_count
        count = self.recent_recoveries(t)
        if limit <= 0 or count < limit:
            return ''
        last = self.recoveries[-1]
        return (f're-initialised {count} times in {self.config.recovery_alarm_window:g} s '
                f'(last: {last.reason} -> {last.source}): the model keeps failing the '
                'measurements, the estimate is not to be trusted')

    def _recover(self, t: float, reason: str, *, after_gap: bool = False) -> None:
        """Re-initialise at time t [s] by the rule of ekf.recovery (the fallback is the
        tracked last good state) and restart the grid, the NIS monitor and the tracker.
        ``after_gap``: no input for longer than staleness_timeout; with kinematic recovery
        the filter restarts at the rest state the lengths pick, with P0 (module docstring of
        ekf.recovery: the held state may be on the other branch by now, and the inversion
        from it can land on a root that the filter keeps), at once when both lengths are
        valid, else from the fallback until the first measurement that has both."""
        kinematic = self.config.recovery == 'kinematic'
        complete = bool(np.all(self.meas.m_new > 0.5))
        rest = None
        if after_gap and kinematic and complete:
            rest = rest_state(self.model, self.meas.z_new, self.meas.u_new)
        if rest is not None:
            self.x[:] = rest
            self.P[:, :] = self.P0
            source = 'rest state'
        else:
            source = reinitialise(self.x, self.P, model=self.model, kinematic=kinematic,
                                  z=self.meas.z_new, mask=self.meas.m_new, guess=self.x,
                                  last_good=self.last_good.state, x0=self.x0, P0=self.P0)
        self.ws.reset_monitor()
        self._anchor_grid(t)
        self.meas.u_last[:] = self.meas.u_new
        self.last_good.restart()
        self.kinematic_start_pending = False
        self.rest_restart_pending = after_gap and kinematic and not complete
        self.t = t
        self.recoveries.append(RecoveryEvent(t=t, reason=reason, source=source))

    # -- offline -------------------------------------------------------------------------
    def run_offline(self, t, z, u, valid=None, *, correct: bool = True,
                    keep_covariance: bool = False, x_init=None, P_init=None,
                    covariance: bool = True) -> OfflineResult:
        """Filter a recorded trajectory; the loop runs in compiled code
        (:func:`tplatform_estimation.ekf.offline.run_trajectory`).

        t: measurement times [s] (N,), strictly increasing; z: l_DE [m] (N, 2);
        u: [v_DE1^2, v_DE2^2] [V^2] (N, 2); valid: (N, 2) bool or None. The
        update grid starts at t[0] with step 1/update_rate; z, u are interpolated
        linearly onto it. ``correct=False`` gives the open-loop model (same model
        and integrator, no update). The initial state is ``x_init`` or, as in
        :meth:`step`, from ``initial_state``. Divergence is recovered from as online.
        ``covariance=False`` with ``correct=False``: the state alone, P not integrated.
        The estimator's own online state is left untouched.
        """
        return offline.run_trajectory(self.model, self.config, self.settings, self.h, self.x0,
                                      self.P0, t, z, u, valid, correct=correct,
                                      keep_covariance=keep_covariance, x_init=x_init,
                                      P_init=P_init, covariance=covariance)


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
