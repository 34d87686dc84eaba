"""The noise of the Table I estimators, from the calibration run only (no evaluation bag is used).

1. Start: the calibration's tuned S_f, S_h for the configuration (step 5 of
   ``calibrate``); where it has none that is usable (missing, or reported diverged),
   ``calibration.tuning.tune_noise`` on the calibration bag's most active window with a
   bounded budget; if that is unavailable too, the node's parameter file.
2. Robust widening (``widen``): on a run without disturbances the tuning objective is flat
   along the process noise of the velocity states (the identified model is good, so the
   optimiser is free to trust it completely). Such a filter then cannot follow a force
   the model does not know (manual pushing, Fig. 7 (d)). Among the S_f whose alpha RMS
   error on the calibration run stays within ``tolerance`` (relative) of the start's and
   that never need a recovery, the one with the largest velocity noise is taken: the
   least model-trusting filter that is as accurate on the calibration data (searched greedily
   by decades, alpha_dot first, on the whole calibration run: :func:`widen`). Velocity
   entries: q_x_dot and alpha_dot (EKF2: xi[2], xi[3]; EKF3: x[3], x[5]; the stiff
   q_y_dot of EKF3 is left as tuned).

No rclpy.
"""
from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from tplatform_estimation.ekf.config import PoseEstimatorConfig
from tplatform_estimation.ekf.estimator import PoseEstimator
from tplatform_estimation.evaluation.inputs import TABLE_ESTIMATORS, EvaluationInputs
from tplatform_estimation.evaluation.metrics import pose_rms_errors
from tplatform_estimation.evaluation.signals import BagSignals, window

#: Relative increase of the calibration alpha RMS error accepted by the widening.
WIDEN_TOLERANCE = 0.05
#: Factors tried on the q_x_dot and alpha_dot entries of S_f (decades and half decades).
QX_FACTORS = (1.0, 1e1, 1e2, 1e3, 1e4, 1e5)
ALPHA_FACTORS = (1.0, 1e1, 1e2, 1e3, 1e4)
#: Velocity entries of S_f per model: (q_x_dot, alpha_dot).
VELOCITY_INDEX = {'EKF2': (2, 3), 'EKF3': (3, 5)}
#: Calibration window for the (slower) EKF3 passes and for tune_noise [s].
WINDOW_S = {'EKF2': None, 'EKF3': 12.0}
TUNE_BUDGET = 30


@dataclass
class NoiseChoice:
    label: str
    config: PoseEstimatorConfig
    source: str                       # where the start noise came from
    factors: tuple[float, float]      # widening of (q_x_dot, alpha_dot) noise
    calibration_alpha: tuple[float, float]  # alpha RMS [deg] on the calibration run: start, chosen

    def describe(self) -> str:
        sf = self.config.S_f
        widened = (f'velocity noise x{self.factors[0]:g} (q_x_dot), x{self.factors[1]:g} '
                   f'(alpha_dot); calibration alpha RMS {self.calibration_alpha[0]:.3f} -> '
                   f'{self.calibration_alpha[1]:.3f} deg'
                   if np.all(np.isfinite(self.calibration_alpha)) else 'not widened')
        return (f'{self.label}: noise from {self.source}; {widened}; '
                f'S_f = [{", ".join(f"{x:.3g}" for x in sf)}], '
                f'S_h = [{", ".join(f"{x:.3g}" for x in self.config.S_h)}]')


def _score(cfg: PoseEstimatorConfig, b: BagSignals) -> tuple[float, int]:
    """(alpha RMS [deg], recoveries) of the offline filter on ``b``."""
    try:
        out = PoseEstimator(cfg).run_offline(b.t, b.z, b.u, b.valid)
    except (ArithmeticError, ValueError):
        return float('inf'), 1
    return pose_rms_errors(b.truth_t, b.truth_q, out.t, out.q).alpha_deg, len(out.events)


def _active_window(b: BagSignals, length: float | None) -> BagSignals:
    if length is None or b.duration <= length:
        return b
    from tplatform_estimation.calibration.tuning import TuningData, most_active_window  # noqa: PLC0415
    data = TuningData(b.t, b.z, b.u, b.valid, b.truth_t, b.truth_q)
    return window(b, *most_active_window(data, length))


def start_noise(inputs: EvaluationInputs, label: str, calibration: BagSignals | None,
                budget: int = TUNE_BUDGET) -> tuple[PoseEstimatorConfig, str]:
    """Step 1 of the module docstring for Table I's estimator ``label``."""
    spec = TABLE_ESTIMATORS[label]
    extra = {k: v for k, v in spec.items() if k not in ('model', 'integrator', 'update_rate')}
    return noise_for(inputs, spec['model'], spec['integrator'], spec['update_rate'],
                     calibration, budget, extra)


