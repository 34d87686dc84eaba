"""The chained beam constraint model of the plant (tplatform_hw_sim.beam): exact element
derivatives, N = 1 is eq. (6), condensed derivatives, and convergence to the elastica.

References: (a) pure tip moment: the circular arc (closed form); (b) transverse tip force,
PL^2/EI = 2: the extensible elastica by scipy's solve_bvp (inextensible value delta/L =
0.4934, Bisshopp and Drucker 1945); (c) the platform's rest tip poses (tip displacement
controlled): the reaction of the extensible elastica through the same pose. Errors per N are
printed (pytest -s); asserted: they fall with N, and stated bounds at N = 4 and 8.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from scipy.integrate import solve_bvp

from tplatform_core.model import P_INDEX, load_platform, potential_parts
from tplatform_hw_sim import beam_codegen
from tplatform_hw_sim._beam_generated import element_energy, element_vgh
from tplatform_hw_sim.beam import (base_node, bcm_beam, chain_work, condensed_beam,
                                   initial_nodes, tip_node)

ROOT = Path(__file__).resolve().parents[2]
PLANT_FILE = ROOT / 'config' / 'platform' / 'plant_default.yaml'
ELEMENTS = (1, 2, 4, 8)
# rest states at 0 V of plant_default with the single BCM (rest_equilibrium from -20/+25 deg)
REST_POSES = (np.array([0.00906698, -0.00149107, -0.36546753]),
              np.array([-0.01044593, -0.00210857, 0.43829194]))


@pytest.fixture(scope='module')
def plant():
    return load_platform(PLANT_FILE).to_array()


@pytest.fixture(scope='module')
def tip_plant(plant):
    """The plant's beam with b_top = 0: q is the beam tip pose itself."""
    p = plant.copy()
    p[P_INDEX['b_top']] = 0.0
    return p


def _condensed(q, p, n, z=None):
    z = initial_nodes(q, p, n) if z is None else z
    g = np.zeros(3)
    k = np.zeros((3, 3))
    v, ok = condensed_beam(np.asarray(q, dtype=float), p, z, chain_work(n), g, k)
    assert ok
    return v, g, k, z


def test_generated_module_carries_the_stamp_of_the_current_derivation():
    from tplatform_core.model.codegen import stamp_problem
    assert stamp_problem(beam_codegen.GENERATED.read_text(), *beam_codegen.derivation()) is None, (
        '_beam_generated.py is stale or edited; run `python -m tplatform_hw_sim.beam_codegen` '
        'and commit the result')


@pytest.mark.long
def test_generated_module_is_up_to_date():
    assert beam_codegen.generate() == beam_codegen.GENERATED.read_text(), (
        '_beam_generated.py differs from beam_codegen.py; run '
        '`python -m tplatform_hw_sim.beam_codegen` and commit the result')


def test_element_derivatives_match_finite_differences():
    rng = np.random.default_rng(3)
    k = np.array([7.4e-4, 0.0133, 1.9e-9])          # EI, L, I/A of a quarter of the beam
    v1, g, h = np.zeros(1), np.zeros(6), np.zeros((6, 6))
    for _ in range(5):
        a = np.array([0.0, 0.0, 0.0]) + rng.normal(0, [1e-3, 1e-3, 0.3])
        b = a + np.array([-0.004, 0.0125, 0.4]) + rng.normal(0, [1e-3, 1e-4, 0.1])
        ab = np.concatenate([a, b])
        element_vgh(a, b, k, v1, g, h)
        assert v1[0] == pytest.approx(element_energy(a, b, k), rel=1e-13)
        steps = np.array([1e-7, 1e-7, 1e-6, 1e-7, 1e-7, 1e-6])
        g_fd = np.zeros(6)
        h_fd = np.zeros((6, 6))
        gp, gm, hh = np.zeros(6), np.zeros(6), np.zeros((6, 6))
        for i in range(6):
            d = np.zeros(6)
            d[i] = steps[i]
            plus, minus = ab + d, ab - d
            g_fd[i] = (element_energy(plus[:3], plus[3:], k)
                       - element_energy(minus[:3], minus[3:], k)) / (2 * steps[i])
            element_vgh(plus[:3], plus[3:], k, v1, gp, hh)
            element_vgh(minus[:3], minus[3:], k, v1, gm, hh)
            h_fd[:, i] = (gp - gm) / (2 * steps[i])
        assert np.allclose(g, g_fd, rtol=1e-5, atol=1e-6 * np.abs(g).max())
        assert np.allclose(h, h_fd, rtol=1e-5, atol=1e-6 * np.abs(h).max())
        assert np.array_equal(h, h.T)


