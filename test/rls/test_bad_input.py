"""Bad input to the estimator core: each fault is detected, reported with a text, and handled
without corrupting the estimate (issue 5, 'Bad input')."""
from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from tplatform_estimation.rls import CapacitanceEstimator, InputFault, synthetic
from tplatform_estimation.rls.status import ChannelStatus

TS = 1e-4
N = 10


@pytest.fixture(scope='module')
def rec():
    chs = (synthetic.ChannelSpec(),
           synthetic.ChannelSpec(capacitance=synthetic.sinusoid(1.2e-9, 0.05e-9, 3.0)))
    return synthetic.simulate(0.4, chs, seed=11)


def block(rec, b, n=N):
    s = b * N
    return (rec.voltage[0, s:s + n].copy(), rec.current[0, s:s + n].copy(),
            rec.voltage[1, s:s + n].copy(), rec.current[1, s:s + n].copy())


def feed(est, rec, blocks):
    """Feed clean blocks ``blocks`` (an iterable of block indices); last result."""
    res = None
    for b in blocks:
        res = est.process_block(*block(rec, b), b * N, stamp(b), TS)
    return res


def stamp(b):
    return 1_000_000_000 + round(b * N * TS * 1e9)


def assert_good(res, rec, tol=0.005, shift=0):
    k = res.last_sequence + shift     # shift: recording index minus stream sequence
    for j in range(2):
        assert res.valid[j], res.channel_status
        assert res.capacitance[j] == pytest.approx(rec.capacitance[j, k], rel=tol)


@pytest.fixture
def warm(rec):
    est = CapacitanceEstimator()
    assert_good(feed(est, rec, range(100)), rec)
    return est


@pytest.mark.parametrize('bad', [math.nan, math.inf, -math.inf, 1e300])
def test_invalid_sample_is_skipped_and_pair_restarts(rec, warm, bad):
    v1, i1, v2, i2 = block(rec, 100)
    i1[4] = bad
    res = warm.process_block(v1, i1, v2, i2, 100 * N, stamp(100), TS)
    assert res.accepted
    assert res.faults == InputFault.INVALID_SAMPLE
    assert 'non-finite' in res.messages[0]
    assert list(res.invalid_samples) == [1, 0]
    # 10 pairs per block (the first uses the previous block's last sample); pairs (3,4)
    # and (4,5) are lost on actuator 1 only
    assert list(res.updates) == [8, 10]
    assert not res.valid[0] and ChannelStatus.SETTLING in res.channel_status[0]
    assert res.valid[1] and res.channel_status[1] == ChannelStatus.NONE
    assert np.all(np.isfinite(res.capacitance))
    assert_good(feed(warm, rec, range(101, 105)), rec)
    assert warm.counters.invalid_samples == [1, 0]


def test_all_samples_invalid(rec, warm):
    v1, i1, v2, i2 = block(rec, 100)
    v2[:] = math.nan
    res = warm.process_block(v1, i1, v2, i2, 100 * N, stamp(100), TS)
    assert res.invalid_samples[1] == N
    assert ChannelStatus.NO_DATA in res.channel_status[1] and not res.valid[1]
    assert res.valid[0]
    assert_good(feed(warm, rec, range(101, 106)), rec)


def test_unequal_lengths_rejected_then_gap(rec, warm):
    theta = warm.theta
    v1, i1, v2, i2 = block(rec, 100)
    res = warm.process_block(v1[:9], i1, v2, i2, 100 * N, stamp(100), TS)
    assert not res.accepted and res.faults == InputFault.UNEQUAL_LENGTHS
    assert 'lengths differ' in res.messages[0]
    assert not res.valid.any()
    np.testing.assert_array_equal(warm.theta, theta)          # estimate untouched
    res = feed(warm, rec, [101])
    assert res.faults == InputFault.SEQUENCE_GAP and res.lost_samples == N
    assert_good(feed(warm, rec, range(102, 106)), rec)


def test_two_dimensional_array_rejected(rec, warm):
    v1, i1, v2, i2 = block(rec, 100)
    res = warm.process_block(v1.reshape(2, 5), i1, v2, i2, 100 * N, stamp(100), TS)
    assert not res.accepted and InputFault.UNEQUAL_LENGTHS in res.faults


