"""A recorded experiment (rosbag2) as arrays: electrical blocks in arrival order, drive, camera.

The electrical blocks are kept exactly as their messages carried them and in the
bag's (log-time) order, because the offline chain must hand the RLS the very
blocks, in the very order, that the live ``capacitance_estimator`` receives from
``bag_player``. No rclpy.
"""
from __future__ import annotations

import warnings
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from rosbags.highlevel import AnyReader

from tplatform_core import bagio, cdr
from tplatform_core import topics

#: Display names of the scenarios, as the rows of the paper's Table I.
SCENARIO_TITLES = {
    'sine': 'Sine',
    'modulated_sine': 'Modulated Sine',
    'steps': 'Steps',
    'stairs': 'Stairs',
    'manual_pushing': 'Manual Pushing',
}
#: Order of Table I (the calibration run first, then Fig. 7 (a)-(d)).
SCENARIO_ORDER = tuple(SCENARIO_TITLES)


class RecordingError(ValueError):
    """A bag that cannot be evaluated (missing topic, no data); the message says which and why."""


@dataclass
class Recording:
    """One bag's data (SI units, times in s from the epoch of the stamps).

    Per ElectricalSamples message, in bag order: ``first_sequence``, ``stamp_ns``,
    ``sample_period``, ``voltage``/``current`` [V]/[A]; the latter two are one
    (B, 2, N) array when every block has the same N samples per channel, else lists of
    B (2, N_b) arrays (both index as ``voltage[b]`` -> (2, N_b); the chain takes both).
    Camera frames sorted by exposure stamp.
    """

    path: Path
    name: str
    first_sequence: np.ndarray      # (B,) uint64 sequence index of each block's first sample
    stamp_ns: np.ndarray            # (B,) int64 stamp of each block's first sample [ns]
    sample_period: np.ndarray       # (B,) [s]
    voltage: np.ndarray | list[np.ndarray]   # (B, 2, N) or B arrays (2, N_b) [V]
    current: np.ndarray | list[np.ndarray]   # (B, 2, N) or B arrays (2, N_b) [A]
    applied_t: np.ndarray           # (A,) stamps of /tplatform/applied_voltage [s]
    applied_voltage: np.ndarray     # (A, 2) drive actually applied [V]
    t_camera: np.ndarray             # (F,) camera exposure stamps [s]
    q_camera: np.ndarray             # (F, 3) [m, m, rad]
    truth_length: np.ndarray        # (F, 2) optical l_DE [m]

    @property
    def scenario(self) -> str:
        """Scenario key: the bag folder's name when it is a known scenario, else the name."""
        return self.name

    @property
    def title(self) -> str:
        return SCENARIO_TITLES.get(self.name, self.name)

    @property
    def blocks(self) -> int:
        return int(self.stamp_ns.shape[0])

    @property
    def t0(self) -> float:
        """Stamp of the first sample [s]."""
        return float(self.stamp_ns[0]) * 1e-9

    @property
    def duration(self) -> float:
        """Time covered by the electrical samples [s]."""
        last = self.voltage[-1].shape[1]
        return float(self.stamp_ns[-1] - self.stamp_ns[0]) * 1e-9 + last * float(self.sample_period[-1])

    def truth_at(self, t: float) -> np.ndarray:
        """Camera q [m, m, rad] interpolated to ``t`` [s] (clamped to the first/last frame)."""
        return np.array([np.interp(t, self.t_camera, self.q_camera[:, j]) for j in range(3)])


def scenario_name(path: Path) -> str:
    """The scenario a bag holds, from its folder (or file) name: bags/steps -> steps."""
    stem = path.name if path.is_dir() else path.stem
    for key in sorted(SCENARIO_TITLES, key=len, reverse=True):
        if stem == key or stem.startswith(key + '_') or stem.startswith(key + '-'):
            return key
    return stem


