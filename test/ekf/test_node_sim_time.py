"""pose_estimator under use_sim_time, driven by a /clock that this test publishes: staleness
and latency follow the ROS clock, judged by the node's own /diagnostics.

The test runs in lockstep with the node: /clock advances one 10 ms tick, then the ten
actuator states measured in that tick are sent, and the next tick waits until the node has
published the estimate of the last of them. So ROS time, as the node reads it, is never more
than one tick from a message's stamp, and every reported latency lies within +-10 ms. A
wall-clock pause with the clock frozen must not make the input stale (it did when staleness
was measured on the monotonic clock); input that stops while /clock goes on must, and the
reported staleness is the ROS time since the last input.
"""
from __future__ import annotations

import math
import threading
import time

import numpy as np
import pytest

from tplatform_estimation.ekf.models import platform_p
from tplatform_estimation.ekf.simulation import synthetic_run

MS = 1_000_000
T0 = 1_000_000 * MS           # bag time of the first measurement: 1000 s on the ROS clock
TICK = 10 * MS                # /clock step [ns]
STALENESS_TIMEOUT = 0.1       # [s]
WALL_PAUSE = 5 * STALENESS_TIMEOUT      # [s] of wall time with the clock frozen
FILTER = 'pose_estimator: filter'


@pytest.fixture(scope='module')
def sim():
    return synthetic_run(platform_p('paper_appendix.yaml', 'EKF3'), duration=1.0,
                         frequency=1.0, noise_std=1e-5, seed=5)


def wait_until(predicate, timeout: float) -> bool:
    """Poll ``predicate`` (filled by the executor thread) until true or ``timeout`` [s]."""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if predicate():
            return True
        time.sleep(0.001)
    return predicate()


def actuator_message(sim, k: int):
    from tplatform_interfaces.msg import ActuatorState
    msg = ActuatorState()
    msg.header.stamp.sec, msg.header.stamp.nanosec = divmod(T0 + k * MS, 10**9)
    msg.last_sequence = 10 * k + 9
    msg.length = sim.z[k].tolist()
    msg.drive_voltage = np.sqrt(sim.u[k]).tolist()
    msg.valid = [True, True]
    return msg


def stamp_ns(header) -> int:
    return header.stamp.sec * 10**9 + header.stamp.nanosec


def level(value) -> int:
    """A DiagnosticStatus level as int (rclpy gives byte fields as bytes of length 1)."""
    return value[0] if isinstance(value, bytes) else int(value)


def filter_reports(diags) -> list[tuple[int, int, str, dict[str, str]]]:
    """(report stamp on the node clock [ns], level, message, values) of the filter status."""
    out = []
    for arr in list(diags):
        for st in arr.status:
            if st.name == FILTER:
                out.append((stamp_ns(arr.header), level(st.level), st.message,
                            {kv.key: kv.value for kv in st.values}))
    return out


