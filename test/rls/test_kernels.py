"""Compiled pieces of the RLS: covariance bound and exact recovery on noise-free data."""
from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from tplatform_estimation.rls import CapacitanceEstimator, kernels
from tplatform_estimation.rls.estimator import SampleTrace


@settings(max_examples=200, deadline=None)
@given(st.floats(-8, 10), st.floats(-8, 10), st.floats(0, math.pi), st.floats(1, 4),
       st.floats(4, 9))
def test_bound_covariance_clips_eigenvalues(log_l1, log_l2, angle, log_lo, log_hi):
    l1, l2 = 10.0 ** log_l1, 10.0 ** log_l2
    u = np.array([math.cos(angle), math.sin(angle)])
    w = np.array([-u[1], u[0]])
    p = l1 * np.outer(u, u) + l2 * np.outer(w, w)
    cov = p[None].copy()
    lo, hi = 10.0 ** log_lo, 10.0 ** log_hi
    acted = kernels._bound_covariance(cov, 0, lo, hi)
    expected = np.clip([l1, l2], lo, hi)
    want = expected[0] * np.outer(u, u) + expected[1] * np.outer(w, w)
    margin = 1e-6
    clearly_inside = all(lo * (1 + margin) < x < hi * (1 - margin) for x in (l1, l2))
    clearly_outside = any(x < lo * (1 - margin) or x > hi * (1 + margin) for x in (l1, l2))
    if clearly_inside or clearly_outside:
        assert acted == clearly_outside
    np.testing.assert_allclose(cov[0], want, rtol=1e-6, atol=1e-9 * hi)
    np.testing.assert_allclose(cov[0], cov[0].T)
    # the scalar form used inside the RLS loop gives the same matrix
    a, b, d, acted2 = kernels._bound2(p[0, 0], p[0, 1], p[1, 1], lo, hi)
    np.testing.assert_allclose([[a, b], [b, d]], cov[0], rtol=1e-12, atol=1e-12 * hi)
    assert acted2 == acted


def test_noise_free_rc_is_identified_exactly():
    """Pure f_e sinusoid through an RC series: (18) with prewarping is exact, so RLS must
    return R and C to rounding, for both channels independently."""
    ts, fe = 1e-4, 1000.0
    k = np.arange(4000)
    w = 2 * np.pi * fe
    out = []
    for r, c in ((12e3, 1.2e-9), (30e3, 2.5e-9)):
        z = r + 1 / (1j * w * c)                     # impedance at f_e
        i_amp = 100.0 / abs(z)
        phase = -np.angle(z)
        v = 1500.0 + 100.0 * np.sin(w * k * ts)
        i = i_amp * np.sin(w * k * ts + phase)
        out.append((v, i, r, c))
    est = CapacitanceEstimator({'residual_clip': 0.0, 'outlier_threshold': 0.0})
    trace = SampleTrace.allocate(k.size)
    res = est.process_block(out[0][0], out[0][1], out[1][0], out[1][1], 0, 0, ts, trace)
    for j in range(2):
        assert res.capacitance[j] == pytest.approx(out[j][3], rel=1e-9)
        assert res.resistance[j] == pytest.approx(out[j][2], rel=1e-7)
        assert res.valid[j]
        assert res.excitation_amplitude[j] == pytest.approx(100.0 / math.sqrt(2), rel=1e-9)
        assert res.drive_voltage[j] == pytest.approx(1500.0, abs=1e-9)
    assert np.all(trace.valid[:, 100:])


def test_block_size_does_not_change_the_result():
    """One call over 1000 samples or 100 calls of 10: the same numbers (state carried exactly)."""
    from tplatform_estimation.rls import synthetic
    rec = synthetic.simulate(0.1, seed=3)
    a = CapacitanceEstimator()
    ra = a.process_block(rec.voltage[0], rec.current[0], rec.voltage[1], rec.current[1], 0, 0, 1e-4)
    b = CapacitanceEstimator()
    for s in range(0, 1000, 10):
        rb = b.process_block(rec.voltage[0, s:s + 10], rec.current[0, s:s + 10],
                             rec.voltage[1, s:s + 10], rec.current[1, s:s + 10], s,
                             round(s * 1e5), 1e-4)
    np.testing.assert_array_equal(ra.capacitance, rb.capacitance)
    np.testing.assert_array_equal(ra.resistance, rb.resistance)
    np.testing.assert_array_equal(ra.drive_voltage, rb.drive_voltage)
    np.testing.assert_array_equal(a.covariance, b.covariance)


def test_kernel_status_bits_match_channel_status():
    from tplatform_estimation.rls.status import INFORMATIONAL_STATUS, ChannelStatus
    for name in ('NO_EXCITATION', 'SETTLING', 'OUT_OF_RANGE', 'NO_DATA', 'COVARIANCE_BOUNDED',
                 'NUMERIC'):
        assert getattr(kernels, 'ST_' + name) == int(ChannelStatus[name]), name
    assert kernels.ST_INFORMATIONAL == int(INFORMATIONAL_STATUS)
