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
    return _new_typestore()


def _new_typestore() -> Typestore:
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


def read_messages(path: str | Path, topics: Iterable[str] | None = None,
                  problems: list[str] | None = None) -> Iterator[BagMessage]:
    """Messages of a rosbag2 (sqlite3 or MCAP) in log-time order, deserialized.

    Types stored in the bag are registered from the bag itself, so bags of other
    workspaces decode too. A missing bag or a missing topic raises BagError.

    Bad content loses no valid data: a message that cannot be decoded (a type the bag
    does not define, a corrupt record) is skipped and reported, and the messages after it
    are delivered; of a truncated or corrupt MCAP file every complete message before the
    damage is delivered (in file order), then the damage is reported. Reports go to
    ``problems`` when a list is given; without one, skipped messages are reported by a
    :class:`BagWarning` (once per topic) and damage by a BagError after the readable
    messages.
    """
    from rosbags.highlevel import AnyReader

    path = Path(path)
    if not path.exists():
        raise BagError(f'bag {path} does not exist')
    wanted = set(topics) if topics is not None else None
    report = _Reporter(path, problems)
    try:
        reader = AnyReader([path], default_typestore=typestore())
        reader.open()
    except Exception as exc:  # noqa: BLE001 - rosbags raises several unrelated types on bad files
        mcap = _mcap_file(path)
        if mcap is None:
            raise BagError(f'cannot read bag {path}: {type(exc).__name__}: {exc}') from exc
        yield from _scan_mcap(mcap, wanted, report, f'{type(exc).__name__}: {exc}')
        report.finish()
        return
    try:
        conns = [c for c in reader.connections if wanted is None or c.topic in wanted]
        if wanted is not None:
            missing = wanted - {c.topic for c in conns}
            if missing:
                raise BagError(f'bag {path} has no topic {", ".join(sorted(missing))} '
                               f'(it has: {", ".join(sorted({c.topic for c in reader.connections}))})')
        count = 0
        try:
            for conn, log_time, raw in reader.messages(connections=conns):
                try:
                    msg = reader.deserialize(raw, conn.msgtype)
                except Exception as exc:  # noqa: BLE001 - unknown type, corrupt record
                    report.skipped(conn.topic, conn.msgtype, exc)
                    continue
                count += 1
                yield BagMessage(conn.topic, conn.msgtype, log_time, msg)
        except BagError:
            raise
        except Exception as exc:  # noqa: BLE001 - damage found while reading
            report.damaged(f'unreadable after {count} messages: {type(exc).__name__}: {exc}')
        report.finish()
    finally:
        reader.close()


class BagWarning(UserWarning):
    """Messages of a bag were skipped (the warning says which and why)."""


class _Reporter:
    """Collects what read_messages skipped or found damaged, for ``problems`` or warnings."""

    def __init__(self, path: Path, problems: list[str] | None) -> None:
        self.path = path
        self.problems = problems
        self._skipped: dict[str, int] = {}
        self._damage: str | None = None

    def skipped(self, topic: str, msgtype: str, exc: BaseException) -> None:
        first = topic not in self._skipped
        self._skipped[topic] = self._skipped.get(topic, 0) + 1
        if first:
            text = (f'bag {self.path}: messages of {topic} ({msgtype}) cannot be decoded, '
                    f'skipped: {type(exc).__name__}: {exc}')
            if self.problems is not None:
                self.problems.append(text)
            else:
                import warnings
                warnings.warn(text, BagWarning, stacklevel=3)

    def note(self, text: str) -> None:
        """A problem that lost nothing (the messages were read another way)."""
        text = f'bag {self.path}: {text}'
        if self.problems is not None:
            self.problems.append(text)
        else:
            import warnings
            warnings.warn(text, BagWarning, stacklevel=3)

    def damaged(self, text: str) -> None:
        self._damage = f'cannot read bag {self.path}: damaged: {text}'

    def finish(self) -> None:
        if self.problems is not None:
            for topic, n in self._skipped.items():
                self.problems.append(f'bag {self.path}: {n} messages of {topic} skipped')
            if self._damage:
                self.problems.append(self._damage)
        elif self._damage:
            raise BagError(self._damage)


def _mcap_file(path: Path) -> Path | None:
    if path.is_file():
        return path if path.suffix == '.mcap' else None
    files = sorted(path.glob('*.mcap'))
    return files[0] if len(files) == 1 else None


_MCAP_MAGIC = b'\x89MCAP0\r\n'


def read_raw_mcap(path: str | Path, topics: Iterable[str] | None = None,
                  problems: list[str] | None = None) -> Iterator[BagMessage]:
    """The recorded CDR bytes of an MCAP bag, record by record from the start (for a bag
    whose summary is damaged or that the regular reader refuses): BagMessage.msg is the
    bytes; ``msgtype`` as stored; BagMessage.topic/metadata as the channel says. Problems as
    in :func:`read_messages`."""
    path = Path(path)
    mcap = _mcap_file(path) if path.exists() else None
    if mcap is None:
        raise BagError(f'bag {path} is not a single MCAP file')
    report = _Reporter(path, problems)
    yield from _scan_mcap(mcap, set(topics) if topics is not None else None, report,
                          'read record by record', raw=True)
    report.finish()


