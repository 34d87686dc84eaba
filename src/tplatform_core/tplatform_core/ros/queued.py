"""Drain a subscription's queue inside its callback.

rclpy's executor takes one message per wake-up: it rebuilds the wait set of every entity
of the node in Python, waits, takes one message and runs the callback as a task, about
250 us a message on this machine's nodes against 65-75 us for the callbacks themselves.
When a node falls behind (a loaded machine, a burst after a stall of the driver) that cost
per message is what keeps it behind. A callback that also handles the messages already
queued behind the one it was given pays the executor once per batch; with an empty queue
it costs one failed take (a few microseconds).
"""
from __future__ import annotations

from typing import Any, Callable, Iterator

# Messages handled per executor wake-up at most, so that timers and services still run
# (at 1 kHz input: 20 ms of stream).
DEFAULT_BATCH_LIMIT = 20


def queued_messages(subscription: Any, limit: int = DEFAULT_BATCH_LIMIT) -> Iterator[Any]:
    """Yield up to ``limit`` messages already waiting in ``subscription``'s queue, oldest
    first, without waiting (same take as rclpy's executor)."""
    handle = subscription.handle
    for _ in range(limit):
        with handle:
            info = handle.take_message(subscription.msg_type, subscription.raw)
        if info is None:
            return
        yield info[0]


def create_draining_subscription(node: Any, msg_type: type, topic: str,
                                 handler: Callable[[Any], None], qos: Any, *,
                                 limit: int = DEFAULT_BATCH_LIMIT, **kwargs: Any) -> Any:
    """``node.create_subscription`` whose callback runs ``handler`` on the executor's message
    and then on up to ``limit`` messages queued behind it (``kwargs``: raw,
    qos_overriding_options, ...). Returns the subscription."""
    subscription = None

    def on_message(msg: Any) -> None:
        handler(msg)
        for queued in queued_messages(subscription, limit):
            handler(queued)

    subscription = node.create_subscription(msg_type, topic, on_message, qos, **kwargs)
    return subscription
