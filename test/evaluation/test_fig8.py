"""Fig. 8 machinery: a sweep point runs the offline filter over every bag, diverging
configurations are reported as such, the filterpy twin does the same work (agrees), and the
CLI prints the table and writes the PNG/JSON. Numbers are printed by the benchmark, not
asserted here (no timed assertions)."""
from __future__ import annotations

import json

import numpy as np
import pytest

from tplatform_testing import ROOT
from tplatform_estimation.cli import benchmark as benchmark_cli
from tplatform_estimation.evaluation import fig8
from tplatform_estimation.evaluation.inputs import load_inputs
from tplatform_estimation.evaluation.recording import load_recording
from tplatform_estimation.evaluation.run import fit_length_map_on

BAGS = ROOT / 'bags'


@pytest.fixture(scope='module')
def signals():
    inputs = load_inputs()
    lmap = inputs.length_map or fit_length_map_on(load_recording(BAGS / 'sine'), inputs)
    bags = [fig8.bag_signals(load_recording(BAGS / name, max_duration=2.0), inputs, lmap)
            for name in ('sine', 'steps')]
    return inputs, bags


def test_sweep_point_covers_every_bag(signals):
    inputs, bags = signals
    r = fig8.run_config(inputs.estimator('EKF2', 'rk4', 400.0), bags, 'untuned')
    assert set(r.alpha_deg) == {'sine', 'steps'} and not r.diverged
    assert np.isfinite(r.mean_alpha_deg) and r.mean_alpha_deg < fig8.DIVERGED_ALPHA_DEG
    assert r.duration_s == pytest.approx(sum(b.duration for b in bags))
    assert r.compute_s > 0 and r.real_time_factor > 0 and r.mean_substeps == 1.0
    d = r.as_dict()
    assert d['update_rate_hz'] == 400.0 and d['diverged'] is False and len(d['S_f']) == 4


def test_unstable_integrator_is_reported_diverged(signals):
    """Forward Euler on the stiff full model at 400 Hz (paper Section V-E: no FWE EKF3)."""
    inputs, bags = signals
    r = fig8.run_config(inputs.estimator('EKF3', 'fwe', 400.0, {'allow_unstable': True}), bags,
                        'untuned')
    assert r.diverged and r.recoveries > fig8.PROBE_MAX_RECOVERIES
    table = fig8.format_table([r])
    assert 'DIVERGED' in table and 'EKF3  fwe' in table


def test_twin_does_the_same_work(signals):
    inputs, bags = signals
    tt = fig8.time_twin(inputs.estimator('EKF2', 'rk4', 1000.0), bags[0], 300)
    assert tt.steps == 300 and tt.compiled_us > 0 and tt.twin_us > 0
    assert tt.max_state_diff < 1e-9          # same filter, step by step


def test_benchmark_cli_prints_table_and_writes_files(tmp_path, capsys):
    out = tmp_path / 'fig8'
    rc = benchmark_cli.main([str(BAGS / 'sine'), str(BAGS / 'steps'), '--rates', '400', '1600',
                             '--models', 'EKF2', '--integrators', 'rk4', 'fwe',
                             '--max-duration', '1.5', '--twin-steps', '200', '--out', str(out),
                             '--quiet'])
    text = capsys.readouterr().out
    assert rc == 0, text
    assert 'real-time factor' in text and 'filterpy twin' in text and 'ratio' in text
    doc = json.loads((out / 'fig8.json').read_text())
    assert len(doc['results']) == 4 and doc['twin'][0]['model'] == 'EKF2'
    assert (out / 'fig8.png').read_bytes()[:4] == b'\x89PNG'
    with pytest.raises(SystemExit):
        benchmark_cli.main(['--help'])
    assert 'examples:' in capsys.readouterr().out
