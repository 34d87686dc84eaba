"""Child process of test_interfaces_dds.py: publishes every custom message type until SIGINT."""
from __future__ import annotations

import sys
from pathlib import Path

import rclpy
from rclpy.executors import ExternalShutdownException
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy

import tplatform_interfaces.msg as tmsg

sys.path.insert(0, str(Path(__file__).resolve().parent))
from message_samples import FRAME_ID, STAMP, values  # noqa: E402

QOS = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE,
                 durability=DurabilityPolicy.TRANSIENT_LOCAL)


def build(name: str, fields: dict):
    msg = getattr(tmsg, name)()
    msg.header.stamp.sec, msg.header.stamp.nanosec = STAMP
    msg.header.frame_id = FRAME_ID.get(name, '')
    for key, val in fields.items():
        setattr(msg, key, val)
    return msg


def main() -> None:
    rclpy.init()
    node = rclpy.create_node('sample_publisher')
    pubs = []
    for name, fields in values().items():
        pub = node.create_publisher(getattr(tmsg, name), f'/test/{name}', QOS)
        pubs.append((pub, build(name, fields)))
    node.create_timer(0.05, lambda: [p.publish(m) for p, m in pubs])
    print('publishing', flush=True)
    try:
        rclpy.spin(node)
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        node.destroy_node()
        rclpy.try_shutdown()


if __name__ == '__main__':
    main()
