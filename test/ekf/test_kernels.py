"""Compiled EKF kernels against the exactly known continuous-discrete Kalman filter.

The stand-in oscillator is linear, so prediction (21) has a closed form
(matrix exponential, Van Loan's method for the integrated process noise) and
the update (23) is a plain linear Kalman update.
"""
from __future__ import annotations

import numpy as np
import pytest
from scipy.linalg import expm

from standin_models import OSC_P, PEND_P, osc_A, osc_C, osc_f, osc_h, osc_matrices
from tplatform_estimation.ekf import kernels as kn

SF = np.array([1e-4, 1e-4, 1e-2, 2e-2])
SH = np.array([1e-4, 2e-4])
W0 = np.zeros(3)


@pytest.fixture(scope='module')
def osc2():
    # the same model declared second order: (21b) uses the [0 I] upper half of A
    return kn.build_filter_kernels(osc_f, osc_A, osc_h, osc_C, 4, 2, second_order=True)


def exact_predict(x, P, h, u):
    """Closed-form (21a)-(21b) for the linear oscillator with constant u."""
    A, B, _ = osc_matrices()
    aug = np.zeros((6, 6))
    aug[:4, :4] = A
    aug[:4, 4:] = B
    E = expm(aug * h)
    xm = E[:4, :4] @ x + E[:4, 4:] @ u
    vl = np.zeros((8, 8))
    vl[:4, :4] = -A
    vl[:4, 4:] = np.diag(SF)
    vl[4:, 4:] = A.T
    G = expm(vl * h)
    Phi = G[4:, 4:].T
    Qd = Phi @ G[:4, 4:]
    return xm, Phi @ P @ Phi.T + Qd


def exact_update(x, P, z, rows=(0, 1)):
    _, _, Cm = osc_matrices()
    Cm = Cm[list(rows)]
    R = np.diag(SH[list(rows)])
    S = Cm @ P @ Cm.T + R
    K = np.linalg.solve(S, Cm @ P).T
    nu = z[list(rows)] - Cm @ x
    IKC = np.eye(4) - K @ Cm
    return x + K @ nu, IKC @ P @ IKC.T + K @ R @ K.T, float(nu @ np.linalg.solve(S, nu))


def start_state():
    return np.array([0.1, -0.05, 0.0, 0.2]), np.diag([1e-2, 1e-2, 1e-1, 1e-1])


def call_step(k, x, P, h, u0, u1, z, mask, cfg, ws, sf=SF, sh=SH, p=OSC_P):
    return k.step(x, P, h, u0, u1, W0, z, mask, sf, sh, p, cfg, *ws.arrays())


@pytest.mark.parametrize('method, options, tol', [
    ('rk45', dict(rtol=1e-12, atol_x=1e-14, atol_P=1e-16, max_substeps=2000), 1e-12),
    ('rk4', dict(substeps=50), 1e-11),
])
@pytest.mark.parametrize('second_order', [False, True])
def test_step_matches_exact_linear_kalman_filter(osc, osc2, method, options, tol,
                                                 second_order):
    osc = osc2 if second_order else osc
    x, P = start_state()
    xe, Pe = x.copy(), P.copy()
    ws = kn.FilterWorkspace.allocate(4, 2, 10)
    cfg = kn.make_cfg(method, **options)
    rng = np.random.default_rng(1)
    u = np.array([0.3, -0.2])
    for _ in range(20):
        z = rng.normal(0.0, 0.05, 2)
        flags = call_step(osc, x, P, 0.01, u, u, z, np.ones(2), cfg, ws)
        assert flags == 0
        xe, Pe = exact_predict(xe, Pe, 0.01, u)
        xe, Pe, nis = exact_update(xe, Pe, z)
        assert ws.info[kn.INFO_NIS] == pytest.approx(nis, rel=1e-9)
    assert np.max(np.abs(x - xe)) < tol
    assert np.max(np.abs(P - Pe)) / np.max(np.abs(Pe)) < tol
    np.testing.assert_array_equal(P, P.T)


