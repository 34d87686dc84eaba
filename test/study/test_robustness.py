"""The robustness study: its file, its draws, resuming, and the same numbers wherever it runs.

The end-to-end runs use the shared calibration and one short scenario, so that a unit takes
seconds; the per-unit calibration is calibrate's own pipeline (tested in test/calibration).
"""
from __future__ import annotations

import json
import os
from pathlib import Path

import pytest

from tplatform_study.runner import SINGLE_THREAD_ENV, run_study
from tplatform_study.spec import (STUDY_PARAMS, StudyFileError, case_name, drift_cases,
                                  example_study_yaml, load_study, study_from_values)
from tplatform_study.store import ResultStore, StoreError
from tplatform_study.units import (DRIFT_GROUPS, case_plant, draw_unit, drift_factors,
                                   read_plant_mapping, scale_plant)
from tplatform_testing import ROOT

NOMINAL = read_plant_mapping((ROOT / 'config/platform/plant_default.yaml').read_text())
SMALL = {'units': 2, 'calibration': 'shared', 'scenarios': ('steps',), 'duration': 2.0,
         'drift_kinds': ('dynamic',), 'drift_levels': (0.05,)}


def _write_study(path: Path, values: dict) -> Path:
    lines = ['/**/robustness:', '  ros__parameters:']
    for k, v in values.items():
        lines.append(f'    {k}: {json.dumps(list(v) if isinstance(v, tuple) else v)}')
    path.write_text('\n'.join(lines) + '\n')
    return path


def test_example_study_file_is_the_declaration():
    assert (ROOT / 'config/study/robustness.yaml').read_text() == example_study_yaml()


@pytest.mark.parametrize('values, key', [
    ({'unit': 3}, "unknown parameter 'unit'"),
    ({'units': 0}, "parameter 'units': below the minimum"),
    ({'scenarios': ['sine']}, "parameter 'scenarios'"),
    ({'drift_kinds': ['thermal']}, "parameter 'drift_kinds'"),
    ({'plant_file': 'no_such_plant.yaml'}, "parameter 'plant_file'"),
    ({'calibration': 'shared', 'calibration_dir': '/no/such/folder'},
     "parameter 'calibration_dir'"),
    ({'calibration_dir': '/tmp'}, 'only used with calibration: shared'),
])
def test_a_bad_study_file_is_refused_naming_file_and_key(tmp_path, values, key):
    path = _write_study(tmp_path / 'study.yaml', values)
    with pytest.raises(StudyFileError) as err:
        load_study(path)
    assert key in str(err.value) and str(path) in str(err.value)


def test_bad_study_file_gives_exit_code_2_and_one_line(tmp_path, capsys):
    from tplatform_study.cli.robustness import main
    path = _write_study(tmp_path / 'study.yaml', {'drift_levels': [0.9]})
    assert main([str(path), '--out', str(tmp_path / 'out')]) == 2
    err = capsys.readouterr().err
    assert "parameter 'drift_levels': above the maximum" in err
    assert not (tmp_path / 'out').exists()


def test_a_unit_is_the_same_whatever_the_number_of_units():
    small = STUDY_PARAMS.validate({'units': 3, 'seed': 7})
    large = STUDY_PARAMS.validate({'units': 300, 'seed': 7})
    assert draw_unit(NOMINAL, small, 2).factors == draw_unit(NOMINAL, large, 2).factors
    assert draw_unit(NOMINAL, small, 1).factors != draw_unit(NOMINAL, small, 2).factors
    other = STUDY_PARAMS.validate({'seed': 8})
    assert draw_unit(NOMINAL, small, 2).factors != draw_unit(NOMINAL, other, 2).factors


def test_spread_scales_each_actuator_and_keeps_other_keys():
    study = STUDY_PARAMS.validate({'spread_geometry': 0.0, 'spread_eta': 0.0,
                                   'spread_l_cr': 0.0, 'spread_C': 0.03})
    unit = draw_unit({**NOMINAL, 'extra_effect': {'on': True}}, study, 0)
    assert set(unit.factors) == {'C_1', 'C_2'}
    for j in (0, 1):
        f = unit.factors[f'C_{j + 1}']
        assert unit.plant['C'][j] == pytest.approx([c * f for c in NOMINAL['C'][j]], rel=1e-15)
    assert unit.plant['a'] == NOMINAL['a'] and unit.plant['extra_effect'] == {'on': True}


