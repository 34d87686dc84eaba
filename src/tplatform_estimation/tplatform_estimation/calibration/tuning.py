"""Step 5: S_f and S_h of each estimator configuration by numerical optimisation (Section V-E).

For a configuration (model EKF2/EKF3 x integrator fwe/rk4/rk45/rosenbrock x update rate) the
diagonals of S_f (n entries) and S_h (2) are found by minimising the estimator's mean
squared q error against the camera (mm, mm, deg as in Table I; the integral squared error
per unit time at the camera's fixed frame rate) on a calibration recording:

* log-parametrised: x = log10 of every diagonal entry, bounded to [1e-20, 1e6];
* Nelder-Mead with a bounded number of evaluations (``max_evals``);
* every evaluation is one :func:`~tplatform_estimation.ekf.estimator.run_offline`-style pass
  (compiled loop) over a window of the recording; an estimator that had to recover from
  divergence (non-finite state, NIS alarm) during a pass is penalised by
  ``DIVERGENCE_PENALTY`` per recovery;
* before optimising, the start values are screened on the first ``screen_s`` seconds: a
  configuration that needs recoveries in more than ``HOPELESS_FRACTION`` of the steps there
  with the start values and with S_f, S_h scaled by 1e-2 / 1e+2 is reported as ``diverged``
  without optimisation (the integrator is unstable at that step, e.g. FWE or RK4 on the
  stiff EKF3 at low rates, paper Section V-E); otherwise the best of those starts is
  optimised, and the result is ``diverged`` if its best point still needed recoveries.

:func:`tune_noise` is the reusable core function (the benchmark calls it, with arrays);
:func:`tune_noise_on` takes prepared :class:`TuningData`. Neither imports rclpy or touches a
file.
"""
from __future__ import annotations

import math
import time
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from scipy.optimize import minimize

from tplatform_estimation.calibration.dynamics import RESIDUAL_SCALE
from tplatform_estimation.ekf.calibrated import config_key
from tplatform_estimation.ekf.config import PoseEstimatorConfig
from tplatform_estimation.ekf.estimator import PoseEstimator
from tplatform_estimation.ekf.models import EstimatorModel, ekf2_model, ekf3_model
from tplatform_estimation.evaluation.inputs import TABLE_ESTIMATORS
from tplatform_core.model.platform_params import P_INDEX, PlatformParams
from tplatform_estimation.ekf.models import build_model

#: Cost added per recovery from divergence during one evaluation [(mm^2, deg^2)].
DIVERGENCE_PENALTY = 1.0e3
#: Screen: more recoveries than this fraction of the update steps with every start value
#: tried means the integrator is unusable at this rate (no optimisation is attempted).
HOPELESS_FRACTION = 0.1


class _OutOfTime(Exception):
    """The time budget of a tuning ran out (the best point so far is kept)."""
LOG10_BOUNDS = (-20.0, 6.0)
#: Standard set of configurations: covers Fig. 8 (rates 400 Hz, 1 kHz, 3.2 kHz, 25.6 kHz
#: for both models and the paper's three integrators) and EKF3 with the Rosenbrock
#: integrator at the same rates (Table I's EKF3; EKF2 is not stiff).
STANDARD_RATES = (400.0, 1000.0, 3200.0, 25600.0)
PAPER_INTEGRATORS = ('fwe', 'rk4', 'rk45')
STANDARD_SET: tuple[tuple[str, str, float], ...] = tuple(
    (model, integ, rate) for model in ('EKF2', 'EKF3') for integ in PAPER_INTEGRATORS
    for rate in STANDARD_RATES) + tuple(('EKF3', 'rosenbrock', rate) for rate in STANDARD_RATES)
#: Table I's configurations (evaluation.inputs.TABLE_ESTIMATORS): what the nodes run by
#: default, and all that evaluate and a robustness study use.
TABLE_SET: tuple[tuple[str, str, float], ...] = tuple(
    (str(s['model']), str(s['integrator']), float(s['update_rate']))
    for s in TABLE_ESTIMATORS.values())
