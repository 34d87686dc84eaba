"""On the simulator's calibration scenario (paper Fig. 5: alternating 0.1 Hz unipolar sines up
to 2.9 kV with the 1 kHz excitation): RLS -> length map (25) -> lengths against the true
lengths, RMS per actuator at most 0.1 mm, and the plot of Fig. 5(c)."""
from __future__ import annotations

import numpy as np
import pytest

from tplatform_estimation.rls.offline import (calibrate_length_map, estimate_series,
                                              plot_length_calibration)

DURATION = 20.0     # one sine on each actuator


@pytest.fixture(scope='module')
def calibration_run():
    from tplatform_hw_sim.parameters import load_values
    from tplatform_hw_sim.simulator import HardwareSimulator, blocks_for
    values = load_values(None, {'scenario': 'sine'})
    sim = HardwareSimulator(values)
    blocks, cam_t, cam_l, true_t, true_l = [], [], [], [], []
    for _ in range(blocks_for(DURATION, values)):
        out = sim.next_block()
        e = out.electrical
        blocks.append(e)
        for f in out.frames:
            cam_t.append(f.stamp_ns * 1e-9)
            cam_l.append(f.length)
        true_t.append(e.stamp_ns * 1e-9 + np.arange(e.voltage_1.size) * e.sample_period)
        true_l.append(out.length[:-1])
    return (blocks, np.array(cam_t), np.array(cam_l).T, np.concatenate(true_t),
            np.concatenate(true_l).T)


def test_length_reconstruction_on_calibration_scenario(calibration_run, tmp_path):
    blocks, cam_t, cam_l, true_t, true_l = calibration_run
    series = estimate_series(blocks)
    assert series.faulty_blocks == 0
    assert series.valid[:, series.t > 0.01].all()
    fit, aligned, ok = calibrate_length_map(series, cam_t, cam_l, source='hw_sim sine, seed 0')
    assert ok.mean() > 0.99
    lmap = fit.length_map
    recon = lmap.evaluate_both(series.capacitance, series.drive_voltage)
    truth = np.stack([np.interp(series.t, true_t, true_l[j]) for j in range(2)])
    use = series.valid & (series.t > 0.1)
    rms = np.sqrt([np.mean((recon[j, use[j]] - truth[j, use[j]]) ** 2) for j in range(2)])
    print(f'calibration scenario ({DURATION:g} s): reconstructed vs true length RMS '
          f'{rms[0] * 1e3:.4f} mm / {rms[1] * 1e3:.4f} mm; fit residual vs camera '
          f'{lmap.residual_rms[0] * 1e3:.4f} / {lmap.residual_rms[1] * 1e3:.4f} mm; '
          f'length span {np.ptp(truth[0]) * 1e3:.2f} / {np.ptp(truth[1]) * 1e3:.2f} mm')
    assert np.all(rms <= 1e-4)                                # target: at most 0.1 mm RMS
    assert np.all(np.ptp(truth, axis=1) > 0.5e-3)           # the scenario really moves them
    png = plot_length_calibration(series, fit, cam_t, cam_l, tmp_path / 'fig5c.png',
                                  true_t, true_l)
    assert png.stat().st_size > 10_000
