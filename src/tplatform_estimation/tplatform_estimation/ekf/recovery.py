"""Re-initialisation of the filter state: at the first measurement and after a divergence.

One rule for the online and the offline path (:func:`reinitialise`), tried in order:

1. ``kinematic``: the purely kinematic inversion of the current measurement, (3) with
   (14), velocity zero, covariance P0 (only with both lengths valid);
2. ``last_good``: the last state that passed the health checks, with its covariance;
3. ``x0``: the configured initial state with P0.

The paths differ only in where the last good state comes from, which the caller passes:
online :meth:`LastGoodTracker.state`, the tracker fed after every healthy step; offline
:func:`last_good_on_grid`, a search back through the filtered trajectory.

The start (:func:`kinematic_start`, at the first measurement valid in every row, online
and offline alike) takes the guess of the inversion and its fallback from
:func:`rest_state`: the platform is at rest at a stable equilibrium of the model's statics
for the input it has, and of the branches the lengths pick one. The inversion (3) with
(14) has other roots, and from a guess on the other branch (x0) it fails or lands on one.

After an input gap the online filter restarts at that rest state itself, EKF2 included,
at the first input valid in both rows (:meth:`PoseEstimator._recover`): the platform may
have changed branch while nothing was heard, and from the state held before the gap the
inversion can land on such a root, which fits the lengths exactly and which the filter
then keeps. Even on the right branch
the inversion is ill-conditioned where the model is not the plant (the kinematic module
says by how much): from its answer, at rest with P0, the calibrated EKF2 on plant_default
can swing by a centimetre about an error of 2-3 deg and 5 mm until the next snap-through
(8 s in a live run), where from the rest state it settles within a second.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Callable

import numpy as np

from tplatform_core.model import l_DE
from tplatform_core.model.statics import find_equilibria
from tplatform_estimation.ekf import constants as kc
from tplatform_estimation.ekf.models import EstimatorModel


@dataclass
class RecoveryEvent:
    """A re-initialisation: when, why and from what."""

    t: float
    reason: str
    source: str  # 'kinematic', 'rest state', 'last_good' or 'x0'
    index: int = -1  # grid index (offline runs)


@dataclass(frozen=True)
class FallbackState:
    """A state to restart from: model state x (n,) and its covariance P (n, n), SI."""

    x: np.ndarray
    P: np.ndarray


#: Where the last good state comes from: called at most once per re-initialisation.
LastGood = Callable[[], 'FallbackState | None']


def rest_state(model: EstimatorModel, z: np.ndarray, u: np.ndarray) -> np.ndarray | None:
    """The model state [SI] at rest at the stable equilibrium of the statics for input u
    [V^2] (2,) whose lengths l_DE are nearest z [m] (m,) (squared distance); None if the
    statics find no stable equilibrium (or fail) at u, and for a model that is not the
    platform's (EKF2, EKF3), whose p-vector the statics cannot read."""
    if model.name not in ('EKF2', 'EKF3'):
        return None
    try:
        stable = [e.q for e in find_equilibria(u, model.p) if e.stable]
    except (RuntimeError, ValueError, ArithmeticError):
        return None
    if not stable:
        return None
    out = np.empty(2)

    def distance(q: np.ndarray) -> float:
        l_DE(q, model.p, out)
        return float(np.sum((out - z) ** 2))

    x6 = np.zeros(6)
    x6[:3] = min(stable, key=distance)
    return model.state_from_full(x6)


def reinitialise(x: np.ndarray, P: np.ndarray, *, model: EstimatorModel, kinematic: bool,
                 z: np.ndarray, mask: np.ndarray, guess: np.ndarray, last_good: LastGood,
                 x0: np.ndarray, P0: np.ndarray) -> str:
    """Overwrite (x, P) in place with the first usable source; returns its name.

    ``kinematic``: try the inversion of z [m] (m,) first; it needs every row of
    ``mask`` (1 valid / 0 invalid) and starts from ``guess`` (model state; x0 when
    not finite). ``last_good``: asked for the fallback before x0 only when the
    inversion is not used. The start is :func:`kinematic_start`.
    """
    if kinematic and model.kinematic is not None and np.all(mask > 0.5):
        start = guess if np.all(np.isfinite(guess)) else x0
        xk = model.kinematic(z.copy(), start.copy())
        if xk is not None and np.all(np.isfinite(xk)):
            x[:] = xk
            P[:, :] = P0
            return 'kinematic'
    fallback = last_good()
    if fallback is not None:
        x[:] = fallback.x
        P[:, :] = fallback.P
        return 'last_good'
    x[:] = x0
    P[:, :] = P0
    return 'x0'