def raw_channel_qos(path: str | Path) -> dict[str, bool]:
    """topic -> offered best effort (True) or reliable (False), from the channels of an MCAP
    file read record by record (the profile text rosbag2 stores; reliability 2 = best effort)."""
    out: dict[str, bool] = {}
    mcap = _mcap_file(Path(path))
    if mcap is None:
        return out
    for topic, meta in _scan_channels(mcap.read_bytes()):
        out[topic] = 'reliability: 2' in meta.get('offered_qos_profiles', '') or \
            'reliability: best_effort' in meta.get('offered_qos_profiles', '')
    return out


def _scan_channels(data: bytes) -> list[tuple[str, dict[str, str]]]:
    import struct
    out = []
    pos = len(_MCAP_MAGIC)
    while pos + 9 <= len(data):
        op, n = struct.unpack_from('<BQ', data, pos)
        body = data[pos + 9:pos + 9 + n]
        if len(body) < n or op == 0x0F:
            break
        if op == 0x04:
            try:
                (tlen,) = struct.unpack_from('<I', body, 4)
                topic = body[8:8 + tlen].decode()
                q = 8 + tlen
                (elen,) = struct.unpack_from('<I', body, q)
                q += 4 + elen
                (mlen,) = struct.unpack_from('<I', body, q)
                q += 4
                end = q + mlen
                meta = {}
                while q < end:
                    (kl,) = struct.unpack_from('<I', body, q)
                    key = body[q + 4:q + 4 + kl].decode()
                    q += 4 + kl
                    (vl,) = struct.unpack_from('<I', body, q)
                    meta[key] = body[q + 4:q + 4 + vl].decode()
                    q += 4 + vl
                out.append((topic, meta))
            except (struct.error, UnicodeDecodeError):
                pass
        pos += 9 + n
    return out


def _scan_mcap(path: Path, wanted: set[str] | None, report: _Reporter,
               why: str, raw: bool = False) -> Iterator[BagMessage]:
    """Read an MCAP file record by record from its start, without its summary section (gone
    in a truncated file): every complete message up to the damage, in file order."""
    import struct

    from rosbags.rosbag2.storage_mcap import decompress

    store = _new_typestore()          # a private one: the bag's own types get registered
    schemas: dict[int, str] = {}
    channels: dict[int, tuple[str, str]] = {}
    count = 0

    def string(buf: bytes, pos: int) -> tuple[str, int]:
        (n,) = struct.unpack_from('<I', buf, pos)
        return buf[pos + 4:pos + 4 + n].decode(), pos + 4 + n

    def records(buf: bytes, pos: int, end: int) -> Iterator[tuple[int, bytes]]:
        while pos < end:
            if pos + 9 > end:
                raise EOFError('record header cut off')
            op, n = struct.unpack_from('<BQ', buf, pos)
            if pos + 9 + n > end:
                raise EOFError(f'record of {n} bytes cut off')
            yield op, buf[pos + 9:pos + 9 + n]
            pos += 9 + n

    def handle(op: int, body: bytes) -> Iterator[BagMessage]:
        nonlocal count
        if op == 0x03:                                     # Schema
            (sid,) = struct.unpack_from('<H', body, 0)
            name, pos = string(body, 2)
            encoding, pos = string(body, pos)
            schemas[sid] = name
            if encoding == 'ros2msg' and name not in store.types:
                text, _ = string(body, pos)
                try:
                    store.register(get_types_from_msg(text, name))
                except Exception:  # noqa: BLE001 - its messages are reported when skipped
                    pass
        elif op == 0x04:                                   # Channel
            cid, sid = struct.unpack_from('<HH', body, 0)
            topic, _ = string(body, 4)
            channels[cid] = (topic, schemas.get(sid, ''))
        elif op == 0x05:                                   # Message
            cid, _, log_time, _ = struct.unpack_from('<HIQQ', body, 0)
            topic, msgtype = channels.get(cid, ('?', ''))
            if wanted is not None and topic not in wanted:
                return
            if raw:
                count += 1
                yield BagMessage(topic, msgtype, log_time, bytes(body[22:]))
                return
            try:
                msg = store.deserialize_cdr(body[22:], msgtype)
            except Exception as exc:  # noqa: BLE001 - unknown type, corrupt record
                report.skipped(topic, msgtype or '?', exc)
                return
            count += 1
            yield BagMessage(topic, msgtype, log_time, msg)
        elif op == 0x06:                                   # Chunk
            _, _, size, crc = struct.unpack_from('<QQQI', body, 0)
            compression, pos = string(body, 28)
            (n,) = struct.unpack_from('<Q', body, pos)
            data = decompress(body[pos + 8:pos + 8 + n], compression, size, crc)
            for op2, body2 in records(data, 0, len(data)):
                yield from handle(op2, body2)

    data = path.read_bytes()
    if not data.startswith(_MCAP_MAGIC):
        report.damaged(f'{why}; not an MCAP file')
        return
    try:
        for op, body in records(data, len(_MCAP_MAGIC), len(data)):
            if op == 0x0F:                                 # DataEnd: the rest is the summary
                report.note(f'{why}; read record by record instead, {count} messages')
                return
            yield from handle(op, body)
    except Exception as exc:  # noqa: BLE001 - the damage itself
        report.damaged(f'{why}; {count} messages read before the damage '
                       f'({type(exc).__name__}: {exc})')
        return
    report.damaged(f'{why}; summary section missing, {count} messages read')
