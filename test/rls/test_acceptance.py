"""Acceptance of the RLS estimator on synthetic RC data with known C(t), R(t) and realistic
noise (issue 5): steady state, 5 Hz tracking, R accuracy, excitation switched off and on."""
from __future__ import annotations

import math

import numpy as np
import pytest

from tplatform_estimation.rls import CapacitanceEstimator, synthetic
from tplatform_estimation.rls.status import ChannelStatus

TS = 1e-4
C0 = synthetic.NOMINAL_CAPACITANCE
R0 = synthetic.NOMINAL_RESISTANCE
SETTLED = slice(500, None)       # skip the first 50 ms (start-up and noise-scale tracking)


def run_blocks(est, rec, n=10):
    """Feed the recording block by block like the node; collect per-block results."""
    results = []
    for s in range(0, rec.t.size, n):
        results.append(est.process_block(rec.voltage[0, s:s + n], rec.current[0, s:s + n],
                                         rec.voltage[1, s:s + n], rec.current[1, s:s + n],
                                         s, round(s * TS * 1e9), TS))
    return results


def sine_fit(t, y, freq):
    w = 2 * math.pi * freq
    a = np.stack([np.ones_like(t), np.sin(w * t), np.cos(w * t)], axis=1)
    coef = np.linalg.lstsq(a, y, rcond=None)[0]
    return coef[0], math.hypot(coef[1], coef[2]), math.atan2(coef[2], coef[1])


@pytest.mark.parametrize('seed', [1, 2])
def test_steady_state_capacitance_and_resistance(seed):
    chs = (synthetic.ChannelSpec(),
           synthetic.ChannelSpec(capacitance=synthetic.constant(1.2e-9),
                                 resistance=synthetic.constant(40e3),
                                 drive=synthetic.sinusoid(1500.0, 1400.0, 0.1)))
    rec = synthetic.simulate(2.0, chs, seed=seed)
    res, trace = CapacitanceEstimator().process_recording(rec.voltage, rec.current, TS)
    for j in range(2):
        c_err = trace.capacitance[j, SETTLED] / rec.capacitance[j, SETTLED] - 1
        r_err = trace.resistance[j, SETTLED] / rec.resistance[j, SETTLED] - 1
        assert np.sqrt(np.mean(c_err ** 2)) < 0.005            # < 0.5 % RMS
        assert abs(np.mean(r_err)) < 0.05                       # R within 5 % ...
        assert np.sqrt(np.mean(r_err ** 2)) < 0.05              # ... also sample by sample (RMS)
        assert trace.valid[j, SETTLED].all()
        assert res.valid[j]
        # Drive voltage: excitation removed (moving average over one period lags 4.5 samples).
        assert abs(res.drive_voltage[j] - rec.drive[j, -1]) < 2.0
        assert res.excitation_amplitude[j] == pytest.approx(100 / math.sqrt(2), rel=0.02)


def test_tracks_5hz_capacitance_change():
    amp = 0.05 * C0
    chs = (synthetic.ChannelSpec(capacitance=synthetic.sinusoid(C0, amp, 5.0),
                                 resistance=synthetic.sinusoid(R0, 0.2 * R0, 1.0),
                                 drive=synthetic.sinusoid(1500.0, 1000.0, 0.5)),
           synthetic.ChannelSpec(capacitance=synthetic.sinusoid(1.2e-9, 0.05e-9, 5.0, 1.0)))
    rec = synthetic.simulate(2.0, chs, seed=5)
    _, trace = CapacitanceEstimator().process_recording(rec.voltage, rec.current, TS)
    t = rec.t[SETTLED]
    for j in range(2):
        _, a_est, ph_est = sine_fit(t, trace.capacitance[j, SETTLED], 5.0)
        _, a_true, ph_true = sine_fit(t, rec.capacitance[j, SETTLED], 5.0)
        lag = (ph_true - ph_est) / (2 * math.pi * 5.0)
        assert abs(a_est / a_true - 1) < 0.02                  # amplitude error < 2 %
        assert 0.0 <= lag < 2e-3                                # lag < 2 ms
        r_err = trace.resistance[j, SETTLED] / rec.resistance[j, SETTLED] - 1
        assert np.sqrt(np.mean(r_err ** 2)) < 0.05


def excitation_gap_recording(seed=4):
    on = lambda t: ((t < 0.5) | (t >= 1.0)).astype(float)    # noqa: E731
    chs = (synthetic.ChannelSpec(excitation_on=on, capacitance=synthetic.step(C0, 1.03 * C0, 0.75)),
           synthetic.ChannelSpec(excitation_on=on, drive=synthetic.sinusoid(1500, 500, 1.0)))
    return synthetic.simulate(1.4, chs, seed=seed)


def test_excitation_off_holds_flags_and_recovers():
    rec = excitation_gap_recording()
    est = CapacitanceEstimator()
    results = run_blocks(est, rec)
    blk_t = np.array([(r.last_sequence + 1) * TS for r in results])   # end time of each block
    cap = np.array([r.capacitance for r in results])
    valid = np.array([r.valid for r in results])
    peig = np.array([r.covariance_max_eig for r in results])
    before = np.flatnonzero(blk_t <= 0.5)[-1]
    off = (blk_t > 0.503) & (blk_t <= 1.0)
    for j in range(2):
        # Held and flagged: constant estimate, never valid, status says why.
        assert not valid[off, j].any()
        assert np.ptp(cap[off, j]) == 0.0
        assert cap[off, j][0] == pytest.approx(C0, rel=0.005)    # held near the value before
        # No covariance blow-up: P held exactly, below the bound.
        assert np.ptp(peig[off, j]) == 0.0
        assert peig[off, j].max() <= est.config.covariance_bound
        assert peig[off, j][0] <= 2.0 * peig[before, j]
        k_off = np.flatnonzero(off)[len(np.flatnonzero(off)) // 2]
        assert ChannelStatus.NO_EXCITATION in results[k_off].channel_status[j]
        # Recovery within 20 ms after the excitation returns at t = 1.0 s, and it stays.
        after = blk_t >= 1.02
        truth = rec.capacitance[j, [r.last_sequence for r in results]]
        assert valid[after, j].all()
        assert np.all(np.abs(cap[after, j] / truth[after] - 1) < 0.005)


def test_covariance_bound_alone_prevents_windup():
    """With the excitation gate disabled the bound is what keeps P finite and bounded."""
    rec = excitation_gap_recording()
    est = CapacitanceEstimator({'excitation_threshold': 0.0, 'current_threshold': 0.0})
    results = run_blocks(est, rec)
    peig = np.array([r.covariance_max_eig[0] for r in results])
    assert np.all(np.isfinite(peig))
    assert peig.max() <= est.config.covariance_bound * (1 + 1e-12)
    # Without excitation plain exponential forgetting would grow P by lambda^-5000 ~ 1e180.
    blk_t = np.array([(r.last_sequence + 1) * TS for r in results])
    # (until the capacitance step at 0.75 s, whose current spike is real information)
    assert peig[(blk_t > 0.6) & (blk_t < 0.75)].min() > 1e3 * peig[blk_t < 0.5][-1]
    assert any(ChannelStatus.COVARIANCE_BOUNDED in r.channel_status[0]
               for r, t in zip(results, blk_t) if 0.6 < t < 1.0)
    # and the estimator still recovers once the excitation is back.
    after = blk_t >= 1.05
    truth = rec.capacitance[0, [r.last_sequence for r in results]]
    cap = np.array([r.capacitance[0] for r in results])
    assert np.all(np.abs(cap[after] / truth[after] - 1) < 0.005)