#: The integrator whose tuning a Rosenbrock configuration starts from when its own at the
#: lower rate is not usable: the adaptive RK45 integrates the same model to the same
#: accuracy.
ROSENBROCK_FALLBACK = 'rk45'


def tuning_starts(model: str, integrator: str) -> tuple[str, ...]:
    """The integrators whose tuning at the next lower rate step 5 may start (model,
    integrator) from, in order of preference."""
    if integrator == 'rosenbrock':
        return (integrator, ROSENBROCK_FALLBACK)
    return (integrator,)


def _lower_rate(model: str, integrator: str, rate: float,
                done: Sequence['NoiseTuning']) -> float | None:
    below = [r.update_rate for r in done if r.model == model and r.update_rate < rate
             and r.integrator == integrator]
    return max(below) if below else None


def tuning_start(model: str, integrator: str, rate: float,
                 done: Sequence['NoiseTuning']) -> 'NoiseTuning | None':
    """The tuning that step 5 starts (model, integrator, rate [Hz]) from: the usable ('ok')
    tuning of the same model at the next lower rate tuned, of the first integrator of
    :func:`tuning_starts` that has one there; None (a cold start) otherwise."""
    lower = _lower_rate(model, integrator, rate, done)
    if lower is None:
        return None
    for integ in tuning_starts(model, integrator):
        for r in done:
            if (r.model, r.integrator, r.update_rate) == (model, integ, lower) \
                    and r.status == 'ok':
                return r
    return None


def missing_start(model: str, integrator: str, rate: float,
                  done: Sequence['NoiseTuning']) -> tuple[str, str, float] | None:
    """The configuration step 5 tunes first, on demand, so that (model, integrator, rate
    [Hz]) need not start cold: when its own integrator's tuning at the next lower rate is
    not usable, the first fallback of :func:`tuning_starts` at that rate not tuned yet;
    None when there is a start, no lower rate, or every fallback was tried."""
    if tuning_start(model, integrator, rate, done) is not None:
        return None
    lower = _lower_rate(model, integrator, rate, done)
    if lower is None:
        return None
    tried = {(r.model, r.integrator, r.update_rate) for r in done}
    for integ in tuning_starts(model, integrator)[1:]:
        if (model, integ, lower) not in tried:
            return (model, integ, lower)
    return None


#: What step 5 tunes for TABLE_SET: each configuration and the same integrator at the
#: lowest standard rate, which its tuning starts from (:func:`tuning_start`; the objective
#: is flat: a cold start ends elsewhere, and on some units diverges), and on demand a
#: fallback start (:func:`missing_start`), so the noise of the Table I configurations is
#: the standard set's.
TABLE_TUNING_SET: tuple[tuple[str, str, float], ...] = tuple(sorted(
    set(TABLE_SET) | {(m, i, STANDARD_RATES[0]) for m, i, _ in TABLE_SET}))


@dataclass(frozen=True)
class TuningData:
    """Estimator inputs and camera reference of one recording (times [s]).

    ``t`` (N,), ``z`` (N, 2) l_DE [m], ``u`` (N, 2) [V^2], ``valid`` (N, 2) bool;
    ``t_camera`` (F,), ``q_camera`` (F, 3) [m, m, rad].
    """

    t: np.ndarray
    z: np.ndarray
    u: np.ndarray
    valid: np.ndarray
    t_camera: np.ndarray
    q_camera: np.ndarray

    def window(self, t0: float, t1: float) -> 'TuningData':
        """The part in [t0, t1] [s]."""
        k = (self.t >= t0) & (self.t <= t1)
        c = (self.t_camera >= t0) & (self.t_camera <= t1)
        return TuningData(self.t[k], self.z[k], self.u[k], self.valid[k], self.t_camera[c],
                          self.q_camera[c])

    @property
    def duration(self) -> float:
        return float(self.t[-1] - self.t[0]) if self.t.size else 0.0


