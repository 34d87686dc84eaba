"""The Rosenbrock integrator (ROS2) of the compiled EKF: order, stiff stability, its
covariance, and the platform's stiff full model (12) at one step per millisecond.

Order is checked against the closed-form prediction of the linear stand-in oscillator
(test_kernels.exact_predict), one step against the method written out in numpy, the
covariance against the stationary solution of (21b), the platform model against RK45 at
tight tolerances.
"""
from __future__ import annotations

import math

import numpy as np
import pytest
from numba import njit
from scipy.linalg import solve_continuous_lyapunov

from standin_models import OSC_P, osc_matrices
from test_kernels import SF, W0, exact_predict, start_state
from tplatform_estimation.ekf import kernels as kn
from tplatform_estimation.ekf.constants import ROS2_GAMMA
from tplatform_estimation.ekf.models import build_model

DEG = math.pi / 180.0
#: rate of the stiff stand-in's fast mode [1/s], a hundred times the step's inverse
STIFF_RATE = 1.0e5


@njit(cache=True)
def stiff_f(x, u, w, p, out):
    # a fast mode (rate p[0]) pulling x0 onto x1, and a slow one driven by u[0]
    out[0] = -p[0] * (x[0] - x[1])
    out[1] = -x[1] + u[0]


@njit(cache=True)
def stiff_A(x, u, w, p, out):
    out[0, 0] = -p[0]
    out[0, 1] = p[0]
    out[1, 0] = 0.0
    out[1, 1] = -1.0


@njit(cache=True)
def stiff_h(x, p, out):
    out[0] = x[0]
    out[1] = x[1]


@njit(cache=True)
def stiff_C(x, p, out):
    out[:, :] = 0.0
    out[0, 0] = 1.0
    out[1, 1] = 1.0


@pytest.fixture(scope='module')
def stiff():
    return kn.build_filter_kernels(stiff_f, stiff_A, stiff_h, stiff_C, 2, 2)


def predict(k, x, P, h, u0, u1, sf, p, cfg):
    x, P = x.copy(), P.copy()
    ws = kn.FilterWorkspace.allocate(x.shape[0], 2, 10)
    flags, steps = k.predict(x, P, h, u0, u1, W0, sf, p, cfg, *ws.predict_arrays())
    return x, P, flags, steps


def test_rosenbrock_converges_second_order_in_state_and_covariance(osc):
    x0, P0 = start_state()
    u = np.array([0.3, -0.2])
    xe, Pe = exact_predict(x0, P0, 0.05, u)
    ex, eP = [], []
    for sub in (16, 32, 64):
        x, P, flags, steps = predict(osc, x0, P0, 0.05, u, u, SF, OSC_P,
                                     kn.make_cfg('rosenbrock', substeps=sub))
        assert flags == 0 and steps == sub
        ex.append(np.max(np.abs(x - xe)))
        eP.append(np.max(np.abs(P - Pe)))
        np.testing.assert_array_equal(P, P.T)
    for e in (ex, eP):
        ratios = [e[0] / e[1], e[1] / e[2]]
        assert all(3.6 < r < 4.4 for r in ratios), (e, ratios)


def ros2_linear_step(A, B, x, P, u, sf, h):
    """One ROS2 step of (21a)-(21b) on x' = A x + B u (constant u), in numpy: W = A for x,
    the Lyapunov operator L(K) = A K + K A^T (a Kronecker matrix on vec K) for P."""
    nx = A.shape[0]
    Wi = np.linalg.inv(np.eye(nx) - ROS2_GAMMA * h * A)
    k1 = Wi @ (A @ x + B @ u)
    k2 = Wi @ (A @ (x + h * k1) + B @ u - 2.0 * k1)
    L = np.kron(np.eye(nx), A) + np.kron(A, np.eye(nx))
    WL = np.eye(nx * nx) - ROS2_GAMMA * h * L

    def rhs(K):
        return (A @ K + K @ A.T + np.diag(sf)).reshape(-1)

    K1 = np.linalg.solve(WL, rhs(P))
    K2 = np.linalg.solve(WL, rhs(P + h * K1.reshape(nx, nx)) - 2.0 * K1)
    return x + h * (1.5 * k1 + 0.5 * k2), P + h * (1.5 * K1 + 0.5 * K2).reshape(nx, nx)


