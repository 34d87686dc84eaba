"""Compiled open-loop simulation of the full model (12) and the reduced model (17) for the fits.

The full model is stiff (axial beam mode, eigenvalues about -4e3 +- 2.5e4 i s^-1 with the
appendix values), so it is integrated with the two-stage L-stable Rosenbrock method ROS2
(Verwer, Spee, Blom, Hundsdorfer 1999; order 2, gamma = 1 + 1/sqrt(2)) using the exact
Jacobian ``full_A``::

    W = I - gamma h A(x),   W k1 = f(x),   W k2 = f(x + h k1) - 2 k1,
    x+ = x + h (3/2 k1 + 1/2 k2)

L-stability damps the (unobserved, kHz) axial mode at any step, so the step is chosen for
the slow motion only (default 1 ms, checked against scipy's Radau in the tests). The
reduced model (17) is not stiff and uses the same scheme (one code path, same accuracy
order). The input u [V^2] is held over each step at its value at the step's midpoint
(precomputed on the grid by :func:`input_grid`).

Each simulation is ONE compiled call over the whole grid; nothing is allocated per step.
A non-finite state, or one that leaves the workspace (|q_x|, |q_y| > l_b, |alpha| > 85 deg),
stops the run and returns the index reached (the fits treat the rest as a penalty).

No rclpy.
"""
from __future__ import annotations

import math

import numpy as np
from numba import njit

from tplatform_core.model import (full_A, full_f, q_of_r, reduced_A, reduced_f)
from tplatform_core.model.platform_params import P_INDEX

GAMMA = 1.0 + 1.0 / math.sqrt(2.0)
_ALPHA_LIMIT = math.radians(85.0)
_P_L_B = P_INDEX['l_b']


@njit(cache=True)
def _lu_factor(a, piv, n):
    """In-place LU with partial pivoting (row swaps recorded in piv); False if singular."""
    for k in range(n):
        p = k
        big = abs(a[k, k])
        for i in range(k + 1, n):
            if abs(a[i, k]) > big:
                big = abs(a[i, k])
                p = i
        if big == 0.0 or not math.isfinite(big):
            return False
        piv[k] = p
        if p != k:
            for j in range(n):
                a[k, j], a[p, j] = a[p, j], a[k, j]
        for i in range(k + 1, n):
            a[i, k] /= a[k, k]
            f = a[i, k]
            if f != 0.0:
                for j in range(k + 1, n):
                    a[i, j] -= f * a[k, j]
    return True


@njit(cache=True)
def _lu_apply(a, piv, b, n):
    """Solve with the factors of :func:`_lu_factor`, b overwritten."""
    for k in range(n):
        p = piv[k]
        if p != k:
            b[k], b[p] = b[p], b[k]
    for i in range(n):
        acc = b[i]
        for j in range(i):
            acc -= a[i, j] * b[j]
        b[i] = acc
    for i in range(n - 1, -1, -1):
        acc = b[i]
        for j in range(i + 1, n):
            acc -= a[i, j] * b[j]
        b[i] = acc / a[i, i]


@njit(cache=True)
def _in_workspace(q0, q1, alpha, p):
    reach = p[_P_L_B]
    return (math.isfinite(q0) and math.isfinite(q1) and math.isfinite(alpha)
            and abs(q0) < reach and abs(q1) < reach and abs(alpha) < _ALPHA_LIMIT)


@njit(cache=True, inline='always')
def _ros2_first_stage(x, f1, A, W, piv, k1, xs, h, gh, n):
    """First stage of the ROS2 step shared by both models: W = I - gamma h A, k1 = W^-1 f(x),
    xs = x + h k1 (where the caller evaluates f again). False when W is singular."""
    for i in range(n):
        for j in range(n):
            W[i, j] = -gh * A[i, j]
        W[i, i] += 1.0
    if not _lu_factor(W, piv, n):
        return False
    for i in range(n):
        k1[i] = f1[i]
    _lu_apply(W, piv, k1, n)
    for i in range(n):
        xs[i] = x[i] + h * k1[i]
    return True


@njit(cache=True, inline='always')
def _ros2_second_stage(x, f2, W, piv, k1, k2, h, n):
    """Second stage and update: k2 = W^-1 (f(xs) - 2 k1), x += h (3/2 k1 + 1/2 k2)."""
    for i in range(n):
        k2[i] = f2[i] - 2.0 * k1[i]
    _lu_apply(W, piv, k2, n)
    for i in range(n):
        x[i] += h * (1.5 * k1[i] + 0.5 * k2[i])


