"""Symbolic derivation of the T-Platform model (paper Section III) and kernel code generation.

This module is the single implementation of eqs. (1)-(17). Each equation is one
function below, written with sympy; derivatives (J, the gradient and Hessian of
V, the state Jacobians A and C) are taken symbolically from them, never by hand.
:func:`generate` turns the expressions into common-subexpression-eliminated
scalar code and writes the numba kernels of ``_generated.py`` (committed). The file ends
with a stamp: a digest of the derivation (this module's source, the parameter order, the
sympy version) and of the generated text. The default tests check the stamp (no stale file,
no hand edits) in milliseconds; the long tests regenerate and compare. Regenerate after
editing::

    python -m tplatform_core.model.codegen            # writes model/_generated.py
    python -m tplatform_core.model.codegen --check    # exit 1 if the file is stale

Symbols are SI (see ``platform_params``); every generated kernel reads parameters
from the flat p-vector by the indices of ``platform_params.P_INDEX``.
"""
from __future__ import annotations

import argparse
import hashlib
import sys
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import sympy as sp
from sympy.printing.pycode import PythonCodePrinter

from tplatform_core.model.platform_params import P_NAMES

GENERATED = Path(__file__).with_name('_generated.py')


# -- symbols ---------------------------------------------------------------------------
@dataclass(frozen=True)
class Symbols:
    """All sympy symbols: state, inputs and one per p-vector entry (named as in P_NAMES)."""

    q: sp.Matrix        # (1) generalized coordinates [q_x, q_y, alpha]
    qd: sp.Matrix       # their rates
    u: sp.Matrix        # [v_DE1^2, v_DE2^2]
    w: sp.Matrix        # external generalized force [N, N, N m]
    p: dict[str, sp.Symbol]

    def pair(self, key: str, j: int) -> sp.Symbol:
        return self.p[f'{key}_{j}']


def make_symbols() -> Symbols:
    q = sp.Matrix(sp.symbols('q_x q_y alpha', real=True))
    qd = sp.Matrix(sp.symbols('qd_x qd_y alphad', real=True))
    u = sp.Matrix(sp.symbols('u_1 u_2', real=True))
    w = sp.Matrix(sp.symbols('w_x w_y w_alpha', real=True))
    p = {name: sp.Symbol('p_' + name, real=True) for name in P_NAMES}
    return Symbols(q, qd, u, w, p)


def rotation(alpha: sp.Expr) -> sp.Matrix:
    return sp.Matrix([[sp.cos(alpha), -sp.sin(alpha)], [sp.sin(alpha), sp.cos(alpha)]])


# -- Section III-A: kinematics ---------------------------------------------------------
def attachment_points(s: Symbols, q: sp.Matrix) -> tuple[sp.Matrix, ...]:
    """Eq. (2): lower attachments d_1, d_2 and upper attachments p_1(q), p_2(q) [m]."""
    P = s.p
    qx, qy, al = q
    base_y = -P['l_b'] - P['b_top'] / 2
    d1 = sp.Matrix([-P['a_1'], P['b_1'] + base_y])
    d2 = sp.Matrix([P['a_2'], P['b_2'] + base_y])
    R = rotation(al)
    p1 = sp.Matrix([qx, qy]) + R * sp.Matrix([-P['w_1'], P['b_top'] / 2 - P['v_1']])
    p2 = sp.Matrix([qx, qy]) + R * sp.Matrix([P['w_2'], P['b_top'] / 2 - P['v_2']])
    return d1, d2, p1, p2


def actuator_lengths(s: Symbols, q: sp.Matrix) -> sp.Matrix:
    """Eq. (3): l_DE(q) = [||p_j - d_j|| - 2 l_crj] [m]."""
    d1, d2, p1, p2 = attachment_points(s, q)
    e1, e2 = p1 - d1, p2 - d2
    return sp.Matrix([sp.sqrt(e1.dot(e1)) - 2 * s.p['l_cr_1'],
                      sp.sqrt(e2.dot(e2)) - 2 * s.p['l_cr_2']])


def actuation_jacobian(s: Symbols, q: sp.Matrix, wrt: sp.Matrix) -> sp.Matrix:
    """Eq. (10): J(q) = d l_DE / d q [-, -, m/rad]."""
    return actuator_lengths(s, q).jacobian(wrt)


# -- Section III-B: dynamics -----------------------------------------------------------
BCM_G = sp.Matrix([[12, -6], [-6, 4]])
BCM_P = sp.Matrix([[sp.Rational(6, 5), -sp.Rational(1, 10)], [-sp.Rational(1, 10), sp.Rational(2, 15)]])
BCM_Q = sp.Matrix([[-sp.Rational(1, 700), sp.Rational(1, 1400)],
                   [sp.Rational(1, 1400), -sp.Rational(11, 6300)]])


