"""The recorder's reliability: by default reliable when every publisher offers it (as ros2 bag
record), best effort on request (a reliable publisher pays no acknowledgements for it); either
way the bag offers the publishers' reliability, so that a replay matches a reliable subscriber."""
from __future__ import annotations

import pytest
import yaml

from tplatform_core.bagio import read_messages
from tplatform_testing import spin_until

TOPIC = '/qos_probe/pose'


@pytest.mark.parametrize('reliability, expected', [
    (None, 'RELIABLE'),                    # the default: publishers
    ('best_effort', 'BEST_EFFORT'),
    ('publishers', 'RELIABLE'),
])
def test_recorder_subscribes_as_its_reliability_says_and_the_bag_offers_the_publishers(
        tmp_path, rclpy_context, start_node, reliability, expected):
    from geometry_msgs.msg import PoseWithCovarianceStamped
    from rclpy.qos import QoSProfile, ReliabilityPolicy

    bag = tmp_path / 'bag'
    args = ['--ros-args', '-p', f'output:={bag}', '-p', f'topics:=["{TOPIC}"]',
            '-p', 'discovery_period:=0.1']
    if reliability is not None:
        args += ['-p', f'reliability:={reliability}']
    node = rclpy_context.create_node('qos_probe_publisher')
    try:
        pub = node.create_publisher(PoseWithCovarianceStamped, TOPIC,
                                    QoSProfile(depth=10, reliability=ReliabilityPolicy.RELIABLE))
        recorder = start_node('tplatform_estimation', 'recorder', *args)
        assert spin_until(node, lambda: pub.get_subscription_count() >= 1, timeout=60.0), \
            recorder.stop()
        infos = node.get_subscriptions_info_by_topic(TOPIC)
        assert [i.qos_profile.reliability.name for i in infos] == [expected]
        for k in range(5):
            msg = PoseWithCovarianceStamped()
            msg.pose.pose.position.x = float(k)
            pub.publish(msg)
        out = recorder.stop()
    finally:
        node.destroy_node()
    assert f'wrote {bag}' in out, out
    meta = yaml.safe_load((bag / 'metadata.yaml').read_text())['rosbag2_bagfile_information']
    (topic,) = [t['topic_metadata'] for t in meta['topics_with_message_count']]
    assert topic['name'] == TOPIC
    offered = topic['offered_qos_profiles']
    offered = yaml.safe_load(offered) if isinstance(offered, str) else offered
    assert [p['reliability'] for p in offered] in ([1], ['reliable'])


