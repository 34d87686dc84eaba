"""The fits' compiled ROS2 simulation of (12) and (17) against scipy's Radau (exact Jacobian)."""
from __future__ import annotations

import numpy as np
from scipy.integrate import solve_ivp

from tplatform_estimation.calibration.simulate import (Sampler, input_grid, simulate_full,
                                                       simulate_reduced)
from tplatform_core.model import full_A, full_f, q_of_r, reduced_A, reduced_f
from tplatform_core.model.statics import minimum_from


DURATION = 0.4
H = 2e-3


def _u(t):
    """Smooth alternating drive [V^2]: DEA 2 then DEA 1, 1.25 Hz, up to 2.9 kV."""
    s = np.sin(2 * np.pi * 1.25 * np.asarray(t))
    v2 = 120.0 + 2780.0 * np.maximum(s, 0.0) ** 2
    v1 = 120.0 + 2780.0 * np.maximum(-s, 0.0) ** 2
    return np.stack([v1 * v1, v2 * v2], axis=-1)


def _compare(simulate, rhs, jac, x0, to_q, p):
    t_u = np.linspace(0.0, DURATION, 2001)
    grid, U = input_grid(t_u, _u(t_u), 0.0, DURATION, H)
    q = np.empty((grid.size, 3))
    assert simulate(x0, U, p, H, q) == grid.size
    sol = solve_ivp(lambda t, y: rhs(y, _u(t)), (0.0, grid[-1]), x0, method='Radau',
                    jac=lambda t, y: jac(y, _u(t)), t_eval=grid, rtol=1e-9, atol=1e-12)
    assert sol.success
    ref = np.array([to_q(y) for y in sol.y.T])
    return np.abs(q - ref)


def test_full_model_matches_radau(appendix):
    """2 ms steps: q within 2 um and 2e-4 rad of Radau at rtol 1e-9 (order 2 in h)."""
    p = appendix.to_array()
    w = np.zeros(3)
    x0 = np.zeros(6)
    x0[:3] = minimum_from(np.array([0.0, 0.0, 0.5]), _u(0.0), p)

    def rhs(y, uk):
        out = np.empty(6)
        full_f(np.ascontiguousarray(y), uk, w, p, out)
        return out

    def jac(y, uk):
        out = np.empty((6, 6))
        full_A(np.ascontiguousarray(y), uk, w, p, out)
        return out

    err = _compare(simulate_full, rhs, jac, x0, lambda y: y[:3], p)
    assert err[:, :2].max() < 2e-6 and err[:, 2].max() < 2e-4, err.max(axis=0)


def test_reduced_model_matches_radau(appendix):
    p = appendix.to_array()
    q0 = minimum_from(np.array([0.0, 0.0, 0.5]), _u(0.0), p)
    xi0 = np.array([q0[0], q0[2], 0.0, 0.0])

    def rhs(y, uk):
        out = np.empty(4)
        reduced_f(np.ascontiguousarray(y), uk, p, out)
        return out

    def jac(y, uk):
        out = np.empty((4, 4))
        reduced_A(np.ascontiguousarray(y), uk, p, out)
        return out

    def to_q(y):
        buf = np.empty(3)
        q_of_r(np.ascontiguousarray(y[:2]), p, buf)
        return buf

    # starts off the reduced model's rest state (from the full model's): a fast initial
    # transient, hence the looser bound than for the full model
    err = _compare(simulate_reduced, rhs, jac, xi0, to_q, p)
    assert err[:, :2].max() < 1e-5 and err[:, 2].max() < 2e-4, err.max(axis=0)


def test_leaving_the_workspace_stops_the_run(appendix):
    """A state that is not finite, or flung outside the workspace, ends the run: the
    number of grid points reached says so, nothing raises."""
    p = appendix.to_array()
    U = np.full((100, 2), 2900.0 ** 2)
    q = np.zeros((101, 3))
    x0 = np.array([0.0, np.nan, 0.5, 0.0, 0.0, 0.0])
    assert simulate_full(x0, U, p, 1e-3, q) == 1
    x0 = np.array([0.0, 0.0, 0.5, 0.0, 0.0, 1e4])        # 10^4 rad/s: out within a step
    assert simulate_full(x0, U, p, 1e-3, q) < 101
    xi0 = np.array([0.0, np.nan, 0.0, 0.0])
    assert simulate_reduced(xi0, U, p, 1e-3, q) == 1


def test_sampler_interpolates_linearly():
    grid = np.arange(0.0, 1.0001, 0.1)
    values = np.stack([grid, 2 * grid, -grid], axis=1)
    s = Sampler(grid, np.array([0.05, 0.55, 1.0]))
    np.testing.assert_allclose(s(values)[:, 1], [0.1, 1.1, 2.0], atol=1e-12)