def beam_coordinates(s: Symbols, q: sp.Matrix) -> tuple[sp.Expr, sp.Matrix]:
    """Eq. (6): normalized beam tip coordinates u_x and nu = [tip deflection, tip angle]."""
    P = s.p
    qx, qy, al = q
    lb, bt = P['l_b'], P['b_top']
    ux = bt / (2 * lb) * (1 - sp.cos(al)) + qy / lb
    nu = sp.Matrix([-bt / (2 * lb) * sp.sin(al) - qx / lb, al])
    return ux, nu


def beam_potential(s: Symbols, q: sp.Matrix) -> sp.Expr:
    """Eq. (6): beam constraint model V_b(q) [J]."""
    P = s.p
    ux, nu = beam_coordinates(s, q)
    quad = lambda K: (nu.T * K * nu)[0, 0]  # noqa: E731
    EI, lb = P['E'] * P['I'], P['l_b']
    return EI / (2 * lb) * (quad(BCM_G) + (ux + quad(BCM_P) / 2) ** 2
                            / (P['I'] / (P['A'] * lb ** 2) - quad(BCM_Q)))


def roll_volume(s: Symbols, j: int) -> sp.Expr:
    """Eq. (7): Omega_j = pi (R_oj^2 - R_ij^2) L_1j [m^3]."""
    return sp.pi * (s.pair('R_o', j) ** 2 - s.pair('R_i', j) ** 2) * s.pair('L_1', j)


def yeoh_potential(s: Symbols, q: sp.Matrix) -> sp.Expr:
    """Eq. (7): V_DE(q) = sum_j sum_h Omega_j C_hj (l^2/L_1^2 + 2 L_1/l - 3)^h [J].

    The appendix's C_jh is read as C_{hj} (order h, actuator j).
    """
    lde = actuator_lengths(s, q)
    total = sp.Integer(0)
    for j in (1, 2):
        L1 = s.pair('L_1', j)
        invariant = lde[j - 1] ** 2 / L1 ** 2 + 2 * L1 / lde[j - 1] - 3
        total += roll_volume(s, j) * sum(s.p[f'C_{h}{j}'] * invariant ** h for h in (1, 2, 3))
    return total


def potential(s: Symbols, q: sp.Matrix) -> sp.Expr:
    """Eq. (5): V(q) = m_H g q_y + V_b(q) + V_DE(q) [J]."""
    return s.p['m_H'] * s.p['g'] * q[1] + beam_potential(s, q) + yeoh_potential(s, q)


def mass_matrix(s: Symbols) -> sp.Matrix:
    """Eq. (4): M = diag(m_H, m_H, J_H) [kg, kg, kg m^2]."""
    return sp.diag(s.p['m_H'], s.p['m_H'], s.p['J_H'])


def damping_matrix(s: Symbols, q: sp.Matrix, wrt: sp.Matrix) -> sp.Matrix:
    """Eq. (9): D(q) = diag(d) + J^T diag(eta_j Omega_j / (L_1j l_DEj)) J.

    Eq. (9)'s "eta_2 Omega_1" is read as eta_2 Omega_2.
    """
    lde = actuator_lengths(s, q)
    J = lde.jacobian(wrt)
    visc = sp.diag(*[s.pair('eta', j) * roll_volume(s, j) / (s.pair('L_1', j) * lde[j - 1])
                     for j in (1, 2)])
    return sp.diag(s.p['d_x'], s.p['d_y'], s.p['d_alpha']) + J.T * visc * J


def electrostatic_gain(s: Symbols) -> sp.Matrix:
    """Eq. (11): Gamma_e = diag(gamma_e1, gamma_e2), gamma_ej = pi (R_o^2 - R_i^2) alpha_e eps0 eps_r / (2 L_3^2) [N/V^2]."""
    return sp.diag(*[sp.pi * (s.pair('R_o', j) ** 2 - s.pair('R_i', j) ** 2) * s.pair('alpha_e', j)
                     * s.p['epsilon_0'] * s.pair('epsilon_r', j) / (2 * s.pair('L_3', j) ** 2)
                     for j in (1, 2)])


def gradient(expr: sp.Expr, wrt: sp.Matrix) -> sp.Matrix:
    return sp.Matrix([expr]).jacobian(wrt).T


def full_rhs(s: Symbols) -> sp.Matrix:
    """Eq. (12): f_x(x, u) with x = [q, q_dot]; w adds an external generalized force."""
    q, qd = s.q, s.qd
    force = (-gradient(potential(s, q), q) - damping_matrix(s, q, q) * qd
             + actuation_jacobian(s, q, q).T * electrostatic_gain(s) * s.u + s.w)
    M = mass_matrix(s)
    return sp.Matrix.vstack(qd, sp.Matrix([force[i] / M[i, i] for i in range(3)]))


def static_potential(s: Symbols) -> sp.Expr:
    """V(q) - sum_j gamma_ej u_j l_DEj(q) [J]: the potential whose minima are the equilibria at constant u."""
    lde = actuator_lengths(s, s.q)
    G = electrostatic_gain(s)
    return potential(s, s.q) - sum(G[j, j] * s.u[j] * lde[j] for j in range(2))