def test_wrong_block_length_processed_and_reported(rec, warm):
    v1, i1, v2, i2 = block(rec, 100, n=7)
    res = warm.process_block(v1, i1, v2, i2, 100 * N, stamp(100), TS)
    assert res.accepted and res.faults == InputFault.BLOCK_LENGTH_MISMATCH
    assert res.last_sequence == 100 * N + 6
    assert res.stamp_ns == stamp(100) + round(6 * TS * 1e9)
    # the stream continues at sample 1007 without a gap
    s = 100 * N + 7
    res = warm.process_block(rec.voltage[0, s:s + N], rec.current[0, s:s + N],
                             rec.voltage[1, s:s + N], rec.current[1, s:s + N], s,
                             1_000_000_000 + round(s * TS * 1e9), TS)
    assert res.faults == InputFault.NONE
    assert_good(res, rec)


def test_empty_block(rec, warm):
    e = np.zeros(0)
    res = warm.process_block(e, e, e, e, 100 * N, stamp(100), TS)
    assert not res.accepted and res.faults == InputFault.EMPTY_BLOCK
    assert feed(warm, rec, [100]).faults == InputFault.NONE


def test_sequence_gap_restarts_regression_cleanly(rec):
    est = CapacitanceEstimator()
    feed(est, rec, range(100))
    res = feed(est, rec, [105])                                # blocks 100..104 lost
    assert res.faults == InputFault.SEQUENCE_GAP and res.lost_samples == 5 * N
    assert 'expected 1000, got 1050' in res.messages[0]
    # no update uses a pair across the gap; the monitor window refills first
    assert list(res.updates) == [0, 0]
    assert not res.valid.any()
    assert est.counters.lost_samples == 5 * N
    assert_good(feed(est, rec, range(106, 110)), rec)

    # The same data without the gap being known (contiguous sequence numbers): the false
    # pair across the jump is used, which the clean restart avoids.
    naive = CapacitanceEstimator()
    feed(naive, rec, range(100))
    naive.process_block(*block(rec, 105), 100 * N, stamp(100), TS)
    assert naive.theta[0, 0] != est.theta[0, 0]


def test_duplicate_block_rejected(rec, warm):
    theta, cov = warm.theta, warm.covariance
    res = warm.process_block(*block(rec, 99), 99 * N, stamp(99), TS)
    assert not res.accepted and res.faults == InputFault.DUPLICATE_BLOCK
    assert 'duplicate' in res.messages[0]
    np.testing.assert_array_equal(warm.theta, theta)
    np.testing.assert_array_equal(warm.covariance, cov)
    assert feed(warm, rec, [100]).faults == InputFault.NONE


def test_reordered_blocks(rec, warm):
    res = feed(warm, rec, [101])                               # 101 overtakes 100
    assert res.faults == InputFault.SEQUENCE_GAP
    res = feed(warm, rec, [100])                               # late block: rejected
    assert not res.accepted and res.faults == InputFault.REORDERED_BLOCK
    assert 'out-of-order' in res.messages[0]
    res = feed(warm, rec, [102])
    assert res.faults == InputFault.NONE
    assert_good(feed(warm, rec, range(103, 106)), rec)


def test_overlapping_block_processes_only_new_samples(rec, warm):
    s = 100 * N - 4
    res = warm.process_block(rec.voltage[0, s:s + N], rec.current[0, s:s + N],
                             rec.voltage[1, s:s + N], rec.current[1, s:s + N], s,
                             1_000_000_000 + round(s * TS * 1e9), TS)
    assert res.accepted and res.faults == InputFault.REORDERED_BLOCK
    assert list(res.updates) == [6, 6]                         # the 4 old samples skipped
    assert res.last_sequence == s + N - 1
    ref = CapacitanceEstimator()
    feed(ref, rec, range(100))
    ref.process_block(*(x[:6] for x in block(rec, 100)), 100 * N, stamp(100), TS)
    np.testing.assert_array_equal(warm.theta, ref.theta)


def test_stream_restart_at_zero(rec, warm):
    res = warm.process_block(*block(rec, 100), 0, stamp(100), TS)
    assert res.accepted and res.faults == InputFault.SEQUENCE_RESET
    assert res.last_sequence == N - 1
    s = N
    res = warm.process_block(*block(rec, 101), s, stamp(101), TS)
    assert res.faults == InputFault.NONE
    assert_good(feed_from(warm, rec, 102, 106, offset=-100 * N), rec, tol=0.005, shift=100 * N)


def feed_from(est, rec, b0, b1, offset):
    res = None
    for b in range(b0, b1):
        res = est.process_block(*block(rec, b), b * N + offset, stamp(b), TS)
    return res