def load_recording(path: str | Path, *, require_truth: bool = True,
                   max_duration: float | None = None, namespace: str | None = None) -> Recording:
    """Read a bag written by ``simulate``, ``recorder`` or ``ros2 bag record``.

    ``max_duration`` [s] keeps only the electrical blocks (and frames) of the first
    that many seconds (a slice for quick runs and tests). ``namespace``: the one whose
    platform topics to read (/tplatform/... in the root namespace, /robot_a/tplatform/...);
    None: the one namespace the bag holds (topics.bag_namespace). Raises RecordingError
    when the bag has no electrical blocks or, with ``require_truth``, no camera frames,
    or holds several namespaces and none was chosen.
    """
    path = Path(path)
    present = _topics_of(path)
    try:
        electrical, applied, truth = topics.bag_platform_topics(
            present, (topics.ELECTRICAL, topics.APPLIED_VOLTAGE, topics.GROUND_TRUTH), namespace)
    except topics.NamespaceError as exc:
        raise RecordingError(f'bag {path}: {exc}') from None
    names = [electrical, applied, truth]
    wanted = [t for t in names if t in present]
    if electrical not in present:
        raise RecordingError(f'bag {path} has no {electrical} topic: nothing to '
                             f'evaluate (it has: {", ".join(sorted(present)) or "no topics"})')
    if require_truth and truth not in present:
        raise RecordingError(f'bag {path} has no {truth} topic: errors need '
                             'the camera')
    raws: dict[str, list[bytes]] = {t: [] for t in names}
    types: dict[str, str] = {t: '' for t in names}
    for rec in bagio.read_messages(path, topics=wanted, raw_topics=wanted):
        raws[rec.topic].append(rec.msg)
        types[rec.topic] = rec.msgtype
    blocks = _decode_stream(path, raws[electrical], types[electrical], _BLOCK_FIELDS)
    stamps = blocks['stamp_ns'].reshape(-1)
    if stamps.shape[0] == 0:
        raise RecordingError(f'bag {path} has no electrical blocks')
    end_ns = None
    keep_blocks = np.ones(stamps.shape[0], dtype=bool)
    if max_duration is not None:
        # the first block (in bag order) opens the window
        end_ns = int(stamps[0]) + int(round(max_duration * 1e9))
        keep_blocks = stamps < end_ns
    kept = np.flatnonzero(keep_blocks)
    volts = _channel_pairs(blocks['voltage_1'], blocks['voltage_2'], kept)
    amps = _channel_pairs(blocks['current_1'], blocks['current_2'], kept)
    app = _decode_stream(path, raws[applied], types[applied], _APPLIED_FIELDS)
    cam = _decode_stream(path, raws[truth], types[truth], _CAMERA_FIELDS)
    app_t = app['stamp_ns'].reshape(-1) * 1e-9
    cam_t = cam['stamp_ns'].reshape(-1) * 1e-9
    t_end = (end_ns if end_ns is not None else np.inf)
    order = np.argsort(cam_t, kind='stable')
    t_camera = cam_t[order]
    keep = t_camera * 1e9 < t_end
    if require_truth and not keep.any():
        raise RecordingError(f'bag {path} has no camera frames in the evaluated time span')
    app_keep = app_t * 1e9 < t_end
    return Recording(
        path=path, name=scenario_name(path),
        first_sequence=blocks['first_sequence'].reshape(-1)[kept].astype(np.uint64),
        stamp_ns=stamps[kept],
        sample_period=blocks['sample_period'].reshape(-1)[kept].astype(np.float64),
        voltage=volts, current=amps,
        applied_t=app_t[app_keep],
        applied_voltage=np.asarray(app['voltage'], float).reshape(-1, 2)[app_keep],
        t_camera=t_camera[keep],
        q_camera=np.asarray(cam['q'], float).reshape(-1, 3)[order][keep],
        truth_length=np.asarray(cam['length'], float).reshape(-1, 2)[order][keep],
    )


def _channel_pairs(ch1: np.ndarray | list[np.ndarray], ch2: np.ndarray | list[np.ndarray],
                   kept: np.ndarray) -> np.ndarray | list[np.ndarray]:
    """The blocks ``kept`` of two channels (per block N samples each) as one (B, 2, N) array
    when both are decoded as (K, N) arrays of one N, else as B (2, N_b) arrays."""
    if isinstance(ch1, np.ndarray) and isinstance(ch2, np.ndarray) \
            and ch1.ndim == 2 and ch1.shape == ch2.shape and ch1.shape[1] >= 1:
        return np.stack([ch1[kept], ch2[kept]], axis=1)
    return [np.stack([ch1[i], ch2[i]]) for i in kept]


def _stamp_ns(msg: Any) -> int:
    return bagio.stamp_ns(msg.header.stamp)


#: What load_recording reads of each topic (key: field path; value: its reading from a
#: deserialized message, for the per-message path).
_BLOCK_FIELDS: dict[str, Callable[[Any], Any]] = {
    'stamp_ns': _stamp_ns,
    'first_sequence': lambda m: m.first_sequence,
    'sample_period': lambda m: m.sample_period,
    'voltage_1': lambda m: m.voltage_1, 'voltage_2': lambda m: m.voltage_2,
    'current_1': lambda m: m.current_1, 'current_2': lambda m: m.current_2,
}
_APPLIED_FIELDS: dict[str, Callable[[Any], Any]] = {
    'stamp_ns': _stamp_ns, 'voltage': lambda m: m.voltage}
