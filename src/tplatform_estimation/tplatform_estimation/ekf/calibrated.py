"""The configuration a pose estimator runs with: parameters, calibration and known divergence.

One resolution, used by the pose_estimator node, ``evaluate``, ``benchmark`` and the
tests alike (:func:`resolve_config`), so that a node and the offline evaluation of the
same configuration run the same numbers:

1. the parameter values as given (node: parameter file, ``-p``, run-time changes;
   offline: the node's parameter file and the tool's overrides);
2. ``integrator: auto`` becomes the model's Table I integrator (EKF2 rk4, EKF3 rosenbrock);
3. the calibration (``calibration`` parameter; written by ``calibrate``) supplies every
   *calibrated* key (``ParamSpec.calibrated``: identified platform, EKF2's d_y, S_f, S_h,
   RK45 bound, covariance scale) for the running (model, integrator, rate) that was not
   given explicitly. A configuration the calibration has no entry for runs the
   parameters' noise, with a warning;
4. a configuration known to diverge (marked diverged by the calibration's noise tuning,
   or by Fig. 8 of the paper: :func:`known_divergence`) is refused unless
   ``allow_unstable`` is set.

Calibration folder layout (see ``calibration.pipeline``): ``platform_identified.yaml``
(steps 2-4), ``noise_tuning.yaml`` (step 5: S_f, S_h as tuned) and ``estimator_noise.yaml``
(step 6: what the estimators run, per configuration: the tuned noise with the robust
widening of the velocity process noise, and the numbers of the published covariance). Without step 6's file
the tuned noise is used as it is, and the resolution says so.

No rclpy.
"""
from __future__ import annotations

import hashlib
from collections.abc import Collection, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from tplatform_estimation.ekf.config import (POSE_ESTIMATOR_PARAMS, TABLE_INTEGRATOR,
                                             PoseEstimatorConfig)
from tplatform_core.params import Value

PLATFORM_FILE = 'platform_identified.yaml'
TUNED_NOISE_FILE = 'noise_tuning.yaml'
ESTIMATOR_NOISE_FILE = 'estimator_noise.yaml'
#: Keys of the pose estimator that a calibration supplies.
CALIBRATED_KEYS = tuple(s.name for s in POSE_ESTIMATOR_PARAMS.specs if s.calibrated)
#: Per-configuration keys of a calibration entry (the platform is the folder's).
ENTRY_KEYS = ('S_f_ekf2', 'S_f_ekf3', 'S_h', 'ekf2_d_y', 'rk45_max_substeps',
              'covariance_scale', 'covariance_nis_reference', 'covariance_nis_state_share',
              'ekf2_constraint_variance')
UNCALIBRATED_PLATFORM = 'paper_appendix.yaml'


class CalibrationFileError(ValueError):
    """A calibration folder or file that cannot be used; the message names it."""


class ConfigurationRefused(ValueError):
    """A configuration known to diverge, refused (``allow_unstable`` is false)."""


def config_key(model: str, integrator: str, update_rate: float) -> str:
    """Name of an estimator configuration, e.g. 'EKF2_rk4_1000Hz' (rate in Hz)."""
    return f'{model}_{integrator}_{float(update_rate):g}Hz'


def known_divergence(model: str, integrator: str, update_rate: float) -> str | None:
    """Why (model, integrator, rate [Hz]) is known to diverge (Fig. 8, Section V-E), or None."""
    if model == 'EKF3' and integrator == 'fwe':
        return ('forward Euler does not converge on the stiff full model (12) at any rate '
                '(Fig. 8)')
    if model == 'EKF3' and integrator == 'rk4' and update_rate < 25600.0:
        return 'RK4 on the stiff full model (12) diverges below 25.6 kHz (Fig. 8)'
    if model == 'EKF2' and integrator == 'fwe' and update_rate < 3200.0:
        return 'forward Euler on the reduced model (17) diverges below 3.2 kHz (Fig. 8)'
    return None


@dataclass(frozen=True)
class CalibrationEntry:
    """What the calibration says about one (model, integrator, rate) configuration."""

    key: str
    values: dict[str, Value]          # the calibrated keys of ENTRY_KEYS it sets
    diverged: bool = False
    message: str = ''
    #: how its noise was made: 'tuned' (step 5) or 'tuned, widened ...' (step 6)
    origin: str = 'tuned'


