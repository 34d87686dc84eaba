"""One unit of a study, from its draw to its errors, as a plain function of picklable data.

:func:`run_unit` is what a worker runs (in this process, in a process of the local pool or
on a Dask worker): it writes the unit's plant, simulates its calibration run and calibrates
it (``calibration: per_unit``) or takes the shared calibration, then for every drift case
simulates each scenario on the changed plant and evaluates it as ``evaluate`` does
(:func:`tplatform_estimation.evaluation.run.evaluate_bags`). Everything it computes depends
only on the task, so the same unit gives the same numbers wherever it runs.

Noise seeds: the calibration run of unit k uses ``calibration_seed + 1000 k``; scenario s
(position in :data:`~.spec.STUDY_SCENARIOS`) uses ``calibration_seed + 1000 k + 1 + s`` in
every drift case, so that cases differ by their parameters only (common random numbers).

No rclpy.
"""
from __future__ import annotations

import shutil
import time
import traceback
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

from tplatform_study.spec import STUDY_SCENARIOS, case_name, drift_cases
from tplatform_study.units import case_plant, draw_unit, drift_factors, read_plant_mapping

#: Table I's filters, calibrated per unit.
FILTERS = ('EKF3', 'EKF2')
#: Estimators whose errors a unit records (the columns of Table I).
ESTIMATORS = ('Model', *FILTERS)


@dataclass(frozen=True)
class UnitTask:
    """What a worker needs for one unit (plain data: it crosses process boundaries)."""

    study: dict[str, Any]       # validated STUDY_PARAMS values
    plant_text: str             # the nominal plant file's text
    index: int
    folder: str                 # the unit's folder (created if missing)
    digest: str                 # the study's digest, stored with the result


def noise_seed(study: dict[str, Any], index: int, slot: int) -> int:
    """Noise seed of slot ``slot`` (0: calibration run, 1 + s: scenario s) of unit ``index``."""
    return (int(study['calibration_seed']) + 1000 * int(index) + int(slot)) % 2**31


def _write_plant(path: Path, plant: dict[str, Any], note: str) -> Path:
    plant = dict(plant)
    plant['notes'] = note
    plant.pop('provenance', None)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(yaml.safe_dump(plant, sort_keys=False, width=100))
    return path


def _sim_values(plant_path: Path, scenario: str, seed: int, duration: float
                ) -> tuple[dict[str, Any], float]:
    """amplifier_sim values of a scenario on a plant, and its duration [s] (0: one pass)."""
    from tplatform_hw_sim.parameters import load_values  # noqa: PLC0415 - numerics on demand
    from tplatform_hw_sim.scenarios import DURATIONS  # noqa: PLC0415
    values = load_values(None, {'scenario': scenario, 'seed': seed,
                                'plant_file': str(plant_path)})
    return values, (duration if duration > 0.0 else DURATIONS[scenario])


