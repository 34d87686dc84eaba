"""Notebook-friendly NumPy API over the compiled kernels (not for hot loops).

    >>> from tplatform_core.model.platform import Platform
    >>> plat = Platform.from_file('config/platform/plant_default.yaml')
    >>> plat.l_DE([0.0, 0.0, 0.0])            # eq. (3), metres
    >>> plat.equilibria(voltages=[0.0, 0.0])   # list of statics.Equilibrium

Every method allocates and returns new arrays and calls exactly one kernel of
``_generated.py``, so there is one implementation of each equation. Units SI:
q [m, m, rad], x = [q, q_dot], xi = [q_x, alpha, q_x_dot, alpha_dot], u = [v_DE1^2,
v_DE2^2] [V^2], voltages [V].
"""
from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from tplatform_core.model import _generated as k
from tplatform_core.model import statics
from tplatform_core.model.platform_params import PlatformParams, load_platform


def _vec(value, n: int, what: str) -> np.ndarray:
    arr = np.ascontiguousarray(value, dtype=np.float64).reshape(-1)
    if arr.size != n:
        raise ValueError(f'{what} must have {n} elements, got {arr.size}')
    return arr


@dataclass(frozen=True)
class Platform:
    """The T-Platform model for one parameter set."""

    params: PlatformParams
    p: np.ndarray = field(init=False, repr=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, 'p', self.params.to_array())

    @classmethod
    def from_file(cls, path: str | Path) -> 'Platform':
        return cls(load_platform(path))

    # -- kinematics (1)-(3), (10) ----------------------------------------------------
    def attachment_points(self, q) -> np.ndarray:
        """Eq. (2): rows d_1, d_2, p_1(q), p_2(q) [m], shape (4, 2)."""
        out = np.empty((4, 2))
        k.attachment_points(_vec(q, 3, 'q'), self.p, out)
        return out

    def l_DE(self, q) -> np.ndarray:
        """Eq. (3): actuator lengths [m]."""
        out = np.empty(2)
        k.l_DE(_vec(q, 3, 'q'), self.p, out)
        return out

    def J(self, q) -> np.ndarray:
        """Eq. (10): J(q) = dl_DE/dq, shape (2, 3)."""
        out = np.empty((2, 3))
        k.actuation_jacobian(_vec(q, 3, 'q'), self.p, out)
        return out

    # -- potential and matrices (4)-(11) ---------------------------------------------
    def V(self, q) -> float:
        """Eq. (5)-(7): potential energy [J]."""
        return float(k.potential(_vec(q, 3, 'q'), self.p))

    def V_parts(self, q) -> np.ndarray:
        """[gravity, beam (6), DEAs (7)] parts of V [J]."""
        out = np.empty(3)
        k.potential_parts(_vec(q, 3, 'q'), self.p, out)
        return out

    def grad_V(self, q) -> np.ndarray:
        """(dV/dq)^T [N, N, N m]."""
        out = np.empty(3)
        k.potential_grad(_vec(q, 3, 'q'), self.p, out)
        return out

    def hess_V(self, q) -> np.ndarray:
        """d^2 V / dq^2, shape (3, 3)."""
        out = np.empty((3, 3))
        k.potential_hess(_vec(q, 3, 'q'), self.p, out)
        return out

    def M(self) -> np.ndarray:
        """Eq. (4): mass matrix."""
        out = np.empty((3, 3))
        k.mass_matrix(self.p, out)
        return out

    def D(self, q) -> np.ndarray:
        """Eq. (9): damping matrix."""
        out = np.empty((3, 3))
        k.damping_matrix(_vec(q, 3, 'q'), self.p, out)
        return out

    def Gamma_e(self) -> np.ndarray:
        """Eq. (11): diag(gamma_e1, gamma_e2) [N/V^2]."""
        out = np.empty(2)
        k.electrostatic_gain(self.p, out)
        return np.diag(out)

    # -- full model (12) ---------------------------------------------------------------
    def f_x(self, x, u, w=(0.0, 0.0, 0.0)) -> np.ndarray:
        out = np.empty(6)
        k.full_f(_vec(x, 6, 'x'), _vec(u, 2, 'u'), _vec(w, 3, 'w'), self.p, out)
        return out

    def A_x(self, x, u, w=(0.0, 0.0, 0.0)) -> np.ndarray:
        out = np.empty((6, 6))
        k.full_A(_vec(x, 6, 'x'), _vec(u, 2, 'u'), _vec(w, 3, 'w'), self.p, out)
        return out

    def h_x(self, x) -> np.ndarray:
        out = np.empty(2)
        k.full_h(_vec(x, 6, 'x'), self.p, out)
        return out

    def C_x(self, x) -> np.ndarray:
        out = np.empty((2, 6))
        k.full_C(_vec(x, 6, 'x'), self.p, out)
        return out

    def energy_x(self, x) -> float:
        return float(k.full_energy(_vec(x, 6, 'x'), self.p))

    # -- reduced model (13)-(17) -------------------------------------------------------
    def q_of_r(self, r) -> np.ndarray:
        """Eq. (14): q(r) [m, m, rad]."""
        out = np.empty(3)
        k.q_of_r(_vec(r, 2, 'r'), self.p, out)
        return out

    def J_qr(self, r) -> np.ndarray:
        """Eq. (15): dq/dr, shape (3, 2)."""
        out = np.empty((3, 2))
        k.J_qr(_vec(r, 2, 'r'), self.p, out)
        return out

    def M_r(self, r) -> np.ndarray:
        out = np.empty((2, 2))
        k.reduced_mass(_vec(r, 2, 'r'), self.p, out)
        return out

    def C_r_rdot(self, xi) -> np.ndarray:
        """Eq. (16): C_r(r, r_dot) r_dot [N, N m]."""
        out = np.empty(2)
        k.reduced_coriolis(_vec(xi, 4, 'xi'), self.p, out)
        return out

    def D_r(self, r) -> np.ndarray:
        out = np.empty((2, 2))
        k.reduced_damping(_vec(r, 2, 'r'), self.p, out)
        return out

    def f_xi(self, xi, u) -> np.ndarray:
        out = np.empty(4)
        k.reduced_f(_vec(xi, 4, 'xi'), _vec(u, 2, 'u'), self.p, out)
        return out

    def A_xi(self, xi, u) -> np.ndarray:
        out = np.empty((4, 4))
        k.reduced_A(_vec(xi, 4, 'xi'), _vec(u, 2, 'u'), self.p, out)
        return out

    def h_xi(self, xi) -> np.ndarray:
        out = np.empty(2)
        k.reduced_h(_vec(xi, 4, 'xi'), self.p, out)
        return out

    def C_xi(self, xi) -> np.ndarray:
        out = np.empty((2, 4))
        k.reduced_C(_vec(xi, 4, 'xi'), self.p, out)
        return out

    def energy_xi(self, xi) -> float:
        return float(k.reduced_energy(_vec(xi, 4, 'xi'), self.p))

    # -- statics -----------------------------------------------------------------------
    def equilibria(self, voltages=(0.0, 0.0)) -> list[statics.Equilibrium]:
        """All equilibria at DEA voltages [V] with their stability."""
        v = _vec(voltages, 2, 'voltages')
        return statics.find_equilibria(v * v, self.p)

    def calibration_sweep(self, **kwargs) -> statics.Sweep:
        """Quasi-static response to the paper's calibration cycle (see statics)."""
        return statics.calibration_sweep(self.p, **kwargs)
