"""Reading a calibration bag into arrays, and refusing bags that cannot calibrate anything.

A calibration recording (paper Section V-B, Fig. 5) has three topics, under the
namespace it was recorded in (/tplatform/... in the root namespace, /robot_a/tplatform/...):

* ``tplatform/electrical``: blocks of 10 kHz voltage/current samples (the RLS input);
* ``tplatform/applied_voltage``: the drive voltage actually applied (1 kHz);
* ``tplatform/ground_truth``: the camera's q and optical l_DE (120 fps).

:func:`load_calibration_bag` returns a :class:`CalibrationData` with times in seconds
from the first electrical sample, and raises :class:`BadBagError` (a ValueError whose
message says what is missing and what the pipeline needs) for a bag without the
camera topic, a bag that is too short, or one without excitation (the drive hardly
varies, or the platform hardly moves). :func:`bag_digest` is the SHA-256 of the bag's
files, used to decide whether a step's output belongs to this bag (``--resume``).

No rclpy.
"""
from __future__ import annotations

import hashlib
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from rosbags.highlevel import AnyReader

from tplatform_core import topics
from tplatform_core.bagio import BagError, read_messages, stamp_ns, typestore
from tplatform_core.params import ParamSpec, ParamTable

#: Acceptance limits of a calibration bag (one declaration; the calibrate CLI reads them).
BAG_CHECK_PARAMS = ParamTable('calibration_bag', (
    ParamSpec('min_duration', 8.0, 's', 'shortest calibration recording accepted (the paper '
              'records two 10 s sine periods; 8 s is less than one period per actuator)',
              low=0.01, high=1e5),
    ParamSpec('min_frames', 200, '-', 'fewest camera frames accepted (the kinematic fit has '
              '8 unknowns, the dynamic fit 14)', low=10, high=10**8),
    ParamSpec('min_drive_span', 500.0, 'V', 'smallest range (max - min) of the applied drive '
              'of EACH actuator: less is "no excitation"', low=0.0, high=3000.0),
    ParamSpec('min_alpha_span', 1.0, 'deg', 'smallest range of the camera angle alpha: less '
              'means the platform did not move', low=0.0, high=90.0),
))


class BadBagError(ValueError):
    """A bag that cannot be used for calibration; the message names the reason and the need."""


@dataclass(frozen=True)
class CalibrationData:
    """Arrays of one calibration recording. Times [s] from the first electrical sample.

    Electrical samples: ``v``, ``i`` (2, N) [V], [A] at ``t_sample`` (N,), in blocks of
    ``block_size`` with block stamps ``t_block`` and ``first_sequence``. Applied drive:
    ``t_applied`` (K,), ``v_applied`` (K, 2) [V]. Camera: ``t_camera`` (F,) exposure times,
    ``q_camera`` (F, 3) [m, m, rad], ``l_camera`` (F, 2) [m].
    """

    name: str
    path: Path
    digest: str
    t0_ns: int
    sample_period: float
    block_size: int
    t_block: np.ndarray
    first_sequence: np.ndarray
    t_sample: np.ndarray
    v: np.ndarray
    i: np.ndarray
    t_applied: np.ndarray
    v_applied: np.ndarray
    t_camera: np.ndarray
    q_camera: np.ndarray
    l_camera: np.ndarray

    @property
    def duration(self) -> float:
        """Span of the electrical samples [s]."""
        return float(self.t_sample[-1] - self.t_sample[0]) if self.t_sample.size else 0.0

    def block_u(self) -> tuple[np.ndarray, np.ndarray]:
        """(t [s], u (n_blocks, 2) [V^2]): per block, the mean of the measured v^2.

        The model input u_j = v_DEj^2 (8) is the squared voltage on the DEA; a block of
        10 samples spans one period of the 1 kHz excitation, so its mean square holds the
        drive squared plus half the excitation amplitude squared, as the actuator feels
        it. Stamped at the block's centre.
        """
        n = self.block_size
        nb = self.v.shape[1] // n
        v2 = (self.v[:, :nb * n] ** 2).reshape(2, nb, n).mean(axis=2)
        t = self.t_block[:nb] + 0.5 * (n - 1) * self.sample_period
        return t, np.ascontiguousarray(v2.T)