def total_energy(s: Symbols) -> sp.Expr:
    """Eq. (4): kinetic plus potential energy of the full model [J]."""
    return (s.qd.T * mass_matrix(s) * s.qd)[0, 0] / 2 + potential(s, s.q)


# -- Section III-C: reduced model ------------------------------------------------------
def beam_vertical_force(s: Symbols, q: sp.Matrix) -> sp.Expr:
    """Eq. (13): tau_y = d V_b / d q_y [N]."""
    return sp.diff(beam_potential(s, q), q[1])


def q_y_of_r(s: Symbols, qx: sp.Expr, al: sp.Expr) -> sp.Expr:
    """Eq. (14): q_y(q_x, alpha) solving (13) for the constant tau_y [m]."""
    P = s.p
    lb, tau = P['l_b'], P['tau_y']
    _, nu = beam_coordinates(s, sp.Matrix([qx, 0, al]))
    K = lb / 2 * BCM_P + tau * lb ** 3 / (P['E'] * P['I']) * BCM_Q
    return tau * lb / (P['E'] * P['A']) - (nu.T * K * nu)[0, 0] - P['b_top'] / 2 * (1 - sp.cos(al))


@dataclass(frozen=True)
class Reduced:
    """Reduced coordinates r = [q_x, alpha], their rates, and q(r) with q_y an undefined
    function of r; its derivatives are replaced by the symbols of ``qy_symbols``."""

    r: sp.Matrix
    rd: sp.Matrix
    qy: sp.Expr           # q_y(q_x, alpha) as an undefined function
    q_of_r: sp.Matrix     # (14)
    J_qr: sp.Matrix       # (15)


def make_reduced(s: Symbols) -> Reduced:
    qx, al = s.q[0], s.q[2]
    rd = sp.Matrix([s.qd[0], s.qd[2]])
    r = sp.Matrix([qx, al])
    qy = sp.Function('q_y_r', real=True)(qx, al)
    q_of_r = sp.Matrix([qx, qy, al])
    return Reduced(r, rd, qy, q_of_r, q_of_r.jacobian(r))


def reduced_terms(s: Symbols, red: Reduced) -> dict[str, sp.Matrix]:
    """Eq. (16): M_r, C_r r_dot, D_r, (dV/dr)^T and the actuation force of the reduced model."""
    M = mass_matrix(s)
    Jqr = red.J_qr
    Mr = Jqr.T * M * Jqr
    # C_r r_dot = dM_r/dt r_dot - 1/2 d(r_dot^T M_r r_dot)/dr   (definition below (16))
    Mr_dot = sum((sp.diff(Mr, red.r[i]) * red.rd[i] for i in range(2)), sp.zeros(2, 2))
    kinetic2 = (red.rd.T * Mr * red.rd)[0, 0]
    coriolis = Mr_dot * red.rd - gradient(kinetic2, red.r) / 2
    q = red.q_of_r
    # D_r = J_qr^T D(q(r)) J_qr: D(q) is built from J(q) = dl_DE/dq evaluated at q(r).
    Dq = _damping_at(s, q)
    Dr = Jqr.T * Dq * Jqr
    grad_V = gradient(potential(s, q), red.r)          # (dV(q(r))/dr)^T, chain rule through q_y(r)
    Jq = _actuation_jacobian_at(s, q)
    act = Jqr.T * Jq.T * electrostatic_gain(s) * s.u
    return {'M_r': Mr, 'C_r_rd': coriolis, 'D_r': Dr, 'grad_V_r': grad_V, 'actuation': act}


def _placeholder_q(s: Symbols) -> sp.Matrix:
    return sp.Matrix(sp.symbols('qq_x qq_y qq_alpha', real=True))


def _actuation_jacobian_at(s: Symbols, q: sp.Matrix) -> sp.Matrix:
    """J(q) of (10) taken w.r.t. q and then evaluated at q (which may be q(r))."""
    z = _placeholder_q(s)
    return actuation_jacobian(s, z, z).subs(dict(zip(z, q)), simultaneous=True)


def _damping_at(s: Symbols, q: sp.Matrix) -> sp.Matrix:
    """D(q) of (9) with J = dl_DE/dq, evaluated at q (which may be q(r))."""
    z = _placeholder_q(s)
    return damping_matrix(s, z, z).subs(dict(zip(z, q)), simultaneous=True)


def reduced_rhs(s: Symbols, red: Reduced) -> sp.Matrix:
    """Eq. (17): f_xi(xi, u) with xi = [r, r_dot]."""
    t = reduced_terms(s, red)
    Mr = t['M_r']
    force = -t['C_r_rd'] - t['D_r'] * red.rd - t['grad_V_r'] + t['actuation']
    det = Mr[0, 0] * Mr[1, 1] - Mr[0, 1] * Mr[1, 0]
    Minv = sp.Matrix([[Mr[1, 1], -Mr[0, 1]], [-Mr[1, 0], Mr[0, 0]]]) / det
    return sp.Matrix.vstack(red.rd, Minv * force)


