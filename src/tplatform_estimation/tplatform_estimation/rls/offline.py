"""Offline use of the actuator-level estimator: a recorded block stream in, 1 kHz series out,
and the length-map calibration of Section V-B (camera lengths against RLS capacitance and
drive voltage), with the plot of the paper's Fig. 5(c).

No rclpy here (matplotlib is imported only by :func:`plot_length_calibration`).
"""
from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from tplatform_estimation.rls.estimator import CapacitanceEstimator
from tplatform_estimation.rls.length_map import LengthMap, LengthMapFit, align_to_stamps, fit_length_map
from tplatform_estimation.rls.parameters import CapacitanceEstimatorConfig


@dataclass(frozen=True)
class EstimateSeries:
    """Per accepted block: t (n,) stamp of its last sample [s]; arrays (2, n): capacitance [F],
    resistance [Ohm], drive_voltage [V], length [m] (NaN without a map), valid (bool)."""

    t: np.ndarray
    capacitance: np.ndarray
    resistance: np.ndarray
    drive_voltage: np.ndarray
    length: np.ndarray
    valid: np.ndarray
    faulty_blocks: int


def _stamp_ns(block: Any) -> int:
    if hasattr(block, 'stamp_ns'):
        return int(block.stamp_ns)
    stamp = block.header.stamp
    return int(stamp.sec) * 1_000_000_000 + int(stamp.nanosec)


def estimate_series(blocks: Iterable[Any],
                    config: CapacitanceEstimatorConfig | Mapping[str, Any] | None = None,
                    length_map: LengthMap | None = None) -> EstimateSeries:
    """Run the estimator over ElectricalSamples-like blocks, in order.

    A block has ``first_sequence``, ``sample_period``, ``voltage_1``, ``current_1``,
    ``voltage_2``, ``current_2`` and either ``stamp_ns`` or ``header.stamp`` (a message read
    from a bag, or the simulator's ElectricalBlock)."""
    est = CapacitanceEstimator(config, length_map)
    est.warm_up()
    t, c, r, v, length, ok = [], [], [], [], [], []
    faulty = 0
    for blk in blocks:
        res = est.process_block(blk.voltage_1, blk.current_1, blk.voltage_2, blk.current_2,
                                blk.first_sequence, _stamp_ns(blk), blk.sample_period)
        faulty += bool(res.faults)
        if not res.accepted:
            continue
        t.append(res.stamp_ns)
        c.append(res.capacitance)
        r.append(res.resistance)
        v.append(res.drive_voltage)
        length.append(res.length)
        ok.append(res.valid)
    if not t:
        raise ValueError('estimate_series: no block was accepted')
    t0 = np.array(t, dtype=np.int64)
    return EstimateSeries(t=t0 * 1e-9, capacitance=np.array(c).T, resistance=np.array(r).T,
                          drive_voltage=np.array(v).T, length=np.array(length).T,
                          valid=np.array(ok).T, faulty_blocks=faulty)


def calibrate_length_map(series: EstimateSeries, camera_t: np.ndarray, camera_length: np.ndarray,
                         *, source: str = '', max_gap: float = 5.0e-3,
                         date: str | None = None) -> tuple[LengthMapFit, np.ndarray, np.ndarray]:
    """Fit eq. (25) from camera lengths (2, m) [m] at stamps camera_t (m,) [s].

    The valid 1 kHz estimates of C and v are interpolated linearly to the camera stamps
    (never across invalid stretches longer than ``max_gap``). Returns the fit and the
    aligned (2, 2, m) [C; v] with its mask (2, m)."""
    aligned, ok = align_to_stamps(series.t, np.stack([series.capacitance, series.drive_voltage]),
                                  camera_t, series.valid, max_gap=max_gap)
    fit = fit_length_map(aligned[0], aligned[1], camera_length, ok, source=source, date=date)
    return fit, aligned, ok


def plot_length_calibration(series: EstimateSeries, fit: LengthMapFit, camera_t: np.ndarray,
                            camera_length: np.ndarray, path: str | Path,
                            true_t: np.ndarray | None = None,
                            true_length: np.ndarray | None = None) -> Path:
    """Fig. 5(c): camera (and, if given, true) lengths against the lengths reconstructed from
    the RLS capacitance by the fitted map, per actuator, with the residual below. PNG."""
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt

    recon = fit.length_map.evaluate_both(series.capacitance, series.drive_voltage)
    recon = np.where(series.valid, recon, np.nan)
    fig, axes = plt.subplots(2, 2, figsize=(11, 6), sharex=True,
                             gridspec_kw={'height_ratios': [3, 1]})
    for j in range(2):
        ax, axr = axes[0, j], axes[1, j]
        ax.plot(series.t, recon[j] * 1e3, lw=0.6, color=f'C{j}', alpha=0.8,
                label='self-sensing, eq. (25), 1 kHz')
        ax.plot(camera_t, camera_length[j] * 1e3, '.', ms=1.5, color='0.3', label='camera (120 fps)')
        if true_t is not None and true_length is not None:
            ax.plot(true_t, true_length[j] * 1e3, 'k--', lw=0.8, label='true')
        ax.set_title(f'actuator {j + 1}: residual RMS {fit.length_map.residual_rms[j] * 1e3:.3f} mm')
        ax.set_ylabel('l_DE [mm]')
        ax.legend(loc='best', fontsize=8)
        res = fit.residuals[j] * 1e3
        axr.plot(camera_t, res, '.', ms=2, color=f'C{j}')
        axr.set_ylabel('residual [mm]')
        axr.set_xlabel('t [s]')
    fig.suptitle('Actuator-level self-sensing calibration (paper Fig. 5(c))')
    fig.tight_layout()
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path
