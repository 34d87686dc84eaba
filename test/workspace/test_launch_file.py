"""The demo starts its processes from the same YAML launch file that ros2 launch runs: the
parser's constructs one by one (with launch_ros's meaning), and the installed
self_sensing.launch.yaml with every combination of its arguments."""
from __future__ import annotations

import itertools
import textwrap

import pytest

from tplatform_estimation.launch_yaml import (LaunchError, evaluate_condition, find_package_share,
                                              load_launch, push_namespace)

SYSTEM = ['amplifier_sim', 'capacitance_estimator', 'pose_estimator', 'recorder']


def installed_launch():
    return find_package_share('tplatform_estimation') / 'launch' / 'self_sensing.launch.yaml'


def _file(tmp_path, text: str, name: str = 'x.launch.yaml'):
    path = tmp_path / name
    path.write_text(textwrap.dedent(text))
    return path


# --------------------------------------------------------------------------- the installed file

def test_launch_file_is_installed_and_starts_the_whole_system():
    from tplatform_estimation.nodes import held_nodes
    from tplatform_estimation.nodes.pose_estimator import NODE_NAME as POSE_NODE
    from tplatform_estimation.rls.parameters import NODE_NAME as RLS_NODE

    desc = load_launch(installed_launch())
    # record is off by default; the RLS and the EKF in one process (composed:=true)
    assert [(n.package, n.executable) for n in desc.nodes] == [
        ('tplatform_hw_sim', 'amplifier_sim'), ('tplatform_estimation', 'self_sensing')]
    assert held_nodes('self_sensing') == (RLS_NODE, POSE_NODE)   # the order it builds them
    assert held_nodes('amplifier_sim') == ('amplifier_sim',)
    for node in desc.nodes:          # each node's parameter file from its own package's share
        assert node.namespace is None
        for path in node.params_files:
            assert path.startswith(str(find_package_share(node.package)) + '/config/'), path


def test_arguments_and_substitutions_resolve():
    desc = load_launch(installed_launch(), {'scenario': 'steps', 'bag': '/tmp/x', 'model': 'EKF3',
                                            'record': 'true', 'seed': '4', 'composed': 'false'})
    sim = desc.node('amplifier_sim')
    args = sim.ros_arguments()
    assert args[:3] == ['--ros-args', '-r', '__node:=amplifier_sim']
    assert '-p' in args and 'scenario:=steps' in args and 'seed:=4' in args
    # a lifecycle node: the launch file configures and activates it at start-up
    assert sim.param('autostart') == 'true' and 'autostart:=true' in args
    assert desc.node('pose_estimator').param('model') == 'EKF3'
    assert desc.node('recorder').param('output') == '/tmp/x'


@pytest.mark.parametrize('sim, record, namespace', list(itertools.product(
    ['true', 'false'], ['true', 'false'], ['', 'robot_a', '/robot_b/'])))
def test_every_argument_combination_gives_its_node_set(sim, record, namespace):
    desc = load_launch(installed_launch(), {'sim': sim, 'record': record, 'namespace': namespace,
                                            'use_sim_time': 'true', 'integrator': 'rk45',
                                            'composed': 'false'})
    want = [n for n in SYSTEM if (n != 'amplifier_sim' or sim == 'true')
            and (n != 'recorder' or record == 'true')]
    assert [n.executable for n in desc.nodes] == want
    ns = {'': None, 'robot_a': '/robot_a', '/robot_b/': '/robot_b'}[namespace]
    for node in desc.nodes:
        assert node.namespace == ns, node
        assert node.param('use_sim_time') == 'true', node        # every node
        args = node.ros_arguments()
        assert (f'__ns:={ns}' in args) == (ns is not None)
        assert 'use_sim_time:=true' in args
    assert desc.node('pose_estimator').param('integrator') == 'rk45'


