"""rosbag2 reading and writing with the project's message types, through the ``rosbags`` library.

No rclpy: offline tools (simulate, calibrate, evaluate) and tests use this on
machines without ``ros2 bag``. Bags are written as MCAP (Jazzy's default
storage) with zstd chunk compression, and carry the full message definitions,
so any rosbag2 reader decodes them without this workspace.

    ts = typestore()
    with BagWriter(path) as bag:
        bag.add_topic(ELECTRICAL_TOPIC, ELECTRICAL_SAMPLES, sensor_data=True)
        bag.write(ELECTRICAL_TOPIC, msg, stamp_ns)
    for rec in read_messages(path, topics=[ELECTRICAL_TOPIC]):
        rec.topic, rec.msgtype, rec.log_time_ns, rec.msg
"""
from __future__ import annotations

import os
from collections.abc import Iterable, Iterator
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import Any

from rosbags.interfaces import (Qos, QosDurability, QosHistory, QosLiveliness, QosReliability,
                                QosTime)
from rosbags.rosbag2 import StoragePlugin, Writer
from rosbags.rosbag2.enums import CompressionFormat, CompressionMode
from rosbags.typesys import Stores, get_types_from_msg, get_typestore
from rosbags.typesys.store import Typestore

INTERFACES_PACKAGE = 'tplatform_interfaces'
ELECTRICAL_SAMPLES = 'tplatform_interfaces/msg/ElectricalSamples'
ACTUATOR_STATE = 'tplatform_interfaces/msg/ActuatorState'
PLATFORM_STATE = 'tplatform_interfaces/msg/PlatformState'
VOLTAGE_COMMAND = 'tplatform_interfaces/msg/VoltageCommand'
CAMERA_MEASUREMENT = 'tplatform_interfaces/msg/CameraMeasurement'
CUSTOM_TYPES = (ELECTRICAL_SAMPLES, ACTUATOR_STATE, PLATFORM_STATE, VOLTAGE_COMMAND,
                CAMERA_MEASUREMENT)

# Topic names used across the system (docs/ARCHITECTURE.md).
ELECTRICAL_TOPIC = '/tplatform/electrical'
APPLIED_VOLTAGE_TOPIC = '/tplatform/applied_voltage'
GROUND_TRUTH_TOPIC = '/tplatform/ground_truth'
VOLTAGE_COMMAND_TOPIC = '/tplatform/voltage_command'
ACTUATOR_STATE_TOPIC = '/tplatform/actuator_state'
STATE_TOPIC = '/tplatform/state'
POSE_TOPIC = '/tplatform/pose'
TWIST_TOPIC = '/tplatform/twist'


class BagError(RuntimeError):
    """A bag that cannot be read or written; the message says which and why."""


def message_definitions_dir() -> Path:
    """Folder with tplatform_interfaces' ``msg/`` (the installed share folder, else the source tree)."""
    for prefix in os.environ.get('AMENT_PREFIX_PATH', '').split(os.pathsep):
        if prefix:
            share = Path(prefix) / 'share' / INTERFACES_PACKAGE
            if (share / 'msg').is_dir():
                return share
    source = Path(__file__).resolve().parents[3] / INTERFACES_PACKAGE
    if (source / 'msg').is_dir():
        return source
    raise BagError(f'cannot find the {INTERFACES_PACKAGE} message definitions: source the '
                   'workspace (install/setup.bash) or run from the repository')


@lru_cache(maxsize=1)
def typestore() -> Typestore:
    """ROS 2 Jazzy typestore with the project's message types registered from their .msg files."""
    store = get_typestore(Stores.ROS2_JAZZY)
    share = message_definitions_dir()
    types: dict = {}
    for name in CUSTOM_TYPES:
        text = (share / 'msg' / (name.rsplit('/', 1)[1] + '.msg')).read_text()
        types.update(get_types_from_msg(text, name))
    store.register(types)
    return store


def _qos(reliability: QosReliability, depth: int) -> Qos:
    zero = QosTime(0, 0)
    return Qos(QosHistory.KEEP_LAST, depth, reliability, QosDurability.VOLATILE, zero, zero,
               QosLiveliness.AUTOMATIC, zero, False)