def reduced_jacobian_structured(s: Symbols, red: Reduced, xi: sp.Matrix):
    """A = d f_xi / d xi of (17), written as
    d(M_r^-1 F)/dz = M_r^-1 (dF/dz - dM_r/dz M_r^-1 F)
    with M_r^-1 and M_r^-1 F as prelude symbols: the same derivative as
    ``reduced_rhs(...).jacobian(xi)`` (the finite-difference tests check it) without
    differentiating the inverse, so M_r^-1 F is computed once and reused."""
    t = reduced_terms(s, red)
    Mr = t['M_r']
    force = -t['C_r_rd'] - t['D_r'] * red.rd - t['grad_V_r'] + t['actuation']
    det_s, i11, i12, i22, acc1, acc2 = sp.symbols('det_Mr Mri_11 Mri_12 Mri_22 acc_1 acc_2',
                                                  real=True)
    pre = [(det_s, Mr[0, 0] * Mr[1, 1] - Mr[0, 1] * Mr[1, 0]),
           (i11, Mr[1, 1] / det_s), (i12, -Mr[0, 1] / det_s), (i22, Mr[0, 0] / det_s),
           (acc1, i11 * force[0] + i12 * force[1]), (acc2, i12 * force[0] + i22 * force[1])]
    Minv = sp.Matrix([[i11, i12], [i12, i22]])
    acc = sp.Matrix([acc1, acc2])
    dF = force.jacobian(xi)
    cols = [Minv * (dF[:, k] - sp.diff(Mr, xi[k]) * acc) for k in range(4)]
    lower = sp.Matrix.hstack(*cols)
    upper = sp.Matrix([[0, 0, 1, 0], [0, 0, 0, 1]])
    return pre, sp.Matrix.vstack(upper, lower)


def reduced_energy(s: Symbols, red: Reduced) -> sp.Expr:
    t = reduced_terms(s, red)
    return (red.rd.T * t['M_r'] * red.rd)[0, 0] / 2 + potential(s, red.q_of_r)


# -- code generation -------------------------------------------------------------------
class KernelPrinter(PythonCodePrinter):
    """Scalar Python for numba: small integer powers as products, sqrt via math."""

    def _print_Pow(self, expr, rational=False):  # noqa: D401
        base, exp = expr.as_base_exp()
        b = self.parenthesize(base, 100)
        if exp.is_Integer:
            n = int(exp)
            if 0 < n <= 4:
                return '(' + '*'.join([b] * n) + ')'
            if -4 <= n < 0:
                return '(1.0/(' + '*'.join([b] * (-n)) + '))'
        if exp == sp.Rational(1, 2):
            return f'math.sqrt({self._print(base)})'
        if exp == -sp.Rational(1, 2):
            return f'(1.0/math.sqrt({self._print(base)}))'
        if exp == sp.Rational(3, 2):
            return f'({b}*math.sqrt({self._print(base)}))'
        if exp == -sp.Rational(3, 2):
            return f'(1.0/({b}*math.sqrt({self._print(base)})))'
        return f'({b}**{self._print(sp.Float(float(exp)) if not exp.is_Integer else exp)})'

    def _print_Rational(self, expr):
        return repr(float(expr))

    def _print_Integer(self, expr):
        return repr(float(expr))

    def _print_Pi(self, expr):
        return 'math.pi'


@dataclass(frozen=True)
class Input:
    """How a kernel argument is unpacked into the symbols of the expressions."""

    name: str
    symbols: tuple[sp.Symbol, ...]   # symbol for element i of the argument


@dataclass(frozen=True)
class Kernel:
    name: str
    doc: str
    inputs: tuple[Input, ...]
    outputs: sp.Matrix | sp.Expr | tuple[sp.Matrix, ...]  # Matrix -> out, Expr -> returned
    pre: tuple[tuple[sp.Symbol, sp.Expr], ...] = ()   # assignments before the CSE block
    # Several outputs (outputs is a tuple of matrices): one argument per matrix, these names.
    # One CSE runs over all of them, so a subexpression shared by f and A is computed once.
    out_names: tuple[str, ...] = ()
    # numba options of the kernel's @njit (besides cache=True)
    njit_options: str = ''


def _param_input(s: Symbols) -> Input:
    return Input('p', tuple(s.p[name] for name in P_NAMES))