def test_a_best_effort_recorder_outrun_reports_what_the_bag_lacks(tmp_path, rclpy_context, start_node):
    """A stopped best-effort recorder (SIGSTOP) misses most of a burst: DDS's message-lost event
    makes it say so as it happens and in its summary, and every message from the first to the
    last one the bag holds is either in the bag or counted lost (a reader knows nothing of
    what was sent before the first message it got, and later ones may still have been on
    their way when the recorder was stopped)."""
    import os
    import select
    import signal
    import time

    from geometry_msgs.msg import PoseWithCovarianceStamped
    from rclpy.qos import QoSProfile, ReliabilityPolicy

    topic, burst = '/loss_probe/pose', 3000
    bag = tmp_path / 'bag'
    node = rclpy_context.create_node('loss_probe_publisher')
    published = 0

    def publish() -> None:
        nonlocal published
        msg = PoseWithCovarianceStamped()
        msg.pose.pose.position.x = float(published)
        pub.publish(msg)
        published += 1

    try:
        pub = node.create_publisher(PoseWithCovarianceStamped, topic,
                                    QoSProfile(depth=10, reliability=ReliabilityPolicy.RELIABLE))
        recorder = start_node('tplatform_estimation', 'recorder', '--ros-args',
                              '-p', f'output:={bag}', '-p', f'topics:=["{topic}"]',
                              '-p', 'discovery_period:=0.1', '-p', 'reliability:=best_effort')
        assert spin_until(node, lambda: pub.get_subscription_count() >= 1, timeout=60.0), \
            recorder.stop()
        publish()
        seen = b''
        # now and then the transport drops a stopped reader's whole burst without a gap
        # report (no loss event at all): another burst then, and the accounting below
        # starts at the last message stored before the burst that was reported
        for _ in range(4):
            burst_start = published
            recorder.proc.send_signal(signal.SIGSTOP)
            try:
                for _ in range(burst):      # far more than the transport queues for a reader
                    publish()
            finally:
                recorder.proc.send_signal(signal.SIGCONT)
            # the reader sees the gap at the next message that arrives: publish until it says so
            deadline = time.monotonic() + 15.0
            while b'messages lost' not in seen and time.monotonic() < deadline:
                publish()
                ready, _, _ = select.select([recorder.proc.stdout], [], [], 0.05)
                if ready:
                    seen += os.read(recorder.proc.stdout.fileno(), 65536)
            if b'messages lost' in seen:
                break
        out = seen.decode() + recorder.stop()
    finally:
        node.destroy_node()
    assert 'messages lost' in out, out
    summary = out.split('lost by the transport, not in the bag: ')[-1]
    assert summary.startswith(f'{topic}: '), out
    lost = int(summary.split(': ')[1].split()[0].rstrip(','))
    meta = yaml.safe_load((bag / 'metadata.yaml').read_text())['rosbag2_bagfile_information']
    stored = meta['topics_with_message_count'][0]['message_count']
    indices = [int(m.msg.pose.pose.position.x) for m in read_messages(bag, [topic])]
    assert len(indices) == stored and indices == sorted(indices)
    assert lost > 0 and stored < published
    # from the last stored before the reported burst to the last stored: DDS counts the
    # sequence numbers missing between messages it got
    first = max((i for i in indices if i < burst_start), default=indices[0])
    kept = sum(1 for i in indices if i >= first)
    assert kept + lost == indices[-1] - first + 1, (kept, lost, first, indices[-1], published)
    assert indices[-1] > burst // 10, indices[-1]



QUEUED_AT_STOP = '''
import sys
import rclpy
from rclpy.duration import Duration
from rclpy.qos import QoSProfile, ReliabilityPolicy
from geometry_msgs.msg import PoseWithCovarianceStamped
from tplatform_estimation.nodes.recorder import Recorder

topic, queued = '/queue_probe/pose', {queued}
rclpy.init(args=['--ros-args', '-p', 'output:={bag}', '-p', f'topics:=["{{topic}}"]',
                 '-p', 'discovery_period:=0.1'])
recorder = Recorder()
node = rclpy.create_node('queue_probe_publisher')
pub = node.create_publisher(PoseWithCovarianceStamped, topic,
                            QoSProfile(depth=queued, reliability=ReliabilityPolicy.RELIABLE))
while topic not in recorder._subs or pub.get_subscription_count() < 1:
    rclpy.spin_once(recorder, timeout_sec=0.1)     # its discovery timer subscribes
for k in range(queued):
    msg = PoseWithCovarianceStamped()
    msg.pose.pose.position.x = float(k)
    pub.publish(msg)
# acknowledged by the recorder's reader: in its queue, and nobody has taken them
assert pub.wait_for_all_acked(Duration(seconds=60)), 'not acknowledged'
rclpy.shutdown()                                    # what Ctrl-C does
recorder.close()
'''


def test_a_recorder_stopped_with_messages_queued_writes_them_all(tmp_path):
    """Ctrl-C shuts the context down while messages that have reached the recorder are still
    queued, not yet taken: they are in the bag all the same. In one process, so that "queued"
    is certain: the publisher waits for the reader's acknowledgements, and nothing spins."""
    import subprocess
    import sys

    bag, queued = tmp_path / 'bag', 200
    proc = subprocess.run([sys.executable, '-c', QUEUED_AT_STOP.format(queued=queued, bag=bag)],
                          capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr
    assert f'wrote {bag} (/queue_probe/pose: {queued})' in proc.stdout, proc.stdout + proc.stderr
    meta = yaml.safe_load((bag / 'metadata.yaml').read_text())['rosbag2_bagfile_information']
    assert meta['topics_with_message_count'][0]['message_count'] == queued
