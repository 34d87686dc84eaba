"""Step 3: b_top, l_crj, C_jh, eta_j, d_x, d_y, d_alpha from the camera's q, eq. (12).

The full model (12) is simulated open loop with the bag's measured input u = v_DE^2
(:mod:`~tplatform_estimation.calibration.simulate`, compiled L-stable Rosenbrock, one call
per simulation) from the rest state of the candidate model nearest the first camera
frame; the residuals are the differences to the camera's q at every frame, in mm, mm and
deg (the units of Table I), divided by sqrt(frames), so the cost is the mean square error
(the integral squared error per unit time at the camera's fixed frame rate).

Unknowns are scaled for the optimizer: C_11, C_12, eta_j, d_x, d_y, d_alpha are
log-parametrised (z = ln(theta / theta_start)); b_top, l_crj, C_2j, C_3j linear
(z = (theta - theta_start) / scale). Everything is bounded (:data:`DYNAMIC_PARAMETERS`).
While l_cr varies the kinematic parameters follow it (``KinematicsOfLcr``), so the model's
l_DE(q) keeps matching the camera's lengths; b_top is absorbed exactly by b_j and v_j.

The fit (:func:`fit_dynamics`) is multi-start: a quasi-random screen of the bounded box,
then bounded trust-region least squares (``scipy.optimize.least_squares``, forward
differences) from the start values and the best screened points. Parameters to which the
camera response is insensitive (relative Jacobian column norm below ``min_sensitivity``
at the start) are held at their start value and reported as not identifiable from the bag.

No rclpy.
"""
from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from scipy.optimize import least_squares
from scipy.stats import qmc

from tplatform_estimation.calibration.kinematics import KinematicsOfLcr
from tplatform_estimation.calibration.simulate import Sampler, input_grid, simulate_full
from tplatform_core.model.platform_params import P_INDEX, PlatformParams
from tplatform_core.model.statics import minimum_from

#: Residual units: q_x, q_y in mm, alpha in deg (Table I).
RESIDUAL_SCALE = np.array([1e3, 1e3, 180.0 / math.pi])
#: Residual of a frame the simulation did not reach (left the workspace / not finite).
FAIL_RESIDUAL = 50.0
_KIN_KEYS = ('a', 'b', 'v', 'w')


@dataclass(frozen=True)
class DynamicParameter:
    """One unknown of step 3: p-vector name, transform and bounds (in parameter units)."""

    name: str
    log: bool
    low: float
    high: float
    scale: float = 1.0   # linear parameters: z = (theta - start) / scale

    def to_z(self, theta: float, start: float) -> float:
        return math.log(theta / start) if self.log else (theta - start) / self.scale

    def from_z(self, z: float, start: float) -> float:
        return start * math.exp(z) if self.log else start + z * self.scale

    def z_bounds(self, start: float) -> tuple[float, float]:
        lo, hi = self.to_z(self.low, start), self.to_z(self.high, start)
        return (min(lo, hi), max(lo, hi))


def default_parameters(start: PlatformParams) -> tuple[DynamicParameter, ...]:
    """Bounds around the start values: geometry within physical limits, Yeoh constants
    within a factor 4 (order 1) or +-3 |start| (orders 2, 3), damping within decades."""
    out = [DynamicParameter('b_top', False, 1e-3, 12e-3, 1e-3),
           DynamicParameter('l_cr_1', False, 0.0, 6e-3, 1e-3),
           DynamicParameter('l_cr_2', False, 0.0, 6e-3, 1e-3)]
    for j in (1, 2):
        c = start.C[j - 1]
        out.append(DynamicParameter(f'C_1{j}', True, c[0] / 4.0, c[0] * 4.0))
        for h in (2, 3):
            m = abs(c[h - 1]) if c[h - 1] != 0 else c[0] * 0.2
            out.append(DynamicParameter(f'C_{h}{j}', False, c[h - 1] - 3 * m,
                                        c[h - 1] + 3 * m, m))
    for j in (1, 2):
        e = start.eta[j - 1]
        out.append(DynamicParameter(f'eta_{j}', True, e / 20.0, e * 20.0))
    out.append(DynamicParameter('d_x', True, start.d_x / 100.0, start.d_x * 1000.0))
    out.append(DynamicParameter('d_y', True, start.d_y / 100.0, start.d_y * 100.0))
    out.append(DynamicParameter('d_alpha', True, start.d_alpha / 100.0, start.d_alpha * 1000.0))
    # Order the C entries as in the p-vector report: C_11, C_21, C_31, C_12, ...
    return tuple(out)


