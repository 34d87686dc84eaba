"""The recorder's reliability: best effort by default (a reliable publisher pays no
acknowledgements for it), reliable on request when every publisher offers it; either way the
bag offers the publishers' reliability, so that a replay matches a reliable subscriber."""
from __future__ import annotations

import pytest
import yaml

from tplatform_testing import spin_until

TOPIC = '/qos_probe/pose'


@pytest.mark.parametrize('reliability, expected', [
    (None, 'BEST_EFFORT'),                 # the default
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
