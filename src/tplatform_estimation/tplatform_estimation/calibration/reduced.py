"""Step 4: tau_y of the reduced model (17): matching the full model (12), or the camera.

The identified full model is simulated with the bag's input (as in step 3); the reduced
model (17), which replaces the vertical beam dynamics by the constraint (14) with constant
vertical force tau_y, is simulated with the same input from the same rest configuration;
tau_y minimises the mean squared difference of q between the two (mm, mm, deg, sampled
at the camera's frames).

In (17) d_y acts through D_r = J_qr^T D J_qr, i.e. on the q_y velocity that the constraint
(14) ties to r_dot; the appendix uses d_y = 0 for EKF2. As the paper's "fine tuning of the
structural damping at this stage", the reduced model's own d_y (``pose_estimator.ekf2_d_y``)
is fitted together with tau_y when ``fit_d_y`` is set (log-parametrised, bounded, bounded
least squares from the full model's d_y); otherwise it is held at ``reduced_d_y``.
tau_y alone is first located by a grid scan of the bounded interval around the static beam
force dV_b/dq_y (13) at the rest state (the cost may be multimodal: a wrong tau_y moves the
snap-through), then refined.

That is the paper's target (``target='full_model'``). It inherits the full model's error
in q_y: when the beam is not (6), the identified (12) can be right in q_x and alpha and
still off in q_y, and EKF2, which takes q_y from (14), then trades alpha for the lengths.
``target='camera'`` fits (14) itself to the camera instead: q_y(q_x, alpha; tau_y) of (14)
is affine in tau_y, so the tau_y whose constraint passes closest (least squares in q_y) to
the camera's poses is closed-form (:func:`constraint_tau_y`). Either way the record gives
that constraint residual, the measure of how well EKF2's q_y can follow the platform.

No rclpy.
"""
from __future__ import annotations

import math
import time
from dataclasses import dataclass
from typing import Any

import numpy as np
from scipy.optimize import least_squares, minimize_scalar

from tplatform_estimation.calibration.dynamics import FAIL_RESIDUAL, RESIDUAL_SCALE
from tplatform_estimation.calibration.simulate import (Sampler, input_grid, simulate_full,
                                                       simulate_reduced)
from tplatform_core.model import beam_vertical_force, q_of_r
from tplatform_core.model.platform_params import P_INDEX, PlatformParams
from tplatform_core.model.statics import minimum_from


@dataclass(frozen=True)
class ReducedFit:
    """Result of step 4: tau_y [N], RMS difference reduced - full (mm, mm, deg) and the RMS
    difference of each model to the camera."""

    tau_y: float
    tau_y_static: float
    rms_to_full: np.ndarray
    rms_to_full_start: np.ndarray     # at the static tau_y with d_y = reduced_d_y
    rms_reduced_to_camera: np.ndarray
    rms_full_to_camera: np.ndarray
    reduced_d_y: float
    simulations: int
    seconds: float
    target: str = 'full_model'
    #: RMS of q_y of (14) at the camera's (q_x, alpha) minus the camera's q_y [m]
    constraint_rms: float = float('nan')

    def report(self) -> dict[str, Any]:
        def d(r):
            return {'q_x_mm': float(r[0]), 'q_y_mm': float(r[1]), 'alpha_deg': float(r[2])}
        return {'tau_y': float(self.tau_y), 'target': self.target,
                'constraint_q_y_rms_to_camera_mm': float(self.constraint_rms * 1e3),
                'tau_y_static_at_rest': float(self.tau_y_static),
                'reduced_model_d_y': float(self.reduced_d_y),
                'rms_reduced_minus_full': d(self.rms_to_full),
                'rms_reduced_minus_full_at_static_tau_y_and_start_d_y': d(self.rms_to_full_start),
                'rms_reduced_to_camera': d(self.rms_reduced_to_camera),
                'rms_full_to_camera': d(self.rms_full_to_camera),
                'simulations': self.simulations, 'seconds': round(self.seconds, 1)}


