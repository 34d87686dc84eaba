"""The plate's twist in its own frame, as nav_msgs/Odometry carries it, and its covariance
(no rclpy).

/tplatform/twist gives q_dot = [q_x_dot, q_y_dot, alpha_dot] in tplatform_base, the frame
of q (1). nav_msgs/Odometry (REP 105) gives the twist in its child_frame_id, the plate frame
0'-x'y' (origin at the plate's centre of mass, axes turned by alpha): the velocity of the
plate's origin in the plate's own axes, ::

    v' = R(alpha)^T [q_x_dot; q_y_dot],    omega' = alpha_dot                    (O1)

with R(alpha) the rotation matrix of (2) (the plate's axes in base coordinates). The
rotation is about z, which both frames share, so the angular rate is the same in both.

Its covariance is the first-order propagation of the published covariance C of
x = [q; q_dot] (ekf/covariance.py) through (O1), Sigma' = J C J^T with J = d[v'; omega']/dx::

    J = [[0, 0,  v'_y,  cos(alpha), sin(alpha), 0],
         [0, 0, -v'_x, -sin(alpha), cos(alpha), 0],
         [0, 0,  0,     0,          0,          1]]                              (O2)

(the alpha column is dR^T/dalpha [q_x_dot; q_y_dot] = [v'_y; -v'_x]), so the uncertainty of
alpha and its correlation with q_dot enter the body-frame velocity as they do. The ROS
layout is that of :func:`~tplatform_estimation.ekf.covariance.ros_twist_covariance`: the
3x3 block at (v_x, v_y, w_z) = (0, 1, 5), UNOBSERVED_VARIANCE on v_z, w_x, w_y.
"""
from __future__ import annotations

import math

from numba import njit

from tplatform_estimation.ekf.covariance import ROS_INDEX, ROS_UNOBSERVED, UNOBSERVED_VARIANCE


@njit(cache=True)
def body_twist(q, q_dot, out3):
    """(O1): [v'_x, v'_y, omega'] [m/s, m/s, rad/s] into ``out3`` from q (3,) [m, m, rad]
    and q_dot (3,) [m/s, m/s, rad/s]. No allocation."""
    c = math.cos(q[2])
    s = math.sin(q[2])
    out3[0] = c * q_dot[0] + s * q_dot[1]
    out3[1] = -s * q_dot[0] + c * q_dot[1]
    out3[2] = q_dot[2]


@njit(cache=True)
def ros_body_twist_covariance(q, q_dot, C6, out36):
    """(O2): the ROS twist covariance (v_x, v_y, v_z, w_x, w_y, w_z; row-major (36,)) of
    the body-frame twist into ``out36``, from q (3,), q_dot (3,) and the published
    covariance C6 (6, 6) of [q; q_dot] [SI^2]. Every entry is written; no allocation."""
    c = math.cos(q[2])
    s = math.sin(q[2])
    vx = c * q_dot[0] + s * q_dot[1]
    vy = -s * q_dot[0] + c * q_dot[1]
    # J of (O2) on the entries it depends on, x[2:6] = alpha, q_x_dot, q_y_dot, alpha_dot
    J = ((vy, c, s, 0.0), (-vx, -s, c, 0.0), (0.0, 0.0, 0.0, 1.0))
    for k in range(36):
        out36[k] = 0.0
    for a in range(3):
        for b in range(a, 3):
            acc = 0.0
            for m in range(4):
                for n in range(4):
                    acc += J[a][m] * C6[2 + m, 2 + n] * J[b][n]
            out36[6 * ROS_INDEX[a] + ROS_INDEX[b]] = acc
            out36[6 * ROS_INDEX[b] + ROS_INDEX[a]] = acc
    for a in range(3):
        out36[7 * ROS_UNOBSERVED[a]] = UNOBSERVED_VARIANCE
