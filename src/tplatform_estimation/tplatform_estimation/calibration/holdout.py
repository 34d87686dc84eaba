"""Check a calibration on recordings it has not seen: estimator errors per bag (Table I's units).

For each bag: the RLS with the calibrated length map (25) gives l_DE and the drive voltage
at 1 kHz (:func:`~tplatform_estimation.calibration.length_map_step.actuator_signals`, the
node's block-by-block calls); each calibrated estimator configuration
(:func:`~tplatform_estimation.calibration.pipeline.calibrated_config`) runs offline over them;
the open-loop identified full model (12) is simulated from the rest state nearest the first
camera frame with the measured input (the "Model" column). Errors are RMS against the
camera at its exposure times, q_x and q_y in mm, alpha in deg, the first ``skip_s``
seconds left out (the filters' initial transient).

The ``evaluate`` tool (tplatform_estimation.cli.evaluate) turns this into Table I; this is the calibration's
own acceptance check. No rclpy.
"""
from __future__ import annotations

import math
import time
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from tplatform_estimation.calibration.bagdata import load_calibration_bag
from tplatform_estimation.calibration.length_map_step import actuator_signals
from tplatform_estimation.calibration.pipeline import (LENGTH_MAP_FILE, PLATFORM_FILE,
                                                       calibrated_config)
from tplatform_estimation.calibration.simulate import Sampler, input_grid, simulate_full
from tplatform_estimation.ekf.estimator import PoseEstimator
from tplatform_estimation.evaluation.metrics import pose_rms_errors
from tplatform_estimation.calibration.tuning import TABLE_SET
from tplatform_core.model import load_platform
from tplatform_core.model.statics import minimum_from
from tplatform_estimation.rls import LengthMap

#: Accept any recording here (manual pushing has no drive): only the camera is required.
_ANY_BAG = {'min_duration': 0.5, 'min_frames': 10, 'min_drive_span': 0.0, 'min_alpha_span': 0.0}
DEFAULT_CONFIGS = TABLE_SET


@dataclass
class HoldoutRow:
    bag: str
    estimator: str           # 'Model' or a configuration key
    q_x_mm: float
    q_y_mm: float
    alpha_deg: float
    recoveries: int
    seconds: float


def evaluate_on_bags(bags: Sequence[str | Path], calibration_dir: str | Path = 'config/calibration',
                     configs: Sequence[tuple[str, str, float]] = DEFAULT_CONFIGS, *,
                     rls_values: dict | None = None, skip_s: float = 1.0,
                     model_step: float = 1e-3) -> list[HoldoutRow]:
    """Errors of the open-loop identified model and of each calibrated estimator on each bag."""
    folder = Path(calibration_dir)
    lmap = LengthMap.load(folder / LENGTH_MAP_FILE)
    params = load_platform(folder / PLATFORM_FILE)
    p = params.to_array()
    cfgs = [(f'{m}_{i}_{r:g}Hz', calibrated_config(m, i, r, folder)) for m, i, r in configs]
    rows: list[HoldoutRow] = []
    for bag in bags:
        data = load_calibration_bag(bag, _ANY_BAG)
        sig = actuator_signals(data, lmap, rls_values)
        t, z = sig.t, sig.length.T
        u_drive = (sig.drive_voltage.T) ** 2
        valid = sig.valid.T & np.isfinite(z)
        # open-loop model (12) with the physical input (block mean of v^2)
        t0 = time.perf_counter()
        t_u, u = data.block_u()
        grid, U = input_grid(t_u, u, max(t_u[0], data.t_camera[0]),
                             min(t_u[-1], data.t_camera[-1]), model_step)
        x0 = np.zeros(6)
        x0[:3] = minimum_from(data.q_camera[0], U[0], p)
        qg = np.full((grid.size, 3), np.nan)
        reached = simulate_full(x0, U, p, model_step, qg)
        qg[reached:] = np.nan
        rows.append(_row(data.name, 'Model', data, grid, qg, 0, time.perf_counter() - t0,
                         skip_s))
        for key, cfg in cfgs:
            t0 = time.perf_counter()
            res = PoseEstimator(cfg).run_offline(t, np.where(valid, z, np.nan), u_drive, valid)
            rows.append(_row(data.name, key, data, res.t, res.q, len(res.events),
                             time.perf_counter() - t0, skip_s))
    return rows


def _row(bag: str, name: str, data, t_est: np.ndarray, q_est: np.ndarray, recoveries: int,
         seconds: float, skip_s: float) -> HoldoutRow:
    e = pose_rms_errors(data.t_camera, data.q_camera, t_est, q_est, skip_s=skip_s)
    return HoldoutRow(bag, name, float(e.q_x_mm), float(e.q_y_mm), float(e.alpha_deg),
                      recoveries, seconds)


def format_rows(rows: Sequence[HoldoutRow]) -> str:
    """Markdown table of :func:`evaluate_on_bags` rows."""
    lines = ['| bag | estimator | q_x (mm) | q_y (mm) | alpha (deg) | recoveries |',
             '|---|---|---|---|---|---|']
    for r in rows:
        lines.append(f'| {r.bag} | {r.estimator} | {_f(r.q_x_mm)} | {_f(r.q_y_mm)} | '
                     f'{_f(r.alpha_deg)} | {r.recoveries} |')
    return '\n'.join(lines)


def _f(x: float) -> str:
    return 'nan' if not math.isfinite(x) else f'{x:.3f}'
