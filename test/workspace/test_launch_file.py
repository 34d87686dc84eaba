"""The demo starts its processes from the same YAML launch file that ros2 launch runs."""
from __future__ import annotations

import pytest

from tplatform_estimation.launch_yaml import LaunchError, find_package_share, load_launch


def installed_launch():
    return find_package_share('tplatform_estimation') / 'launch' / 'self_sensing.launch.yaml'


def test_launch_file_is_installed_and_starts_the_whole_system():
    desc = load_launch(installed_launch())
    assert [(n.package, n.executable) for n in desc.nodes] == [
        ('tplatform_hw_sim', 'amplifier_sim'), ('tplatform_estimation', 'capacitance_estimator'),
        ('tplatform_estimation', 'pose_estimator'), ('tplatform_estimation', 'recorder')]
    for node in desc.nodes:          # each node's parameter file from its own package's share
        for path in node.params_files:
            assert path.startswith(str(find_package_share(node.package)) + '/config/'), path


def test_arguments_and_substitutions_resolve():
    desc = load_launch(installed_launch(), {'scenario': 'steps', 'bag': '/tmp/x', 'model': 'EKF3'})
    sim = desc.nodes[0]
    args = sim.ros_arguments()
    assert args[:3] == ['--ros-args', '-r', '__node:=amplifier_sim']
    assert '-p' in args and 'scenario:=steps' in args
    assert ('model', 'EKF3') in desc.nodes[2].params
    assert ('output', '/tmp/x') in desc.nodes[3].params


def test_unsupported_content_is_an_error_not_ignored(tmp_path):
    bad = tmp_path / 'bad.launch.yaml'
    bad.write_text('launch:\n- include: {file: x}\n')
    with pytest.raises(LaunchError, match='unsupported launch action'):
        load_launch(bad)
    bad.write_text('launch:\n- node: {pkg: a, exec: b, param: [{name: x, value: $(command ls)}]}\n')
    with pytest.raises(LaunchError, match='unsupported substitution'):
        load_launch(bad)
    with pytest.raises(LaunchError, match='unknown launch arguments'):
        load_launch(installed_launch(), {'no_such_arg': '1'})
