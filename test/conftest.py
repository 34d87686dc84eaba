"""Shared fixtures: the repository root, a DDS environment confined to this host,
and subprocess helpers for nodes started as separate processes."""
from __future__ import annotations

import os
import subprocess
import sys
import time
from collections.abc import Iterator
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent

# Tests never let DDS leave the host, and keep to a domain of their own
# (./tplatform test leases one; a bare pytest run derives one from its pid).
os.environ.setdefault('ROS_AUTOMATIC_DISCOVERY_RANGE', 'LOCALHOST')
os.environ.setdefault('ROS_DOMAIN_ID', str(100 + os.getpid() % 30))
os.environ.setdefault('MPLBACKEND', 'Agg')


@pytest.fixture(scope='session')
def repo_root() -> Path:
    return ROOT


@pytest.fixture(scope='session')
def rclpy_context() -> Iterator[object]:
    """rclpy initialised once for the whole session (rclpy.init twice is an error)."""
    rclpy = pytest.importorskip('rclpy', reason='rclpy is part of the workspace; run ./tplatform test')
    rclpy.init()
    yield rclpy
    rclpy.shutdown()


def installed_executable(pkg: str, exe: str) -> Path:
    return ROOT / 'install' / pkg / 'lib' / pkg / exe


class NodeProcess:
    """A node started as its own process; stopped with SIGINT like ros2 launch does."""

    def __init__(self, argv: list[str], env: dict[str, str] | None = None) -> None:
        self.argv = argv
        self.proc = subprocess.Popen(argv, env=env or dict(os.environ), stdout=subprocess.PIPE,
                                     stderr=subprocess.STDOUT, text=True)

    def stop(self, timeout: float = 10.0) -> str:
        if self.proc.poll() is None:
            self.proc.send_signal(subprocess.signal.SIGINT)
            try:
                self.proc.wait(timeout)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait()
        return self.proc.stdout.read() if self.proc.stdout else ''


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


def spin_until(node, predicate, timeout: float = 10.0) -> bool:
    """Spin ``node`` until ``predicate()`` is true or ``timeout`` seconds pass."""
    import rclpy
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        rclpy.spin_once(node, timeout_sec=0.05)
        if predicate():
            return True
    return predicate()


def python_exe() -> str:
    return sys.executable
