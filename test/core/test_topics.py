"""Topic names relative to the node's namespace, and the names that keep two namespaces apart:
the fully qualified topics, a bag's namespace, and the /diagnostics status names and hardware ids."""
from __future__ import annotations

import pytest

from tplatform_core import topics
from tplatform_core.ros.diagnostics import hardware_id, qualified_node_name, status_name


def test_node_topics_are_relative_and_only_diagnostics_is_absolute():
    for name in topics.PLATFORM_TOPICS:
        assert not name.startswith('/') and name.startswith(topics.PLATFORM_PREFIX), name
    assert topics.DIAGNOSTICS == '/diagnostics'


def test_root_namespace_names_are_those_of_the_committed_bags():
    assert topics.ELECTRICAL_TOPIC == '/tplatform/electrical'
    assert [topics.qualified(t) for t in topics.PLATFORM_TOPICS] == [
        '/tplatform/electrical', '/tplatform/applied_voltage', '/tplatform/ground_truth',
        '/tplatform/voltage_command', '/tplatform/actuator_state', '/tplatform/state',
        '/tplatform/pose', '/tplatform/twist']


@pytest.mark.parametrize('namespace', ['robot_a', '/robot_a', '/robot_a/', ' robot_a '])
def test_qualified_puts_relative_names_under_the_namespace(namespace):
    assert topics.normalise_namespace(namespace) == '/robot_a'
    assert topics.qualified(topics.POSE, namespace) == '/robot_a/tplatform/pose'
    assert topics.qualified(topics.DIAGNOSTICS, namespace) == '/diagnostics'


@pytest.mark.parametrize('namespace', [None, '', '/'])
def test_the_root_namespace_has_several_spellings(namespace):
    assert topics.normalise_namespace(namespace) == '/'
    assert topics.qualified(topics.STATE, namespace) == '/tplatform/state'


def test_split_qualified_recognises_platform_topics_only():
    assert topics.split_qualified('/a/b/tplatform/state') == ('/a/b', topics.STATE)
    assert topics.split_qualified('/tplatform/state') == ('/', topics.STATE)
    for other in ('/diagnostics', '/tplatform/state_ekf2', '/x/mytplatform/state', '/rosout'):
        assert topics.split_qualified(other) is None, other


def test_bag_namespace_is_the_one_the_bag_holds():
    root = ['/tplatform/electrical', '/tplatform/ground_truth', '/diagnostics']
    assert topics.bag_namespace(root) == '/'
    robot_a = ['/robot_a/tplatform/electrical', '/robot_a/tplatform/pose', '/diagnostics']
    assert topics.bag_namespace(robot_a) == '/robot_a'
    assert topics.bag_namespace(['/diagnostics']) == '/'          # none: the root's names
    assert topics.bag_namespace(robot_a, 'robot_b') == '/robot_b'  # chosen: the caller checks
    with pytest.raises(topics.NamespaceError, match='/robot_a, /robot_b'):
        topics.bag_namespace(robot_a + ['/robot_b/tplatform/electrical'])
    both = robot_a + ['/robot_b/tplatform/electrical']
    assert topics.bag_namespace(both, '/robot_b') == '/robot_b'
    assert topics.bag_namespaces(both, topics.POSE) == ['/robot_a']


def test_status_names_and_hardware_ids_carry_the_namespace():
    # the root namespace keeps diagnostic_updater's '<node name>: <task>'
    assert status_name('/', 'pose_estimator', 'filter') == 'pose_estimator: filter'
    assert hardware_id('/', 'tplatform/dea1') == 'tplatform/dea1'
    assert status_name('/robot_a', 'pose_estimator', 'filter') == 'robot_a/pose_estimator: filter'
    assert status_name('/a/b', 'x', 'y') == 'a/b/x: y'
    assert hardware_id('/robot_a', 'tplatform') == 'robot_a/tplatform'
    assert qualified_node_name('robot_b/', 'recorder') == 'robot_b/recorder'
