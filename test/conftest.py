"""Shared fixtures: the repository root, a DDS environment confined to this host,
and subprocess helpers for nodes started as separate processes."""
from __future__ import annotations

import os
from collections.abc import Iterator
from contextlib import ExitStack
from pathlib import Path

import pytest

from domain_lease import leased_domain
from tplatform_testing import ROOT, NodeProcess, installed_executable, spin_until  # noqa: F401

# Tests never let DDS leave the host, and keep to a domain of their own: ./tplatform test
# leases one (tools/domain_lease.py); a bare pytest run leases its own here, the same way,
# held until pytest ends. A ROS_DOMAIN_ID set by the caller is used as given.
_SESSION_DOMAIN = ExitStack()
_DOMAIN_LEASED = 'ROS_DOMAIN_ID' not in os.environ
os.environ.setdefault('ROS_AUTOMATIC_DISCOVERY_RANGE', 'LOCALHOST')
if _DOMAIN_LEASED:
    os.environ['ROS_DOMAIN_ID'] = str(_SESSION_DOMAIN.enter_context(leased_domain()))
os.environ.setdefault('MPLBACKEND', 'Agg')


def pytest_report_header(config) -> str:
    how = 'leased by this pytest with domain_coordinator' if _DOMAIN_LEASED else 'from the environment'
    return (f'ROS_DOMAIN_ID={os.environ["ROS_DOMAIN_ID"]} ({how}), '
            f'ROS_AUTOMATIC_DISCOVERY_RANGE={os.environ["ROS_AUTOMATIC_DISCOVERY_RANGE"]}')


def pytest_unconfigure(config) -> None:
    _SESSION_DOMAIN.close()


@pytest.fixture
def spare_domain_id() -> Iterator[int]:
    """A second leased ROS domain id, for processes that must not meet the session's nodes."""
    with leased_domain() as domain:
        yield domain


@pytest.fixture(scope='session')
def repo_root() -> Path:
    return ROOT


@pytest.fixture(scope='session')
def rclpy_context() -> Iterator[object]:
    """rclpy initialised once for the whole session (rclpy.init twice is an error)."""
    import rclpy
    rclpy.init()
    yield rclpy
    rclpy.shutdown()


@pytest.fixture
def start_node() -> Iterator[callable]:
    """start_node(pkg, exe, *args) -> NodeProcess; every started node is stopped at teardown."""
    started: list[NodeProcess] = []

    def start(pkg: str, exe: str, *args: str, env: dict[str, str] | None = None) -> NodeProcess:
        node = NodeProcess([str(installed_executable(pkg, exe)), *args], env)
        started.append(node)
        return node

    yield start
    for node in started:
        node.stop()
