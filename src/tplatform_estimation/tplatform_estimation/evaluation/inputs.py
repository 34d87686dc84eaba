"""What an evaluation runs with: the RLS settings, the length map and the estimator configurations.

Sources, in order (each later one overrides):

1. the nodes' parameter files ``config/estimation/capacitance_estimator.yaml`` and
   ``config/estimation/pose_estimator.yaml`` (the very files the live nodes read);
2. the calibration folder (``--calibration DIR``, default ``config/calibration``):
   ``length_map.yaml`` (eq. (25)), an identified platform file if it has one
   (``platform.yaml`` / ``platform_identified.yaml``), and tuned noise per
   configuration (``pose_estimator_<MODEL>_<integrator>_<rate>Hz.yaml`` or
   ``noise_tuning.yaml``, see :func:`tuned_noise`);
3. per-estimator overrides of the Table I configurations (:data:`TABLE_ESTIMATORS`).

No rclpy.
"""
from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from tplatform_estimation.ekf.config import POSE_ESTIMATOR_PARAMS, PoseEstimatorConfig
from tplatform_estimation.params import ParameterError, read_ros_params_file
from tplatform_estimation.rls import (CAPACITANCE_ESTIMATOR_PARAMS, EstimatorConfig, LengthMap,
                                      LengthMapError)

#: Table I's estimators at the paper's 1 kHz update rate (Section V-D). EKF3 integrates the
#: stiff full model (12): at 1 kHz only the adaptive RK45 is stable (Section V-E); EKF2 runs
#: RK4, the paper's real-time choice. The open-loop "Model" column is the full model (12)
#: integrated by the same adaptive RK45 without the measurement update.
#: EKF3's RK45 may take up to 512 substeps per 1 ms step (as calibrate's tuning does): with
#: the node default of 64 the bound is hit in the stiff transients of the identified plant,
#: the rest of the step is taken in one go and the covariance loses positive definiteness
#: (measured: 41 recoveries on the calibration run with 64, none with 1000; mean substeps
#: stay about 10).
TABLE_ESTIMATORS: dict[str, dict[str, Any]] = {
    'EKF3': {'model': 'EKF3', 'integrator': 'rk45', 'update_rate': 1000.0,
             'rk45_max_substeps': 512},
    'EKF2': {'model': 'EKF2', 'integrator': 'rk4', 'update_rate': 1000.0},
}
OPEN_LOOP = {'model': 'EKF3', 'integrator': 'rk45', 'update_rate': 1000.0,
             'rk45_max_substeps': 512}

PLATFORM_CANDIDATES = ('platform.yaml', 'platform_identified.yaml', 'identified_platform.yaml')
#: What a calibration sets per configuration: the noise (step 5) and the reduced model's d_y
#: (step 4, used by EKF2).
NOISE_KEYS = ('S_f_ekf2', 'S_f_ekf3', 'S_h', 'ekf2_d_y')


class InputsError(ValueError):
    """A calibration or parameter file that cannot be used; the message names the file and key."""


def repo_config_dir() -> Path | None:
    """The repository's config/ (source tree) or the installed share folder's, if found."""
    here = Path(__file__).resolve()
    for parent in here.parents:
        cand = parent / 'config' / 'estimation'
        if cand.is_dir():
            return parent / 'config'
    try:
        from ament_index_python.packages import get_package_share_directory  # noqa: PLC0415
        share = Path(get_package_share_directory('tplatform_estimation')) / 'config'
        if share.is_dir():
            return share
    except Exception:  # noqa: BLE001 - no ament index: source tree only
        pass
    return None


def config_key(model: str, integrator: str, rate: float) -> str:
    """Name of an estimator configuration: EKF2_rk4_1000Hz."""
    return f'{model}_{integrator}_{int(round(rate))}Hz'


@dataclass
class EvaluationInputs:
    rls: EstimatorConfig
    length_map: LengthMap | None
    pose_base: PoseEstimatorConfig
    calibration_dir: Path | None = None
    platform_file: str | None = None
    notes: list[str] = field(default_factory=list)
    #: tuned noise per config_key (values: dict with S_f_ekf2/S_f_ekf3/S_h)
    noise: dict[str, dict[str, Any]] = field(default_factory=dict)

    def estimator(self, model: str, integrator: str, rate: float,
                  extra: Mapping[str, Any] | None = None) -> PoseEstimatorConfig:
        """The pose estimator configuration for (model, integrator, rate [Hz]): the node's
        file, the identified platform, the tuned noise of that configuration if calibrated."""
        values: dict[str, Any] = {'model': model, 'integrator': integrator,
                                  'update_rate': float(rate)}
        if self.platform_file:
            values['platform_file'] = self.platform_file
        values.update(self.noise.get(config_key(model, integrator, rate), {}))
        values.update(extra or {})
        return self.pose_base.replace(**values)

    def has_tuned_noise(self, model: str, integrator: str, rate: float) -> bool:
        return config_key(model, integrator, rate) in self.noise

    def table_estimators(self) -> dict[str, PoseEstimatorConfig]:
        """Table I's EKF3 and EKF2 with the calibration's noise as it is (no fallback tuning,
        no widening: see :mod:`tplatform_estimation.evaluation.noise` for those)."""
        return {label: self._spec(v) for label, v in TABLE_ESTIMATORS.items()}

    def open_loop(self) -> PoseEstimatorConfig:
        return self._spec(OPEN_LOOP)

    def _spec(self, spec: Mapping[str, Any]) -> PoseEstimatorConfig:
        extra = {k: v for k, v in spec.items() if k not in ('model', 'integrator', 'update_rate')}
        return self.estimator(spec['model'], spec['integrator'], spec['update_rate'], extra)


