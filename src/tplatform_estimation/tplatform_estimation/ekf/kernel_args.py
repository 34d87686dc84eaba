"""The arguments of the compiled filter kernels, grouped and named.

The kernels (:mod:`tplatform_estimation.ekf.kernels`) take flat positional arrays:
numba passes whole arrays cheaply, but a structure would have to be taken apart
inside compiled code. These classes hold the arrays under names and give them back
in kernel order:

* :class:`FilterSettings`: the read-only arrays of every step (w, S_f, S_h, p, cfg);
* :class:`OnlineMeasurements`: the previous and the new measurement of the online path;
* :class:`AdvanceCall`: ``kernels.advance`` with its argument tuples built once, so
  that the 1 kHz path makes one call without looking up ~40 attributes;
* :class:`OfflineGrid` / :class:`OfflineOutputs`: the inputs and outputs of ``kernels.run``.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import numpy as np

from tplatform_estimation.ekf.constants import INFO_SIZE
from tplatform_estimation.ekf.kernels import FilterWorkspace


@dataclass(frozen=True)
class FilterSettings:
    """Arrays every filter kernel reads and never writes (SI)."""

    w: np.ndarray           # (3,) external generalized force [N, N, N m]: zero, not estimated
    Sf: np.ndarray          # (n,) diagonal of the process noise S_f (21b)
    Sh: np.ndarray          # (m,) diagonal of the measurement noise S_h (23) [m^2]
    p: np.ndarray           # platform parameter vector (PlatformParams.to_array())
    kernel_cfg: np.ndarray  # (CFG_SIZE,) integrator, tolerances, NIS alarm (layout CFG_*)

    def args(self) -> tuple:
        """(w, Sf, Sh, p, kernel_cfg): the order of ``run`` and ``advance``."""
        return (self.w, self.Sf, self.Sh, self.p, self.kernel_cfg)


@dataclass(frozen=True)
class OnlineMeasurements:
    """The measurements the online path interpolates between, and advance's scratch.

    z: l_DE [m] (m,); u: [v_DE1^2, v_DE2^2] [V^2] (2,); mask: 1 valid / 0 invalid (m,).
    """

    z_prev: np.ndarray
    u_prev: np.ndarray
    m_prev: np.ndarray
    z_new: np.ndarray
    u_new: np.ndarray
    m_new: np.ndarray
    u_last: np.ndarray      # u at the last update-grid time [V^2]
    zi: np.ndarray          # scratch: z, mask and u interpolated to a grid time
    mi: np.ndarray
    ui: np.ndarray

    @classmethod
    def allocate(cls, m: int) -> 'OnlineMeasurements':
        return cls(z_prev=np.zeros(m), u_prev=np.zeros(2), m_prev=np.zeros(m),
                   z_new=np.zeros(m), u_new=np.zeros(2), m_new=np.zeros(m),
                   u_last=np.zeros(2), zi=np.zeros(m), mi=np.zeros(m), ui=np.zeros(2))

    def commit(self) -> None:
        """The new measurement becomes the previous one."""
        self.z_prev[:] = self.z_new
        self.u_prev[:] = self.u_new
        self.m_prev[:] = self.m_new


class AdvanceCall:
    """``kernels.advance`` bound to one estimator's arrays (all updated in place).

    ``call(t_prev, t_new)`` [s] takes every update-grid step in (t_prev, t_new] and
    returns (steps, OR of their flags, grid time of the last step [s]). Rebuild
    after any of the arrays is replaced.
    """

    __slots__ = ('_advance', '_head', '_prev', '_tail')

    def __init__(self, advance: Callable, x: np.ndarray, P: np.ndarray, h: float,
                 meas: OnlineMeasurements, settings: FilterSettings, stop_mask: int,
                 ws: FilterWorkspace) -> None:
        self._advance = advance
        # the kernel's order: x, P, h, t_prev, previous measurement, t_new, new
        # measurement, u_last, settings, stop_mask, workspace, interpolation scratch
        self._head = (x, P, h)
        self._prev = (meas.u_prev, meas.z_prev, meas.m_prev)
        self._tail = (meas.u_new, meas.z_new, meas.m_new, meas.u_last, *settings.args(),
                      stop_mask, *ws.arrays(), meas.zi, meas.mi, meas.ui)

    def __call__(self, t_prev: float, t_new: float) -> tuple[int, int, float]:
        return self._advance(*self._head, t_prev, *self._prev, t_new, *self._tail)


@dataclass(frozen=True)
class OfflineGrid:
    """Measurements on the update grid t_k = t_0 + k h, as ``kernels.run`` reads them."""

    t: np.ndarray   # grid times [s] (K,)
    U: np.ndarray   # [v_DE1^2, v_DE2^2] [V^2] (K, 2)
    Z: np.ndarray   # l_DE [m] (K, m)
    M: np.ndarray   # 1 valid / 0 invalid (K, m)

    def inputs(self, end: int | None = None) -> tuple:
        """(U, Z, M), the rows before ``end`` (None: all): the order of ``run``."""
        return (self.U[:end], self.Z[:end], self.M[:end])


@dataclass(frozen=True)
class OfflineOutputs:
    """What ``kernels.run`` writes per grid step k."""

    X: np.ndarray       # model states (K, n)
    P: np.ndarray       # covariances (K, n, n), or (0, n, n) when not kept
    info: np.ndarray    # step report (K, INFO_SIZE), layout INFO_*
    innov: np.ndarray   # innovations z - h(x^-) [m] (K, m), NaN for masked rows

    @classmethod
    def allocate(cls, K: int, n: int, m: int, keep_covariance: bool) -> 'OfflineOutputs':
        return cls(X=np.empty((K, n)), P=np.empty((K if keep_covariance else 0, n, n)),
                   info=np.zeros((K, INFO_SIZE)), innov=np.full((K, m), np.nan))

    def arrays(self, end: int | None = None) -> tuple:
        """(X, P, info, innov), the rows before ``end`` (None: all): the order of ``run``
        (P stays empty when not kept)."""
        return (self.X[:end], self.P[:end] if self.P.shape[0] else self.P,
                self.info[:end], self.innov[:end])