def test_forward_euler_converges_first_order(osc):
    x0, P0 = start_state()
    u = np.array([0.3, -0.2])
    xe, Pe = exact_predict(x0, P0, 0.01, u)
    errors = []
    for sub in (20, 40, 80):
        x, P = x0.copy(), P0.copy()
        ws = kn.FilterWorkspace.allocate(4, 2, 10)
        osc.predict(x, P, 0.01, u, u, W0, SF, OSC_P, kn.make_cfg('fwe', substeps=sub),
                    *ws.predict_arrays())
        errors.append(np.max(np.abs(x - xe)))
    ratios = [errors[0] / errors[1], errors[1] / errors[2]]
    assert all(1.8 < r < 2.2 for r in ratios), ratios


def test_rk4_converges_fourth_order(osc):
    x0, P0 = start_state()
    u = np.array([0.3, -0.2])
    xe, _ = exact_predict(x0, P0, 0.05, u)
    errors = []
    for sub in (2, 4):
        x, P = x0.copy(), P0.copy()
        ws = kn.FilterWorkspace.allocate(4, 2, 10)
        osc.predict(x, P, 0.05, u, u, W0, SF, OSC_P, kn.make_cfg('rk4', substeps=sub),
                    *ws.predict_arrays())
        errors.append(np.max(np.abs(x - xe)))
    assert 12.0 < errors[0] / errors[1] < 20.0


def test_linear_input_interpolation_within_the_step(osc):
    """u ramps from u0 to u1 over the interval: compare with fine RK4 on the ramp."""
    x, P = start_state()
    xr, Pr = x.copy(), P.copy()
    u0, u1 = np.array([0.0, 0.0]), np.array([1.0, -2.0])
    ws = kn.FilterWorkspace.allocate(4, 2, 10)
    osc.predict(x, P, 0.02, u0, u1, W0, SF, OSC_P,
                kn.make_cfg('rk45', rtol=1e-12, atol_x=1e-14, atol_P=1e-16, max_substeps=5000),
                *ws.predict_arrays())
    for k in range(400):  # 400 small steps of the same ramp, each with its own u segment
        a, b = u0 + (u1 - u0) * k / 400, u0 + (u1 - u0) * (k + 1) / 400
        osc.predict(xr, Pr, 0.02 / 400, a, b, W0, SF, OSC_P, kn.make_cfg('rk4'),
                    *ws.predict_arrays())
    assert np.max(np.abs(x - xr)) < 1e-12
    # and it differs from holding u0: the ramp matters
    xh, Ph = start_state()
    osc.predict(xh, Ph, 0.02, u0, u0, W0, SF, OSC_P, kn.make_cfg('rk4', substeps=50),
                *ws.predict_arrays())
    assert np.max(np.abs(xh - x)) > 1e-6


def test_masked_row_update_uses_only_the_valid_output(osc):
    x, P = start_state()
    ws = kn.FilterWorkspace.allocate(4, 2, 10)
    z = np.array([0.07, np.nan])
    u = np.zeros(2)
    cfg = kn.make_cfg('rk45', rtol=1e-12, atol_x=1e-14, atol_P=1e-16, max_substeps=2000)
    flags = call_step(osc, x, P, 0.01, u, u, z, np.array([1.0, 1.0]), cfg, ws)
    assert flags == kn.FLAG_PARTIAL_MEASUREMENT  # NaN row dropped even though marked valid
    xe, Pe = exact_predict(*start_state(), 0.01, u)
    xe, Pe, nis = exact_update(xe, Pe, z, rows=(0,))
    assert np.max(np.abs(x - xe)) < 1e-12
    assert ws.info[kn.INFO_ROWS] == 1
    assert ws.info[kn.INFO_NIS] == pytest.approx(nis, rel=1e-9)
    assert np.isnan(ws.innov[1])