def load_inputs(calibration_dir: str | Path | None = None, *,
                rls_file: str | Path | None = None,
                pose_file: str | Path | None = None) -> EvaluationInputs:
    """Collect the inputs (see the module docstring). A missing length map is not an error
    here (``length_map`` None): :func:`tplatform_estimation.evaluation.run.evaluate_bags`
    then fits one on the calibration bag and says so."""
    config = repo_config_dir()
    notes: list[str] = []
    if rls_file is None and config is not None:
        rls_file = config / 'estimation' / 'capacitance_estimator.yaml'
    if pose_file is None and config is not None:
        cand = config / 'estimation' / 'pose_estimator.yaml'
        pose_file = cand if cand.is_file() else None
    try:
        rls = EstimatorConfig.from_params(CAPACITANCE_ESTIMATOR_PARAMS.load_yaml(rls_file))
        pose = PoseEstimatorConfig.from_yaml(pose_file)
    except (ParameterError, OSError) as exc:
        raise InputsError(str(exc)) from None
    if calibration_dir is None and config is not None:
        calibration_dir = config / 'calibration'
    cal = Path(calibration_dir) if calibration_dir is not None else None
    length_map = None
    platform = None
    noise: dict[str, dict[str, tuple[float, ...]]] = {}
    if cal is not None and cal.is_dir():
        lm = cal / 'length_map.yaml'
        if lm.is_file():
            try:
                length_map = LengthMap.load(lm)
            except LengthMapError as exc:
                raise InputsError(str(exc)) from None
            notes.append(f'length map: {lm}')
        for name in PLATFORM_CANDIDATES:
            if (cal / name).is_file():
                platform = str((cal / name).resolve())
                notes.append(f'identified platform: {platform}')
                break
        noise = tuned_noise(cal)
        if noise:
            notes.append(f'tuned noise for {len(noise)} configurations from {cal}')
    elif cal is not None:
        raise InputsError(f'calibration folder {cal} does not exist')
    if platform is None:
        notes.append(f'platform: {pose.platform_file} (from the pose estimator parameters)')
    return EvaluationInputs(rls=rls, length_map=length_map, pose_base=pose, calibration_dir=cal,
                            platform_file=platform, notes=notes, noise=noise)


def tuned_noise(folder: Path) -> dict[str, dict[str, tuple[float, ...]]]:
    """Tuned S_f / S_h per configuration found in ``folder``.

    Two layouts are read: ROS parameter files ``pose_estimator_<key>.yaml`` whose
    ``pose_estimator`` section sets model, integrator, update_rate and the noise; and one
    ``noise_tuning.yaml`` with a ``configurations`` (or ``tunings``/``results``) list of
    mappings holding ``model``, ``integrator``, ``update_rate`` and the noise keys, or ``S_f``
    and ``S_h`` as ``calibration.tuning.NoiseTuning.to_dict`` writes them (entries with
    ``diverged: true`` or ``status: diverged`` are skipped).
    """
    found: dict[str, dict[str, tuple[float, ...]]] = {}
    for path in sorted(folder.glob('pose_estimator*.yaml')):
        try:
            values = POSE_ESTIMATOR_PARAMS.load_yaml(path)
        except ParameterError as exc:
            raise InputsError(str(exc)) from None
        raw = read_ros_params_file(path, 'pose_estimator')
        noise = {k: values[k] for k in NOISE_KEYS if k in raw}
        if noise:
            found[config_key(values['model'], values['integrator'], values['update_rate'])] = noise
    summary = folder / 'noise_tuning.yaml'
    if summary.is_file():
        try:
            doc = yaml.safe_load(summary.read_text()) or {}
        except yaml.YAMLError as exc:
            raise InputsError(f'{summary}: not YAML: {exc}') from None
        entries = []
        if isinstance(doc, dict):
            for list_key in ('configurations', 'tunings', 'results'):
                if list_key in doc:
                    entries = doc[list_key]
                    break
        if not isinstance(entries, list):
            raise InputsError(f"{summary}: the list of configurations must be a list")
        for n, e in enumerate(entries):
            if not isinstance(e, dict) or e.get('diverged') or e.get('status') == 'diverged':
                continue
            try:
                key = config_key(str(e['model']), str(e['integrator']), float(e['update_rate']))
                e = dict(e)
                if 'S_f' in e:   # calibration.tuning.NoiseTuning.to_dict layout
                    e['S_f_ekf2' if e['model'] == 'EKF2' else 'S_f_ekf3'] = e.pop('S_f')
                noise = {k: (float(e[k]) if k == 'ekf2_d_y' else tuple(float(x) for x in e[k]))
                         for k in NOISE_KEYS if k in e}
                POSE_ESTIMATOR_PARAMS.validate(noise, partial=True)
            except (KeyError, TypeError, ValueError) as exc:
                raise InputsError(f'{summary}: configurations[{n}]: {exc}') from None
            found.setdefault(key, noise)
    return found
