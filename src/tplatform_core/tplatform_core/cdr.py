"""CDR bytes of ROS messages as numpy views, for the 1 kHz streams.

rclpy turns every received message into Python objects (a message, its header, its stamp,
one array per field) and every published one back: 60-100 us a message on this machine,
more than the numerics it carries. The streams' messages have a fixed layout once their
strings and sequence lengths are known (a frame id, a model name, the block length), so:

* :class:`MessageTemplate` holds a message's serialized bytes with a numpy view onto each
  field; a publisher writes values into the views and publishes ``template.tobytes()``
  (rclpy's raw publish: the bytes go to DDS as they are);
* :class:`MessageReader` reads received bytes (a raw subscription) into views without
  building the message (into the bytes, or into an aligned buffer of its own); the layout of
  a shape seen before is reused, after checking its length fields.

The wire format is the one rclpy and every ROS 2 node use (little-endian XCDR1 as Fast DDS
writes it: 4-byte encapsulation header, every primitive aligned to its size counted from
the end of that header, strings and sequences as uint32 length then elements), so any
subscriber, e.g. one that knows only geometry_msgs, reads these bytes like any other; the
tests compare both directions with rclpy's serialize_message / deserialize_message.

No rclpy here: message classes are passed in, their field types read from
``get_fields_and_field_types()`` (the rosidl introspection every generated class has).
"""
from __future__ import annotations

import importlib
import re
import struct
from dataclasses import dataclass
from typing import Any, Mapping, Sequence

import numpy as np

#: little-endian CDR, no options (what rmw_fastrtps writes)
ENCAPSULATION = b'\x00\x01\x00\x00'
HEADER_SIZE = 4

PRIMITIVES: dict[str, np.dtype] = {
    'boolean': np.dtype(np.uint8), 'octet': np.dtype(np.uint8), 'char': np.dtype(np.uint8),
    'byte': np.dtype(np.uint8), 'int8': np.dtype('<i1'), 'uint8': np.dtype(np.uint8),
    'int16': np.dtype('<i2'), 'uint16': np.dtype('<u2'), 'int32': np.dtype('<i4'),
    'uint32': np.dtype('<u4'), 'int64': np.dtype('<i8'), 'uint64': np.dtype('<u8'),
    'float': np.dtype('<f4'), 'double': np.dtype('<f8'),
}
_ARRAY = re.compile(r'^(.+)\[(\d+)\]$')
_SEQUENCE = re.compile(r'^sequence<([^,>]+)(?:,\s*(\d+))?>$')
_U32 = struct.Struct('<I')


class CdrError(ValueError):
    """Bytes that are not a message of the expected type and shape (truncated, wrong lengths)."""


@dataclass(frozen=True)
class Field:
    """One leaf of a message's layout: ``count`` values of ``dtype`` at ``offset`` (bytes,
    from the start of the buffer, encapsulation header included); strings are uint8 views
    of their characters without the terminating NUL."""

    path: str
    dtype: np.dtype
    offset: int
    count: int
    kind: str           # 'value', 'array', 'sequence', 'string'


def message_class(name: str) -> Any:
    """The generated message class of ``name``: 'pkg/msg/Type' (as rosbag2 and the ROS graph
    name types) or 'pkg/Type' (as rosidl field types name them). ImportError or
    AttributeError when it is not installed."""
    parts = name.split('/')
    pkg, kind, typ = (parts[0], 'msg', parts[1]) if len(parts) == 2 else parts
    return getattr(importlib.import_module(f'{pkg}.{kind}'), typ)


def _align(pos: int, size: int) -> int:
    rel = pos - HEADER_SIZE
    return pos + (-rel % size)


