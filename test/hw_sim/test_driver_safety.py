"""Driver safety of the simulator core: clamp, slew limit, command timeout, rejected input and
parameters, determinism, and the frozen-length current through the whole chain (ADC included)."""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from tplatform_core.model import load_platform
from tplatform_core.params import ParameterError
from tplatform_hw_sim.electrical import dea_capacitance, dea_resistance
from tplatform_hw_sim.parameters import load_values
from tplatform_hw_sim.simulator import HardwareSimulator

ROOT = Path(__file__).resolve().parents[2]
# The driver logic does not depend on the plant; the appendix file is always present.
PLANT = load_platform(ROOT / 'config' / 'platform' / 'paper_appendix.yaml')


def _sim(**overrides) -> HardwareSimulator:
    values = load_values(None, {'scenario': 'external', **overrides})
    return HardwareSimulator(values, PLANT)


def _run(sim: HardwareSimulator, seconds: float) -> np.ndarray:
    """Applied drive per block [V], shape (blocks, 2)."""
    blocks = int(round(seconds / (sim.n * sim.ts)))
    return np.array([sim.next_block().applied.voltage for _ in range(blocks)])


def test_command_above_rating_is_clamped_and_reported():
    sim = _sim()
    report = sim.command([3500.0, -10.0], sim.time_ns)
    assert report.accepted and report.clamped and report.voltage == (2900.0, 0.0)
    assert 'clamped' in report.reason
    applied = _run(sim, 0.1)
    assert applied[-1, 0] == pytest.approx(2900.0)
    assert applied[-1, 1] == pytest.approx(120.0)      # never below the excitation bias
    assert applied.max() <= 2900.0
    assert sim.counters.commands_clamped == 1
    # the amplifier output (drive + excitation) stays within the 3 kV rating
    assert sim.amplifier_output().max() <= 3000.0


def test_drive_follows_a_step_at_the_slew_limit():
    sim = _sim()
    report = sim.command([2000.0, 0.0], sim.time_ns)
    assert report.rate_limited
    applied = _run(sim, 0.05)
    slew = 1.0e5                                       # V/s, drive_slew_limit
    # one block (1 ms) later the set-point moved 100 V per ms, starting from 0 V
    rise = np.diff(applied[:, 0])
    ramping = (applied[1:, 0] < 2000.0) & (applied[:-1, 0] > 120.0)
    assert ramping.sum() >= 15
    assert np.allclose(rise[ramping], slew * 1e-3, rtol=1e-9)
    assert applied[-1, 0] == pytest.approx(2000.0)
    assert sim.counters.electrical[3] > 0               # samples rate limited


def test_stale_command_ramps_to_zero_after_the_timeout():
    sim = _sim()
    sim.command([1500.0, 1000.0], sim.time_ns)
    applied = _run(sim, 1.5)
    t = np.arange(applied.shape[0]) * 1e-3
    # held while fresh (0.5 s timeout), reached after the slew ramp of 15 ms
    held = (t > 0.05) & (t < 0.49)
    assert np.allclose(applied[held], [1500.0, 1000.0])
    assert sim.timed_out and sim.counters.timeouts == 1
    # then falls at the timeout ramp rate, 5 kV/s: 1500 V -> bias in 0.28 s
    falling = (t > 0.52) & (applied[:, 0] > 130.0)
    both = falling[:-1] & falling[1:]
    assert both.sum() > 200
    assert np.allclose(np.diff(applied[:, 0])[both], -5.0, rtol=1e-9)
    assert np.allclose(applied[t > 1.0], 120.0)        # bias only: drive at 0 V
    # a new command ends the timeout
    sim.command([500.0, 500.0], sim.time_ns)
    assert not sim.timed_out
    assert _run(sim, 0.1)[-1, 0] == pytest.approx(500.0)


def test_ramp_down_falls_at_the_timeout_rate_to_the_floor_whatever_the_command():
    sim = _sim()
    sim.command([2000.0, 1000.0], sim.time_ns)
    assert _run(sim, 0.05)[-1] == pytest.approx([2000.0, 1000.0])
    sim.ramp_down()
    sim.command([2900.0, 2900.0], sim.time_ns)         # a fresh command does not stop it
    applied = _run(sim, 0.5)
    falling = applied[:, 0] > 130.0
    both = falling[:-1] & falling[1:]
    assert both.sum() > 300                             # 2 kV at 5 kV/s: 0.38 s to the bias
    assert np.allclose(np.diff(applied[:, 0])[both], -5.0, rtol=1e-9)
    assert np.all(np.diff(applied, axis=0) <= 1e-9)     # never rises on the way down
    assert sim.at_floor and sim.floor_voltage == 120.0
    assert applied[-1] == pytest.approx([120.0, 120.0])


def test_ramp_down_of_a_builtin_scenario_and_floor_without_excitation():
    sim = HardwareSimulator(load_values(None, {'scenario': 'steps', 'excitation_enabled': False}),
                            PLANT)
    _run(sim, 1.0)
    sim.ramp_down()
    applied = _run(sim, 0.7)                            # 2.9 kV at most: 0.58 s
    assert sim.at_floor and sim.floor_voltage == 0.0
    assert applied[-1] == pytest.approx([0.0, 0.0])


