"""The study file: what a robustness study draws, changes, simulates and evaluates.

A study file is a ROS 2 parameter file with a ``/**/robustness`` section, like every
parameter file of the project, so the same declaration (:data:`STUDY_PARAMS`: name, unit,
default, range, meaning) checks it and writes the commented example
``config/study/robustness.yaml``. Relative spreads and drift levels are fractions
(0.03 = 3 %); a warming is its temperature rise [K].
"""
from __future__ import annotations

import hashlib
import json
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from tplatform_core.params import ParameterError, ParamSpec, ParamTable, Value
from tplatform_core.paths import resolve_platform_file

#: Scenarios a study can evaluate (the committed bags' scenarios but the calibration run).
STUDY_SCENARIOS = ('modulated_sine', 'steps', 'stairs', 'manual_pushing')
#: Kinds of drift (see :mod:`.units`): groups of plant parameters changed between
#: calibration and use, and a warming of the DEAs during the use runs.
DRIFT_KINDS = ('kinematic', 'dynamic', 'elastic', 'dielectric', 'warming')
#: The drift kind whose levels are temperature rises [K] (``warming_rises``).
WARMING = 'warming'


@dataclass(frozen=True)
class LevelScale:
    """How a drift kind's levels are given: the study setting that lists them, and the unit,
    factor and axis label of their display in tables and figures."""

    setting: str
    unit: str
    display_factor: float
    axis_label: str


PARAMETER_CHANGE = LevelScale('drift_levels', '%', 100.0, 'parameter change [%]')
#: Per drift kind, when not :data:`PARAMETER_CHANGE` (a fraction shown in percent).
LEVEL_SCALES = {WARMING: LevelScale('warming_rises', 'K', 1.0, 'temperature rise in the run [K]')}


def level_scale(kind: str) -> LevelScale:
    return LEVEL_SCALES.get(kind, PARAMETER_CHANGE)
CALIBRATION_MODES = ('per_unit', 'shared')

STUDY_PARAMS = ParamTable('robustness', (
    ParamSpec('units', 50, '-', 'number of simulated units', low=1, high=100000),
    ParamSpec('seed', 1, '-', 'study seed: unit k draws from the seed sequence (seed, k), so '
              'a unit does not depend on how many units there are or where it runs',
              low=0, high=2**31 - 1),
    ParamSpec('plant_file', 'plant_default.yaml', '-', 'nominal plant (a relative name is '
              'looked up in config/platform); each unit is this plant with its spread'),
    ParamSpec('spread_geometry', 0.01, '-', 'manufacturing spread of the attachment offsets '
              'a_j, b_j, v_j, w_j of each actuator: relative standard deviation', low=0.0,
              high=0.5),
    ParamSpec('spread_C', 0.03, '-', 'manufacturing spread of each actuator\'s Yeoh row '
              '(C_1j, C_2j, C_3j scaled together): relative standard deviation', low=0.0,
              high=0.5),
    ParamSpec('spread_eta', 0.1, '-', 'manufacturing spread of eta_j: relative standard '
              'deviation', low=0.0, high=0.9),
    ParamSpec('spread_l_cr', 0.03, '-', 'manufacturing spread of l_cr,j: relative standard '
              'deviation', low=0.0, high=0.9),
    ParamSpec('calibration', 'per_unit', '-', "per_unit: each unit is calibrated from its "
              "own simulated sine run (calibrate's six steps); shared: every unit runs the "
              "calibration in calibration_dir (a drift or spread study without recalibration)",
              choices=CALIBRATION_MODES),
    ParamSpec('calibration_dir', '', '-', 'calibration folder of calibration:=shared; empty: '
              'the installed one (as the pose_estimator node finds it)'),
    ParamSpec('calibration_seed', 1, '-', 'noise seed of the simulated calibration run (unit '
              'k uses calibration_seed + 1000 k)', low=0, high=2**31 - 1),
    ParamSpec('tuning_evals', 20, '-', 'calibration step 5: estimator passes per '
              'configuration, a fixed number so that a unit\'s result does not depend on the '
              'speed of the machine it ran on', low=2, high=10000),
    ParamSpec('scenarios', ('modulated_sine', 'steps', 'manual_pushing'), '-', 'scenarios evaluated on every unit and drift '
              'case', item=str, choices=STUDY_SCENARIOS),
    ParamSpec('duration', 0.0, 's', 'simulated time of each evaluation scenario (0: one pass '
              'of the scenario)', low=0.0, high=3600.0),
    ParamSpec('drift_kinds', DRIFT_KINDS, '-', 'drifts, one case per kind and level: parameter '
              'groups changed between calibration and use (kinematic, the parameters of l_DE(q) '
              '(3): a_j, b_j, v_j, w_j, b_top, l_cr,j; dynamic, those of (8)-(12) only: C_hj, '
              'eta_j, d_x, d_y, d_alpha; elastic: C_hj; dielectric: epsilon_r,j; levels: '
              'drift_levels), and warming: the DEAs warm up during each use run, moving '
              'epsilon_r,j and C_hj by the plant\'s temperature coefficients (levels: '
              'warming_rises); the unchanged case is always evaluated', item=str,
              choices=DRIFT_KINDS),
    ParamSpec('drift_levels', (0.05, 0.1), '-', 'sizes of the parameter changes: each parameter '
              'of the group is scaled by 1 +- level, the sign drawn per parameter and unit',
              low=0.0, high=0.5),
    ParamSpec('warming_rises', (5.0, 10.0), 'K', 'warming cases: the temperature rise of the '
              'DEAs during a use run, Delta T (t) = rise (1 - e^{-t/tau}) from the calibration\'s '
              'temperature (the plant\'s temperature effect; the calibration run keeps the '
              'plant file\'s own)', low=0.0, high=30.0),
    ParamSpec('warming_time_constant', 5.0, 's', 'warming cases: tau of the rise (short against '
              'a scenario, so that the rise happens within the run)', low=1.0, high=1.0e5),
    ParamSpec('keep_bags', False, '-', 'also write every simulated run as a bag into the unit\'s '
              'folder (about 6 MB each; the evaluation reads the simulation from memory either '
              'way); false: only the calibration run is a bag, deleted once calibrated'),
))