#: fit_tau_y targets: the paper's (17) to (12), or (14) to the camera's poses.
TAU_Y_TARGETS = ('full_model', 'camera')


def constraint_q_y(params: PlatformParams, q: np.ndarray, tau_y: float) -> np.ndarray:
    """q_y [m] of the constraint (14) with vertical force ``tau_y`` [N] at the (q_x, alpha)
    of each row of ``q`` (F, 3) [m, m, rad]."""
    p = params.to_array()
    p[P_INDEX['tau_y']] = tau_y
    out = np.empty(3)
    q_y = np.empty(q.shape[0])
    for k in range(q.shape[0]):
        q_of_r(np.array([q[k, 0], q[k, 2]]), p, out)
        q_y[k] = out[1]
    return q_y


def constraint_tau_y(params: PlatformParams, q_camera: np.ndarray) -> tuple[float, float]:
    """(tau_y [N], RMS q_y residual [m]): the least-squares fit of (14) to the camera's poses
    ``q_camera`` (F, 3) [m, m, rad] (rows with a NaN are left out). (14) is affine in tau_y,
    so two evaluations give its slope and the fit is exact."""
    q = np.asarray(q_camera, dtype=np.float64)
    q = q[np.all(np.isfinite(q), axis=1)]
    if q.shape[0] < 2:
        raise ValueError('step 4: fewer than 2 camera poses to fit the constraint (14) to')
    base = constraint_q_y(params, q, 0.0)
    slope = constraint_q_y(params, q, 1.0) - base
    tau = float(np.dot(slope, q[:, 1] - base) / np.dot(slope, slope))
    residual = base + tau * slope - q[:, 1]
    return tau, float(np.sqrt(np.mean(residual * residual)))