def noise_for(inputs: EvaluationInputs, model: str, integrator: str, rate: float,
              calibration: BagSignals | None, budget: int = TUNE_BUDGET,
              extra: dict | None = None) -> tuple[PoseEstimatorConfig, str]:
    """(configuration, where its noise came from) for any (model, integrator, rate [Hz]):
    the calibration's tuned noise, else bounded tune_noise on the calibration bag (kept
    only if better there than the node file's), else the node file's."""
    spec = {'model': model}
    cfg = inputs.estimator(model, integrator, rate, extra)
    if inputs.has_tuned_noise(model, integrator, rate):
        return cfg, 'calibration (tuned)'
    if calibration is None or budget <= 0:
        return cfg, 'node parameter file (no tuned noise in the calibration)'
    try:
        from tplatform_estimation.calibration.tuning import tune_noise  # noqa: PLC0415
    except ImportError:
        return cfg, 'node parameter file (no tune_noise available)'
    b = calibration
    res = tune_noise(cfg, b.t, b.z, b.u, b.valid, b.truth_t, b.truth_q,
                     max_evaluations=budget, window=WINDOW_S[spec['model']] or 10.0)
    if res.status != 'ok' or res.config is None:
        return cfg, f'node parameter file (tune_noise: {res.status}, {res.message})'
    # a bounded Nelder-Mead can end worse than where it started on the whole run: keep the
    # better of the two on the calibration data
    b = _active_window(calibration, WINDOW_S[spec['model']])
    tuned, _ = _score(res.config, b)
    untuned, rec = _score(cfg, b)
    if rec == 0 and untuned <= tuned:
        return cfg, (f'node parameter file (better on the calibration run than tune_noise with '
                     f'{res.evaluations} passes: {untuned:.3f} vs {tuned:.3f} deg)')
    return res.config, f'tune_noise here ({res.evaluations} passes on the calibration bag)'


def widen(cfg: PoseEstimatorConfig, calibration: BagSignals, *,
          tolerance: float = WIDEN_TOLERANCE,
          log: Callable[[str], None] | None = None) -> tuple[PoseEstimatorConfig,
                                                             tuple[float, float],
                                                             tuple[float, float]]:
    """Step 2 of the module docstring: (config, factors, (alpha start, alpha chosen)).

    Greedy by decades over the whole calibration run: first the alpha_dot noise is raised
    while the calibration alpha RMS stays within ``tolerance`` of the start's (no
    recovery), then the q_x_dot noise the same way."""
    b = calibration
    ix, ia = VELOCITY_INDEX[cfg.model]
    key = 'S_f_ekf2' if cfg.model == 'EKF2' else 'S_f_ekf3'
    sf0 = np.array(getattr(cfg, key))
    ref, rec = _score(cfg, b)
    if not np.isfinite(ref) or rec:
        return cfg, (1.0, 1.0), (ref, ref)
    limit = ref * (1.0 + tolerance)
    chosen = [1.0, 1.0]
    best = (cfg, ref)
    for axis, factors in ((1, ALPHA_FACTORS), (0, QX_FACTORS)):
        for k in factors[1:]:
            trial_f = list(chosen)
            trial_f[axis] = k
            sf = sf0.copy()
            sf[ix] *= trial_f[0]
            sf[ia] *= trial_f[1]
            trial = cfg.replace(**{key: tuple(float(x) for x in sf)})
            alpha, recoveries = _score(trial, b)
            ok = recoveries == 0 and alpha <= limit
            if log is not None:
                log(f'  {cfg.model} q_x_dot x{trial_f[0]:g}, alpha_dot x{trial_f[1]:g}: '
                    f'calibration alpha {alpha:.3f} deg (limit {limit:.3f}), {recoveries} '
                    f'recoveries{"" if ok else ": stop"}')
            if not ok:
                break
            chosen = trial_f
            best = (trial, alpha)
    return best[0], (chosen[0], chosen[1]), (ref, best[1])


def table_noise(inputs: EvaluationInputs, calibration: BagSignals | None, *,
                robust: bool = True, budget: int = TUNE_BUDGET,
                log: Callable[[str], None] | None = None) -> dict[str, NoiseChoice]:
    """The configurations of Table I's EKF3 and EKF2 with their noise (module docstring)."""
    out = {}
    for label in TABLE_ESTIMATORS:
        cfg, source = start_noise(inputs, label, calibration, budget)
        factors, alphas = (1.0, 1.0), (float('nan'), float('nan'))
        if robust and calibration is not None:
            cfg, factors, alphas = widen(cfg, calibration, log=log)
        out[label] = NoiseChoice(label, cfg, source, factors, alphas)
        if log is not None:
            log(out[label].describe())
    return out