def example_study_yaml() -> str:
    """The text of ``config/study/robustness.yaml``: every setting at its default, commented."""
    return ('# A robustness study: robustness config/study/robustness.yaml --out results/robustness\n'
            + STUDY_PARAMS.to_yaml())


class StudyFileError(ValueError):
    """A study file that cannot run; the message names the file and the key."""


@dataclass(frozen=True)
class StudySpec:
    """A validated study (the values of :data:`STUDY_PARAMS`) and where its plant is."""

    values: dict[str, Value]
    plant_path: Path
    source: str = ''

    def __getitem__(self, key: str) -> Any:
        return self.values[key]

    @property
    def digest(self) -> str:
        """SHA-256 of everything a unit's result depends on: the values and the plant text.
        A stored unit result with another digest belongs to another study."""
        blob = json.dumps({'values': self.values, 'plant': self.plant_path.read_text()},
                          sort_keys=True, default=list)
        return hashlib.sha256(blob.encode()).hexdigest()

    def cases(self) -> list[tuple[str, float]]:
        return drift_cases(self.values)


def drift_cases(values: dict[str, Any]) -> list[tuple[str, float]]:
    """(kind, level) of every drift case of a study, the unchanged case ('none', 0.0) first;
    a warming's level is its rise [K], the other kinds' a fraction."""
    out = [('none', 0.0)]
    for kind in values['drift_kinds']:
        out += [(kind, float(level)) for level in values[level_scale(kind).setting]
                if level > 0.0]
    return out


def case_name(kind: str, level: float) -> str:
    """Folder and table name of a drift case: 'none', 'dynamic_5%', 'warming_10K'."""
    if kind == 'none':
        return 'none'
    return f'{kind}_{level_in_display_units(kind, level):g}{level_scale(kind).unit}'


def level_in_display_units(kind: str, level: float) -> float:
    """A case's level as its tables and figures give it: K for a warming, else percent."""
    return level_scale(kind).display_factor * level


def study_from_values(values: dict[str, Any], source: str = 'values') -> StudySpec:
    """A :class:`StudySpec` from a mapping of study settings (defaults for missing keys)."""
    try:
        vals = STUDY_PARAMS.validate(values)
    except ParameterError as exc:
        raise StudyFileError(f'{source}: {exc}') from None
    if vals['calibration'] == 'shared' and vals['calibration_dir']:
        cal = Path(str(vals['calibration_dir']))
        if not cal.is_dir():
            raise StudyFileError(f"{source}: parameter 'calibration_dir': {cal} is not a folder")
        vals['calibration_dir'] = str(cal.resolve())
    if vals['calibration'] == 'per_unit' and vals['calibration_dir']:
        raise StudyFileError(f"{source}: parameter 'calibration_dir' is only used with "
                             "calibration: shared (per_unit calibrates every unit)")
    try:
        plant = resolve_platform_file(str(vals['plant_file'])).resolve()
    except FileNotFoundError as exc:
        raise StudyFileError(f"{source}: parameter 'plant_file': {exc}") from None
    vals['plant_file'] = str(plant)
    return StudySpec(values=vals, plant_path=plant, source=source)


def load_study(path: str | Path, overrides: dict[str, Any] | None = None) -> StudySpec:
    """Read and check a study file; ``overrides`` replace its values (e.g. ``units``)."""
    path = Path(path)
    try:
        values = STUDY_PARAMS.load_yaml(path, overrides=overrides)
    except ParameterError as exc:
        raise StudyFileError(str(exc)) from None
    return study_from_values(values, source=str(path))
