"""A monitor node in the calling process: subscribes to the system topics, publishes commands."""
from __future__ import annotations

import threading
import time
from dataclasses import dataclass, field

import rclpy
from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import PoseWithCovarianceStamped
from rclpy.executors import SingleThreadedExecutor
from rclpy.qos import QoSProfile, ReliabilityPolicy
from tplatform_interfaces.msg import (ActuatorState, CameraMeasurement, ElectricalSamples,
                                      PlatformState, VoltageCommand)

from tplatform_core import topics as names

NS = 1_000_000_000


@dataclass
class Received:
    """What the monitor saw since the last :meth:`Monitor.take` (lists of tuples)."""

    electrical: list = field(default_factory=list)       # (recv_ns, stamp_ns, first_seq, n, T_s)
    actuator: list = field(default_factory=list)         # (recv_ns, stamp_ns, last_seq, valid1, valid2, l1, l2)
    state: list = field(default_factory=list)            # (recv_ns, stamp_ns, q_x, q_y, alpha, valid)
    pose: list = field(default_factory=list)             # (recv_ns, stamp_ns)
    ground_truth: list = field(default_factory=list)     # (stamp_ns, q_x, q_y, alpha)
    applied: list = field(default_factory=list)          # (recv_ns, stamp_ns, v1, v2)
    # (recv_ns, name, level, message, values, sent_ns, hardware_id)
    diagnostics: list = field(default_factory=list)


class Monitor:
    """Subscribes to every system topic in this process (executor in a thread).

    The monitor node runs in ``namespace`` ('' or '/': the root), so it watches the platform
    of that namespace (relative topic names, as the nodes use them); /diagnostics is shared
    by every namespace."""

    #: Topics a monitor can watch (electrical and applied voltage are 1 kHz each: subscribe
    #: to them only when needed, every subscription here costs CPU that the nodes lack).
    TOPICS = ('electrical', 'actuator', 'state', 'pose', 'ground_truth', 'applied', 'diagnostics')

    def __init__(self, node_name: str = 'reliability_monitor', *, keep_all: bool = True,
                 topics: tuple[str, ...] = TOPICS, namespace: str = '') -> None:
        self.node = rclpy.create_node(node_name, namespace=names.normalise_namespace(namespace))
        self._lock = threading.Lock()
        self._rx = Received()
        self.keep_all = keep_all
        self.all = Received()
        best = QoSProfile(depth=200, reliability=ReliabilityPolicy.BEST_EFFORT)
        rel = QoSProfile(depth=200, reliability=ReliabilityPolicy.RELIABLE)
        table = {
            'electrical': (ElectricalSamples, names.ELECTRICAL, self._on_electrical, best),
            'actuator': (ActuatorState, names.ACTUATOR_STATE, self._on_actuator, best),
            'state': (PlatformState, names.STATE, self._on_state, rel),
            'pose': (PoseWithCovarianceStamped, names.POSE, self._on_pose, rel),
            'ground_truth': (CameraMeasurement, names.GROUND_TRUTH, self._on_truth, best),
            'applied': (VoltageCommand, names.APPLIED_VOLTAGE, self._on_applied, best),
            'diagnostics': (DiagnosticArray, names.DIAGNOSTICS, self._on_diag, rel),
        }
        for name in topics:
            self.node.create_subscription(*table[name])
        self.command_pub = self.node.create_publisher(
            VoltageCommand, names.VOLTAGE_COMMAND,
            QoSProfile(depth=10, reliability=ReliabilityPolicy.RELIABLE))
        self._executor = SingleThreadedExecutor()
        self._executor.add_node(self.node)
        self._thread = threading.Thread(target=self._spin, name='monitor', daemon=True)
        self._running = True
        self._thread.start()

    def _spin(self) -> None:
        while self._running:
            try:
                self._executor.spin_once(timeout_sec=0.1)
            except Exception:  # noqa: BLE001 - shutting down under us
                if not self._running:
                    return
                raise

    def close(self) -> None:
        self._running = False
        self._thread.join(timeout=2.0)
        self._executor.remove_node(self.node)
        self.node.destroy_node()

    def _add(self, kind: str, item: tuple) -> None:
        with self._lock:
            getattr(self._rx, kind).append(item)
            if self.keep_all:
                getattr(self.all, kind).append(item)

    @staticmethod
    def _ns(stamp) -> int:
        return stamp.sec * NS + stamp.nanosec

    def _on_electrical(self, msg) -> None:
        self._add('electrical', (time.time_ns(), self._ns(msg.header.stamp), msg.first_sequence,
                                 len(msg.voltage_1), msg.sample_period))

    def _on_actuator(self, msg) -> None:
        self._add('actuator', (time.time_ns(), self._ns(msg.header.stamp), msg.last_sequence,
                               bool(msg.valid[0]), bool(msg.valid[1]), msg.length[0], msg.length[1]))

    def _on_state(self, msg) -> None:
        self._add('state', (time.time_ns(), self._ns(msg.header.stamp), msg.q[0], msg.q[1],
                            msg.q[2], bool(msg.valid)))

    def _on_pose(self, msg) -> None:
        self._add('pose', (time.time_ns(), self._ns(msg.header.stamp)))

    def _on_truth(self, msg) -> None:
        self._add('ground_truth', (self._ns(msg.header.stamp), msg.q[0], msg.q[1], msg.q[2]))

    def _on_applied(self, msg) -> None:
        self._add('applied', (time.time_ns(), self._ns(msg.header.stamp), msg.voltage[0],
                              msg.voltage[1]))

    def _on_diag(self, msg) -> None:
        now = time.time_ns()
        sent = self._ns(msg.header.stamp)
        for st in msg.status:
            self._add('diagnostics', (now, st.name, int.from_bytes(st.level, 'little')
                                      if isinstance(st.level, bytes) else int(st.level),
                                      st.message, {kv.key: kv.value for kv in st.values}, sent,
                                      st.hardware_id))

    def take(self) -> Received:
        """Everything received since the last call (and forget it here)."""
        with self._lock:
            rx, self._rx = self._rx, Received()
        return rx

    def snapshot(self) -> Received:
        """Copy of everything received since start (keep_all)."""
        with self._lock:
            return Received(**{k: list(v) for k, v in self.all.__dict__.items()})

    def clear(self) -> None:
        with self._lock:
            self._rx = Received()
            self.all = Received()

    def wait_for(self, predicate, timeout: float, poll: float = 0.05) -> bool:
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            if predicate():
                return True
            time.sleep(poll)
        return bool(predicate())

    def publish_command(self, v1: float, v2: float) -> None:
        msg = VoltageCommand()
        msg.header.stamp = self.node.get_clock().now().to_msg()
        msg.voltage = [float(v1), float(v2)]
        self.command_pub.publish(msg)