def test_no_valid_row_is_prediction_only(osc):
    x, P = start_state()
    ws = kn.FilterWorkspace.allocate(4, 2, 10)
    u = np.array([0.3, 0.1])
    cfg = kn.make_cfg('rk45', rtol=1e-12, atol_x=1e-14, atol_P=1e-16, max_substeps=2000)
    flags = call_step(osc, x, P, 0.01, u, u, np.array([0.1, 0.2]), np.zeros(2), cfg, ws)
    assert flags == kn.FLAG_NO_MEASUREMENT
    xe, Pe = exact_predict(*start_state(), 0.01, u)
    assert np.max(np.abs(x - xe)) < 1e-12
    assert np.max(np.abs(P - Pe)) < 1e-12


def test_innovation_covariance_not_pd_skips_the_update(osc):
    x, P = start_state()
    ws = kn.FilterWorkspace.allocate(4, 2, 10)
    u = np.zeros(2)
    cfg = kn.make_cfg('rk4', substeps=10)
    flags = call_step(osc, x, P, 0.01, u, u, np.array([0.1, 0.2]), np.ones(2), cfg, ws,
                      sh=np.array([-1.0, -1.0]))
    assert flags & kn.FLAG_S_NOT_PD
    xp, Pp = start_state()
    osc.predict(xp, Pp, 0.01, u, u, W0, SF, OSC_P, cfg, *ws.predict_arrays())
    np.testing.assert_allclose(x, xp, rtol=0, atol=1e-15)


def test_rk45_substep_bound_is_flagged_and_the_interval_completed(osc):
    x, P = start_state()
    ws = kn.FilterWorkspace.allocate(4, 2, 10)
    u = np.zeros(2)
    cfg = kn.make_cfg('rk45', rtol=1e-14, atol_x=1e-18, atol_P=1e-20, max_substeps=3)
    osc.predict(x, P, 0.5, u, u, W0, SF, OSC_P, cfg, *ws.predict_arrays())
    flags, attempts = osc.predict(*start_state(), 0.5, u, u, W0, SF, OSC_P, cfg,
                                  *ws.predict_arrays())
    assert flags == kn.FLAG_RK45_LIMIT
    assert attempts == 3
    assert np.all(np.isfinite(x))
    # a generous bound is not hit and reproduces the exact solution
    x2, P2 = start_state()
    ws.aux[kn.AUX_H45] = 0.0
    cfg2 = kn.make_cfg('rk45', rtol=1e-10, atol_x=1e-13, atol_P=1e-15, max_substeps=10000)
    flags2, attempts2 = osc.predict(x2, P2, 0.5, u, u, W0, SF, OSC_P, cfg2,
                                    *ws.predict_arrays())
    assert flags2 == 0 and attempts2 > 3
    xe, _ = exact_predict(*start_state(), 0.5, u)
    assert np.max(np.abs(x2 - xe)) < 1e-9


def simulate_linear(rng, steps, h):
    """Exact discrete simulation of the oscillator with process and measurement noise."""
    A, B, Cm = osc_matrices()
    vl = np.zeros((8, 8))
    vl[:4, :4] = -A
    vl[:4, 4:] = np.diag(SF)
    vl[4:, 4:] = A.T
    G = expm(vl * h)
    Phi = G[4:, 4:].T
    Qd = Phi @ G[:4, 4:]
    Lq = np.linalg.cholesky(0.5 * (Qd + Qd.T))
    x = np.array([0.05, 0.0, 0.0, 0.0])
    Z = np.empty((steps, 2))
    X = np.empty((steps, 4))
    for k in range(steps):
        if k:
            x = Phi @ x + Lq @ rng.standard_normal(4)
        X[k] = x
        Z[k] = Cm @ x + np.sqrt(SH) * rng.standard_normal(2)
    return X, Z


