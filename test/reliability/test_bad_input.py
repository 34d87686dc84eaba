"""Bad input against the nodes' message handlers, property-based (hypothesis).

The real handlers are called directly, in this process, with generated messages: the RLS
node's ElectricalSamples callback, the EKF node's ActuatorState callback and the driver's
VoltageCommand callback (its pacing thread stopped; blocks are then stepped by hand). The
nodes' publishers are replaced by recorders of what would have gone out. For each generated
stream of good and bad messages:

* no exception escapes a callback;
* every bad message is reported (the handler's own report, and its fault counters on
  /diagnostics);
* no valid data after it is lost: every valid message that follows is processed and its
  output published.
"""
from __future__ import annotations

import math
import time

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from rclpy.serialization import serialize_message
from tplatform_testing import Capture
from tplatform_estimation.rls import synthetic

SETTINGS = settings(max_examples=60, deadline=None, derandomize=True,
                    suppress_health_check=[HealthCheck.function_scoped_fixture,
                                           HealthCheck.too_slow])
TS = 1e-4
N = 10
STAMP0 = 1_765_000_000_000_000_000
FAULTS = ('short_array', 'long_array', 'unequal_arrays', 'nan', 'inf', 'extreme', 'period_zero',
          'period_negative', 'period_nan', 'period_off', 'duplicate', 'reorder', 'missing',
          'time_backwards', 'empty')


# --------------------------------------------------------------------------- RLS node

@pytest.fixture(scope='module')
def rls_node(rclpy_context):
    from tplatform_estimation.nodes.capacitance_estimator import CapacitanceEstimatorNode
    from tplatform_interfaces.msg import ActuatorState
    node = CapacitanceEstimatorNode()
    node._pub = Capture(ActuatorState)
    node._diagnostics.publisher = Capture()
    yield node
    node.destroy_node()


@pytest.fixture(scope='module')
def rc_recording():
    return synthetic.simulate(0.4, (synthetic.ChannelSpec(),
                                    synthetic.ChannelSpec(capacitance=synthetic.constant(1.2e-9))),
                              seed=5)


