"""pose_estimator's frame outputs as its own process: nav_msgs/Odometry on /tplatform/odom
(publish_odom) consistent with the pose, and /tf: published where tf2_msgs is installed,
else off with one log line, also when publish_tf is set again at run time. Judged by what
the node publishes and by its /diagnostics."""
from __future__ import annotations

import importlib.util
import math

import numpy as np
import pytest

from tplatform_estimation.ekf.models import platform_p
from tplatform_estimation.ekf.simulation import synthetic_run
from tplatform_estimation.nodes.frame_outputs import TF2_MISSING

STAMP0 = 1_765_000_000_000_000_000
MS = 1_000_000
N = 300
HAVE_TF2 = importlib.util.find_spec('tf2_msgs') is not None


@pytest.fixture(scope='module')
def sim():
    return synthetic_run(platform_p('paper_appendix.yaml', 'EKF3'), duration=N * 1e-3,
                         frequency=1.0, noise_std=1e-5, seed=5)


def stamp_ns(header) -> int:
    return header.stamp.sec * 10**9 + header.stamp.nanosec


def test_odometry_and_tf(rclpy_context, repo_root, start_node, sim):
    rclpy = rclpy_context
    from diagnostic_msgs.msg import DiagnosticArray
    from geometry_msgs.msg import PoseWithCovarianceStamped, TwistWithCovarianceStamped
    from nav_msgs.msg import Odometry
    from rcl_interfaces.srv import SetParameters
    from rclpy.parameter import Parameter
    from rclpy.qos import QoSProfile, ReliabilityPolicy
    from tplatform_interfaces.msg import ActuatorState

    from tplatform_testing import spin_until

    proc = start_node(
        'tplatform_estimation', 'pose_estimator', '--ros-args', '--params-file',
        str(repo_root / 'config/estimation/pose_estimator.yaml'), '-p', 'calibration:=none',
        '-p', 'publish_odom:=true', '-p', 'child_frame_id:=plate', '-p',
        'diagnostics_period:=0.2',
        '-p', 'qos_overrides./tplatform/actuator_state.subscription.reliability:=reliable')
    node = rclpy.create_node('frames_probe')
    reliable = QoSProfile(depth=1000, reliability=ReliabilityPolicy.RELIABLE)
    odoms, poses, twists, tfs, diags = [], [], [], [], []
    pub = node.create_publisher(ActuatorState, '/tplatform/actuator_state', reliable)
    node.create_subscription(Odometry, '/tplatform/odom', odoms.append, reliable)
    node.create_subscription(PoseWithCovarianceStamped, '/tplatform/pose', poses.append, reliable)
    node.create_subscription(TwistWithCovarianceStamped, '/tplatform/twist', twists.append,
                             reliable)
    node.create_subscription(DiagnosticArray, '/diagnostics', diags.append, 100)
    if HAVE_TF2:
        from tf2_msgs.msg import TFMessage
        node.create_subscription(TFMessage, '/tf', tfs.append, reliable)

    def report() -> dict[str, str]:
        for arr in reversed(diags):
            for st in arr.status:
                if st.name == 'pose_estimator: filter':
                    return {kv.key: kv.value for kv in st.values}
        return {}

    try:
        assert spin_until(node, lambda: pub.get_subscription_count() > 0 and report(),
                          timeout=60.0), 'node did not come up: ' + (
            proc.stop() if proc.proc.poll() is not None else '')
        assert report()['odometry'] == 'on /tplatform/odom'
        assert report()['tf'] == ('on /tf' if HAVE_TF2 else 'off: tf2_msgs missing')
        for k in range(N):
            msg = ActuatorState()
            msg.header.stamp.sec, msg.header.stamp.nanosec = divmod(STAMP0 + k * MS, 10**9)
            msg.last_sequence = 10 * k + 9
            msg.length = sim.z[k].tolist()
            msg.drive_voltage = np.sqrt(sim.u[k]).tolist()
            msg.valid = [True, True]
            pub.publish(msg)
            spin_until(node, lambda: False, timeout=0.001)
        last = STAMP0 + (N - 1) * MS
        assert spin_until(node, lambda: poses and stamp_ns(poses[-1].header) == last
                          and odoms and stamp_ns(odoms[-1].header) == last, timeout=30.0)

        # publish_tf set again at run time: where tf2_msgs is missing, not said again
        par = node.create_client(SetParameters, '/pose_estimator/set_parameters')
        assert par.wait_for_service(timeout_sec=10.0)
        for value in (False, True):
            fut = par.call_async(SetParameters.Request(parameters=[
                Parameter('publish_tf', value=value).to_parameter_msg()]))
            assert spin_until(node, fut.done, timeout=10.0) and fut.result().results[0].successful
    finally:
        node.destroy_node()
    out = proc.stop()
    assert 'Traceback' not in out, out

    pose_at = {stamp_ns(p.header): p for p in poses}
    twist_at = {stamp_ns(t.header): t for t in twists}
    assert len(odoms) == len(poses) == len(twists) > 0.9 * N
    for od in odoms:
        pose, twist = pose_at[stamp_ns(od.header)], twist_at[stamp_ns(od.header)]
        assert (od.header.frame_id, od.child_frame_id) == ('tplatform_base', 'plate')
        assert od.pose.pose == pose.pose.pose
        assert list(od.pose.covariance) == list(pose.pose.covariance)
        # the base-frame twist turned by -alpha into the plate frame (O1); the angular rate
        # is the same in both
        a = 2 * math.atan2(pose.pose.pose.orientation.z, pose.pose.pose.orientation.w)
        v = twist.twist.twist
        assert od.twist.twist.linear.x == pytest.approx(
            math.cos(a) * v.linear.x + math.sin(a) * v.linear.y, rel=1e-9, abs=1e-15)
        assert od.twist.twist.linear.y == pytest.approx(
            -math.sin(a) * v.linear.x + math.cos(a) * v.linear.y, rel=1e-9, abs=1e-15)
        assert od.twist.twist.angular.z == v.angular.z
    if HAVE_TF2:
        transforms = [t for m in tfs for t in m.transforms]
        assert len(transforms) == len(poses)
        tr = transforms[-1]
        assert (tr.header.frame_id, tr.child_frame_id) == ('tplatform_base', 'plate')
        assert tr.transform.translation.x == poses[-1].pose.pose.position.x
    else:
        assert out.count(TF2_MISSING) == 1, out