def emit_kernel(kernel: Kernel, printer: KernelPrinter) -> str:
    """The numba source of one kernel: unpacked inputs, one CSE over all outputs."""
    if kernel.out_names:
        is_scalar = False
        out_mats = list(kernel.outputs)
        out_args = list(kernel.out_names)
    else:
        is_scalar = not isinstance(kernel.outputs, sp.MatrixBase)
        out_mats = [] if is_scalar else [kernel.outputs]
        out_args = [] if is_scalar else ['out']
    exprs = [kernel.outputs] if is_scalar else [e for mat in out_mats for e in mat]
    pre = list(kernel.pre)
    # One CSE over the prelude and the outputs so that they share subexpressions.
    replacements, reduced = sp.cse([e for _, e in pre] + exprs, order='canonical',
                                   symbols=sp.numbered_symbols('t'), optimizations='basic')
    pre_exprs, out_exprs = reduced[:len(pre)], reduced[len(pre):]
    free: set[sp.Symbol] = set()
    for e in [e for _, e in replacements] + reduced:
        free |= e.free_symbols
    args = [inp.name for inp in kernel.inputs] + out_args
    options = ', '.join(['cache=True'] + ([kernel.njit_options] if kernel.njit_options else []))
    lines = [f'@njit({options})', f"def {kernel.name}({', '.join(args)}):",
             f'    """{kernel.doc}"""']
    pre_syms = {sym for sym, _ in pre}
    for inp in kernel.inputs:
        for i, sym in enumerate(inp.symbols):
            if sym in free and sym not in pre_syms:
                lines.append(f'    {printer._print(sym)} = {inp.name}[{i}]')
    # Prelude symbols depend only on inputs; they must precede the CSE terms that use them,
    # so each CSE term and prelude assignment is emitted in dependency order.
    pending_pre = list(zip([sym for sym, _ in pre], pre_exprs))
    defined: set[sp.Symbol] = set()
    for inp in kernel.inputs:
        defined |= set(inp.symbols)
    stmts = [(sym, e) for sym, e in replacements]
    emitted: list[tuple[sp.Symbol, sp.Expr]] = []
    queue = stmts + pending_pre
    # Simple topological emission (the lists are short and nearly sorted).
    while queue:
        for k, (sym, e) in enumerate(queue):
            if e.free_symbols - defined - {sym} <= set():
                emitted.append((sym, e))
                defined.add(sym)
                queue.pop(k)
                break
        else:
            missing = {str(x) for _, e in queue for x in e.free_symbols - defined}
            raise RuntimeError(f'{kernel.name}: cannot order assignments, missing {sorted(missing)}')
    for sym, e in emitted:
        lines.append(f'    {printer._print(sym)} = {printer.doprint(e)}')
    if is_scalar:
        lines.append(f'    return {printer.doprint(out_exprs[0])}')
    else:
        start = 0
        for mat, arg in zip(out_mats, out_args):
            rows, cols = mat.shape
            for k, e in enumerate(out_exprs[start:start + rows * cols]):
                i, j = divmod(k, cols)
                idx = f'{i}' if cols == 1 else f'{i}, {j}'
                lines.append(f'    {arg}[{idx}] = {printer.doprint(e)}')
            start += rows * cols
    return '\n'.join(lines) + '\n'


def _zero_safe(m: sp.Matrix) -> sp.Matrix:
    return m.applyfunc(lambda e: sp.Float(0.0) if e == 0 else e)


# numba options of the combined kernels (see full_fA in build_kernels)
COMBINED_NJIT = "error_model='numpy'"


