"""The ROS nodes of tplatform_estimation: thin adapters between messages and the core.

``COMPOSED_NODES``: for each executable that builds several nodes in one process, the names
of its nodes in the order it builds them (an executable not listed holds one node, of its own
name). Tools that start the launch file's processes (demo, benchmarks, tests) read it to know
which node's log, exit and diagnostics a process stands for.
"""

from __future__ import annotations

from typing import Any, Iterable

COMPOSED_NODES: dict[str, tuple[str, ...]] = {
    'self_sensing': ('capacitance_estimator', 'pose_estimator'),
}


def held_nodes(executable: str, name: str | None = None) -> tuple[str, ...]:
    """The ROS node names a process of ``executable`` (started with node name ``name``) holds."""
    return COMPOSED_NODES.get(executable, (name or executable,))


def holding(actions: Iterable[Any], node: str) -> Any | None:
    """The first launch node action (``executable``, ``name``) whose process holds ``node``."""
    return next((a for a in actions if node in held_nodes(a.executable, a.name)), None)
