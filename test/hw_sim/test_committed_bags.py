"""The committed bags in bags/ are what the simulator writes now: complete, and equal to a fresh
run of the same scenario and seed (so a change of the plant file or of the simulator that is not
followed by regenerating them fails here; see bags/README.md). Bit-identical on the machine that
wrote them; the comparison allows one ADC step and 1 nm / 1 nrad so that another CPU's last-bit
rounding does not fail it, while a plant refit (micrometres at rest) still does."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from tplatform_core.topics import APPLIED_VOLTAGE_TOPIC, ELECTRICAL_TOPIC, GROUND_TRUTH_TOPIC
from tplatform_core.bagio import read_messages, stamp_ns
from tplatform_hw_sim.parameters import load_values
from tplatform_hw_sim.scenarios import DURATIONS
from tplatform_hw_sim.simulator import HardwareSimulator

ROOT = Path(__file__).resolve().parents[2]
BAGS = {'sine': 1, 'modulated_sine': 2, 'steps': 3, 'stairs': 4, 'manual_pushing': 5}
CHECKED_S = 0.3
V_LSB, I_LSB = 3000.0 / 2**15, 3.0e-3 / 2**15     # one ADC step (defaults)


@pytest.mark.parametrize('name', list(BAGS))
def test_committed_bag_matches_a_fresh_run(name):
    path = ROOT / 'bags' / name
    sim = HardwareSimulator(load_values(None, {'scenario': name, 'seed': BAGS[name]}))
    blocks, frames = {}, {}
    for _ in range(int(CHECKED_S * 1000)):
        out = sim.next_block()
        blocks[out.electrical.stamp_ns] = out
        frames.update({f.stamp_ns: f for f in out.frames})
    end_ns = int(CHECKED_S * 1e9)
    seen = {ELECTRICAL_TOPIC: 0, APPLIED_VOLTAGE_TOPIC: 0, GROUND_TRUTH_TOPIC: 0}
    for m in read_messages(path):
        t = stamp_ns(m.msg.header.stamp)
        if m.log_time_ns > end_ns:
            break
        seen[m.topic] += 1
        if m.topic == ELECTRICAL_TOPIC:
            e = blocks[t].electrical
            assert m.msg.first_sequence == e.first_sequence
            assert np.allclose(m.msg.current_1, e.current_1, rtol=0, atol=I_LSB)
            assert np.allclose(m.msg.voltage_2, e.voltage_2, rtol=0, atol=V_LSB)
        elif m.topic == APPLIED_VOLTAGE_TOPIC:
            assert np.array_equal(m.msg.voltage, blocks[t].applied.voltage)
        else:
            assert np.allclose(m.msg.q, frames[t].q, rtol=0, atol=1e-9)
            assert np.allclose(m.msg.length, frames[t].length, rtol=0, atol=1e-9)
    assert seen[ELECTRICAL_TOPIC] == seen[APPLIED_VOLTAGE_TOPIC] == int(CHECKED_S * 1000)
    assert seen[GROUND_TRUTH_TOPIC] > 0
    # and the bag is complete: one pass of the scenario
    meta = (path / 'metadata.yaml').read_text()
    assert f'message_count: {int(DURATIONS[name] * 1000)}' in meta
