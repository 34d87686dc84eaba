"""A live amplifier_sim node and the offline writer, same scenario and seed: identical message types,
identical stamps (relative to the run's start) and identical content, message by message.

Needs the built workspace: ./tplatform exec python -m pytest test/hw_sim/test_live_vs_offline.py
"""
from __future__ import annotations

import time

import numpy as np

from tplatform_core.topics import APPLIED_VOLTAGE_TOPIC, ELECTRICAL_TOPIC, GROUND_TRUTH_TOPIC
from tplatform_core.bagio import read_messages, stamp_ns
from tplatform_hw_sim.offline import simulate_to_bag
from tplatform_hw_sim.parameters import load_values

SCENARIO, SEED = 'steps', 11
TOPICS = (ELECTRICAL_TOPIC, APPLIED_VOLTAGE_TOPIC, GROUND_TRUTH_TOPIC)


def _ns(stamp) -> int:
    return stamp.sec * 1_000_000_000 + stamp.nanosec


def test_live_recording_equals_offline_bag(rclpy_context, start_node, tmp_path):
    rclpy = rclpy_context
    from rclpy.qos import QoSProfile, ReliabilityPolicy
    from tplatform_interfaces.msg import CameraMeasurement, ElectricalSamples, VoltageCommand

    # default parameters and plant (plant_default.yaml), as `ros2 run` starts it
    proc = start_node('tplatform_hw_sim', 'amplifier_sim', '--ros-args', '-p',
                      f'scenario:={SCENARIO}', '-p', f'seed:={SEED}', '-p', 'autostart:=true')
    node = rclpy.create_node('test_hw_sim_listener')
    got: dict[str, list] = {t: [] for t in TOPICS}
    qos = QoSProfile(depth=1000, reliability=ReliabilityPolicy.BEST_EFFORT)
    for topic, cls in zip(TOPICS, (ElectricalSamples, VoltageCommand, CameraMeasurement)):
        node.create_subscription(cls, topic, lambda m, t=topic: got[t].append(m), qos)
    try:
        deadline = time.monotonic() + 90.0
        while not got[GROUND_TRUTH_TOPIC] and time.monotonic() < deadline:
            rclpy.spin_once(node, timeout_sec=0.05)
            assert proc.proc.poll() is None, proc.stop()
        assert got[GROUND_TRUTH_TOPIC], 'no ground truth from the live node'
        # enough of every stream (spin_once is slow on a busy machine: wait for counts, not time)
        end = time.monotonic() + 60.0
        while (len(got[ELECTRICAL_TOPIC]) < 500 or len(got[GROUND_TRUTH_TOPIC]) < 60) \
                and time.monotonic() < end:
            rclpy.spin_once(node, timeout_sec=0.05)
        live_types = {t: node.get_publishers_info_by_topic(t)[0].topic_type for t in TOPICS}
    finally:
        node.destroy_node()
        proc.stop()

    blocks = got[ELECTRICAL_TOPIC]
    assert len(blocks) >= 500
    starts = {_ns(m.header.stamp) - m.first_sequence * 100_000 for m in blocks}
    assert len(starts) == 1, 'live stamps are not start + sequence x T_s'
    start = starts.pop()
    # offline run long enough for every live message: the last block and the last frame's
    # publication (exposure + 20 ms latency)
    end_s = max((max(m.first_sequence for m in blocks) + 10) * 1e-4,
                (max(_ns(m.header.stamp) for m in got[GROUND_TRUTH_TOPIC]) - start) * 1e-9 + 0.02)
    values = load_values(None, {'scenario': SCENARIO, 'seed': SEED})
    simulate_to_bag(values, tmp_path / 'offline', end_s + 0.05, start_ns=start)
    offline: dict[str, dict[int, object]] = {t: {} for t in TOPICS}
    offline_types = {}
    for m in read_messages(tmp_path / 'offline'):
        offline[m.topic][stamp_ns(m.msg.header.stamp)] = m.msg
        offline_types[m.topic] = m.msgtype
    assert live_types == offline_types

    for m in blocks:
        ref = offline[ELECTRICAL_TOPIC][_ns(m.header.stamp)]
        assert ref.first_sequence == m.first_sequence and ref.sample_period == m.sample_period
        for name in ('voltage_1', 'current_1', 'voltage_2', 'current_2'):
            assert np.array_equal(np.asarray(getattr(m, name)), getattr(ref, name)), name
    for m in got[APPLIED_VOLTAGE_TOPIC]:
        assert np.array_equal(np.asarray(m.voltage),
                              offline[APPLIED_VOLTAGE_TOPIC][_ns(m.header.stamp)].voltage)
    frames = got[GROUND_TRUTH_TOPIC]
    assert len(frames) >= 60
    for m in frames:
        ref = offline[GROUND_TRUTH_TOPIC][_ns(m.header.stamp)]
        assert m.header.frame_id == ref.header.frame_id
        assert np.array_equal(np.asarray(m.q), ref.q)
        assert np.array_equal(np.asarray(m.length), ref.length)
