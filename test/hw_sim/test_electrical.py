"""The amplifier channel and DEA circuit (tplatform_hw_sim.electrical) against closed-form answers."""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from numba import njit

from tplatform_core.model.platform_params import P_INDEX, load_platform
from tplatform_hw_sim.electrical import (E_C_CAB, E_SIZE, K_CURRENT_LIMITED, K_SIZE,
                                         K_SLEW_LIMITED, S_IMON, S_SIZE, S_VA, S_VMON,
                                         channel_interval, dea_capacitance, dea_resistance,
                                         electrical_params, initial_channel_state)
from tplatform_hw_sim.parameters import AMPLIFIER_SIM_PARAMS

ROOT = Path(__file__).resolve().parents[2]
APPENDIX = ROOT / 'config' / 'platform' / 'paper_appendix.yaml'

#: Settings that make the amplifier and the monitors ideal, so that what the current
#: monitor holds is the mean output current of the last substep.
IDEAL = {'amplifier_bandwidth': 1.0e6, 'amplifier_slew_rate': 1.0e9,
         'amplifier_current_limit': 0.1, 'voltage_monitor_bandwidth': 1.0e7,
         'current_monitor_bandwidth': 1.0e7}


def _params(**overrides):
    values = AMPLIFIER_SIM_PARAMS.validate({**IDEAL, **overrides})
    p = load_platform(APPENDIX).to_array()
    return values, p, electrical_params(values, p)


@njit
def _run(state, e, l_de, v_applied, n_samples, n_sub, h, counters, out_i, out_v):
    """Per sample: the monitors at t_k (before the interval), then one interval."""
    for k in range(n_samples):
        out_i[k] = state[S_IMON]
        out_v[k] = state[S_VMON]
        channel_interval(state, e, l_de, v_applied, float(k * n_sub), n_sub, h, counters)


def _analytic_mean_current(t_end, h, v0, amp, omega, c, rs, rp, c_cab):
    """Mean over [t_end - h, t_end] of the output current of the circuit for v = v0 + amp sin(omega t),
    started at t = 0 from its DC steady state (closed form, transient included)."""
    g = 1.0 / rs + 1.0 / rp
    tau = c / g
    hgain = (1.0 / rs) / (g + 1j * omega * c)          # v_c / v for the AC part
    t0 = t_end - h
    int_v = v0 * h + amp * (math.cos(omega * t0) - math.cos(omega * t_end)) / omega
    int_vc_dc = v0 * rp / (rs + rp) * h
    int_vc_ac = amp * (hgain * (np.exp(1j * omega * t_end) - np.exp(1j * omega * t0))
                       / (1j * omega)).imag
    # transient: v_c(0) equals the DC value, so it starts at -(AC part at t = 0) = -amp Im(H)
    int_tr = -amp * hgain.imag * tau * (math.exp(-t0 / tau) - math.exp(-t_end / tau))
    int_vc = int_vc_dc + int_vc_ac + int_tr
    v_end = v0 + amp * math.sin(omega * t_end)
    v_start = v0 + amp * math.sin(omega * t0)
    return c_cab * (v_end - v_start) / h + (int_v - int_vc) / (rs * h)


@pytest.mark.parametrize('n_sub', [10, 40])
def test_frozen_length_current_equals_analytic_rc_response(n_sub):
    values, p, e = _params()
    ts = float(values['sample_period'])
    h = ts / n_sub
    l_de = 0.0385          # a DEA length of the platform [m]
    v0 = 1500.0            # drive [V]
    amp = float(values['excitation_amplitude'])
    omega = 2 * math.pi * float(values['excitation_frequency'])
    ej = e[0]
    c = dea_capacitance(l_de, v0, ej)
    rs = dea_resistance(l_de, ej)
    rp = float(values['leakage_time_constant']) / c
    state = np.zeros(S_SIZE)
    initial_channel_state(state, ej, l_de, v0)
    n = 60                 # 6 ms: includes the start transient (tau = R C ~ 30 us)
    out_i = np.zeros(n)
    out_v = np.zeros(n)
    counters = np.zeros(K_SIZE, dtype=np.int64)
    _run(state, ej, l_de, v0, n, n_sub, h, counters, out_i, out_v)
    ref = np.array([_analytic_mean_current(k * ts, h, v0, amp, omega, c, rs, rp, ej[E_C_CAB])
                    for k in range(1, n)])
    err = np.abs(out_i[1:] - ref)
    i_amp = amp * omega * c / math.sqrt(1 + (omega * rs * c) ** 2)
    # The only approximation is the first-order hold of the sine between substeps:
    # |v - v_FOH| <= A (omega h)^2 / 8, which moves the mean current by at most
    # (omega h)^2 / 8 of its amplitude (plus the cable term, exact). Bound with margin 1.5.
    bound = 1.5 * (omega * h) ** 2 / 8 * (i_amp + amp * omega * ej[E_C_CAB])
    assert err.max() < bound, (err.max(), bound)
    # sanity: about 1 mA of excitation current through 1.7 nF
    assert 0.8e-3 < np.abs(ref).max() < 1.4e-3
    assert counters[K_CURRENT_LIMITED] == 0
    # the voltage monitor shows the excitation around the drive; at 10 samples per period
    # the largest sample is at 0.4 pi (sin = 0.951), less half a substep of phase lag
    assert abs(out_v.max() - (v0 + amp * math.sin(0.4 * math.pi))) < 1.5
    assert abs(out_v.min() - (v0 - amp * math.sin(0.4 * math.pi))) < 1.5


