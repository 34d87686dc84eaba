"""Offline evaluation of recorded experiments: the self-sensing chain and the baselines on each bag.

For every bag: the chain of the live nodes (RLS (18)-(19), length map (25), EKF3 and
EKF2 at 1 kHz; the compiled :func:`~.stream_chain.run_chain`, which gives the numbers of
the node-order :class:`~.chain.SelfSensingChain`), the open-loop model (12) from
the camera's first pose, and, for the calibration bag, the purely kinematic
inversion of (3) with (14) started from the truth and from the previous estimate
(Section V-C, Fig. 6). Errors are RMS against the camera at its exposure times
(:func:`~.metrics.pose_rms_errors`), in Table I's units.

No rclpy.
"""
from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from tqdm import tqdm

from tplatform_estimation.ekf.baselines import run_open_loop
from tplatform_estimation.ekf.kinematic import KinematicInverter
from tplatform_estimation.ekf.config import PoseEstimatorConfig
from tplatform_estimation.ekf.models import platform_p
from tplatform_estimation.evaluation.chain import ActuatorTrace, EstimateTrace, SelfSensingChain
from tplatform_estimation.evaluation.inputs import EvaluationInputs
from tplatform_estimation.evaluation.metrics import (CameraNoise, PoseConsistency, PoseErrors,
                                                     align_to, pose_consistency, pose_rms_errors)
from tplatform_estimation.evaluation.recording import Recording, load_recording
from tplatform_estimation.evaluation.signals import estimator_inputs
from tplatform_estimation.evaluation.stream_chain import REFERENCE, rls_stream_or_chain, run_chain
from tplatform_estimation.rls import LengthMap, align_to_stamps, fit_length_map
from tplatform_estimation.ekf.estimator import PoseEstimator
from tplatform_estimation.evaluation.noise import table_noise
from tplatform_estimation.evaluation.signals import bag_signals

#: Label of the open-loop model in Table I.
MODEL_LABEL = 'Model'
CALIBRATION_SCENARIO = 'sine'


@dataclass
class KinematicTrace:
    """Purely kinematic estimates at the camera frames (Fig. 6)."""

    t: np.ndarray
    from_truth: np.ndarray       # (F, 3) solves started at the true pose
    from_previous: np.ndarray    # (F, 3) solves started at the previous solution
    success_truth: np.ndarray    # (F,) bool
    success_previous: np.ndarray


@dataclass
class BagEvaluation:
    """Everything evaluated on one bag (the figures and tables are drawn from this)."""

    recording: Recording
    actuator: ActuatorTrace
    estimates: dict[str, EstimateTrace]
    open_loop_t: np.ndarray
    open_loop_q: np.ndarray
    errors: dict[str, PoseErrors]
    configs: dict[str, PoseEstimatorConfig]
    length_rms: np.ndarray                   # (2,) RLS length vs camera length [m]
    kinematic: KinematicTrace | None = None
    kinematic_errors: dict[str, PoseErrors] = field(default_factory=dict)
    open_loop_compute_s: float = 0.0
    #: per estimator: how well its published covariance predicts its errors
    consistency: dict[str, PoseConsistency] = field(default_factory=dict)
    #: how the chain ran: stream_chain.COMPILED or REFERENCE (node order)
    chain_path: str = ''

    def records(self) -> list[dict]:
        """One JSON record per estimator with the RMS errors (Table I's units)."""
        rec = self.recording
        out = []
        for label, err in list(self.errors.items()) + list(self.kinematic_errors.items()):
            cfg = self.configs.get(label)
            est = self.estimates.get(label)
            compute = est.compute_s if est is not None else (
                self.open_loop_compute_s if label == MODEL_LABEL else float('nan'))
            row = {'bag': str(rec.path), 'scenario': rec.name, 'title': rec.title,
                   'estimator': label, **err.as_dict(),
                   'duration_s': rec.duration,
                   'compute_s': compute, 'real_time_factor': compute / rec.duration}
            if cfg is not None:
                row.update(model=cfg.model, integrator=cfg.integrator,
                           update_rate_hz=cfg.update_rate)
            if est is not None:
                row['recoveries'] = len(est.recoveries)
                row['messages'] = int(est.stamp.shape[0])
            if label in self.consistency:
                row.update(self.consistency[label].as_dict())
            out.append(row)
        return out