class ResponseProblem:
    """The residual function of step 3 (and of the tests): z -> camera-frame residuals.

    ``t_u`` (n,) [s], ``u`` (n, 2) [V^2]: measured input; ``t_camera`` (F,), ``q_camera`` (F, 3):
    camera; ``start``: start parameters (the fixed ones are kept); ``kinematics``:
    kinematic parameters as a function of l_cr (None: a, b, v, w of ``start`` are kept);
    ``h`` [s]: simulation step.
    """

    def __init__(self, t_u: np.ndarray, u: np.ndarray, t_camera: np.ndarray, q_camera: np.ndarray,
                 start: PlatformParams, kinematics: KinematicsOfLcr | None,
                 parameters: tuple[DynamicParameter, ...] | None = None, *,
                 h: float = 1e-3) -> None:
        keep = np.all(np.isfinite(q_camera), axis=1)
        t_camera, q_camera = np.asarray(t_camera)[keep], np.asarray(q_camera)[keep]
        t_start = max(float(t_u[0]), float(t_camera[0]))
        t_end = min(float(t_u[-1]), float(t_camera[-1]))
        self.grid, self.U = input_grid(t_u, u, t_start, t_end, h)
        self.h = h
        inside = (t_camera >= self.grid[0]) & (t_camera <= self.grid[-1])
        self.t_camera = t_camera[inside]
        self.q_camera = q_camera[inside]
        self.sampler = Sampler(self.grid, self.t_camera)
        self.start = start
        self.p_start = start.to_array()
        self.kinematics = kinematics
        self.parameters = parameters if parameters is not None else default_parameters(start)
        self.names = tuple(par.name for par in self.parameters)
        self.theta_start = np.array([self.p_start[P_INDEX[n]] for n in self.names])
        self._q = np.empty((self.grid.size, 3))
        self._norm = 1.0 / math.sqrt(self.q_camera.shape[0])
        self.evaluations = 0
        self.seconds = 0.0

    # -- parameter maps ----------------------------------------------------------------
    @property
    def z_bounds(self) -> tuple[np.ndarray, np.ndarray]:
        b = [par.z_bounds(s) for par, s in zip(self.parameters, self.theta_start)]
        return np.array([x[0] for x in b]), np.array([x[1] for x in b])

    def theta_of_z(self, z: np.ndarray) -> np.ndarray:
        return np.array([par.from_z(float(zi), s)
                         for par, zi, s in zip(self.parameters, z, self.theta_start)])

    def p_of_theta(self, theta: np.ndarray) -> np.ndarray:
        """The full p-vector: start values, the unknowns, kinematics following l_cr/b_top."""
        p = self.p_start.copy()
        for name, value in zip(self.names, theta):
            p[P_INDEX[name]] = value
        if self.kinematics is not None:
            kin = self.kinematics.theta((p[P_INDEX['l_cr_1']], p[P_INDEX['l_cr_2']]),
                                        p[P_INDEX['b_top']])
            for k, key in enumerate(_KIN_KEYS):
                p[P_INDEX[f'{key}_1']] = kin[0, k]
                p[P_INDEX[f'{key}_2']] = kin[1, k]
        return p

    # -- simulation --------------------------------------------------------------------
    def simulate_p(self, p: np.ndarray) -> tuple[np.ndarray, int]:
        """q at the camera frames (F, 3) for p-vector p, and the grid points simulated."""
        t0 = time.perf_counter()
        self.evaluations += 1
        try:
            q0 = minimum_from(self.q_camera[0], self.U[0], p)
        except (RuntimeError, ValueError, ZeroDivisionError, FloatingPointError):
            self.seconds += time.perf_counter() - t0
            return np.full((self.t_camera.size, 3), np.nan), 0
        x0 = np.zeros(6)
        x0[:3] = q0
        try:
            reached = simulate_full(x0, self.U, p, self.h, self._q)
        except (ZeroDivisionError, FloatingPointError):
            reached = 0
        q = self.sampler(self._q)
        q[self.sampler.index + 1 >= reached] = np.nan
        self.seconds += time.perf_counter() - t0
        return q, reached

    def residuals_p(self, p: np.ndarray) -> np.ndarray:
        q, _ = self.simulate_p(p)
        r = (q - self.q_camera) * RESIDUAL_SCALE
        r[~np.isfinite(r)] = FAIL_RESIDUAL
        return (r * self._norm).ravel()

    def residuals(self, z: np.ndarray) -> np.ndarray:
        return self.residuals_p(self.p_of_theta(self.theta_of_z(z)))

    def rms_errors(self, p: np.ndarray) -> np.ndarray:
        """RMS error of the simulated q against the camera (mm, mm, deg); a frame the
        simulation did not reach counts as FAIL_RESIDUAL."""
        r = self.residuals_p(p).reshape(-1, 3) / self._norm
        return np.sqrt(np.mean(r * r, axis=0))