def test_resume_forgets_the_old_command_and_restarts_the_clock_at_now():
    sim = _sim()
    sim.command([1500.0, 1500.0], sim.time_ns)
    _run(sim, 0.05)
    sim.ramp_down()
    _run(sim, 0.4)
    assert sim.at_floor
    # paused for 10 s, then resumed: the first sample is at the resume time and the drive
    # stays at 0 V (a 1500 V command from before the pause does not come back)
    now = sim.time_ns + 10 * 10**9
    sim.resume(now)
    out = sim.next_block()
    assert out.electrical.stamp_ns == now
    assert not sim.ramping_down and not sim.timed_out
    assert out.applied.voltage == pytest.approx([120.0, 120.0])
    assert _run(sim, 0.1)[-1] == pytest.approx([120.0, 120.0])
    sim.command([500.0, 500.0], sim.time_ns)            # a new command is followed again
    assert _run(sim, 0.05)[-1] == pytest.approx([500.0, 500.0])


def test_non_finite_command_is_rejected_and_previous_kept():
    sim = _sim()
    sim.command([800.0, 800.0], sim.time_ns)
    report = sim.command([float('nan'), 100.0], sim.time_ns)
    assert not report.accepted and 'not finite' in report.reason
    assert report.voltage == (800.0, 800.0)
    report = sim.command([1.0, 2.0, 3.0], sim.time_ns)
    assert not report.accepted
    assert sim.counters.commands_rejected == 2
    assert _run(sim, 0.05)[-1, 0] == pytest.approx(800.0)


def test_parameters_that_exceed_the_rating_are_rejected():
    sim = _sim()
    with pytest.raises(ParameterError, match='drive_voltage_limit'):
        sim.check_update({'drive_voltage_limit': 2950.0})          # + 100 V > 3 kV
    with pytest.raises(ParameterError, match='excitation_amplitude'):
        sim.check_update({'excitation_amplitude': 150.0})
    with pytest.raises(ParameterError, match='excitation_bias'):
        sim.check_update({'excitation_bias': 50.0})                # clips the sine
    with pytest.raises(ParameterError, match='above the maximum'):
        sim.check_update({'drive_voltage_limit': 3100.0})
    with pytest.raises(ParameterError, match='read-only'):
        sim.check_update({'sample_period': 2e-4})
    with pytest.raises(ParameterError, match='unknown parameter'):
        sim.check_update({'no_such_thing': 1.0})
    # the failed updates changed nothing; an allowed one takes effect
    assert sim.values['drive_voltage_limit'] == 2900.0
    sim.reconfigure({'drive_voltage_limit': 2000.0, 'scenario_peak_voltage': 2000.0})
    assert sim.command([2500.0, 0.0], sim.time_ns).voltage == (2000.0, 0.0)
    with pytest.raises(ParameterError):
        load_values(None, {'drive_voltage_limit': 2950.0})


def test_same_seed_same_samples_other_seed_other_noise():
    def blocks(seed):
        sim = HardwareSimulator(load_values(None, {'scenario': 'steps', 'seed': seed}), PLANT)
        out = [sim.next_block() for _ in range(300)]
        return (np.concatenate([b.electrical.current_1 for b in out]),
                np.array([f.q for b in out for f in b.frames]))
    i_a, q_a = blocks(3)
    i_b, q_b = blocks(3)
    i_c, q_c = blocks(4)
    assert np.array_equal(i_a, i_b) and np.array_equal(q_a, q_b)
    assert not np.array_equal(i_a, i_c) and not np.array_equal(q_a, q_c)
    assert q_a.shape == (36, 3)          # 0.3 s at 120 fps


def test_frozen_length_adc_current_equals_analytic_rc_response():
    # Ideal amplifier and monitors, no noise: what remains is the ADC step (92 nA) and the
    # first-order hold of the sine between 10 us substeps (below 0.1 % of the amplitude).
    values = load_values(None, {
        'scenario': 'external', 'amplifier_bandwidth': 1.0e6, 'amplifier_slew_rate': 1.0e9,
        'voltage_monitor_bandwidth': 1.0e7, 'current_monitor_bandwidth': 1.0e7,
        'voltage_monitor_noise': 0.0, 'current_monitor_noise': 0.0,
        'voltage_monitor_offset': [0.0, 0.0], 'current_monitor_offset': [0.0, 0.0],
        'amplifier_current_limit': 0.1, 'cable_capacitance': 0.0})
    sim = HardwareSimulator(values, PLANT, freeze_plant=True)
    current = np.concatenate([sim.next_block().electrical.current_1 for _ in range(10)])
    l_de = sim.l_frozen[0]
    e = sim.e[0]
    v0, amp, omega, h = 120.0, 100.0, 2 * math.pi * 1000.0, 1e-5
    c, rs = dea_capacitance(l_de, v0, e), dea_resistance(l_de, e)
    rp = 20.0 / c
    g = 1 / rs + 1 / rp
    hac = (1 / rs) / (g + 1j * omega * c)
    tau = c / g
    t = np.arange(1, current.size) * 1e-4
    t0 = t - h
    int_v = v0 * h + amp * (np.cos(omega * t0) - np.cos(omega * t)) / omega
    int_vc = (v0 * rp / (rs + rp) * h
              + amp * (hac * (np.exp(1j * omega * t) - np.exp(1j * omega * t0)) / (1j * omega)).imag
              - amp * hac.imag * tau * (np.exp(-t0 / tau) - np.exp(-t / tau)))
    ref = (int_v - int_vc) / (rs * h)
    lsb = 3.0e-3 / 2 ** 15
    assert np.abs(current[1:] - ref).max() < 0.5 * lsb + 1e-3 * np.abs(ref).max()