def _simulate_bag(plant_path: Path, scenario: str, seed: int, duration: float,
                  out: Path) -> Path:
    from tplatform_hw_sim.offline import simulate_to_bag  # noqa: PLC0415
    if out.exists():
        shutil.rmtree(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    values, seconds = _sim_values(plant_path, scenario, seed, duration)
    simulate_to_bag(values, out, seconds)
    return out


def _stable_equilibria(plant_path: Path) -> int:
    """Number of stable equilibria at 0 V (2: bistable, as the platform is designed)."""
    from tplatform_core.model.platform_params import load_platform  # noqa: PLC0415
    from tplatform_core.model.statics import find_equilibria  # noqa: PLC0415
    p = load_platform(plant_path).to_array()
    return sum(1 for e in find_equilibria((0.0, 0.0), p) if e.stable)


def _calibrate(task: UnitTask, folder: Path, plant_path: Path, log) -> tuple[Path, float]:
    from tplatform_estimation.calibration.pipeline import (CALIBRATE_PARAMS,  # noqa: PLC0415
                                                           run_pipeline)
    from tplatform_estimation.calibration.tuning import TABLE_TUNING_SET  # noqa: PLC0415
    t0 = time.perf_counter()
    bag = _simulate_bag(plant_path, 'sine', noise_seed(task.study, task.index, 0), 0.0,
                    folder / 'bags' / 'calibration' / 'sine')
    evals = int(task.study['tuning_evals'])
    # a fixed number of tuning passes: no wall-time budget, so no dependence on the machine
    values = CALIBRATE_PARAMS.validate({'tuning_max_evals': evals, 'tuning_min_evals': evals,
                                        'tuning_time_budget': 1e5})
    out = folder / 'calibration'
    # only the configurations the unit is evaluated with (Table I's, tuned as calibrate does)
    run_pipeline(bag, out, values=values, configs=TABLE_TUNING_SET, log=log, progress=False)
    if not task.study['keep_bags']:
        shutil.rmtree(bag)
    return out, time.perf_counter() - t0


def _errors(run) -> list[dict[str, Any]]:
    rows = []
    for bag in run.bags:
        for label, err in bag.errors.items():
            if label not in ESTIMATORS:
                continue
            est = bag.estimates.get(label)
            rows.append({'scenario': bag.recording.name, 'estimator': label,
                         'q_x_mm': err.q_x_mm, 'q_y_mm': err.q_y_mm, 'alpha_deg': err.alpha_deg,
                         'frames': err.samples,
                         'recoveries': len(est.recoveries) if est is not None else 0})
    return rows


def refused_estimators(inputs) -> dict[str, str]:
    """{label: reason} for Table I's estimators that ``inputs`` refuse to run (a configuration
    its calibration marks as diverging)."""
    from tplatform_estimation.evaluation.inputs import (TABLE_ESTIMATORS,  # noqa: PLC0415
                                                        InputsError)
    refused = {}
    for label, spec in TABLE_ESTIMATORS.items():
        try:
            inputs.resolved(spec['model'], spec['integrator'], spec['update_rate'])
        except InputsError as exc:
            refused[label] = str(exc)
    return refused


def run_unit(task: UnitTask) -> dict[str, Any]:
    """Run one unit (see the module docstring); returns its JSON-able result. A failure is
    returned as a result with ``error`` (the traceback), so that a study goes on."""
    folder = Path(task.folder)
    folder.mkdir(parents=True, exist_ok=True)
    log_file = open(folder / 'unit.log', 'w')  # noqa: SIM115 - closed in finally

    def log(text: str) -> None:
        log_file.write(text + '\n')
        log_file.flush()

    result: dict[str, Any] = {'unit': task.index, 'digest': task.digest}
    timing: dict[str, float] = {}
    t_start = time.perf_counter()
    try:
        from tplatform_estimation.evaluation.inputs import load_inputs  # noqa: PLC0415
        from tplatform_estimation.evaluation.run import evaluate_recordings  # noqa: PLC0415
        from tplatform_study.simulation import simulate_recording  # noqa: PLC0415
        study = task.study
        draw = draw_unit(read_plant_mapping(task.plant_text), study, task.index)
        plant_path = _write_plant(folder / 'plant.yaml', draw.plant,
                                  f'unit {task.index} of a robustness study: the nominal '
                                  'plant with the factors of result.json')
        result['spread'] = draw.factors
        result['stable_equilibria_0V'] = _stable_equilibria(plant_path)
        if study['calibration'] == 'per_unit':
            cal_dir, timing['calibrate_s'] = _calibrate(task, folder, plant_path, log)
        else:
            cal_dir = Path(study['calibration_dir']) if study['calibration_dir'] else None
        inputs = load_inputs(cal_dir)
        result['calibration'] = str(inputs.calibration_dir)
        # an estimator that the unit's calibration marks as diverging is refused, as the node
        # and evaluate refuse it; the others (and the open-loop model) are still evaluated
        result['refused'] = refused_estimators(inputs)
        labels = [label for label in FILTERS if label not in result['refused']]
        cases = []
        scenarios = list(study['scenarios'])
        timing['evaluate_s'] = 0.0
        timing['simulate_s'] = 0.0
        for number, (kind, level) in enumerate(drift_cases(study)):
            name = case_name(kind, level)
            factors = drift_factors(draw.plant, study, task.index, kind, level, number)
            plant_file = _write_plant(folder / 'plants' / f'{name}.yaml',
                                      case_plant(draw.plant, study, kind, level, factors),
                                      f'unit {task.index}, drift case {name}')
            t0 = time.perf_counter()
            recs = []
            for s in scenarios:
                seed = noise_seed(study, task.index, 1 + STUDY_SCENARIOS.index(s))
                if study['keep_bags']:
                    _simulate_bag(plant_file, s, seed, float(study['duration']),
                                  folder / 'bags' / name / s)
                recs.append(simulate_recording(
                    *_sim_values(plant_file, s, seed, float(study['duration'])), name=s))
            t1 = time.perf_counter()
            run = evaluate_recordings(recs, inputs, labels=labels, log=log)
            timing['simulate_s'] += t1 - t0
            timing['evaluate_s'] += time.perf_counter() - t1
            cases.append({'case': name, 'kind': kind, 'level': level, 'factors': factors,
                          'errors': _errors(run)})
        result['cases'] = cases
    except Exception:  # noqa: BLE001 - a unit that fails is reported, the study goes on
        result['error'] = traceback.format_exc()
        log(result['error'])
    finally:
        timing['total_s'] = time.perf_counter() - t_start
        result['timing'] = timing
        log_file.close()
    return result

