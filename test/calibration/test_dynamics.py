"""Step 3: the response fit of (12) recovers the dynamic parameters of a simulated platform."""
from __future__ import annotations

import numpy as np

from tplatform_estimation.calibration.dynamics import (ResponseProblem, default_parameters,
                                                       fit_dynamics)
from tplatform_estimation.calibration.kinematics import KinematicsOfLcr, fit_kinematics

FITTED = ('b_top', 'C_11', 'C_12', 'eta_1', 'eta_2')


def _start(appendix, truth):
    """The appendix's dynamic values, the truth's geometry (known in this test)."""
    return truth.replace(C=appendix.C, eta=appendix.eta, b_top=appendix.b_top)


def test_response_fit_recovers_yeoh_viscosity_and_b_top(appendix, truth, experiment):
    """Camera noise 20 um / 1.5 mrad, 3 s at 1 Hz drive, start at the appendix values:
    C_11, C_12 within 1 %, b_top within 0.1 mm, eta_j within 25 %; the q error falls to the
    camera noise."""
    start = _start(appendix, truth)
    pars = tuple(p for p in default_parameters(start) if p.name in FITTED)
    t_u, u = experiment.block_u()
    problem = ResponseProblem(t_u, u, experiment.t_camera, experiment.q_camera, start, None, pars)
    fit = fit_dynamics(problem, screen=0, starts=1, max_nfev=15)
    got = dict(zip(fit.names, fit.theta))
    assert abs(got['C_11'] / truth.C[0][0] - 1.0) < 0.01, got
    assert abs(got['C_12'] / truth.C[1][0] - 1.0) < 0.01, got
    assert abs(got['b_top'] - truth.b_top) < 0.1e-3, got
    for j in (1, 2):
        assert abs(got[f'eta_{j}'] / truth.eta[j - 1] - 1.0) < 0.25, got
    assert fit.rms[0] < 0.03 and fit.rms[1] < 0.03 and fit.rms[2] < 0.12, fit.rms
    assert fit.cost < 0.01 * fit.cost_start


def test_kinematics_follow_l_cr_in_the_fit(appendix, truth, experiment):
    """With the kinematics refitted along l_cr (step 2 -> 3), every l_cr the fit tries keeps
    the model's l_DE(q) on the camera's lengths (within 3 x their noise: l_cr is nearly
    invisible to the camera), and the fit lowers the q error."""
    from tplatform_core.model import l_DE
    # camera frames over the calibration range (q, l_DE with noise) for the kinematic table
    rng = np.random.default_rng(8)
    q_kin = np.stack([rng.uniform(-10e-3, 10e-3, 1500), rng.uniform(-3e-3, 0.0, 1500),
                      np.radians(rng.uniform(-15.0, 40.0, 1500))], axis=1)
    p_true = truth.to_array()
    l_kin = np.empty((q_kin.shape[0], 2))
    buf = np.empty(2)
    for k, q in enumerate(q_kin):
        l_DE(np.ascontiguousarray(q), p_true, buf)
        l_kin[k] = buf
    l_kin += 30e-6 * rng.standard_normal(l_kin.shape)
    start = _start(appendix, truth).replace(l_cr=(1.5e-3, truth.l_cr[1]))
    base = fit_kinematics(q_kin, l_kin, start.replace(l_cr=(0.0, 0.0)))
    kin = KinematicsOfLcr(q_kin, l_kin, start, base)
    pars = tuple(p for p in default_parameters(start) if p.name in ('l_cr_1', 'C_11', 'C_12'))
    t_u, u = experiment.block_u()
    problem = ResponseProblem(t_u, u, experiment.t_camera, experiment.q_camera, start, kin, pars)
    fit = fit_dynamics(problem, screen=0, starts=1, max_nfev=10)
    assert fit.cost < 0.2 * fit.cost_start
    for l_cr_1 in (0.0, 1.0e-3, fit.params.l_cr[0], 4.0e-3):
        theta = fit.theta.copy()
        theta[fit.names.index('l_cr_1')] = l_cr_1
        p = problem.p_of_theta(theta)
        lengths = np.empty_like(l_kin)
        for k, q in enumerate(q_kin):
            l_DE(np.ascontiguousarray(q), p, buf)
            lengths[k] = buf
        res = np.sqrt(np.mean((lengths - l_kin) ** 2, axis=0))
        assert np.all(res < 3.0 * 30e-6), (l_cr_1, res)


def test_insensitive_parameters_are_held_and_reported(appendix, truth, experiment):
    """d_x is invisible in this response (its damping is dwarfed by the DEAs' viscosity): it
    is held at its start value and marked not optimised, with no standard error."""
    start = _start(appendix, truth)
    pars = tuple(p for p in default_parameters(start) if p.name in ('C_11', 'd_x'))
    t_u, u = experiment.block_u()
    problem = ResponseProblem(t_u, u, experiment.t_camera, experiment.q_camera, start, None, pars)
    fit = fit_dynamics(problem, screen=0, starts=1, max_nfev=8)
    k = fit.names.index('d_x')
    assert not fit.active[k] and fit.theta[k] == start.d_x and np.isnan(fit.std_error[k])
    assert fit.report()['parameters']['d_x']['optimised'] is False


def test_multistart_screens_and_keeps_the_best(appendix, truth, experiment):
    start = _start(appendix, truth)
    pars = tuple(p for p in default_parameters(start) if p.name in ('C_11', 'C_12'))
    t_u, u = experiment.block_u()
    problem = ResponseProblem(t_u, u, experiment.t_camera, experiment.q_camera, start, None, pars)
    fit = fit_dynamics(problem, screen=4, starts=2, max_nfev=6, seed=1)
    assert len(fit.starts) == 2
    assert fit.cost == min(s.cost for s in fit.starts)