@pytest.mark.parametrize('namespace', ['', 'robot_a'])
def test_control_starts_the_controller_and_the_driver_follows_it(namespace):
    desc = load_launch(installed_launch(), {'control': 'true', 'scenario': 'steps',
                                            'profile': 'sine', 'namespace': namespace,
                                            'composed': 'false'})
    assert [n.executable for n in desc.nodes] == [
        'amplifier_sim', 'capacitance_estimator', 'pose_estimator', 'pose_controller',
        'reference_publisher']
    assert desc.node('amplifier_sim').param('scenario') == 'external'
    assert desc.node('reference_publisher').param('profile') == 'sine'
    for name in ('pose_controller', 'reference_publisher'):
        node = desc.node(name)
        assert list(node.params_files) == [str(find_package_share('tplatform_control') / 'config' /
                                         'control' / f'{name}.yaml')]
        assert node.namespace == ({'': None}.get(namespace, f'/{namespace}'))
    desc = load_launch(installed_launch(), {'control': 'true', 'sim': 'false'})
    assert [n.executable for n in desc.nodes] == [
        'self_sensing', 'pose_controller', 'reference_publisher']


@pytest.mark.parametrize('namespace', ['', 'robot_a'])
def test_composed_runs_the_estimators_in_one_process_with_their_own_parameters(namespace):
    desc = load_launch(installed_launch(), {'composed': 'true', 'model': 'EKF3',
                                            'integrator': 'rk45', 'namespace': namespace,
                                            'use_sim_time': 'true'})
    assert [n.executable for n in desc.nodes] == ['amplifier_sim', 'self_sensing']
    node = desc.node('self_sensing')
    # no node name: a __node remap would rename both nodes of the process
    assert node.name is None
    share = find_package_share('tplatform_estimation') / 'config' / 'estimation'
    assert list(node.params_files) == [str(share / 'capacitance_estimator.yaml'),
                                       str(share / 'pose_estimator.yaml')]
    args = node.ros_arguments()
    # the estimator's own arguments carry its node name; use_sim_time goes to both
    assert 'pose_estimator:model:=EKF3' in args and 'pose_estimator:integrator:=rk45' in args
    assert 'use_sim_time:=true' in args
    assert node.namespace == ({'': None}.get(namespace, f'/{namespace}'))


def test_defaults_users_expect():
    desc = load_launch(installed_launch(), {'record': 'true'})
    assert desc.values['sim'] == 'true' and desc.values['namespace'] == ''
    assert desc.values['use_sim_time'] == 'false' and desc.values['integrator'] == 'auto'
    assert desc.values['composed'] == 'true'
    recorder = desc.node('recorder')
    # no bag given: the recorder names a new one itself; '' reaches rcl as a YAML empty string
    assert recorder.param('output') == '' and "output:=''" in recorder.ros_arguments()
    assert recorder.param('output_prefix') == 'bags/self_sensing'
    assert all(n.param('use_sim_time') == 'false' for n in desc.nodes)


def test_a_condition_that_is_not_a_boolean_is_an_error():
    with pytest.raises(LaunchError, match="'yes' is neither true nor false"):
        load_launch(installed_launch(), {'sim': 'yes'})


def test_unsupported_content_is_an_error_not_ignored(tmp_path):
    cases = {
        'launch:\n- include: {file: x}\n': 'unsupported launch action',
        'launch:\n- node: {pkg: a, exec: b, param: [{name: x, value: $(command ls)}]}\n':
            'unsupported substitution',
        'launch:\n- node: {pkg: a, exec: b, param: [{name: x, value: $(eval 1 + 1)}]}\n':
            r'unsupported substitution \$\(eval',
        'launch:\n- node: {pkg: a, exec: b, respawn: "true"}\n': r"unsupported node keys \['respawn'\]",
        'launch:\n- group: {forwarding: "false", children: []}\n': r"unsupported group keys \['forwarding'\]",
        'launch:\n- group: {children: [{arg: {name: x, default: "1"}}]}\n': 'top level only',
        'launch:\n- group: {scoped: "true"}\n': 'group without children',
        'launch:\n- push-ros-namespace: {}\n': 'push-ros-namespace without a namespace',
        'launch:\n- node: {pkg: a, exec: b, if: true}\n': "'if' must be text",
        'launch:\n- node: {pkg: a, exec: b, if: "1", unless: "0"}\n': 'cannot be used together',
        'launch:\n- node: {pkg: a, exec: b, param: [{name: x}]}\n': 'a param is',
        'launch:\n- arg: {name: x, choices: [a]}\n': r"unsupported arg keys \['choices'\]",
    }
    for text, match in cases.items():
        with pytest.raises(LaunchError, match=match):
            load_launch(_file(tmp_path, text))
    with pytest.raises(LaunchError, match='unknown launch arguments'):
        load_launch(installed_launch(), {'no_such_arg': '1'})