@pytest.mark.parametrize('kind', sorted(DRIFT_GROUPS))
def test_a_drift_case_changes_its_group_by_exactly_the_level(kind):
    study = STUDY_PARAMS.validate({})
    factors = drift_factors(NOMINAL, study, 4, kind, 0.05, 1)
    assert factors and all(abs(abs(f - 1.0) - 0.05) < 1e-15 for f in factors.values())
    changed = scale_plant(NOMINAL, factors)
    untouched = set(NOMINAL) - set(DRIFT_GROUPS[kind])
    assert all(changed[k] == NOMINAL[k] for k in untouched)
    assert drift_factors(NOMINAL, study, 4, kind, 0.05, 1) == factors   # seeded
    assert drift_factors(NOMINAL, study, 4, 'none', 0.0, 0) == {}


def test_a_warming_case_warms_the_use_run_by_its_rise_and_changes_no_parameter(tmp_path):
    """A warming of 10 K with tau 2 s: the use run's epsilon_r and C follow the plant's
    temperature coefficients along Delta T (t) = 10 K (1 - e^{-t/2 s}); nothing else moves."""
    import math

    import yaml

    from tplatform_core.model import load_platform
    from tplatform_core.model.platform_params import P_INDEX
    from tplatform_hw_sim.effects import load_plant_effects
    from tplatform_hw_sim.parameters import load_values
    from tplatform_hw_sim.simulator import HardwareSimulator, blocks_for
    study = STUDY_PARAMS.validate({'drift_kinds': ['dynamic', 'warming'],
                                   'drift_levels': [0.05], 'warming_rises': [10.0],
                                   'warming_time_constant': 2.0})
    assert drift_cases(study) == [('none', 0.0), ('dynamic', 0.05), ('warming', 10.0)]
    assert case_name('warming', 10.0) == 'warming_10K'
    assert drift_factors(NOMINAL, study, 3, 'warming', 10.0, 2) == {}
    plant = case_plant(NOMINAL, study, 'warming', 10.0, {})
    assert {k: v for k, v in plant.items() if k != 'plant_effects'} == \
        {k: v for k, v in NOMINAL.items() if k != 'plant_effects'}
    assert case_plant(NOMINAL, study, 'none', 0.0, {}) == NOMINAL
    path = tmp_path / 'warming.yaml'
    path.write_text(yaml.safe_dump(plant))
    effects = load_plant_effects(path)
    nominal = load_plant_effects(ROOT / 'config/platform/plant_default.yaml')
    assert (effects['temperature_rise'], effects['temperature_time_constant']) == (10.0, 2.0)
    assert {k: v for k, v in effects.values.items() if not k.startswith('temperature_')} == \
        {k: v for k, v in nominal.values.items() if not k.startswith('temperature_')}
    values = load_values(None, {'seed': 7, 'scenario': 'steps', 'plant_file': str(path)})
    sim = HardwareSimulator(values, load_platform(path), effects=effects)
    for _ in range(blocks_for(3.0, values)):
        sim.next_block()
    t = sim._z[-1]
    rise = 10.0 * (1.0 - math.exp(-t / 2.0))
    assert 7.5 < rise < 8.0
    eps = load_platform(path).to_array()[P_INDEX['epsilon_r_1']]
    # the block kernel takes the drift at each block start: 1 ms of a 1.1 K/s rise behind
    assert sim.p[P_INDEX['epsilon_r_1']] == pytest.approx(
        eps * (1.0 + effects['permittivity_temperature_coefficient'] * rise), rel=1e-5)
    assert sim.p[P_INDEX['epsilon_r_1']] != pytest.approx(eps, rel=1e-3)
    # on the ideal plant (no plant_effects section) the warming is its only effect
    ideal = read_plant_mapping((ROOT / 'config/platform/plant_ideal.yaml').read_text())
    assert 'plant_effects' not in ideal
    path = tmp_path / 'ideal_warming.yaml'
    path.write_text(yaml.safe_dump(case_plant(ideal, study, 'warming', 10.0, {})))
    on = [k for k, v in load_plant_effects(path).values.items() if k.endswith('_enabled') and v]
    assert on == ['temperature_enabled']