def electrical(rec, block: int, *, first_sequence: int | None = None, stamp_ns: int | None = None,
               period: float = TS, arrays: list | None = None):
    from tplatform_interfaces.msg import ElectricalSamples
    s = (block % (rec.t.size // N)) * N
    seq = block * N if first_sequence is None else first_sequence
    msg = ElectricalSamples()
    ns = STAMP0 + round(seq * TS * 1e9) if stamp_ns is None else stamp_ns
    msg.header.stamp.sec, msg.header.stamp.nanosec = divmod(ns, 10**9)
    msg.sample_period = period
    msg.first_sequence = seq
    data = arrays or [rec.voltage[0, s:s + N], rec.current[0, s:s + N],
                      rec.voltage[1, s:s + N], rec.current[1, s:s + N]]
    msg.voltage_1, msg.current_1, msg.voltage_2, msg.current_2 = [np.asarray(a, dtype=float).tolist()
                                                                  for a in data]
    return msg


def corrupt(rec, block: int, fault: str, where: int, data, last_stamp_ns: int | None = None
            ) -> list:
    """The message(s) that fault turns block ``block`` into (in arrival order).
    ``last_stamp_ns``: stamp of the block sent before, which a backwards stamp goes behind
    (after one clock jump the estimator re-anchors its time base at the jumped stamps, so a
    second block shifted by the same amount from the nominal time is no jump)."""
    good = [rec.voltage[0], rec.current[0], rec.voltage[1], rec.current[1]]
    s = (block % (rec.t.size // N)) * N
    arrays = [a[s:s + N].copy() for a in good]
    if fault == 'short_array':
        arrays[where % 4] = arrays[where % 4][:-1 - where % (N - 1)]
        return [electrical(rec, block, arrays=arrays)]
    if fault == 'long_array':
        arrays = [np.concatenate([a, a[:1 + where % 5]]) for a in arrays]   # wrong block length
        return [electrical(rec, block, arrays=arrays)]
    if fault == 'unequal_arrays':
        arrays[where % 4] = np.concatenate([arrays[where % 4], [1.0]])
        return [electrical(rec, block, arrays=arrays)]
    if fault in ('nan', 'inf', 'extreme'):
        value = {'nan': math.nan, 'inf': math.inf * (1 if where % 2 else -1),
                 'extreme': data}[fault]
        arrays[where % 4][where % N] = value
        return [electrical(rec, block, arrays=arrays)]
    if fault.startswith('period_'):
        period = {'period_zero': 0.0, 'period_negative': -TS, 'period_nan': math.nan,
                  'period_off': TS * (1.5 + where % 3)}[fault]
        return [electrical(rec, block, period=period)]
    if fault == 'duplicate':
        return [electrical(rec, block), electrical(rec, block)]
    if fault == 'reorder':
        return [electrical(rec, block + 1), electrical(rec, block)]
    if fault == 'missing':
        return [electrical(rec, block + 1)]           # block lost on the way: the next one says so
    if fault == 'time_backwards':
        base = STAMP0 + round((block - 1) * N * TS * 1e9) if last_stamp_ns is None \
            else last_stamp_ns
        return [electrical(rec, block, stamp_ns=base + round(N * TS * 1e9)
                           - (1 + where) * 10_000_000)]
    if fault == 'empty':
        return [electrical(rec, block, arrays=[[], [], [], []])]
    raise AssertionError(fault)


def _counter_total(node) -> int:
    c = node._estimator.counters
    return c.blocks_rejected + sum(c.by_fault.values()) + sum(c.invalid_samples)


@SETTINGS
@given(faults=st.lists(st.tuples(st.sampled_from(FAULTS), st.integers(0, 1000),
                                 st.sampled_from([1e300, -1e300, 1e30, -1e12])),
                       min_size=1, max_size=4))
def test_rls_handler_survives_reports_and_keeps_the_data_after(rls_node, rc_recording, faults):
    node, rec = rls_node, rc_recording
    node._estimator.reset()
    node._pub.messages.clear()
    block = 0
    for _ in range(30):                                  # a settled, valid stream
        node._on_samples(serialize_message(electrical(rec, block)))
        block += 1
    last_stamp = None
    for fault, where, value in faults:
        before = _counter_total(node)
        msgs = corrupt(rec, block, fault, where, value, last_stamp)
        reports = []
        for msg in msgs:
            node._on_samples(serialize_message(msg))                         # must not raise
            reports.extend(node._last.messages)
            last_stamp = msg.header.stamp.sec * 10**9 + msg.header.stamp.nanosec
        assert reports, f'{fault}: not reported by the handler'
        assert _counter_total(node) > before, f'{fault}: not counted for /diagnostics'
        block += 2 if fault in ('reorder', 'missing') else 1
    # valid data after the faults: every block processed and published
    node._pub.messages.clear()
    follow = list(range(block + 5, block + 45))         # after a jump: a reported gap, then clean
    for b in follow:
        node._on_samples(serialize_message(electrical(rec, b)))
        assert node._last.accepted
    out = node._pub.messages
    assert [m.last_sequence for m in out] == [b * N + N - 1 for b in follow]
    assert all(m.valid[0] and m.valid[1] for m in out[-10:])
    # the counters reach /diagnostics
    node._diagnostics.publish()
    status = {s.name: s for s in node._diagnostics.publisher.messages[-1].status}
    values = {kv.key: kv.value for kv in status[f'capacitance_estimator: input /tplatform/electrical'].values}
    assert int(values['blocks_total']) == node._estimator.counters.blocks


# --------------------------------------------------------------------------- EKF node

@pytest.fixture(scope='module')
def ekf_node(rclpy_context):
    from tplatform_estimation.nodes.pose_estimator import PoseEstimatorNode
    from geometry_msgs.msg import PoseWithCovarianceStamped, TwistWithCovarianceStamped
    from tplatform_interfaces.msg import PlatformState
    node = PoseEstimatorNode()
    for name, msg_type in (('_state_pub', PlatformState), ('_pose_pub', PoseWithCovarianceStamped),
                           ('_twist_pub', TwistWithCovarianceStamped)):
        setattr(node, name, Capture(msg_type))
    node._diagnostics.publisher = Capture()
    est = node._estimator
    z = np.zeros(est.model.m)
    est.model.functions.h(np.ascontiguousarray(est.x0), est.model.p, z)      # l_DE at the rest state
    yield node, z
    node.destroy_node()


def actuator_state(t_ns: int, length, voltage, valid=(True, True)):
    from tplatform_interfaces.msg import ActuatorState
    msg = ActuatorState()
    msg.header.stamp.sec, msg.header.stamp.nanosec = divmod(int(t_ns), 10**9)
    msg.last_sequence = 0
    msg.length = [float(v) for v in length]
    msg.drive_voltage = [float(v) for v in voltage]
    msg.valid = [bool(v) for v in valid]
    return msg


EKF_FAULTS = ('nan_length', 'inf_length', 'negative_length', 'huge_length', 'nan_voltage',
              'inf_voltage', 'huge_voltage', 'invalid_flags', 'duplicate', 'time_backwards',
              'time_jump')
BAD_NUMBERS = st.sampled_from([math.nan, math.inf, -math.inf, 1e300, -1e300, -1.0, 0.0])


@SETTINGS
@given(faults=st.lists(st.tuples(st.sampled_from(EKF_FAULTS), st.integers(0, 1), BAD_NUMBERS),
                       min_size=1, max_size=4))
def test_ekf_handler_survives_reports_and_keeps_the_data_after(ekf_node, faults):
    node, z = ekf_node
    est = node._estimator
    est.reset()
    node._origin_ns = None
    pub = node._state_pub
    v = np.array([500.0, 400.0])
    t = STAMP0
    dt = 1_000_000
    for _ in range(20):
        node._on_actuator_state(serialize_message(actuator_state(t, z, v)))
        t += dt
    for fault, j, bad in faults:
        totals = dict(node._diagnostics.counters)
        length, volt, valid, stamp = z.copy(), v.copy(), [True, True], t
        if fault.endswith('_length'):
            length[j] = {'nan_length': math.nan, 'inf_length': math.inf,
                         'negative_length': -0.01, 'huge_length': 1e300}[fault]
        elif fault.endswith('_voltage'):
            volt[j] = {'nan_voltage': math.nan, 'inf_voltage': math.inf,
                       'huge_voltage': 1e300}[fault]
        elif fault == 'invalid_flags':
            valid = [False, False]
        elif fault == 'duplicate':
            stamp = t - dt
        elif fault == 'time_backwards':
            stamp = t - (5 + j) * dt
        elif fault == 'time_jump':
            stamp = t + 10**9                          # 1 s gap: beyond the staleness timeout
        # must not raise
        node._on_actuator_state(serialize_message(actuator_state(stamp, length, volt, valid)))
        changed = {k for k in totals
                   if node._diagnostics.counters[k] != totals[k]} - {'messages',
                                                                     'estimates_published'}
        reported = bool(changed)
        assert reported, f'{fault}: not reported ({est.status.value}: {est.status_text})'
        if fault == 'time_jump':
            t = stamp + dt
        elif fault not in ('duplicate', 'time_backwards'):
            t += dt
    # valid data after the faults: every message processed, an estimate published for each
    n_before = len(pub.messages)
    follow = 50
    for _ in range(follow):
        node._on_actuator_state(serialize_message(actuator_state(t, z, v)))
        t += dt
    out = pub.messages[n_before:]
    assert len(out) >= follow - 1
    assert out[-1].valid and np.all(np.isfinite(out[-1].q))
    stamps = [m.header.stamp.sec * 10**9 + m.header.stamp.nanosec for m in out]
    assert stamps == sorted(stamps)


def test_ekf_counts_missing_actuator_states_from_last_sequence(ekf_node):
    """Steps of last_sequence beyond the learnt block step are counted (input_gaps_total,
    input_missing_total on /diagnostics); a restart of the RLS (sequence back to 0) is not."""
    node, z = ekf_node
    node._estimator.reset()
    node._origin_ns = None
    node._last_seq = node._seq_step = None
    before = dict(node._diagnostics.counters)
    v = np.array([500.0, 400.0])
    seqs = [9, 19, 29, 59, 69, 79, 109, 9, 19]        # 2 missing, 2 missing, RLS restart
    for k, seq in enumerate(seqs):
        msg = actuator_state(STAMP0 + k * 1_000_000, z, v)
        msg.last_sequence = seq
        node._on_actuator_state(serialize_message(msg))
    totals = node._diagnostics.counters
    assert totals['input_gaps'] - before['input_gaps'] == 2
    assert totals['input_missing'] - before['input_missing'] == 4
    values = {kv.key: kv.value
              for kv in node._filter_status(node._diagnostics.state.summary()).values}
    assert int(values['input_missing_total']) == totals['input_missing']
    assert {'latency_p50 [s]', 'latency_p99 [s]', 'latency_max [s]'} <= set(values)


def test_undecodable_messages_are_counted_reported_and_the_stream_goes_on(
        rls_node, rc_recording, ekf_node):
    """Bytes that are not a whole message (truncated, a length beyond the data) are dropped
    with a count and an event on /diagnostics; the next good message is handled as usual."""
    node, rec = rls_node, rc_recording
    node._estimator.reset()
    for block in range(10):
        node._on_samples(serialize_message(electrical(rec, block)))
    good = serialize_message(electrical(rec, 10))
    before = node._diagnostics.counters['undecodable_blocks']
    bad_length = bytearray(good)
    bad_length[36:40] = (10**6).to_bytes(4, 'little')    # voltage_1's sample count
    for data in (good[:30], bytes(bad_length)):
        node._on_samples(data)                            # must not raise
    assert node._diagnostics.counters['undecodable_blocks'] - before == 2
    node._pub.messages.clear()
    node._on_samples(good)
    assert node._last.accepted and node._pub.messages[-1].last_sequence == 10 * N + N - 1
    node._diagnostics.publish()
    status = {s.name: s for s in node._diagnostics.publisher.messages[-1].status}
    text = ' '.join(st.message for st in status.values())
    assert 'not decodable' in text

    ekf, z = ekf_node
    before = ekf._diagnostics.counters['undecodable_inputs']
    published = len(ekf._state_pub.messages)
    state = serialize_message(actuator_state(STAMP0, z, np.array([500.0, 400.0])))
    ekf._on_actuator_state(state[:20])
    assert ekf._diagnostics.counters['undecodable_inputs'] - before == 1
    assert len(ekf._state_pub.messages) == published     # nothing published for it


# --------------------------------------------------------------------------- driver

@pytest.fixture(scope='module')
def driver_node(rclpy_context):
    from rclpy.parameter import Parameter

    from tplatform_hw_sim.nodes.amplifier_sim import AmplifierSim
    from rclpy.lifecycle import TransitionCallbackReturn
    node = AmplifierSim()                         # unconfigured: brought up by hand
    assert node.trigger_configure() == TransitionCallbackReturn.SUCCESS
    assert node.trigger_activate() == TransitionCallbackReturn.SUCCESS
    node.stop()                                   # no pacing thread: blocks are stepped here
    from tplatform_interfaces.msg import CameraMeasurement, ElectricalSamples, VoltageCommand
    for name, msg_type in (('pub_electrical', ElectricalSamples), ('pub_applied', VoltageCommand),
                           ('pub_camera', CameraMeasurement)):
        setattr(node, name, Capture(msg_type))
    node._diagnostics.publisher = Capture()
    # blocks are stepped faster than real time here, so the simulated clock runs ahead of the
    # command receive times: a long timeout keeps the (separately tested) ramp-down out of it
    results = node.set_parameters([Parameter('scenario', value='external'),
                                   Parameter('command_timeout', value=60.0)])
    assert all(r.successful for r in results), results
    yield node
    node.destroy_node()


@SETTINGS
@given(commands=st.lists(st.tuples(
    st.one_of(st.floats(allow_nan=True, allow_infinity=True, width=64),
              st.sampled_from([5000.0, -5000.0, 3000.0, 2900.0, 1e308, -0.0])),
    st.one_of(st.floats(allow_nan=True, allow_infinity=True, width=64),
              st.sampled_from([5000.0, -1.0, 0.0]))), min_size=1, max_size=6))
def test_driver_command_handler_never_exceeds_the_rating(driver_node, commands):
    from tplatform_interfaces.msg import VoltageCommand
    node = driver_node
    limit = float(node.sim.values['drive_voltage_limit'])
    rating = float(node.sim.values['amplifier_rating'])
    for v1, v2 in commands:
        msg = VoltageCommand()
        msg.voltage = [v1, v2]
        rejected_before = node.sim.counters.commands_rejected
        clamped_before = node.sim.counters.commands_clamped
        node._on_command(msg)                                  # must not raise
        bad = not (math.isfinite(v1) and math.isfinite(v2))
        out_of_range = not bad and not (0.0 <= v1 <= limit and 0.0 <= v2 <= limit)
        if bad:
            assert node.sim.counters.commands_rejected == rejected_before + 1
        if out_of_range:
            assert node.sim.counters.commands_clamped == clamped_before + 1
        for _ in range(3):
            out = node.sim.next_block()
            assert np.all(out.applied.voltage <= limit + 1e-9)
            assert np.all(out.applied.voltage >= 0.0)
            assert np.all(node.sim.amplifier_output() <= rating + 1e-9)
    # a valid command after the bad ones is followed
    msg = VoltageCommand()
    msg.voltage = [1000.0, 800.0]
    node._on_command(msg)
    for _ in range(40):                                         # 40 ms at <= 100 kV/s
        out = node.sim.next_block()
    assert out.applied.voltage == pytest.approx([1000.0, 800.0], abs=1.0)