def kinematic_start(x: np.ndarray, P: np.ndarray, *, model: EstimatorModel, z: np.ndarray,
                    mask: np.ndarray, u: np.ndarray, x0: np.ndarray, P0: np.ndarray,
                    otherwise: FallbackState | None) -> str:
    """Overwrite (x, P) in place with the start from the measurement z [m] (m,), ``mask``
    and input u [V^2] (2,): the inversion guessed at :func:`rest_state`, else that rest
    state with P0, else ``otherwise`` (None: x0 with P0); returns the source's name
    ('kinematic', 'rest state', 'the state so far' or 'x0').

    A model whose state holds q_y (EKF3) starts at the rest state itself: two lengths do
    not fix three coordinates, and the inversion's third equation, (14), is EKF2's
    constraint, not EKF3's statics; where the two differ in q_y, the lengths, which barely
    see alpha, put the inverted alpha far off (14 deg on plant_default.yaml at 0 V).
    Its first updates move the rest state to the lengths, weighed by P0 and R."""
    rest = rest_state(model, z, u)
    if rest is not None and (model.full_index is None or 1 in model.full_index):
        x[:] = rest
        P[:, :] = P0
        return 'rest state'
    fallback = otherwise if rest is None else FallbackState(rest, P0)
    source = reinitialise(x, P, model=model, kinematic=True, z=z, mask=mask,
                          guess=x0 if rest is None else rest,
                          last_good=lambda: fallback, x0=x0, P0=P0)
    if source == 'last_good':
        return 'rest state' if rest is not None else 'the state so far'
    return source


def first_complete(mask: np.ndarray) -> int:
    """Index of the first row of ``mask`` (K, m) valid in every column (1 valid / 0
    invalid); -1 if none is."""
    rows = np.flatnonzero(np.all(np.asarray(mask) > 0.5, axis=1))
    return int(rows[0]) if rows.size else -1


class LastGoodTracker:
    """Online source of the last good state.

    Two stages: a healthy state becomes "last good" only after ``interval`` [s] as
    candidate, so a divergence that is just starting does not poison the fallback.
    """

    def __init__(self, n: int) -> None:
        self._cand_x = np.zeros(n)
        self._cand_P = np.zeros((n, n))
        self._good_x = np.zeros(n)
        self._good_P = np.zeros((n, n))
        self.clear()

    def clear(self) -> None:
        """Forget both stages (estimator reset)."""
        self._has_cand = False
        self._has_good = False
        self._cand_t = -math.inf

    def restart(self) -> None:
        """Drop the candidate; the next healthy state is the new candidate (after a
        re-initialisation: the states before it are not its history)."""
        self._has_cand = False
        self._cand_t = -math.inf

    def drop_candidate(self) -> None:
        """Drop the candidate but keep its timing (state set from outside)."""
        self._has_cand = False

    def observe(self, t: float, x: np.ndarray, P: np.ndarray, interval: float,
                nis_alarm_running: bool) -> None:
        """After a healthy step at time t [s]: promote / take the candidate every
        ``interval`` [s]; nothing while the NIS is above the alarm level."""
        if nis_alarm_running:
            return
        if t - self._cand_t >= interval:
            if self._has_cand:
                self._good_x[:] = self._cand_x
                self._good_P[:, :] = self._cand_P
                self._has_good = True
            self._cand_x[:] = x
            self._cand_P[:, :] = P
            self._cand_t = t
            self._has_cand = True

    def arrays(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """(candidate x, candidate P, last good x, last good P): the arrays the compiled
        whole-run loop (``run_measurements``) updates in place."""
        return self._cand_x, self._cand_P, self._good_x, self._good_P

    def pack(self, state: np.ndarray) -> None:
        """The tracker's scalars into the loop's state vector (layout ekf.constants.STATE_*)."""
        state[kc.STATE_HAS_CAND] = 1.0 if self._has_cand else 0.0
        state[kc.STATE_HAS_GOOD] = 1.0 if self._has_good else 0.0
        state[kc.STATE_CAND_T] = self._cand_t

    def unpack(self, state: np.ndarray) -> None:
        """The tracker's scalars back from the loop's state vector."""
        self._has_cand = bool(state[kc.STATE_HAS_CAND] > 0.5)
        self._has_good = bool(state[kc.STATE_HAS_GOOD] > 0.5)
        self._cand_t = float(state[kc.STATE_CAND_T])

    def state(self) -> FallbackState | None:
        """The last good state (views of the tracker's arrays), None before the first."""
        return FallbackState(self._good_x, self._good_P) if self._has_good else None


def last_good_on_grid(X: np.ndarray, P: np.ndarray, info: np.ndarray, k: int, lag: int,
                      P0: np.ndarray) -> FallbackState | None:
    """Offline source of the last good state before grid step k.

    Rows k - lag, k - 2 lag, ... (lag = last_good_interval in grid steps, as the
    online candidate stage) of the filtered states X (K, n) with step flags in
    ``info`` (K, INFO_SIZE); the first finite row without fatal flags. Its
    covariance is P[j] when the run keeps covariances (P has K rows), else P0.
    """
    j = k - lag
    while j >= 0:
        flags = int(info[j, kc.INFO_FLAGS])
        if not (flags & kc.FLAGS_FATAL) and np.all(np.isfinite(X[j])):
            return FallbackState(X[j], P[j] if P.shape[0] > j else P0)
        j -= lag
    return None