def fit_tau_y(params: PlatformParams, t_u: np.ndarray, u: np.ndarray, t_camera: np.ndarray,
              q_camera: np.ndarray, *, h: float = 1e-3, reduced_d_y: float = 0.0,
              half_width: float = 15.0, grid_points: int = 61, fit_d_y: bool = True,
              max_nfev: int = 20, q_target: np.ndarray | None = None,
              target: str = 'full_model') -> ReducedFit:
    """Fit tau_y [N] (see the module docstring). ``params``: identified full model;
    ``t_u``, ``u``: input [s], [V^2]; ``t_camera``, ``q_camera``: camera times and q (the full
    model is compared at these times; the camera q only gives the starting rest state and
    the reported model-to-camera errors); ``half_width`` [N] around the static force.
    ``q_target`` (F, 3) at ``t_camera``: fit the reduced model to this trajectory instead of the
    full model's simulation (for tests with a known answer). ``target``: 'full_model' (the
    paper) or 'camera' (:func:`constraint_tau_y`; d_y is then not fitted)."""
    if target not in TAU_Y_TARGETS:
        raise ValueError(f'step 4: tau_y target {target!r} is not one of {TAU_Y_TARGETS}')
    if target == 'camera' and fit_d_y:
        raise ValueError("step 4: the reduced model's d_y is fitted against the full model; "
                         "with the camera target keep it fixed (fit_reduced_d_y: false)")
    t0 = time.perf_counter()
    keep = np.all(np.isfinite(q_camera), axis=1)
    t_camera, q_camera = np.asarray(t_camera)[keep], np.asarray(q_camera)[keep]
    if q_target is not None:
        q_target = np.asarray(q_target, dtype=np.float64)[keep]
    grid, U = input_grid(t_u, u, max(t_u[0], t_camera[0]), min(t_u[-1], t_camera[-1]), h)
    inside = (t_camera >= grid[0]) & (t_camera <= grid[-1])
    t_camera, q_camera = t_camera[inside], q_camera[inside]
    if q_target is not None:
        q_target = q_target[inside]
    sampler = Sampler(grid, t_camera)
    p_full = params.to_array()
    q0 = minimum_from(q_camera[0], U[0], p_full)
    x0 = np.zeros(6)
    x0[:3] = q0
    qg = np.empty((grid.size, 3))
    reached = simulate_full(x0, U, p_full, h, qg)
    if reached < grid.size:
        raise RuntimeError(f'step 4: the identified full model left the workspace at '
                           f't = {grid[reached - 1]:.3f} s; step 3 did not give a usable model')
    q_full = sampler(qg) if q_target is None else q_target
    tau_static = float(beam_vertical_force(q0, p_full))
    p_red = p_full.copy()
    p_red[P_INDEX['d_y']] = reduced_d_y
    xi0 = np.array([q0[0], q0[2], 0.0, 0.0])
    qr = np.empty((grid.size, 3))
    count = [0]

    def diff(tau: float) -> np.ndarray:
        count[0] += 1
        p_red[P_INDEX['tau_y']] = tau
        try:
            n = simulate_reduced(xi0, U, p_red, h, qr)
        except (ZeroDivisionError, FloatingPointError):
            n = 0
        q = sampler(qr)
        q[sampler.index + 1 >= n] = np.nan
        return q

    def cost_with(tau: float, d_y: float) -> float:
        keep_d = p_red[P_INDEX['d_y']]
        p_red[P_INDEX['d_y']] = d_y
        value = cost(tau)
        p_red[P_INDEX['d_y']] = keep_d
        return value

    def cost(tau: float) -> float:
        r = (diff(tau) - q_full) * RESIDUAL_SCALE
        r[~np.isfinite(r)] = FAIL_RESIDUAL
        return float(np.mean(r * r))

    d_y_start = params.d_y if fit_d_y and params.d_y > 0 else reduced_d_y
    p_red[P_INDEX['d_y']] = d_y_start
    if target == 'camera':
        tau = constraint_tau_y(params, q_camera)[0]
    else:
        taus = np.linspace(tau_static - half_width, tau_static + half_width, grid_points)
        costs = np.array([cost(t) for t in taus])
        k = int(np.argmin(costs))
        lo = taus[max(k - 1, 0)]
        hi = taus[min(k + 1, taus.size - 1)]
        sol = minimize_scalar(cost, bounds=(lo, hi), method='bounded',
                              options={'xatol': 1e-4, 'maxiter': 40})
        tau = float(sol.x) if sol.fun <= costs[k] else float(taus[k])
    d_y = d_y_start
    if fit_d_y and d_y_start > 0:
        def res(z):
            p_red[P_INDEX['d_y']] = d_y_start * math.exp(z[1])
            r = (diff(z[0]) - q_full) * RESIDUAL_SCALE
            r[~np.isfinite(r)] = FAIL_RESIDUAL
            return r.ravel() / math.sqrt(r.shape[0])

        ls = least_squares(res, [tau, 0.0], bounds=([tau_static - half_width, math.log(1e-3)],
                                                    [tau_static + half_width, math.log(10.0)]),
                           x_scale=[1.0, 1.0], diff_step=[1e-4, 1e-3], max_nfev=max_nfev)
        if 2.0 * ls.cost <= cost_with(tau, d_y_start):
            tau, d_y = float(ls.x[0]), d_y_start * math.exp(float(ls.x[1]))
    p_red[P_INDEX['d_y']] = d_y

    def rms(a, b):
        r = (a - b) * RESIDUAL_SCALE
        r[~np.isfinite(r)] = FAIL_RESIDUAL
        return np.sqrt(np.mean(r * r, axis=0))

    q_red = diff(tau)
    p_red[P_INDEX['d_y']] = reduced_d_y
    q_red_static = diff(tau_static)
    constraint = constraint_q_y(params, q_camera, tau) - q_camera[:, 1]
    return ReducedFit(tau, tau_static, rms(q_red, q_full), rms(q_red_static, q_full),
                      rms(q_red, q_camera), rms(q_full, q_camera), d_y, count[0],
                      time.perf_counter() - t0, target,
                      float(np.sqrt(np.mean(constraint * constraint))))
