"""The compiled whole-run chain gives the node-order chain's numbers bit for bit: on
committed bags, on a block stream with every fault the RLS handles (invalid samples, gaps,
duplicates, reordering, overlap, a rejected period, a sequence restart, input gaps that
re-initialise the filter), and through the filter's Python paths (bad input, recovery
after a divergence alarm)."""
from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from tplatform_testing import ROOT
from tplatform_estimation.ekf.estimator import PoseEstimator
from tplatform_estimation.ekf.stream import PUBLISH_WITHOUT_STEP, published, run_stream
from tplatform_estimation.evaluation.chain import (SelfSensingChain, estimate_stamp_ns,
                                                   estimate_stamps_ns)
from tplatform_estimation.evaluation.recording import load_recording
from tplatform_estimation.evaluation.stream_chain import (COMPILED, REFERENCE, run_chain,
                                                          stacked_blocks)
from tplatform_estimation.rls import kernels as rk

BAGS = ROOT / 'bags'
ACTUATOR_FIELDS = ('stamp_ns', 'capacitance', 'resistance', 'length', 'drive_voltage', 'valid')
ESTIMATE_FIELDS = ('stamp_ns', 'stamp', 'q', 'q_dot', 'valid', 'pose_covariance')


def assert_same_as_reference(rec, inputs, lmap, configs):
    """run_chain against SelfSensingChain.feed: every array equal (NaN where NaN)."""
    got = run_chain(rec, inputs.rls, lmap, configs)
    assert got.path == COMPILED
    ref = SelfSensingChain(inputs.rls, lmap, configs)
    ref.feed(rec)
    act = ref.actuator_trace()
    for f in ACTUATOR_FIELDS:
        np.testing.assert_array_equal(getattr(got.actuator, f), getattr(act, f), err_msg=f)
    assert got.actuator.rejected_blocks == act.rejected_blocks
    for label in configs:
        want, have = ref.estimate_trace(label), got.estimates[label]
        for f in ESTIMATE_FIELDS:
            np.testing.assert_array_equal(getattr(have, f), getattr(want, f),
                                          err_msg=f'{label} {f}')
        assert have.status == want.status
        assert [(e.t, e.reason, e.source) for e in have.recoveries] == \
            [(e.t, e.reason, e.source) for e in want.recoveries]
    return got, act


@pytest.fixture(scope='module')
def setup():
    from tplatform_estimation.evaluation.inputs import load_inputs
    inputs = load_inputs()
    assert inputs.length_map is not None
    return inputs, inputs.length_map, inputs.table_estimators()


@pytest.mark.parametrize('scenario', ['steps', 'manual_pushing'])
def test_committed_bag_bit_identical(setup, scenario):
    inputs, lmap, configs = setup
    got, act = assert_same_as_reference(load_recording(BAGS / scenario, max_duration=12.0),
                                        inputs, lmap, configs)
    # the compiled loop did the work: Python for the first measurement and the few that
    # the online step handles in Python (recoveries, bad input)
    for label in configs:
        assert 1 <= got.python_steps[label] <= 1 + act.stamp_ns.shape[0] // 100, label


def damaged(rec):
    """A copy of ``rec`` with every kind of block fault the capacitance estimator handles."""
    v = [a.copy() for a in rec.voltage]
    i = [a.copy() for a in rec.current]
    seq = [int(s) for s in rec.first_sequence]
    stamp = [int(s) for s in rec.stamp_ns]
    period = [float(p) for p in rec.sample_period]
    v[100][0, 3] = np.nan                      # invalid samples: skipped, pair restarted
    i[101][1, 5] = np.inf
    for b in range(400, 460):                  # actuator 1 without valid samples for 60 ms
        v[b][0, :] = np.nan
    period[900] = 2.0 * period[900]            # sample period mismatch: rejected
    seq[1000] -= 5                             # overlap: the new tail is used
    rows = list(range(len(v)))
    rows[700], rows[701] = 701, 700            # reordered: a gap, then an old block
    rows = rows[:500] + [500] + rows[500:]     # duplicate
    rows = [r for r in rows if not 300 <= r < 310]      # 10 ms gap: regression restart
    rows = [r for r in rows if not 1200 <= r < 1400]    # 0.2 s gap: the filter re-initialises
    pick = lambda xs: [xs[r] for r in rows]  # noqa: E731
    seq = pick(seq)
    restart = rows.index(1800)                 # the driver restarts: sequence back at 0
    seq = seq[:restart] + [s - seq[restart] for s in seq[restart:]]
    return dataclasses.replace(
        rec, voltage=pick(v), current=pick(i),
        first_sequence=np.array(seq, dtype=np.uint64),
        stamp_ns=np.array(pick(stamp), dtype=np.int64),
        sample_period=np.array(pick(period)))