SENSOR_DATA_QOS = _qos(QosReliability.BEST_EFFORT, 5)   # rclpy qos_profile_sensor_data
RELIABLE_QOS = _qos(QosReliability.RELIABLE, 10)


def time_msg(stamp_ns: int, store: Typestore | None = None) -> Any:
    """builtin_interfaces/Time for a stamp in integer nanoseconds."""
    store = store or typestore()
    sec, nanosec = divmod(int(stamp_ns), 1_000_000_000)
    return store.types['builtin_interfaces/msg/Time'](sec=sec, nanosec=nanosec)


def header_msg(stamp_ns: int, frame_id: str = '', store: Typestore | None = None) -> Any:
    store = store or typestore()
    return store.types['std_msgs/msg/Header'](stamp=time_msg(stamp_ns, store), frame_id=frame_id)


def stamp_ns(stamp: Any) -> int:
    """Integer nanoseconds of a builtin_interfaces/Time (rosbags or rclpy object)."""
    return int(stamp.sec) * 1_000_000_000 + int(stamp.nanosec)


class BagWriter:
    """Write a rosbag2 (MCAP, zstd chunks) of project and standard messages. Use as a context manager."""

    def __init__(self, path: str | Path, *, compress: bool = True) -> None:
        self.path = Path(path)
        self.store = typestore()
        self._writer = Writer(self.path, version=Writer.VERSION_LATEST,
                              storage_plugin=StoragePlugin.MCAP)
        if compress:
            self._writer.set_compression(CompressionMode.STORAGE, CompressionFormat.ZSTD)
        self._connections: dict[str, Any] = {}
        self.count = 0

    def __enter__(self) -> 'BagWriter':
        self._writer.open()
        return self

    def __exit__(self, *exc: object) -> None:
        self._writer.close()

    def add_topic(self, topic: str, msgtype: str, *, sensor_data: bool = False) -> None:
        self._connections[topic] = self._writer.add_connection(
            topic, msgtype, typestore=self.store,
            offered_qos_profiles=[SENSOR_DATA_QOS if sensor_data else RELIABLE_QOS])

    def write(self, topic: str, msg: Any, log_time_ns: int) -> None:
        """Serialize ``msg`` (a rosbags message object) and write it at ``log_time_ns``."""
        conn = self._connections[topic]
        self._writer.write(conn, int(log_time_ns), self.store.serialize_cdr(msg, conn.msgtype))
        self.count += 1

    def write_raw(self, topic: str, data: bytes, log_time_ns: int) -> None:
        """Write already CDR-serialized bytes (from an rclpy subscription with raw=True)."""
        self._writer.write(self._connections[topic], int(log_time_ns), data)
        self.count += 1


@dataclass(frozen=True)
class BagMessage:
    topic: str
    msgtype: str
    log_time_ns: int
    msg: Any


def read_messages(path: str | Path, topics: Iterable[str] | None = None) -> Iterator[BagMessage]:
    """Messages of a rosbag2 (sqlite3 or MCAP) in log-time order, deserialized.

    Types stored in the bag are registered from the bag itself, so bags of other
    workspaces decode too. A missing, truncated or corrupt bag raises BagError.
    """
    from rosbags.highlevel import AnyReader, AnyReaderError

    path = Path(path)
    if not path.exists():
        raise BagError(f'bag {path} does not exist')
    try:
        with AnyReader([path], default_typestore=typestore()) as reader:
            wanted = set(topics) if topics is not None else None
            conns = [c for c in reader.connections if wanted is None or c.topic in wanted]
            if wanted is not None:
                missing = wanted - {c.topic for c in conns}
                if missing:
                    raise BagError(f'bag {path} has no topic {", ".join(sorted(missing))} '
                                   f'(it has: {", ".join(sorted({c.topic for c in reader.connections}))})')
            for conn, log_time, raw in reader.messages(connections=conns):
                yield BagMessage(conn.topic, conn.msgtype, log_time, reader.deserialize(raw, conn.msgtype))
    except BagError:
        raise
    except (AnyReaderError, Exception) as exc:  # rosbags raises several unrelated types on bad files
        raise BagError(f'cannot read bag {path}: {type(exc).__name__}: {exc}') from exc