def bag_digest(path: str | Path) -> str:
    """SHA-256 (hex) over the names and contents of every file of a bag folder (or file)."""
    path = Path(path)
    files = sorted(p for p in path.rglob('*') if p.is_file()) if path.is_dir() else [path]
    h = hashlib.sha256()
    for f in files:
        h.update(f.name.encode())
        with f.open('rb') as fh:
            for chunk in iter(lambda: fh.read(1 << 20), b''):
                h.update(chunk)
    return h.hexdigest()


def load_calibration_bag(path: str | Path, checks: dict | None = None, *,
                         namespace: str | None = None) -> CalibrationData:
    """Read and check a calibration bag (see the module docstring). ``checks`` overrides
    :data:`BAG_CHECK_PARAMS` values; ``namespace``: the one whose topics to read (None: the
    one the bag holds). Raises :class:`BadBagError` with the reason."""
    limits = BAG_CHECK_PARAMS.validate(dict(checks or {}), partial=True)
    limits = {**BAG_CHECK_PARAMS.defaults(), **limits}
    path = Path(path)
    try:
        present = _topics_of(path)
    except BagError as exc:
        raise BadBagError(f'calibration bag {path}: {exc}') from None
    try:
        electrical, truth, applied = topics.bag_platform_topics(
            present, (topics.ELECTRICAL, topics.GROUND_TRUTH, topics.APPLIED_VOLTAGE), namespace)
    except topics.NamespaceError as exc:
        raise BadBagError(f'calibration bag {path}: {exc}') from None
    need = {truth: 'the camera\'s q and lengths (kinematic, dynamic and noise fits)',
            electrical: 'voltage/current samples (RLS capacitance, length map, model input)'}
    for topic, why in need.items():
        if topic not in present:
            raise BadBagError(f'calibration bag {path} has no {topic} topic; calibration needs '
                              f'{why}. Topics in the bag: {", ".join(sorted(present)) or "none"}')
    elec_t, seqs, periods, volts, amps = [], [], [], [], []
    app_t, app_v, cam_t, cam_q, cam_l = [], [], [], [], []
    wanted = [electrical, truth]
    if applied in present:
        wanted.append(applied)
    try:
        for rec in read_messages(path, wanted):
            msg = rec.msg
            if rec.topic == electrical:
                elec_t.append(stamp_ns(msg.header.stamp))
                seqs.append(int(msg.first_sequence))
                periods.append(float(msg.sample_period))
                volts.append((np.asarray(msg.voltage_1, float), np.asarray(msg.voltage_2, float)))
                amps.append((np.asarray(msg.current_1, float), np.asarray(msg.current_2, float)))
            elif rec.topic == truth:
                cam_t.append(stamp_ns(msg.header.stamp))
                cam_q.append(np.asarray(msg.q, float))
                cam_l.append(np.asarray(msg.length, float))
            else:
                app_t.append(stamp_ns(msg.header.stamp))
                app_v.append(np.asarray(msg.voltage, float))
    except BagError as exc:
        raise BadBagError(f'calibration bag {path}: {exc}') from None
    if not elec_t:
        raise BadBagError(f'calibration bag {path}: {electrical} has no messages')
    # blocks in sequence order (a recording may interleave); drop exact duplicates
    order = np.argsort(np.asarray(seqs), kind='stable')
    seq_arr = np.asarray(seqs, dtype=np.int64)[order]
    keep = np.concatenate([[True], np.diff(seq_arr) > 0])
    order = order[keep]
    sizes = {volts[k][0].size for k in order}
    if len(sizes) != 1:
        raise BadBagError(f'calibration bag {path}: electrical blocks have different lengths '
                          f'{sorted(sizes)}; the pipeline needs equal blocks')
    n = sizes.pop()
    ts = float(np.median(np.asarray(periods)))
    t0 = int(elec_t[order[0]])
    v = np.stack([np.concatenate([volts[k][j] for k in order]) for j in range(2)])
    i = np.stack([np.concatenate([amps[k][j] for k in order]) for j in range(2)])
    first_seq = np.asarray([seqs[k] for k in order], dtype=np.int64)
    t_block = (np.asarray([elec_t[k] for k in order], dtype=np.int64) - t0) * 1e-9
    t_sample = (t_block[:, None] + ts * np.arange(n)[None, :]).ravel()
    cam_order = np.argsort(np.asarray(cam_t, dtype=np.int64), kind='stable')
    t_camera = (np.asarray(cam_t, dtype=np.int64)[cam_order] - t0) * 1e-9
    q_camera = np.asarray(cam_q, float).reshape(-1, 3)[cam_order]
    l_cam = np.asarray(cam_l, float).reshape(-1, 2)[cam_order]
    if app_t:
        a_order = np.argsort(np.asarray(app_t, dtype=np.int64), kind='stable')
        t_app = (np.asarray(app_t, dtype=np.int64)[a_order] - t0) * 1e-9
        v_app = np.asarray(app_v, float).reshape(-1, 2)[a_order]
    else:
        # no applied-voltage topic: the block mean of the monitored voltage is the drive
        t_app = t_block + 0.5 * (n - 1) * ts
        v_app = np.stack([v[j, : first_seq.size * n].reshape(-1, n).mean(axis=1)
                          for j in range(2)], axis=1)
    data = CalibrationData(name=path.name, path=path, digest=bag_digest(path), t0_ns=t0,
                           sample_period=ts, block_size=n, t_block=t_block,
                           first_sequence=first_seq, t_sample=t_sample, v=v, i=i,
                           t_applied=t_app, v_applied=v_app, t_camera=t_camera, q_camera=q_camera,
                           l_camera=l_cam)
    check_calibration_data(data, limits)
    return data


