"""Step 2: kinematic parameters w_j, v_j, a_j, b_j from the camera's q and lengths, eqs. (2)-(3).

For actuator j (sign s_1 = -1, s_2 = +1), with c = b_top / 2 - v_j and e = b_j - l_b - b_top / 2::

    r_x = q_x + cos(alpha) s w_j - sin(alpha) c - s a_j
    r_y = q_y + sin(alpha) s w_j + cos(alpha) c - e
    l_DEj(q) = sqrt(r_x^2 + r_y^2) - 2 l_crj                                    (2)-(3)

The four parameters of actuator j enter only its own length, so each actuator is a separate
nonlinear least-squares problem (4 unknowns, one residual per camera frame), solved with
``scipy.optimize.least_squares`` and the exact Jacobian. As in the paper, l_cr = 0 here
(it is not visible to the camera); :func:`kinematics_given_l_cr` re-solves for a given l_cr,
which step 3 uses so that the kinematic model keeps matching the camera while it varies l_cr.
b_top enters (2) only through b_j - b_top/2 and b_top/2 - v_j, so a change of b_top is
absorbed exactly by shifting b_j and v_j by half of it (:func:`shift_for_b_top`).

Units: m, rad. No rclpy.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np
from scipy.optimize import least_squares
from scipy.interpolate import CubicSpline

from tplatform_core.model.platform_params import PlatformParams

SIGNS = (-1.0, 1.0)
NAMES = ('a', 'b', 'v', 'w')
#: Bounds of a_j, w_j [m] (non-negative, eq. (2) carries the sign) and b_j, v_j [m].
BOUNDS_LOW = np.array([0.0, -0.05, -0.05, 0.0])
BOUNDS_HIGH = np.array([0.05, 0.05, 0.05, 0.05])


def lengths_and_jacobian(theta: np.ndarray, j: int, q: np.ndarray, l_b: float, b_top: float,
                         l_cr: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
    """l_DEj(q) [m] (F,) and d l_DEj / d[a_j, b_j, v_j, w_j] (F, 4) for camera poses q (F, 3)."""
    a, b, v, w = theta
    s = SIGNS[j]
    ca, sa = np.cos(q[:, 2]), np.sin(q[:, 2])
    c = 0.5 * b_top - v
    e = b - l_b - 0.5 * b_top
    rx = q[:, 0] + ca * s * w - sa * c - s * a
    ry = q[:, 1] + sa * s * w + ca * c - e
    dist = np.hypot(rx, ry)
    jac = np.empty((q.shape[0], 4))
    jac[:, 0] = -s * rx / dist
    jac[:, 1] = -ry / dist
    jac[:, 2] = (sa * rx - ca * ry) / dist
    jac[:, 3] = s * (ca * rx + sa * ry) / dist
    return dist - 2.0 * l_cr, jac


@dataclass(frozen=True)
class KinematicFit:
    """Result of step 2: theta[j] = [a_j, b_j, v_j, w_j] [m] at the given l_cr and b_top,
    per-actuator residual RMS / max [m], parameter standard errors [m] (from the Jacobian and
    the residual variance) and the frames used."""

    theta: np.ndarray            # (2, 4)
    l_cr: tuple[float, float]
    b_top: float
    residual_rms: np.ndarray     # (2,)
    max_abs_residual: np.ndarray  # (2,)
    std_error: np.ndarray        # (2, 4)
    frames: int

    def apply(self, params: PlatformParams) -> PlatformParams:
        """``params`` with a, b, v, w (and l_cr, b_top) of this fit."""
        t = self.theta
        return params.replace(a=(t[0, 0], t[1, 0]), b=(t[0, 1], t[1, 1]),
                              v=(t[0, 2], t[1, 2]), w=(t[0, 3], t[1, 3]),
                              l_cr=self.l_cr, b_top=self.b_top)

    def report(self) -> dict[str, Any]:
        out: dict[str, Any] = {}
        for k, name in enumerate(NAMES):
            out[name] = [float(self.theta[0, k]), float(self.theta[1, k])]
            out[f'{name}_std_error'] = [float(self.std_error[0, k]), float(self.std_error[1, k])]
        out['l_cr_assumed'] = [float(x) for x in self.l_cr]
        out['b_top_assumed'] = float(self.b_top)
        out['residual_rms_m'] = [float(x) for x in self.residual_rms]
        out['max_abs_residual_m'] = [float(x) for x in self.max_abs_residual]
        out['frames'] = int(self.frames)
        return out


def _usable(q: np.ndarray, l: np.ndarray) -> np.ndarray:
    return np.all(np.isfinite(q), axis=1) & np.all(np.isfinite(l), axis=1)


def fit_kinematics(q: np.ndarray, l: np.ndarray, start: PlatformParams,
                   l_cr: tuple[float, float] = (0.0, 0.0), b_top: float | None = None,
                   theta0: np.ndarray | None = None) -> KinematicFit:
    """Least squares of (2)-(3) on camera poses q (F, 3) [m, m, rad] and lengths l (F, 2) [m].

    ``start``: parameters the fit starts from (a, b, v, w; l_b and b_top are held);
    ``l_cr`` [m]: held passive lengths (0 in the paper's step 2); ``theta0`` (2, 4) overrides
    the start values. Raises ValueError with fewer than 20 usable frames.
    """
    q = np.asarray(q, dtype=np.float64)
    l = np.asarray(l, dtype=np.float64)
    keep = _usable(q, l)
    if keep.sum() < 20:
        raise ValueError(f'kinematic fit: {int(keep.sum())} usable camera frames, needs 20')
    q, l = q[keep], l[keep]
    bt = start.b_top if b_top is None else float(b_top)
    if theta0 is None:
        theta0 = np.array([[start.a[j], start.b[j], start.v[j], start.w[j]] for j in range(2)])
    theta = np.empty((2, 4))
    rms = np.empty(2)
    mx = np.empty(2)
    se = np.empty((2, 4))
    for j in range(2):
        def res(th, j=j):
            return lengths_and_jacobian(th, j, q, start.l_b, bt, l_cr[j])[0] - l[:, j]

        def jac(th, j=j):
            return lengths_and_jacobian(th, j, q, start.l_b, bt, l_cr[j])[1]

        x0 = np.clip(theta0[j], BOUNDS_LOW + 1e-9, BOUNDS_HIGH - 1e-9)
        sol = least_squares(res, x0, jac=jac, bounds=(BOUNDS_LOW, BOUNDS_HIGH), method='trf',
                            x_scale=np.full(4, 1e-3), xtol=1e-14, ftol=1e-14, gtol=1e-14,
                            max_nfev=200)
        theta[j] = sol.x
        r = sol.fun
        rms[j] = math.sqrt(float(np.mean(r * r)))
        mx[j] = float(np.max(np.abs(r)))
        dof = max(1, r.size - 4)
        try:
            cov = np.linalg.inv(sol.jac.T @ sol.jac) * float(r @ r) / dof
            se[j] = np.sqrt(np.maximum(np.diag(cov), 0.0))
        except np.linalg.LinAlgError:
            se[j] = np.inf
    return KinematicFit(theta, (float(l_cr[0]), float(l_cr[1])), bt, rms, mx, se,
                        int(keep.sum()))


def shift_for_b_top(theta: np.ndarray, b_top_from: float, b_top_to: float) -> np.ndarray:
    """[a, b, v, w] rows giving the same l_DE(q) (2) when b_top changes: b and v move by
    half the change (b - b_top/2 and b_top/2 - v are what (2) sees)."""
    out = np.array(theta, dtype=np.float64, copy=True)
    half = 0.5 * (b_top_to - b_top_from)
    out[..., 1] += half
    out[..., 2] += half
    return out


class KinematicsOfLcr:
    """theta_j(l_crj): the kinematic fit re-solved on a grid of l_cr values per actuator and
    interpolated by cubic splines, so step 3 gets kinematics consistent with the camera for
    any l_cr in [0, l_cr_max] without re-fitting at each objective evaluation."""

    def __init__(self, q: np.ndarray, l: np.ndarray, start: PlatformParams,
                 base: KinematicFit, l_cr_max: float = 6e-3, points: int = 13) -> None:
        self.grid = np.linspace(0.0, l_cr_max, points)
        self.b_top = base.b_top
        table = np.empty((points, 2, 4))
        self.rms = np.empty((points, 2))
        prev = base.theta
        for g, lc in enumerate(self.grid):
            fit = fit_kinematics(q, l, start, (lc, lc), base.b_top, theta0=prev)
            table[g] = fit.theta
            self.rms[g] = fit.residual_rms
            prev = fit.theta
        self._splines = [CubicSpline(self.grid, table[:, j, :], axis=0) for j in range(2)]

    def theta(self, l_cr: tuple[float, float], b_top: float) -> np.ndarray:
        """(2, 4) kinematic parameters for the given l_cr [m] and b_top [m]."""
        th = np.stack([self._splines[j](float(np.clip(l_cr[j], self.grid[0], self.grid[-1])))
                       for j in range(2)])
        # the spline may overshoot a bound the fits respected (a, w >= 0)
        th = np.clip(th, BOUNDS_LOW, BOUNDS_HIGH)
        return shift_for_b_top(th, self.b_top, b_top)
