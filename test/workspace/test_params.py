"""The parameter declarations: validation names the key and the range, files load the same
way everywhere, and a node rejects a bad run-time update while keeping its old value."""
from __future__ import annotations

import pytest
from rclpy.parameter import Parameter

from tplatform_core.params import ParameterError, ParamSpec, ParamTable

TABLE = ParamTable('demo_node', (
    ParamSpec('gain', 0.5, '-', 'A gain', low=0.0, high=1.0),
    ParamSpec('rate', 1000.0, 'Hz', 'Update rate', low=1.0, high=1e5),
    ParamSpec('count', 10, '-', 'Block length', low=1, high=1000),
    ParamSpec('mode', 'EKF2', '-', 'Model', choices=('EKF2', 'EKF3')),
    ParamSpec('S_h', (1e-8, 1e-8), 'm^2', 'Measurement noise', low=0.0, length=2),
    ParamSpec('topics', ('/a',), '-', 'Topics', item=str),
    ParamSpec('enabled', True, '-', 'On/off'),
))


@pytest.mark.parametrize('key, value, why', [
    ('gain', 1.5, 'above the maximum'), ('gain', float('nan'), 'not finite'),
    ('gain', 'x', 'not a number'), ('count', 2.5, 'not an integer'), ('mode', 'EKF4', 'not an allowed'),
    ('S_h', [1.0], 'exactly 2'), ('S_h', [1.0, -1.0], 'below the minimum'), ('enabled', 1, 'boolean'),
    ('topics', [1], 'strings'),
])
def test_bad_values_name_key_and_range(key, value, why):
    with pytest.raises(ParameterError) as exc:
        TABLE.validate({key: value})
    assert f"'{key}'" in str(exc.value) and why in str(exc.value) and 'allowed' in str(exc.value)


def test_unknown_key_and_whole_numbers_for_floats():
    with pytest.raises(ParameterError, match="unknown parameter 'gian'"):
        TABLE.validate({'gian': 0.1})
    assert TABLE.validate({'rate': 500})['rate'] == 500.0 and isinstance(TABLE.validate({'rate': 500})['rate'], float)


def test_yaml_template_round_trips(tmp_path):
    path = tmp_path / 'p.yaml'
    path.write_text(TABLE.to_yaml({'gain': 0.25, 'mode': 'EKF3'}))
    text = path.read_text()
    assert '# Update rate [Hz]' in text and 'allowed: [1, 100000]' in text
    assert TABLE.load_yaml(path) == {**TABLE.defaults(), 'gain': 0.25, 'mode': 'EKF3'}
    path.write_text('demo_node:\n  ros__parameters:\n    gain: 7\n')
    with pytest.raises(ParameterError, match=f"'gain'.*in {path}"):
        TABLE.load_yaml(path)
    path.write_text('demo_node: {}\n')
    with pytest.raises(ParameterError, match='ros__parameters'):
        TABLE.load_yaml(path)


def test_files_name_the_node_in_any_namespace(tmp_path):
    """rcl applies a plain 'demo_node:' section to /demo_node only: a node started with
    -r __ns:=/robot_a would run its defaults. The files written here use '/**/demo_node',
    and the offline reader takes the sections rcl applies to the node."""
    assert TABLE.to_yaml().startswith('/**/demo_node:\n  ros__parameters:\n')
    path = tmp_path / 'p.yaml'
    path.write_text('/**:\n  ros__parameters:\n    gain: 0.1\n    count: 3\n'
                    '/**/demo_node:\n  ros__parameters:\n    gain: 0.2\n'
                    'other_node:\n  ros__parameters:\n    count: 5\n')
    assert TABLE.load_yaml(path) == {**TABLE.defaults(), 'gain': 0.2, 'count': 3}


def test_node_rejects_bad_update_and_keeps_running(rclpy_context):
    rclpy = rclpy_context
    from tplatform_core.ros.parameters import DeclaredParameters

    node = rclpy.create_node('demo_node', parameter_overrides=[Parameter('rate', value=400)])
    changes = []
    try:
        params = DeclaredParameters(node, TABLE, on_change=changes.append)
        assert params['rate'] == 400.0
        bad = node.set_parameters([Parameter('gain', value=3.0)])[0]   # rclpy's range check
        assert not bad.successful and 'gain' in bad.reason and 'range' in bad.reason
        bad = node.set_parameters([Parameter('mode', value='EKF9')])[0]   # the table's check
        assert not bad.successful and "'mode'" in bad.reason and "'EKF2', 'EKF3'" in bad.reason
        bad = node.set_parameters([Parameter('S_h', value=[1.0, -2.0])])[0]
        assert not bad.successful and "'S_h'" in bad.reason and 'below the minimum' in bad.reason
        assert params['gain'] == 0.5 and node.get_parameter('gain').value == 0.5 and changes == []
        assert params['mode'] == 'EKF2' and params['S_h'] == (1e-8, 1e-8)
        ok = node.set_parameters([Parameter('gain', value=1)])[0]
        assert ok.successful and params['gain'] == 1.0 and changes == [{'gain': 1.0}]
        desc = node.describe_parameter('rate')
        assert desc.floating_point_range[0].to_value == 1e5 and '[Hz]' in desc.description
    finally:
        node.destroy_node()


def test_bad_start_value_refuses_to_start(rclpy_context):
    rclpy = rclpy_context
    from tplatform_core.ros.parameters import DeclaredParameters
    node = rclpy.create_node('demo_node', parameter_overrides=[Parameter('mode', value='EKF9')])
    try:
        with pytest.raises(ParameterError, match="'mode'"):
            DeclaredParameters(node, TABLE)
    finally:
        node.destroy_node()
