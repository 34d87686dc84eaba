"""EKF2 / EKF3 on the T-Platform model, on a simulated run with known truth.

The truth is the full model (12) integrated by Radau from the zero-voltage
equilibrium, driven by alternating unipolar half-sines of 2.9 kV; l_DE is
measured at 1 kHz with 10 um white noise (ekf.simulation.synthetic_run).
"""
from __future__ import annotations

import math

import numpy as np
import pytest

from tplatform_estimation.ekf import kernels as kn
from tplatform_estimation.ekf.baselines import run_open_loop
from tplatform_estimation.ekf.kinematic import KinematicInverter
from tplatform_estimation.ekf.config import PoseEstimatorConfig
from tplatform_estimation.ekf.estimator import EstimatorStatus, PoseEstimator
from tplatform_estimation.ekf.filterpy_twin import FilterpyTwin
from tplatform_estimation.ekf.models import build_model, platform_p
from tplatform_estimation.ekf.simulation import synthetic_run

DEG = math.pi / 180.0


@pytest.fixture(scope='module')
def run():
    return synthetic_run(platform_p('paper_appendix.yaml', 'EKF3'), duration=2.0,
                         frequency=1.0, noise_std=1e-5, seed=3)


@pytest.fixture(scope='module')
def models():
    return {name: build_model(name, 'paper_appendix.yaml') for name in ('EKF2', 'EKF3')}


def wrong_x0(run):
    x0 = run.x[0].copy()
    x0[0] += 2e-3       # 2 mm
    x0[2] += 3.0 * DEG  # 3 deg
    return tuple(x0)


def config(model, integrator, rate, run, **changes):
    values = dict(model=model, integrator=integrator, update_rate=rate, initial_state='x0',
                  x0=wrong_x0(run))
    values.update(changes)
    return PoseEstimatorConfig.from_values(values)


def truth_on(grid, run):
    return np.stack([np.interp(grid, run.t, run.x[:, i]) for i in range(6)], 1)


def rms(a):
    return float(np.sqrt(np.mean(a * a)))


@pytest.mark.parametrize('model, integrator, rate, tol_qx, tol_alpha_deg', [
    ('EKF2', 'rk4', 1000.0, 0.5e-3, 1.0),
    ('EKF2', 'fwe', 6400.0, 0.5e-3, 1.0),  # FWE: P loses PD at 3.2 kHz with these S_f
    ('EKF3', 'rk45', 1000.0, 0.05e-3, 0.05),
    ('EKF3', 'rk4', 25600.0, 0.05e-3, 0.05),
])
def test_converges_from_a_wrong_initial_state(run, models, model, integrator, rate, tol_qx,
                                              tol_alpha_deg):
    est = PoseEstimator(config(model, integrator, rate, run), models[model])
    res = est.run_offline(run.t, run.z, run.u)
    assert not res.events
    err = res.full - truth_on(res.t, run)
    late = res.t >= 1.0
    assert abs(err[0, 2]) == pytest.approx(3.0 * DEG, rel=1e-6)
    assert rms(err[late, 0]) < tol_qx
    assert rms(err[late, 2]) < tol_alpha_deg * DEG
    assert np.all(np.isfinite(res.full))


def test_online_path_equals_offline_on_the_platform(run, models):
    est = PoseEstimator(config('EKF2', 'rk4', 1000.0, run), models['EKF2'])
    for k in range(500):
        rep = est.step(float(run.t[k]), run.z[k], run.u[k])
        assert rep.status in (EstimatorStatus.INITIALISED, EstimatorStatus.OK)
    res = est.run_offline(run.t[:500], run.z[:500], run.u[:500])
    # same arithmetic up to the rounding of grid times and interpolation weights
    np.testing.assert_allclose(res.x[-1], est.x, rtol=1e-9, atol=1e-12)
    e = est.estimate()
    np.testing.assert_allclose(np.concatenate([e.q, e.q_dot]), res.full[-1], rtol=1e-9,
                               atol=1e-12)