def _progress_bar(total: float, desc: str, enabled: bool, unit: str = 'block'):
    if not enabled:
        return None
    return tqdm(total=total, desc=desc, unit=unit, leave=False, dynamic_ncols=True)


def fit_length_map_on(rec: Recording, inputs: EvaluationInputs, *,
                      progress: bool = False) -> LengthMap:
    """Eq. (25) fitted on ``rec`` (the calibration bag): the RLS of the node run over the
    bag, its valid C and drive voltage interpolated to the camera frames, least squares
    against the camera lengths. Used only when the calibration folder has no length map."""
    act = rls_stream_or_chain(rec, inputs.rls, None)
    t = act.t
    c, ok_c = align_to_stamps(t, act.capacitance.T, rec.t_camera, act.valid.T)
    v, _ = align_to_stamps(t, act.drive_voltage.T, rec.t_camera, act.valid.T)
    fit = fit_length_map(c, v, rec.truth_length.T, ok_c, source=str(rec.path))
    return fit.length_map


def evaluate_recording(rec: Recording, inputs: EvaluationInputs, length_map: LengthMap, *,
                       kinematic: bool = False, kinematic_stride: int = 1,
                       progress: bool = False,
                       estimators: dict[str, PoseEstimatorConfig] | None = None,
                       open_loop: bool = True,
                       camera_noise: CameraNoise = CameraNoise(),
                       reference: bool = False) -> BagEvaluation:
    """Run the chain and the baselines on one recording (see the module docstring).

    The chain runs in the compiled whole-run loops (:func:`~.stream_chain.run_chain`, the
    same numbers); ``reference`` runs it message by message in node order instead
    (:class:`~.chain.SelfSensingChain`)."""
    configs = estimators if estimators is not None else inputs.table_estimators()
    if reference:
        chain = SelfSensingChain(inputs.rls, length_map, configs)
        bar = _progress_bar(rec.blocks, f'{rec.name}: RLS + EKF (node order)', progress)
        chain.feed(rec, None if bar is None else bar.update)
        if bar is not None:
            bar.close()
        act = chain.actuator_trace()
        estimates = {label: chain.estimate_trace(label) for label in configs}
        chain_path = REFERENCE
    else:
        bar = _progress_bar(1 + len(configs), f'{rec.name}: RLS + EKF', progress, unit='pass')
        result = run_chain(rec, inputs.rls, length_map, configs,
                           progress=None if bar is None else bar.update)
        if bar is not None:
            bar.close()
        act, estimates, chain_path = result.actuator, result.estimates, result.path
    errors: dict[str, PoseErrors] = {}
    all_configs = dict(configs)
    ol_t = np.zeros(0)
    ol_q = np.zeros((0, 3))
    ol_compute = 0.0
    if open_loop and act.stamp_ns.shape[0] >= 2:
        ol_cfg = inputs.open_loop()
        all_configs[MODEL_LABEL] = ol_cfg
        t_act, u_act = estimator_inputs(act)
        x6 = np.concatenate([rec.truth_at(float(t_act[0])), np.zeros(3)])
        t0 = time.perf_counter()
        model_x0 = PoseEstimator(ol_cfg).model.state_from_full(x6)
        res = run_open_loop(ol_cfg, t_act, u_act, model_x0)
        ol_compute = time.perf_counter() - t0
        ol_t, ol_q = res.t, res.q
        errors[MODEL_LABEL] = pose_rms_errors(rec.t_camera, rec.q_camera, ol_t, ol_q)
    consistency = {}
    for label, est in estimates.items():
        errors[label] = pose_rms_errors(rec.t_camera, rec.q_camera, est.stamp, est.q)
        consistency[label] = pose_consistency(rec.t_camera, rec.q_camera, est.stamp, est.q,
                                              est.pose_covariance, valid=est.valid,
                                              camera_noise=camera_noise)
    length_rms = _length_rms(act, rec)
    ev = BagEvaluation(recording=rec, actuator=act, estimates=estimates, open_loop_t=ol_t,
                       open_loop_q=ol_q, errors=errors, configs=all_configs,
                       length_rms=length_rms, open_loop_compute_s=ol_compute,
                       consistency=consistency, chain_path=chain_path)
    if kinematic:
        ev.kinematic = kinematic_inversion(rec, act, inputs, stride=kinematic_stride,
                                           progress=progress)
        k = ev.kinematic
        ev.kinematic_errors = {
            'Kinematic (from truth)': _frame_errors(rec, k.t, k.from_truth),
            'Kinematic (from previous)': _frame_errors(rec, k.t, k.from_previous),
        }
    return ev


