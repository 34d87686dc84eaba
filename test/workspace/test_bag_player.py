"""bag_player replays a bag onto its topics from a separate process: every message, stamps kept,
bytes unchanged; a bad bag gives a clear error and a non-zero exit."""
from __future__ import annotations

import subprocess

import numpy as np
from rclpy.qos import QoSProfile, ReliabilityPolicy

from tplatform_testing import installed_executable, spin_until
from tplatform_core import bagio
from tplatform_core import topics

N = 300


def _write(path):
    store = bagio.typestore()
    cls = store.types[bagio.ACTUATOR_STATE]
    t0 = 1_700_000_000_000_000_000
    with bagio.BagWriter(path) as bag:
        bag.add_topic(topics.ACTUATOR_STATE_TOPIC, bagio.ACTUATOR_STATE, sensor_data=True)
        for k in range(N):
            stamp = t0 + k * 1_000_000
            msg = cls(header=bagio.header_msg(stamp), last_sequence=10 * k + 9,
                      capacitance=np.array([1e-9 + k * 1e-15, 2e-9]), resistance=np.array([1e4, 2e4]),
                      length=np.array([0.038, 0.039]), drive_voltage=np.array([k * 1.0, 0.0]),
                      excitation_amplitude=np.array([70.0, 70.0]), valid=np.array([True, k % 2 == 0]))
            bag.write(topics.ACTUATOR_STATE_TOPIC, msg, stamp + 50_000)
    return t0


