"""Shared fixtures: the repository root, a DDS environment confined to this host,
and subprocess helpers for nodes started as separate processes."""
from __future__ import annotations

import os
from collections.abc import Iterator
from pathlib import Path

import pytest

from tplatform_testing import ROOT, NodeProcess, installed_executable, spin_until  # noqa: F401

# Tests never let DDS leave the host, and keep to a domain of their own
# (./tplatform test leases one; a bare pytest run derives one from its pid).
os.environ.setdefault('ROS_AUTOMATIC_DISCOVERY_RANGE', 'LOCALHOST')
os.environ.setdefault('ROS_DOMAIN_ID', str(90 + os.getpid() % 12))   # 90..101, clear of 0
os.environ.setdefault('MPLBACKEND', 'Agg')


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