def build_kernels() -> list[Kernel]:
    """Every kernel of ``_generated.py``: name, docstring, inputs, outputs."""
    s = make_symbols()
    q, qd = s.q, s.qd
    x = sp.Matrix.vstack(q, qd)
    P = _param_input(s)
    qin = Input('q', tuple(q))
    xin = Input('x', tuple(x))
    uin = Input('u', tuple(s.u))
    win = Input('w', tuple(s.w))
    kernels: list[Kernel] = []

    d1, d2, p1, p2 = attachment_points(s, q)
    kernels.append(Kernel('attachment_points', 'Eq. (2): rows d_1, d_2, p_1(q), p_2(q) [m]; '
                          'q [m, m, rad], out[4, 2].', (qin, P),
                          sp.Matrix.vstack(d1.T, d2.T, p1.T, p2.T)))
    lde = actuator_lengths(s, q)
    J = lde.jacobian(q)
    kernels.append(Kernel('l_DE', 'Eq. (3): actuator lengths l_DE(q) [m]; q [m, m, rad], out[2].',
                          (qin, P), lde))
    kernels.append(Kernel('actuation_jacobian', 'Eq. (10): J(q) = dl_DE/dq, out[2, 3] '
                          '[-, -, m/rad].', (qin, P), J))
    Vg = s.p['m_H'] * s.p['g'] * q[1]
    Vb = beam_potential(s, q)
    Vde = yeoh_potential(s, q)
    V = potential(s, q)
    kernels.append(Kernel('potential', 'Eq. (5)-(7): V(q) [J]; q [m, m, rad].', (qin, P), V))
    kernels.append(Kernel('potential_parts', 'Eq. (5)-(7): out = [m_H g q_y, V_b(q), V_DE(q)] [J].',
                          (qin, P), sp.Matrix([Vg, Vb, Vde])))
    gradV = gradient(V, q)
    kernels.append(Kernel('potential_grad', '(dV/dq)^T [N, N, N m], out[3].', (qin, P), gradV))
    kernels.append(Kernel('potential_hess', 'd^2V/dq^2, out[3, 3] [N/m, N, N m/rad].',
                          (qin, P), gradV.jacobian(q)))
    kernels.append(Kernel('beam_vertical_force', 'Eq. (13): dV_b/dq_y [N]; q [m, m, rad].',
                          (qin, P), beam_vertical_force(s, q)))
    W = static_potential(s)
    gradW = gradient(W, q)
    kernels.append(Kernel('static_potential', 'V(q) - sum_j gamma_ej u_j l_DEj(q) [J]; '
                          'u = [v_DE1^2, v_DE2^2] [V^2].', (qin, uin, P), W))
    kernels.append(Kernel('static_grad', 'Gradient of static_potential: dV/dq - J^T Gamma_e u '
                          '[N, N, N m], out[3].', (qin, uin, P), gradW))
    kernels.append(Kernel('static_hess', 'Hessian of static_potential (stability), out[3, 3].',
                          (qin, uin, P), gradW.jacobian(q)))
    kernels.append(Kernel('mass_matrix', 'Eq. (4): M = diag(m_H, m_H, J_H), out[3, 3].', (P,),
                          _zero_safe(mass_matrix(s))))
    kernels.append(Kernel('damping_matrix', 'Eq. (9): D(q), out[3, 3] [N s/m, ..., N m s/rad].',
                          (qin, P), damping_matrix(s, q, q)))
    kernels.append(Kernel('electrostatic_gain', 'Eq. (11): [gamma_e1, gamma_e2] [N/V^2], out[2].',
                          (P,), sp.Matrix([electrostatic_gain(s)[0, 0], electrostatic_gain(s)[1, 1]])))
    f = full_rhs(s)
    kernels.append(Kernel('full_f', 'Eq. (12): out = f_x(x, u) + [0; M^-1 w]; x = [q, q_dot] '
                          '(SI), u = [v_DE1^2, v_DE2^2] [V^2], w [N, N, N m], out[6].',
                          (xin, uin, win, P), f))
    A = _zero_safe(f.jacobian(x))
    kernels.append(Kernel('full_A', 'A = df_x/dx (exact), out[6, 6].', (xin, uin, win, P), A))
    kernels.append(Kernel('full_h', 'Eq. (12): y = h_x(x) = l_DE(q) [m], out[2].', (xin, P), lde))
    C = _zero_safe(lde.jacobian(x))
    kernels.append(Kernel('full_C', 'C = dh_x/dx (exact), out[2, 6].', (xin, P), C))
    # f and A (h and C) at the same point in one kernel, for the EKF's integrator stages
    # (update): one CSE over both, the shared subexpressions computed once. Same
    # mathematics as full_f + full_A (full_h + full_C); results agree to rounding.
    # error_model='numpy': a zero divisor (only in a diverged state) gives inf/NaN,
    # which the filter detects and reports (FLAG_NONFINITE), instead of an exception
    # out of the compiled loop; and no zero test per division.
    kernels.append(Kernel('full_fA', 'Eq. (12) f_x(x, u) + [0; M^-1 w] into f_out[6] and '
                          'A = df_x/dx into A_out[6, 6] (arguments as full_f).',
                          (xin, uin, win, P), (f, A), out_names=('f_out', 'A_out'),
                          njit_options=COMBINED_NJIT))
    kernels.append(Kernel('full_hC', 'Eq. (12) y = l_DE(q) [m] into h_out[2] and C = dh_x/dx '
                          'into C_out[2, 6].', (xin, P), (lde, C), out_names=('h_out', 'C_out'),
                          njit_options=COMBINED_NJIT))
    kernels.append(Kernel('full_energy', 'Eq. (4): 1/2 q_dot^T M q_dot + V(q) [J].', (xin, P),
                          total_energy(s)))

    # Reduced model: q_y(r) is an undefined function in the derivation; its value and
    # partial derivatives (up to order 3) are computed first from (14) and substituted.
    red = make_reduced(s)
    rin = Input('r', (q[0], q[2]))
    xiin = Input('xi', (q[0], q[2], qd[0], qd[2]))
    xi = sp.Matrix([q[0], q[2], qd[0], qd[2]])
    qy_expr = q_y_of_r(s, q[0], q[2])
    qy_pre, qy_subs = _qy_prelude(red, qy_expr, order=3)

    def sub(e):
        # Map every derivative of the undefined q_y(r) by its derivative counts, so that
        # the order in which sympy lists the variables of a mixed derivative is irrelevant.
        mapping = {}
        for d in e.atoms(sp.Derivative):
            if d.expr == red.qy:
                counts = dict(d.variable_count)
                mapping[d] = qy_subs[(counts.get(q[0], 0), counts.get(q[2], 0))]
        e = e.xreplace(mapping).xreplace({red.qy: qy_subs[(0, 0)]})
        if e.has(red.qy.func) or e.has(sp.Derivative):
            raise RuntimeError(f'q_y(r) left unsubstituted in {e}')
        return e

    def with_qy(m):
        m = m.applyfunc(sub) if isinstance(m, sp.MatrixBase) else sub(m)
        return m

    def needed(e_list):
        syms = set()
        for e in e_list:
            syms |= e.free_symbols
        return tuple((sym, e) for sym, e in qy_pre if sym in syms)

    def kern(name, doc, inputs, outputs_fn, extra_pre=(), out_names=(), njit_options=''):
        out = outputs_fn()
        out = tuple(with_qy(o) for o in out) if out_names else with_qy(out)
        extra = tuple((sym, sub(e)) for sym, e in extra_pre)
        if out_names:
            flat = [e for o in out for e in o]
        else:
            flat = [out] if not isinstance(out, sp.MatrixBase) else list(out)
        # q_y(r) and its derivatives first (they depend on r only), then the extra prelude.
        kernels.append(Kernel(name, doc, inputs, out,
                              needed(flat + [e for _, e in extra]) + extra, out_names,
                              njit_options))

    kern('q_of_r', 'Eq. (14)-(15): q(r) = [q_x, q_y(q_x, alpha), alpha] [m, m, rad]; '
         'r = [q_x, alpha], out[3].', (rin, P), lambda: red.q_of_r)
    kern('J_qr', 'Eq. (15): J_qr(r) = dq/dr, out[3, 2].', (rin, P), lambda: _zero_safe(red.J_qr))
    terms = reduced_terms(s, red)
    kern('reduced_mass', 'Eq. (16): M_r(r) = J_qr^T M J_qr, out[2, 2].', (rin, P),
         lambda: terms['M_r'])
    kern('reduced_coriolis', 'Eq. (16): C_r(r, r_dot) r_dot [N, N m], out[2].', (xiin, P),
         lambda: terms['C_r_rd'])
    kern('reduced_damping', 'Eq. (16): D_r(r) = J_qr^T D(q(r)) J_qr, out[2, 2].', (rin, P),
         lambda: terms['D_r'])
    fxi = reduced_rhs(s, red)
    kern('reduced_f', 'Eq. (17): out = f_xi(xi, u); xi = [q_x, alpha, q_x_dot, alpha_dot] '
         '(SI), u = [v_DE1^2, v_DE2^2] [V^2], out[4].', (xiin, uin, P), lambda: fxi)
    A_pre, A_xi = reduced_jacobian_structured(s, red, xi)
    kern('reduced_A', 'A = df_xi/dxi (exact), out[4, 4].', (xiin, uin, P),
         lambda: _zero_safe(A_xi), extra_pre=A_pre)
    lde_r = _lde_at(s, red.q_of_r)
    kern('reduced_h', 'Eq. (17): zeta = h_xi(xi) = l_DE(q(r)) [m], out[2].', (xiin, P),
         lambda: lde_r)
    kern('reduced_C', 'C = dh_xi/dxi (exact), out[2, 4].', (xiin, P),
         lambda: _zero_safe(lde_r.jacobian(xi)))
    # f and A (h and C) at the same point, one CSE: f's accelerations are the prelude's
    # M_r^-1 F that A needs anyway (reduced_jacobian_structured). Same mathematics as
    # reduced_f + reduced_A (reduced_h + reduced_C); results agree to rounding.
    acc_syms = [sym for sym, _ in A_pre if sym.name in ('acc_1', 'acc_2')]
    f_structured = sp.Matrix.vstack(sp.Matrix([qd[0], qd[2]]), sp.Matrix(acc_syms))
    kern('reduced_fA', 'Eq. (17) f_xi(xi, u) into f_out[4] and A = df_xi/dxi into '
         'A_out[4, 4] (arguments as reduced_f).', (xiin, uin, P),
         lambda: (f_structured, _zero_safe(A_xi)), extra_pre=A_pre,
         out_names=('f_out', 'A_out'), njit_options=COMBINED_NJIT)
    kern('reduced_hC', 'Eq. (17) zeta = l_DE(q(r)) [m] into h_out[2] and C = dh_xi/dxi into '
         'C_out[2, 4].', (xiin, P), lambda: (lde_r, _zero_safe(lde_r.jacobian(xi))),
         out_names=('h_out', 'C_out'), njit_options=COMBINED_NJIT)
    kern('reduced_energy', '1/2 r_dot^T M_r r_dot + V(q(r)) [J].', (xiin, P),
         lambda: reduced_energy(s, red))
    return kernels