@dataclass
class StartResult:
    """One local fit of the multi-start."""

    z0: np.ndarray
    z: np.ndarray
    cost_start: float
    cost: float
    nfev: int
    status: str


@dataclass
class DynamicFit:
    """Result of step 3."""

    params: PlatformParams
    names: tuple[str, ...]
    theta: np.ndarray
    theta_start: np.ndarray
    active: np.ndarray                # bool: optimised (False: insensitive, held at start)
    sensitivity: np.ndarray           # relative Jacobian column norm at the start
    std_error: np.ndarray             # from the Jacobian at the optimum (NaN for held)
    rms_start: np.ndarray             # (3,) mm, mm, deg with the start parameters
    rms: np.ndarray                   # (3,) mm, mm, deg with the fitted parameters
    cost_start: float
    cost: float
    starts: list[StartResult] = field(default_factory=list)
    evaluations: int = 0
    seconds: float = 0.0

    def report(self) -> dict[str, Any]:
        pars = {}
        for k, name in enumerate(self.names):
            pars[name] = {'value': float(self.theta[k]), 'start': float(self.theta_start[k]),
                          'optimised': bool(self.active[k]),
                          'sensitivity': float(self.sensitivity[k]),
                          'std_error': None if not np.isfinite(self.std_error[k])
                          else float(self.std_error[k])}
        return {
            'parameters': pars,
            'kinematics_following_l_cr': {key: [float(x) for x in getattr(self.params, key)]
                                          for key in _KIN_KEYS},
            'rms_error_start': _rms_dict(self.rms_start),
            'rms_error': _rms_dict(self.rms),
            'cost_start': float(self.cost_start), 'cost': float(self.cost),
            'starts': [{'cost_start': float(s.cost_start), 'cost': float(s.cost),
                        'evaluations': int(s.nfev), 'status': s.status} for s in self.starts],
            'simulations': int(self.evaluations), 'seconds': round(float(self.seconds), 1),
        }


def _rms_dict(r: np.ndarray) -> dict[str, float]:
    return {'q_x_mm': float(r[0]), 'q_y_mm': float(r[1]), 'alpha_deg': float(r[2])}