def test_single_element_is_eq6(plant):
    # V_b of the model (potential_parts), and its q-derivatives taken symbolically from
    # codegen's beam_potential: the chain's N = 1 and bcm_beam must be (6) itself
    import sympy as sp
    from tplatform_core.model import codegen
    s = codegen.make_symbols()
    vb = codegen.beam_potential(s, s.q)
    subs = {s.p[name]: float(plant[i]) for name, i in P_INDEX.items()}
    vb = vb.subs(subs)
    grad = sp.Matrix([vb]).jacobian(s.q)
    hess = grad.jacobian(s.q)
    f_g = sp.lambdify([tuple(s.q)], grad)
    f_h = sp.lambdify([tuple(s.q)], hess)
    out = np.zeros(3)
    for q in REST_POSES + (np.array([0.002, -1e-4, 0.05]),):
        potential_parts(q, plant, out)
        v, g, k, _ = _condensed(q, plant, 1)
        g1, k1 = np.zeros(3), np.zeros((3, 3))
        v1 = bcm_beam(q, plant, chain_work(4), g1, k1)
        assert v == pytest.approx(out[1], rel=1e-12)
        assert v1 == pytest.approx(out[1], rel=1e-12)
        ref_g = np.array(f_g(tuple(q)), dtype=float).ravel()
        ref_k = np.array(f_h(tuple(q)), dtype=float)
        for gg, kk in ((g, k), (g1, k1)):
            assert np.allclose(gg, ref_g, rtol=1e-9, atol=1e-9 * np.abs(ref_g).max())
            assert np.allclose(kk, ref_k, rtol=1e-8, atol=1e-9 * np.abs(ref_k).max())


def test_condensed_derivatives_match_finite_differences(plant):
    for q in REST_POSES:
        v, g, k, z = _condensed(q, plant, 4)
        steps = np.array([1e-7, 1e-7, 1e-6])
        g_fd = np.zeros(3)
        k_fd = np.zeros((3, 3))
        for i in range(3):
            d = np.zeros(3)
            d[i] = steps[i]
            vp, gp, _, _ = _condensed(q + d, plant, 4, z.copy())
            vm, gm, _, _ = _condensed(q - d, plant, 4, z.copy())
            g_fd[i] = (vp - vm) / (2 * steps[i])
            k_fd[:, i] = (gp - gm) / (2 * steps[i])
        assert np.allclose(g, g_fd, rtol=1e-6, atol=1e-7 * np.abs(g).max()), (g, g_fd)
        assert np.allclose(k, k_fd, rtol=1e-5, atol=1e-6 * np.abs(k).max()), (k, k_fd)