def test_an_output_folder_of_another_study_is_refused(tmp_path):
    ResultStore(tmp_path, study_from_values(SMALL)).open()
    with pytest.raises(StoreError, match='another study'):
        ResultStore(tmp_path, study_from_values({**SMALL, 'seed': 2})).open()


def _numbers(out: Path) -> list[dict]:
    """Each unit's result without its timings (the only part that may differ)."""
    results = ResultStore(out, study_from_values(SMALL)).results()
    for r in results:
        r.pop('timing')
    return sorted(results, key=lambda r: r['unit'])


@pytest.fixture(scope='module')
def serial_study(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp('serial')
    status = run_study(study_from_values(SMALL), str(out), workers=1, progress=False,
                       log=lambda _: None)
    assert status.ran == 2 and not status.failed
    return out


def test_a_small_study_writes_each_unit_and_every_estimator(serial_study):
    results = _numbers(serial_study)
    assert [r['unit'] for r in results] == [0, 1]
    for r in results:
        assert 'error' not in r
        assert [c['case'] for c in r['cases']] == ['none', 'dynamic_5%']
        for case in r['cases']:
            assert {e['estimator'] for e in case['errors']} == {'Model', 'EKF3', 'EKF2'}
            assert all(e['scenario'] == 'steps' and e['frames'] > 200 and e['alpha_deg'] > 0
                       for e in case['errors'])
        assert (serial_study / 'units' / f"u{r['unit']:05d}" / 'plant.yaml').is_file()
        assert not (serial_study / 'units' / f"u{r['unit']:05d}" / 'bags').exists() or \
            not any((serial_study / 'units' / f"u{r['unit']:05d}" / 'bags').rglob('*.mcap'))


def test_a_stopped_study_resumes_with_the_units_not_done(serial_study, tmp_path):
    out = tmp_path / 'resumed'
    spec = study_from_values(SMALL)
    store = ResultStore(out, spec)
    store.open()
    store.save(json.loads((serial_study / 'units/u00000/result.json').read_text()))
    failed = json.loads((serial_study / 'units/u00001/result.json').read_text())
    failed = {'unit': 1, 'digest': failed['digest'], 'error': 'Traceback: killed'}
    store.save(failed)
    status = run_study(spec, str(out), workers=1, progress=False, log=lambda _: None)
    assert (status.resumed, status.ran) == (1, 1)
    assert _numbers(out) == _numbers(serial_study)


def test_all_cores_and_a_two_worker_dask_cluster_give_the_serial_numbers(serial_study, tmp_path,
                                                                         monkeypatch):
    local = tmp_path / 'local'
    status = run_study(study_from_values(SMALL), str(local), workers=2, progress=False,
                       log=lambda _: None)
    assert status.ran == 2 and not status.failed
    assert _numbers(local) == _numbers(serial_study)

    from distributed import LocalCluster
    for key, value in SINGLE_THREAD_ENV.items():
        monkeypatch.setenv(key, value)
    cluster_out = tmp_path / 'cluster'
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                      host='127.0.0.1', dashboard_address=None) as cluster:
        status = run_study(study_from_values(SMALL), str(cluster_out),
                           scheduler=cluster.scheduler_address, progress=False,
                           log=lambda _: None)
        assert status.ran == 2 and not status.failed
    assert _numbers(cluster_out) == _numbers(serial_study)


