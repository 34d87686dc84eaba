"""tplatform_core.cdr against rclpy's own serialization: the templates' bytes are read by
rclpy as the message they stand for, with rclpy's size and field positions; the readers
read what rclpy wrote; bad bytes are refused."""
from __future__ import annotations

import math

import numpy as np
import pytest
from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import PoseWithCovarianceStamped, TwistWithCovarianceStamped
from rclpy.serialization import deserialize_message, serialize_message
from tplatform_interfaces.msg import (ActuatorState, CameraMeasurement, ElectricalSamples,
                                      PlatformState, VoltageCommand)

from tplatform_core.cdr import CdrError, MessageReader, MessageTemplate

RNG = np.random.default_rng(5)


def assert_same_wire(template: MessageTemplate, msg) -> None:
    """``template``'s bytes are ``msg`` as rclpy writes it: the same bytes in every
    field and length field (Fast CDR leaves its alignment padding uninitialised), and rclpy
    reads them back as ``msg``."""
    mine, theirs = template.tobytes(), serialize_message(msg)
    # rmw sizes serialize_message's buffer by its estimate, which may exceed the content
    assert len(theirs) >= len(mine)
    for f in template.fields.values():
        end = f.offset + f.count * f.dtype.itemsize
        assert mine[f.offset:end] == theirs[f.offset:end], f.path
    assert mine[:4] == theirs[:4]
    assert deserialize_message(mine, type(msg)) == msg


def electrical(n: int, frame: str = '') -> ElectricalSamples:
    msg = ElectricalSamples()
    msg.header.stamp.sec, msg.header.stamp.nanosec = 1_797_000_123, 999_999_999
    msg.header.frame_id = frame
    msg.sample_period = 1e-4
    msg.first_sequence = 2**64 - 1
    for name in ('voltage_1', 'current_1', 'voltage_2', 'current_2'):
        setattr(msg, name, RNG.normal(size=n).tolist())
    return msg


@pytest.mark.parametrize('n, frame', [(10, ''), (0, ''), (1, 'a'), (33, 'tplatform_base')])
def test_electrical_template_writes_rclpys_bytes_and_reader_reads_them(n, frame):
    msg = electrical(n, frame)
    tpl = MessageTemplate(ElectricalSamples, {f: n for f in ('voltage_1', 'current_1',
                                                               'voltage_2', 'current_2')}
                          | {'header.frame_id': frame})
    tpl.set_stamp(1_797_000_123 * 10**9 + 999_999_999)
    tpl.set('sample_period', 1e-4)
    tpl.set('first_sequence', 2**64 - 1)
    for name in ('voltage_1', 'current_1', 'voltage_2', 'current_2'):
        tpl[name][:] = getattr(msg, name)
    assert_same_wire(tpl, msg)
    got = MessageReader(ElectricalSamples).read(serialize_message(msg))
    assert got['header.stamp.sec'][0] == 1_797_000_123
    assert got['header.stamp.nanosec'][0] == 999_999_999
    assert got['header.frame_id'].tobytes().decode() == frame
    assert int(got['first_sequence'][0]) == 2**64 - 1
    for name in ('voltage_1', 'current_1', 'voltage_2', 'current_2'):
        np.testing.assert_array_equal(got[name], np.asarray(getattr(msg, name)))


