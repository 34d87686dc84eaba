"""Capacitance-and-voltage-to-length map of the rolled DEAs, eq. (25).

    l_DEj(C, v) = sum_{m=0..1} sum_{n=0..3} p_jmn C^m v^n                          (25)

The coefficients are kept for scaled regressors, c = C / capacitance_scale (default 1 nF)
and u = v / voltage_scale (default 1 kV), so that the eight columns of the least-squares
design are all of order one (in SI, C^1 v^3 ~ 1e-9 * 1e10 while C^0 v^0 = 1: the raw
design would have a condition number ~1e20). ``coefficients[j, m, n]`` multiplies
c^m u^n and gives metres; :meth:`LengthMap.coefficients_si` converts to the paper's p_jmn
(units m F^-m V^-n).

Calibration (Section V-B): the camera measures l_DE at 120 fps; the RLS estimates C and
the drive voltage at 1 kHz. :func:`align_to_stamps` interpolates the estimates linearly
to the camera stamps (using valid estimates only), :func:`fit_length_map` solves the
least-squares problem per actuator and reports its residuals, and
:meth:`LengthMap.save` writes ``config/calibration/length_map.yaml``.

No rclpy here.
"""
from __future__ import annotations

import datetime as _dt
import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import yaml
from numba import njit

FORMAT_NAME = 'tplatform_length_map_eq25'
N_COEFFS = 8   # (m in {0, 1}) x (n in {0..3})


class LengthMapError(ValueError):
    """A length-map file or fit input that cannot be used; the message names the key/file."""


@njit(cache=True)
def length_map_eval(coeffs: np.ndarray, capacitance_scale: float, voltage_scale: float,
                    capacitance: float, voltage: float) -> float:
    """Eq. (25) for one actuator: coeffs (8,) = coefficients[j].ravel() (m-major),
    capacitance [F], voltage [V] -> length [m]. Horner in u = v / voltage_scale."""
    c = capacitance / capacitance_scale
    u = voltage / voltage_scale
    a3 = coeffs[3] + coeffs[7] * c
    a2 = coeffs[2] + coeffs[6] * c
    a1 = coeffs[1] + coeffs[5] * c
    a0 = coeffs[0] + coeffs[4] * c
    return ((a3 * u + a2) * u + a1) * u + a0


def _design(c: np.ndarray, u: np.ndarray) -> np.ndarray:
    """Columns [c^m u^n] in m-major order, for scaled c and u (1-D arrays)."""
    powers = np.stack([np.ones_like(u), u, u * u, u * u * u], axis=-1)
    return np.concatenate([powers, powers * c[:, None]], axis=-1)