@njit(cache=True)
def simulate_full(x0, U, p, h, q_out):
    """Full model (12) from state ``x0`` (6,) over the grid: ``U`` (K, 2) [V^2] is the input
    held over step k (from grid point k to k+1), ``h`` the step [s]. Writes q at the K + 1
    grid points to ``q_out`` (K + 1, 3) [m, m, rad]; returns the number of grid points
    written (K + 1 when the run completed)."""
    n = 6
    x = x0.copy()
    f1 = np.empty(n)
    f2 = np.empty(n)
    k1 = np.empty(n)
    k2 = np.empty(n)
    xs = np.empty(n)
    A = np.empty((n, n))
    W = np.empty((n, n))
    piv = np.zeros(n, dtype=np.int64)
    w = np.zeros(3)
    u = np.empty(2)
    K = U.shape[0]
    gh = GAMMA * h
    for i in range(3):
        q_out[0, i] = x[i]
    for k in range(K):
        u[0] = U[k, 0]
        u[1] = U[k, 1]
        full_f(x, u, w, p, f1)
        full_A(x, u, w, p, A)
        if not _ros2_first_stage(x, f1, A, W, piv, k1, xs, h, gh, n):
            return k + 1
        full_f(xs, u, w, p, f2)
        _ros2_second_stage(x, f2, W, piv, k1, k2, h, n)
        if not _in_workspace(x[0], x[1], x[2], p):
            return k + 1
        for i in range(3):
            q_out[k + 1, i] = x[i]
    return K + 1


@njit(cache=True)
def simulate_reduced(xi0, U, p, h, q_out):
    """Reduced model (17) from ``xi0`` = [q_x, alpha, q_x_dot, alpha_dot]; same grid and
    return convention as :func:`simulate_full`; q (with q_y from (14)) to ``q_out``."""
    n = 4
    x = xi0.copy()
    f1 = np.empty(n)
    f2 = np.empty(n)
    k1 = np.empty(n)
    k2 = np.empty(n)
    xs = np.empty(n)
    A = np.empty((n, n))
    W = np.empty((n, n))
    piv = np.zeros(n, dtype=np.int64)
    u = np.empty(2)
    r = np.empty(2)
    q = np.empty(3)
    K = U.shape[0]
    gh = GAMMA * h
    r[0] = x[0]
    r[1] = x[1]
    q_of_r(r, p, q)
    for i in range(3):
        q_out[0, i] = q[i]
    for k in range(K):
        u[0] = U[k, 0]
        u[1] = U[k, 1]
        reduced_f(x, u, p, f1)
        reduced_A(x, u, p, A)
        if not _ros2_first_stage(x, f1, A, W, piv, k1, xs, h, gh, n):
            return k + 1
        reduced_f(xs, u, p, f2)
        _ros2_second_stage(x, f2, W, piv, k1, k2, h, n)
        r[0] = x[0]
        r[1] = x[1]
        q_of_r(r, p, q)
        if not _in_workspace(q[0], q[1], q[2], p):
            return k + 1
        for i in range(3):
            q_out[k + 1, i] = q[i]
    return K + 1


def input_grid(t_u: np.ndarray, u: np.ndarray, t_start: float, t_end: float,
               h: float) -> tuple[np.ndarray, np.ndarray]:
    """(grid times (K + 1,) [s], inputs (K, 2) [V^2]): u [V^2] given at times t_u [s]
    (n, 2), linearly interpolated to the midpoints of the K steps of ``h`` [s] from
    ``t_start`` up to at most ``t_end``."""
    K = int(math.floor((t_end - t_start) / h + 1e-9))
    if K < 1:
        raise ValueError(f'simulation span {t_end - t_start:g} s is shorter than one step {h:g} s')
    grid = t_start + h * np.arange(K + 1)
    mid = grid[:-1] + 0.5 * h
    U = np.stack([np.interp(mid, t_u, u[:, j]) for j in range(2)], axis=1)
    return grid, np.ascontiguousarray(U)


class Sampler:
    """Linear interpolation from a fixed grid to fixed times, precomputed once (indices and
    weights), so that a fit evaluates the simulated q at the camera's frames with no search."""

    def __init__(self, grid: np.ndarray, t: np.ndarray) -> None:
        h = grid[1] - grid[0]
        pos = (np.asarray(t, float) - grid[0]) / h
        self.inside = (pos >= 0.0) & (pos <= grid.size - 1)
        pos = np.clip(pos, 0.0, grid.size - 1 - 1e-9)
        self.index = np.floor(pos).astype(np.int64)
        self.frac = (pos - self.index)[:, None]

    def __call__(self, values: np.ndarray) -> np.ndarray:
        a = values[self.index]
        b = values[np.minimum(self.index + 1, values.shape[0] - 1)]
        return (1.0 - self.frac) * a + self.frac * b
