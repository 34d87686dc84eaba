"""Node processes of the installed workspace and the live system they make up."""
from __future__ import annotations

import os
import signal
import subprocess
from dataclasses import dataclass
from pathlib import Path

from tplatform_core import topics

ROOT = Path(__file__).resolve().parents[2]
CONFIG = ROOT / 'config'


def workspace_env(env: dict[str, str] | None = None) -> dict[str, str]:
    """This process's environment with DDS kept on this host unless the caller chose otherwise."""
    out = dict(os.environ if env is None else env)
    out.setdefault('ROS_AUTOMATIC_DISCOVERY_RANGE', 'LOCALHOST')
    return out


def installed_executable(pkg: str, exe: str) -> Path:
    return ROOT / 'install' / pkg / 'lib' / pkg / exe


@dataclass
class NodeRun:
    """One node process; output goes to a log file (a pipe would fill and block a chatty node)."""

    name: str
    argv: list[str]
    log_path: Path
    env: dict[str, str]
    proc: subprocess.Popen | None = None
    starts: int = 0

    def start(self) -> 'NodeRun':
        self.log_path.parent.mkdir(parents=True, exist_ok=True)
        handle = self.log_path.open('a')
        handle.write(f'--- start {self.starts + 1}: {" ".join(self.argv)}\n')
        handle.flush()
        self.proc = subprocess.Popen(self.argv, stdout=handle, stderr=subprocess.STDOUT,
                                     env=self.env, start_new_session=True)
        handle.close()
        self.starts += 1
        return self

    @property
    def pid(self) -> int:
        assert self.proc is not None
        return self.proc.pid

    def alive(self) -> bool:
        return self.proc is not None and self.proc.poll() is None

    def kill(self) -> None:
        """SIGKILL: a crash, no clean-up by the node."""
        if self.alive():
            self.proc.kill()
            self.proc.wait()

    def stop(self, timeout: float = 10.0) -> int | None:
        """SIGINT like ros2 launch, then SIGKILL after ``timeout``; returns the exit code."""
        if self.proc is None:
            return None
        if self.proc.poll() is None:
            self.proc.send_signal(signal.SIGINT)
            try:
                self.proc.wait(timeout)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait()
        return self.proc.returncode

    def log(self) -> str:
        return self.log_path.read_text(errors='replace') if self.log_path.exists() else ''


class LiveSystem:
    """The live system as separate processes: driver, RLS, EKF (if installed), recorder.

    ``namespace`` (e.g. '/robot_a'): every node started with ``-r __ns:=`` it, as two
    platforms run side by side; '' or '/': the root namespace."""

    def __init__(self, workdir: Path, length_map: Path, *, scenario: str = 'sine', seed: int = 1,
                 ekf: bool | None = None, recorder: bool = True,
                 params: dict[str, dict[str, str]] | None = None,
                 env: dict[str, str] | None = None, namespace: str = '') -> None:
        self.workdir = Path(workdir)
        self.bag = self.workdir / 'bag'
        self.env = workspace_env(env)
        self.namespace = topics.normalise_namespace(namespace)
        params = params or {}
        if ekf is None:
            ekf = installed_executable('tplatform_estimation', 'pose_estimator').exists()
        self.has_ekf = ekf

        def node(name: str, pkg: str, params_file: Path | None, **values: str) -> NodeRun:
            argv = [str(installed_executable(pkg, name)), '--ros-args']
            if self.namespace != '/':
                argv += ['-r', f'__ns:={self.namespace}']
            if params_file is not None:
                argv += ['--params-file', str(params_file)]
            for key, value in {**values, **params.get(name, {})}.items():
                argv += ['-p', f'{key}:={value}']
            return NodeRun(name, argv, self.workdir / 'logs' / f'{name}.log', self.env)

        self.nodes: dict[str, NodeRun] = {}
        self.nodes['amplifier_sim'] = node('amplifier_sim', 'tplatform_hw_sim',
                                           CONFIG / 'hw_sim' / 'amplifier_sim.yaml',
                                           scenario=scenario, seed=str(seed),
                                           autostart='true')    # lifecycle: up at once
        self.nodes['capacitance_estimator'] = node(
            'capacitance_estimator', 'tplatform_estimation',
            CONFIG / 'estimation' / 'capacitance_estimator.yaml', length_map_file=str(length_map))
        if ekf:
            self.nodes['pose_estimator'] = node('pose_estimator', 'tplatform_estimation',
                                                CONFIG / 'estimation' / 'pose_estimator.yaml')
        if recorder:
            self.nodes['recorder'] = node('recorder', 'tplatform_estimation', None,
                                          output=str(self.bag))

    def start(self, names: list[str] | None = None) -> None:
        # the recorder first, so that the bag holds the whole run
        order = sorted(names or list(self.nodes), key=lambda n: n != 'recorder')
        for name in order:
            self.nodes[name].start()

    def stop(self) -> dict[str, int | None]:
        codes = {}
        for name in [n for n in self.nodes if n != 'recorder'] + (
                ['recorder'] if 'recorder' in self.nodes else []):
            codes[name] = self.nodes[name].stop()
        return codes

    def dead(self) -> list[str]:
        return [n for n, r in self.nodes.items() if r.proc is not None and not r.alive()]


#: Messages of the reliable stream queues: 5 s of stream at 1 kHz.
RELIABLE_DEPTH = 5000


def qos_override(topic: str, entity: str, policy: str, namespace: str = '/') -> str:
    """The name of a QoS override parameter: rclpy declares it with the *resolved* topic name
    (qos_overrides./robot_a/tplatform/electrical.publisher.depth in /robot_a), so it depends
    on the namespace the node runs in. ``entity``: 'publisher' or 'subscription'."""
    return f'qos_overrides.{topics.qualified(topic, namespace)}.{entity}.{policy}'


def reliable_stream_params(namespace: str = '/') -> dict[str, dict[str, str]]:
    """Parameters that make the streams into the estimators reliable with deep queues end to
    end (driver -> RLS, RLS -> EKF; driver -> recorder follows the publisher), for nodes in
    ``namespace``: with them, a CPU-starved machine makes the pipeline lag instead of
    dropping messages, so sequence gaps measure the pipeline's own losses."""
    def reliable(topic: str, entity: str) -> dict[str, str]:
        return {qos_override(topic, entity, 'reliability', namespace): 'reliable',
                qos_override(topic, entity, 'depth', namespace): str(RELIABLE_DEPTH)}
    return {
        'amplifier_sim': reliable(topics.ELECTRICAL, 'publisher'),
        'capacitance_estimator': {**reliable(topics.ELECTRICAL, 'subscription'),
                                  **reliable(topics.ACTUATOR_STATE, 'publisher')},
        'pose_estimator': reliable(topics.ACTUATOR_STATE, 'subscription'),
    }


#: reliable_stream_params of the root namespace.
RELIABLE_STREAM_PARAMS: dict[str, dict[str, str]] = reliable_stream_params()


def merge_params(*tables: dict[str, dict[str, str]] | None) -> dict[str, dict[str, str]]:
    """Per-node parameter overrides, later tables winning."""
    out: dict[str, dict[str, str]] = {}
    for table in tables:
        for node, values in (table or {}).items():
            out.setdefault(node, {}).update(values)
    return out