# -- convergence to the elastica --------------------------------------------------------------
def _tip_under_load(load, p, n, steps=20):
    """Tip pose q (b_top = 0) where the condensed chain carries the tip load [N, N, N m]:
    Newton on dV/dq = load with the condensed stiffness, halved while the potential
    V - load.q rises, the load applied in ``steps``."""
    q = np.zeros(3)
    z = initial_nodes(q, p, n)
    for s in np.linspace(0.0, 1.0, steps + 1)[1:]:
        f = s * np.asarray(load)
        for _ in range(100):
            v, g, k, z = _condensed(q, p, n, z)
            dq = np.linalg.solve(k, f - g)
            if np.all(np.abs(dq) < [1e-12, 1e-12, 1e-10]):
                break
            lam = 1.0
            while np.abs(dq).max() > 1e-9 and lam > 1e-6:
                vt = _condensed(q + lam * dq, p, n, z.copy())[0]
                if vt - f @ (q + lam * dq) <= v - f @ q:
                    break
                lam *= 0.5
            q = q + lam * dq
        else:
            raise AssertionError('no tip equilibrium')
    return q


def _elastica(p, fx, fy, *, tip_moment=None, tip_pose=None, guess=None):
    """Extensible cantilever elastica from the clamped base, arc length s in [0, l_b]:
    psi' = m/EI, m' = -(x' F_y - y' F_x), (x', y') = (1 + N/EA)(-sin psi, cos psi),
    N = F.(-sin psi, cos psi). Either the tip moment is given (tip load (fx, fy, tip_moment)),
    or the tip pose [m, m, rad] relative to the base (fx, fy the start values of the unknown
    force). Returns the tip pose relative to the base and the tip load (F_x, F_y, m(l_b))."""
    lb, ei, ea = p[P_INDEX['l_b']], p[P_INDEX['E']] * p[P_INDEX['I']], p[P_INDEX['E']] * p[P_INDEX['A']]
    s = np.linspace(0.0, lb, 201)

    def rhs(_s, y, par=None):
        fx_, fy_ = (fx, fy) if par is None else par
        psi, m = y[0], y[1]
        stretch = 1.0 + (-fx_ * np.sin(psi) + fy_ * np.cos(psi)) / ea
        dx, dy = -stretch * np.sin(psi), stretch * np.cos(psi)
        return np.vstack([m / ei, -(dx * fy_ - dy * fx_), dx, dy])

    y0 = np.zeros((4, s.size)) if guess is None else guess(s)
    if tip_pose is None:
        def bc(ya, yb):
            return np.array([ya[0], ya[2], ya[3], yb[1] - tip_moment])
        sol = solve_bvp(rhs, bc, s, y0, tol=1e-10, max_nodes=100000)
        load = np.array([fx, fy, sol.y[1, -1]])
    else:
        def bc(ya, yb, par):
            return np.array([ya[0], ya[2], ya[3], yb[2] - tip_pose[0], yb[3] - tip_pose[1],
                             yb[0] - tip_pose[2]])
        sol = solve_bvp(rhs, bc, s, y0, p=np.array([fx, fy]), tol=1e-10, max_nodes=100000)
        load = np.array([sol.p[0], sol.p[1], sol.y[1, -1]])
    assert sol.success, sol.message
    return np.array([sol.y[2, -1], sol.y[3, -1], sol.y[0, -1]]), load


def _relative_tip(q, p):
    base = np.zeros(3)
    tip = np.zeros(3)
    base_node(p, base)
    tip_node(q, p, tip)
    return tip - base


def test_pure_moment_gives_the_circular_arc(tip_plant):
    p = tip_plant
    lb, ei = p[P_INDEX['l_b']], p[P_INDEX['E']] * p[P_INDEX['I']]
    theta = np.radians(60.0)
    moment = ei * theta / lb
    exact = np.array([-lb * (1 - np.cos(theta)) / theta, lb * np.sin(theta) / theta, theta])
    errors = []
    for n in ELEMENTS:
        tip = _relative_tip(_tip_under_load((0.0, 0.0, moment), p, n), p)
        errors.append(np.abs(tip[:2] - exact[:2]).max() / lb)
        print(f'pure moment, 60 deg arc: N = {n:2d}: tip position error {errors[-1]:.2e} l_b, '
              f'angle error {np.degrees(tip[2] - theta):+.2e} deg')
    assert all(b < a for a, b in zip(errors, errors[1:]))
    assert errors[ELEMENTS.index(4)] < 1e-3
    assert errors[ELEMENTS.index(8)] < 1e-4


