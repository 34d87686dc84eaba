"""recorder: write the system's topics to a rosbag2 (MCAP, zstd), for machines without ``ros2 bag``.

Messages are stored as the CDR bytes that arrived (raw subscriptions), stamped
with their receive time: the time DDS received them (system clock), or the node
clock's time of the take under use_sim_time. The node wakes at most every BATCH_PERIOD
and then writes what has queued (QUEUE_DEPTH per topic): a recorder's latency does not
matter, its cost per wake-up does. On Ctrl-C (SIGINT, SIGTERM) what had reached the
queues is written before the bag is closed.

A topic is subscribed as ``ros2 bag record`` does (``reliability: publishers``): reliable
when every publisher of it offers reliable, so that reliable streams reach the bag complete
through a stall of the machine (a 60 s soak on a loaded machine lost 170 ms of electrical
samples to a best-effort recorder, none to a reliable one). ``reliability: best_effort``
subscribes every topic best effort: a reliable publisher then pays nothing for the recorder
beyond the send (no heartbeats, no acknowledgements; on the EKF's three 1 kHz outputs about
a fifth of the pose_estimator's CPU), at the price of what a stall or a burst drops (57 of
300 messages of a ``bag_player --rate 0`` replay on a loaded machine). What DDS reports
lost (the subscription's message-lost event: sequence numbers that never arrived) is logged
as it happens and counted per topic in the closing summary.

Topic names are resolved as the node's own (relative names under its namespace, remapping
applied), so the default list records the platform of the recorder's namespace:
/robot_a/tplatform/... with ``-r __ns:=/robot_a``, and /diagnostics, where the statuses of
every namespace arrive. Without ``output`` the bag is ``<output_prefix>_<namespace>_<local
time>`` (namespace left out in the root namespace; a suffix _2, _3, ... when that exists
already), so that runs never collide; a given ``output`` that exists is an error.

Examples:
    ros2 run tplatform_estimation recorder --ros-args -p output:=bags/demo \\
        -p topics:="['tplatform/electrical', 'tplatform/pose']"
    ros2 run tplatform_estimation recorder --ros-args -r __ns:=/robot_a \\
        -p output_prefix:=bags/robot_a
"""
from __future__ import annotations

import sys
import time
from pathlib import Path

from rclpy.event_handler import (QoSMessageLostInfo, QoSSubscriptionEventType,
                                 SubscriptionEventCallbacks)
from rclpy.node import Node
from rclpy.qos import QoSProfile, ReliabilityPolicy
from rosbags.rosbag2 import WriterError

from tplatform_core import bagio
from tplatform_core import topics
from tplatform_core.cdr import message_class
from tplatform_core.params import ParameterError, ParamSpec, ParamTable
from tplatform_core.ros.cli import run_node
from tplatform_core.ros.node_time import NodeTime
from tplatform_core.ros.parameters import DeclaredParameters

# Relative: the platform of the recorder's own namespace.
DEFAULT_TOPICS = (
    *topics.PLATFORM_TOPICS,
    topics.DIAGNOSTICS,            # what the nodes ran and reported (the demo reads it)
)
DEFAULT_PREFIX = 'bags/recording'

#: Time between two wake-ups [s]: every topic's queue is written out in one go.
BATCH_PERIOD = 0.02
#: Messages each subscription queues (2 s of a 1 kHz stream: a pause of the recorder, a
#: slow disk, loses nothing).
QUEUE_DEPTH = 2000

RECORDER_PARAMS = ParamTable('recorder', (
    ParamSpec('output', '', '-', 'Bag folder to create (must not exist); empty: a new '
              '<output_prefix>_<namespace>_<time>', read_only=True),
    ParamSpec('output_prefix', DEFAULT_PREFIX, '-', 'Start of the bag folder name when output '
              'is empty', read_only=True),
    ParamSpec('topics', DEFAULT_TOPICS, '-', 'Topics to record; relative names are resolved '
              'in the node\'s namespace', item=str, read_only=True),
    ParamSpec('discovery_period', 0.5, 's', 'How often to look for publishers of topics not yet subscribed',
              low=0.05, high=10.0, read_only=True),
    ParamSpec('reliability', 'publishers', '-', 'How the topics are subscribed: publishers '
              '(reliable when every publisher of the topic offers it, as ros2 bag record) or '
              'best_effort (every topic; the publishers pay no acknowledgements, a stall of '
              'the recorder loses messages)',
              choices=('best_effort', 'publishers'), read_only=True),
))


def default_bag_path(prefix: str, namespace: str, stamp: str | None = None) -> Path:
    """``<prefix>_<namespace>_<stamp>`` (stamp: local time YYYYmmdd_HHMMSS; the namespace with
    '/' as '_', left out in the root namespace) that does not exist yet: a suffix _2, _3, ...
    when two recorders start in the same second."""
    stamp = stamp or time.strftime('%Y%m%d_%H%M%S')
    ns = namespace.strip('/').replace('/', '_')
    base = f'{prefix}_{ns}_{stamp}' if ns else f'{prefix}_{stamp}'
    path, k = Path(base), 1
    while path.exists():
        k += 1
        path = Path(f'{base}_{k}')
    return path