@dataclass
class LengthMap:
    """Eq. (25) for both actuators. ``coefficients`` (2, 2, 4): [j, m, n] in metres per
    (C / capacitance_scale)^m (v / voltage_scale)^n. The remaining fields document the
    calibration: residual RMS [m] per actuator, samples used, data ranges (C [F], v [V])."""

    coefficients: np.ndarray
    capacitance_scale: float = 1.0e-9   # [F]
    voltage_scale: float = 1.0e3        # [V]
    residual_rms: np.ndarray = field(default_factory=lambda: np.full(2, np.nan))   # [m]
    max_abs_residual: np.ndarray = field(default_factory=lambda: np.full(2, np.nan))  # [m]
    samples: np.ndarray = field(default_factory=lambda: np.zeros(2, dtype=np.int64))
    capacitance_range: np.ndarray = field(default_factory=lambda: np.full((2, 2), np.nan))
    voltage_range: np.ndarray = field(default_factory=lambda: np.full((2, 2), np.nan))
    date: str = ''
    source: str = ''

    def __post_init__(self) -> None:
        self.coefficients = np.asarray(self.coefficients, dtype=np.float64).reshape(2, 2, 4).copy()
        if not np.all(np.isfinite(self.coefficients)):
            raise LengthMapError('length map: coefficients must be finite')
        if not (self.capacitance_scale > 0 and self.voltage_scale > 0):
            raise LengthMapError('length map: capacitance_scale and voltage_scale must be > 0')
        self.residual_rms = np.asarray(self.residual_rms, dtype=np.float64).reshape(2)
        self.max_abs_residual = np.asarray(self.max_abs_residual, dtype=np.float64).reshape(2)
        self.samples = np.asarray(self.samples, dtype=np.int64).reshape(2)
        self.capacitance_range = np.asarray(self.capacitance_range, dtype=np.float64).reshape(2, 2)
        self.voltage_range = np.asarray(self.voltage_range, dtype=np.float64).reshape(2, 2)

    # ----------------------------------------------------------------------- evaluation
    def evaluate(self, actuator: int, capacitance, voltage) -> np.ndarray:
        """Eq. (25) for actuator index 0 or 1, vectorised: C [F], v [V] (broadcast) -> l [m]."""
        p = self.coefficients[actuator]
        c = np.asarray(capacitance, dtype=np.float64) / self.capacitance_scale
        u = np.asarray(voltage, dtype=np.float64) / self.voltage_scale
        a = [p[0, n] + p[1, n] * c for n in range(4)]
        return ((a[3] * u + a[2]) * u + a[1]) * u + a[0]

    def evaluate_both(self, capacitance, voltage) -> np.ndarray:
        """Both actuators: capacitance, voltage of shape (2, ...) -> lengths (2, ...) [m]."""
        capacitance = np.asarray(capacitance, dtype=np.float64)
        voltage = np.asarray(voltage, dtype=np.float64)
        return np.stack([self.evaluate(j, capacitance[j], voltage[j]) for j in range(2)])

    def coefficients_si(self) -> np.ndarray:
        """The paper's p_jmn (2, 2, 4) in m F^-m V^-n."""
        m = np.arange(2)[:, None]
        n = np.arange(4)[None, :]
        return self.coefficients / (self.capacitance_scale ** m * self.voltage_scale ** n)

    # ------------------------------------------------------------------------------- I/O
    def to_dict(self) -> dict:
        acts = []
        for j in range(2):
            acts.append({
                'actuator': j + 1,
                'coefficients': [[float(x) for x in row] for row in self.coefficients[j]],
                'residual_rms': _num(self.residual_rms[j]),
                'max_abs_residual': _num(self.max_abs_residual[j]),
                'samples': int(self.samples[j]),
                'capacitance_range': [_num(x) for x in self.capacitance_range[j]],
                'voltage_range': [_num(x) for x in self.voltage_range[j]],
            })
        return {'length_map': {
            'format': FORMAT_NAME,
            'date': self.date,
            'source': self.source,
            'capacitance_scale': float(self.capacitance_scale),
            'voltage_scale': float(self.voltage_scale),
            'length_unit': 'm',
            'actuators': acts,
        }}

    def to_yaml(self) -> str:
        header = (
            '# Length map, eq. (25): l_DEj = sum_{m=0..1} sum_{n=0..3} coefficients[m][n]\n'
            '#   * (C / capacitance_scale)^m * (v / voltage_scale)^n   [m]\n'
            '# C: RLS capacitance [F]; v: drive voltage, excitation removed [V].\n'
            '# residual_rms / max_abs_residual: fit residuals against the camera lengths [m];\n'
            '# capacitance_range [F] / voltage_range [V]: span of the calibration data.\n'
            '# Written by tplatform_estimation.rls.length_map.LengthMap.save.\n')
        return header + yaml.safe_dump(self.to_dict(), sort_keys=False, default_flow_style=None)

    def save(self, path: str | Path) -> Path:
        """Write the YAML (parents created); returns the path."""
        path = Path(path)
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(self.to_yaml())
        return path

    @classmethod
    def from_dict(cls, doc: object, where: str = 'length map') -> 'LengthMap':
        if not isinstance(doc, dict) or not isinstance(doc.get('length_map'), dict):
            raise LengthMapError(f"{where}: needs a top-level 'length_map' mapping")
        d = doc['length_map']
        if d.get('format', FORMAT_NAME) != FORMAT_NAME:
            raise LengthMapError(f"{where}: 'format' is {d.get('format')!r}, expected {FORMAT_NAME!r}")
        acts = d.get('actuators')
        if not isinstance(acts, list) or len(acts) != 2:
            raise LengthMapError(f"{where}: 'actuators' must list exactly 2 entries")
        coeffs = np.zeros((2, 2, 4))
        fields_: dict[str, list] = {k: [] for k in ('residual_rms', 'max_abs_residual', 'samples',
                                                     'capacitance_range', 'voltage_range')}
        for j, act in enumerate(acts):
            key = f"{where}: actuators[{j}]"
            if not isinstance(act, dict):
                raise LengthMapError(f'{key} must be a mapping')
            if act.get('actuator', j + 1) != j + 1:
                raise LengthMapError(f"{key}.actuator must be {j + 1}")
            try:
                c = np.asarray(act['coefficients'], dtype=np.float64)
            except KeyError:
                raise LengthMapError(f"{key}.coefficients is missing") from None
            except (TypeError, ValueError):
                raise LengthMapError(f"{key}.coefficients must be numbers") from None
            if c.shape != (2, 4) or not np.all(np.isfinite(c)):
                raise LengthMapError(f"{key}.coefficients must be 2 rows (m = 0, 1) of 4 finite "
                                     f"numbers (n = 0..3); got shape {c.shape}")
            coeffs[j] = c
            fields_['residual_rms'].append(_opt(act.get('residual_rms')))
            fields_['max_abs_residual'].append(_opt(act.get('max_abs_residual')))
            fields_['samples'].append(int(act.get('samples', 0) or 0))
            fields_['capacitance_range'].append([_opt(x) for x in act.get('capacitance_range',
                                                                       [None, None])])
            fields_['voltage_range'].append([_opt(x) for x in act.get('voltage_range',
                                                                   [None, None])])
        try:
            c_scale = float(d.get('capacitance_scale', 1.0e-9))
            v_scale = float(d.get('voltage_scale', 1.0e3))
        except (TypeError, ValueError):
            raise LengthMapError(f"{where}: capacitance_scale / voltage_scale must be numbers") from None
        return cls(coefficients=coeffs, capacitance_scale=c_scale, voltage_scale=v_scale,
                   date=str(d.get('date', '')), source=str(d.get('source', '')), **fields_)

    @classmethod
    def load(cls, path: str | Path) -> 'LengthMap':
        """Read a file written by :meth:`save`; LengthMapError names the file and key."""
        path = Path(path)
        try:
            doc = yaml.safe_load(path.read_text())
        except OSError as exc:
            raise LengthMapError(f'cannot read length map {path}: {exc.strerror}') from None
        except yaml.YAMLError as exc:
            raise LengthMapError(f'length map {path} is not valid YAML: {exc}') from None
        return cls.from_dict(doc, where=str(path))