def _fd_jacobian(fun: Callable, z: np.ndarray, f0: np.ndarray, step: float,
                 lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    jac = np.empty((f0.size, z.size))
    for k in range(z.size):
        dz = step if z[k] + step <= hi[k] else -step
        zk = z.copy()
        zk[k] += dz
        jac[:, k] = (fun(zk) - f0) / dz
    return jac


def fit_dynamics(problem: ResponseProblem, *, screen: int = 24, starts: int = 3,
                 max_nfev: int = 25, fd_step: float = 1e-3, min_sensitivity: float = 1e-3,
                 screen_fraction: float = 0.5, seed: int = 0,
                 progress: Callable[[str], None] | None = None) -> DynamicFit:
    """Multi-start bounded least squares of step 3 (see the module docstring).

    ``screen`` quasi-random points in the central ``screen_fraction`` of the z-box are
    evaluated; local fits (``max_nfev`` function evaluations each, forward-difference
    Jacobians) start from the start values and the best ``starts - 1`` screened points.
    """
    t0 = time.perf_counter()
    lo, hi = problem.z_bounds
    n = lo.size
    z_start = np.clip(np.zeros(n), lo, hi)
    f_start = problem.residuals(z_start)
    cost_start = float(f_start @ f_start)
    # sensitivity at the start: which parameters does the camera response see at all?
    jac = _fd_jacobian(problem.residuals, z_start, f_start, fd_step, lo, hi)
    norms = np.linalg.norm(jac, axis=0)
    sensitivity = norms / max(float(norms.max()), 1e-300)
    active = sensitivity >= min_sensitivity
    idx = np.flatnonzero(active)
    if progress:
        progress(f'step 3: start cost {cost_start:.4g}; {idx.size}/{n} parameters sensitive')

    def sub_res(zs: np.ndarray, base: np.ndarray) -> np.ndarray:
        z = base.copy()
        z[idx] = zs
        return problem.residuals(z)

    candidates = [z_start]
    if screen > 0 and starts > 1:
        sampler = qmc.Halton(d=idx.size, scramble=True, seed=seed)
        pts = sampler.random(screen)
        half = 0.5 * (hi[idx] - lo[idx]) * screen_fraction
        scored = []
        for pt in pts:
            z = z_start.copy()
            z[idx] = np.clip(z_start[idx] + (2.0 * pt - 1.0) * half, lo[idx], hi[idx])
            f = problem.residuals(z)
            scored.append((float(f @ f), z))
        scored.sort(key=lambda s: s[0])
        candidates += [z for _, z in scored[: starts - 1]]
        if progress:
            progress(f'step 3: screened {screen} points, best cost {scored[0][0]:.4g}')
    results: list[StartResult] = []
    for c_idx, z0 in enumerate(candidates):
        base = z0.copy()

        def jac_fun(zs, base=base):
            f0 = sub_res(zs, base)
            return _fd_jacobian(lambda s: sub_res(s, base), zs, f0, fd_step, lo[idx], hi[idx])

        f0 = sub_res(z0[idx], base)
        sol = least_squares(lambda s: sub_res(s, base), z0[idx], jac=jac_fun,
                            bounds=(lo[idx], hi[idx]), method='trf', max_nfev=max_nfev,
                            xtol=1e-6, ftol=1e-8, gtol=1e-8, x_scale=1.0)
        z = base.copy()
        z[idx] = sol.x
        results.append(StartResult(z0, z, float(f0 @ f0), float(2.0 * sol.cost), int(sol.nfev),
                                   sol.message))
        if progress:
            progress(f'step 3: start {c_idx + 1}/{len(candidates)}: cost {f0 @ f0:.4g} -> '
                     f'{2.0 * sol.cost:.4g} ({sol.nfev} evaluations)')
    best = min(results, key=lambda r: r.cost)
    theta = problem.theta_of_z(best.z)
    # standard errors from the Jacobian at the optimum (theta units, via dtheta/dz)
    f_best = problem.residuals(best.z)
    jb = _fd_jacobian(problem.residuals, best.z, f_best, fd_step, lo, hi)[:, idx]
    se = np.full(n, np.nan)
    dof = max(1, f_best.size - idx.size)
    try:
        cov = np.linalg.pinv(jb.T @ jb) * float(f_best @ f_best) / dof
        dtheta = np.array([theta[k] if problem.parameters[k].log else problem.parameters[k].scale
                           for k in idx])
        se[idx] = np.sqrt(np.maximum(np.diag(cov), 0.0)) * np.abs(dtheta)
    except np.linalg.LinAlgError:
        pass
    p_best = problem.p_of_theta(theta)
    params = PlatformParams.from_array(p_best)
    return DynamicFit(params=params, names=problem.names, theta=theta,
                      theta_start=problem.theta_start.copy(), active=active,
                      sensitivity=sensitivity, std_error=se,
                      rms_start=problem.rms_errors(problem.p_of_theta(problem.theta_start)),
                      rms=problem.rms_errors(p_best), cost_start=cost_start, cost=best.cost,
                      starts=results, evaluations=problem.evaluations,
                      seconds=time.perf_counter() - t0)