# --------------------------------------------------------------------------- constructs

@pytest.mark.parametrize('text, value', [('true', True), ('True', True), ('1', True),
                                         ('false', False), ('FALSE', False), ('0', False)])
def test_conditions_evaluate_as_launch_does(text, value):
    assert evaluate_condition(text) is value


def test_if_and_unless_select_actions(tmp_path):
    path = _file(tmp_path, '''\
        launch:
        - arg: {name: enabled, default: "true"}
        - node: {pkg: p, exec: a, if: $(var enabled)}
        - node: {pkg: p, exec: b, unless: $(var enabled)}
        - group:
            if: $(var enabled)
            children:
            - node: {pkg: p, exec: c}
        - push-ros-namespace: {namespace: skipped, unless: $(var enabled)}
        - node: {pkg: p, exec: d}
        ''')
    assert [(n.executable, n.namespace) for n in load_launch(path).nodes] == [
        ('a', None), ('c', None), ('d', None)]
    assert [(n.executable, n.namespace) for n in load_launch(path, {'enabled': '0'}).nodes] == [
        ('b', None), ('d', '/skipped')]


@pytest.mark.parametrize('current, pushed, result', [
    ('', '', ''), ('', 'a', '/a'), ('', '/a', '/a'), ('/a', 'b', '/a/b'), ('/a', '/b', '/b'),
    ('/a', 'b/', '/a/b'), ('/a', '', '/a')])
def test_push_namespace_as_launch_ros(current, pushed, result):
    assert push_namespace(current, pushed) == result


def test_groups_scope_pushed_namespaces(tmp_path):
    path = _file(tmp_path, '''\
        launch:
        - arg: {name: ns, default: robot_a}
        - group:
            children:
            - push-ros-namespace: {namespace: $(var ns)}
            - node: {pkg: p, exec: a}
            - node: {pkg: p, exec: b, namespace: arm}
            - node: {pkg: p, exec: c, namespace: /absolute}
            - group:
              - push-ros-namespace: {namespace: inner}
              - node: {pkg: p, exec: d}
            - node: {pkg: p, exec: e}
        - node: {pkg: p, exec: f}
        - group:
            scoped: false
            children:
            - push-ros-namespace: {namespace: kept}
        - node: {pkg: p, exec: g}
        ''')
    got = [(n.executable, n.namespace) for n in load_launch(path).nodes]
    assert got == [('a', '/robot_a'), ('b', '/robot_a/arm'), ('c', '/absolute'),
                   ('d', '/robot_a/inner'), ('e', '/robot_a'), ('f', None), ('g', '/kept')]
    got = [(n.executable, n.namespace) for n in load_launch(path, {'ns': ''}).nodes]
    assert got[:2] == [('a', None), ('b', '/arm')]


def test_empty_parameter_values_reach_rcl_as_empty_strings(tmp_path):
    path = _file(tmp_path, '''\
        launch:
        - arg: {name: out, default: ""}
        - node:
            pkg: p
            exec: a
            param: [{name: output, value: $(var out)}, {name: n, value: "3"}]
        ''')
    args = load_launch(path).nodes[0].ros_arguments()
    assert args[-4:] == ['-p', "output:=''", '-p', 'n:=3']