def test_rosenbrock_on_a_linear_model_is_the_method_written_out(osc):
    A, B, _ = osc_matrices()
    x0, P0 = start_state()
    u = np.array([0.3, -0.2])
    h = 0.02
    xe, Pe = ros2_linear_step(A, B, x0, P0, u, SF, h)
    x, P, _, _ = predict(osc, x0, P0, h, u, u, SF, OSC_P, kn.make_cfg('rosenbrock'))
    np.testing.assert_allclose(x, xe, rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(P, Pe, rtol=1e-11, atol=1e-15)


@pytest.mark.parametrize('h', [1e-4, 1e-3, 1e-1])
def test_a_stationary_covariance_stays_stationary_at_any_step(stiff, h):
    # P* with A P* + P* A^T + S_f = 0 is a fixed point of (21b); ROS2 keeps it exactly,
    # also where h is a thousand times the fast time constant (forward Euler / RK4 keep it
    # too, but only while stable; the trapezoid noise rule h/2 (Phi S Phi^T + S) would
    # put h/2 S_f into the fast direction instead of S_f / (2 rate))
    p = np.array([STIFF_RATE])
    A = np.zeros((2, 2))
    stiff_A(np.zeros(2), np.zeros(2), W0, p, A)
    sf = np.array([1e-2, 1e-4])
    P_star = solve_continuous_lyapunov(A, -np.diag(sf))
    x0 = np.zeros(2)
    u = np.zeros(2)
    _, P, flags, _ = predict(stiff, x0, P_star, h, u, u, sf, p, kn.make_cfg('rosenbrock'))
    assert flags == 0
    np.testing.assert_allclose(P, P_star, rtol=1e-9)


def test_rosenbrock_takes_a_step_a_hundred_times_the_fast_time_constant(stiff):
    # RK4 at that step diverges; ROS2 is L-stable: the fast mode is damped, the slow one
    # follows x1' = -x1 + u to second order, and the covariance stays positive definite
    p = np.array([STIFF_RATE])
    x0 = np.array([1.0, 0.0])
    P0 = np.diag([1.0, 1e-2])
    sf = np.array([1e-2, 1e-4])
    u = np.array([1.0, 0.0])
    h, steps = 1e-3, 200
    x, P = x0.copy(), P0.copy()
    xr, Pr = x0.copy(), P0.copy()
    ros, rk4 = kn.make_cfg('rosenbrock'), kn.make_cfg('rk4')
    for _ in range(steps):
        x, P, flags, _ = predict(stiff, x, P, h, u, u, sf, p, ros)
        assert flags == 0
        xr, Pr, _, _ = predict(stiff, xr, Pr, h, u, u, sf, p, rk4)
    assert not np.all(np.isfinite(xr)) or np.max(np.abs(xr)) > 1e6
    t = h * steps
    slow = 1.0 - math.exp(-t)
    assert x[1] == pytest.approx(slow, abs=1e-6)
    assert x[0] == pytest.approx(slow, abs=1e-4)
    assert np.all(np.linalg.eigvalsh(P) > 0.0) and np.max(np.abs(P)) < 1.0
    np.testing.assert_array_equal(P, P.T)


@njit(cache=True)
def cubic_f(x, u, w, p, out):
    # x0' = u0 - k x0^3: from rest, a large drive sweeps x0 within one step from where
    # A = 0 to where A = -3 k x0^2 is stiff; x1 a plain decay
    out[0] = u[0] - p[0] * x[0] ** 3
    out[1] = -x[1]


@njit(cache=True)
def cubic_A(x, u, w, p, out):
    out[0, 0] = -3.0 * p[0] * x[0] ** 2
    out[0, 1] = 0.0
    out[1, 0] = 0.0
    out[1, 1] = -1.0


@pytest.fixture(scope='module')
def cubic():
    return kn.build_filter_kernels(cubic_f, cubic_A, stiff_h, stiff_C, 2, 2)


def test_an_interval_whose_covariance_step_leaves_the_cone_is_redone_in_halves(cubic):
    # W = A at the start (here 0) misses the stiffness met within the step: one ROS2 step
    # of P then ends negative (P + h S + h A(x_s) (P + h S), h |A(x_s)| = 3). The interval
    # is redone with twice the steps until P is positive definite.
    p = np.array([1000.0])
    x0 = np.zeros(2)
    P0 = np.diag([1e-4, 1e-4])
    sf = np.array([1e-2, 1e-4])
    u = np.array([1000.0, 0.0])
    h = 1e-3
    A = np.zeros((2, 2))
    cubic_A(x0, u, W0, p, A)
    x_s = x0 + h * np.linalg.solve(np.eye(2) - ROS2_GAMMA * h * A, np.array([u[0], 0.0]))
    A_s = np.zeros((2, 2))
    cubic_A(x_s, u, W0, p, A_s)
    one_step_P00 = P0[0, 0] + h * sf[0] + h * 2.0 * A_s[0, 0] * (P0[0, 0] + h * sf[0]) / 2.0
    assert one_step_P00 < 0.0          # the single step would leave the cone
    x, P, flags, steps = predict(cubic, x0, P0, h, u, u, sf, p, kn.make_cfg('rosenbrock'))
    assert flags == 0 and steps > 1
    assert np.all(np.linalg.eigvalsh(P) > 0.0)
    np.testing.assert_array_equal(P, P.T)
    # and the halved steps follow the adaptive RK45 (the same interval, tight tolerances)
    xr, Pr, rflags, _ = predict(cubic, x0, P0, h, u, u, sf, p,
                                kn.make_cfg('rk45', rtol=1e-10, atol_x=1e-14, atol_P=1e-16,
                                            max_substeps=100000))
    assert rflags == 0
    assert x[0] == pytest.approx(xr[0], rel=0.05)
    assert P[0, 0] == pytest.approx(Pr[0, 0], rel=0.5)


def test_an_interval_that_stays_in_the_cone_is_one_step(stiff):
    p = np.array([STIFF_RATE])
    _, _, flags, steps = predict(stiff, np.array([1.0, 0.0]), np.diag([1.0, 1e-2]), 1e-3,
                                 np.array([1.0, 0.0]), np.array([1.0, 0.0]),
                                 np.array([1e-2, 1e-4]), p, kn.make_cfg('rosenbrock'))
    assert flags == 0 and steps == 1


def test_ekf3_at_one_step_per_millisecond_follows_rk45():
    # the full model (12) near the vertical configuration: a fast beam-compression mode
    # (Section III-C) that bounds the explicit step; open loop for 0.3 s after a step of
    # both voltages, one ROS2 step per 1 ms against RK45 at tight tolerances
    model = build_model('EKF3', 'plant_default.yaml')
    kern = model.kernels
    x0 = np.array([-0.012, -0.003, 0.52, 0.0, 0.0, 0.0])
    P0 = np.diag([1e-6, 1e-8, 1e-3, 1e-4, 1e-6, 1e-1])
    sf = np.array([1e-10, 1e-10, 1e-8, 1e-3, 1e-3, 1.0])
    u = np.array([2500.0 ** 2, 1500.0 ** 2])
    w = np.zeros(8)
    A = np.zeros((6, 6))
    model.functions.A(x0, u, w, model.p, A)
    fastest = np.min(np.linalg.eigvals(A).real)
    h = 1e-3
    assert fastest * h < -5.0, fastest           # beyond the explicit schemes' stability (~3)
    ros = kn.make_cfg('rosenbrock')
    ref = kn.make_cfg('rk45', rtol=1e-10, atol_x=1e-13, atol_P=1e-18, max_substeps=100000)
    wsr = kn.FilterWorkspace.allocate(6, 2, 10)
    wsq = kn.FilterWorkspace.allocate(6, 2, 10)
    x, P, xr, Pr = x0.copy(), P0.copy(), x0.copy(), P0.copy()
    worst = np.zeros(3)
    for _ in range(300):
        flags, _ = kern.predict(x, P, h, u, u, w, sf, model.p, ros, *wsq.predict_arrays())
        assert flags == 0
        kern.predict(xr, Pr, h, u, u, w, sf, model.p, ref, *wsr.predict_arrays())
        worst = np.maximum(worst, np.abs(x[:3] - xr[:3]))
    assert worst[0] < 2e-5 and worst[1] < 1e-5 and worst[2] < 0.2 * DEG, worst
    assert abs(x[2] - x0[2]) > 2.0 * DEG          # the step moved the platform
    assert np.all(np.linalg.eigvalsh(P) > 0.0)
    # the covariance as RK45's, entry by entry relative to the standard deviations
    d = np.sqrt(np.diag(Pr))
    assert np.max(np.abs(P - Pr) / np.outer(d, d)) < 0.02