def _lde_at(s: Symbols, q: sp.Matrix) -> sp.Matrix:
    z = _placeholder_q(s)
    return actuator_lengths(s, z).subs(dict(zip(z, q)), simultaneous=True)


def _qy_prelude(red: Reduced, qy_expr: sp.Expr, order: int):
    """Symbols for q_y(r) and its partial derivatives up to ``order``, with their expressions.

    Returns the prelude assignments (lowest order first) and the map from the
    derivative counts (in q_x, in alpha) to those symbols.
    """
    qx, al = red.r
    pre: list[tuple[sp.Symbol, sp.Expr]] = []
    subs: dict[tuple[int, int], sp.Symbol] = {}
    for n in range(order + 1):
        for k in range(n, -1, -1):      # k derivatives in q_x, n - k in alpha
            sym = sp.Symbol('qy' + ('_' if n else '') + 'x' * k + 'a' * (n - k), real=True)
            spec = [(v, c) for v, c in ((qx, k), (al, n - k)) if c]
            expr = sp.diff(qy_expr, *spec) if spec else qy_expr
            subs[(k, n - k)] = sym
            pre.append((sym, expr))
    return pre, subs


HEADER = '''"""GENERATED by tplatform_core.model.codegen (sympy {sympy}) -- do not edit by hand.

Numba kernels of the T-Platform model, eqs. (1)-(17) of the paper, derived
symbolically in ``codegen.py``. Arguments and units are documented there and in
docs/ARCHITECTURE.md ("Model kernel contract"); p is ``PlatformParams.to_array()``.
"""
import math

from numba import njit

'''


