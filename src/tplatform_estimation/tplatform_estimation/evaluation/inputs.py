"""What an evaluation runs with: the RLS settings, the length map and the estimator configurations.

The same sources as the live nodes, read by the same code:

1. the nodes' parameter files ``config/estimation/capacitance_estimator.yaml`` and
   ``config/estimation/pose_estimator.yaml`` (the very files the live nodes read);
2. the calibration folder (``--calibration DIR``, else the pose estimator's
   ``calibration`` parameter, 'auto': the installed one): ``length_map.yaml`` (eq. (25))
   and what :mod:`tplatform_estimation.ekf.calibrated` reads (identified platform, the
   estimators' noise per configuration);
3. the configurations of Table I (:data:`TABLE_ESTIMATORS`): model, integrator, rate.

A pose-estimator configuration is resolved by
:func:`~tplatform_estimation.ekf.calibrated.resolve_config`, as the node does: the keys
written in the node's file are explicit, the calibration supplies the rest.

No rclpy.
"""
from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from tplatform_estimation.ekf.calibrated import (Calibration, CalibrationFileError,
                                                 ConfigurationRefused, ResolvedConfig,
                                                 find_calibration,
                                                 load_calibration, resolve_config)
from tplatform_estimation.ekf.config import (POSE_ESTIMATOR_PARAMS, TABLE_INTEGRATOR,
                                             PoseEstimatorConfig)
from tplatform_core.params import ParameterError, read_ros_params_file
from tplatform_estimation.rls import (CAPACITANCE_ESTIMATOR_PARAMS, CapacitanceEstimatorConfig,
                                      LengthMap, LengthMapError)

#: Table I's estimators at the paper's 1 kHz update rate (Section V-D), with the
#: integrators of ``ekf.config.TABLE_INTEGRATOR``: EKF3 integrates the stiff full model (12)
#: with the L-stable Rosenbrock method (of the paper's three only the adaptive RK45 is
#: stable there, at about 15 substeps a step, Section V-E), EKF2 the reduced model with RK4,
#: the paper's real-time choice. The open-loop "Model" column is the full model (12) by the
#: same integrator without the measurement update.
TABLE_ESTIMATORS: dict[str, dict[str, Any]] = {
    'EKF3': {'model': 'EKF3', 'integrator': TABLE_INTEGRATOR['EKF3'], 'update_rate': 1000.0},
    'EKF2': {'model': 'EKF2', 'integrator': TABLE_INTEGRATOR['EKF2'], 'update_rate': 1000.0},
}
OPEN_LOOP = {'model': 'EKF3', 'integrator': TABLE_INTEGRATOR['EKF3'], 'update_rate': 1000.0}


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


@dataclass
class EvaluationInputs:
    rls: CapacitanceEstimatorConfig
    length_map: LengthMap | None
    #: the pose estimator's parameter values (its file) and the keys that file sets
    pose_values: dict[str, Any]
    pose_explicit: frozenset[str]
    calibration: Calibration | None = None
    notes: list[str] = field(default_factory=list)

    @property
    def calibration_dir(self) -> Path | None:
        return self.calibration.folder if self.calibration is not None else None

    def resolved(self, model: str, integrator: str, rate: float,
                 extra: Mapping[str, Any] | None = None) -> ResolvedConfig:
        """The configuration (model, integrator, rate [Hz]) as the node resolves it; ``extra``
        are explicit overrides. A configuration known to diverge raises InputsError unless
        ``extra`` sets allow_unstable."""
        values = {**self.pose_values, 'model': model, 'integrator': integrator,
                  'update_rate': float(rate), **(extra or {})}
        explicit = set(self.pose_explicit) | set(extra or {})
        try:
            return resolve_config(values, explicit, self.calibration)
        except (ConfigurationRefused, ParameterError) as exc:
            raise InputsError(str(exc)) from None

    def estimator(self, model: str, integrator: str, rate: float,
                  extra: Mapping[str, Any] | None = None) -> PoseEstimatorConfig:
        return self.resolved(model, integrator, rate, extra).config

    def has_tuned_noise(self, model: str, integrator: str, rate: float) -> bool:
        entry = self.calibration.entry(model, integrator, rate) if self.calibration else None
        return entry is not None and not entry.diverged

    def table_estimators(self) -> dict[str, PoseEstimatorConfig]:
        """Table I's EKF3 and EKF2 as the nodes run them."""
        return {label: self._spec(v) for label, v in TABLE_ESTIMATORS.items()}

    def open_loop(self) -> PoseEstimatorConfig:
        """Table I's open-loop model. It integrates the state alone, so the filter's noise
        plays no part in it: a calibration that marks the filter's configuration as diverging
        in its noise tuning does not refuse the open-loop model of that configuration."""
        return self._spec({**OPEN_LOOP, 'allow_unstable': True})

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
        rls = CapacitanceEstimatorConfig.from_params(
            CAPACITANCE_ESTIMATOR_PARAMS.load_yaml(rls_file))
        pose_values = POSE_ESTIMATOR_PARAMS.load_yaml(pose_file)
        explicit = frozenset(read_ros_params_file(pose_file, 'pose_estimator')) \
            if pose_file is not None else frozenset()
    except (ParameterError, OSError) as exc:
        raise InputsError(str(exc)) from None
    if pose_file is not None:
        notes.append(f'pose estimator parameters: {pose_file}')
    spec = str(calibration_dir) if calibration_dir is not None else str(pose_values['calibration'])
    try:
        folder = find_calibration(spec)
        calibration = load_calibration(folder) if folder is not None else None
    except CalibrationFileError as exc:
        raise InputsError(str(exc)) from None
    length_map = None
    if calibration is not None:
        lm = calibration.folder / 'length_map.yaml'
        if lm.is_file():
            try:
                length_map = LengthMap.load(lm)
            except LengthMapError as exc:
                raise InputsError(str(exc)) from None
            notes.append(f'length map: {lm}')
        notes.append('calibration files: ' + ', '.join(str(p) for p in calibration.files))
        notes.extend(calibration.notes)
    else:
        notes.append(f"no calibration (calibration: '{spec}'): the parameters as given")
    return EvaluationInputs(rls=rls, length_map=length_map, pose_values=pose_values,
                            pose_explicit=explicit, calibration=calibration, notes=notes)