def test_staleness_and_latency_follow_the_sim_clock(rclpy_context, repo_root, start_node, sim):
    rclpy = rclpy_context
    import rclpy.executors
    from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
    from rclpy.qos import QoSProfile, ReliabilityPolicy
    from rosgraph_msgs.msg import Clock
    from tplatform_interfaces.msg import ActuatorState, PlatformState

    proc = start_node(
        'tplatform_estimation', 'pose_estimator', '--ros-args', '--params-file',
        str(repo_root / 'config/estimation/pose_estimator.yaml'),
        '-p', 'calibration:=none',          # the synthetic run is of the appendix platform
        '-p', 'use_sim_time:=true', '-p', 'diagnostics_period:=0.2',
        '-p', f'staleness_timeout:={STALENESS_TIMEOUT}',
        # lossless input, so that no lost message can be taken for a silence
        '-p', 'qos_overrides./tplatform/actuator_state.subscription.reliability:=reliable')
    node = rclpy.create_node('sim_time_probe')
    reliable = QoSProfile(depth=1000, reliability=ReliabilityPolicy.RELIABLE)
    states: list[int] = []
    diags: list = []
    clock_pub = node.create_publisher(Clock, '/clock', 10)
    pub = node.create_publisher(ActuatorState, '/tplatform/actuator_state', reliable)
    node.create_subscription(PlatformState, '/tplatform/state',
                             lambda m: states.append(stamp_ns(m.header)), reliable)
    node.create_subscription(DiagnosticArray, '/diagnostics', diags.append, 100)
    executor = rclpy.executors.SingleThreadedExecutor()
    executor.add_node(node)
    spinner = threading.Thread(target=executor.spin, daemon=True)
    spinner.start()
    clock = Clock()
    stale_level = level(DiagnosticStatus.STALE)

    def tick(t_ns: int) -> None:
        clock.clock.sec, clock.clock.nanosec = divmod(t_ns, 10**9)
        clock_pub.publish(clock)

    try:
        assert wait_until(lambda: clock_pub.get_subscription_count() > 0
                          and pub.get_subscription_count() > 0, 60.0), \
            'node did not come up: ' + (proc.stop() if proc.proc.poll() is not None else '')
        n = sim.t.shape[0]                                  # 1000 states, 1 kHz
        for j in range(1, n // 10 + 1):
            tick(T0 + j * TICK)
            for k in range(10 * (j - 1), 10 * j):           # measured within this tick
                pub.publish(actuator_message(sim, k))
            last = T0 + (10 * j - 1) * MS
            assert wait_until(lambda: states and states[-1] >= last, 10.0), \
                f'no estimate for {last} (last {states[-1:]})'
            if j == n // 20:
                # the stimulus, not a wait for the node: wall time passes, ROS time does not
                time.sleep(WALL_PAUSE)
        streaming = filter_reports(diags)
        end_input = T0 + n // 10 * TICK                     # the last tick with input
        # the input stops; /clock goes on until the node reports it stale
        t = end_input
        for _ in range(200):
            t += TICK
            tick(t)
            if wait_until(lambda: any(r[1] == stale_level and r[0] > end_input
                                      for r in filter_reports(diags)), 0.01):
                break
    finally:
        executor.shutdown()
        spinner.join(timeout=5.0)
        node.destroy_node()
    out = proc.stop()
    assert 'Traceback' not in out, out

    # while streaming: latency within one tick, on the ROS clock; no stale event at all,
    # the wall-clock pause included
    assert all(r[3]['stale_events_total'] == '0' for r in streaming), \
        [(r[0], r[2]) for r in streaming]
    with_latency = [r for r in streaming if not math.isnan(float(r[3]['latency_p50 [s]']))]
    assert len(with_latency) >= 3, streaming
    for stamp, _, message, kv in with_latency:
        assert -0.0101 <= float(kv['latency_p50 [s]']) <= 0.0101, kv
        assert abs(float(kv['latency_max [s]'])) <= 0.0101, kv
        assert kv['latency_off_clock_total'] == '0'
        assert T0 < stamp <= end_input                      # reports stamped on the ROS clock
        assert kv['clock'] == 'ros /clock (use_sim_time)'
        if stamp >= T0 + 10 * TICK:         # learnt (the first /clock may come late)
            assert float(kv['clock_resolution [s]']) == pytest.approx(TICK * 1e-9, rel=1e-6)
    # after the input stopped: stale by ROS time, once, with the ROS time since the input
    stale = [r for r in filter_reports(diags) if r[1] == stale_level and r[0] > end_input]
    assert stale, filter_reports(diags)[-3:]
    stamp, _, message, kv = stale[-1]
    assert kv['stale_events_total'] == '1' and kv['stale'] == 'True', kv
    # the last input arrived at end_input or a tick before, and the node subtracts two ticks
    # (ros.node_time: age_slack) from what it reads
    since_input = (stamp - end_input) * 1e-9
    staleness = float(kv['staleness [s]'])
    assert since_input - 0.0201 <= staleness <= since_input - 0.0099, (staleness, since_input)
    print(f'{len(with_latency)} streaming reports, latency p50 '
          f'{[r[3]["latency_p50 [s]"] for r in with_latency]}; stale after '
          f'{since_input:.3f} s of ROS time: {message}')