def _length_rms(act: ActuatorTrace, rec: Recording) -> np.ndarray:
    est, ok = align_to_stamps(act.t, act.length.T, rec.t_camera, act.valid.T)
    out = np.full(2, np.nan)
    for j in range(2):
        e = est[j, ok[j]] - rec.truth_length[ok[j], j]
        if e.size:
            out[j] = float(np.sqrt(np.mean(e * e)))
    return out


def _frame_errors(rec: Recording, t: np.ndarray, q: np.ndarray) -> PoseErrors:
    """RMS error of estimates given at (a subset of) the camera frames; failed solves (NaN)
    count as left out, and the number of frames kept says how many."""
    truth = align_to(t, rec.t_camera, rec.q_camera)
    keep = np.all(np.isfinite(q), axis=1) & np.all(np.isfinite(truth), axis=1)
    if not keep.any():
        return PoseErrors(float('nan'), float('nan'), float('nan'), 0)
    err = q[keep] - truth[keep]
    rms = np.sqrt(np.mean(err ** 2, axis=0))
    return PoseErrors(float(rms[0] * 1e3), float(rms[1] * 1e3), float(np.degrees(rms[2])),
                      int(keep.sum()))


def kinematic_inversion(rec: Recording, act: ActuatorTrace, inputs: EvaluationInputs, *,
                        stride: int = 1, progress: bool = False) -> KinematicTrace:
    """Solve (3) with (14) for q at every ``stride``-th camera frame from the RLS lengths
    (interpolated to the frame), started from the true pose or from the previous solution."""
    cfg = inputs.open_loop()
    p = platform_p(cfg.platform_file, 'EKF2', cfg.ekf2_d_y)
    inv = KinematicInverter(p, solver='fsolve')
    frames = np.arange(0, rec.t_camera.shape[0], max(1, int(stride)))
    t = rec.t_camera[frames]
    z, ok = align_to_stamps(act.t, act.length.T, t, act.valid.T)
    z = z.T
    z[~ok.T] = np.nan
    truth = rec.q_camera[frames]
    bar = _progress_bar(2 * len(frames), f'{rec.name}: kinematic inversion', progress)
    res_truth = inv.run(z, start='truth', q_truth=truth)
    if bar is not None:
        bar.update(len(frames))
    res_prev = inv.run(z, start='previous', q_truth=truth)
    if bar is not None:
        bar.update(len(frames))
        bar.close()
    return KinematicTrace(t=t, from_truth=res_truth.q, from_previous=res_prev.q,
                          success_truth=res_truth.success, success_previous=res_prev.success)


@dataclass
class EvaluationRun:
    bags: list[BagEvaluation]
    length_map: LengthMap
    length_map_source: str
    inputs: EvaluationInputs
    noise: dict = field(default_factory=dict)   # label -> noise.NoiseChoice

    def records(self) -> list[dict]:
        return [r for b in self.bags for r in b.records()]