def _num(x: float) -> float | None:
    return float(x) if np.isfinite(x) else None


def _opt(x) -> float:
    return math.nan if x is None else float(x)


@dataclass(frozen=True)
class LengthMapFit:
    """Result of :func:`fit_length_map`: the map, per-sample residuals (2, n) [m] (NaN where
    excluded), the design's condition number and rank per actuator."""

    length_map: LengthMap
    residuals: np.ndarray
    condition_number: np.ndarray
    rank: np.ndarray


def fit_length_map(capacitance: np.ndarray, voltage: np.ndarray, length: np.ndarray,
                   mask: np.ndarray | None = None, *, capacitance_scale: float = 1.0e-9,
                   voltage_scale: float = 1.0e3, source: str = '', date: str | None = None,
                   min_samples: int = 20) -> LengthMapFit:
    """Least-squares fit of eq. (25) per actuator from aligned samples.

    capacitance (2, n) [F], voltage (2, n) drive voltage [V], length (2, n) camera lengths
    [m], mask (2, n) bool (True: use). Non-finite entries are excluded. Raises
    LengthMapError when an actuator has fewer than ``min_samples`` usable samples or the
    design is rank deficient (e.g. constant voltage: the v^n columns are then collinear)."""
    capacitance = np.asarray(capacitance, dtype=np.float64)
    voltage = np.asarray(voltage, dtype=np.float64)
    length = np.asarray(length, dtype=np.float64)
    if not (capacitance.shape == voltage.shape == length.shape) or capacitance.ndim != 2 \
            or capacitance.shape[0] != 2:
        raise LengthMapError('fit_length_map: capacitance, voltage and length must all have shape '
                             f'(2, n); got {capacitance.shape}, {voltage.shape}, {length.shape}')
    use = np.isfinite(capacitance) & np.isfinite(voltage) & np.isfinite(length)
    if mask is not None:
        use &= np.asarray(mask, dtype=bool)
    coeffs = np.zeros((2, 2, 4))
    residuals = np.full(capacitance.shape, np.nan)
    rms = np.zeros(2)
    max_abs = np.zeros(2)
    samples = np.zeros(2, dtype=np.int64)
    c_range = np.zeros((2, 2))
    v_range = np.zeros((2, 2))
    cond = np.zeros(2)
    rank = np.zeros(2, dtype=np.int64)
    for j in range(2):
        idx = np.flatnonzero(use[j])
        if idx.size < max(min_samples, N_COEFFS):
            raise LengthMapError(f'fit_length_map: actuator {j + 1} has {idx.size} usable samples, '
                                 f'needs at least {max(min_samples, N_COEFFS)}')
        c = capacitance[j, idx] / capacitance_scale
        u = voltage[j, idx] / voltage_scale
        a = _design(c, u)
        sol, _, rk, sv = np.linalg.lstsq(a, length[j, idx], rcond=None)
        cond[j] = sv[0] / sv[-1] if sv[-1] > 0 else math.inf
        rank[j] = rk
        if rk < N_COEFFS:
            raise LengthMapError(f'fit_length_map: actuator {j + 1}: design has rank {rk} < 8 '
                                 '(the data do not vary enough in C and v)')
        coeffs[j] = sol.reshape(2, 4)
        res = length[j, idx] - a @ sol
        residuals[j, idx] = res
        rms[j] = math.sqrt(float(np.mean(res * res)))
        max_abs[j] = float(np.max(np.abs(res)))
        samples[j] = idx.size
        c_range[j] = (capacitance[j, idx].min(), capacitance[j, idx].max())
        v_range[j] = (voltage[j, idx].min(), voltage[j, idx].max())
    if date is None:
        date = _dt.datetime.now(_dt.timezone.utc).isoformat(timespec='seconds')
    lmap = LengthMap(coefficients=coeffs, capacitance_scale=capacitance_scale,
                     voltage_scale=voltage_scale, residual_rms=rms, max_abs_residual=max_abs,
                     samples=samples, capacitance_range=c_range, voltage_range=v_range,
                     date=date, source=source)
    return LengthMapFit(lmap, residuals, cond, rank)


