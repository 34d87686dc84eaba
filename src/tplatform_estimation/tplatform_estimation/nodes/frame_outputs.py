"""The pose estimator's frame outputs: the transform of the plate on /tf and nav_msgs/Odometry.

* /tf (tf2_msgs/TFMessage, parameter ``publish_tf``): frame_id -> child_frame_id with every
  valid pose, translation (q_x, q_y, 0) and rotation alpha about z, the pose of the plate
  frame in tplatform_base (docs/ARCHITECTURE.md, Frames), stamped like the pose.
  tf2_msgs is in every apt ROS 2 install but has no wheel on PyPI: where it cannot be
  imported, /tf is off and the node says so once (at start, or when publish_tf is set).
* /tplatform/odom (nav_msgs/Odometry, parameter ``publish_odom``, off by default): header
  frame_id and child_frame_id as the transform; pose and its covariance as /tplatform/pose;
  twist and its covariance in child_frame_id, as REP 105 and nav_msgs define them: the
  velocity of the plate origin in the plate's axes (ekf/odometry.py (O1), (O2)).

Publishers exist only while their output is on, and the messages are built once and filled
in place: publish serialises at once, and building messages anew costs more than the filter
step on the 1 kHz path.
"""
from __future__ import annotations

import math
from typing import Any

import numpy as np
from geometry_msgs.msg import TransformStamped
from nav_msgs.msg import Odometry

from tplatform_core.topics import ODOMETRY, TF
from tplatform_estimation.ekf.odometry import body_twist, ros_body_twist_covariance

try:    # not a wheel on PyPI; an apt ROS 2 install has it
    from tf2_msgs.msg import TFMessage
except ImportError:
    TFMessage = None

# /tf is reliable with a deep queue, as tf2_ros.TransformBroadcaster offers it (its
# DynamicBroadcasterQoS: depth 100); /tplatform/odom like /tplatform/pose.
TF_QUEUE_DEPTH = 100
ODOM_QUEUE_DEPTH = 10
TF2_MISSING = ('publish_tf is true, but tf2_msgs is not installed (it has no PyPI wheel; an '
               'apt ROS 2 install has it): /tf is off; the pose is on /tplatform/pose')


class FrameOutputs:
    """/tf and odometry of one node; ``tf_message_type`` is tf2_msgs' TFMessage (None where
    it is missing; injectable for tests)."""

    def __init__(self, node: Any, tf_message_type: type | None = TFMessage) -> None:
        self._node = node
        self._tf_type = tf_message_type
        self._tf_pub: Any = None
        self._odom_pub: Any = None
        self._said_tf_missing = False
        self.tf_state = 'off'
        self._transform = TransformStamped()
        self._tf_msg = tf_message_type(transforms=[self._transform]) if tf_message_type else None
        self._odom = Odometry()
        self._twist = np.zeros(3)
        self._twist_cov = np.zeros(36)

    @property
    def active(self) -> bool:
        """Whether :meth:`publish` has anything to do."""
        return self._tf_pub is not None or self._odom_pub is not None

    def configure(self, config: Any) -> None:
        """Match the publishers and frame names to ``config`` (PoseEstimatorConfig:
        publish_tf, publish_odom, frame_id, child_frame_id)."""
        for header, child in ((self._transform.header, self._transform),
                              (self._odom.header, self._odom)):
            header.frame_id = config.frame_id
            child.child_frame_id = config.child_frame_id
        want_tf = bool(config.publish_tf)
        if want_tf and self._tf_type is None:
            self.tf_state = 'off: tf2_msgs missing'
            if not self._said_tf_missing:
                self._said_tf_missing = True
                self._node.get_logger().info(TF2_MISSING)
            want_tf = False
        elif not want_tf:
            self.tf_state = 'off (publish_tf false)'
        else:
            self.tf_state = f'on {TF}'
        self._tf_pub = self._match(self._tf_pub, want_tf, self._tf_type, TF,
                                   TF_QUEUE_DEPTH)
        self._odom_pub = self._match(self._odom_pub, bool(config.publish_odom), Odometry,
                                     ODOMETRY, ODOM_QUEUE_DEPTH)

    def _match(self, pub: Any, wanted: bool, msg_type: type | None, topic: str,
               depth: int) -> Any:
        if wanted and pub is None:
            return self._node.create_publisher(msg_type, topic, depth)
        if not wanted and pub is not None:
            self._node.destroy_publisher(pub)
            return None
        return pub

    def publish(self, sec: int, nanosec: int, q: np.ndarray, q_dot: np.ndarray,
                covariance: np.ndarray, pose_covariance: np.ndarray) -> None:
        """One valid estimate: stamp ``sec``, ``nanosec``; q (3,) [m, m, rad], q_dot (3,),
        the published covariance (6, 6) of [q; q_dot] and its ROS pose layout (36,)."""
        qx, qy = float(q[0]), float(q[1])
        half = 0.5 * float(q[2])
        rz, rw = math.sin(half), math.cos(half)
        if self._tf_pub is not None:
            tr = self._transform
            tr.header.stamp.sec = sec
            tr.header.stamp.nanosec = nanosec
            tr.transform.translation.x = qx
            tr.transform.translation.y = qy
            tr.transform.rotation.z = rz
            tr.transform.rotation.w = rw
            self._tf_pub.publish(self._tf_msg)
        if self._odom_pub is not None:
            od = self._odom
            od.header.stamp.sec = sec
            od.header.stamp.nanosec = nanosec
            p = od.pose.pose
            p.position.x = qx
            p.position.y = qy
            p.orientation.z = rz
            p.orientation.w = rw
            od.pose.covariance = pose_covariance
            body_twist(q, q_dot, self._twist)
            v = od.twist.twist
            v.linear.x = float(self._twist[0])
            v.linear.y = float(self._twist[1])
            v.angular.z = float(self._twist[2])
            ros_body_twist_covariance(q, q_dot, covariance, self._twist_cov)
            od.twist.covariance = self._twist_cov
            self._odom_pub.publish(od)

    def values(self) -> dict[str, str]:
        """Key values for /diagnostics."""
        return {'tf': self.tf_state,
                'odometry': f'on {self._node.resolve_topic_name(ODOMETRY)}' if self._odom_pub is not None else 'off'}
