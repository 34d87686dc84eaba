"""Energy conservation of the undamped, unforced models; mirror symmetry; SI units."""
import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from tplatform_core import model
from tplatform_core.model import statics

S = np.array([-1.0, 1.0, -1.0])          # mirror about the vertical axis: q_x, alpha change sign


def _undamped(params):
    return params.replace(eta=(0.0, 0.0), d_x=0.0, d_y=0.0, d_alpha=0.0).to_array()


def _start_state(p):
    """Off-equilibrium rest state with q_y at its static value (the stiff vertical mode
    then carries little energy, so the tight reference integration takes seconds)."""
    q = statics.find_equilibria([0.0, 0.0], p)[-1].q.copy()
    q[0] += 1.5e-3
    q[2] -= math.radians(4.0)
    g, H = np.empty(3), np.empty((3, 3))
    for _ in range(30):                      # Newton on dV/dq_y = 0 with q_x, alpha fixed
        model.potential_grad(q, p, g)
        model.potential_hess(q, p, H)
        q[1] -= g[1] / H[1, 1]
    return np.concatenate([q, [0.0, 0.0, 0.3]])


def test_full_model_conserves_energy(plant):
    p = _undamped(plant)
    u, w = np.zeros(2), np.zeros(3)
    out = np.empty(6)

    def rhs(_t, x):
        model.full_f(x, u, w, p, out)
        return out.copy()

    x0 = _start_state(p)
    sol = solve_ivp(rhs, (0.0, 1.0), x0, method='DOP853', rtol=1e-12, atol=1e-15,
                    dense_output=False, t_eval=np.linspace(0.0, 1.0, 201))
    assert sol.success
    energy = np.array([model.full_energy(x, p) for x in sol.y.T])
    kinetic = np.array([0.5 * (plant.m_H * (x[3] ** 2 + x[4] ** 2) + plant.J_H * x[5] ** 2)
                        for x in sol.y.T])
    assert kinetic.max() > 1e-6                      # it really moves: energy is exchanged
    drift = np.abs(energy - energy[0]).max() / abs(energy[0])
    assert drift < 1e-8
    # and relative to the energy that is exchanged between kinetic and potential form
    assert np.abs(energy - energy[0]).max() < 1e-6 * kinetic.max()


def test_reduced_model_conserves_energy(plant):
    p = _undamped(plant)
    u = np.zeros(2)
    out = np.empty(4)

    def rhs(_t, xi):
        model.reduced_f(xi, u, p, out)
        return out.copy()

    x0 = _start_state(p)
    xi0 = x0[[0, 2, 3, 5]]
    sol = solve_ivp(rhs, (0.0, 1.0), xi0, method='DOP853', rtol=1e-12, atol=1e-15,
                    t_eval=np.linspace(0.0, 1.0, 201))
    assert sol.success
    energy = np.array([model.reduced_energy(xi, p) for xi in sol.y.T])
    assert np.abs(energy - energy[0]).max() / abs(energy[0]) < 1e-8


def test_damping_dissipates(plant):
    p = plant.to_array()
    x = _start_state(p)
    D = np.empty((3, 3))
    model.damping_matrix(x[:3], p, D)
    assert np.all(np.linalg.eigvalsh(D) > 0.0)          # (9) is positive definite
    f = np.empty(6)
    model.full_f(x, np.zeros(2), np.zeros(3), p, f)
    g = np.empty(3)
    model.potential_grad(x[:3], p, g)
    power = plant.m_H * (x[3] * f[3] + x[4] * f[4]) + plant.J_H * x[5] * f[5] + g @ x[3:]
    assert power == pytest.approx(-x[3:] @ D @ x[3:], rel=1e-9)   # dE/dt = -qd^T D qd


def test_mirrored_parameters_give_mirrored_equilibria(plant):
    original = statics.find_equilibria([0.0, 0.0], plant.to_array())
    mirrored = statics.find_equilibria([0.0, 0.0], plant.mirrored().to_array())
    assert len(original) == len(mirrored) == 3
    for a, b in zip(original, mirrored[::-1]):
        assert b.q == pytest.approx(S * a.q, abs=1e-9)
        assert a.stable == b.stable
    # with a voltage on DEA 1 of the original = the same voltage on DEA 2 of the mirror
    u = np.array([1800.0 ** 2, 0.0])
    original = statics.find_equilibria(u, plant.to_array())
    mirrored = statics.find_equilibria(u[::-1].copy(), plant.mirrored().to_array())
    assert len(original) == len(mirrored) >= 1
    for a, b in zip(original[::-1], mirrored):
        assert b.q == pytest.approx(S * a.q, abs=1e-9)


def test_mirrored_kernels(plant):
    p, pm = plant.to_array(), plant.mirrored().to_array()
    rng = np.random.default_rng(7)
    for _ in range(5):
        x = np.concatenate([rng.uniform(-5e-3, 5e-3), rng.uniform(-1e-3, 0.0),
                            rng.uniform(-0.3, 0.3), rng.normal(0, [0.05, 0.005, 1.0])], axis=None)
        u = rng.uniform(0, 2900, 2) ** 2
        SS = np.concatenate([S, S])
        l, lm = np.empty(2), np.empty(2)
        model.full_h(x, p, l)
        model.full_h(SS * x, pm, lm)
        assert lm == pytest.approx(l[::-1], rel=1e-13)
        f, fm = np.empty(6), np.empty(6)
        model.full_f(x, u, np.zeros(3), p, f)
        model.full_f(SS * x, u[::-1].copy(), np.zeros(3), pm, fm)
        assert fm == pytest.approx(SS * f, rel=1e-9, abs=1e-9 * np.abs(f).max())


def test_si_units(appendix):
    p = appendix.to_array()
    q = np.zeros(3)
    pts = np.empty((4, 2))
    model.attachment_points(q, p, pts)
    assert pts[0] == pytest.approx([-5.25e-3, 7.02e-3 - 53.32e-3 - 2.5e-3])   # d_1 in metres
    parts = np.empty(3)
    q = np.array([0.0, -1e-3, 0.0])
    model.potential_parts(q, p, parts)
    assert parts[0] == pytest.approx(12e-3 * 9.81 * -1e-3)                   # m_H g q_y in joules
    M = np.empty((3, 3))
    model.mass_matrix(p, M)
    assert np.diag(M) == pytest.approx([12e-3, 12e-3, 2.37e-6])              # kg, kg, kg m^2
    # length homogeneity: every length parameter and q_x, q_y scaled by k scales l_DE by k
    k = 3.0
    lengths = dict(a=appendix.a, b=appendix.b, v=appendix.v, w=appendix.w, l_cr=appendix.l_cr,
                   b_top=appendix.b_top, l_b=appendix.l_b)
    scaled = appendix.replace(**{key: (tuple(k * x for x in val) if isinstance(val, tuple)
                                       else k * val) for key, val in lengths.items()})
    l1, l2 = np.empty(2), np.empty(2)
    q = np.array([2e-3, -0.5e-3, 0.2])
    model.l_DE(q, p, l1)
    model.l_DE(q * np.array([k, k, 1.0]), scaled.to_array(), l2)
    assert l2 == pytest.approx(k * l1, rel=1e-13)