def align_to_stamps(t_source: np.ndarray, values: np.ndarray, t_target: np.ndarray,
                    valid: np.ndarray | None = None, *, max_gap: float = 5.0e-3
                    ) -> tuple[np.ndarray, np.ndarray]:
    """Linear interpolation of per-actuator estimates to other stamps (e.g. camera frames).

    t_source (n,) [s] increasing, values (2, n) or (k, 2, n), t_target (m,) [s]; valid
    (2, n) bool marks source samples that may be used. Returns (interpolated (..., 2, m),
    ok (2, m)): ok is False where a target stamp lies outside the valid source samples or
    between two valid samples more than ``max_gap`` [s] apart (no interpolation across
    holds, gaps or invalid stretches)."""
    t_source = np.asarray(t_source, dtype=np.float64)
    t_target = np.asarray(t_target, dtype=np.float64)
    values = np.asarray(values, dtype=np.float64)
    squeeze = values.ndim == 2
    vals = values[None] if squeeze else values
    if vals.ndim != 3 or vals.shape[1] != 2 or vals.shape[2] != t_source.shape[0]:
        raise ValueError(f'align_to_stamps: values must be (2, n) or (k, 2, n) with n = '
                         f'{t_source.shape[0]}; got {values.shape}')
    if np.any(np.diff(t_source) <= 0):
        raise ValueError('align_to_stamps: t_source must be strictly increasing')
    if valid is None:
        valid = np.ones((2, t_source.shape[0]), dtype=bool)
    valid = np.asarray(valid, dtype=bool) & np.all(np.isfinite(vals), axis=0)
    out = np.full((vals.shape[0], 2, t_target.shape[0]), np.nan)
    ok = np.zeros((2, t_target.shape[0]), dtype=bool)
    for j in range(2):
        idx = np.flatnonzero(valid[j])
        if idx.size < 2:
            continue
        ts = t_source[idx]
        pos = np.searchsorted(ts, t_target, side='right')
        inside = (pos > 0) & (pos < ts.size)
        left = ts[np.clip(pos - 1, 0, ts.size - 1)]
        right = ts[np.clip(pos, 0, ts.size - 1)]
        exact = np.isin(t_target, ts)
        ok[j] = (inside & (right - left <= max_gap)) | exact
        for q in range(vals.shape[0]):
            out[q, j] = np.where(ok[j], np.interp(t_target, ts, vals[q, j, idx]), np.nan)
    return (out[0] if squeeze else out), ok