def derivation() -> tuple[list[Path], list[str]]:
    """What ``_generated.py`` is a function of: this module's source and the parameter order."""
    return [Path(__file__)], [' '.join(P_NAMES)]


def generate() -> str:
    """The full text of ``_generated.py``."""
    return generated_text(HEADER, build_kernels(), *derivation())


STAMP_PREFIX = '# derivation digest '


def derivation_digest(sources: Sequence[Path], facts: Sequence[str] = ()) -> str:
    """sha256 (16 hex digits) of the derivation's source files, other ``facts`` it depends on
    and the sympy version: a generated text is a function of these alone."""
    digest = hashlib.sha256(sp.__version__.encode())
    for path in sources:
        digest.update(Path(path).read_bytes())
    for fact in facts:
        digest.update(fact.encode())
    return digest.hexdigest()[:16]


def text_digest(text: str) -> str:
    """sha256 (16 hex digits) of a generated text without its stamp."""
    return hashlib.sha256(text.encode()).hexdigest()[:16]


def generated_text(header: str, kernels: list[Kernel], sources: Sequence[Path],
                   facts: Sequence[str] = ()) -> str:
    """A generated kernel module: ``header`` (with ``{sympy}``), the kernels' source and the
    stamp of :func:`derivation_digest` of ``sources`` and ``facts`` and of the text."""
    printer = KernelPrinter({'fully_qualified_modules': True, 'standard': 'python3'})
    # The sympy version is part of the text: another version may order the common
    # subexpressions differently, and the up-to-date test then says so.
    parts = [header.format(sympy=sp.__version__)]
    for kernel in kernels:
        parts.append('\n' + emit_kernel(kernel, printer))
    text = ''.join(parts)
    return (f'{text}\n{STAMP_PREFIX}{derivation_digest(sources, facts)}, '
            f'text {text_digest(text)}\n')


def stamp_problem(committed: str, sources: Sequence[Path], facts: Sequence[str] = ()) -> str | None:
    """Why ``committed`` is not what the derivation in ``sources``/``facts`` generates, judged by
    its stamp (None if it is): stale (the derivation or sympy changed since) or edited by hand."""
    text, sep, stamp = committed.rstrip('\n').rpartition('\n' + STAMP_PREFIX)
    if not sep:
        return 'it has no derivation stamp'
    derivation_part, _, text_part = stamp.partition(', text ')
    if text_part != text_digest(text):
        return 'it was edited by hand after generation'
    if derivation_part != derivation_digest(sources, facts):
        return 'the derivation (or sympy) changed after it was generated'
    return None


def generator_main(argv: list[str] | None, *, generate_text, default_out: Path, module: str,
                   what: str) -> int:
    """The command line of a kernel generator ``module``: write ``default_out`` (or --out) from
    ``generate_text()``, or with --check exit 1 if the committed file differs."""
    parser = argparse.ArgumentParser(description=f'Regenerate {what}.',
                                     epilog=f'example: python -m {module} --check')
    parser.add_argument('--check', action='store_true',
                        help='do not write; exit 1 if the committed file differs')
    parser.add_argument('--out', type=Path, default=default_out, help='output file')
    args = parser.parse_args(argv)
    text = generate_text()
    if args.check:
        current = args.out.read_text() if args.out.exists() else ''
        if current != text:
            print(f'{args.out} is stale: run python -m {module}')
            return 1
        print(f'{args.out} is up to date')
        return 0
    args.out.write_text(text)
    print(f'wrote {args.out}')
    return 0


def main(argv: list[str] | None = None) -> int:
    return generator_main(argv, generate_text=generate, default_out=GENERATED,
                          module='tplatform_core.model.codegen',
                          what='the T-Platform model kernels (model/_generated.py)')


if __name__ == '__main__':
    sys.exit(main())
