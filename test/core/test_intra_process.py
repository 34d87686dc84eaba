"""tplatform_core.ros.intra_process: composed nodes hand raw messages to each other in
process, and everyone else still gets them over DDS."""
from __future__ import annotations

import time

DEADLINE = 20.0


def test_local_subscription_gets_the_published_bytes_and_dds_still_carries_them(rclpy_context):
    from rclpy.qos import QoSProfile
    from rclpy.serialization import deserialize_message, serialize_message
    from std_msgs.msg import Int32

    from tplatform_core.ros.executor import LeanExecutor
    from tplatform_core.ros.intra_process import IntraProcess, LocalSubscription

    bus = IntraProcess()
    source = rclpy_context.create_node('intra_source', namespace='/intra')
    sink = rclpy_context.create_node('intra_sink', namespace='/intra')
    outside = rclpy_context.create_node('intra_outside')
    ex = LeanExecutor(waitable_poll_period=3600.0)
    for node in (source, sink, outside):
        ex.add_node(node)
    try:
        pub = bus.create_publisher(source, Int32, 'numbers', QoSProfile(depth=10))
        local, remote = [], []
        sub = bus.create_subscription(sink, Int32, 'numbers', local.append, QoSProfile(depth=10))
        # the same name resolved in the sink's namespace: served in process, no DDS reader
        assert isinstance(sub, LocalSubscription) and sub.topic_name == '/intra/numbers'
        assert pub.publisher.get_subscription_count() == 0
        other = bus.create_subscription(sink, Int32, 'elsewhere', local.append, 10)
        assert not isinstance(other, LocalSubscription)       # no publisher in the bus
        outside.create_subscription(Int32, '/intra/numbers', lambda m: remote.append(m.data),
                                    QoSProfile(depth=10))
        end = time.monotonic() + DEADLINE
        while pub.publisher.get_subscription_count() < 1:
            assert time.monotonic() < end, 'the outside subscriber never matched'
            ex.spin_once(timeout_sec=0.05)
        for k in range(3):
            pub.publish(serialize_message(Int32(data=k)))
        assert local == []                        # delivered when the publisher says so
        pub.deliver()
        assert [deserialize_message(b, Int32).data for b in local] == [0, 1, 2]
        pub.deliver()                             # each message once
        assert len(local) == 3
        while len(remote) < 3:
            assert time.monotonic() < end, f'DDS delivered {remote}'
            ex.spin_once(timeout_sec=0.05)
        assert remote == [0, 1, 2]
        assert pub.subscriptions == [sub]
    finally:
        for node in (source, sink, outside):
            ex.remove_node(node)
            node.destroy_node()


def test_a_second_publisher_on_a_local_topic_is_refused(rclpy_context):
    import pytest
    from std_msgs.msg import Int32

    from tplatform_core.ros.intra_process import IntraProcess

    bus = IntraProcess()
    node = rclpy_context.create_node('intra_twice')
    try:
        bus.create_publisher(node, Int32, 'twice', 10)
        with pytest.raises(ValueError, match='/twice already has a publisher'):
            bus.create_publisher(node, Int32, 'twice', 10)
    finally:
        node.destroy_node()
