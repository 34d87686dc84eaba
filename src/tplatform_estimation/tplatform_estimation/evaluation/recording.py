"""A recorded experiment (rosbag2) as arrays: electrical blocks in arrival order, drive, camera.

The electrical blocks are kept exactly as their messages carried them and in the
bag's (log-time) order, because the offline chain must hand the RLS the very
blocks, in the very order, that the live ``capacitance_estimator`` receives from
``bag_player``. No rclpy.
"""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
from rosbags.highlevel import AnyReader

from tplatform_core import bagio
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

    ``blocks_*``: per ElectricalSamples message, in bag order; ``voltage``/``current``:
    (n_blocks, 2, N) [V]/[A] when all blocks have the same length N, else per-block
    lists are in ``ragged`` (the chain handles both). ``truth_*``: camera frames
    sorted by exposure stamp.
    """

    path: Path
    name: str
    first_sequence: np.ndarray      # (B,) uint64 sequence index of each block's first sample
    stamp_ns: np.ndarray            # (B,) int64 stamp of each block's first sample [ns]
    sample_period: np.ndarray       # (B,) [s]
    voltage: list[np.ndarray]       # B arrays (2, N_b) [V]
    current: list[np.ndarray]       # B arrays (2, N_b) [A]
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
    first_seq: list[int] = []
    stamps: list[int] = []
    periods: list[float] = []
    volts: list[np.ndarray] = []
    amps: list[np.ndarray] = []
    app_t: list[float] = []
    app_v: list[np.ndarray] = []
    cam_t: list[float] = []
    cam_q: list[np.ndarray] = []
    cam_l: list[np.ndarray] = []
    wanted = [t for t in names if t in present]
    if electrical not in present:
        raise RecordingError(f'bag {path} has no {electrical} topic: nothing to '
                             f'evaluate (it has: {", ".join(sorted(present)) or "no topics"})')
    if require_truth and truth not in present:
        raise RecordingError(f'bag {path} has no {truth} topic: errors need '
                             'the camera')
    end_ns = None
    for rec in bagio.read_messages(path, topics=wanted):
        msg = rec.msg
        if rec.topic == electrical:
            s = bagio.stamp_ns(msg.header.stamp)
            if max_duration is not None:
                if end_ns is None:
                    end_ns = s + int(round(max_duration * 1e9))
                if s >= end_ns:
                    continue
            first_seq.append(int(msg.first_sequence))
            stamps.append(s)
            periods.append(float(msg.sample_period))
            volts.append(np.stack([np.asarray(msg.voltage_1, float), np.asarray(msg.voltage_2, float)]))
            amps.append(np.stack([np.asarray(msg.current_1, float), np.asarray(msg.current_2, float)]))
        elif rec.topic == applied:
            app_t.append(bagio.stamp_ns(msg.header.stamp) * 1e-9)
            app_v.append(np.asarray(msg.voltage, float))
        else:
            cam_t.append(bagio.stamp_ns(msg.header.stamp) * 1e-9)
            cam_q.append(np.asarray(msg.q, float))
            cam_l.append(np.asarray(msg.length, float))
    if not stamps:
        raise RecordingError(f'bag {path} has no electrical blocks')
    t_end = (end_ns if end_ns is not None else np.inf)
    order = np.argsort(cam_t, kind='stable')
    t_camera = np.asarray(cam_t)[order]
    keep = t_camera * 1e9 < t_end
    if require_truth and not keep.any():
        raise RecordingError(f'bag {path} has no camera frames in the evaluated time span')
    app_keep = np.asarray(app_t) * 1e9 < t_end
    return Recording(
        path=path, name=scenario_name(path),
        first_sequence=np.asarray(first_seq, dtype=np.uint64),
        stamp_ns=np.asarray(stamps, dtype=np.int64),
        sample_period=np.asarray(periods),
        voltage=volts, current=amps,
        applied_t=np.asarray(app_t)[app_keep],
        applied_voltage=np.asarray(app_v).reshape(-1, 2)[app_keep],
        t_camera=t_camera[keep],
        q_camera=np.asarray(cam_q).reshape(-1, 3)[order][keep],
        truth_length=np.asarray(cam_l).reshape(-1, 2)[order][keep],
    )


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