class _Layout:
    """Walks a message type's fields in wire order. ``length(path, offset, is_string)``
    gives each string's characters or sequence's elements; ``offset`` is where its uint32
    length field is (a reader reads it there, a template decides it)."""

    def __init__(self, msg_type: Any, length) -> None:
        self.fields: list[Field] = []
        self.length_fields: list[tuple[int, int]] = []   # (offset of a uint32 length, its value)
        self._length = length
        self.size = self._walk(msg_type, '', HEADER_SIZE)

    def _walk(self, msg_type: Any, prefix: str, pos: int) -> int:
        for name, typ in msg_type.get_fields_and_field_types().items():
            pos = self._field(prefix + name, typ, pos)
        return pos

    def _field(self, path: str, typ: str, pos: int) -> int:
        if typ in PRIMITIVES:
            dt = PRIMITIVES[typ]
            pos = _align(pos, dt.itemsize)
            self.fields.append(Field(path, dt, pos, 1, 'value'))
            return pos + dt.itemsize
        if typ == 'string' or typ.startswith('string<'):
            pos = _align(pos, 4)
            n = int(self._length(path, pos, True))
            self.length_fields.append((pos, n + 1))
            self.fields.append(Field(path, np.dtype(np.uint8), pos + 4, n, 'string'))
            return pos + 4 + n + 1
        m = _ARRAY.match(typ)
        if m and m.group(1) in PRIMITIVES:
            dt = PRIMITIVES[m.group(1)]
            pos = _align(pos, dt.itemsize)
            n = int(m.group(2))
            self.fields.append(Field(path, dt, pos, n, 'array'))
            return pos + n * dt.itemsize
        m = _SEQUENCE.match(typ)
        if m and m.group(1) in PRIMITIVES:
            dt = PRIMITIVES[m.group(1)]
            pos = _align(pos, 4)
            n = int(self._length(path, pos, False))
            if m.group(2) is not None and n > int(m.group(2)):
                raise CdrError(f'{path}: {n} elements, bounded to {m.group(2)}')
            self.length_fields.append((pos, n))
            pos = _align(pos + 4, dt.itemsize) if n else pos + 4
            self.fields.append(Field(path, dt, pos, n, 'sequence'))
            return pos + n * dt.itemsize
        if '/' in typ and not m:
            return self._walk(message_class(typ), path + '.', pos)
        raise CdrError(f'{path}: field type {typ!r} is not supported by tplatform_core.cdr')


class MessageTemplate:
    """The serialized bytes of one ``msg_type`` message with numpy views onto its fields.

    ``lengths`` fixes every string (by its text: ``{'header.frame_id': 'tplatform_base'}``)
    and every sequence (by its element count: ``{'voltage_1': 10}``); unnamed ones are
    empty. ``template['q']`` is a writable view (shape (n,) for arrays and sequences, (1,)
    for single values); ``set('nis', x)`` writes a single value; ``set_stamp(ns)`` writes
    header.stamp. ``tobytes()`` is the message to publish raw.
    """

    def __init__(self, msg_type: Any, lengths: Mapping[str, str | int] | None = None) -> None:
        lengths = dict(lengths or {})
        unknown = set(lengths) - set(_paths(msg_type))
        if unknown:
            raise CdrError(f'{msg_type.__name__} has no field {sorted(unknown)}')

        def length(path: str, offset: int, is_string: bool) -> int:
            v = lengths.get(path, 0)
            return len(v.encode()) if isinstance(v, str) else int(v)

        layout = _Layout(msg_type, length)
        self.msg_type = msg_type
        self.buffer = _aligned_bytes(layout.size)
        self.buffer[:HEADER_SIZE] = np.frombuffer(ENCAPSULATION, np.uint8)
        for offset, value in layout.length_fields:
            self.buffer[offset:offset + 4] = np.frombuffer(_U32.pack(value), np.uint8)
        self.fields = {f.path: f for f in layout.fields}
        self._views = {f.path: self.buffer[f.offset:f.offset + f.count * f.dtype.itemsize]
                       .view(f.dtype) for f in layout.fields}
        # the message's own defaults (e.g. a quaternion's w = 1), then the given strings
        default = msg_type()
        for f in layout.fields:
            if f.kind in ('value', 'array'):
                self._views[f.path][:] = np.asarray(_get(default, f.path), dtype=f.dtype).ravel()
        for path, text in lengths.items():
            if isinstance(text, str):
                self._views[path][:] = np.frombuffer(text.encode(), np.uint8)
        self._sec = self._views.get('header.stamp.sec')
        self._nanosec = self._views.get('header.stamp.nanosec')

    def __getitem__(self, path: str) -> np.ndarray:
        return self._views[path]

    def set(self, path: str, value: Any) -> None:
        self._views[path][0] = value

    def set_stamp(self, stamp_ns: int) -> None:
        """header.stamp from nanoseconds (sec, nanosec as builtin_interfaces/Time splits them)."""
        sec, nanosec = divmod(int(stamp_ns), 1_000_000_000)
        self._sec[0] = sec
        self._nanosec[0] = nanosec

    def tobytes(self) -> bytes:
        return self.buffer.tobytes()


