"""Step 4: tau_y (and the reduced model's d_y) so that (17) matches a target response."""
from __future__ import annotations

import numpy as np

from tplatform_estimation.calibration.reduced import fit_tau_y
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