def test_foh_error_shrinks_with_the_square_of_the_substep():
    values, p, e = _params()
    ts = float(values['sample_period'])
    errs = []
    for n_sub in (5, 10, 20):
        h = ts / n_sub
        ej = e[0]
        c = dea_capacitance(0.0385, 800.0, ej)
        rs = dea_resistance(0.0385, ej)
        rp = float(values['leakage_time_constant']) / c
        state = np.zeros(S_SIZE)
        initial_channel_state(state, ej, 0.0385, 800.0)
        out_i, out_v = np.zeros(30), np.zeros(30)
        _run(state, ej, 0.0385, 800.0, 30, n_sub, h, np.zeros(K_SIZE, dtype=np.int64), out_i,
             out_v)
        omega = 2 * math.pi * 1000.0
        ref = np.array([_analytic_mean_current(k * ts, h, 800.0, 100.0, omega, c, rs, rp,
                                               ej[E_C_CAB]) for k in range(1, 30)])
        errs.append(np.abs(out_i[1:] - ref).max())
    assert 3.0 < errs[0] / errs[1] < 5.0 and 3.0 < errs[1] / errs[2] < 5.0, errs


def test_capacitance_law_is_energy_consistent_with_the_force_law():
    # n = 1: C = 2 gamma_e l, so 1/2 v^2 dC/dl = gamma_e v^2, the actuation term of (8), (11)
    values, p, e = _params(capacitance_voltage_coefficient=0.0)
    for j in range(2):
        s = str(j + 1)
        gamma = (math.pi * (p[P_INDEX['R_o_' + s]] ** 2 - p[P_INDEX['R_i_' + s]] ** 2)
                 * p[P_INDEX['alpha_e_' + s]] * p[P_INDEX['epsilon_0']]
                 * p[P_INDEX['epsilon_r_' + s]] / (2 * p[P_INDEX['L_3_' + s]] ** 2))
        assert gamma == pytest.approx(2.2544e-8, rel=1e-4)   # shared model check value
        dl = 1e-6
        dcdl = (dea_capacitance(0.038 + dl, 0.0, e[j]) - dea_capacitance(0.038 - dl, 0.0, e[j])) / (2 * dl)
        assert 0.5 * dcdl == pytest.approx(gamma, rel=1e-9)
        assert dea_capacitance(0.038, 0.0, e[j]) == pytest.approx(2 * gamma * 0.038, rel=1e-12)


def test_capacitance_depends_on_voltage_and_resistance_on_stretch():
    values, p, e = _params()
    c0 = dea_capacitance(0.038, 0.0, e[0])
    assert dea_capacitance(0.038, 3000.0, e[0]) == pytest.approx(c0 * 0.97, rel=1e-12)
    l1 = p[P_INDEX['L_1_1']]
    assert dea_resistance(l1, e[0]) == pytest.approx(8.0e3)
    assert dea_resistance(1.5 * l1, e[0]) == pytest.approx(8.0e3 * 2.25)
    # RC time constant at the platform's lengths: tens of microseconds
    tau = dea_resistance(0.038, e[0]) * c0
    assert 10e-6 < tau < 100e-6


def test_current_limit_holds_on_a_voltage_step():
    values, p, e = _params(amplifier_current_limit=3.0e-3, excitation_enabled=False)
    ej = e[0]
    state = np.zeros(S_SIZE)
    initial_channel_state(state, ej, 0.0385, 0.0)
    counters = np.zeros(K_SIZE, dtype=np.int64)
    n_sub, h = 10, 1e-5
    currents = []
    for k in range(40):       # 4 ms with a 2 kV step at t = 0
        channel_interval(state, ej, 0.0385, 2000.0, float(k * n_sub), n_sub, h, counters)
        currents.append(state[S_IMON])
    assert max(currents) <= 3.0e-3 * (1 + 1e-9)
    assert counters[K_CURRENT_LIMITED] > 0
    # charging at the limit: 1.8 nF from 0 to 2 kV at 3 mA takes about 1.2 ms
    assert abs(state[S_VA] - 2000.0) < 1.0


def test_slew_rate_limits_the_output():
    values, p, e = _params(amplifier_slew_rate=1.0e5, excitation_enabled=False)
    ej = e[0]
    state = np.zeros(S_SIZE)
    initial_channel_state(state, ej, 0.0385, 0.0)
    counters = np.zeros(K_SIZE, dtype=np.int64)
    channel_interval(state, ej, 0.0385, 2000.0, 0.0, 10, 1e-5, counters)
    assert state[S_VA] == pytest.approx(1.0e5 * 1e-4)    # 10 V in one sample
    assert counters[K_SLEW_LIMITED] == 10


def test_output_stays_within_rating():
    # a reference above the rating (drive 2990 V + 100 V) is clipped to 3 kV
    values, p, e = _params()
    ej = e[0]
    state = np.zeros(S_SIZE)
    initial_channel_state(state, ej, 0.0385, 2990.0)
    counters = np.zeros(K_SIZE, dtype=np.int64)
    peak = 0.0
    for k in range(20):
        channel_interval(state, ej, 0.0385, 2990.0, float(k * 10), 10, 1e-5, counters)
        peak = max(peak, state[S_VA])
    assert peak <= 3000.0
    assert peak > 2999.0
    assert E_SIZE == e.shape[1]
    assert state[S_VA] >= 0.0
