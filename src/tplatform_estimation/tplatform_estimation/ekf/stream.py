"""A whole recorded measurement stream through :meth:`PoseEstimator.step`, compiled (no rclpy).

:func:`run_stream` gives, for the measurements (t, l_DE, v_DE^2, valid) of a recording,
exactly what a :class:`~tplatform_estimation.ekf.estimator.PoseEstimator` fed one
measurement at a time gives, and what the pose node publishes: one row per step call
that reached the update grid, or that initialised or recovered the filter. The loop runs
in the compiled ``run_measurements`` of the model's kernels, on the estimator's own
arrays; it hands back to Python for the measurements that the online step handles in
Python (the first one, a bad input, a time not after the previous one, an input gap, a
recovery), which then go through :meth:`PoseEstimator.step` itself. The published
covariance is computed for all rows at the end (:func:`published`), by the same
kernels as :meth:`PoseEstimator.estimate`.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from tplatform_estimation.ekf import constants as kc
from tplatform_estimation.ekf.covariance import full_rows
from tplatform_estimation.ekf.config import PoseEstimatorConfig
from tplatform_estimation.ekf.estimator import PoseEstimator
from tplatform_estimation.ekf.reports import EstimatorStatus

#: Step outcomes after which the pose node publishes although no grid step was taken.
PUBLISH_WITHOUT_STEP = (EstimatorStatus.INITIALISED, EstimatorStatus.RECOVERED)
_CODE = {EstimatorStatus(v): k for k, v in enumerate(kc.STATUS_VALUES)}
_STATUS = [EstimatorStatus(v) for v in kc.STATUS_VALUES]


@dataclass
class StreamRows:
    """The published estimates of a stream, one row each (model state; SI)."""

    t: np.ndarray          # (R,) estimate time [s] (grid time; measurement time after a reset)
    x: np.ndarray          # (R, n) model state
    P: np.ndarray          # (R, n, n) its covariance
    nis_mean: np.ndarray   # (R,) windowed NIS/dof [-]
    status: np.ndarray     # (R,) int, index into ekf.constants.STATUS_VALUES
    python_steps: int      # measurements that went through PoseEstimator.step in Python

    @property
    def valid(self) -> np.ndarray:
        """(R,) bool: the estimate may be used downstream (Estimate.valid)."""
        ok = [_CODE[s] for s in EstimatorStatus if s.valid]
        return np.isin(self.status, ok)

    def status_values(self) -> list[str]:
        return [kc.STATUS_VALUES[int(s)] for s in self.status]


def run_stream(est: PoseEstimator, t: np.ndarray, z: np.ndarray, u: np.ndarray,
               valid: np.ndarray) -> StreamRows:
    """Feed ``est`` the measurements t [s] (K,), z = l_DE [m] (K, m), u = v_DE^2 [V^2] (K, 2),
    valid (K, m) bool, in order, as K calls of ``est.step(t[k], z[k], u[k], valid[k])``
    would, and return the rows the pose node publishes. ``est`` is left in the state those
    calls leave (its status text excepted, which names the last status only)."""
    t = np.ascontiguousarray(t, dtype=np.float64)
    z = np.ascontiguousarray(z, dtype=np.float64)
    u = np.ascontiguousarray(u, dtype=np.float64)
    vf = np.ascontiguousarray(valid, dtype=np.float64)
    K = t.shape[0]
    n = est.model.n
    t_out = np.empty(K)
    X_out = np.empty((K, n))
    P_out = np.empty((K, n, n))
    nis_out = np.empty(K)
    status_out = np.zeros(K, dtype=np.int64)
    limits = np.array([est.model.z_low, est.model.z_high, est.config.staleness_timeout,
                       est.config.last_good_interval], dtype=np.float64)
    meas = est.meas
    lg = est.last_good
    state = np.zeros(kc.STATE_SIZE)
    kernel = est.model.kernels.run_measurements
    fixed = (est.x, est.P, est.h, t, z, u, vf)
    tail = (limits, *est.settings.args(), *est.ws.arrays(), meas.u_prev, meas.z_prev,
            meas.m_prev, meas.u_new, meas.z_new, meas.m_new, meas.u_last, meas.zi, meas.mi,
            meas.ui, *lg.arrays(), state, t_out, X_out, P_out, nis_out, status_out)
    rows = 0
    in_python = 0
    k = 0
    while k < K:
        if est.initialised and not (est.kinematic_start_pending or est.rest_restart_pending):
            state[kc.STATE_T_PREV] = est._t_prev
            state[kc.STATE_T] = est.t
            state[kc.STATE_STATUS] = _CODE[est.status]
            state[kc.STATE_ROWS] = rows
            lg.pack(state)
            k_stop, code, steps, flags, t_last = kernel(*fixed, k, *tail)
            rows = int(state[kc.STATE_ROWS])
            est._t_prev = float(state[kc.STATE_T_PREV])
            est.t = float(state[kc.STATE_T])
            est.status = _STATUS[int(state[kc.STATE_STATUS])]
            est.status_text = est.status.value
            lg.unpack(state)
            if k_stop >= K:
                break
            k = int(k_stop)
            if code == kc.RUN_FATAL:
                # advanced and committed in the loop: the rest of the step is Python's
                report = est._conclude(float(t[k]), int(steps), int(flags), float(t_last),
                                       False, '')
            else:
                report = est.step(float(t[k]), z[k], u[k], [bool(b) for b in valid[k]])
        else:
            report = est.step(float(t[k]), z[k], u[k], [bool(b) for b in valid[k]])
        in_python += 1
        if report.steps > 0 or report.status in PUBLISH_WITHOUT_STEP:
            t_out[rows] = est.t
            X_out[rows] = est.x
            P_out[rows] = est.P
            nis_out[rows] = est.nis_mean
            status_out[rows] = _CODE[est.status]
            rows += 1
        k += 1
    return StreamRows(t=t_out[:rows].copy(), x=X_out[:rows].copy(), P=P_out[:rows].copy(),
                      nis_mean=nis_out[:rows].copy(), status=status_out[:rows].copy(),
                      python_steps=in_python)


def published(est: PoseEstimator, rows: StreamRows) -> tuple[np.ndarray, np.ndarray]:
    """([q; q_dot] (R, 6) [m, m, rad, m/s, m/s, rad/s], published covariance (R, 6, 6) [SI^2])
    of the rows, as :meth:`PoseEstimator.estimate` gives them (the model's map to [q; q_dot],
    then the scale, NIS inflation and constraint variance of ``est.covariance_settings``)."""
    model = est.model
    R = rows.t.shape[0]
    if model.to_full_kernel is None and model.n != 6:
        raise ValueError(f'published: model {model.name} has no map to [q; q_dot]')
    x6, P6 = full_rows(model, rows.x, rows.P)
    return x6, est.covariance_settings.apply_many(P6, rows.nis_mean)


def warm_up(config: PoseEstimatorConfig) -> None:
    """Compile (or load from the numba cache) the kernels of :func:`run_stream` and
    :func:`published` for the model of ``config``, on a scratch estimator."""
    est = PoseEstimator(config.replace(initial_state='x0'))
    z = np.zeros((4, est.model.m))
    est.model.functions.h(np.ascontiguousarray(est.x0), est.model.p, z[0])
    z[:] = z[0]
    t = np.arange(4) / est.config.update_rate
    rows = run_stream(est, t, z, np.zeros((4, 2)), np.ones(z.shape, dtype=bool))
    published(est, rows)
