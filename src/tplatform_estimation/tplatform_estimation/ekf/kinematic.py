"""The purely kinematic estimate of Section V-C (Fig. 6), also the filter's (re)initialisation.

:class:`KinematicInverter`: for each measured l_DE, solve l_DE(q(r)) = z for r = [q_x,
alpha], i.e. the kinematic model (3) with q_y eliminated by the constraint (14), by a
nonlinear solver (``scipy.optimize.fsolve`` as in the paper, or ``least_squares``), started
from the previous estimate or from the truth (Fig. 6 (b) and (a)). Its Jacobian is the
exact reduced output Jacobian (the model's ``reduced_C``).

:class:`QuasiStaticInverter`: the inversion with the full model's own third equation, for
analysis (``benchmarks/offset_sources.py``): (3) with the q_y row of (12)'s statics,
dV/dq_y - (J^T Gamma_e u)_y = 0 (q_y, the beam's stiff direction, in balance for the input
u), exact Jacobians (the statics' Hessian row and the output Jacobian). At rest at an
equilibrium of (12) it returns that equilibrium, where (3) with (14) does not. The filters
do not start from it: with a model that is not the plant the problem is ill-conditioned.
Along the curve of poses with the measured lengths q_y changes by less than 0.1 mm per mm
of q_x, so the tenths of a millimetre by which the identified model's balance q_y is off
the plant's move the solution by millimetres in q_x and degrees in alpha (0.5-3.9 deg off
the camera at the committed bags' first measurement, the rest state 0.9-1.1 deg).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.optimize import fsolve, least_squares
from tplatform_core import model as platform

#: Residual norm [m] above which a kinematic solution counts as failed.
KINEMATIC_RESIDUAL_TOL = 1e-6


@dataclass
class KinematicResult:
    """Purely kinematic estimates of q for a series of measurements."""

    q: np.ndarray        # (N, 3) [m, m, rad]
    success: np.ndarray  # (N,) solver converged and residual below KINEMATIC_RESIDUAL_TOL
    residual: np.ndarray  # (N,) |l_DE(q(r)) - z| [m]


class KinematicInverter:
    """Solve (3) with (14) for q given l_DE (p: platform p-vector)."""

    def __init__(self, p: np.ndarray, solver: str = 'fsolve') -> None:
        if solver not in ('fsolve', 'least_squares'):
            raise ValueError(f"solver {solver!r} unknown (known: fsolve, least_squares)")
        self.p = np.ascontiguousarray(p, dtype=np.float64)
        self.solver = solver
        self._h = platform.reduced_h
        self._C = platform.reduced_C
        self._q_of_r = platform.q_of_r
        self._xi = np.zeros(4)
        self._hout = np.zeros(2)
        self._Cout = np.zeros((2, 4))
        self._qout = np.zeros(3)

    def l_DE(self, r: np.ndarray) -> np.ndarray:
        """l_DE(q(r)) [m] for r = [q_x [m], alpha [rad]]."""
        self._xi[:2] = r
        self._h(self._xi, self.p, self._hout)
        return self._hout.copy()

    def jacobian(self, r: np.ndarray) -> np.ndarray:
        """d l_DE(q(r)) / dr [m/m, m/rad] (2x2)."""
        self._xi[:2] = r
        self._C(self._xi, self.p, self._Cout)
        return self._Cout[:, :2].copy()

    def q_of_r(self, r: np.ndarray) -> np.ndarray:
        """q(r) (14)-(15) [m, m, rad]."""
        self._q_of_r(np.ascontiguousarray(r, dtype=np.float64), self.p, self._qout)
        return self._qout.copy()

    def solve_r(self, z: np.ndarray, r_guess: np.ndarray) -> tuple[np.ndarray, bool, float]:
        """r with l_DE(q(r)) = z [m], from r_guess; returns (r, success, residual [m])."""
        z = np.asarray(z, dtype=np.float64)
        r0 = np.asarray(r_guess, dtype=np.float64)
        if not (np.all(np.isfinite(z)) and np.all(np.isfinite(r0))):
            return np.full(2, np.nan), False, np.inf
        try:
            if self.solver == 'fsolve':
                r, _, ier, _ = fsolve(lambda r: self.l_DE(r) - z, r0, fprime=self.jacobian,
                                      full_output=True, xtol=1e-12)
                ok = ier == 1
            else:
                sol = least_squares(lambda r: self.l_DE(r) - z, r0, jac=self.jacobian,
                                    method='lm', xtol=1e-14, ftol=1e-14)
                r, ok = sol.x, bool(sol.success)
        except (ValueError, FloatingPointError, np.linalg.LinAlgError):
            return np.full(2, np.nan), False, np.inf
        res = float(np.linalg.norm(self.l_DE(r) - z)) if np.all(np.isfinite(r)) else np.inf
        ok = bool(ok and np.isfinite(res) and res < KINEMATIC_RESIDUAL_TOL)
        return np.asarray(r, dtype=np.float64), ok, res

    def full_state(self, z: np.ndarray, guess6: np.ndarray | None = None) -> np.ndarray | None:
        """[q; 0] solving (3), (14) for z [m], started from guess6[[0, 2]]; None if it fails."""
        r0 = np.zeros(2) if guess6 is None else np.asarray(guess6, dtype=np.float64)[[0, 2]]
        r, ok, _ = self.solve_r(z, r0)
        if not ok:
            return None
        x6 = np.zeros(6)
        x6[:3] = self.q_of_r(r)
        return x6

    def run(self, z: np.ndarray, *, start: str = 'previous', q_truth: np.ndarray | None = None,
            r_first: np.ndarray | None = None) -> KinematicResult:
        """Kinematic estimate for every row of z [m] (N, 2).

        start='previous': each solve starts from the previous solution (the first
        from r_first, or q_truth[0], or zeros); start='truth': from q_truth[k]
        (paper Fig. 6 (a)).
        """
        z = np.asarray(z, dtype=np.float64)
        N = z.shape[0]
        if start not in ('previous', 'truth'):
            raise ValueError(f"start {start!r} unknown (known: previous, truth)")
        if start == 'truth' and q_truth is None:
            raise ValueError("start='truth' needs q_truth")
        q = np.full((N, 3), np.nan)
        success = np.zeros(N, dtype=bool)
        residual = np.full(N, np.inf)
        if r_first is not None:
            r_prev = np.asarray(r_first, dtype=np.float64)
        elif q_truth is not None:
            r_prev = np.asarray(q_truth[0], dtype=np.float64)[[0, 2]]
        else:
            r_prev = np.zeros(2)
        for k in range(N):
            r0 = np.asarray(q_truth[k], dtype=np.float64)[[0, 2]] if start == 'truth' else r_prev
            r, ok, res = self.solve_r(z[k], r0)
            residual[k] = res
            success[k] = ok
            if np.all(np.isfinite(r)):
                q[k] = self.q_of_r(r)
                r_prev = r
        return KinematicResult(q=q, success=success, residual=residual)


class QuasiStaticInverter:
    """Solve l_DE(q) = z (3) with q_y in balance, static_grad(q, u)_y = 0 (12), for q
    (p: platform p-vector of the full model)."""

    def __init__(self, p: np.ndarray) -> None:
        self.p = np.ascontiguousarray(p, dtype=np.float64)
        self._x = np.zeros(6)
        self._u = np.zeros(2)
        self._h = np.zeros(2)
        self._C = np.zeros((2, 6))
        self._g = np.zeros(3)
        self._H = np.zeros((3, 3))
        self._z = np.zeros(2)
        self._k_y = 1.0

    def _residual(self, q: np.ndarray) -> np.ndarray:
        """[l_DE(q) - z [m], balance in q_y / k_y [m]] (3,)."""
        self._x[:3] = q
        platform.full_h(self._x, self.p, self._h)
        platform.static_grad(self._x[:3], self._u, self.p, self._g)
        return np.array([self._h[0] - self._z[0], self._h[1] - self._z[1],
                         self._g[1] / self._k_y])

    def _jacobian(self, q: np.ndarray) -> np.ndarray:
        self._x[:3] = q
        platform.full_C(self._x, self.p, self._C)
        platform.static_hess(self._x[:3], self._u, self.p, self._H)
        return np.vstack([self._C[:, :3], self._H[1:2, :] / self._k_y])

    def solve(self, z: np.ndarray, u: np.ndarray, q_guess: np.ndarray
              ) -> tuple[np.ndarray, bool, float]:
        """q [m, m, rad] for lengths z [m] (2,) and input u [V^2] (2,) from q_guess; returns
        (q, success, residual [m]: the norm of the length and scaled balance residuals)."""
        q0 = np.asarray(q_guess, dtype=np.float64)
        if not (np.all(np.isfinite(z)) and np.all(np.isfinite(u)) and np.all(np.isfinite(q0))):
            return np.full(3, np.nan), False, np.inf
        self._z[:] = z
        self._u[:] = u
        platform.static_hess(q0, self._u, self.p, self._H)
        # the balance row in metres: a force over the q_y stiffness at the guess
        self._k_y = abs(self._H[1, 1]) if self._H[1, 1] != 0.0 else 1.0
        try:
            q, _, ier, _ = fsolve(self._residual, q0, fprime=self._jacobian, full_output=True,
                                  xtol=1e-12)
        except (ValueError, FloatingPointError, np.linalg.LinAlgError):
            return np.full(3, np.nan), False, np.inf
        res = float(np.linalg.norm(self._residual(q))) if np.all(np.isfinite(q)) else np.inf
        ok = bool(ier == 1 and np.isfinite(res) and res < KINEMATIC_RESIDUAL_TOL)
        return np.asarray(q, dtype=np.float64), ok, res
