"""The capacitance_estimator parameter table, its YAML file and the cross-checks of CapacitanceEstimatorConfig."""
from __future__ import annotations

import math

import pytest
import yaml

from tplatform_core.params import ParameterError, node_section
from tplatform_estimation.rls.parameters import (CAPACITANCE_ESTIMATOR_PARAMS, NODE_NAME,
                                                 CapacitanceEstimatorConfig)

CONFIG_FILE = 'config/estimation/capacitance_estimator.yaml'


def test_config_file_validates_against_table(repo_root):
    path = repo_root / CONFIG_FILE
    values = CAPACITANCE_ESTIMATOR_PARAMS.load_yaml(path)
    # the section of the node in any namespace (rcl's /** wildcard)
    raw = yaml.safe_load(path.read_text())[node_section(NODE_NAME)]['ros__parameters']
    # Every parameter is written out (the file documents the whole table) ...
    assert set(raw) == set(CAPACITANCE_ESTIMATOR_PARAMS.names())
    # ... and the file's values make a consistent configuration.
    cfg = CapacitanceEstimatorConfig.from_params(values)
    assert cfg.window_samples == 10
    assert cfg.forgetting_factor == values['forgetting_factor']


def test_every_spec_has_unit_and_doc():
    for spec in CAPACITANCE_ESTIMATOR_PARAMS.specs:
        assert spec.doc and spec.unit, spec.name
        if spec.kind in (int, float):
            assert spec.low is not None and spec.high is not None, spec.name


def test_to_yaml_round_trip(tmp_path):
    text = CAPACITANCE_ESTIMATOR_PARAMS.to_yaml({'forgetting_factor': 0.95})
    path = tmp_path / 'p.yaml'
    path.write_text(text)
    values = CAPACITANCE_ESTIMATOR_PARAMS.load_yaml(path)
    assert values['forgetting_factor'] == 0.95
    assert values['capacitance_range'] == CAPACITANCE_ESTIMATOR_PARAMS['capacitance_range'].default


def test_derived_constants():
    cfg = CapacitanceEstimatorConfig.from_params({})
    # eq. (19): C = tan(pi f_e T_s) / (2 pi f_e theta_2)
    assert cfg.prewarp_gain == pytest.approx(math.tan(math.pi * 0.1) / (2 * math.pi * 1000.0))
    assert cfg.increment_gain == pytest.approx(2 * math.sin(math.pi * 0.1))


@pytest.mark.parametrize('values, key', [
    ({'excitation_frequency': 6000.0}, 'excitation_frequency'),          # above Nyquist at 10 kHz
    ({'capacitance_range': [2e-9, 1e-9]}, 'capacitance_range'),
    ({'resistance_range': [5.0, 5.0]}, 'resistance_range'),
    ({'covariance_floor': 1e10}, 'covariance_floor'),
    ({'initial_covariance': 1e12}, 'initial_covariance'),
    ({'excitation_frequency': 10.0}, 'excitation_frequency'),            # 1000-sample window
    ({'forgetting_factor': 1.5}, 'forgetting_factor'),                   # table range
    ({'no_such_parameter': 1.0}, 'no_such_parameter'),
])
def test_inconsistent_values_are_refused_naming_the_key(values, key):
    with pytest.raises(ParameterError, match=key):
        CapacitanceEstimatorConfig.from_params(values)
