"""The three solve paths of the update (23): one valid row (scalar S), two rows (closed-form
2x2 solve, the platform models) and more rows (Cholesky, m > 2) against a numpy Joseph-form
update after the filter's own prediction, and an indefinite S refused on each path."""
from __future__ import annotations

import numpy as np
import pytest
from numba import njit

from standin_models import OSC_P, osc_A, osc_f
from tplatform_estimation.ekf import kernels as kn

SF = np.array([1e-4, 1e-4, 1e-2, 2e-2])
W0 = np.zeros(3)
C3 = np.array([[1.0, 0.0, 0.0, 0.0], [1.0, 1.0, 0.0, 0.0], [0.0, 0.5, 0.3, 0.0]])


@njit(cache=True)
def osc3_h(x, p, out):
    out[0] = x[0]
    out[1] = x[0] + x[1]
    out[2] = 0.5 * x[1] + 0.3 * x[2]


@njit(cache=True)
def osc3_C(x, p, out):
    out[:, :] = 0.0
    out[0, 0] = 1.0
    out[1, 0] = 1.0
    out[1, 1] = 1.0
    out[2, 1] = 0.5
    out[2, 2] = 0.3


@pytest.fixture(scope='module')
def osc3():
    return kn.build_filter_kernels(osc_f, osc_A, osc3_h, osc3_C, 4, 3)


def numpy_update(x, P, z, sh, rows):
    C = C3[list(rows)]
    R = np.diag(sh[list(rows)])
    S = C @ P @ C.T + R
    K = np.linalg.solve(S, C @ P).T
    nu = z[list(rows)] - C @ x
    IKC = np.eye(4) - K @ C
    return x + K @ nu, IKC @ P @ IKC.T + K @ R @ K.T, float(nu @ np.linalg.solve(S, nu))


@pytest.mark.parametrize('rows', [(1,), (0, 2), (0, 1, 2)])
def test_update_matches_numpy_joseph_form(osc3, rows):
    rng = np.random.default_rng(len(rows))
    x0 = np.array([0.1, -0.05, 0.0, 0.2])
    G = rng.normal(0.0, 0.1, (4, 4))
    P0 = G @ G.T + np.diag([1e-2, 1e-2, 1e-1, 1e-1])   # full, well-conditioned covariance
    sh = np.array([1e-4, 2e-4, 3e-4])
    u = np.array([0.3, -0.2])
    cfg = kn.make_cfg('rk4')
    ws = kn.FilterWorkspace.allocate(4, 3, 10)
    xp, Pp = x0.copy(), P0.copy()
    osc3.predict(xp, Pp, 0.01, u, u, W0, SF, OSC_P, cfg, *ws.predict_arrays())
    Pp = 0.5 * (Pp + Pp.T)
    z = C3 @ xp + rng.normal(0.0, 0.02, 3)
    mask = np.zeros(3)
    mask[list(rows)] = 1.0
    x, P = x0.copy(), P0.copy()
    flags = osc3.step(x, P, 0.01, u, u, W0, z, mask, SF, sh, OSC_P, cfg, *ws.arrays())
    assert flags == (0 if len(rows) == 3 else kn.FLAG_PARTIAL_MEASUREMENT)
    xe, Pe, nis = numpy_update(xp, Pp, z, sh, rows)
    assert ws.info[kn.INFO_ROWS] == len(rows)
    np.testing.assert_allclose(x, xe, rtol=1e-12, atol=1e-15)
    assert np.max(np.abs(P - Pe)) / np.max(np.abs(Pe)) < 1e-12
    np.testing.assert_array_equal(P, P.T)
    assert ws.info[kn.INFO_NIS] == pytest.approx(nis, rel=1e-10)


@pytest.mark.parametrize('rows', [(1,), (0, 2), (0, 1, 2)])
def test_indefinite_innovation_covariance_is_refused_on_every_path(osc3, rows):
    x, P = np.array([0.1, -0.05, 0.0, 0.2]), np.diag([1e-2, 1e-2, 1e-1, 1e-1])
    ws = kn.FilterWorkspace.allocate(4, 3, 10)
    mask = np.zeros(3)
    mask[list(rows)] = 1.0
    cfg = kn.make_cfg('rk4')
    xp, Pp = x.copy(), P.copy()
    osc3.predict(xp, Pp, 0.01, np.zeros(2), np.zeros(2), W0, SF, OSC_P, cfg,
                 *ws.predict_arrays())
    flags = osc3.step(x, P, 0.01, np.zeros(2), np.zeros(2), W0, np.array([0.1, 0.2, 0.0]), mask,
                      SF, np.full(3, -10.0), OSC_P, cfg, *ws.arrays())
    assert flags & kn.FLAG_S_NOT_PD
    assert np.isnan(ws.info[kn.INFO_NIS])
    np.testing.assert_allclose(x, xp, rtol=0, atol=1e-15)   # prediction only, no update