class Recorder(Node):
    def __init__(self) -> None:
        super().__init__('recorder')
        self.params = DeclaredParameters(self, RECORDER_PARAMS)
        out = self.params['output']
        self.path = Path(out) if out else default_bag_path(self.params['output_prefix'],
                                                           self.get_namespace())
        self.topics = [self._resolve(t) for t in self.params['topics']]
        self.bag = bagio.BagWriter(self.path)
        self.bag.__enter__()
        self.counts: dict[str, int] = {}
        self.lost: dict[str, int] = {}
        self._subs = {}
        self._time = NodeTime.of(self)       # follows a use_sim_time change at run time
        self._discover()
        self.create_timer(self.params['discovery_period'], self._discover)
        self.get_logger().info(f'recording {len(self.topics)} topics to {self.path}: '
                               + ', '.join(self.topics))

    def _resolve(self, topic: str) -> str:
        """The fully qualified name of a ``topics`` entry, as a subscription of this node has it."""
        try:
            return self.resolve_topic_name(topic)
        except Exception as exc:  # noqa: BLE001 - rclpy raises RCLError or its own types
            raise ParameterError(f'recorder: topics: {topic!r} is not a valid topic name '
                                 f'({exc})') from None

    def _discover(self) -> None:
        types = dict(self.get_topic_names_and_types())
        for topic in self.topics:
            if topic in self._subs or topic not in types:
                continue
            msgtype = types[topic][0]
            infos = self.get_publishers_info_by_topic(topic)
            if not infos:
                continue
            offered = all(i.qos_profile.reliability == ReliabilityPolicy.RELIABLE for i in infos)
            reliable = offered and self.params['reliability'] == 'publishers'
            qos = QoSProfile(depth=QUEUE_DEPTH, reliability=ReliabilityPolicy.RELIABLE
                             if reliable else ReliabilityPolicy.BEST_EFFORT)
            # the bag offers what the publishers offered, so that a reliable subscriber
            # of a replay matches as it did live
            self.bag.add_topic(topic, msgtype, sensor_data=not offered)
            self.counts[topic] = 0
            self._subs[topic] = self.create_subscription(
                message_class(msgtype), topic,
                lambda data, info, t=topic: self._store(t, data, info), qos, raw=True,
                event_callbacks=SubscriptionEventCallbacks(
                    message_lost=lambda status, t=topic: self._lost(t, status)))

    def _store(self, topic: str, data: bytes, info: dict) -> None:
        stamp = (self.get_clock().now().nanoseconds if self._time.sim
                 else info['received_timestamp'])
        self.bag.write_raw(topic, data, stamp)
        self.counts[topic] += 1

    def _lost(self, topic: str, status: QoSMessageLostInfo) -> None:
        """DDS saw sequence numbers of ``topic`` that never reached this reader (a best-effort
        reader outrun): those messages are missing from the bag."""
        self.lost[topic] = status.total_count
        self.get_logger().warning(f'{topic}: {status.total_count_change} messages lost, not in the '
                                  f'bag ({status.total_count} so far)', throttle_duration_sec=5.0)

    def _drain(self) -> None:
        """Store what is still queued in the subscriptions, and take the last message-lost
        status. On Ctrl-C the context is shut down before the executor takes what had
        already arrived; a take still works until the node is destroyed. At most
        QUEUE_DEPTH a topic: publishers that go on sending cannot hold the close up."""
        for topic, sub in self._subs.items():
            for _ in range(QUEUE_DEPTH):
                try:
                    with sub.handle:
                        taken = sub.handle.take_message(sub.msg_type, True)
                except Exception:  # noqa: BLE001 - an invalid handle: nothing more to take
                    break
                if taken is None:
                    break
                self._store(topic, *taken)
            # the executor polls events periodically: the last loss may not have been seen
            for handler in sub.event_handlers:
                if handler.event_type != QoSSubscriptionEventType.RCL_SUBSCRIPTION_MESSAGE_LOST:
                    continue
                try:
                    handler._ready_to_take_data = True   # noqa: SLF001 - take outside a wait
                    status = handler.take_data()
                except Exception:  # noqa: BLE001 - an invalid handle: the count stays
                    continue
                if status is not None and status.total_count > self.lost.get(topic, 0):
                    self.lost[topic] = status.total_count

    def close(self) -> None:
        """Write what has arrived, close the bag, print the summary."""
        self._drain()
        self.bag.__exit__(None, None, None)
        summary = ', '.join(f'{t}: {n}' for t, n in sorted(self.counts.items())) or 'nothing'
        lost = ', '.join(f'{t}: {n}' for t, n in sorted(self.lost.items()) if n)
        print(f'recorder: wrote {self.path} ({summary})'
              + (f'; lost by the transport, not in the bag: {lost}' if lost else ''), flush=True)


def main(argv: list[str] | None = None) -> int:
    # a bad parameter or an unwritable/existing bag: say so, no traceback
    return run_node(Recorder, __doc__, argv, name='recorder',
                    startup_errors=(ParameterError, bagio.BagError, OSError, WriterError),
                    on_stop=Recorder.close,
                    executor_options={'min_wake_interval': BATCH_PERIOD,
                                      'batch_limit': QUEUE_DEPTH})


if __name__ == '__main__':
    sys.exit(main())