@pytest.mark.parametrize('model, rate, steps, prediction', [
    ('EKF2', 1000.0, 1000, 'numpy'), ('EKF3', 25600.0, 800, 'numpy'),
    ('EKF2', 1000.0, 1000, 'compiled')])
def test_filterpy_twin_agrees_step_by_step(run, models, model, rate, steps, prediction):
    est = PoseEstimator(config(model, 'rk4', rate, run), models[model])
    h = 1.0 / rate
    grid = run.t[0] + h * np.arange(steps + 1)
    Z = np.stack([np.interp(grid, run.t, run.z[:, r]) for r in range(2)], 1)
    U = np.stack([np.interp(grid, run.t, run.u[:, r]) for r in range(2)], 1)
    twin = FilterpyTwin(est.model, est.Sf, est.Sh, est.x0, est.P0, integrator='rk4',
                        prediction=prediction)
    # the estimator's own online path (the live node's), one update-grid step per measurement
    assert est.step(float(grid[0]), Z[0], U[0]).status is EstimatorStatus.INITIALISED
    X = np.empty((steps, est.model.n))
    D = np.empty((steps, est.model.n))
    for k in range(1, steps + 1):
        rep = est.step(float(grid[k]), Z[k], U[k])
        assert rep.status is EstimatorStatus.OK and rep.steps == 1 and rep.flags == 0, rep
        twin.step(h, U[k - 1], U[k], Z[k])
        X[k - 1] = est.x
        D[k - 1] = est.x - twin.x
        np.testing.assert_allclose(est.P, twin.P, rtol=1e-7, atol=1e-9 * np.abs(est.P).max())
    scale = np.abs(X).max(axis=0)
    assert np.all(np.abs(D) <= 1e-9 * scale), np.abs(D).max(axis=0) / scale


@pytest.mark.parametrize('model, integrator, rate', [('EKF2', 'rk4', 1000.0),
                                                     ('EKF3', 'rk4', 25600.0)])