def test_fixed_layout_messages_match_rclpy_both_ways():
    st = PlatformState()
    st.header.frame_id = 'tplatform_base'
    st.q = [1e-3, -0.0, math.pi]
    st.q_dot = [5e-324, -1.5, 2.0]
    st.covariance = RNG.normal(size=36).tolist()
    st.model = 'EKF3'
    st.innovation = [1e-9, -2e-9]
    st.nis = 3.25
    st.valid = True
    tpl = MessageTemplate(PlatformState, {'header.frame_id': 'tplatform_base', 'model': 'EKF3'})
    for name in ('q', 'q_dot', 'covariance', 'innovation'):
        tpl[name][:] = getattr(st, name)
    tpl.set('nis', 3.25)
    tpl.set('valid', 1)
    assert_same_wire(tpl, st)
    back = deserialize_message(tpl.tobytes(), PlatformState)
    assert back.model == 'EKF3' and back.valid and math.copysign(1, back.q[1]) < 0

    act = ActuatorState()
    act.last_sequence = 123456789
    act.length = [0.0123, 0.0456]
    act.valid = [True, False]
    tpl = MessageTemplate(ActuatorState)
    tpl.set('last_sequence', 123456789)
    tpl['length'][:] = act.length
    tpl['valid'][:] = [1, 0]
    assert_same_wire(tpl, act)
    got = MessageReader(ActuatorState).read(serialize_message(act))
    assert list(got['valid']) == [1, 0] and got['length'][1] == 0.0456

    for msg_type, frame in ((PoseWithCovarianceStamped, 'tplatform_base'),
                            (TwistWithCovarianceStamped, 'tplatform_base'),
                            (CameraMeasurement, 'tplatform_base'), (VoltageCommand, '')):
        msg = msg_type()
        msg.header.frame_id = frame
        tpl = MessageTemplate(msg_type, {'header.frame_id': frame})
        assert_same_wire(tpl, msg)
    pose = PoseWithCovarianceStamped()
    pose.pose.pose.position.x = 0.015
    pose.pose.pose.orientation.w = 0.5
    pose.pose.covariance = RNG.normal(size=36).tolist()
    tpl = MessageTemplate(PoseWithCovarianceStamped, {'header.frame_id': ''})
    tpl.set('pose.pose.position.x', 0.015)
    tpl.set('pose.pose.orientation.w', 0.5)
    tpl['pose.covariance'][:] = pose.pose.covariance
    assert_same_wire(tpl, pose)


def test_a_known_shape_is_rechecked_and_bad_bytes_are_refused():
    reader = MessageReader(ElectricalSamples)
    good = serialize_message(electrical(10))
    reader.read(good)
    # same size, other shape: voltage_1 with 11 samples, current_1 with 9
    odd = electrical(10)
    odd.voltage_1 = [0.0] * 11
    odd.current_1 = [0.0] * 9
    data = serialize_message(odd)
    assert len(data) == len(good)
    got = reader.read(data)
    assert got['voltage_1'].size == 11 and got['current_1'].size == 9
    with pytest.raises(CdrError, match='truncated|beyond'):
        reader.read(good[:-9])
    with pytest.raises(CdrError, match='beyond'):
        bad = bytearray(good)
        bad[36:40] = (10**6).to_bytes(4, 'little')     # voltage_1 length
        reader.read(bytes(bad))
    with pytest.raises(CdrError, match='little-endian'):
        reader.read(b'\x00\x00\x00\x00' + good[4:])


def test_unsupported_and_unknown_fields_are_named():
    with pytest.raises(CdrError, match='not supported'):
        MessageTemplate(DiagnosticArray)
    with pytest.raises(CdrError, match='no field'):
        MessageTemplate(PlatformState, {'modell': 'EKF2'})


def test_template_views_are_aligned_writable_and_shared():
    tpl = MessageTemplate(PlatformState, {'header.frame_id': 'x', 'model': 'EKF2'})
    for name in ('q', 'covariance', 'nis'):
        view = tpl[name]
        assert view.flags.aligned and view.flags.writeable and view.ctypes.data % 8 == 0
    tpl['q'][:] = [1.0, 2.0, 3.0]
    assert deserialize_message(tpl.tobytes(), PlatformState).q.tolist() == [1.0, 2.0, 3.0]


def test_read_aligned_copies_into_aligned_views_reused_per_shape():
    reader = MessageReader(ElectricalSamples)
    first, second = electrical(10, 'f'), electrical(10, 'f')
    got = reader.read_aligned(serialize_message(first))
    for name in ('voltage_1', 'current_1', 'voltage_2', 'current_2'):
        view = got[name]
        assert view.flags.aligned and view.ctypes.data % 8 == 0
        np.testing.assert_array_equal(view, np.asarray(getattr(first, name)))
    kept = got['voltage_1'].copy()
    again = reader.read_aligned(serialize_message(second))
    # the same buffer and views for the same shape: the next message overwrites them
    assert again is got
    np.testing.assert_array_equal(got['voltage_1'], np.asarray(second.voltage_1))
    assert not np.array_equal(kept, got['voltage_1'])
    assert int(got['first_sequence'][0]) == 2**64 - 1
    assert got['header.frame_id'].tobytes() == b'f'
    # same size, another shape: its own layout, checked by the length fields
    odd = electrical(10, 'f')
    odd.voltage_1 = [0.0] * 11
    odd.current_1 = [0.0] * 9
    other = reader.read_aligned(serialize_message(odd))
    assert other['voltage_1'].size == 11 and other['current_1'].size == 9
    with pytest.raises(CdrError, match='truncated|beyond'):
        reader.read_aligned(serialize_message(first)[:-9])
