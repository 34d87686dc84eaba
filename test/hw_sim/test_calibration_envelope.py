"""The calibration scenario (sine) with the default plant reproduces the paper's motion envelope
(Section V-B, Fig. 5: alpha about -10 .. +20 deg, q_x over about 15 mm, q_y about 2 mm, one
snap-through each way per cycle), and the camera reports it with the configured noise."""
from __future__ import annotations

import numpy as np

from tplatform_hw_sim.cli.plot_run import envelope, plot_run
from tplatform_hw_sim.parameters import load_values
from tplatform_hw_sim.scenarios import DURATIONS
from tplatform_hw_sim.simulator import HardwareSimulator, blocks_for


def test_sine_reproduces_the_motion_envelope(tmp_path):
    values = load_values(None, {'scenario': 'sine', 'seed': 1})
    sim = HardwareSimulator(values)            # plays config/platform/plant_default.yaml
    x, lengths, applied, frames, truth_at_frames = [], [], [], [], []
    for _ in range(blocks_for(DURATIONS['sine'], values)):
        out = sim.next_block()
        x.append(out.x[0])
        lengths.append(out.length[0])
        applied.append(out.applied.voltage)
        for f in out.frames:
            k = (f.stamp_ns - out.electrical.stamp_ns) / sim.ts_ns
            i = int(k)
            truth_at_frames.append(out.x[i, :3] + (k - i) * (out.x[i + 1, :3] - out.x[i, :3]))
            frames.append(f)
    x = np.array(x)
    env = envelope(x[:, :3])
    print('sine envelope:', env.text())
    # the paper's numbers are read off a figure ("about"): accept +-5 deg, 15 +- 5 mm, 0.5..3 mm
    assert -15.0 <= np.degrees(env.alpha_min) <= -5.0
    assert 15.0 <= np.degrees(env.alpha_max) <= 25.0
    assert 0.010 <= env.qx_range <= 0.020
    assert 0.0005 <= env.qy_range <= 0.003
    assert env.alpha_sign_changes == 4                 # two cycles, a snap-through each way
    # starts right-deflected and returns there (bistable: both rest states visited)
    assert x[0, 2] < 0 and x[-1, 2] < 0
    # camera: 120 fps, noise as configured (20 um, 1.5 mrad) around the true pose
    q_camera = np.array([f.q for f in frames])
    resid = q_camera - np.array(truth_at_frames)
    assert abs(len(frames) - 120 * DURATIONS['sine']) <= 1
    assert np.allclose(resid.std(axis=0), [20e-6, 20e-6, 1.5e-3], rtol=0.1)
    assert np.all(np.abs(resid.mean(axis=0)) < [2e-6, 2e-6, 1.5e-4])
    png = tmp_path / 'sine_envelope.png'
    t = np.arange(x.shape[0]) * 1e-3
    plot_run(t, np.array(applied), t, x[:, :3], np.array(lengths), png)
    assert png.stat().st_size > 10_000
