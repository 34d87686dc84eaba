"""CapacitanceEstimator API: reconfiguration, length map hand-over, warm-up, trace."""
from __future__ import annotations

import numpy as np
import pytest

from tplatform_core.params import ParameterError
from tplatform_estimation.rls import CapacitanceEstimator, LengthMap, SampleTrace, synthetic


@pytest.fixture(scope='module')
def rec():
    return synthetic.simulate(0.2, seed=5)


def feed(est, rec, b0, b1):
    res = None
    for b in range(b0, b1):
        s = b * 10
        res = est.process_block(rec.voltage[0, s:s + 10], rec.current[0, s:s + 10],
                                rec.voltage[1, s:s + 10], rec.current[1, s:s + 10], s,
                                round(s * 1e5), 1e-4)
    return res


def test_reconfigure_keeps_or_resets_as_documented(rec):
    est = CapacitanceEstimator()
    feed(est, rec, 0, 100)
    theta = est.theta
    assert est.reconfigure({'forgetting_factor': 0.95}) is False     # estimate kept
    np.testing.assert_array_equal(est.theta, theta)
    assert est.config.forgetting_factor == 0.95
    assert feed(est, rec, 100, 110).valid.all()
    assert est.reconfigure({'excitation_frequency': 500.0}) is True   # new regression: reset
    assert est.config.window_samples == 20
    assert not np.array_equal(est.theta, theta)


def test_rejected_reconfiguration_changes_nothing(rec):
    est = CapacitanceEstimator()
    feed(est, rec, 0, 50)
    before = est.config
    with pytest.raises(ParameterError, match='excitation_frequency'):
        est.reconfigure({'excitation_frequency': 7000.0})
    with pytest.raises(ParameterError, match='forgetting_factor'):
        est.reconfigure({'forgetting_factor': 'fast'})
    assert est.config == before
    assert feed(est, rec, 50, 60).valid.all()


def test_length_map_applies_to_held_and_new_estimates(rec):
    est = CapacitanceEstimator()
    res = feed(est, rec, 0, 100)
    assert np.isnan(res.length).all()
    coeffs = np.zeros((2, 2, 4))
    coeffs[:, 1, 0] = 0.022          # 22 mm per nF
    lmap = LengthMap(coeffs)
    est.set_length_map(lmap)
    res = feed(est, rec, 100, 101)
    np.testing.assert_allclose(res.length, 0.022 * res.capacitance / 1e-9, rtol=1e-12)
    est.set_length_map(None)
    assert np.isnan(feed(est, rec, 101, 102).length).all()


def test_warm_up_leaves_state_untouched(rec):
    est = CapacitanceEstimator()
    feed(est, rec, 0, 20)
    theta, cov = est.theta, est.covariance
    est.warm_up()
    np.testing.assert_array_equal(est.theta, theta)
    np.testing.assert_array_equal(est.covariance, cov)
    assert feed(est, rec, 20, 21).faults == 0


def test_trace_capacity_is_checked(rec):
    est = CapacitanceEstimator()
    with pytest.raises(ValueError, match='trace capacity'):
        est.process_block(rec.voltage[0, :10], rec.current[0, :10], rec.voltage[1, :10],
                          rec.current[1, :10], 0, 0, 1e-4, SampleTrace.allocate(5))
    with pytest.raises(ValueError, match='shape'):
        est.process_recording(rec.voltage[0], rec.current[0], 1e-4)