@dataclass(frozen=True)
class Calibration:
    """A calibration folder as the estimators read it."""

    folder: Path
    platform_file: str | None
    entries: dict[str, CalibrationEntry]
    files: tuple[Path, ...]
    notes: tuple[str, ...] = ()

    def entry(self, model: str, integrator: str, update_rate: float) -> CalibrationEntry | None:
        return self.entries.get(config_key(model, integrator, update_rate))


def _share_calibration() -> Path | None:
    try:
        from ament_index_python.packages import get_package_share_directory  # noqa: PLC0415
        return Path(get_package_share_directory('tplatform_estimation')) / 'config' / 'calibration'
    except Exception:  # noqa: BLE001 - not installed or no ament index
        return None


def _source_calibration() -> Path | None:
    for parent in Path(__file__).resolve().parents:
        if (parent / 'config' / 'estimation').is_dir():
            return parent / 'config' / 'calibration'
    return None


def _has_calibration(folder: Path | None) -> bool:
    return folder is not None and ((folder / ESTIMATOR_NOISE_FILE).is_file()
                                   or (folder / TUNED_NOISE_FILE).is_file())


def find_calibration(spec: str) -> Path | None:
    """The calibration folder that ``spec`` (the ``calibration`` parameter) names.

    'none' -> None; 'auto' -> the installed ``share/tplatform_estimation/config/calibration``,
    else the source tree's ``config/calibration``, if it holds a calibration, else None;
    anything else is a folder that must hold one (:class:`CalibrationFileError`)."""
    if spec == 'none':
        return None
    if spec == 'auto':
        for folder in (_share_calibration(), _source_calibration()):
            if _has_calibration(folder):
                return folder
        return None
    folder = Path(spec).expanduser()
    if not folder.is_dir():
        raise CalibrationFileError(f"calibration folder '{spec}' does not exist")
    if not _has_calibration(folder):
        raise CalibrationFileError(f"calibration folder '{spec}' holds neither "
                                   f'{ESTIMATOR_NOISE_FILE} nor {TUNED_NOISE_FILE}')
    return folder.resolve()


