"""Estimator models: the platform kernels adapted to the EKF kernel signature.

An :class:`EstimatorModel` bundles compiled filter kernels (see
:mod:`tplatform_estimation.ekf.kernels`) with the parameter vector ``p`` and the
map between its own state and the 6-state ``[q; q_dot]`` of eq. (1):

* EKF3 (:func:`ekf3_model`): the full model (12), x = [q; q_dot], identity map.
* EKF2 (:func:`ekf2_model`): the reduced model (17), xi = [q_x, alpha, q_x_dot,
  alpha_dot]; q = q(r) (14)-(15), q_dot = J_qr(r) r_dot, and the covariance
  is mapped with G = blockdiag(J_qr, J_qr). G neglects d(J_qr r_dot)/dr, the
  curvature of q_y(r) times the velocity, which is zero at rest and second
  order in the velocity; PlatformState documents the same map.
* :func:`generic_model`: any njit kernels with the filter signature and an
  identity map (stand-in models in tests).

The platform model (``tplatform_estimation.model``) is imported only when an
EKF2/EKF3 model is built, so this module works without it.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable

import numpy as np
from numba import njit

from tplatform_estimation.ekf.kernels import FilterKernels, build_filter_kernels

#: Plausible upper bound of an actuator length l_DE [m] (the platform's are ~40 mm).
L_DE_MAX = 0.5
#: Entries of [q; q_dot] that the EKF2 state xi holds, in xi order.
EKF2_FULL_INDEX = (0, 2, 3, 5)


@dataclass
class EstimatorModel:
    """A model ready for the filter: kernels, p-vector and the map to [q; q_dot]."""

    name: str
    kernels: FilterKernels
    p: np.ndarray
    #: to_full(x[n], P[n,n], out_x6[6], out_P6[6,6]) for models that are not 6-state;
    #: None: the state already is [q; q_dot] (or the model is generic).
    to_full_kernel: Callable | None = None
    #: Indices of [q; q_dot] held by the state (for x0 / P0 / set_state), or None = all.
    full_index: tuple[int, ...] | None = None
    #: Kinematic inversion z [m] -> state (velocity zero), None when not available.
    kinematic: Callable[[np.ndarray, np.ndarray | None], np.ndarray | None] | None = None
    #: Plausible range of a measurement entry (outside: the row is invalid) [m].
    z_low: float = -np.inf
    z_high: float = np.inf
    #: The raw kernels (f, A, h, C) in the filter signature, for independent re-implementations.
    raw: tuple = ()
    #: Extra objects kept alive (the platform module, parameters).
    extra: dict = field(default_factory=dict)

    @property
    def n(self) -> int:
        return self.kernels.n

    @property
    def m(self) -> int:
        return self.kernels.m

    def state_from_full(self, x6: np.ndarray) -> np.ndarray:
        """The model state for a given [q; q_dot] (EKF2: picks q_x, alpha and their rates)."""
        x6 = np.asarray(x6, dtype=np.float64)
        if self.full_index is None:
            return x6[: self.n].copy() if x6.shape[0] >= self.n else x6.copy()
        return x6[list(self.full_index)].copy()

    def cov_from_full_diag(self, var6: np.ndarray) -> np.ndarray:
        """Diagonal model covariance from the diagonal of the [q; q_dot] covariance."""
        var6 = np.asarray(var6, dtype=np.float64)
        if self.full_index is None:
            return np.diag(var6[: self.n])
        return np.diag(var6[list(self.full_index)])

    def to_full(self, x: np.ndarray, P: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """([q; q_dot], its 6x6 covariance) for the model state (x, P)."""
        if self.to_full_kernel is None:
            return np.array(x, dtype=np.float64), np.array(P, dtype=np.float64)
        x6 = np.empty(6)
        P6 = np.empty((6, 6))
        self.to_full_kernel(x, P, self.p, x6, P6)
        return x6, P6


def generic_model(name: str, f: Callable, A: Callable, h: Callable, C: Callable,
                  n: int, m: int, p: np.ndarray,
                  kinematic: Callable | None = None) -> EstimatorModel:
    """A model from njit kernels with the filter signatures (identity state map)."""
    return EstimatorModel(name=name, kernels=build_filter_kernels(f, A, h, C, n, m),
                          p=np.ascontiguousarray(p, dtype=np.float64), kinematic=kinematic,
                          raw=(f, A, h, C))


# -- the platform models --------------------------------------------------------------
def _platform_module():
    """The platform model package (kernel contract of docs/ARCHITECTURE.md)."""
    from tplatform_estimation import model as platform  # noqa: PLC0415
    missing = [name for name in ('full_f', 'full_A', 'full_h', 'full_C', 'reduced_f',
                                 'reduced_A', 'reduced_h', 'reduced_C', 'q_of_r', 'J_qr',
                                 'load_platform')
               if not hasattr(platform, name)]
    if missing:
        raise ImportError('tplatform_estimation.model does not provide '
                          + ', '.join(missing) + ' (kernel contract, docs/ARCHITECTURE.md)')
    return platform


_CACHE: dict[str, FilterKernels] = {}


def _full_kernels() -> FilterKernels:
    if 'EKF3' not in _CACHE:
        pm = _platform_module()
        _CACHE['EKF3'] = build_filter_kernels(pm.full_f, pm.full_A, pm.full_h, pm.full_C, 6, 2)
        _CACHE['EKF3_raw'] = (pm.full_f, pm.full_A, pm.full_h, pm.full_C)
    return _CACHE['EKF3']


def _reduced_adapters():
    pm = _platform_module()
    reduced_f, reduced_A = pm.reduced_f, pm.reduced_A
    q_of_r, J_qr = pm.q_of_r, pm.J_qr

    @njit(cache=True)
    def f_w(x, u, w, p, out):
        # (17) has no external-force input: w is ignored
        reduced_f(x, u, p, out)

    @njit(cache=True)
    def A_w(x, u, w, p, out):
        reduced_A(x, u, p, out)

    @njit(cache=True)
    def to_full(xi, P, p, x6, P6):
        # q = q(r) (14)-(15), q_dot = J_qr r_dot; P6 = G P G^T, G = blockdiag(J_qr, J_qr)
        r = xi[:2]
        q = x6[:3]
        q_of_r(r, p, q)
        J = np.empty((3, 2))
        J_qr(r, p, J)
        for i in range(3):
            x6[3 + i] = J[i, 0] * xi[2] + J[i, 1] * xi[3]
        G = np.zeros((6, 4))
        for i in range(3):
            for j in range(2):
                G[i, j] = J[i, j]
                G[3 + i, 2 + j] = J[i, j]
        for a in range(6):
            for b in range(6):
                s = 0.0
                for k in range(4):
                    for q2 in range(4):
                        s += G[a, k] * P[k, q2] * G[b, q2]
                P6[a, b] = s

    @njit(cache=True)
    def to_full_many(X, p, out):
        # rows of X [xi] -> rows of out [q; q_dot]
        J = np.empty((3, 2))
        for k in range(X.shape[0]):
            q_of_r(X[k, :2], p, out[k, :3])
            J_qr(X[k, :2], p, J)
            for i in range(3):
                out[k, 3 + i] = J[i, 0] * X[k, 2] + J[i, 1] * X[k, 3]

    return f_w, A_w, to_full, to_full_many


def _reduced_kernels():
    if 'EKF2' not in _CACHE:
        pm = _platform_module()
        f_w, A_w, to_full, to_full_many = _reduced_adapters()
        _CACHE['EKF2'] = build_filter_kernels(f_w, A_w, pm.reduced_h, pm.reduced_C, 4, 2)
        _CACHE['EKF2_to_full'] = to_full
        _CACHE['EKF2_to_full_many'] = to_full_many
        _CACHE['EKF2_raw'] = (f_w, A_w, pm.reduced_h, pm.reduced_C)
    return _CACHE['EKF2'], _CACHE['EKF2_to_full'], _CACHE['EKF2_to_full_many']


def platform_p(platform_file: str, model: str, ekf2_d_y: float = 0.0) -> np.ndarray:
    """The p-vector for ``model`` from a platform file (EKF2: d_y replaced unless negative)."""
    from tplatform_estimation.ekf.config import resolve_platform_file  # noqa: PLC0415
    pm = _platform_module()
    params = pm.load_platform(resolve_platform_file(platform_file))
    if model == 'EKF2' and ekf2_d_y >= 0.0:
        params = params.replace(d_y=float(ekf2_d_y))
    return np.ascontiguousarray(params.to_array(), dtype=np.float64)


def ekf3_model(p: np.ndarray) -> EstimatorModel:
    """EKF3: full model (12), x = [q; q_dot], 6 states, outputs l_DE (3)."""
    from tplatform_estimation.ekf.baselines import KinematicInverter  # noqa: PLC0415
    p = np.ascontiguousarray(p, dtype=np.float64)
    inverter = KinematicInverter(p)
    return EstimatorModel(name='EKF3', kernels=_full_kernels(), p=p,
                          kinematic=lambda z, guess=None: inverter.full_state(z, guess),
                          raw=_CACHE['EKF3_raw'], z_low=0.0, z_high=L_DE_MAX,
                          extra={'inverter': inverter})


def ekf2_model(p: np.ndarray) -> EstimatorModel:
    """EKF2: reduced model (17), xi = [q_x, alpha, q_x_dot, alpha_dot], outputs l_DE(q(r))."""
    from tplatform_estimation.ekf.baselines import KinematicInverter  # noqa: PLC0415
    p = np.ascontiguousarray(p, dtype=np.float64)
    kernels, to_full, to_full_many = _reduced_kernels()
    inverter = KinematicInverter(p)

    def kinematic(z: np.ndarray, guess: np.ndarray | None = None) -> np.ndarray | None:
        g6 = None
        if guess is not None:
            g6 = np.zeros(6)
            g6[list(EKF2_FULL_INDEX)] = guess
        x6 = inverter.full_state(z, g6)
        return None if x6 is None else x6[list(EKF2_FULL_INDEX)].copy()

    return EstimatorModel(name='EKF2', kernels=kernels, p=p, to_full_kernel=to_full,
                          full_index=EKF2_FULL_INDEX, kinematic=kinematic,
                          raw=_CACHE['EKF2_raw'], z_low=0.0, z_high=L_DE_MAX,
                          extra={'inverter': inverter, 'to_full_many': to_full_many})


def build_model(model: str, platform_file: str, ekf2_d_y: float = 0.0) -> EstimatorModel:
    """EKF2 or EKF3 for a platform parameter file."""
    p = platform_p(platform_file, model, ekf2_d_y)
    if model == 'EKF2':
        return ekf2_model(p)
    if model == 'EKF3':
        return ekf3_model(p)
    raise ValueError(f"model {model!r} unknown (known: EKF2, EKF3)")


def full_trajectory(model: EstimatorModel, X: np.ndarray) -> np.ndarray:
    """Rows of [q; q_dot] for rows of model states X (EKF2 mapped by (14)-(15))."""
    X = np.ascontiguousarray(X, dtype=np.float64)
    if model.to_full_kernel is None:
        return X.copy()
    out = np.empty((X.shape[0], 6))
    model.extra['to_full_many'](X, model.p, out)
    return out
