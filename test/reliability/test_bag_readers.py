"""Bad bags against the bag reader (tplatform_core.bagio.read_messages), property-based:

* unknown message types (a connection without a usable definition) and corrupt records
  interleaved with valid messages at generated positions: no exception, each bad topic
  reported, every valid message delivered, in order, with its content;
* a bag file truncated at a generated point: no exception with a problems list, the damage
  reported, and the valid messages delivered are exactly those before the damage (a prefix of
  what was written, every complete chunk); without a list the same prefix, then BagError.
The bag player (which publishes the recorded bytes) skips topics of unknown types, says so,
and plays the rest."""
from __future__ import annotations

import shutil
import subprocess
import warnings

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from tplatform_core import bagio
from tplatform_core import topics
from tplatform_testing import installed_executable

SAMPLES = 300            # per array: 9.6 kB per message, so 1 MB chunks hold ~100 messages
MESSAGES = 400
SETTINGS = settings(max_examples=50, deadline=None, derandomize=True,
                    suppress_health_check=[HealthCheck.function_scoped_fixture])


def write_bag(path, unknown_every: int = 0, garbage_every: int = 0, offset: int = 0,
              unknown_connection: bool = True) -> list[int]:
    """MESSAGES ElectricalSamples (first_sequence k*SAMPLES), with unknown-type and corrupt
    records interleaved; returns the valid first_sequences in write order.
    ``unknown_connection``: declare the connection of the unknown type (even if unused)."""
    store = bagio.typestore()
    es = store.types[bagio.ELECTRICAL_SAMPLES]
    x = np.sin(np.arange(SAMPLES) * 0.1)
    with bagio.BagWriter(path) as bag:
        bag.add_topic(topics.ELECTRICAL_TOPIC, bagio.ELECTRICAL_SAMPLES, sensor_data=True)
        if unknown_connection:
            unk = bag._writer.add_connection('/unknown', 'foo_msgs/msg/Unknown', msgdef='',
                                             rihs01='RIHS01_' + '0' * 64)
        elec = bag._connections[topics.ELECTRICAL_TOPIC]
        for k in range(MESSAGES):
            msg = es(header=bagio.header_msg(k * 10**6), sample_period=1e-4,
                     first_sequence=k * SAMPLES, voltage_1=x, current_1=x, voltage_2=x, current_2=x)
            bag.write(topics.ELECTRICAL_TOPIC, msg, k * 10**6)
            if unknown_every and (k + offset) % unknown_every == 0:
                bag._writer.write(unk, k * 10**6 + 1, b'\x00\x01\x00\x00unknown payload')
            if garbage_every and (k + offset) % garbage_every == 0:
                bag._writer.write(elec, k * 10**6 + 2, b'\x00\x01\x00\x00\x01\x02')
    return [k * SAMPLES for k in range(MESSAGES)]


@pytest.fixture(scope='module')
def clean_bag(tmp_path_factory):
    path = tmp_path_factory.mktemp('bags') / 'clean'
    return path, write_bag(path)


@SETTINGS
@given(unknown_every=st.integers(0, 60), garbage_every=st.integers(0, 60), offset=st.integers(0, 59))
def test_unknown_types_and_corrupt_records_are_skipped_and_reported(tmp_path_factory, unknown_every,
                                                                    garbage_every, offset):
    path = tmp_path_factory.mktemp('bad') / 'bag'
    written = write_bag(path, unknown_every, garbage_every, offset)
    problems: list[str] = []
    got = [r.msg.first_sequence for r in bagio.read_messages(path, problems=problems)
           if r.topic == topics.ELECTRICAL_TOPIC]
    assert got == written                                  # nothing valid lost, order kept
    if unknown_every:
        assert any('/unknown' in p and 'skipped' in p for p in problems), problems
    if garbage_every:
        assert any(topics.ELECTRICAL_TOPIC in p and 'skipped' in p for p in problems), problems
    # without a list: the same messages, the skips as warnings
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter('always')
        again = [r.msg.first_sequence for r in bagio.read_messages(path)
                 if r.topic == topics.ELECTRICAL_TOPIC]
    assert again == written
    if unknown_every or garbage_every:
        assert any(issubclass(w.category, bagio.BagWarning) for w in caught)
    shutil.rmtree(path.parent, ignore_errors=True)


@pytest.mark.parametrize('garbage_every', [0, 7])
def test_recording_decodes_the_streams_at_once_or_message_by_message(tmp_path, garbage_every):
    """load_recording decodes a stream of one shape at once; a corrupt record among them
    sends it through rosbags message by message, where that record is skipped with a
    BagWarning: either way every valid block arrives, in bag order, with its samples."""
    from tplatform_estimation.evaluation.recording import load_recording
    path = tmp_path / 'bag'
    written = write_bag(path, garbage_every=garbage_every, unknown_connection=False)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter('always')
        rec = load_recording(path, require_truth=False)
    assert rec.first_sequence.tolist() == written
    assert rec.stamp_ns.tolist() == [k * 10**6 for k in range(MESSAGES)]
    x = np.sin(np.arange(SAMPLES) * 0.1)
    assert all(np.array_equal(v, np.stack([x, x])) for v in [*rec.voltage, *rec.current])
    skipped = [w for w in caught if issubclass(w.category, bagio.BagWarning)]
    assert bool(skipped) == bool(garbage_every), [str(w.message) for w in caught]
    assert rec.applied_t.shape == (0,) and rec.t_camera.shape == (0,)


@SETTINGS
@given(fraction=st.floats(0.0, 0.999))
def test_truncated_bag_delivers_every_message_before_the_damage(clean_bag, tmp_path_factory, fraction):
    src, written = clean_bag
    path = tmp_path_factory.mktemp('cut') / 'bag'
    shutil.copytree(src, path)
    mcap = next(path.glob('*.mcap'))
    data = mcap.read_bytes()
    mcap.write_bytes(data[: int(len(data) * fraction)])
    problems: list[str] = []
    got = [r.msg.first_sequence for r in bagio.read_messages(path, problems=problems)]
    assert got == written[:len(got)]                       # a prefix, in order, exact
    assert problems, 'the truncation was not reported'
    # every complete chunk before the cut is read (1 MB uncompressed: ~100 messages each)
    if fraction > 0.9:
        assert len(got) >= 300, (fraction, len(got))
    damaged = any('damaged' in p or 'not an MCAP' in p for p in problems)
    if len(got) < len(written):
        assert damaged, problems                    # data lost with the cut: said so
    if damaged:
        # the strict reader raises after the same prefix
        strict = []
        with pytest.raises(bagio.BagError):
            for r in bagio.read_messages(path):
                strict.append(r.msg.first_sequence)
        assert strict == got
    else:
        # only summary records were cut: every message read another way, and said so
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter('always')
            assert [r.msg.first_sequence for r in bagio.read_messages(path)] == written
        assert any(issubclass(w.category, bagio.BagWarning) for w in caught)
    shutil.rmtree(path.parent, ignore_errors=True)


def test_bag_player_skips_unknown_types_and_plays_the_rest(tmp_path):
    path = tmp_path / 'bag'
    write_bag(path, unknown_every=10)
    exe = str(installed_executable('tplatform_estimation', 'bag_player'))
    res = subprocess.run([exe, str(path), '--rate', '0'], capture_output=True, text=True, timeout=120)
    assert res.returncode == 0, res.stderr[-2000:]
    assert "skipping /unknown" in res.stderr and 'foo_msgs/msg/Unknown' in res.stderr
    assert f'published {MESSAGES} messages on 1 topics' in res.stdout
