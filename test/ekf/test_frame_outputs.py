"""nodes.frame_outputs and the pose estimator's frame parameters: the /tf transform and the
odometry filled from an estimate (twist in the plate frame), publishers only while on, /tf
off with one log line where tf2_msgs is missing; the node in this process publishes
odometry consistent with its pose and twist."""
from __future__ import annotations

import math

import numpy as np
import pytest

from tplatform_testing import Capture
from tplatform_core.params import ParameterError
from tplatform_estimation.ekf.config import PoseEstimatorConfig
from tplatform_estimation.ekf.covariance import ros_pose_covariance
from tplatform_estimation.ekf.models import platform_p
from tplatform_estimation.ekf.odometry import ros_body_twist_covariance
from tplatform_estimation.ekf.simulation import synthetic_run
from tplatform_estimation.nodes.frame_outputs import TF2_MISSING, FrameOutputs

STAMP0 = 1_765_000_000_000_000_000
MS = 1_000_000


class FakeTFMessage:
    """Stands in for tf2_msgs/TFMessage, which has no PyPI wheel."""

    def __init__(self, transforms=()) -> None:
        self.transforms = list(transforms)


class StandInNode:
    """create_publisher / destroy_publisher / get_logger of a node (root namespace), recorded."""

    def __init__(self) -> None:
        self.publishers: dict[str, Capture] = {}
        self.infos: list[str] = []

    def create_publisher(self, msg_type, topic, depth):
        self.publishers[topic] = Capture()
        return self.publishers[topic]

    def resolve_topic_name(self, topic: str) -> str:
        return topic if topic.startswith('/') else '/' + topic

    def destroy_publisher(self, pub) -> None:
        self.publishers = {t: p for t, p in self.publishers.items() if p is not pub}

    def get_logger(self):
        return self

    def info(self, text: str) -> None:
        self.infos.append(text)


def config(**values) -> PoseEstimatorConfig:
    return PoseEstimatorConfig.from_values(values)


def estimate():
    q = np.array([-0.012, -0.003, 0.52])
    q_dot = np.array([0.02, -0.01, 0.8])
    a = np.random.default_rng(2).normal(size=(6, 6)) * 1e-3
    cov = a @ a.T + 1e-9 * np.eye(6)
    pose_cov = np.empty(36)
    ros_pose_covariance(cov, pose_cov)
    return q, q_dot, cov, pose_cov


def test_transform_and_odometry_are_filled_from_the_estimate():
    node = StandInNode()
    out = FrameOutputs(node, tf_message_type=FakeTFMessage)
    out.configure(config(publish_odom=True, child_frame_id='plate'))
    assert set(node.publishers) == {'/tf', 'tplatform/odom'} and out.active
    q, q_dot, cov, pose_cov = estimate()
    out.publish(12, 345, q, q_dot, cov, pose_cov)
    tf = node.publishers['/tf'].messages[-1].transforms[0]
    assert (tf.header.frame_id, tf.child_frame_id) == ('tplatform_base', 'plate')
    assert (tf.header.stamp.sec, tf.header.stamp.nanosec) == (12, 345)
    assert (tf.transform.translation.x, tf.transform.translation.y,
            tf.transform.translation.z) == (q[0], q[1], 0.0)
    assert 2 * math.atan2(tf.transform.rotation.z, tf.transform.rotation.w) == \
        pytest.approx(q[2], abs=1e-15)
    od = node.publishers['tplatform/odom'].messages[-1]
    assert (od.header.frame_id, od.child_frame_id) == ('tplatform_base', 'plate')
    assert od.pose.pose.position.x == q[0] and od.pose.pose.orientation.z == \
        tf.transform.rotation.z
    np.testing.assert_array_equal(od.pose.covariance, pose_cov)
    # the twist in the plate frame: base-frame velocity turned by -alpha (O1)
    c, s = math.cos(q[2]), math.sin(q[2])
    assert od.twist.twist.linear.x == pytest.approx(c * q_dot[0] + s * q_dot[1], rel=1e-15)
    assert od.twist.twist.linear.y == pytest.approx(-s * q_dot[0] + c * q_dot[1], rel=1e-15)
    assert od.twist.twist.angular.z == q_dot[2] and od.twist.twist.linear.z == 0.0
    want = np.empty(36)
    ros_body_twist_covariance(q, q_dot, cov, want)
    np.testing.assert_array_equal(od.twist.covariance, want)
    assert out.values() == {'tf': 'on /tf', 'odometry': 'on /tplatform/odom'}


