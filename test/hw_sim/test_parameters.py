"""The amplifier_sim parameter file is the table's (generated, up to date) and every value is sourced."""
from __future__ import annotations

from pathlib import Path

import pytest

from tplatform_core.params import ParameterError
from tplatform_hw_sim.parameters import AMPLIFIER_SIM_PARAMS, default_yaml, load_values

ROOT = Path(__file__).resolve().parents[2]
YAML = ROOT / 'config' / 'hw_sim' / 'amplifier_sim.yaml'


def test_config_file_is_generated_from_the_table():
    assert YAML.read_text() == default_yaml(), (
        'regenerate: python -m tplatform_hw_sim.parameters --write config/hw_sim/amplifier_sim.yaml')
    assert load_values(YAML) == AMPLIFIER_SIM_PARAMS.defaults()


def test_every_parameter_says_what_it_is_and_why():
    for spec in AMPLIFIER_SIM_PARAMS.specs:
        assert len(spec.doc) > 30, spec.name
        assert spec.unit, spec.name


def test_bad_files_name_the_key(tmp_path):
    bad = tmp_path / 'p.yaml'
    bad.write_text('amplifier_sim:\n  ros__parameters:\n    excitation_amplitude: -5.0\n')
    with pytest.raises(ParameterError, match='excitation_amplitude'):
        load_values(bad)
    bad.write_text('amplifier_sim:\n  ros__parameters:\n    scenario: jumping\n')
    with pytest.raises(ParameterError, match='scenario'):
        load_values(bad)
    bad.write_text('amplifier_sim:\n  ros__parameters:\n    excitation_frequency: 4000.0\n'
                   '    sample_period: 0.0002\n')
    with pytest.raises(ParameterError, match='Nyquist'):
        load_values(bad)