def test_replay_delivers_every_message_with_its_stamp(tmp_path, rclpy_context):
    rclpy = rclpy_context
    from tplatform_interfaces.msg import ActuatorState

    bag = tmp_path / 'bag'
    t0 = _write(bag)
    node = rclpy.create_node('replay_probe')
    got = []
    node.create_subscription(ActuatorState, topics.ACTUATOR_STATE_TOPIC, got.append,
                             QoSProfile(depth=10_000, reliability=ReliabilityPolicy.RELIABLE))
    player = subprocess.Popen([str(installed_executable('tplatform_estimation', 'bag_player')), str(bag),
                               '--rate', '0', '--reliable', '--wait-for-subscribers', '1'],
                              stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    try:
        assert spin_until(node, lambda: len(got) == N, timeout=60.0), f'{len(got)} of {N}'
        out = player.communicate(timeout=30)[0]
    finally:
        node.destroy_node()
        if player.poll() is None:
            player.kill()
    assert player.returncode == 0 and f'published {N} messages' in out
    for k, msg in enumerate(got):
        assert msg.header.stamp.sec * 10**9 + msg.header.stamp.nanosec == t0 + k * 1_000_000
        assert msg.last_sequence == 10 * k + 9
        assert msg.capacitance[0] == 1e-9 + k * 1e-15 and bool(msg.valid[1]) == (k % 2 == 0)


def test_bad_bag_is_refused_with_a_message(tmp_path):
    exe = str(installed_executable('tplatform_estimation', 'bag_player'))
    res = subprocess.run([exe, str(tmp_path / 'none')], capture_output=True, text=True, timeout=60)
    assert res.returncode == 2 and 'does not exist' in res.stderr
    bag = tmp_path / 'bag'
    _write(bag)
    res = subprocess.run([exe, str(bag), '--topics', '/nope'], capture_output=True, text=True, timeout=60)
    assert res.returncode == 2 and 'has no topic /nope' in res.stderr
    mcap = next(bag.glob('*.mcap'))
    mcap.write_bytes(mcap.read_bytes()[:200])
    res = subprocess.run([exe, str(bag), '--rate', '0'], capture_output=True, text=True, timeout=60)
    assert res.returncode == 2 and 'bag_player:' in res.stderr
    res = subprocess.run([exe, '--help'], capture_output=True, text=True, timeout=60)
    assert res.returncode == 0 and 'Examples:' in res.stdout


def test_clock_advances_with_the_bag(tmp_path, rclpy_context):
    """--clock: /clock carries the bag's log times, from the first to the last, in ticks of
    rate / HZ of bag time (their order against the messages: test_bag_clock)."""
    rclpy = rclpy_context
    from rosgraph_msgs.msg import Clock
    from tplatform_interfaces.msg import ActuatorState

    bag = tmp_path / 'bag'
    t0 = _write(bag)
    log0, log_end = t0 + 50_000, t0 + (N - 1) * 1_000_000 + 50_000    # _write's log times
    node = rclpy.create_node('clock_probe')
    clocks, got = [], []
    reliable = QoSProfile(depth=10_000, reliability=ReliabilityPolicy.RELIABLE)
    node.create_subscription(Clock, topics.CLOCK_TOPIC,
                             lambda m: clocks.append(m.clock.sec * 10**9 + m.clock.nanosec),
                             reliable)
    node.create_subscription(ActuatorState, topics.ACTUATOR_STATE_TOPIC, got.append, reliable)
    player = subprocess.Popen([str(installed_executable('tplatform_estimation', 'bag_player')),
                               str(bag), '--clock', '100', '--reliable',
                               '--wait-for-subscribers', '1'],
                              stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    try:
        assert spin_until(node, lambda: len(got) == N and clocks and clocks[-1] == log_end,
                          timeout=60.0), f'{len(got)} of {N}, clocks {clocks[-3:]}'
        out = player.communicate(timeout=30)[0]
    finally:
        node.destroy_node()
        if player.poll() is None:
            player.kill()
    assert player.returncode == 0 and '/clock ticks at 100 Hz' in out, out
    step = 10_000_000                                  # --rate 1 at 100 Hz: 10 ms of bag time
    assert clocks[0] == log0 and clocks == sorted(clocks)
    assert all((c - log0) % step == 0 for c in clocks[:-1])
    # reliable, depth 1 on the player's side: a tick may be replaced by the next, not lost
    # at the ends; 0.3 s at 100 Hz is 30 ticks after the first
    assert len(clocks) >= 16 and len(set(clocks)) == len(clocks)
    print(f'{len(clocks)} /clock ticks from {clocks[0]} to {clocks[-1]} ns')


def test_replay_into_a_namespace_is_recorded_there(tmp_path, rclpy_context):
    """A root-namespace bag played with --namespace /robot_b arrives on /robot_b/tplatform/...
    only, and a recorder started in /robot_b (default topics: relative names, default bag
    name: <prefix>_robot_b_<time>) records it under that name."""
    bag = tmp_path / 'bag'
    _write(bag)
    recorder = subprocess.Popen(
        [str(installed_executable('tplatform_estimation', 'recorder')), '--ros-args',
         '-r', '__ns:=/robot_b', '-p', f'output_prefix:={tmp_path / "rec"}',
         '-p', 'discovery_period:=0.1',
         # the replay below is a burst: reliable on both ends, or a loaded machine drops some
         '-p', 'reliability:=publishers'],
        stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    try:
        res = subprocess.run([str(installed_executable('tplatform_estimation', 'bag_player')),
                              str(bag), '--rate', '0', '--reliable', '--namespace', 'robot_b',
                              '--wait-for-subscribers', '1'],
                             capture_output=True, text=True, timeout=120)
        assert res.returncode == 0 and f'published {N} messages' in res.stdout, res.stderr
    finally:
        recorder.send_signal(subprocess.signal.SIGINT)
        out = recorder.communicate(timeout=30)[0]
    written = list(tmp_path.glob('rec_robot_b_*'))
    assert len(written) == 1, out
    counts = {}
    for rec in bagio.read_messages(written[0]):
        counts[rec.topic] = counts.get(rec.topic, 0) + 1
    assert counts == {'/robot_b/tplatform/actuator_state': N}, (counts, out)


def test_published_name_moves_platform_topics_only():
    from tplatform_estimation.nodes.bag_player import published_name
    assert published_name('/tplatform/electrical', None) == '/tplatform/electrical'
    assert published_name('/tplatform/electrical', 'robot_b') == '/robot_b/tplatform/electrical'
    assert published_name('/robot_a/tplatform/pose', '/') == '/tplatform/pose'
    assert published_name('/diagnostics', '/robot_b') == '/diagnostics'


def test_default_bag_names_never_collide(tmp_path):
    from tplatform_estimation.nodes.recorder import default_bag_path
    prefix = str(tmp_path / 'self_sensing')
    first = default_bag_path(prefix, '/', '20260101_120000')
    assert first == tmp_path / 'self_sensing_20260101_120000'
    first.mkdir()
    assert default_bag_path(prefix, '/', '20260101_120000') == tmp_path / 'self_sensing_20260101_120000_2'
    assert default_bag_path(prefix, '/robot_a/arm', '20260101_120000') == \
        tmp_path / 'self_sensing_robot_a_arm_20260101_120000'
