"""The offline writer (simulate CLI): topics, types, stamps and determinism of the bag it writes."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from tplatform_core.topics import APPLIED_VOLTAGE_TOPIC, ELECTRICAL_TOPIC, GROUND_TRUTH_TOPIC
from tplatform_core.bagio import read_messages, stamp_ns
from tplatform_hw_sim.cli.simulate import main as simulate_main

ROOT = Path(__file__).resolve().parents[2]
APPENDIX = ROOT / 'config' / 'platform' / 'paper_appendix.yaml'
START = 1_700_000_000.0      # s since the epoch: stamps must start here


def _write(tmp_path: Path, name: str, seed: int, scenario: str = 'stairs') -> Path:
    out = tmp_path / name
    rc = simulate_main(['--scenario', scenario, '--seed', str(seed), '--duration', '0.5',
                        '--out', str(out), '--plant', str(APPENDIX), '--start-time', str(START),
                        '--quiet'])
    assert rc == 0
    return out


def _by_topic(path: Path) -> dict[str, list]:
    out: dict[str, list] = {}
    for m in read_messages(path):
        out.setdefault(m.topic, []).append(m)
    return out


def test_bag_has_the_live_topics_types_and_stamps(tmp_path):
    msgs = _by_topic(_write(tmp_path, 'a', 5))
    assert {t: msgs[t][0].msgtype for t in msgs} == {
        ELECTRICAL_TOPIC: 'tplatform_interfaces/msg/ElectricalSamples',
        APPLIED_VOLTAGE_TOPIC: 'tplatform_interfaces/msg/VoltageCommand',
        GROUND_TRUTH_TOPIC: 'tplatform_interfaces/msg/CameraMeasurement'}
    start = int(START * 1e9)
    el = msgs[ELECTRICAL_TOPIC]
    assert len(el) == 500                                  # 0.5 s of 1 ms blocks
    for k, m in enumerate(el):
        assert m.msg.first_sequence == 10 * k              # no gaps
        assert stamp_ns(m.msg.header.stamp) == start + k * 1_000_000    # first sample
        assert m.log_time_ns == start + (k + 1) * 1_000_000             # block complete
        assert m.msg.sample_period == 1e-4 and len(m.msg.current_2) == 10
    ap = msgs[APPLIED_VOLTAGE_TOPIC]
    assert [stamp_ns(m.msg.header.stamp) for m in ap] == [stamp_ns(m.msg.header.stamp) for m in el]
    cam = msgs[GROUND_TRUTH_TOPIC]
    stamps = np.array([stamp_ns(m.msg.header.stamp) for m in cam])
    # exposures at 120 fps from the start, published 20 ms later (frames whose publish time
    # is past the end are not in the bag, as in a recording that stops)
    expected = start + np.round(np.arange(stamps.size) * 1e9 / 120).astype(np.int64)
    assert np.array_equal(stamps, expected)
    assert stamps.size == 58                               # (0.5 - 0.02) s * 120
    assert all(m.log_time_ns - stamp_ns(m.msg.header.stamp) == 20_000_000 for m in cam)
    assert cam[0].msg.header.frame_id == 'tplatform_base'
    log_times = [m.log_time_ns for m in read_messages(tmp_path / 'a')]
    assert log_times == sorted(log_times)                 # written in publish order


def test_same_seed_same_bag_content_other_seed_other_noise(tmp_path):
    a = _by_topic(_write(tmp_path, 'a', 7))
    b = _by_topic(_write(tmp_path, 'b', 7))
    c = _by_topic(_write(tmp_path, 'c', 8))
    cur = {k: np.concatenate([m.msg.current_1 for m in v[ELECTRICAL_TOPIC]])
           for k, v in {'a': a, 'b': b, 'c': c}.items()}
    assert np.array_equal(cur['a'], cur['b'])
    assert not np.array_equal(cur['a'], cur['c'])
    qa = np.array([m.msg.q for m in a[GROUND_TRUTH_TOPIC]])
    qb = np.array([m.msg.q for m in b[GROUND_TRUTH_TOPIC]])
    assert np.array_equal(qa, qb)


def test_cli_refuses_to_overwrite_and_reports_bad_input(tmp_path, capsys):
    out = _write(tmp_path, 'a', 1)
    assert simulate_main(['--scenario', 'sine', '--out', str(out), '--plant', str(APPENDIX),
                          '--quiet']) == 2
    assert 'exists' in capsys.readouterr().err
    other = tmp_path / 'not_a_bag'
    other.mkdir()
    assert simulate_main(['--scenario', 'sine', '--out', str(other), '--force', '--quiet']) == 2
    assert 'not a rosbag2 folder' in capsys.readouterr().err
    assert simulate_main(['--scenario', 'external', '--out', str(tmp_path / 'x'), '--quiet']) == 2
    assert 'duration' in capsys.readouterr().err
    bad = tmp_path / 'bad.yaml'
    bad.write_text('amplifier_sim:\n  ros__parameters:\n    drive_voltage_limit: 2990.0\n')
    assert simulate_main(['--scenario', 'sine', '--out', str(tmp_path / 'y'), '--params', str(bad),
                          '--plant', str(APPENDIX), '--quiet']) == 1
    assert 'amplifier_rating' in capsys.readouterr().err
    assert simulate_main(['--scenario', 'sine', '--out', str(tmp_path / 'z'),
                          '--plant', str(tmp_path / 'missing.yaml'), '--quiet']) == 1
    assert 'missing.yaml' in capsys.readouterr().err
    with pytest.raises(SystemExit):
        simulate_main(['--help'])
    assert 'example' in capsys.readouterr().out