class MessageReader:
    """Reads serialized ``msg_type`` messages into numpy views (read-only, into the bytes).

    ``read(data)`` returns a dict path -> view (shape (n,); strings as uint8). The layout
    of each shape (string and sequence lengths) is computed once and reused: a message of
    a known total size is checked against the length fields of its cached layout, so a
    wrong or truncated message raises :class:`CdrError` instead of being misread.
    """

    def __init__(self, msg_type: Any) -> None:
        self.msg_type = msg_type
        # size -> (layout, the struct of its length fields, their values)
        self._by_size: dict[int, tuple[_Layout, struct.Struct, tuple[int, ...]]] = {}
        # read_aligned: size -> (layout, memory of the buffer, views)
        self._aligned: dict[int, tuple[_Layout, memoryview, dict[str, np.ndarray]]] = {}
        self._paths = _paths(msg_type)

    def layout(self, data: bytes) -> _Layout:
        """The layout of ``data`` (cached by size, checked by its length fields)."""
        known = self._by_size.get(len(data))
        if known is not None and known[1].unpack_from(data) == known[2]:
            return known[0]
        name = self.msg_type.__name__
        if data[:2] != ENCAPSULATION[:2]:
            raise CdrError(f'{name}: not little-endian CDR (encapsulation {bytes(data[:4]).hex()})')

        def length(path: str, offset: int, is_string: bool) -> int:
            if offset + 4 > len(data):
                raise CdrError(f'{name}: truncated at {path} ({len(data)} bytes)')
            n = _u32(data, offset)
            if is_string:
                if n < 1:
                    raise CdrError(f'{name}: {path}: string length 0 (no terminating NUL)')
                n -= 1
            if offset + 4 + n > len(data):
                raise CdrError(f'{name}: {path}: length {n} beyond the {len(data)} bytes')
            return n

        layout = _Layout(self.msg_type, length)
        # bytes beyond the fields are allowed: a CDR stream may end in padding, and rmw's
        # serialize_message sizes its buffer by an estimate that can exceed the content
        if layout.size > len(data):
            raise CdrError(f'{name}: truncated: {len(data)} bytes, its fields need {layout.size}')
        self._by_size[len(data)] = (layout, *_length_check(layout))
        return layout

    def read(self, data: bytes) -> dict[str, np.ndarray]:
        layout = self.layout(data)
        return {f.path: np.frombuffer(data, f.dtype, f.count, f.offset) for f in layout.fields}

    def read_aligned(self, data: bytes) -> dict[str, np.ndarray]:
        """``data`` copied into this reader's buffer of its shape, whose views are aligned
        (compiled kernels take them without a copy): path -> view, as :meth:`read`. The
        dict and its arrays are the same at every call for that shape, overwritten by the
        next: a caller that keeps values copies them."""
        layout = self.layout(data)
        entry = self._aligned.get(len(data))
        if entry is None or entry[0] is not layout:
            buffer = _aligned_bytes(len(data))
            entry = self._aligned[len(data)] = (
                layout, memoryview(buffer),
                {f.path: buffer[f.offset:f.offset + f.count * f.dtype.itemsize].view(f.dtype)
                 for f in layout.fields})
        entry[1][:] = data
        return entry[2]

    def read_many(self, datas: Sequence[bytes]) -> dict[str, np.ndarray] | None:
        """Messages of one shape at once (a recorded stream): path -> (len(datas), n) array,
        copied out of the bytes; None when they differ in size or in a length field, or
        there are none (read those one by one)."""
        if not datas:
            return None
        size = len(datas[0])
        if any(len(d) != size for d in datas):
            return None
        layout = self.layout(datas[0])
        rows = np.frombuffer(b''.join(datas), np.uint8).reshape(len(datas), size)
        for offset, value in layout.length_fields:
            if not np.all(np.ascontiguousarray(rows[:, offset:offset + 4]).view('<u4') == value):
                return None
        return {f.path: np.ascontiguousarray(rows[:, f.offset:f.offset + f.count * f.dtype.itemsize])
                .view(f.dtype) for f in layout.fields}


def _length_check(layout: _Layout) -> tuple[struct.Struct, tuple[int, ...]]:
    """A struct that reads every uint32 length field of ``layout`` at once, and their values."""
    fields = sorted(layout.length_fields)
    fmt, pos = '<', 0
    for offset, _ in fields:
        fmt += f'{offset - pos}xI'
        pos = offset + 4
    return struct.Struct(fmt), tuple(n for _, n in fields)


def _aligned_bytes(size: int) -> np.ndarray:
    """``size`` zero bytes placed so that the payload (after the 4-byte encapsulation
    header) starts 8-aligned in memory: every field view is then aligned, as compiled kernels
    and numpy's fast paths want."""
    store = np.zeros(size + 8, np.uint8)
    shift = (HEADER_SIZE - store.ctypes.data) % 8
    return store[shift:shift + size]


def _get(msg: Any, path: str) -> Any:
    for name in path.split('.'):
        msg = getattr(msg, name)
    return msg


def _u32(data: bytes, offset: int) -> int:
    return _U32.unpack_from(data, offset)[0]


def _paths(msg_type: Any, prefix: str = '') -> list[str]:
    out = []
    for name, typ in msg_type.get_fields_and_field_types().items():
        if '/' in typ and not _ARRAY.match(typ) and not _SEQUENCE.match(typ):
            out += _paths(message_class(typ), prefix + name + '.')
        else:
            out.append(prefix + name)
    return out
