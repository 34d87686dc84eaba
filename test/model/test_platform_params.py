"""The platform YAML loader: layout, p-vector, round trips, and a clear error for each kind of bad file."""
import math
from pathlib import Path

import numpy as np
import pytest
import yaml

from tplatform_core.model import P_INDEX, P_NAMES, P_SIZE, PlatformParams, PlatformParamsError, load_platform
from tplatform_core.model.platform_params import PAIR_KEYS, SCALAR_KEYS

APPENDIX = Path(__file__).resolve().parents[2] / 'config' / 'platform' / 'paper_appendix.yaml'


def test_both_committed_files_load(appendix, plant):
    assert appendix.l_cr == (2.74e-3, 2.05e-3)
    assert appendix.C[0] == (380.43e3, 84.16e3, -51.70e3)     # C_11, C_21, C_31 of actuator 1
    assert appendix.C[1] == (248.08e3, 111.03e3, -24.89e3)
    assert appendix.l_b == pytest.approx(53.32e-3)
    assert 'plant' in plant.notes and 'l_cr_1' in plant.provenance


def test_p_vector_layout(appendix):
    p = appendix.to_array()
    assert p.dtype == np.float64 and p.shape == (P_SIZE,) == (43,)
    assert P_NAMES[:4] == ('a_1', 'a_2', 'b_1', 'b_2')
    assert p[P_INDEX['l_cr_1']] == 2.74e-3 and p[P_INDEX['l_cr_2']] == 2.05e-3
    assert p[P_INDEX['C_31']] == -51.70e3 and p[P_INDEX['C_12']] == 248.08e3
    assert p[P_INDEX['tau_y']] == -13.37 and P_INDEX['tau_y'] == P_SIZE - 1
    again = PlatformParams.from_array(p)
    assert again.to_array().tolist() == p.tolist()


def test_yaml_round_trip(plant, tmp_path):
    path = tmp_path / 'copy.yaml'
    path.write_text(plant.to_yaml())
    assert load_platform(path) == plant


def test_mirrored_swaps_actuators(plant):
    m = plant.mirrored()
    assert m.l_cr == plant.l_cr[::-1] and m.C == plant.C[::-1]
    assert m.mirrored() == plant


def _write(tmp_path, doc):
    path = tmp_path / 'bad.yaml'
    path.write_text(doc if isinstance(doc, str) else yaml.safe_dump(doc))
    return path


def _base():
    return yaml.safe_load(APPENDIX.read_text())


@pytest.mark.parametrize('key', list(PAIR_KEYS) + ['C'] + list(SCALAR_KEYS))
def test_missing_key_is_named(tmp_path, key):
    doc = _base()
    del doc[key]
    with pytest.raises(PlatformParamsError, match=f"missing key '{key}'"):
        load_platform(_write(tmp_path, doc))


def test_unknown_key_is_named(tmp_path):
    doc = _base()
    doc['l_crr'] = [1e-3, 1e-3]
    with pytest.raises(PlatformParamsError, match="unknown key 'l_crr'"):
        load_platform(_write(tmp_path, doc))


@pytest.mark.parametrize('key, value, why', [
    ('l_cr', [1e-3], 'list of 2 numbers'),
    ('eta', 5.0, 'list of 2 numbers'),
    ('a', [1e-3, 2e-3, 3e-3], 'list of 2 numbers'),
    ('C', [[1.0, 2.0, 3.0]], '2 rows'),
    ('C', [[1.0, 2.0], [1.0, 2.0]], '2 rows'),
    ('E', [1.0, 2.0], 'not a number'),
])
def test_wrong_shape_is_named(tmp_path, key, value, why):
    doc = _base()
    doc[key] = value
    with pytest.raises(PlatformParamsError, match=f"key '{key}.*{why}"):
        load_platform(_write(tmp_path, doc))


@pytest.mark.parametrize('key, value, named, why', [
    ('E', 0.0, 'E', 'must be positive'),
    ('l_b', -0.05, 'l_b', 'must be positive'),
    ('m_H', 0.0, 'm_H', 'must be positive'),
    ('L_3', [5e-5, 0.0], r'L_3\[1\]', 'must be positive'),
    ('R_o', [-1e-3, 1e-3], r'R_o\[0\]', 'must be positive'),
    ('l_cr', [-1e-3, 1e-3], r'l_cr\[0\]', 'must not be negative'),
    ('d_y', -1.0, 'd_y', 'must not be negative'),
    ('eta', [1.0, -1.0], r'eta\[1\]', 'must not be negative'),
    ('C', [[0.0, 1.0, 1.0], [1.0, 1.0, 1.0]], r'C\[0\]\[0\]', 'must be positive'),
    ('alpha_e', [0.5, 1.5], r'alpha_e\[1\]', 'at most 1'),
    ('R_i', [2e-3, 0.0], r'R_o\[0\]', 'must exceed R_i'),
])
def test_non_physical_value_is_named(tmp_path, key, value, named, why):
    doc = _base()
    doc[key] = value
    with pytest.raises(PlatformParamsError, match=f"key '{named}'.*{why}"):
        load_platform(_write(tmp_path, doc))


def test_non_numbers_are_named(tmp_path):
    text = APPENDIX.read_text().replace('E: 210.0e+9', 'E: 210.0e9')   # YAML 1.1 reads text
    with pytest.raises(PlatformParamsError, match=r"key 'E': not a number; YAML reads 1.5e3 as text"):
        load_platform(_write(tmp_path, text))
    doc = _base()
    doc['g'] = True
    with pytest.raises(PlatformParamsError, match="key 'g': not a number"):
        load_platform(_write(tmp_path, doc))
    doc = _base()
    doc['tau_y'] = math.nan
    with pytest.raises(PlatformParamsError, match="key 'tau_y': not finite"):
        load_platform(_write(tmp_path, doc))
    doc = _base()
    doc['notes'] = ['not', 'text']
    with pytest.raises(PlatformParamsError, match="key 'notes': must be free text"):
        load_platform(_write(tmp_path, doc))


def test_unusable_files(tmp_path):
    with pytest.raises(PlatformParamsError, match='cannot read platform file'):
        load_platform(tmp_path / 'absent.yaml')
    with pytest.raises(PlatformParamsError, match='is empty'):
        load_platform(_write(tmp_path, ''))
    with pytest.raises(PlatformParamsError, match='not valid YAML'):
        load_platform(_write(tmp_path, 'a: [1, 2\n'))
    with pytest.raises(PlatformParamsError, match='top level must be a mapping'):
        load_platform(_write(tmp_path, '- 1\n- 2\n'))


def test_constructor_and_replace_validate(appendix):
    with pytest.raises(PlatformParamsError, match="key 'b_top': must be positive"):
        appendix.replace(b_top=0.0)
    with pytest.raises(PlatformParamsError, match='p-vector must have shape'):
        PlatformParams.from_array(np.zeros(5))