def test_resync_after_old_blocks(rec, warm):
    limit = warm.config.resync_after_blocks
    for m in range(limit - 1):
        res = warm.process_block(*block(rec, 100 + m), 7 + m * N, stamp(100 + m), TS)
        assert not res.accepted and res.faults == InputFault.REORDERED_BLOCK
    res = warm.process_block(*block(rec, 100 + limit - 1), 7 + (limit - 1) * N,
                             stamp(100 + limit - 1), TS)
    assert res.accepted and res.faults == InputFault.SEQUENCE_RESET
    assert 'stream restart' in res.messages[0]


def test_clock_jump_reported_estimate_unaffected(rec, warm):
    ref = CapacitanceEstimator()
    feed(ref, rec, range(100))
    jump = 50_000_000                                           # +50 ms
    res = warm.process_block(*block(rec, 100), 100 * N, stamp(100) + jump, TS)
    ref_res = ref.process_block(*block(rec, 100), 100 * N, stamp(100), TS)
    assert res.accepted and res.faults == InputFault.CLOCK_JUMP
    assert '+50.000 ms' in res.messages[0]
    np.testing.assert_array_equal(res.capacitance, ref_res.capacitance)
    assert res.valid.all()
    assert res.stamp_ns == stamp(100) + jump + round(9 * TS * 1e9)
    # the new time base is followed without further reports
    res = warm.process_block(*block(rec, 101), 101 * N, stamp(101) + jump, TS)
    assert res.faults == InputFault.NONE


@pytest.mark.parametrize('period', [0.0, -1e-4, math.nan, math.inf, 'abc', None])
def test_bad_sample_period_rejected(rec, warm, period):
    res = warm.process_block(*block(rec, 100), 100 * N, stamp(100), period)
    assert not res.accepted and res.faults == InputFault.BAD_SAMPLE_PERIOD
    assert 'sample_period' in res.messages[0]
    assert feed(warm, rec, [100]).faults == InputFault.NONE


def test_mismatched_sample_period_rejected(rec, warm):
    res = warm.process_block(*block(rec, 100), 100 * N, stamp(100), 2e-4)
    assert not res.accepted and res.faults == InputFault.SAMPLE_PERIOD_MISMATCH
    res = warm.process_block(*block(rec, 100), 100 * N, stamp(100), 1.00001e-4)   # within tolerance
    assert res.accepted and res.faults == InputFault.NONE


def test_counters_and_reset(rec, warm):
    warm.process_block(*block(rec, 99), 99 * N, stamp(99), TS)
    warm.process_block(*block(rec, 99), 99 * N, stamp(99), TS)
    assert warm.counters.by_fault == {'duplicate_block': 2}
    assert warm.counters.blocks_rejected == 2
    warm.reset()
    assert warm.counters.blocks == 0
    res = feed(warm, rec, [0])            # a new stream from scratch, no complaint
    assert res.faults == InputFault.NONE and not res.valid.any()


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(st.lists(st.tuples(
    st.integers(0, 14),                                     # block length
    st.integers(-30, 40),                                   # sequence step
    st.integers(-3, 3),                                     # stamp error [ms]
    st.sampled_from([1e-4, 1e-4, 1e-4, 0.0, -1.0, math.nan, 3e-4]),
    st.lists(st.sampled_from([0.0, 0.0, 0.0, math.nan, math.inf, 1e308]), min_size=4, max_size=4),
), min_size=1, max_size=25))
def test_arbitrary_garbage_never_crashes_or_lies(rec, blocks):
    est = CapacitanceEstimator()
    feed(est, rec, range(60))
    seq = 60 * N
    b = 60
    for n, step, jump_ms, period, spikes in blocks:
        seq = max(0, seq + step)
        arrays = [x.copy() for x in block(rec, b % 390, n)]
        for a, spike in zip(arrays, spikes):
            if a.size and spike:
                a[a.size // 2] = spike
        res = est.process_block(*arrays, seq, stamp(b) + jump_ms * 1_000_000, period)
        b += 1
        seq += n
        for j in range(2):
            if res.valid[j]:
                assert np.isfinite(res.capacitance[j]) and np.isfinite(res.resistance[j])
                assert 1e-11 <= res.capacitance[j] <= 1e-7
        assert (res.faults == InputFault.NONE) == (len(res.messages) == 0)
    # and it still converges on clean data afterwards
    est2_res = None
    for k in range(40):
        s = seq + k * N
        bb = 200 + k
        est2_res = est.process_block(*block(rec, bb), s, stamp(b + k) + 0, TS)
    assert est2_res.valid.all()