def most_active_window(data: TuningData, length: float) -> tuple[float, float]:
    """[t0, t0 + length] [s] with the largest total variation of the camera's alpha (so the
    window holds the snap-throughs); the whole recording if it is shorter."""
    if data.duration <= length:
        return float(data.t[0]), float(data.t[-1])
    alpha = data.q_camera[:, 2]
    tv = np.concatenate([[0.0], np.cumsum(np.abs(np.diff(alpha)))])
    best, t_best = -1.0, float(data.t[0])
    for t0 in np.arange(data.t[0], data.t[-1] - length + 1e-9, 0.5):
        a, b = np.searchsorted(data.t_camera, [t0, t0 + length])
        b = min(b, tv.size - 1)
        if tv[b] - tv[a] > best:
            best, t_best = tv[b] - tv[a], float(t0)
    return t_best, t_best + length


def estimator_model(params: PlatformParams, model: str, ekf2_d_y: float = 0.0) -> EstimatorModel:
    """EKF2/EKF3 model of a parameter set (EKF2: d_y replaced by ``ekf2_d_y`` unless < 0),
    as :func:`~tplatform_estimation.ekf.models.build_model` does from a file."""
    p = params.to_array()
    if model == 'EKF2':
        if ekf2_d_y >= 0.0:
            p[P_INDEX['d_y']] = ekf2_d_y
        return ekf2_model(p)
    if model == 'EKF3':
        return ekf3_model(p)
    raise ValueError(f'model {model!r} unknown (known: EKF2, EKF3)')


@dataclass
class Evaluation:
    """One estimator pass: cost (mean square error, mm^2/deg^2 summed over q), RMS per
    coordinate (mm, mm, deg), recoveries from divergence, wall time [s]."""

    cost: float
    rms: np.ndarray
    recoveries: int
    reason: str
    seconds: float


def evaluate_noise(config: PoseEstimatorConfig, model: EstimatorModel, data: TuningData,
                   S_f: Sequence[float], S_h: Sequence[float], *,
                   skip_s: float = 0.5) -> Evaluation:
    """Run the estimator ``config`` with S_f, S_h (diagonals, SI) over ``data`` and score it
    against the camera (frames in the first ``skip_s`` seconds are not scored)."""
    t0 = time.perf_counter()
    key = 'S_f_ekf2' if model.name == 'EKF2' else 'S_f_ekf3'
    cfg = config.replace(**{key: tuple(float(x) for x in S_f),
                            'S_h': tuple(float(x) for x in S_h)})
    est = PoseEstimator(cfg, model)
    res = est.run_offline(data.t, data.z, data.u, data.valid)
    q = np.empty((data.t_camera.size, 3))
    for c in range(3):
        q[:, c] = np.interp(data.t_camera, res.t, res.q[:, c], left=np.nan, right=np.nan)
    keep = (data.t_camera >= data.t[0] + skip_s) & np.all(np.isfinite(q), axis=1)
    err = (q[keep] - data.q_camera[keep]) * RESIDUAL_SCALE
    if err.shape[0] == 0:
        rms = np.full(3, np.inf)
    else:
        rms = np.sqrt(np.mean(err * err, axis=0))
    cost = float(np.sum(rms ** 2)) if np.all(np.isfinite(rms)) else math.inf
    n_events = len(res.events)
    reason = res.events[0].reason if res.events else ''
    if not math.isfinite(cost):
        cost = 1e12
    return Evaluation(cost + DIVERGENCE_PENALTY * n_events, rms, n_events, reason,
                      time.perf_counter() - t0)