def test_faulty_block_stream_bit_identical(setup):
    inputs, lmap, configs = setup
    rec = damaged(load_recording(BAGS / 'steps', max_duration=2.5))
    got, act = assert_same_as_reference(rec, inputs, lmap, configs)
    actions = set(got.actuator_actions.tolist())
    assert {rk.SEQ_GAP, rk.SEQ_DUPLICATE, rk.SEQ_OUT_OF_ORDER, rk.SEQ_OVERLAP, rk.SEQ_RESET,
            rk.SEQ_REJECTED} <= actions
    assert act.rejected_blocks == 3 and not act.valid[:, 0].all()
    for label, est in got.estimates.items():
        assert any(e.reason.startswith('input gap') for e in est.recoveries), label
        assert got.python_steps[label] > 1


def test_python_paths_of_the_filter_bit_identical(setup):
    """Bad input u, a time not after the previous one and divergence alarms (recovery after
    RUN_FATAL) go through PoseEstimator.step; the rows equal K calls of step."""
    inputs, lmap, configs = setup
    rec = load_recording(BAGS / 'manual_pushing', max_duration=3.0)
    act = run_chain(rec, inputs.rls, lmap, {}).actuator
    t = (act.stamp_ns - act.stamp_ns[0]) * 1e-9
    z = act.length.copy()
    u = act.drive_voltage ** 2
    u[200] = np.nan                            # invalid input: previous input held
    u[201, 1] = -1.0
    t[600] = t[599]                            # not after the previous one: dropped
    z[800:820, 1] = 1.0                        # implausible length: partial input
    z[1000:1400] += 2e-3                       # a length offset the model cannot follow
    for label, cfg in configs.items():
        # an alarm level the offset exceeds: divergence alarms, recoveries
        cfg = cfg.replace(nis_alarm_level=3.0, nis_alarm_duration=0.01)
        ref = PoseEstimator(cfg)
        want = []
        for k in range(t.shape[0]):
            rep = ref.step(float(t[k]), z[k], u[k], [bool(b) for b in act.valid[k]])
            if rep.steps > 0 or rep.status in PUBLISH_WITHOUT_STEP:
                e = ref.estimate()
                want.append((e.t, e.q, e.q_dot, e.covariance, e.valid, rep.status.value))
        est = PoseEstimator(cfg)
        rows = run_stream(est, t, z, u, act.valid)
        x6, cov = published(est, rows)
        assert len(ref.recoveries) >= 2, label
        assert len(want) == rows.t.shape[0]
        np.testing.assert_array_equal(rows.t, [w[0] for w in want])
        np.testing.assert_array_equal(x6[:, :3], [w[1] for w in want])
        np.testing.assert_array_equal(x6[:, 3:], [w[2] for w in want])
        np.testing.assert_array_equal(cov, [w[3] for w in want])
        np.testing.assert_array_equal(rows.valid, [w[4] for w in want])
        assert rows.status_values() == [w[5] for w in want]
        assert [(e.t, e.reason) for e in est.recoveries] == \
            [(e.t, e.reason) for e in ref.recoveries]
        np.testing.assert_array_equal(est.x, ref.x)
        np.testing.assert_array_equal(est.P, ref.P)


def test_a_bag_of_one_block_length_is_read_as_one_array_that_the_chain_takes_as_it_is():
    rec = load_recording(BAGS / 'steps', max_duration=0.5)
    assert isinstance(rec.voltage, np.ndarray) and rec.voltage.shape == (rec.blocks, 2, 10)
    assert rec.current.shape == rec.voltage.shape
    volts, amps = stacked_blocks(rec)
    assert volts is rec.voltage and amps is rec.current
    # the same blocks as lists: stacked into equal arrays
    lists = dataclasses.replace(rec, voltage=list(rec.voltage), current=list(rec.current))
    v2, i2 = stacked_blocks(lists)
    np.testing.assert_array_equal(v2, volts)
    np.testing.assert_array_equal(i2, amps)


def test_blocks_of_different_lengths_run_the_reference_chain(setup):
    inputs, lmap, configs = setup
    rec = load_recording(BAGS / 'steps', max_duration=0.5)
    rec = dataclasses.replace(rec, voltage=[a[:, :-1] if b == 7 else a
                                            for b, a in enumerate(rec.voltage)],
                              current=[a[:, :-1] if b == 7 else a
                                       for b, a in enumerate(rec.current)])
    got = run_chain(rec, inputs.rls, lmap, configs)
    assert got.path == REFERENCE and 'different lengths' in got.reason
    assert got.estimates['EKF2'].stamp_ns.shape[0] > 400


def test_stamps_of_a_whole_run_are_the_nodes_stamps():
    # ties at half a nanosecond round to even in both; times of a long run and odd grids
    rng = np.random.default_rng(3)
    t = np.concatenate([np.arange(8) * 0.5e-9, rng.uniform(0.0, 3600.0, 2000),
                        np.arange(2000) * 1e-3, np.arange(100) * (1.0 / 3200.0)])
    origin = 1_766_000_000_123_456_789
    got = estimate_stamps_ns(t, origin)
    assert got.dtype == np.int64
    assert got.tolist() == [estimate_stamp_ns(float(x), origin) for x in t]