def test_transverse_tip_force_converges_to_the_elastica(tip_plant):
    p = tip_plant
    lb, ei = p[P_INDEX['l_b']], p[P_INDEX['E']] * p[P_INDEX['I']]
    force = -2.0 * ei / lb ** 2            # PL^2/EI = 2, pushing the tip towards -x
    ref_tip, _ = _elastica(p, force, 0.0, tip_moment=0.0)
    # the extensible reference next to the classical inextensible value
    assert -ref_tip[0] / lb == pytest.approx(0.4934, abs=2e-4)
    errors = []
    for n in ELEMENTS:
        tip = _relative_tip(_tip_under_load((force, 0.0, 0.0), p, n), p)
        errors.append(np.abs(tip[:2] - ref_tip[:2]).max() / lb)
        print(f'tip force PL^2/EI = 2 (delta = {-ref_tip[0] / lb:.4f} l_b, tip angle '
              f'{np.degrees(ref_tip[2]):.1f} deg): N = {n:2d}: tip position error '
              f'{errors[-1]:.2e} l_b, angle error {np.degrees(tip[2] - ref_tip[2]):+.2e} deg')
    assert all(b < a for a, b in zip(errors, errors[1:]))
    assert errors[ELEMENTS.index(4)] < 3e-3
    assert errors[ELEMENTS.index(8)] < 4e-4


def test_platform_rest_poses_reaction_converges_to_the_elastica(plant, tip_plant):
    # the tip held at the platform's rest poses (tip displacement 10-12 mm, 21-25 deg, about
    # -10 N axially with one element): reaction of the chain against the elastica's
    for q in REST_POSES:
        tip_q = _relative_tip(q, plant) + np.array([0.0, -plant[P_INDEX['l_b']], 0.0])
        rel = _relative_tip(tip_q, tip_plant)
        _, g16, _, z16 = _condensed(tip_q, tip_plant, 16)
        nodes = np.vstack([np.zeros(3), (z16.reshape(-1, 3) - [0, -tip_plant[P_INDEX['l_b']], 0]),
                           rel])
        lb = tip_plant[P_INDEX['l_b']]
        ei = tip_plant[P_INDEX['E']] * tip_plant[P_INDEX['I']]

        def guess(s, nodes=nodes, g16=g16):
            sn = np.linspace(0.0, lb, nodes.shape[0])
            psi = np.interp(s, sn, nodes[:, 2])
            return np.vstack([psi, ei * np.gradient(psi, s), np.interp(s, sn, nodes[:, 0]),
                              np.interp(s, sn, nodes[:, 1])])

        ref_tip, ref_load = _elastica(tip_plant, g16[0], g16[1], tip_pose=rel, guess=guess)
        assert np.allclose(ref_tip, rel, atol=1e-9)
        errors = []
        for n in ELEMENTS:
            _, g, _, _ = _condensed(tip_q, tip_plant, n)
            err = np.abs(g - ref_load)
            errors.append(max(err[0] / abs(ref_load[0]), err[1] / abs(ref_load[1])))
            print(f'tip at ({rel[0] * 1e3:+.2f}, {rel[1] * 1e3:.2f}) mm, '
                  f'{np.degrees(rel[2]):+.1f} deg, elastica load ({ref_load[0]:+.3f} N, '
                  f'{ref_load[1]:+.3f} N, {ref_load[2] * 1e3:+.3f} N mm): N = {n:2d}: '
                  f'({g[0]:+.3f} N, {g[1]:+.3f} N, {g[2] * 1e3:+.3f} N mm), '
                  f'largest force error {errors[-1]:.2%}')
        assert all(b < a for a, b in zip(errors, errors[1:]))
        assert errors[ELEMENTS.index(8)] < 0.01
