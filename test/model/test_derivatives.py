"""Exact derivatives of the generated kernels against central finite differences
(relative error < 1e-6 per column) at random states within the workspace, and the
reduced model (13)-(17) against the full model (12) constrained to q_y = q_y(r)."""
import numpy as np
import pytest

from tplatform_core import model

from derivative_support import (XI_SCALE, X_SCALE, assert_columns_close, central_difference,
                                random_states)


def test_full_A_and_C(p):
    xs, us, ws = random_states(1)
    for x, u, w in zip(xs, us, ws):
        A = np.empty((6, 6))
        model.full_A(x, u, w, p, A)
        assert_columns_close(A, central_difference(lambda z, o: model.full_f(z, u, w, p, o), x, 6,
                                                   X_SCALE))
        C = np.empty((2, 6))
        model.full_C(x, p, C)
        assert_columns_close(C, central_difference(lambda z, o: model.full_h(z, p, o), x, 2, X_SCALE))
        assert np.all(C[:, 3:] == 0.0)


def test_reduced_A_and_C(p):
    xs, us, _ = random_states(2)
    for x, u in zip(xs, us):
        xi = x[[0, 2, 3, 5]].copy()
        A = np.empty((4, 4))
        model.reduced_A(xi, u, p, A)
        assert_columns_close(A, central_difference(lambda z, o: model.reduced_f(z, u, p, o), xi, 4,
                                                   XI_SCALE))
        C = np.empty((2, 4))
        model.reduced_C(xi, p, C)
        assert_columns_close(C, central_difference(lambda z, o: model.reduced_h(z, p, o), xi, 2,
                                                   XI_SCALE))


def test_building_block_derivatives(p):
    xs, us, _ = random_states(3)
    for x, u in zip(xs, us):
        q = x[:3].copy()
        J = np.empty((2, 3))
        model.actuation_jacobian(q, p, J)                       # (10) = dl_DE/dq
        assert_columns_close(J, central_difference(lambda z, o: model.l_DE(z, p, o), q, 2,
                                                   X_SCALE[:3]))
        g = np.empty(3)
        model.potential_grad(q, p, g)

        def v_as_vector(z, o):
            o[0] = model.potential(z, p)
        assert_columns_close(g[None, :], central_difference(v_as_vector, q, 1, X_SCALE[:3]))
        H = np.empty((3, 3))
        model.potential_hess(q, p, H)
        assert_columns_close(H, central_difference(lambda z, o: model.potential_grad(z, p, o), q, 3,
                                                   X_SCALE[:3]))
        Hs = np.empty((3, 3))
        model.static_hess(q, u, p, Hs)
        assert_columns_close(Hs, central_difference(lambda z, o: model.static_grad(z, u, p, o), q, 3,
                                                    X_SCALE[:3]))
        # static gradient = grad V - J^T Gamma_e u (the actuation force of (8) is conservative at fixed u)
        gam = np.empty(2)
        model.electrostatic_gain(p, gam)
        gs = np.empty(3)
        model.static_grad(q, u, p, gs)
        assert gs == pytest.approx(g - J.T @ (gam * u), rel=1e-12, abs=1e-12 * np.abs(g).max())
        r = q[[0, 2]].copy()
        Jqr = np.empty((3, 2))
        model.J_qr(r, p, Jqr)                                   # (15) = dq/dr
        assert_columns_close(Jqr, central_difference(lambda z, o: model.q_of_r(z, p, o), r, 3,
                                                     XI_SCALE[:2]))


def test_q_of_r_solves_the_vertical_force_equation(p):
    """(14) is the exact solution of (13): dV_b/dq_y(q(r)) = tau_y."""
    xs, _, _ = random_states(4)
    qr = np.empty(3)
    for x in xs:
        model.q_of_r(x[[0, 2]].copy(), p, qr)
        assert qr[0] == x[0] and qr[2] == x[2]
        assert model.beam_vertical_force(qr, p) == pytest.approx(p[model.P_INDEX['tau_y']], rel=1e-9)


def test_reduced_model_is_the_constrained_full_model(p):
    """Lagrange with q = q(r): J_qr^T (M qdd - F(q, qd)) = 0 with qd = J_qr rd and
    qdd = J_qr rdd + (rd^T Hess(q_y) rd) e_y, where F = M full_f[3:] is the force of (12)."""
    xs, us, _ = random_states(5)
    M = np.empty((3, 3))
    model.mass_matrix(p, M)
    for x, u in zip(xs, us):
        xi = x[[0, 2, 3, 5]].copy()
        r, rd = xi[:2], xi[2:]
        fxi = np.empty(4)
        model.reduced_f(xi, u, p, fxi)
        q = np.empty(3)
        model.q_of_r(r, p, q)
        Jqr = np.empty((3, 2))
        model.J_qr(r, p, Jqr)
        # Hessian of q_y(r) by central differences of J_qr (second derivatives of (14)).
        def dqy_dr(z, o):
            o[:] = _jqr_row(z, p)
        hess_qy = central_difference(dqy_dr, r, 2, XI_SCALE[:2])
        qd = Jqr @ rd
        x_full = np.concatenate([q, qd])
        f_full = np.empty(6)
        model.full_f(x_full, u, np.zeros(3), p, f_full)
        qdd = Jqr @ fxi[2:] + np.array([0.0, rd @ hess_qy @ rd, 0.0])
        residual = Jqr.T @ M @ (qdd - f_full[3:])
        scale = np.abs(Jqr.T @ M @ f_full[3:]).max() + np.abs(Jqr.T @ M @ qdd).max()
        assert np.abs(residual).max() < 1e-6 * scale


def _jqr_row(r, p):
    out = np.empty((3, 2))
    model.J_qr(r, p, out)
    return out[1]