def test_publishers_follow_the_parameters():
    node = StandInNode()
    out = FrameOutputs(node, tf_message_type=FakeTFMessage)
    out.configure(config())                                  # defaults: /tf on, odometry off
    assert set(node.publishers) == {'/tf'}
    out.configure(config(publish_tf=False))
    assert node.publishers == {} and not out.active
    assert out.values() == {'tf': 'off (publish_tf false)', 'odometry': 'off'}


def test_without_tf2_msgs_tf_is_off_and_said_once():
    node = StandInNode()
    out = FrameOutputs(node, tf_message_type=None)
    out.configure(config())
    out.configure(config(publish_odom=True))                 # a later change: not said again
    assert node.infos == [TF2_MISSING] and set(node.publishers) == {'tplatform/odom'}
    assert out.values()['tf'] == 'off: tf2_msgs missing'
    assert 'tf2_msgs' in TF2_MISSING and '/tf is off' in TF2_MISSING


@pytest.mark.parametrize('values', [{'child_frame_id': 'tplatform_base'},
                                    {'child_frame_id': ''}, {'frame_id': ''}])
def test_frames_must_be_two_names(values):
    with pytest.raises(ParameterError, match="'child_frame_id'"):
        config(**values)


def test_node_publishes_odometry_consistent_with_pose_and_twist(rclpy_context):
    """The node in this process (publishers replaced by recorders): odometry only when
    switched on, for every valid pose, with the pose's stamp, pose and covariance."""
    from geometry_msgs.msg import PoseWithCovarianceStamped, TwistWithCovarianceStamped
    from rclpy.parameter import Parameter
    from rclpy.serialization import serialize_message
    from tplatform_interfaces.msg import ActuatorState, PlatformState
    from tplatform_estimation.nodes.pose_estimator import PoseEstimatorNode

    sim = synthetic_run(platform_p('paper_appendix.yaml', 'EKF2'), duration=0.2,
                        frequency=1.0, noise_std=1e-5, seed=3)
    node = PoseEstimatorNode()
    try:
        for name, msg_type in (('_state_pub', PlatformState),
                               ('_pose_pub', PoseWithCovarianceStamped),
                               ('_twist_pub', TwistWithCovarianceStamped)):
            setattr(node, name, Capture(msg_type))
        assert node._frames.values()['odometry'] == 'off' and node._frames._odom_pub is None
        assert node.set_parameters([Parameter('publish_odom', value=True)])[0].successful
        assert node._frames._odom_pub is not None
        node._frames._odom_pub = odom = Capture()
        for k in range(sim.t.shape[0]):
            msg = ActuatorState()
            msg.header.stamp.sec, msg.header.stamp.nanosec = divmod(STAMP0 + k * MS, 10**9)
            msg.length = sim.z[k].tolist()
            msg.drive_voltage = np.sqrt(sim.u[k]).tolist()
            msg.valid = [True, True]
            node._on_actuator_state(serialize_message(msg))
        poses, twists = node._pose_pub.messages, node._twist_pub.messages
        assert len(poses) > 100 and len(odom.messages) == len(poses)
        for od, pose, twist in zip(odom.messages, poses, twists):
            assert od.header.stamp == pose.header.stamp
            assert od.header.frame_id == 'tplatform_base' and od.child_frame_id == 'tplatform_plate'
            assert od.pose.pose == pose.pose.pose
            np.testing.assert_array_equal(od.pose.covariance, pose.pose.covariance)
            a = 2 * math.atan2(pose.pose.pose.orientation.z, pose.pose.pose.orientation.w)
            v = twist.twist.twist.linear
            assert od.twist.twist.linear.x == pytest.approx(
                math.cos(a) * v.x + math.sin(a) * v.y, rel=1e-12, abs=1e-15)
            assert od.twist.twist.angular.z == twist.twist.twist.angular.z
    finally:
        node.destroy_node()
