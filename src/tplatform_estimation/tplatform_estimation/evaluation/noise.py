"""The noise of the evaluated estimators: the calibration's, or re-tuned when asked.

By default every estimator runs what the node runs for its configuration
(:meth:`EvaluationInputs.resolved`: the calibration's ``estimator_noise.yaml``, i.e. the
tuned noise with calibrate's robust widening), so a bag's result does not depend on the
other bags evaluated with it. ``evaluate --retune BAG`` re-tunes the Table I estimators on
a calibration bag instead (bounded ``tune_noise``, then the widening of calibrate step 6)
and says so; Fig. 8 tunes the configurations the calibration has no noise for.

No rclpy.
"""
from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

from tplatform_estimation.calibration.tuning import TuningData, tune_noise
from tplatform_estimation.calibration.widening import WIDEN_TOLERANCE, widen
from tplatform_estimation.ekf.config import PoseEstimatorConfig
from tplatform_estimation.ekf.estimator import PoseEstimator
from tplatform_estimation.evaluation.inputs import TABLE_ESTIMATORS, EvaluationInputs
from tplatform_estimation.evaluation.metrics import pose_rms_errors
from tplatform_estimation.evaluation.signals import BagSignals

#: Calibration window of tune_noise per model [s] (EKF3 passes are slower).
TUNE_WINDOW_S = {'EKF2': 10.0, 'EKF3': 12.0}
TUNE_BUDGET = 30


@dataclass
class NoiseChoice:
    """An evaluated estimator's configuration and where its noise came from."""

    label: str
    config: PoseEstimatorConfig
    source: str

    def describe(self) -> str:
        c = self.config
        return (f'{self.label}: {c.model} {c.integrator} {c.update_rate:g} Hz, noise from '
                f'{self.source}; S_f = [{", ".join(f"{x:.3g}" for x in c.S_f)}], '
                f'S_h = [{", ".join(f"{x:.3g}" for x in c.S_h)}]')


def _tuning_data(b: BagSignals) -> TuningData:
    return TuningData(b.t, b.z, b.u, b.valid, b.t_camera, b.q_camera)


def _alpha_rms(cfg: PoseEstimatorConfig, b: BagSignals) -> tuple[float, int]:
    """(alpha RMS [deg], recoveries) of the offline filter on ``b``."""
    try:
        out = PoseEstimator(cfg).run_offline(b.t, b.z, b.u, b.valid)
    except (ArithmeticError, ValueError):
        return float('inf'), 1
    return pose_rms_errors(b.t_camera, b.q_camera, out.t, out.q).alpha_deg, len(out.events)


def tuned_here(cfg: PoseEstimatorConfig, calibration: BagSignals, budget: int
               ) -> tuple[PoseEstimatorConfig, str]:
    """Bounded ``tune_noise`` of ``cfg`` on the calibration bag; the start is kept when it is
    as good on the calibration run (a bounded Nelder-Mead can end worse than it started)."""
    b = calibration
    res = tune_noise(cfg, b.t, b.z, b.u, b.valid, b.t_camera, b.q_camera,
                     max_evaluations=budget, window=TUNE_WINDOW_S[cfg.model])
    if res.status != 'ok' or res.config is None:
        return cfg, f'parameters (tune_noise: {res.status}, {res.message})'
    tuned, _ = _alpha_rms(res.config, b)
    untuned, rec = _alpha_rms(cfg, b)
    if rec == 0 and untuned <= tuned:
        return cfg, (f'parameters (better on {b.name} than tune_noise with {res.evaluations} '
                     f'passes: {untuned:.3f} vs {tuned:.3f} deg)')
    return res.config, f'tune_noise here ({res.evaluations} passes on {b.name})'


def noise_for(inputs: EvaluationInputs, model: str, integrator: str, rate: float,
              calibration: BagSignals | None, budget: int = TUNE_BUDGET,
              extra: Mapping[str, Any] | None = None) -> tuple[PoseEstimatorConfig, str]:
    """(configuration, where its noise came from) for (model, integrator, rate [Hz]): the
    calibration's noise as the node runs it, else bounded tune_noise on ``calibration``."""
    resolved = inputs.resolved(model, integrator, rate, extra)
    if inputs.has_tuned_noise(model, integrator, rate) or calibration is None or budget <= 0:
        return resolved.config, resolved.noise_source
    return tuned_here(resolved.config, calibration, budget)


def retuned(inputs: EvaluationInputs, label: str, calibration: BagSignals, *,
            budget: int = TUNE_BUDGET, tolerance: float = WIDEN_TOLERANCE,
            log: Callable[[str], None] | None = None) -> NoiseChoice:
    """Table I's estimator ``label`` re-tuned on ``calibration``: tune_noise, then the
    widening of calibrate step 6."""
    spec = TABLE_ESTIMATORS[label]
    cfg = inputs.estimator(spec['model'], spec['integrator'], spec['update_rate'])
    cfg, source = tuned_here(cfg, calibration, budget)
    est = PoseEstimator(cfg)
    w = widen(cfg, est.model, _tuning_data(calibration), cfg.S_f, cfg.S_h, tolerance=tolerance,
              log=log)
    key = 'S_f_ekf2' if cfg.model == 'EKF2' else 'S_f_ekf3'
    return NoiseChoice(label, cfg.replace(**{key: w.S_f}),
                       f'{source}, velocity noise widened x{w.factors[0]:g} (q_x_dot), '
                       f'x{w.factors[1]:g} (alpha_dot) on {calibration.name}')


def table_noise(inputs: EvaluationInputs, retune_on: BagSignals | None = None, *,
                budget: int = TUNE_BUDGET, labels: Sequence[str] | None = None,
                log: Callable[[str], None] | None = None) -> dict[str, NoiseChoice]:
    """The configurations of Table I's EKF3 and EKF2 (or those of ``labels``, a subset of
    TABLE_ESTIMATORS in its order) with their noise (module docstring)."""
    out = {}
    for label, spec in TABLE_ESTIMATORS.items():
        if labels is not None and label not in labels:
            continue
        if retune_on is not None:
            out[label] = retuned(inputs, label, retune_on, budget=budget, log=log)
        else:
            r = inputs.resolved(spec['model'], spec['integrator'], spec['update_rate'])
            out[label] = NoiseChoice(label, r.config, r.noise_source)
        if log is not None:
            log(out[label].describe())
    return out