def test_run_loop_nis_is_chi_square_consistent(osc):
    """A correctly tuned filter on its own model: the mean NIS/dof is in its chi-square band."""
    from scipy.stats import chi2
    rng = np.random.default_rng(7)
    steps, h = 4000, 0.01
    Xtrue, Z = simulate_linear(rng, steps, h)
    x = np.zeros(4)
    P = np.diag([1e-2, 1e-2, 1e-1, 1e-1])
    ws = kn.FilterWorkspace.allocate(4, 2, 500)
    U = np.zeros((steps, 2))
    M = np.ones((steps, 2))
    X_out = np.zeros((steps, 4))
    info = np.zeros((steps, kn.INFO_SIZE))
    innov = np.zeros((steps, 2))
    k_end = osc.run(x, P, h, U, Z, M, W0, SF, SH, OSC_P, kn.make_cfg('rk4', substeps=4), 1, 0,
                    *ws.arrays(), X_out, np.zeros((0, 4, 4)), info, innov)
    assert k_end == steps
    nis = info[500:, kn.INFO_NIS]
    k = 2 * nis.shape[0]
    lo, hi = chi2.ppf(0.001, k) / k, chi2.ppf(0.999, k) / k
    assert lo < nis.mean() / 2 < hi
    err = X_out[500:] - Xtrue[500:]
    # errors consistent with the covariance: normalised estimation error of q_1 ~ 1
    assert 0.5 < np.std(err[:, 0]) / np.sqrt(P[0, 0]) < 2.0


def test_nis_alarm_after_sustained_inconsistency_and_stop(osc):
    rng = np.random.default_rng(3)
    steps, h = 600, 0.01
    _, Z = simulate_linear(rng, steps, h)
    Z[300:] += 0.5  # a sensor fault: 0.5 m bias, thousands of sigma
    x = np.zeros(4)
    P = np.diag([1e-2, 1e-2, 1e-1, 1e-1])
    ws = kn.FilterWorkspace.allocate(4, 2, 20)
    out = (np.zeros((steps, 4)), np.zeros((0, 4, 4)), np.zeros((steps, kn.INFO_SIZE)),
           np.zeros((steps, 2)))
    cfg = kn.make_cfg('rk4', nis_level=50.0, nis_steps=10)
    k_stop = osc.run(x, P, h, np.zeros((steps, 2)), Z, np.ones((steps, 2)), W0, SF, SH, OSC_P,
                     cfg, 1, kn.FLAGS_FATAL, *ws.arrays(), *out)
    assert 300 < k_stop < 340
    assert int(out[2][k_stop, kn.INFO_FLAGS]) & kn.FLAG_NIS_ALARM
    assert not np.any(out[2][1:300, kn.INFO_FLAGS].astype(int) & kn.FLAG_NIS_ALARM)


def test_nonfinite_state_is_flagged(pend):
    x = np.array([np.nan, 0.0])
    P = np.eye(2) * 1e-2
    ws = kn.FilterWorkspace.allocate(2, 2, 5)
    flags = pend.step(x, P, 0.001, np.zeros(2), np.zeros(2), W0, np.array([0.1, -0.4]),
                      np.ones(2), np.ones(2) * 1e-4, np.ones(2) * 1e-4, PEND_P, kn.make_cfg('rk4'),
                      *ws.arrays())
    assert flags & kn.FLAG_NONFINITE


def test_covariance_symmetric_positive_definite_over_a_long_run(pend):
    rng = np.random.default_rng(11)
    steps, h = 20000, 1e-3
    t = np.arange(steps) * h
    theta = 0.8 * np.sin(2 * np.pi * 0.7 * t)
    Z = np.stack([PEND_P[3] * np.sin(theta), -PEND_P[3] * np.cos(theta)], 1)
    Z += rng.normal(0, 1e-3, Z.shape)
    U = np.stack([np.abs(np.sin(t)), np.zeros(steps)], 1)
    x = np.array([0.3, 0.0])
    P = np.diag([1e-1, 1.0])
    ws = kn.FilterWorkspace.allocate(2, 2, 100)
    P_out = np.zeros((steps, 2, 2))
    info = np.zeros((steps, kn.INFO_SIZE))
    k_end = pend.run(x, P, h, U, Z, np.ones((steps, 2)), W0, np.array([1e-6, 10.0]),
                     np.array([1e-6, 1e-6]), PEND_P, kn.make_cfg('rk4'), 1, kn.FLAGS_FATAL,
                     *ws.arrays(), np.zeros((steps, 2)), P_out, info, np.zeros((steps, 2)))
    assert k_end == steps
    np.testing.assert_array_equal(P_out[1:], np.transpose(P_out[1:], (0, 2, 1)))
    eig = np.linalg.eigvalsh(P_out[1:])
    assert np.all(eig > 0.0)
    assert not np.any(info[1:, kn.INFO_FLAGS].astype(int) & kn.FLAGS_FATAL)


