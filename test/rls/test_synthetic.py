"""The synthetic RC generator against the analytic series-RC response."""
from __future__ import annotations

import math

import numpy as np
import pytest

from tplatform_estimation.rls import synthetic


def test_capacitance_from_paper_geometry():
    # C_0 = alpha_e eps_0 eps_r pi R_o^2 L_1 / L_3^2 = 2 gamma_e L_1 (eq. (11), 2.2544e-8 N/V^2)
    c0 = synthetic.rolled_dea_capacitance(1.0)
    assert c0 == pytest.approx(2 * 2.2544e-8 * 25.61e-3, rel=2e-3)
    assert synthetic.NOMINAL_CAPACITANCE == pytest.approx(c0 * 37.884 / 25.61)


def test_current_matches_analytic_steady_state():
    """Constant R, C, no noise: the sampled current is the phasor response V / Z at f_e."""
    r, c = 20e3, 1.7e-9
    ch = synthetic.ChannelSpec(capacitance=synthetic.constant(c), resistance=synthetic.constant(r),
                               drive=synthetic.constant(1000.0))
    quiet = synthetic.MonitorSpec(voltage_noise=0.0, current_noise=0.0, voltage_lsb=0.0,
                                  current_lsb=0.0)
    rec = synthetic.simulate(0.02, (ch, ch), monitor=quiet)
    w = 2 * math.pi * 1000.0
    z = r + 1 / (1j * w * c)
    t = rec.t
    i_exact = 100.0 / abs(z) * np.sin(w * t - np.angle(z))
    late = t > 1e-3    # the start-up transient (tau = 34 us) has died out
    err = np.max(np.abs(rec.current[0, late] - i_exact[late]))
    assert err < 1e-9 * 100.0 / abs(z)     # exact sub-steps: rounding only


def test_changing_capacitance_adds_v_dc_dt_current():
    """With the excitation off and a constant voltage, the current is v dC/dt."""
    v0 = 2000.0
    cap = synthetic.sinusoid(1.7e-9, 0.1e-9, 5.0)
    ch = synthetic.ChannelSpec(capacitance=cap, drive=synthetic.constant(v0),
                               excitation_on=synthetic.constant(0.0))
    quiet = synthetic.MonitorSpec(0.0, 0.0, 0.0, 0.0)
    rec = synthetic.simulate(0.2, (ch, ch), monitor=quiet)
    expected = v0 * 0.1e-9 * 2 * math.pi * 5.0 * np.cos(2 * math.pi * 5.0 * rec.t)
    # C is frozen per sub-step (h = 5 us against tau = 26 us): the v dC/dt current is a
    # staircase response, within ~0.5 % of the continuous one (3e-8 A of a 1 mA excitation).
    np.testing.assert_allclose(rec.current[0, 10:], expected[10:], atol=1e-2 * expected.max())


def test_noise_and_quantisation_are_applied_and_seeded():
    a = synthetic.simulate(0.05, seed=7)
    b = synthetic.simulate(0.05, seed=7)
    np.testing.assert_array_equal(a.current, b.current)
    lsb = synthetic.MonitorSpec().current_lsb
    np.testing.assert_allclose(np.round(a.current / lsb) * lsb, a.current, rtol=0, atol=1e-15)
    noise = a.voltage - a.true_voltage
    assert 0.2 < np.std(noise) < 0.4
