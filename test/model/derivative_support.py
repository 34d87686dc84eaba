"""Finite-difference helpers shared by the derivative tests of the model kernels
(importable by name: test/model is on pytest's pythonpath)."""
import numpy as np

N_STATES = 12
# Step scale per coordinate: q_x, q_y [m], alpha [rad], then rates.
X_SCALE = np.array([1e-2, 1e-3, 1.0, 0.1, 0.01, 1.0])
XI_SCALE = X_SCALE[[0, 2, 3, 5]]


def random_states(seed):
    """Random states within the workspace, inputs up to 2.9 kV, small external forces."""
    rng = np.random.default_rng(seed)
    q = np.column_stack([rng.uniform(-9e-3, 7e-3, N_STATES), rng.uniform(-1.2e-3, 0.0, N_STATES),
                         rng.uniform(-0.3, 0.35, N_STATES)])
    qd = rng.normal(0.0, [0.05, 0.005, 2.0], (N_STATES, 3))
    u = rng.uniform(0.0, 2900.0, (N_STATES, 2)) ** 2
    w = rng.normal(0.0, [0.02, 0.02, 1e-3], (N_STATES, 3))
    return np.hstack([q, qd]), u, w


def central_difference(fun, x, n_out, scale, rel_step=2e-6):
    J = np.empty((n_out, x.size))
    a, b = np.empty(n_out), np.empty(n_out)
    for k in range(x.size):
        h = rel_step * scale[k]
        e = np.zeros(x.size)
        e[k] = h
        fun(x + e, a)
        fun(x - e, b)
        J[:, k] = (a - b) / (2 * h)
    return J


def assert_columns_close(exact, approx, rel=1e-6):
    for k in range(exact.shape[1]):
        ref = max(np.abs(exact[:, k]).max(), np.abs(approx[:, k]).max())
        if ref == 0.0:
            continue
        err = np.abs(exact[:, k] - approx[:, k]).max() / ref
        assert err < rel, f'column {k}: relative error {err:.2e}'
