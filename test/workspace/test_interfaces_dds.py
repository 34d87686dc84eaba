"""Every custom message type crosses real DDS between two processes and arrives bit-exact."""
from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import numpy as np

from message_samples import FRAME_ID, STAMP, values

HERE = Path(__file__).resolve().parent


def _as_list(value):
    if hasattr(value, 'tolist'):
        return value.tolist()
    return list(value) if isinstance(value, (list, tuple)) else value


def test_every_message_type_round_trips_between_processes(rclpy_context):
    rclpy = rclpy_context
    import tplatform_interfaces.msg as tmsg
    from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy

    from tplatform_testing import spin_until

    child = subprocess.Popen([sys.executable, str(HERE / 'publish_samples.py')], env=dict(os.environ),
                             stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    node = rclpy.create_node('sample_subscriber')
    received: dict[str, object] = {}
    qos = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE,
                     durability=DurabilityPolicy.TRANSIENT_LOCAL)
    try:
        for name in values():
            node.create_subscription(getattr(tmsg, name), f'/test/{name}',
                                     lambda m, n=name: received.setdefault(n, m), qos)
        assert spin_until(node, lambda: len(received) == len(values()), timeout=30.0), \
            f'received only {sorted(received)}'
    finally:
        node.destroy_node()
        child.send_signal(subprocess.signal.SIGINT)
        out = child.communicate(timeout=10)[0]
    assert 'publishing' in out

    for name, fields in values().items():
        msg = received[name]
        assert (msg.header.stamp.sec, msg.header.stamp.nanosec) == STAMP
        assert msg.header.frame_id == FRAME_ID.get(name, '')
        for key, expected in fields.items():
            got = _as_list(getattr(msg, key))
            if isinstance(expected, list) and expected and isinstance(expected[0], float):
                # bit-exact: compare the IEEE-754 bytes, so -0.0 and subnormals count too
                assert np.array_equal(np.asarray(got, float).view(np.uint64),
                                      np.asarray(expected, float).view(np.uint64)), (name, key)
            else:
                assert got == expected, (name, key, got, expected)


def test_array_fields_have_declared_fixed_sizes():
    import tplatform_interfaces.msg as tmsg
    msg = tmsg.ActuatorState()
    assert len(msg.capacitance) == 2 and len(msg.valid) == 2
    assert len(tmsg.PlatformState().covariance) == 36
    assert len(tmsg.VoltageCommand().voltage) == 2