@dataclass
class NoiseTuning:
    """Result of :func:`tune_noise` for one configuration."""

    model: str
    integrator: str
    update_rate: float
    status: str                      # 'ok' or 'diverged'
    S_f: tuple[float, ...]
    S_h: tuple[float, ...]
    cost: float
    rms: np.ndarray                  # (3,) mm, mm, deg on the tuning window
    recoveries: int
    evaluations: int
    seconds: float
    message: str = ''
    cost_start: float = math.nan
    history: list[float] = field(default_factory=list)
    #: the configuration tuned, with the tuned S_f and S_h (status 'diverged': the start values)
    config: PoseEstimatorConfig | None = None

    @property
    def key(self) -> str:
        return config_key(self.model, self.integrator, self.update_rate)

    def to_dict(self) -> dict[str, Any]:
        return {'model': self.model, 'integrator': self.integrator,
                'update_rate': float(self.update_rate), 'status': self.status,
                'S_f': [float(x) for x in self.S_f], 'S_h': [float(x) for x in self.S_h],
                'cost': float(self.cost), 'cost_start': float(self.cost_start),
                'rms_error': {'q_x_mm': float(self.rms[0]), 'q_y_mm': float(self.rms[1]),
                              'alpha_deg': float(self.rms[2])},
                'recoveries': int(self.recoveries), 'evaluations': int(self.evaluations),
                'seconds': round(float(self.seconds), 1), 'message': self.message}


def tune_noise(config: PoseEstimatorConfig, t, z, u, valid, t_camera, q_camera, *,
               model: EstimatorModel | None = None, S_f0: Sequence[float] | None = None,
               S_h0: Sequence[float] | None = None, max_evaluations: int = 40,
               window: float | None = None, **options: Any) -> 'NoiseTuning':
    """Tune the diagonals of S_f and S_h of ``config`` (its model, integrator and update
    rate) on a recording: ``t`` (N,) [s], ``z`` (N, 2) l_DE [m], ``u`` (N, 2) [V^2], ``valid``
    (N, 2) (or None), camera ``t_camera`` (F,) [s] and ``q_camera`` (F, 3) [m, m, rad].

    ``model``: the estimator model (default: built from ``config.platform_file``);
    ``S_f0``, ``S_h0``: start diagonals (default: the config's); ``max_evaluations``: bound
    on estimator passes; ``window`` [s]: tune on the most active window of this length
    (:func:`most_active_window`; default the whole recording). Further options as in
    :func:`tune_noise_on`. The result's ``config`` is ``config`` with the tuned noise.
    """
    t = np.asarray(t, dtype=np.float64)
    z = np.asarray(z, dtype=np.float64)
    valid = np.isfinite(z) if valid is None else np.asarray(valid, dtype=bool) & np.isfinite(z)
    data = TuningData(t, np.where(valid, z, np.nan), np.asarray(u, dtype=np.float64), valid,
                      np.asarray(t_camera, dtype=np.float64),
                      np.asarray(q_camera, dtype=np.float64))
    if window is not None:
        data = data.window(*most_active_window(data, window))
    return tune_noise_on(config, data, model=model, S_f0=S_f0, S_h0=S_h0,
                         max_evals=max_evaluations, **options)