def test_keep_bags_writes_each_run_as_the_bag_evaluated(tmp_path):
    from tplatform_estimation.evaluation.recording import load_recording
    values = {**SMALL, 'units': 1, 'drift_kinds': (), 'duration': 1.0, 'keep_bags': True}
    status = run_study(study_from_values(values), str(tmp_path), workers=1, progress=False,
                       log=lambda _: None)
    assert status.ran == 1 and not status.failed
    rec = load_recording(tmp_path / 'units/u00000/bags/none/steps')
    assert rec.name == 'steps' and 0.99 < rec.duration < 1.01


def test_report_writes_tables_and_figures(serial_study, tmp_path):
    from tplatform_study.cli.robustness import main
    out = tmp_path / 'report'
    out.mkdir()
    for f in ('study.yaml', 'study.sha256'):
        (out / f).write_bytes((serial_study / f).read_bytes())
    (out / 'units').symlink_to(serial_study / 'units')
    assert main(['--report-only', '--out', str(out)]) == 0
    md = (out / 'robustness.md').read_text()
    assert '| none |' in md and '| dynamic_5% |' in md and '| dynamic |' in md
    for png in ('robustness_drift.png', 'robustness_units.png'):
        assert (out / png).read_bytes()[:8] == b'\x89PNG\r\n\x1a\n'
    rows = (out / 'robustness.csv').read_text().splitlines()
    assert len(rows) == 1 + 2 * 3      # header + (none, dynamic_5%) x 3 estimators


def test_filters_their_calibration_refuses_are_breakdowns_and_the_model_is_evaluated(tmp_path):
    import shutil

    import yaml

    from tplatform_study.report import markdown, summary_rows
    cal = tmp_path / 'calibration'
    shutil.copytree(ROOT / 'config' / 'calibration', cal)
    noise_file = cal / 'estimator_noise.yaml'
    doc = yaml.safe_load(noise_file.read_text())
    # Table I's EKF3 at 1 kHz is also the open-loop model's configuration: its noise plays
    # no part there, so the model is still evaluated
    for e in doc['configurations']:
        if (e['model'], e['integrator'], float(e['update_rate'])) in (
                ('EKF2', 'rk4', 1000.0), ('EKF3', 'rosenbrock', 1000.0)):
            e.update(diverged=True, message='needed 25 recoveries with the best noise found')
    noise_file.write_text(yaml.safe_dump(doc, sort_keys=False))
    values = {**SMALL, 'units': 1, 'drift_kinds': (), 'duration': 1.0,
              'calibration_dir': str(cal)}
    out = tmp_path / 'study'
    status = run_study(study_from_values(values), str(out), workers=1, progress=False,
                       log=lambda _: None)
    assert status.ran == 1 and not status.failed
    result = ResultStore(out, study_from_values(values)).results()[0]
    assert sorted(result['refused']) == ['EKF2', 'EKF3']
    assert 'needed 25 recoveries' in result['refused']['EKF2']
    assert {e['estimator'] for e in result['cases'][0]['errors']} == {'Model'}
    rows = {r['estimator']: r for r in summary_rows([result])}
    for label in ('EKF3', 'EKF2'):
        assert rows[label]['breakdown_share'] == 1.0
        assert rows[label]['alpha_median_deg'] == float('inf')
    assert 0.0 < rows['Model']['alpha_median_deg'] < 90.0
    assert 'EKF3 on 1 units, EKF2 on 1 units' in markdown([result], list(rows.values()))


def test_quantiles_of_errors_count_a_diverged_run_as_infinite():
    import math

    import numpy as np

    from tplatform_study.report import _stat
    assert _stat([1.0, 2.0, 3.0, 4.0], 0.5) == np.quantile([1.0, 2.0, 3.0, 4.0], 0.5)
    assert _stat([1.0, 2.0, 3.0, math.nan], 0.5) == 2.5              # between finite runs
    assert _stat([1.0, 2.0, 3.0, math.inf], 0.9) == math.inf       # towards a diverged one
    assert _stat([1.0, 2.0, math.inf, math.inf], 0.9) == math.inf
    assert _stat([1.0, 2.0, 3.0, 4.0, math.inf], 0.75) == 4.0      # exactly on a finite one
    assert math.isnan(_stat([], 0.5))
