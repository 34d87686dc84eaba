"""Writing rosbag2 (MCAP, zstd chunks) with the rosbags library."""
from __future__ import annotations

from pathlib import Path
from typing import Any

from rosbags.interfaces import (Qos, QosDurability, QosHistory, QosLiveliness, QosReliability,
                                QosTime)
from rosbags.rosbag2 import StoragePlugin, Writer
from rosbags.rosbag2.enums import CompressionFormat, CompressionMode

from tplatform_core.bagio.messages import typestore


def _qos(reliability: QosReliability, depth: int) -> Qos:
    zero = QosTime(0, 0)
    return Qos(QosHistory.KEEP_LAST, depth, reliability, QosDurability.VOLATILE, zero, zero,
               QosLiveliness.AUTOMATIC, zero, False)


SENSOR_DATA_QOS = _qos(QosReliability.BEST_EFFORT, 5)   # rclpy qos_profile_sensor_data
RELIABLE_QOS = _qos(QosReliability.RELIABLE, 10)


class BagWriter:
    """Write a rosbag2 (MCAP, zstd chunks) of project and standard messages. Use as a context manager.

    The bag carries the full message definitions, so any rosbag2 reader decodes it
    without this workspace.
    """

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
        """Declare ``topic`` of ``msgtype``, offered as sensor data (best effort) or reliable."""
        self._connections[topic] = self._writer.add_connection(
            topic, msgtype, typestore=self.store,
            offered_qos_profiles=[SENSOR_DATA_QOS if sensor_data else RELIABLE_QOS])

    def write(self, topic: str, msg: Any, log_time_ns: int) -> None:
        """Serialize ``msg`` (a rosbags message object) and write it at ``log_time_ns`` [ns]."""
        conn = self._connections[topic]
        self._writer.write(conn, int(log_time_ns), self.store.serialize_cdr(msg, conn.msgtype))
        self.count += 1

    def write_raw(self, topic: str, data: bytes, log_time_ns: int) -> None:
        """Write already CDR-serialized bytes (from an rclpy subscription with raw=True) at [ns]."""
        self._writer.write(self._connections[topic], int(log_time_ns), data)
        self.count += 1