def test_advance_interpolates_measurements_onto_a_finer_grid(osc):
    """4 kHz updates from 1 kHz measurements equal run() on the linearly interpolated grid."""
    rng = np.random.default_rng(5)
    tm = np.arange(0, 0.05 + 1e-12, 1e-3)
    Zm = rng.normal(0, 0.05, (tm.shape[0], 2))
    Um = rng.uniform(0, 1, (tm.shape[0], 2))
    hg = 0.25e-3
    grid = np.arange(0, 0.05 + 1e-12, hg)
    Zg = np.stack([np.interp(grid, tm, Zm[:, r]) for r in range(2)], 1)
    Ug = np.stack([np.interp(grid, tm, Um[:, r]) for r in range(2)], 1)
    cfg = kn.make_cfg('rk4')
    x1, P1 = start_state()
    ws1 = kn.FilterWorkspace.allocate(4, 2, 10)
    X_out = np.zeros((grid.shape[0], 4))
    osc.run(x1, P1, hg, Ug, Zg, np.ones_like(Zg), W0, SF, SH, OSC_P, cfg, 1, 0, *ws1.arrays(),
            X_out, np.zeros((0, 4, 4)), np.zeros((grid.shape[0], kn.INFO_SIZE)),
            np.zeros((grid.shape[0], 2)))
    x2, P2 = start_state()
    ws2 = kn.FilterWorkspace.allocate(4, 2, 10)
    ws2.aux[kn.AUX_GRID_T0] = 0.0
    ws2.aux[kn.AUX_GRID_K] = 1.0
    u_last = Um[0].copy()
    scratch = (np.zeros(2), np.zeros(2), np.zeros(2))
    total = 0
    for k in range(1, tm.shape[0]):
        steps, flags, t_last = osc.advance(
            x2, P2, hg, tm[k - 1], Um[k - 1], Zm[k - 1], np.ones(2), tm[k], Um[k], Zm[k],
            np.ones(2), u_last, W0, SF, SH, OSC_P, cfg, kn.FLAGS_FATAL, *ws2.arrays(), *scratch)
        assert steps == 4 and flags == 0
        assert t_last == pytest.approx(tm[k], abs=1e-12)
        total += steps
    assert total == grid.shape[0] - 1
    np.testing.assert_allclose(x2, X_out[-1], rtol=1e-12, atol=1e-15)


def test_advance_decimates_below_the_measurement_rate(osc):
    """400 Hz updates from 1 kHz measurements: one step every 2.5 measurements."""
    tm = np.arange(0, 0.02 + 1e-12, 1e-3)
    cfg = kn.make_cfg('rk4')
    x, P = start_state()
    ws = kn.FilterWorkspace.allocate(4, 2, 10)
    ws.aux[kn.AUX_GRID_T0] = 0.0
    ws.aux[kn.AUX_GRID_K] = 1.0
    scratch = (np.zeros(2), np.zeros(2), np.zeros(2))
    counts = []
    for k in range(1, tm.shape[0]):
        steps, _, _ = osc.advance(x, P, 2.5e-3, tm[k - 1], np.zeros(2), np.zeros(2), np.ones(2),
                                  tm[k], np.zeros(2), np.zeros(2), np.ones(2), np.zeros(2), W0,
                                  SF, SH, OSC_P, cfg, 0, *ws.arrays(), *scratch)
        counts.append(steps)
    assert sum(counts) == 8  # grid 2.5, 5, ..., 20 ms
    assert max(counts) == 1


def test_second_order_needs_an_even_state():
    with pytest.raises(ValueError, match='even'):
        kn.build_filter_kernels(osc_f, osc_A, osc_h, osc_C, 3, 2, second_order=True)