def test_covariance_stays_symmetric_positive_definite(run, models, model, integrator, rate):
    est = PoseEstimator(config(model, integrator, rate, run), models[model])
    res = est.run_offline(run.t, run.z, run.u, keep_covariance=True)
    P = res.P[1:]
    np.testing.assert_array_equal(P, np.transpose(P, (0, 2, 1)))
    assert np.all(np.linalg.eigvalsh(P[:: max(1, P.shape[0] // 4000)]) > 0.0)
    assert not np.any(res.flags & kn.FLAGS_FATAL)


def test_injected_divergence_is_recovered_online(run, models):
    est = PoseEstimator(config('EKF2', 'rk4', 1000.0, run), models['EKF2'])
    for k in range(600):
        est.step(float(run.t[k]), run.z[k], run.u[k])
    est.x[:] = np.nan
    rep = est.step(float(run.t[600]), run.z[600], run.u[600])
    assert rep.status is EstimatorStatus.RECOVERED
    assert est.recoveries[-1].source == 'kinematic'
    errs = []
    for k in range(601, run.t.shape[0]):
        rep = est.step(float(run.t[k]), run.z[k], run.u[k])
        assert rep.status is EstimatorStatus.OK
        errs.append(est.estimate().q[2] - run.x[k, 2])
    assert rms(np.array(errs[-500:])) < 1.0 * DEG


def test_sensor_fault_raises_the_nis_alarm_and_is_recovered(run, models):
    est = PoseEstimator(config('EKF3', 'rk45', 1000.0, run, nis_window=50,
                               nis_alarm_duration=0.02), models['EKF3'])
    z = run.z.copy()
    z[700:900, 0] += 2e-3  # 2 mm length fault on actuator 1 for 0.2 s
    res = est.run_offline(run.t, z, run.u)
    assert res.events and all('NIS' in ev.reason for ev in res.events)
    assert 700 <= res.events[0].index < 900
    err = res.full - truth_on(res.t, run)
    assert rms(err[res.t >= 1.9, 2]) < 0.05 * DEG  # converging again after the fault
    assert np.all(np.isfinite(res.full))


def test_kinematic_inversion_solves_3_with_14(run, models):
    p = models['EKF2'].p
    inv = KinematicInverter(p)
    r_true = np.array([-0.011, 0.50])
    z = inv.l_DE(r_true)
    for solver in ('fsolve', 'least_squares'):
        r, ok, res = KinematicInverter(p, solver).solve_r(z, r_true + [3e-4, 0.01])
        assert ok and res < 1e-12
        np.testing.assert_allclose(r, r_true, atol=1e-9)
    out = inv.run(run.l_DE[::200], start='truth', q_truth=run.x[::200, :3])
    assert out.success.all()
    for k in range(out.q.shape[0]):
        np.testing.assert_allclose(inv.l_DE(out.q[k, [0, 2]]), run.l_DE[200 * k], atol=1e-9)
    prev = inv.run(run.l_DE[::200], start='previous', r_first=run.x[0, [0, 2]])
    assert prev.q.shape == (out.q.shape[0], 3)
    assert inv.full_state(np.array([np.nan, 0.04])) is None


def test_ekf2_output_map_through_J_qr(run, models):
    mdl = models['EKF2']
    inv = KinematicInverter(mdl.p)
    xi = np.array([-0.0115, 0.51, 0.02, 0.3])
    P = np.diag([1e-8, 1e-6, 1e-4, 1e-2])
    x6, P6 = mdl.to_full(xi, P)
    np.testing.assert_allclose(x6[:3], inv.q_of_r(xi[:2]), rtol=1e-14)
    eps = 1e-7  # q_dot = d q(r(t)) / dt along r_dot, by central difference
    qd = (inv.q_of_r(xi[:2] + eps * xi[2:]) - inv.q_of_r(xi[:2] - eps * xi[2:])) / (2 * eps)
    np.testing.assert_allclose(x6[3:], qd, rtol=1e-6)
    np.testing.assert_array_equal(P6[[0, 2, 3, 5]][:, [0, 2, 3, 5]], P)
    np.testing.assert_allclose(P6, P6.T, rtol=0, atol=1e-20)
    assert np.linalg.eigvalsh(P6).min() > -1e-18


def test_open_loop_baseline_follows_the_same_model(run, models):
    cfg = config('EKF3', 'rk45', 1000.0, run, rk45_rtol=1e-8, rk45_atol_x=1e-12,
                 rk45_max_substeps=2000)
    res = run_open_loop(cfg, run.t, run.u, run.x[0], model=models['EKF3'])
    assert np.all(res.flags[1:] & kn.FLAG_NO_MEASUREMENT)
    err = res.full - run.x
    assert np.abs(err[:, 2]).max() < 1e-3 * DEG
    res2 = run_open_loop(config('EKF2', 'rk4', 1000.0, run), run.t, run.u,
                         models['EKF2'].state_from_full(run.x[0]), model=models['EKF2'])
    assert np.all(np.isfinite(res2.full))


def test_switching_the_model_at_run_time_carries_the_state(run, models):
    est = PoseEstimator(config('EKF2', 'rk4', 1000.0, run), models['EKF2'])
    for k in range(300):
        est.step(float(run.t[k]), run.z[k], run.u[k])
    q_before = est.estimate().q
    text = est.reconfigure(est.config.replace(model='EKF3', integrator='rk45'))
    assert 'EKF2 -> EKF3' in text
    assert est.model.name == 'EKF3' and est.x.shape == (6,)
    np.testing.assert_allclose(est.x[:3], q_before, rtol=1e-12)
    for k in range(300, 1200):
        rep = est.step(float(run.t[k]), run.z[k], run.u[k])
        assert rep.status is EstimatorStatus.OK
    assert abs(est.x[2] - run.x[1199, 2]) < 0.1 * DEG


@pytest.fixture(scope='module')
def bistable_models():
    """EKF2 / EKF3 on the realistic plant's parameters, bistable at zero input (the
    appendix's are not: one stable state at 0 V)."""
    return {name: build_model(name, 'plant_default.yaml') for name in ('EKF2', 'EKF3')}


def stable_rest_states(model):
    """The stable equilibria of the model's statics at zero input: one on each branch."""
    from tplatform_core.model.statics import find_equilibria
    stable = [e.q for e in find_equilibria(np.zeros(2), model.p) if e.stable]
    assert len(stable) == 2 and stable[0][2] < 0.0 < stable[1][2]
    return stable


def represented(model, q):
    """The pose q [m, m, rad] at rest as the model's state holds it (EKF2: q_y from (14))."""
    at_rest = np.zeros(6)
    at_rest[:3] = q
    return model.to_full(model.state_from_full(at_rest), np.eye(model.n))[0][:3]


def lengths_at(model, q):
    from tplatform_core.model import l_DE
    out = np.empty(2)
    l_DE(np.asarray(q, dtype=float), model.p, out)
    return out


@pytest.mark.parametrize('name', ['EKF2', 'EKF3'])
def test_rest_state_is_the_stable_equilibrium_the_lengths_pick(bistable_models, name):
    from tplatform_estimation.ekf.recovery import rest_state
    model = bistable_models[name]
    for q in stable_rest_states(model):
        z = lengths_at(model, q) + 5e-5        # 50 um off: still nearest this branch
        x6, _ = model.to_full(rest_state(model, z, np.zeros(2)), np.eye(model.n))
        np.testing.assert_allclose(x6[:3], represented(model, q), atol=1e-9)
        np.testing.assert_array_equal(x6[3:], 0.0)


@pytest.mark.parametrize('name', ['EKF2', 'EKF3'])
def test_kinematic_start_waits_for_a_complete_measurement_and_takes_its_branch(bistable_models,
                                                                             name):
    """At rest on the negative branch (x0 is on the positive one) with the first
    measurements valid in one row only: the filter runs from x0 and starts on the
    negative branch at the first measurement valid in both rows, online and offline alike."""
    model = bistable_models[name]
    # lengths the inversion (3) with (14) can match: the rest state as the model holds it
    q_neg = represented(model, stable_rest_states(model)[0])
    z = lengths_at(model, q_neg)
    # EKF3 on the adaptive RK45: from x0 on the other branch, the one-row updates throw the
    # uncalibrated filter's velocity to hundreds of rad/s, which RK45 follows in substeps
    # and one fixed Rosenbrock step per millisecond does not (it diverges, and recovers)
    integrator = 'rk45' if name == 'EKF3' else 'auto'
    cfg = PoseEstimatorConfig.from_values(dict(model=name, initial_state='kinematic',
                                               integrator=integrator))
    est = PoseEstimator(cfg, model)
    assert model.to_full(est.x0, est.P0)[0][2] > 0.0
    K, k_complete = 60, 20
    t = 1e-3 * np.arange(K)
    valid = np.ones((K, 2), dtype=bool)
    valid[:k_complete, 1] = False
    Z = np.tile(z, (K, 1))
    U = np.zeros((K, 2))
    online = np.empty((K, 3))
    first = est.step(float(t[0]), Z[0], U[0], valid[0])
    assert first.status is EstimatorStatus.INITIALISED and 'x0' in first.text
    online[0] = est.estimate().q
    np.testing.assert_allclose(online[0], model.to_full(est.x0, est.P0)[0][:3])
    for k in range(1, k_complete):
        assert est.kinematic_start_pending
        rep = est.step(float(t[k]), Z[k], U[k], valid[k])
        assert rep.status is EstimatorStatus.PARTIAL_INPUT and rep.steps == 1
        online[k] = est.estimate().q
    rep = est.step(float(t[k_complete]), Z[k_complete], U[k_complete], valid[k_complete])
    # EKF2 inverts (3) with (14); EKF3, whose q_y (14) does not fix, takes the rest state
    source = 'kinematic' if name == 'EKF2' else 'rest state'
    assert rep.status is EstimatorStatus.INITIALISED and f'from {source}' in rep.text
    assert 'every row' in rep.text and not est.kinematic_start_pending
    online[k_complete] = q_start = est.estimate().q
    # on the branch the lengths pick, its lengths the measured ones
    np.testing.assert_allclose(lengths_at(model, q_start), z, atol=1e-9)
    np.testing.assert_allclose(q_start, q_neg, atol=1e-7)
    for k in range(k_complete + 1, K):
        assert est.step(float(t[k]), Z[k], U[k], valid[k]).status is EstimatorStatus.OK
        online[k] = est.estimate().q
    assert not est.recoveries and abs(online[-1, 2] - q_neg[2]) < 0.5 * DEG

    res = PoseEstimator(cfg, model).run_offline(t, Z, U, valid)
    assert not res.events
    np.testing.assert_array_equal(res.t, t)
    np.testing.assert_allclose(res.full[:, :3], online, rtol=0.0, atol=1e-12)


@pytest.mark.parametrize('name', ['EKF2', 'EKF3'])
@pytest.mark.parametrize('volts', [(0.0, 0.0), (0.0, 750.0), (0.0, 1500.0)])
def test_after_an_input_gap_the_filter_starts_on_the_branch_the_lengths_pick(bistable_models,
                                                                           name, volts):
    """At rest on one branch, then 4 s without input while the platform goes to the other
    stable state at the same input: the recovery lands on that state (lengths and pose),
    not on another root of the inversion near the held state (from the held state the
    inversion lands 45 deg off for EKF2 at 0 / 750 V)."""
    from tplatform_core.model.statics import find_equilibria
    model = bistable_models[name]
    u = np.square(np.asarray(volts))
    stable = [represented(model, e.q) for e in find_equilibria(u, model.p) if e.stable]
    assert len(stable) == 2
    for before, after in (stable, stable[::-1]):
        cfg = PoseEstimatorConfig.from_values(dict(model=name, initial_state='kinematic'))
        est = PoseEstimator(cfg, model)
        z_before, z_after = lengths_at(model, before), lengths_at(model, after)
        for k in range(50):
            est.step(1e-3 * k, z_before, u, [True, True])
        assert abs(est.estimate().q[2] - before[2]) < 0.5 * DEG
        rep = est.step(4.0, z_after, u, [True, True])
        assert rep.status is EstimatorStatus.RECOVERED and 'input gap' in rep.text
        q = est.estimate().q
        np.testing.assert_allclose(lengths_at(model, q), z_after, atol=1e-9)
        np.testing.assert_allclose(q, after, atol=1e-7)


@pytest.mark.parametrize('platform_file', ['plant_default.yaml', 'paper_appendix.yaml'])
def test_quasi_static_inversion_returns_the_equilibrium_where_14_does_not(platform_file):
    """At rest at a stable equilibrium of (12), the inversion with q_y in balance returns that
    equilibrium from a guess 1 mm and 3 deg off; (3) with (14) does not (degrees off in
    alpha on plant_default, or no solution)."""
    from tplatform_core.model.statics import find_equilibria
    from tplatform_estimation.ekf.kinematic import QuasiStaticInverter
    model = build_model('EKF3', platform_file)
    inverter = QuasiStaticInverter(model.p)
    inverter14 = KinematicInverter(model.p)
    checked, worse = 0, 0
    for u in ((0.0, 0.0), (2000.0 ** 2, 0.0), (0.0, 2000.0 ** 2), (2500.0 ** 2, 0.0)):
        u = np.array(u)
        for e in find_equilibria(u, model.p):
            if not e.stable:
                continue
            z = lengths_at(model, e.q)
            guess = np.zeros(6)
            guess[:3] = e.q + np.array([1e-3, 0.0, 3.0 * DEG])
            q, ok, _ = inverter.solve(z, u, guess[:3])
            assert ok
            np.testing.assert_allclose(q, e.q, atol=1e-9)
            x14 = inverter14.full_state(z, guess)
            worse += x14 is None or abs(x14[2] - e.q[2]) > 1.0 * DEG
            checked += 1
    assert checked >= 4
    if platform_file == 'plant_default.yaml':
        assert worse == checked


def test_quasi_static_inversion_jacobian_matches_finite_differences():
    from tplatform_estimation.ekf.kinematic import QuasiStaticInverter
    model = build_model('EKF3', 'plant_default.yaml')
    inv = QuasiStaticInverter(model.p)
    q = np.array([0.004, -0.0012, -0.2])
    inv.solve(lengths_at(model, q) + 1e-4, np.array([1.5e6, 3e6]), q)  # sets z, u, scale
    J = inv._jacobian(q)
    fd = np.empty((3, 3))
    for j, step in enumerate((1e-7, 1e-8, 1e-6)):
        e = np.zeros(3)
        e[j] = step
        fd[:, j] = (inv._residual(q + e) - inv._residual(q - e)) / (2 * step)
    np.testing.assert_allclose(J, fd, rtol=1e-5, atol=1e-9)


def test_quasi_static_inversion_refuses_bad_input():
    from tplatform_estimation.ekf.kinematic import QuasiStaticInverter
    model = build_model('EKF3', 'plant_default.yaml')
    inv = QuasiStaticInverter(model.p)
    q = np.array([0.0, 0.0, 0.0])
    for z, u in (((np.nan, 0.04), (0.0, 0.0)), ((0.04, 0.04), (np.inf, 0.0))):
        q_out, ok, res = inv.solve(np.array(z), np.array(u), q)
        assert not ok and not np.isfinite(res) and np.all(np.isnan(q_out))


@pytest.mark.parametrize('name', ['EKF2', 'EKF3'])
def test_after_an_input_gap_with_one_length_invalid_the_restart_waits_for_both(bistable_models,
                                                                             name):
    """The first input after the gap has one length invalid (a restarted RLS still settling):
    the filter goes on from its fallback, and the first input valid in both rows restarts it at
    the rest state those lengths pick (the other branch here); online and stream chain alike."""
    from tplatform_estimation.ekf.stream import run_stream
    from tplatform_core.model.statics import find_equilibria
    model = bistable_models[name]
    u = np.zeros(2)
    before, after = [represented(model, e.q) for e in find_equilibria(u, model.p) if e.stable]
    z_before, z_after = lengths_at(model, before), lengths_at(model, after)
    n, g = 330, 300                          # inputs, index of the first after the gap
    t = np.concatenate([1e-3 * np.arange(g), 4.0 + 1e-3 * np.arange(n - g)])
    Z = np.vstack([np.tile(z_before, (g, 1)), np.tile(z_after, (n - g, 1))])
    U = np.zeros((n, 2))
    valid = np.ones((n, 2), dtype=bool)
    valid[g:g + 10, 1] = False               # the first 10 inputs after the gap: one row invalid
    cfg = PoseEstimatorConfig.from_values(dict(model=name, initial_state='kinematic'))
    est = PoseEstimator(cfg, model)
    reports = [est.step(float(t[k]), Z[k], U[k], valid[k]) for k in range(n)]
    assert reports[g].status is EstimatorStatus.RECOVERED and 'input gap' in reports[g].text
    assert est.recoveries[-1].source == 'last_good'
    assert all(r.status is EstimatorStatus.PARTIAL_INPUT for r in reports[g + 1:g + 10])
    assert reports[g + 10].status is EstimatorStatus.INITIALISED, reports[g + 10].text
    assert 'rest state' in reports[g + 10].text and 'after an input gap' in reports[g + 10].text
    assert not est.rest_restart_pending and len(est.recoveries) == 1
    assert abs(est.estimate().q[2] - after[2]) < 0.5 * DEG
    # the stream chain (compiled loop between the Python steps) ends in the same state
    streamed = PoseEstimator(cfg, model)
    run_stream(streamed, t, Z, U, valid)
    np.testing.assert_array_equal(streamed.x, est.x)
    np.testing.assert_array_equal(streamed.P, est.P)