def file_digest(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def _read_yaml(path: Path) -> Any:
    try:
        return yaml.safe_load(path.read_text()) or {}
    except (OSError, yaml.YAMLError) as exc:
        raise CalibrationFileError(f'{path}: cannot be read: {exc}') from None


def _entries(path: Path, doc: Any, origin: str) -> dict[str, CalibrationEntry]:
    items = doc.get('configurations') if isinstance(doc, dict) else None
    if not isinstance(items, list):
        raise CalibrationFileError(f"{path}: needs a 'configurations' list")
    out: dict[str, CalibrationEntry] = {}
    for n, e in enumerate(items):
        try:
            key = config_key(str(e['model']), str(e['integrator']), float(e['update_rate']))
            values = {k: e[k] for k in ENTRY_KEYS if k in e}
            values = POSE_ESTIMATOR_PARAMS.validate(
                {k: (tuple(v) if isinstance(v, list) else v) for k, v in values.items()},
                partial=True)
        except (KeyError, TypeError, ValueError) as exc:
            raise CalibrationFileError(f'{path}: configurations[{n}]: {exc}') from None
        out[key] = CalibrationEntry(key=key, values=values, diverged=bool(e.get('diverged')),
                                    message=str(e.get('message', '')),
                                    origin=str(e.get('origin', origin)))
    return out


def load_calibration(folder: str | Path) -> Calibration:
    """Read a calibration folder (module docstring); :class:`CalibrationFileError` if unusable."""
    folder = Path(folder).resolve()
    files: list[Path] = []
    notes: list[str] = []
    platform = folder / PLATFORM_FILE
    platform_file = str(platform) if platform.is_file() else None
    if platform_file:
        files.append(platform)
    tuned = folder / TUNED_NOISE_FILE
    final = folder / ESTIMATOR_NOISE_FILE
    if final.is_file():
        doc = _read_yaml(final)
        entries = _entries(final, doc, 'tuned, widened')
        files.append(final)
        made_from = (doc.get('calibration') or {}).get('noise_tuning_sha256')
        if tuned.is_file() and made_from and made_from != file_digest(tuned):
            notes.append(f'{final.name} was made from another {TUNED_NOISE_FILE} (step 5 '
                         'was run again without step 6): its noise is used, run calibrate '
                         'step 6 to match')
    elif tuned.is_file():
        entries = _entries(tuned, _read_yaml(tuned), 'tuned')
        files.append(tuned)
        notes.append(f'{folder} has no {ESTIMATOR_NOISE_FILE} (calibrate step 6): the tuned '
                     'noise is used without the robust widening')
    else:
        raise CalibrationFileError(f'{folder}: no {ESTIMATOR_NOISE_FILE} or {TUNED_NOISE_FILE}')
    if platform_file is None:
        notes.append(f'{folder} has no {PLATFORM_FILE}: the platform parameter is used')
    return Calibration(folder=folder, platform_file=platform_file, entries=entries,
                       files=tuple(files), notes=tuple(notes))


@dataclass(frozen=True)
class ResolvedConfig:
    """A configuration ready to run, with where its values came from."""

    config: PoseEstimatorConfig
    calibration: Calibration | None
    noise_source: str
    from_calibration: tuple[str, ...] = ()
    warnings: tuple[str, ...] = ()
    notes: tuple[str, ...] = field(default_factory=tuple)

    @property
    def key(self) -> str:
        c = self.config
        return config_key(c.model, c.integrator, c.update_rate)

    def describe(self) -> str:
        """One line for logs: configuration, noise source, calibration files."""
        c = self.config
        files = ', '.join(str(p) for p in self.calibration.files) if self.calibration else 'none'
        return (f'{c.model}, {c.integrator} at {c.update_rate:g} Hz; noise: {self.noise_source}; '
                f'platform {c.platform_file}; calibration files: {files}')


def resolve_config(values: Mapping[str, Any], explicit: Collection[str] = (),
                   calibration: Calibration | None = None) -> ResolvedConfig:
    """The configuration to run (module docstring).

    ``values``: pose-estimator parameter values (validated against the table; missing keys
    take its defaults); ``explicit``: the keys that were given explicitly (they override the
    calibration); ``calibration``: the loaded calibration, or None to run the values as they
    are. Raises :class:`ConfigurationRefused` for a configuration known to diverge when
    ``allow_unstable`` is false, ``ParameterError`` for invalid values.
    """
    merged = POSE_ESTIMATOR_PARAMS.validate(dict(values))
    explicit = set(explicit)
    if merged['integrator'] == 'auto':
        merged['integrator'] = TABLE_INTEGRATOR[str(merged['model'])]
    model, integ, rate = str(merged['model']), str(merged['integrator']), float(merged['update_rate'])
    key = config_key(model, integ, rate)
    warnings: list[str] = []
    supplied: list[str] = []
    entry = None
    if calibration is not None:
        warnings.extend(calibration.notes)
        if calibration.platform_file and 'platform_file' not in explicit:
            merged['platform_file'] = calibration.platform_file
            supplied.append('platform_file')
        entry = calibration.entry(model, integ, rate)
        if entry is not None and not entry.diverged:
            for k, v in entry.values.items():
                if k not in explicit:
                    merged[k] = v
                    supplied.append(k)
            noise_source = f'calibration {key} ({entry.origin})'
        else:
            noise_source = 'parameters (the calibration has no usable noise for this configuration)'
            warnings.append(f'{key}: no calibrated noise in {calibration.folder}; S_f, S_h from '
                            'the parameters (calibrate with this configuration to get them)')
    else:
        noise_source = 'parameters (no calibration)'
    given_noise = sorted({'S_f_ekf2' if model == 'EKF2' else 'S_f_ekf3', 'S_h'} & explicit)
    if given_noise and calibration is not None:
        noise_source = f'parameters {", ".join(given_noise)} over ' + noise_source
    if merged['platform_file'] == UNCALIBRATED_PLATFORM:
        warnings.append(f'running the uncalibrated paper appendix platform '
                        f'({UNCALIBRATED_PLATFORM}): expect degree-level errors; run calibrate '
                        "on a calibration bag, or set 'calibration' to its folder")
    reasons = []
    if entry is not None and entry.diverged:
        reasons.append(f'the calibration marks {key} diverged in noise tuning ({entry.message})')
    if known_divergence(model, integ, rate):
        reasons.append(known_divergence(model, integ, rate))
    reason = '; '.join(reasons)
    if reason:
        if not merged['allow_unstable']:
            raise ConfigurationRefused(
                f'{key} refused: {reason}; choose another integrator or rate (integrator '
                "'auto' is the model's Table I integrator) or set allow_unstable to true")
        warnings.append(f'{key} is known to diverge: {reason} (allow_unstable is true)')
    return ResolvedConfig(config=PoseEstimatorConfig.from_values(merged), calibration=calibration, noise_source=noise_source,
                          from_calibration=tuple(supplied), warnings=tuple(warnings))
