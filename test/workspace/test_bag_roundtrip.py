"""Each custom type written to an MCAP rosbag2 with rosbags reads back exactly, also by a
reader that knows none of this workspace's types (definitions embedded in the bag)."""
from __future__ import annotations

import numpy as np
import pytest
from rosbags.highlevel import AnyReader
from rosbags.typesys import Stores, get_typestore

from message_samples import FRAME_ID, STAMP, values
from tplatform_core import bagio


def _write_samples(path):
    store = bagio.typestore()
    stamp = STAMP[0] * 1_000_000_000 + STAMP[1]
    with bagio.BagWriter(path) as bag:
        for name, fields in values().items():
            msgtype = f'tplatform_interfaces/msg/{name}'
            bag.add_topic(f'/test/{name}', msgtype, sensor_data=name == 'ElectricalSamples')
            kwargs = {k: np.asarray(v, dtype=bool if k == 'valid' else float)
                      if isinstance(v, list) else v for k, v in fields.items()}
            msg = store.types[msgtype](header=bagio.header_msg(stamp, FRAME_ID.get(name, '')), **kwargs)
            bag.write(f'/test/{name}', msg, stamp)
    return stamp


def _check(msg, name):
    assert (msg.header.stamp.sec, msg.header.stamp.nanosec) == STAMP
    assert msg.header.frame_id == FRAME_ID.get(name, '')
    for key, expected in values()[name].items():
        got = getattr(msg, key)
        if isinstance(expected, list):
            exp = np.asarray(expected, dtype=bool if key == 'valid' else float)
            assert np.array_equal(np.asarray(got).view(np.uint8), exp.view(np.uint8)), (name, key)
        else:
            assert got == expected, (name, key)


def test_mcap_round_trip_with_project_reader(tmp_path):
    path = tmp_path / 'samples'
    stamp = _write_samples(path)
    recs = list(bagio.read_messages(path))
    assert sorted(r.msgtype.rsplit('/', 1)[1] for r in recs) == sorted(values())
    for rec in recs:
        assert rec.log_time_ns == stamp
        _check(rec.msg, rec.msgtype.rsplit('/', 1)[1])
    assert (path / 'metadata.yaml').read_text().count('mcap') >= 1


def test_mcap_decodes_without_this_workspace(tmp_path):
    path = tmp_path / 'samples'
    _write_samples(path)
    bare = get_typestore(Stores.ROS2_JAZZY)   # knows no tplatform_interfaces type
    assert 'tplatform_interfaces/msg/ElectricalSamples' not in bare.types
    with AnyReader([path], default_typestore=bare) as reader:
        seen = set()
        for conn, _, raw in reader.messages():
            name = conn.msgtype.rsplit('/', 1)[1]
            _check(reader.deserialize(raw, conn.msgtype), name)
            seen.add(name)
    assert seen == set(values())


def test_truncated_bag_is_reported_clearly(tmp_path):
    path = tmp_path / 'samples'
    _write_samples(path)
    mcap = next(path.glob('*.mcap'))
    data = mcap.read_bytes()
    mcap.write_bytes(data[: len(data) // 2])
    with pytest.raises(bagio.BagError, match='cannot read bag'):
        list(bagio.read_messages(path))
    with pytest.raises(bagio.BagError, match='does not exist'):
        list(bagio.read_messages(tmp_path / 'nope'))
