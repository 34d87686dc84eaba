"""The same EKF written on filterpy's ``ExtendedKalmanFilter``: a check and a yardstick.

:class:`FilterpyTwin` keeps its own state. Its prediction is an independent
numpy implementation of (21a)-(21b) with the same integrator (forward Euler
or RK4, same substeps, same linear interpolation of u) calling the model's
njit kernels one by one (``model.functions``); the predicted (x^-, P^-) are
handed to filterpy, whose ``update`` performs (23) in Joseph form (with its explicit inverse of S).
Agreement with :class:`~tplatform_estimation.ekf.estimator.PoseEstimator`
step by step checks the compiled filter; timing it gives the speed-up.
"""
from __future__ import annotations

import numpy as np
from filterpy.kalman import ExtendedKalmanFilter

from tplatform_estimation.ekf.kernels import FilterWorkspace, make_cfg
from tplatform_estimation.ekf.models import EstimatorModel


class FilterpyTwin:
    """EKF on filterpy. ``prediction='numpy'``: the independent numpy prediction
    (integrator 'fwe' or 'rk4'); ``prediction='compiled'``: our compiled prediction
    (any integrator) is supplied and filterpy does only the update."""

    def __init__(self, model: EstimatorModel, Sf, Sh, x0, P0, *, integrator: str = 'rk4',
                 substeps: int = 1, prediction: str = 'numpy') -> None:
        if prediction not in ('numpy', 'compiled'):
            raise ValueError(f"twin prediction {prediction!r}: 'numpy' or 'compiled'")
        if prediction == 'numpy' and integrator not in ('fwe', 'rk4'):
            raise ValueError(f"twin integrator {integrator!r}: only 'fwe' and 'rk4' in numpy")
        self.prediction = prediction
        if model.functions is None:
            raise ValueError(f'model {model.name} carries no model functions for the twin')
        self.model = model
        self.f, self.A, self.h, self.C = model.functions
        self.n, self.m = model.n, model.m
        self.p = model.p
        self.Sf = np.diag(np.asarray(Sf, dtype=np.float64))
        self.R = np.diag(np.asarray(Sh, dtype=np.float64))
        self.integrator = integrator
        self.substeps = int(substeps)
        self.w = np.zeros(3)
        self.kf = ExtendedKalmanFilter(dim_x=self.n, dim_z=self.m)
        self.kf.x = np.array(x0, dtype=np.float64)
        self.kf.P = np.array(P0, dtype=np.float64)
        self.kf.R = self.R.copy()
        if prediction == 'compiled':
            self._ws = FilterWorkspace.allocate(self.n, self.m, 1)
            self._cfg = make_cfg(integrator, substeps=substeps)
            self._sf_diag = np.asarray(Sf, dtype=np.float64).copy()

    @property
    def x(self) -> np.ndarray:
        return self.kf.x

    @property
    def P(self) -> np.ndarray:
        return self.kf.P

    # model evaluations (allocate: this is the slow reference)
    def _deriv(self, x, P, u):
        fx = np.empty(self.n)
        A = np.zeros((self.n, self.n))
        self.f(x, u, self.w, self.p, fx)
        self.A(x, u, self.w, self.p, A)
        return fx, A @ P + P @ A.T + self.Sf

    def _hx(self, x):
        out = np.empty(self.m)
        self.h(np.ascontiguousarray(x, dtype=np.float64), self.p, out)
        return out

    def _H(self, x):
        out = np.zeros((self.m, self.n))
        self.C(np.ascontiguousarray(x, dtype=np.float64), self.p, out)
        return out

    def predict(self, h: float, u0, u1) -> None:
        """Integrate (21a)-(21b) over h [s] with u linear from u0 to u1 [V^2]."""
        if self.prediction == 'compiled':
            x = np.array(self.kf.x, dtype=np.float64)
            P = np.array(self.kf.P, dtype=np.float64)
            ws = self._ws
            self.model.kernels.predict(x, P, h, np.asarray(u0, dtype=np.float64),
                                       np.asarray(u1, dtype=np.float64), self.w, self._sf_diag,
                                       self.p, self._cfg, *ws.predict_arrays())
            self.kf.x = x
            self.kf.P = 0.5 * (P + P.T)
            return
        x = np.array(self.kf.x, dtype=np.float64)
        P = np.array(self.kf.P, dtype=np.float64)
        u0 = np.asarray(u0, dtype=np.float64)
        du = np.asarray(u1, dtype=np.float64) - u0
        hh = h / self.substeps
        for s in range(self.substeps):
            tau = s * hh
            k1x, k1P = self._deriv(x, P, u0 + du * (tau / h))
            if self.integrator == 'fwe':
                x = x + hh * k1x
                P = P + hh * k1P
                continue
            um = u0 + du * ((tau + 0.5 * hh) / h)
            k2x, k2P = self._deriv(x + 0.5 * hh * k1x, P + 0.5 * hh * k1P, um)
            k3x, k3P = self._deriv(x + 0.5 * hh * k2x, P + 0.5 * hh * k2P, um)
            k4x, k4P = self._deriv(x + hh * k3x, P + hh * k3P, u0 + du * ((tau + hh) / h))
            x = x + hh / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x)
            P = P + hh / 6.0 * (k1P + 2.0 * k2P + 2.0 * k3P + k4P)
        self.kf.x = x
        self.kf.P = 0.5 * (P + P.T)

    def update(self, z) -> None:
        """filterpy's EKF update (23), Joseph form."""
        self.kf.update(np.asarray(z, dtype=np.float64), HJacobian=self._H, Hx=self._hx, R=self.R)
        self.kf.P = 0.5 * (self.kf.P + self.kf.P.T)

    def step(self, h: float, u0, u1, z) -> None:
        self.predict(h, u0, u1)
        self.update(z)

    def run(self, h: float, U: np.ndarray, Z: np.ndarray, start: int = 1) -> np.ndarray:
        """Grid loop like the compiled ``run``: rows of states (row 0 = initial)."""
        X = np.empty((U.shape[0], self.n))
        X[start - 1] = self.kf.x
        for k in range(start, U.shape[0]):
            self.step(h, U[k - 1], U[k], Z[k])
            X[k] = self.kf.x
        return X