def tune_noise_on(config: PoseEstimatorConfig, data: TuningData, *,
                  model: EstimatorModel | None = None, S_f0: Sequence[float] | None = None,
                  S_h0: Sequence[float] | None = None, max_evals: int = 40,
                  log_step: float = 1.0, screen_s: float = 0.25, skip_s: float = 1.0,
                  time_budget: float | None = None, min_evals: int = 10,
                  xatol: float = 0.02, fatol: float = 1e-4) -> 'NoiseTuning':
    """:func:`tune_noise` on prepared :class:`TuningData` (see the module docstring).

    ``max_evals``: bound on Nelder-Mead evaluations; ``log_step``: initial simplex size in
    decades; ``time_budget`` [s]: if given, no new evaluation starts once it has passed
    and ``min_evals`` were made (the best point so far is the result); ``screen_s`` [s]: length of the divergence screen; ``skip_s`` [s]: start of each pass
    that is not scored (the filter's initial transient).
    """
    t_start = time.perf_counter()
    if model is None:
        model = build_model(config.model, config.platform_file, config.ekf2_d_y)
    n, m = model.n, model.m
    sf0 = np.asarray(config.S_f if S_f0 is None else S_f0, dtype=np.float64)[:n]
    sh0 = np.asarray(config.S_h if S_h0 is None else S_h0, dtype=np.float64)[:m]
    x0 = np.log10(np.concatenate([sf0, sh0]))
    lo, hi = LOG10_BOUNDS
    x0 = np.clip(x0, lo, hi)

    def split(x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        v = 10.0 ** np.clip(x, lo, hi)
        return v[:n], v[n:]

    base = dict(model=config.model, integrator=config.integrator,
                update_rate=config.update_rate)
    # -- divergence screen ---------------------------------------------------------------
    screen = data.window(data.t[0], data.t[0] + screen_s) if data.duration > screen_s else data
    steps = max(1.0, screen.duration * config.update_rate)
    trials = [x0 + np.r_[np.full(n, df), np.full(m, dh)]
              for df, dh in ((0.0, 0.0), (-2.0, 0.0), (2.0, 0.0), (0.0, 2.0), (-2.0, 2.0))]
    screened = []
    for x in trials:
        ev = evaluate_noise(config, model, screen, *split(x), skip_s=0.0)
        screened.append((ev.recoveries, ev.cost, x, ev))
        if ev.recoveries == 0:
            break
    screened.sort(key=lambda s: (s[0], s[1]))
    if screened[0][0] > HOPELESS_FRACTION * steps:
        ev = screened[0][3]
        sf, sh = split(x0)
        return NoiseTuning(**base, status='diverged', S_f=tuple(sf), S_h=tuple(sh),
                           config=_with_noise(config, model, sf, sh),
                           cost=math.inf, rms=ev.rms, recoveries=ev.recoveries,
                           evaluations=len(screened), seconds=time.perf_counter() - t_start,
                           message=f'diverges in the first {screen.duration:g} s with every '
                                   f'start value tried ({ev.recoveries} recoveries in '
                                   f'{steps:.0f} steps: {ev.reason})')
    x_start = screened[0][2]
    # -- Nelder-Mead in log10 space ------------------------------------------------------
    history: list[float] = []
    best: dict[str, Any] = {'cost': math.inf}

    deadline = [math.inf]

    def objective(x: np.ndarray) -> float:
        if time.perf_counter() > deadline[0] and len(history) >= min_evals:
            raise _OutOfTime
        ev = evaluate_noise(config, model, data, *split(x), skip_s=skip_s)
        history.append(ev.cost)
        if ev.cost < best['cost']:
            best.update(cost=ev.cost, x=np.clip(x, lo, hi).copy(), ev=ev)
        return ev.cost

    dim = n + m
    simplex = np.vstack([x_start] + [x_start + log_step * np.eye(dim)[k] for k in range(dim)])
    simplex = np.clip(simplex, lo, hi)
    if time_budget is not None:
        deadline[0] = time.perf_counter() + time_budget
    cost_start = objective(x_start)
    if max_evals > 1:
        try:
            minimize(objective, x_start, method='Nelder-Mead', bounds=[(lo, hi)] * dim,
                     options={'maxfev': max_evals - 1, 'initial_simplex': simplex,
                              'xatol': xatol, 'fatol': fatol})
        except _OutOfTime:
            pass
    ev = best['ev']
    sf, sh = split(best['x'])
    status = 'ok' if ev.recoveries == 0 else 'diverged'
    msg = '' if status == 'ok' else (f'best values found still needed {ev.recoveries} '
                                     f'recoveries ({ev.reason})')
    return NoiseTuning(**base, status=status, S_f=tuple(sf), S_h=tuple(sh), cost=ev.cost,
                       rms=ev.rms, recoveries=ev.recoveries, evaluations=len(history) + len(screened),
                       seconds=time.perf_counter() - t_start, message=msg,
                       cost_start=cost_start, history=history,
                       config=_with_noise(config, model, sf, sh))


def _with_noise(config: PoseEstimatorConfig, model: EstimatorModel, S_f, S_h
                ) -> PoseEstimatorConfig:
    key = 'S_f_ekf2' if model.name == 'EKF2' else 'S_f_ekf3'
    return config.replace(**{key: tuple(float(x) for x in S_f),
                             'S_h': tuple(float(x) for x in S_h)})