def _topics_of(path: Path) -> set[str]:
    if not path.exists():
        raise BagError(f'bag {path} does not exist')
    try:
        with AnyReader([path], default_typestore=typestore()) as reader:
            return {c.topic for c in reader.connections}
    except Exception as exc:  # noqa: BLE001 - rosbags raises several unrelated types
        raise BagError(f'cannot read bag {path}: {type(exc).__name__}: {exc}') from exc


def check_calibration_data(data: CalibrationData, limits: dict) -> None:
    """Raise :class:`BadBagError` if ``data`` is too short or has no excitation (see
    :data:`BAG_CHECK_PARAMS` for the limits)."""
    where = f'calibration bag {data.name}'
    finite = np.all(np.isfinite(data.q_camera), axis=1) & np.all(np.isfinite(data.l_camera), axis=1)
    frames = int(finite.sum())
    if data.duration < limits['min_duration']:
        raise BadBagError(f'{where} is too short: {data.duration:.2f} s of electrical samples, '
                          f'needs at least min_duration = {limits["min_duration"]:g} s (record '
                          'the 0.1 Hz sine scenario for 40 s)')
    if frames < limits['min_frames']:
        raise BadBagError(f'{where} is too short: {frames} usable camera frames, needs at '
                          f'least min_frames = {limits["min_frames"]}')
    for j in range(2):
        span = float(np.ptp(data.v_applied[:, j])) if data.v_applied.size else 0.0
        if not span >= limits['min_drive_span']:
            raise BadBagError(f'{where} has no excitation: the drive of actuator {j + 1} spans '
                              f'{span:.0f} V, needs at least min_drive_span = '
                              f'{limits["min_drive_span"]:g} V (both DEAs must be driven)')
    alpha_span = math.degrees(float(np.ptp(data.q_camera[finite, 2])))
    if not alpha_span >= limits['min_alpha_span']:
        raise BadBagError(f'{where} has no excitation: the camera angle alpha spans '
                          f'{alpha_span:.2f} deg, needs at least min_alpha_span = '
                          f'{limits["min_alpha_span"]:g} deg (the platform must move)')
