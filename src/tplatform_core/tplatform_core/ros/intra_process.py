"""Delivery between the nodes of one process without DDS (rclcpp's intra-process
communication, for the raw streams of composed rclpy nodes).

rclpy has no intra-process path: a message from one node to another node of the same
process is serialized, handed to DDS, received by DDS's own thread, queued, and taken by the
executor after a wake-up. At 1 kHz that round trip costs the receiving side more than its
filter step. :class:`IntraProcess` is shared by the nodes that one process composes: a
publisher made through it still publishes on DDS (outside subscribers, a recorder, see the
topic as before), and :meth:`LocalPublisher.deliver` then calls, in the publishing thread,
the callback of every subscription made through it on the same resolved topic, with the same
serialized bytes. The publishing node delivers when its own callback has done its work, so
that its processing time and latency do not include the receiver's.
Such a subscription has no DDS reader: it receives only what this process publishes on the
topic, in order, none lost, at the publish call (no queue, so its QoS depth does not apply).

A subscription whose topic has no publisher in the bus when it is made is a DDS
subscription as usual; so the publishing node must be built first. Only raw (bytes)
callbacks are delivered: the bytes are what DDS would carry, so the receiver's code and its
results are the same either way.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Callable


@dataclass
class LocalSubscription:
    """A subscription served in process: what :meth:`IntraProcess.create_subscription`
    returns when the topic has a publisher in the bus."""

    topic_name: str                     #: resolved topic name
    callback: Callable[[bytes], None]


@dataclass
class LocalPublisher:
    """A DDS publisher that also hands each serialized message to the in-process
    subscriptions of its topic."""

    publisher: Any                      #: the rclpy Publisher
    subscriptions: list[LocalSubscription] = field(default_factory=list)
    _pending: list[bytes] = field(default_factory=list)

    @property
    def topic_name(self) -> str:
        return self.publisher.topic_name

    def publish(self, data: bytes) -> None:
        """Publish ``data`` (CDR bytes) on DDS and keep it for :meth:`deliver`."""
        self.publisher.publish(data)
        if self.subscriptions:
            self._pending.append(data)

    def deliver(self) -> None:
        """Hand what was published since the last call to every local subscription, in
        order (a callback that publishes again on this topic is delivered in the same call)."""
        pending = self._pending
        while pending:
            data = pending.pop(0)
            for sub in self.subscriptions:
                sub.callback(data)


class IntraProcess:
    """The in-process topics of one process's composed nodes (see the module docstring)."""

    def __init__(self) -> None:
        self._publishers: dict[str, LocalPublisher] = {}

    def create_publisher(self, node: Any, msg_type: type, topic: str, qos: Any,
                         **kwargs: Any) -> LocalPublisher:
        """``node.create_publisher(msg_type, topic, qos, **kwargs)``, registered for local
        delivery under its resolved name (one publisher per topic)."""
        pub = LocalPublisher(node.create_publisher(msg_type, topic, qos, **kwargs))
        if pub.topic_name in self._publishers:
            raise ValueError(f'intra-process: {pub.topic_name} already has a publisher')
        self._publishers[pub.topic_name] = pub
        return pub

    def create_subscription(self, node: Any, msg_type: type, topic: str,
                            callback: Callable[[bytes], None], qos: Any,
                            **kwargs: Any) -> Any:
        """A :class:`LocalSubscription` if ``topic`` (resolved by ``node``) has a publisher in
        this bus, else ``node.create_subscription(..., raw=True)``, as usual."""
        name = node.resolve_topic_name(topic)
        pub = self._publishers.get(name)
        if pub is None:
            return node.create_subscription(msg_type, topic, callback, qos, raw=True, **kwargs)
        sub = LocalSubscription(name, callback)
        pub.subscriptions.append(sub)
        return sub
