"""Synthetic runs with known truth for testing and tuning the estimators (no rclpy).

The truth is the full model (12) integrated by scipy's implicit Radau method
with the exact Jacobian ``full_A`` (the model is stiff near the upright
configuration, Section III-C); the measurements are l_DE (3) of the true q
plus white noise, sampled at the actuator-estimate rate.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import numpy as np
from scipy.optimize import minimize
from scipy.integrate import solve_ivp
from tplatform_core import model as pm


@dataclass
class SyntheticRun:
    """Truth and measurements of one simulated experiment (SI units)."""

    t: np.ndarray        # sample times [s] (N,)
    u: np.ndarray        # [v_DE1^2, v_DE2^2] at t [V^2] (N, 2)
    x: np.ndarray        # true [q; q_dot] (N, 6)
    l_DE: np.ndarray     # true actuator lengths [m] (N, 2)
    z: np.ndarray        # measured actuator lengths [m] (N, 2)


def equilibrium(p: np.ndarray, u, q_guess) -> np.ndarray:
    """Stable equilibrium q [m, m, rad] at constant u [V^2] near q_guess (Newton on the
    static potential V(q) - sum_j gamma_j u_j l_DEj(q), exact gradient and Hessian)."""
    u = np.asarray(u, dtype=np.float64)
    grad = np.empty(3)
    hess = np.empty((3, 3))

    def fun(q):
        return pm.static_potential(np.ascontiguousarray(q), u, p)

    def jac(q):
        pm.static_grad(np.ascontiguousarray(q), u, p, grad)
        return grad.copy()

    def hes(q):
        pm.static_hess(np.ascontiguousarray(q), u, p, hess)
        return hess.copy()

    sol = minimize(fun, np.asarray(q_guess, dtype=np.float64), jac=jac, hess=hes,
                   method='trust-exact', options={'gtol': 1e-12, 'maxiter': 500})
    return np.asarray(sol.x)


def alternating_sine(amplitude: float, frequency: float) -> Callable[[float], np.ndarray]:
    """u(t) [V^2] of the calibration experiment's shape (Section V-B): the two DEAs driven
    alternately by unipolar half-sines of ``amplitude`` [V] at ``frequency`` [Hz]."""
    def u_of_t(t: float) -> np.ndarray:
        s = np.sin(2.0 * np.pi * frequency * t)
        v = amplitude * np.array([max(s, 0.0), max(-s, 0.0)])
        return v * v
    return u_of_t


def integrate_full_radau(p: np.ndarray, t: np.ndarray, u_of_t: Callable[[float], np.ndarray],
                  x0: np.ndarray, *, rtol: float = 1e-9, atol: float = 1e-12) -> np.ndarray:
    """True state [q; q_dot] at times t [s] of the full model (12) from x0 (Radau)."""
    w = np.zeros(3)

    def rhs(tt, x):
        out = np.empty(6)
        pm.full_f(np.ascontiguousarray(x), u_of_t(tt), w, p, out)
        return out

    def jac(tt, x):
        out = np.zeros((6, 6))
        pm.full_A(np.ascontiguousarray(x), u_of_t(tt), w, p, out)
        return out

    sol = solve_ivp(rhs, (float(t[0]), float(t[-1])), np.asarray(x0, dtype=np.float64),
                    method='Radau', t_eval=t, jac=jac, rtol=rtol, atol=atol)
    if not sol.success:
        raise RuntimeError(f'truth simulation failed: {sol.message}')
    return sol.y.T.copy()


def synthetic_run(p: np.ndarray, *, duration: float = 2.0, rate: float = 1000.0,
                  amplitude: float = 2900.0, frequency: float = 0.5,
                  noise_std: float = 1e-5, seed: int = 0,
                  q_start=(-0.012, -0.003, 0.52)) -> SyntheticRun:
    """A run of the full model from the zero-voltage equilibrium near q_start, driven by
    :func:`alternating_sine`, measured at ``rate`` [Hz] with l_DE noise ``noise_std`` [m]."""
    t = np.arange(int(round(duration * rate)) + 1) / rate
    u_of_t = alternating_sine(amplitude, frequency)
    q0 = equilibrium(p, u_of_t(0.0), q_start)
    x = integrate_full_radau(p, t, u_of_t, np.concatenate([q0, np.zeros(3)]))
    l_true = np.empty((t.shape[0], 2))
    for k in range(t.shape[0]):
        pm.full_h(np.ascontiguousarray(x[k]), p, l_true[k])
    rng = np.random.default_rng(seed)
    z = l_true + rng.normal(0.0, noise_std, l_true.shape)
    u = np.array([u_of_t(tt) for tt in t])
    return SyntheticRun(t=t, u=u, x=x, l_DE=l_true, z=z)