def prepare(inputs: EvaluationInputs, retune_on: str | Path | None = None, *,
            tune_budget: int = 30, progress: bool = False,
            labels: Sequence[str] | None = None,
            log: Callable[[str], None] = print) -> tuple[LengthMap, str, dict]:
    """(length map, its source, {label: NoiseChoice}): the calibration's, as the nodes run
    them; with ``retune_on`` (a calibration bag) the noise is re-tuned on that bag, and the
    length map fitted on it if the calibration has none. ``labels``: Table I's estimators
    to run (default all)."""

    cal = load_recording(retune_on) if retune_on is not None else None
    length_map = inputs.length_map
    source = str(inputs.calibration_dir / 'length_map.yaml') if length_map is not None else ''
    if length_map is None:
        if cal is None:
            raise ValueError('the calibration has no length_map.yaml: run calibrate, or give '
                             '--retune BAG to fit one on a calibration bag')
        length_map = fit_length_map_on(cal, inputs, progress=progress)
        source = f'fitted on {cal.path} (no length_map.yaml in the calibration folder)'
        log(f'length map {source}: residual RMS '
            f'{length_map.residual_rms[0] * 1e6:.1f} / {length_map.residual_rms[1] * 1e6:.1f} um')
    signals = bag_signals(cal, inputs, length_map) if cal is not None else None
    if signals is not None:
        log(f're-tuning the Table I noise on {cal.path} (--retune); the nodes run the '
            'calibration\'s noise, not this one')
    noise = table_noise(inputs, signals, budget=tune_budget, labels=labels, log=log)
    return length_map, source, noise


def evaluate_bags(paths: Sequence[str | Path], inputs: EvaluationInputs, *,
                  progress: bool = False, max_duration: float | None = None,
                  kinematic_stride: int = 1, retune_on: str | Path | None = None,
                  tune_budget: int = 30, reference: bool = False,
                  log: Callable[[str], None] = print) -> EvaluationRun:
    """Evaluate each bag with :func:`prepare`'s length map and estimator noise; each bag's
    numbers depend on that bag and the calibration only. ``reference``: the chain message
    by message in node order (the same numbers, slower)."""
    recs = []
    for path in paths:
        t0 = time.perf_counter()
        recs.append(load_recording(path, max_duration=max_duration))
        log(f'read {path}: {recs[-1].blocks} blocks, {recs[-1].t_camera.shape[0]} camera frames '
            f'({time.perf_counter() - t0:.1f} s)')
    return evaluate_recordings(recs, inputs, progress=progress,
                               kinematic_stride=kinematic_stride, retune_on=retune_on,
                               tune_budget=tune_budget, reference=reference, log=log)


def evaluate_recordings(recs: Sequence[Recording], inputs: EvaluationInputs, *,
                        progress: bool = False, kinematic_stride: int = 1,
                        retune_on: str | Path | None = None, tune_budget: int = 30,
                        reference: bool = False, labels: Sequence[str] | None = None,
                        log: Callable[[str], None] = print) -> EvaluationRun:
    """:func:`evaluate_bags` on recordings already in memory (read from bags or simulated);
    ``labels``: Table I's estimators to run besides the open-loop model (default all)."""
    length_map, source, noise = prepare(inputs, retune_on, tune_budget=tune_budget,
                                        progress=progress, labels=labels, log=log)
    estimators = {label: choice.config for label, choice in noise.items()}
    bags = []
    for rec in recs:
        t0 = time.perf_counter()
        ev = evaluate_recording(rec, inputs, length_map, progress=progress,
                                kinematic=rec.name == CALIBRATION_SCENARIO,
                                kinematic_stride=kinematic_stride, estimators=estimators,
                                reference=reference)
        bags.append(ev)
        summary = ', '.join(f'{k} alpha {e.alpha_deg:.2f} deg' for k, e in ev.errors.items())
        compute = ev.open_loop_compute_s + sum(e.compute_s for e in ev.estimates.values())
        log(f'evaluated {rec.name} ({time.perf_counter() - t0:.1f} s, {ev.chain_path} chain, '
            f'estimators {compute:.2f} s = {rec.duration / max(compute, 1e-9):.0f}x real time): '
            f'{summary}')
    return EvaluationRun(bags=bags, length_map=length_map, length_map_source=source,
                         inputs=inputs, noise=noise)