_CAMERA_FIELDS: dict[str, Callable[[Any], Any]] = {
    'stamp_ns': _stamp_ns, 'q': lambda m: m.q, 'length': lambda m: m.length}


def _decode_stream(path: Path, raws: list[bytes], msgtype: str,
                   fields: dict[str, Callable[[Any], Any]]) -> dict[str, np.ndarray]:
    """The recorded messages of one topic (CDR bytes, bag order) as arrays: per key of
    ``fields`` (a field path, ``stamp_ns`` for the header stamp [ns]) a (K, n) array, or a
    list of K arrays when the messages differ in shape. ``fields[path](msg)`` reads the
    value from a deserialized message (the path for rosbags).

    Messages of one shape are decoded at once (:meth:`tplatform_core.cdr.MessageReader.read_many`)
    once this decoding is shown to give what rosbags gives for the first one (a bag with
    another definition of the type falls back); otherwise each is deserialized by rosbags,
    and one that cannot be is skipped with a BagWarning."""
    fast = _decode_at_once(raws, msgtype, fields) if raws else None
    if fast is not None:
        return fast
    store = bagio.typestore()
    rows: dict[str, list[np.ndarray]] = {key: [] for key in fields}
    for data in raws:
        try:
            msg = store.deserialize_cdr(data, msgtype)
        except Exception as exc:  # noqa: BLE001 - unknown type, corrupt record
            warnings.warn(bagio.BagWarning(f'bag {path}: a message of {msgtype} cannot be '
                                           f'decoded, skipped: {type(exc).__name__}: {exc}'),
                          stacklevel=3)
            continue
        for key, get in fields.items():
            rows[key].append(np.atleast_1d(np.asarray(get(msg))))
    # one shape: a (K, n) array; none: (0, 1); several: the list
    return {key: (np.zeros((0, 1)) if not values
                  else np.stack(values) if len({v.shape for v in values}) == 1 else values)
            for key, values in rows.items()}


def _decode_at_once(raws: list[bytes], msgtype: str,
                    fields: dict[str, Callable[[Any], Any]]) -> dict[str, np.ndarray] | None:
    try:
        views = cdr.MessageReader(cdr.message_class(msgtype)).read_many(raws)
    except (ImportError, AttributeError, ValueError):   # type not installed, other layout
        return None
    if views is None:
        return None
    out: dict[str, np.ndarray] = {}
    for key in fields:
        if key == 'stamp_ns':
            out[key] = (views['header.stamp.sec'].astype(np.int64) * 1_000_000_000
                        + views['header.stamp.nanosec'].astype(np.int64))
        elif key in views:
            out[key] = views[key]
        else:
            return None
    first = bagio.typestore().deserialize_cdr(raws[0], msgtype)
    for key, get in fields.items():
        if not np.array_equal(out[key][0], np.atleast_1d(np.asarray(get(first)))):
            return None
    return out


def _topics_of(path: Path) -> set[str]:
    if not path.exists():
        raise bagio.BagError(f'bag {path} does not exist')
    try:
        with AnyReader([path], default_typestore=bagio.typestore()) as reader:
            return {c.topic for c in reader.connections}
    except Exception as exc:  # rosbags raises several unrelated types on bad files
        raise bagio.BagError(f'cannot read bag {path}: {type(exc).__name__}: {exc}') from exc


def slice_bag(source: str | Path, dest: str | Path, duration: float | None, *,
              topics: tuple[str, ...] | None = None) -> int:
    """Copy the first ``duration`` [s] (by log time; None: all) of ``source`` to a new bag
    ``dest``, the recorded bytes unchanged, only ``topics`` (default all); returns the
    messages written. For replay tests and quick runs on a part of a committed recording."""
    source = Path(source)
    count = 0
    with AnyReader([source], default_typestore=bagio.typestore()) as reader, \
            bagio.BagWriter(dest) as out:
        conns = [c for c in reader.connections if topics is None or c.topic in topics]
        for c in conns:
            offered = getattr(c.ext, 'offered_qos_profiles', None) or []
            sensor = bool(offered) and offered[0].reliability.name == 'BEST_EFFORT'
            out.add_topic(c.topic, c.msgtype, sensor_data=sensor)
        t_end = None
        for conn, log_time, raw in reader.messages(connections=conns):
            if t_end is None:
                t_end = log_time + int(round(duration * 1e9)) if duration is not None \
                    else None
                t_end = t_end if t_end is not None else 2 ** 63 - 1
            if log_time >= t_end:
                break
            out.write_raw(conn.topic, bytes(raw), log_time)
            count += 1
    return count
