"""tplatform_core.ros.executor.LeanExecutor keeps rclpy's single-threaded semantics: queued
messages in order and in batches, timers, services, entities created or destroyed while
spinning, async callbacks, and shutdown. Every wait is for a condition, with a deadline."""
from __future__ import annotations

import time

import pytest

DEADLINE = 20.0


@pytest.fixture
def node(rclpy_context):
    node = rclpy_context.create_node('lean_executor_test')
    yield node
    node.destroy_node()


@pytest.fixture
def executor(rclpy_context, node):
    from tplatform_core.ros.executor import LeanExecutor
    # waitables polled at the first spin only: the batches below are the lean path's alone
    ex = LeanExecutor(batch_limit=5, waitable_poll_period=3600.0)
    ex.add_node(node)
    yield ex
    ex.remove_node(node)


def spin_until(ex, condition, deadline: float = DEADLINE) -> None:
    end = time.monotonic() + deadline
    while not condition():
        assert time.monotonic() < end, 'condition not reached before the deadline'
        ex.spin_once(timeout_sec=0.05)


def matched(ex, pub) -> None:
    spin_until(ex, lambda: pub.get_subscription_count() > 0)


def test_queued_messages_arrive_in_order_in_batches(node, executor):
    from rclpy.qos import QoSProfile
    from std_msgs.msg import Int32

    got, infos = [], []
    node.create_subscription(Int32, 'lean_a', lambda msg: got.append(msg.data), QoSProfile(depth=50))
    node.create_subscription(Int32, 'lean_b', lambda msg, info: infos.append(info),
                             QoSProfile(depth=50))
    pub = node.create_publisher(Int32, 'lean_a', QoSProfile(depth=50))
    pub_b = node.create_publisher(Int32, 'lean_b', QoSProfile(depth=50))
    matched(executor, pub)
    matched(executor, pub_b)
    executor.spin_once(timeout_sec=0.0)           # the first spin polls the waitables
    for k in range(8):
        pub.publish(Int32(data=k))
    pub_b.publish(Int32(data=0))
    batches = []
    end = time.monotonic() + DEADLINE
    while len(got) < 8 and time.monotonic() < end:
        before = len(got)
        executor.spin_once(timeout_sec=0.05)
        if len(got) > before:
            batches.append(len(got) - before)
    assert got == list(range(8))                  # in order, none lost, none twice
    assert batches and max(batches) <= 5          # batch_limit per wake-up
    spin_until(executor, lambda: infos)
    assert 'received_timestamp' in infos[0]       # callbacks with message info get it


def test_timers_services_and_entities_made_while_spinning(node, executor):
    from rcl_interfaces.srv import GetParameters
    from std_msgs.msg import Int32

    ticks, late = [], []
    timer = node.create_timer(0.01, lambda: ticks.append(time.monotonic()))
    spin_until(executor, lambda: len(ticks) >= 3)
    timer.cancel()
    n = len(ticks)
    # a cancelled timer stays in the wait set and is reported ready by rcl: never called
    end = time.monotonic() + 0.3
    while time.monotonic() < end:
        executor.spin_once(timeout_sec=0.05)
    assert len(ticks) == n

    # a subscription created from a callback is waited on from the next wake-up
    def make_sub():
        node.create_subscription(Int32, 'lean_late', lambda msg: late.append(msg.data), 10)
        node.destroy_timer(maker)
    maker = node.create_timer(0.01, make_sub)
    spin_until(executor, lambda: len(node.subscriptions and list(node.subscriptions)) > 0)
    pub = node.create_publisher(Int32, 'lean_late', 10)
    matched(executor, pub)
    pub.publish(Int32(data=7))
    spin_until(executor, lambda: late == [7])

    # the node's parameter services run through rclpy's own machinery
    client = node.create_client(GetParameters, 'lean_executor_test/get_parameters')
    spin_until(executor, client.service_is_ready)
    future = client.call_async(GetParameters.Request(names=['use_sim_time']))
    spin_until(executor, future.done)
    assert future.result().values[0].bool_value is False


def test_async_callbacks_and_shutdown(rclpy_context):
    from rclpy.context import Context
    from std_msgs.msg import Int32

    from tplatform_core.ros.executor import LeanExecutor

    ctx = Context()
    rclpy_context.init(context=ctx)
    node = rclpy_context.create_node('lean_async_test', context=ctx)
    ex = LeanExecutor(context=ctx)
    ex.add_node(node)
    got = []

    async def on_msg(msg):
        got.append(msg.data)

    node.create_subscription(Int32, 'lean_async', on_msg, 10)
    pub = node.create_publisher(Int32, 'lean_async', 10)
    matched(ex, pub)
    pub.publish(Int32(data=3))
    spin_until(ex, lambda: got == [3])
    # shutting the context down ends spin() (what SIGINT does)
    node.create_timer(0.05, lambda: ctx.try_shutdown())
    start = time.monotonic()
    from rclpy.executors import ExternalShutdownException
    try:
        ex.spin()                                 # returns, or raises as rclpy's executor does
    except ExternalShutdownException:
        pass
    assert not ctx.ok() and time.monotonic() - start < DEADLINE
    node.destroy_node()


def test_one_shot_timers_become_steady_deadlines_that_arming_does_not_reset(node, executor):
    """The executor claims a node's OneShotTimers: arming sets a due time (the rcl timer,
    whose reset would wake the wait at once, stays cancelled), the wait ends by the earliest
    due time, and a deadline fires once, after the messages of its wake-up."""
    from tplatform_core.ros.diagnostics import OneShotTimer

    fired = []
    timer = OneShotTimer(node, lambda: fired.append(executor.wakeups), 0.05)
    executor.spin_once(timeout_sec=0.0)           # the plan is built: the timer claimed
    assert timer.claimed and timer.due == float('inf')
    for _ in range(5):                            # re-armed as every input message does
        timer.arm(0.05)
        assert timer._timer.is_canceled()         # noqa: SLF001 - no rcl reset, no wake-up
        executor.spin_once(timeout_sec=0.0)
    assert not fired
    armed_at = time.monotonic()
    timer.arm(0.05)
    # one long wait: it ends at the due time, not at its own timeout
    executor.spin_once(timeout_sec=DEADLINE)
    spin_until(executor, lambda: fired)
    assert time.monotonic() - armed_at >= 0.05
    assert len(fired) == 1 and timer.due == float('inf') and timer.timeout == 0.05
    for _ in range(3):
        executor.spin_once(timeout_sec=0.0)
    assert len(fired) == 1                        # disarmed until the next arm


def test_under_use_sim_time_a_one_shot_timer_stays_an_rcl_timer(rclpy_context):
    from rclpy.parameter import Parameter

    from tplatform_core.ros.diagnostics import OneShotTimer
    from tplatform_core.ros.executor import LeanExecutor

    node = rclpy_context.create_node('lean_sim_time_test', parameter_overrides=[
        Parameter('use_sim_time', Parameter.Type.BOOL, True)])
    ex = LeanExecutor(waitable_poll_period=3600.0)
    ex.add_node(node)
    try:
        timer = OneShotTimer(node, lambda: None, 0.05)
        ex.spin_once(timeout_sec=0.0)
        # its countdown must follow the ROS clock that /clock drives, not the steady clock
        assert not timer.claimed
        timer.arm(0.05)
        assert not timer._timer.is_canceled()     # noqa: SLF001 - the rcl timer runs
    finally:
        ex.remove_node(node)
        node.destroy_node()
