"""Step 4: tau_y (and the reduced model's d_y) so that (17) matches a target response, or
so that the constraint (14) passes through the camera's poses."""
from __future__ import annotations

import numpy as np
import pytest

from tplatform_estimation.calibration.reduced import constraint_q_y, constraint_tau_y, fit_tau_y
from tplatform_estimation.calibration.simulate import Sampler, input_grid, simulate_reduced
from tplatform_core.model.platform_params import P_INDEX
from tplatform_core.model.statics import minimum_from


def _reduced_response(params, experiment, tau_y: float, d_y: float) -> np.ndarray:
    t_u, u = experiment.block_u()
    grid, U = input_grid(t_u, u, max(t_u[0], experiment.t_camera[0]),
                         min(t_u[-1], experiment.t_camera[-1]), 1e-3)
    p = params.to_array()
    q0 = minimum_from(experiment.q_camera[0], U[0], p)
    p[P_INDEX['tau_y']] = tau_y
    p[P_INDEX['d_y']] = d_y
    q = np.empty((grid.size, 3))
    assert simulate_reduced(np.array([q0[0], q0[2], 0.0, 0.0]), U, p, 1e-3, q) == grid.size
    out = np.full((experiment.t_camera.size, 3), np.nan)
    inside = (experiment.t_camera >= grid[0]) & (experiment.t_camera <= grid[-1])
    out[inside] = Sampler(grid, experiment.t_camera[inside])(q)
    return out


def test_recovers_tau_y_and_d_y_of_a_known_reduced_response(truth, experiment):
    """Target = the reduced model itself with tau_y = -12.4 N and d_y = 30 N s/m: both come
    back (tau_y within 0.05 N, d_y within 20 %), the residual vanishes."""
    target = _reduced_response(truth, experiment, -12.4, 30.0)
    fit = fit_tau_y(truth, *experiment.block_u(), experiment.t_camera, experiment.q_camera,
                    q_target=target)
    assert abs(fit.tau_y + 12.4) < 0.05, fit.tau_y
    assert abs(fit.reduced_d_y / 30.0 - 1.0) < 0.2, fit.reduced_d_y
    assert np.all(fit.rms_to_full < np.array([2e-3, 2e-3, 5e-3])), fit.rms_to_full


def test_reduced_matches_the_full_model_better_than_the_static_force(truth, experiment):
    """Against the full model (12): the fitted tau_y is at least as good as the static
    beam force dV_b/dq_y at rest (the start), and the reduced model follows the full one
    to about the camera's noise (0.02 mm, 0.09 deg)."""
    fit = fit_tau_y(truth, *experiment.block_u(), experiment.t_camera, experiment.q_camera)
    assert np.sum(fit.rms_to_full ** 2) <= np.sum(fit.rms_to_full_start ** 2) + 1e-12
    assert fit.rms_to_full[0] < 0.03 and fit.rms_to_full[2] < 0.08, fit.rms_to_full
    assert -40.0 < fit.tau_y < 0.0


def test_held_d_y_is_kept(truth, experiment):
    fit = fit_tau_y(truth, *experiment.block_u(), experiment.t_camera, experiment.q_camera,
                    grid_points=5, fit_d_y=False, reduced_d_y=0.0)
    assert fit.reduced_d_y == 0.0
    assert fit.report()['reduced_model_d_y'] == 0.0


def _poses_on_the_constraint(params, tau_y: float, noise: float, seed: int) -> np.ndarray:
    """Poses whose q_y is (14) with ``tau_y`` at (q_x, alpha) spread over the workspace,
    plus white noise of ``noise`` [m] on q_y (a camera)."""
    rng = np.random.default_rng(seed)
    q = np.column_stack([rng.uniform(-10e-3, 8e-3, 400), np.zeros(400),
                         np.radians(rng.uniform(-15.0, 20.0, 400))])
    q[:, 1] = constraint_q_y(params, q, tau_y) + rng.normal(0.0, noise, 400)
    return q


def test_constraint_fit_recovers_tau_y_from_the_camera_poses(truth):
    """(14) is affine in tau_y: from exact poses the fit is exact, from a camera with 20 um
    of noise on q_y it is within 0.3 N and its residual is that noise."""
    exact = constraint_tau_y(truth, _poses_on_the_constraint(truth, -23.0, 0.0, 1))
    assert abs(exact[0] + 23.0) < 1e-9 and exact[1] < 1e-12, exact
    q = _poses_on_the_constraint(truth, -23.0, 20e-6, 2)
    q[5] = np.nan                                   # a lost frame is left out
    tau, rms = constraint_tau_y(truth, q)
    assert abs(tau + 23.0) < 0.3, tau
    assert 15e-6 < rms < 25e-6, rms


def test_camera_target_fits_the_constraint_and_reports_its_residual(truth, experiment):
    """target='camera': the tau_y of constraint_tau_y on the experiment's camera (the frames
    within the input, so to 0.01 N) and its q_y residual; the paper's target reports the same
    residual measure for its own tau_y, and it is not smaller."""
    u = experiment.block_u()
    cam = fit_tau_y(truth, *u, experiment.t_camera, experiment.q_camera, fit_d_y=False,
                    target='camera')
    tau, rms = constraint_tau_y(truth, experiment.q_camera)
    assert cam.target == 'camera' and cam.tau_y == pytest.approx(tau, abs=0.01)
    assert cam.constraint_rms == pytest.approx(rms, rel=0.01)
    paper = fit_tau_y(truth, *u, experiment.t_camera, experiment.q_camera, grid_points=5,
                      fit_d_y=False)
    assert paper.target == 'full_model'
    assert paper.constraint_rms >= cam.constraint_rms
    assert paper.report()['constraint_q_y_rms_to_camera_mm'] == pytest.approx(
        paper.constraint_rms * 1e3)


def test_unknown_target_and_camera_with_fitted_d_y_are_refused(truth, experiment):
    u = experiment.block_u()
    with pytest.raises(ValueError, match='target'):
        fit_tau_y(truth, *u, experiment.t_camera, experiment.q_camera, target='elastica')
    with pytest.raises(ValueError, match='d_y'):
        fit_tau_y(truth, *u, experiment.t_camera, experiment.q_camera, target='camera',
                  fit_d_y=True)
