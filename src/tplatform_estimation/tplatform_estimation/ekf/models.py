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

The platform model's kernels come from ``tplatform_core.model``; a generic model needs none
of its parameters.
"""
from __future__ import annotations

import importlib
import math
from dataclasses import dataclass, field
from typing import Callable, NamedTuple

import numpy as np

from tplatform_core import model as platform
from tplatform_core.paths import resolve_platform_file
from tplatform_estimation.ekf.ekf2_map import ekf2_to_full, ekf2_to_full_many
from tplatform_estimation.ekf.kernels import (PLATFORM_KERNEL_MODULES, FilterKernels,
                                              build_filter_kernels, platform_kernels)
from tplatform_estimation.ekf.kinematic import KinematicInverter

#: Plausible upper bound of an actuator length l_DE [m] (the platform's are ~40 mm).
L_DE_MAX = 0.5
#: set_state workspace bounds of the platform: |q_x| [m], |q_y| [m], |alpha| [rad].
WORKSPACE_BOUNDS = (0.05, 0.02, math.radians(90.0))
#: Entries of [q; q_dot] that the EKF2 state xi holds, in xi order.
EKF2_FULL_INDEX = (0, 2, 3, 5)


class ModelFunctions(NamedTuple):
    """The model kernels in the filter signature (njit; SI units of the model)."""

    f: Callable   # f(x, u, w, p, out[n]): state derivative, (12) / (17)
    A: Callable   # A(x, u, w, p, out[n, n]): df/dx (22)
    h: Callable   # h(x, p, out[m]): output l_DE [m], (3) with (14)
    C: Callable   # C(x, p, out[m, n]): dh/dx (22)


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
    #: set_state bounds |q_x| [m], |q_y| [m], |alpha| [rad] of the workspace.
    workspace: tuple[float, float, float] = (np.inf, np.inf, np.inf)
    #: The model kernels one by one, for independent re-implementations (filterpy twin,
    #: calibration); None when the model has none.
    functions: ModelFunctions | None = None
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
                  kinematic: Callable | None = None,
                  workspace: tuple[float, float, float] = (np.inf, np.inf, np.inf)
                  ) -> EstimatorModel:
    """A model from njit kernels with the filter signatures (state = the first n entries
    of [q; q_dot])."""
    return EstimatorModel(name=name, kernels=build_filter_kernels(f, A, h, C, n, m),
                          p=np.ascontiguousarray(p, dtype=np.float64), kinematic=kinematic,
                          functions=ModelFunctions(f, A, h, C), workspace=workspace)


# -- the platform models --------------------------------------------------------------
def _platform_module():
    """The platform model package (kernel contract of docs/ARCHITECTURE.md)."""
    missing = [name for name in ('full_f', 'full_A', 'full_h', 'full_C', 'reduced_f',
                                 'reduced_A', 'reduced_h', 'reduced_C', 'q_of_r', 'J_qr',
                                 'load_platform')
               if not hasattr(platform, name)]
    if missing:
        raise ImportError('tplatform_core.model does not provide '
                          + ', '.join(missing) + ' (kernel contract, docs/ARCHITECTURE.md)')
    return platform


def _platform_functions(model: str) -> ModelFunctions:
    """The generated module's model functions (filter signature)."""
    mod = importlib.import_module(PLATFORM_KERNEL_MODULES[model])
    return ModelFunctions(mod.model_f, mod.model_A, mod.model_h, mod.model_C)


def platform_p(platform_file: str, model: str, ekf2_d_y: float = 0.0) -> np.ndarray:
    """The p-vector for ``model`` from a platform file (EKF2: d_y replaced unless negative)."""
    pm = _platform_module()
    params = pm.load_platform(resolve_platform_file(platform_file))
    if model == 'EKF2' and ekf2_d_y >= 0.0:
        params = params.replace(d_y=float(ekf2_d_y))
    return np.ascontiguousarray(params.to_array(), dtype=np.float64)


def ekf3_model(p: np.ndarray) -> EstimatorModel:
    """EKF3: full model (12), x = [q; q_dot], 6 states, outputs l_DE (3)."""
    p = np.ascontiguousarray(p, dtype=np.float64)
    inverter = KinematicInverter(p)
    _platform_module()
    return EstimatorModel(name='EKF3', kernels=platform_kernels('EKF3'), p=p,
                          kinematic=lambda z, guess=None: inverter.full_state(z, guess),
                          functions=_platform_functions('EKF3'), z_low=0.0,
                          z_high=L_DE_MAX, workspace=WORKSPACE_BOUNDS,
                          extra={'inverter': inverter})


def ekf2_model(p: np.ndarray) -> EstimatorModel:
    """EKF2: reduced model (17), xi = [q_x, alpha, q_x_dot, alpha_dot], outputs l_DE(q(r))."""
    p = np.ascontiguousarray(p, dtype=np.float64)
    _platform_module()
    kernels = platform_kernels('EKF2')
    inverter = KinematicInverter(p)

    def kinematic(z: np.ndarray, guess: np.ndarray | None = None) -> np.ndarray | None:
        g6 = None
        if guess is not None:
            g6 = np.zeros(6)
            g6[list(EKF2_FULL_INDEX)] = guess
        x6 = inverter.full_state(z, g6)
        return None if x6 is None else x6[list(EKF2_FULL_INDEX)].copy()

    return EstimatorModel(name='EKF2', kernels=kernels, p=p, to_full_kernel=ekf2_to_full,
                          full_index=EKF2_FULL_INDEX, kinematic=kinematic,
                          functions=_platform_functions('EKF2'), z_low=0.0,
                          z_high=L_DE_MAX, workspace=WORKSPACE_BOUNDS,
                          extra={'inverter': inverter, 'to_full_many': ekf2_to_full_many})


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
