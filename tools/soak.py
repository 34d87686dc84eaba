#!/usr/bin/env python3
"""Soak the live pipeline: driver, RLS, EKF and a recorder as separate processes, watched per minute.

Starts amplifier_sim, capacitance_estimator, pose_estimator (when it is installed) and
recorder from the installed workspace, with the parameter files of config/, and watches
them from a monitor node in this process. Every minute it prints:

* sequence gaps: of /tplatform/electrical as the RLS node counts them (its
  ``lost_samples_total``), and of /tplatform/actuator_state as the EKF node counts them
  from last_sequence (``input_missing_total``); the RLS block rate and the driver's
  publishing lag p99;
* latency (p50/p99/max, ms) from the measurement (the last sample of a block) to the
  published actuator_state (RLS) and to the published pose (EKF), as the nodes measure it
  on the node clock (``latency_*`` per diagnostics report; per interval the median p50 and
  the largest p99 and maximum). All of it comes from /diagnostics: the monitor subscribes
  to no 1 kHz topic, so it takes no CPU from the pipeline and adds no queueing of its own;
* the resident set size (RSS, MB) of every process (psutil);
* stale events and node errors on /diagnostics.

At the end it checks the recorder's bag for gaps and prints a verdict against the bounds:
no sequence gap, RSS growth after the first minute (warm-up: numba caches, DDS discovery,
allocator pools) within ``--rss-bound`` MB per process, every process alive. Timings are
printed, never judged (machines are shared).

The length map (25) the RLS needs is fitted here from an offline run of the same
simulator (tplatform_hw_sim.simulator) unless --length-map names one.

Examples:
    ./tplatform exec python tools/soak.py --duration 600
    ./tplatform exec python tools/soak.py --duration 60 --report-every 10 --keep out/soak60
"""
from __future__ import annotations

import argparse
import math
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import threading
import time
from collections import defaultdict
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
CONFIG = ROOT / 'config'
NS = 1_000_000_000

#: RSS growth allowed per process between the end of the warm-up and the end of the run [MB].
DEFAULT_RSS_BOUND_MB = 30.0
#: Seconds at the start that count as warm-up for the RSS baseline.
DEFAULT_WARMUP_S = 30.0


# --------------------------------------------------------------------------- length map

def fit_simulated_length_map(path: Path, seconds: float = 20.0, seed: int = 0) -> Path:
    """Fit eq. (25) on an offline run of the simulator (sine scenario) and save it to ``path``.

    The RLS node runs on the same settings (config/estimation/capacitance_estimator.yaml);
    the lengths are the simulator's true l_DE at each block's last sample [m].
    """
    from tplatform_estimation.rls import (CAPACITANCE_ESTIMATOR_PARAMS, CapacitanceEstimator,
                                          EstimatorConfig, fit_length_map)
    from tplatform_hw_sim.parameters import load_values
    from tplatform_hw_sim.simulator import HardwareSimulator

    values = load_values(CONFIG / 'hw_sim' / 'amplifier_sim.yaml', {'scenario': 'sine', 'seed': seed})
    sim = HardwareSimulator(values)
    est = CapacitanceEstimator(EstimatorConfig.from_params(CAPACITANCE_ESTIMATOR_PARAMS.load_yaml(
        CONFIG / 'estimation' / 'capacitance_estimator.yaml')))
    blocks = int(round(seconds / (sim.n * sim.ts)))
    cap = np.empty((2, blocks))
    volt = np.empty((2, blocks))
    length = np.empty((2, blocks))
    valid = np.empty((2, blocks), dtype=bool)
    for k in range(blocks):
        out = sim.next_block()
        b = out.electrical
        res = est.process_block(b.voltage_1, b.current_1, b.voltage_2, b.current_2,
                                b.first_sequence, b.stamp_ns, b.sample_period)
        cap[:, k] = res.capacitance
        volt[:, k] = res.drive_voltage
        length[:, k] = out.length[-2]
        valid[:, k] = res.valid
    fit = fit_length_map(cap, volt, length, valid, source=f'tools/soak.py: {seconds:g} s of '
                         'simulated sine scenario, true l_DE')
    return fit.length_map.save(path)


# --------------------------------------------------------------------------- processes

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


class Pipeline:
    """The live system as separate processes: driver, RLS, EKF (if installed), recorder."""

    def __init__(self, workdir: Path, length_map: Path, *, scenario: str = 'sine', seed: int = 1,
                 ekf: bool | None = None, recorder: bool = True,
                 params: dict[str, dict[str, str]] | None = None,
                 env: dict[str, str] | None = None) -> None:
        self.workdir = Path(workdir)
        self.bag = self.workdir / 'bag'
        self.env = workspace_env(env)
        params = params or {}
        if ekf is None:
            ekf = installed_executable('tplatform_estimation', 'pose_estimator').exists()
        self.has_ekf = ekf

        def node(name: str, pkg: str, params_file: Path | None, **values: str) -> NodeRun:
            argv = [str(installed_executable(pkg, name)), '--ros-args']
            if params_file is not None:
                argv += ['--params-file', str(params_file)]
            for key, value in {**values, **params.get(name, {})}.items():
                argv += ['-p', f'{key}:={value}']
            return NodeRun(name, argv, self.workdir / 'logs' / f'{name}.log', self.env)

        self.nodes: dict[str, NodeRun] = {}
        self.nodes['amplifier_sim'] = node('amplifier_sim', 'tplatform_hw_sim',
                                           CONFIG / 'hw_sim' / 'amplifier_sim.yaml',
                                           scenario=scenario, seed=str(seed))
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


# --------------------------------------------------------------------------- monitor

@dataclass
class Received:
    """What the monitor saw since the last :meth:`Monitor.take` (lists of tuples)."""

    electrical: list = field(default_factory=list)       # (recv_ns, stamp_ns, first_seq, n, T_s)
    actuator: list = field(default_factory=list)         # (recv_ns, stamp_ns, last_seq, valid1, valid2, l1, l2)
    state: list = field(default_factory=list)            # (recv_ns, stamp_ns, q_x, q_y, alpha, valid)
    pose: list = field(default_factory=list)             # (recv_ns, stamp_ns)
    ground_truth: list = field(default_factory=list)     # (stamp_ns, q_x, q_y, alpha)
    applied: list = field(default_factory=list)          # (recv_ns, stamp_ns, v1, v2)
    diagnostics: list = field(default_factory=list)      # (recv_ns, name, level, message, values, sent_ns)


class Monitor:
    """Subscribes to every system topic in this process (executor in a thread)."""

    #: Topics a monitor can watch (electrical and applied voltage are 1 kHz each: subscribe
    #: to them only when needed, every subscription here costs CPU that the nodes lack).
    TOPICS = ('electrical', 'actuator', 'state', 'pose', 'ground_truth', 'applied', 'diagnostics')

    def __init__(self, node_name: str = 'reliability_monitor', *, keep_all: bool = True,
                 topics: tuple[str, ...] = TOPICS) -> None:
        import rclpy
        from diagnostic_msgs.msg import DiagnosticArray
        from geometry_msgs.msg import PoseWithCovarianceStamped
        from rclpy.executors import SingleThreadedExecutor
        from rclpy.qos import QoSProfile, ReliabilityPolicy
        from tplatform_interfaces.msg import (ActuatorState, CameraMeasurement,
                                              ElectricalSamples, PlatformState, VoltageCommand)

        from tplatform_core import bagio
        from tplatform_core import topics

        self.node = rclpy.create_node(node_name)
        self._lock = threading.Lock()
        self._rx = Received()
        self.keep_all = keep_all
        self.all = Received()
        best = QoSProfile(depth=200, reliability=ReliabilityPolicy.BEST_EFFORT)
        rel = QoSProfile(depth=200, reliability=ReliabilityPolicy.RELIABLE)
        table = {
            'electrical': (ElectricalSamples, topics.ELECTRICAL_TOPIC, self._on_electrical, best),
            'actuator': (ActuatorState, topics.ACTUATOR_STATE_TOPIC, self._on_actuator, best),
            'state': (PlatformState, topics.STATE_TOPIC, self._on_state, rel),
            'pose': (PoseWithCovarianceStamped, topics.POSE_TOPIC, self._on_pose, rel),
            'ground_truth': (CameraMeasurement, topics.GROUND_TRUTH_TOPIC, self._on_truth, best),
            'applied': (VoltageCommand, topics.APPLIED_VOLTAGE_TOPIC, self._on_applied, best),
            'diagnostics': (DiagnosticArray, '/diagnostics', self._on_diag, rel),
        }
        for name in topics:
            self.node.create_subscription(*table[name])
        self.command_pub = self.node.create_publisher(
            VoltageCommand, topics.VOLTAGE_COMMAND_TOPIC,
            QoSProfile(depth=10, reliability=ReliabilityPolicy.RELIABLE))
        self._executor = SingleThreadedExecutor()
        self._executor.add_node(self.node)
        self._thread = threading.Thread(target=self._spin, name='monitor', daemon=True)
        self._running = True
        self._thread.start()

    def _spin(self) -> None:
        while self._running:
            try:
                self._executor.spin_once(timeout_sec=0.1)
            except Exception:  # noqa: BLE001 - shutting down under us
                if not self._running:
                    return
                raise

    def close(self) -> None:
        self._running = False
        self._thread.join(timeout=2.0)
        self._executor.remove_node(self.node)
        self.node.destroy_node()

    def _add(self, kind: str, item: tuple) -> None:
        with self._lock:
            getattr(self._rx, kind).append(item)
            if self.keep_all:
                getattr(self.all, kind).append(item)

    @staticmethod
    def _ns(stamp) -> int:
        return stamp.sec * NS + stamp.nanosec

    def _on_electrical(self, msg) -> None:
        self._add('electrical', (time.time_ns(), self._ns(msg.header.stamp), msg.first_sequence,
                                 len(msg.voltage_1), msg.sample_period))

    def _on_actuator(self, msg) -> None:
        self._add('actuator', (time.time_ns(), self._ns(msg.header.stamp), msg.last_sequence,
                               bool(msg.valid[0]), bool(msg.valid[1]), msg.length[0], msg.length[1]))

    def _on_state(self, msg) -> None:
        self._add('state', (time.time_ns(), self._ns(msg.header.stamp), msg.q[0], msg.q[1],
                            msg.q[2], bool(msg.valid)))

    def _on_pose(self, msg) -> None:
        self._add('pose', (time.time_ns(), self._ns(msg.header.stamp)))

    def _on_truth(self, msg) -> None:
        self._add('ground_truth', (self._ns(msg.header.stamp), msg.q[0], msg.q[1], msg.q[2]))

    def _on_applied(self, msg) -> None:
        self._add('applied', (time.time_ns(), self._ns(msg.header.stamp), msg.voltage[0],
                              msg.voltage[1]))

    def _on_diag(self, msg) -> None:
        now = time.time_ns()
        sent = self._ns(msg.header.stamp)
        for st in msg.status:
            self._add('diagnostics', (now, st.name, int.from_bytes(st.level, 'little')
                                      if isinstance(st.level, bytes) else int(st.level),
                                      st.message, {kv.key: kv.value for kv in st.values}, sent))

    def take(self) -> Received:
        """Everything received since the last call (and forget it here)."""
        with self._lock:
            rx, self._rx = self._rx, Received()
        return rx

    def snapshot(self) -> Received:
        """Copy of everything received since start (keep_all)."""
        with self._lock:
            return Received(**{k: list(v) for k, v in self.all.__dict__.items()})

    def clear(self) -> None:
        with self._lock:
            self._rx = Received()
            self.all = Received()

    def wait_for(self, predicate, timeout: float, poll: float = 0.05) -> bool:
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            if predicate():
                return True
            time.sleep(poll)
        return bool(predicate())

    def publish_command(self, v1: float, v2: float) -> None:
        from tplatform_interfaces.msg import VoltageCommand
        msg = VoltageCommand()
        msg.header.stamp = self.node.get_clock().now().to_msg()
        msg.voltage = [float(v1), float(v2)]
        self.command_pub.publish(msg)


# --------------------------------------------------------------------------- figures

def sequence_gaps(firsts: list[int], lengths: list[int]) -> tuple[int, int]:
    """(gaps, samples missing) in a stream of blocks (first sequence, length), in arrival order."""
    gaps = missing = 0
    expected = None
    for first, n in zip(firsts, lengths):
        if expected is not None and first > expected:
            gaps += 1
            missing += first - expected
        if expected is None or first + n > expected:
            expected = first + n
    return gaps, missing


def percentiles_ms(values_ns: list[int] | np.ndarray) -> tuple[float, float, float]:
    if len(values_ns) == 0:
        return (math.nan, math.nan, math.nan)
    a = np.asarray(values_ns, dtype=np.float64) * 1e-6
    return float(np.percentile(a, 50)), float(np.percentile(a, 99)), float(a.max())


def reported_latency_ms(reports: list[dict]) -> tuple[float, float, float]:
    """(p50, p99, max) [ms] of an interval from a node's per-report latency percentiles:
    the median of the p50s, the largest p99 and the largest maximum."""
    def values(key: str) -> np.ndarray:
        a = np.array([float(v.get(key, 'nan')) for v in reports], dtype=np.float64)
        return a[np.isfinite(a)] * 1e3
    p50, p99, mx = values('latency_p50 [s]'), values('latency_p99 [s]'), values('latency_max [s]')
    if not p50.size:
        return (math.nan, math.nan, math.nan)
    return (float(np.median(p50)), float(p99.max()) if p99.size else math.nan,
            float(mx.max()) if mx.size else math.nan)


def cpu_seconds(pids: dict[str, int]) -> dict[str, float]:
    """User + system CPU time of each process so far [s]."""
    import psutil
    out = {}
    for name, pid in pids.items():
        try:
            t = psutil.Process(pid).cpu_times()
            out[name] = t.user + t.system
        except (psutil.NoSuchProcess, psutil.AccessDenied):
            out[name] = math.nan
    return out


def rss_mb(pids: dict[str, int]) -> dict[str, float]:
    import psutil
    out = {}
    for name, pid in pids.items():
        try:
            out[name] = psutil.Process(pid).memory_info().rss / 2**20
        except (psutil.NoSuchProcess, psutil.AccessDenied):
            out[name] = math.nan
    return out


def latest_diag_value(diags: list, name_part: str, key: str) -> str | None:
    for rec in reversed(diags):
        if name_part in rec[1] and key in rec[4]:
            return rec[4][key]
    return None


def bag_gaps(bag: Path) -> tuple[int, int, int]:
    """(electrical blocks, gaps, samples missing) in the recorder's bag."""
    from tplatform_core import bagio
    firsts, lengths = [], []
    for rec in bagio.read_messages(bag, topics=[topics.ELECTRICAL_TOPIC]):
        firsts.append(int(rec.msg.first_sequence))
        lengths.append(len(rec.msg.voltage_1))
    order = np.argsort(firsts, kind='stable')
    f = [firsts[i] for i in order]
    n = [lengths[i] for i in order]
    gaps, missing = sequence_gaps(f, n)
    return len(firsts), gaps, missing


@dataclass
class Interval:
    """Figures of one reporting interval."""

    index: int
    t_end_s: float
    rls_block_rate: float
    driver_lag_p99_ms: float
    rls_lost_total: int | None
    actuator_states: int
    actuator_gaps: int
    poses: int
    rls_latency: tuple[float, float, float]
    ekf_latency: tuple[float, float, float]
    rss: dict[str, float]
    cpu: dict[str, float]          # CPU share of each process over the interval [cores]
    stale_events: int
    errors: int

    def line(self, names: list[str]) -> str:
        def lat(x):
            return '/'.join('  nan' if math.isnan(v) else f'{v:5.2f}' for v in x)
        rss = ' '.join(f'{self.rss.get(n, math.nan):6.1f}' for n in names)
        cpu = ' '.join(f'{self.cpu.get(n, math.nan):4.2f}' for n in names + ['monitor'])
        lost = '-' if self.rls_lost_total is None else str(self.rls_lost_total)
        return (f'{self.index:3d} {self.t_end_s:7.0f} {self.rls_block_rate:7.0f} '
                f'{self.driver_lag_p99_ms:7.1f} {lost:>7} {self.actuator_states:7d} {self.actuator_gaps:5d} {self.poses:7d}  '
                f'{lat(self.rls_latency)}  {lat(self.ekf_latency)}  {rss}  {cpu}  '
                f'{self.stale_events:4d} {self.errors:4d}')


def header_line(names: list[str]) -> str:
    short = {'amplifier_sim': 'sim', 'capacitance_estimator': 'rls', 'pose_estimator': 'ekf',
             'recorder': 'rec'}
    rss = ' '.join(f'{short.get(n, n)[:6]:>6}' for n in names)
    cpu = ' '.join(f'{short.get(n, n)[:4]:>4}' for n in names + ['mon'])
    return ('  # t_end_s rls_blk/s lag99ms rlslost  states sgaps   poses  '
            'RLS lat p50/p99/max ms  EKF lat p50/p99/max ms  RSS MB: ' + rss
            + '  CPU cores: ' + cpu + ' stale errs')


class SoakRecorder:
    """Turns monitor intervals into :class:`Interval` figures and keeps the running totals."""

    def __init__(self, pipeline: Pipeline, monitor: Monitor, sample_period_ns: int = 100_000) -> None:
        self.pipeline = pipeline
        self.monitor = monitor
        self.ts_ns = sample_period_ns
        self.intervals: list[Interval] = []
        self.rss_samples: list[tuple[float, dict[str, float]]] = []
        self._totals: dict[str, int] = {}
        self.t0 = time.monotonic()
        self._cpu_last = (time.monotonic(), self._cpu_now())

    def _cpu_now(self) -> dict[str, float]:
        pids = {n: r.pid for n, r in self.pipeline.nodes.items() if r.alive()}
        pids['monitor'] = os.getpid()
        return cpu_seconds(pids)

    def cpu_share(self) -> dict[str, float]:
        t0, c0 = self._cpu_last
        t1, c1 = time.monotonic(), self._cpu_now()
        self._cpu_last = (t1, c1)
        return {n: (c1[n] - c0.get(n, math.nan)) / max(t1 - t0, 1e-9) for n in c1}

    def sample_rss(self) -> dict[str, float]:
        pids = {n: r.pid for n, r in self.pipeline.nodes.items() if r.alive()}
        rss = rss_mb(pids)
        self.rss_samples.append((time.monotonic() - self.t0, rss))
        return rss

    def interval(self, index: int) -> Interval:
        """Figures of the interval from the nodes' own /diagnostics (counters, latency
        percentiles per report): the monitor subscribes to nothing at 1 kHz, so that it
        takes no CPU from the pipeline and its own queueing is not measured as latency."""
        rx = self.monitor.take()
        rls = [d[4] for d in rx.diagnostics if 'capacitance_estimator: input' in d[1]]
        ekf = [d[4] for d in rx.diagnostics if 'pose_estimator: filter' in d[1]]
        lost = latest_diag_value(rx.diagnostics, 'capacitance_estimator: input', 'lost_samples_total')
        stale = sum(1 for d in rx.diagnostics if d[2] == 3)
        errors = sum(1 for d in rx.diagnostics if d[2] == 2)
        rates = [float(v['block_rate [1/s]']) for v in rls if 'block_rate [1/s]' in v]
        lags = [float(d[4]['lag_p99_ms']) for d in rx.diagnostics
                if 'amplifier_sim' in d[1] and d[4].get('lag_p99_ms', 'nan') != 'nan']
        states = self._delta('states', rls, 'states_published_total')
        poses = self._delta('poses', ekf, 'estimates_published_total')
        missing = self._delta('missing', ekf, 'input_missing_total')
        iv = Interval(index=index, t_end_s=time.monotonic() - self.t0,
                      rls_block_rate=float(np.median(rates)) if rates else math.nan,
                      driver_lag_p99_ms=max(lags) if lags else math.nan,
                      rls_lost_total=None if lost is None else int(lost),
                      actuator_states=states, actuator_gaps=missing, poses=poses,
                      rls_latency=reported_latency_ms(rls), ekf_latency=reported_latency_ms(ekf),
                      rss=self.sample_rss(), cpu=self.cpu_share(), stale_events=stale,
                      errors=errors)
        self.intervals.append(iv)
        return iv

    def _delta(self, name: str, reports: list[dict], key: str) -> int:
        """Growth of a node's running total over the interval (0 without a report)."""
        values = [int(v[key]) for v in reports if key in v]
        if not values:
            return 0
        last = self._totals.get(name)
        self._totals[name] = values[-1]
        # a restarted node counts from zero again
        return values[-1] - (last if last is not None and last <= values[-1] else 0)

    def rss_growth(self, warmup_s: float) -> dict[str, float]:
        """Per process: RSS at the end minus the largest RSS seen during the warm-up [MB]."""
        base: dict[str, float] = defaultdict(lambda: math.nan)
        for t, rss in self.rss_samples:
            if t <= warmup_s:
                for n, v in rss.items():
                    base[n] = v if math.isnan(base[n]) else max(base[n], v)
        if not self.rss_samples:
            return {}
        last = self.rss_samples[-1][1]
        if not any(t <= warmup_s for t, _ in self.rss_samples):
            first = self.rss_samples[0][1]
            return {n: last[n] - first.get(n, math.nan) for n in last}
        return {n: last[n] - base[n] for n in last}


@dataclass
class SoakResult:
    intervals: list[Interval]
    rss_growth: dict[str, float]
    rss_first: dict[str, float]
    rss_last: dict[str, float]
    dead: list[str]
    exit_codes: dict[str, int | None]
    rls_lost_total: int | None
    bag_blocks: int
    bag_gaps: int
    bag_missing: int
    actuator_gaps: int
    has_ekf: bool
    logs: dict[str, str]

    def problems(self, rss_bound_mb: float) -> list[str]:
        out = []
        if self.dead:
            out.append(f'processes died during the run: {self.dead}')
        if self.rls_lost_total:
            out.append(f'the RLS node lost {self.rls_lost_total} samples (sequence gaps)')
        if self.rls_lost_total is None:
            out.append('the RLS node never reported lost_samples_total on /diagnostics')
        if self.bag_gaps:
            out.append(f'the bag has {self.bag_gaps} electrical gaps ({self.bag_missing} samples)')
        if self.actuator_gaps:
            out.append(f'the EKF missed {self.actuator_gaps} actuator states')
        if self.bag_blocks == 0:
            out.append('the bag has no electrical blocks')
        for name, growth in self.rss_growth.items():
            if not growth <= rss_bound_mb:
                out.append(f'{name}: RSS grew by {growth:.1f} MB (bound {rss_bound_mb:g} MB)')
        for iv in self.intervals:
            if iv.actuator_states == 0 or (self.has_ekf and iv.poses == 0):
                out.append(f'interval {iv.index}: a stream stopped (actuator states '
                           f'{iv.actuator_states}, poses {iv.poses})')
        return out


#: Parameters that make the streams into the estimators reliable with deep queues end to end
#: (driver -> RLS, RLS -> EKF; driver -> recorder follows the publisher): with them, a
#: CPU-starved machine makes the pipeline lag instead of dropping messages, so sequence gaps
#: measure the pipeline's own losses. 5000 messages = 5 s of stream at 1 kHz.
RELIABLE_STREAM_PARAMS: dict[str, dict[str, str]] = {
    'amplifier_sim': {'qos_overrides./tplatform/electrical.publisher.reliability': 'reliable',
                      'qos_overrides./tplatform/electrical.publisher.depth': '5000'},
    'capacitance_estimator': {
        'qos_overrides./tplatform/electrical.subscription.reliability': 'reliable',
        'qos_overrides./tplatform/electrical.subscription.depth': '5000',
        'qos_overrides./tplatform/actuator_state.publisher.reliability': 'reliable',
        'qos_overrides./tplatform/actuator_state.publisher.depth': '5000'},
    'pose_estimator': {
        'qos_overrides./tplatform/actuator_state.subscription.reliability': 'reliable',
        'qos_overrides./tplatform/actuator_state.subscription.depth': '5000'},
}


def merge_params(*tables: dict[str, dict[str, str]] | None) -> dict[str, dict[str, str]]:
    """Per-node parameter overrides, later tables winning."""
    out: dict[str, dict[str, str]] = {}
    for table in tables:
        for node, values in (table or {}).items():
            out.setdefault(node, {}).update(values)
    return out


def run_soak(duration_s: float, workdir: Path, length_map: Path, *, report_every_s: float = 60.0,
             warmup_s: float = DEFAULT_WARMUP_S, scenario: str = 'sine', seed: int = 1,
             ekf: bool | None = None, rss_every_s: float = 5.0, start_timeout_s: float = 180.0,
             params: dict[str, dict[str, str]] | None = None,
             out=sys.stdout) -> SoakResult:
    """Start the pipeline, watch it for ``duration_s``, stop it; the caller runs rclpy.init."""
    pipe = Pipeline(workdir, length_map, scenario=scenario, seed=seed, ekf=ekf, params=params)
    monitor = Monitor(keep_all=False, topics=('diagnostics',))
    names = list(pipe.nodes)
    try:
        pipe.start()
        # wait until the whole chain delivers before the clock starts
        def published(name_part: str, key: str) -> bool:
            return any(name_part in d[1] and int(d[4].get(key, 0)) > 0 for d in monitor._rx.diagnostics)

        def ready() -> bool:
            return published('capacitance_estimator: input', 'states_published_total') and (
                not pipe.has_ekf or published('pose_estimator: filter', 'estimates_published_total'))
        if not monitor.wait_for(ready, timeout=start_timeout_s):
            raise RuntimeError(f'the pipeline did not deliver within {start_timeout_s:g} s; logs in '
                               f'{workdir / "logs"}: {pipe.dead()} died')
        monitor.take()
        rec = SoakRecorder(pipe, monitor)
        print(f'soak: {", ".join(names)}; {duration_s:g} s, figures every {report_every_s:g} s; '
              f'work dir {workdir}', file=out, flush=True)
        print(header_line(names), file=out, flush=True)
        rec.sample_rss()
        index = 0
        t_next_report = report_every_s
        t_next_rss = rss_every_s
        t_end = duration_s
        while True:
            now = time.monotonic() - rec.t0
            if now >= t_next_rss and now < t_end:
                rec.sample_rss()
                t_next_rss += rss_every_s
            if now >= t_next_report or now >= t_end:
                index += 1
                print(rec.interval(index).line(names), file=out, flush=True)
                t_next_report += report_every_s
                if now >= t_end:
                    break
            if pipe.dead():
                index += 1
                print(rec.interval(index).line(names), file=out, flush=True)
                break
            time.sleep(0.2)
        dead = pipe.dead()
        first = rec.rss_samples[0][1]
        last = rec.rss_samples[-1][1]
        growth = rec.rss_growth(warmup_s)
        lost = None
        for iv in rec.intervals:
            if iv.rls_lost_total is not None:
                lost = iv.rls_lost_total
    finally:
        codes = pipe.stop()
        monitor.close()
    blocks, gaps, missing = bag_gaps(pipe.bag) if pipe.bag.exists() else (0, 0, 0)
    return SoakResult(intervals=rec.intervals, rss_growth=growth, rss_first=first, rss_last=last,
                      dead=dead, exit_codes=codes, rls_lost_total=lost, bag_blocks=blocks,
                      bag_gaps=gaps, bag_missing=missing,
                      actuator_gaps=sum(iv.actuator_gaps for iv in rec.intervals),
                      has_ekf=pipe.has_ekf, logs={n: r.log() for n, r in pipe.nodes.items()})


def summary(result: SoakResult, rss_bound_mb: float, warmup_s: float) -> str:
    lines = ['', '=== soak summary ===']
    lines.append(f'sequence gaps: RLS node lost {result.rls_lost_total} samples; bag '
                 f'{result.bag_blocks} blocks, {result.bag_gaps} gaps ({result.bag_missing} samples); '
                 f'actuator_state missing at the EKF input (its input_missing_total) '
                 f'{result.actuator_gaps} states')
    for name in result.rss_last:
        lines.append(f'RSS {name:22s} start {result.rss_first.get(name, math.nan):7.1f} MB, end '
                     f'{result.rss_last[name]:7.1f} MB, growth after the {warmup_s:g} s warm-up '
                     f'{result.rss_growth.get(name, math.nan):+6.1f} MB (bound {rss_bound_mb:g} MB)')
    rls = np.array([iv.rls_latency for iv in result.intervals])
    ekf = np.array([iv.ekf_latency for iv in result.intervals])
    if len(rls):
        lines.append('RLS latency p50 per interval: min %.2f max %.2f ms; p99 min %.2f max %.2f ms'
                     % (np.nanmin(rls[:, 0]), np.nanmax(rls[:, 0]), np.nanmin(rls[:, 1]),
                        np.nanmax(rls[:, 1])))
    if result.has_ekf and len(ekf) and np.isfinite(ekf).any():
        lines.append('EKF latency p50 per interval: min %.2f max %.2f ms; p99 min %.2f max %.2f ms'
                     % (np.nanmin(ekf[:, 0]), np.nanmax(ekf[:, 0]), np.nanmin(ekf[:, 1]),
                        np.nanmax(ekf[:, 1])))
    elif not result.has_ekf:
        lines.append('EKF: pose_estimator is not installed; ran without it')
    lines.append(f'exit codes: {result.exit_codes}')
    problems = result.problems(rss_bound_mb)
    lines.append('verdict: ' + ('PASS' if not problems else 'FAIL: ' + '; '.join(problems)))
    return '\n'.join(lines)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(
        prog='soak', description=__doc__.split('\n\n')[0],
        formatter_class=argparse.RawDescriptionHelpFormatter,
        epilog='\n\n'.join(__doc__.split('\n\n')[1:]))
    ap.add_argument('--duration', type=float, default=600.0, help='seconds to run (default 600)')
    ap.add_argument('--report-every', type=float, default=60.0, help='seconds per line (default 60)')
    ap.add_argument('--warmup', type=float, default=DEFAULT_WARMUP_S,
                    help=f'seconds of warm-up for the RSS baseline (default {DEFAULT_WARMUP_S:g})')
    ap.add_argument('--rss-bound', type=float, default=DEFAULT_RSS_BOUND_MB,
                    help=f'allowed RSS growth per process after the warm-up [MB] (default {DEFAULT_RSS_BOUND_MB:g})')
    ap.add_argument('--scenario', default='sine', help='amplifier_sim scenario (default sine)')
    ap.add_argument('--no-ekf', action='store_true', help='run without pose_estimator')
    ap.add_argument('--record', nargs='+', metavar='TOPIC',
                    help="topics the recorder records (default: the recorder's own default, "
                         'all system topics)')
    ap.add_argument('--transport', choices=('sensor_data', 'reliable'), default='sensor_data',
                    help='QoS of the 10 kHz stream: sensor_data (the default of the nodes: a '
                         'starved machine drops blocks) or reliable (deep reliable queues: a starved '
                         'machine lags instead, and gaps are the pipeline\'s own losses)')
    ap.add_argument('--ekf-platform', default='plant_default.yaml',
                    help='platform_file of pose_estimator (default plant_default.yaml, the plant '
                         'the simulator plays; config/estimation names paper_appendix.yaml)')
    ap.add_argument('--length-map', type=Path, default=None,
                    help='length map YAML for the RLS (default: fitted on a simulated run)')
    ap.add_argument('--keep', type=Path, default=None,
                    help='keep logs and bag in this folder (default: a temporary folder, removed)')
    args = ap.parse_args(argv)
    if args.duration <= 0 or args.report_every <= 0:
        ap.error('--duration and --report-every must be positive')

    import rclpy
    workdir = Path(args.keep) if args.keep else Path(tempfile.mkdtemp(prefix='tplatform_soak_'))
    if args.keep and (workdir / 'bag').exists():
        ap.error(f'{workdir / "bag"} exists; choose another --keep folder')
    workdir.mkdir(parents=True, exist_ok=True)
    length_map = args.length_map or fit_simulated_length_map(workdir / 'length_map.yaml')
    rclpy.init()
    try:
        result = run_soak(args.duration, workdir, length_map, report_every_s=args.report_every,
                          warmup_s=args.warmup, scenario=args.scenario,
                          ekf=False if args.no_ekf else None,
                          params=merge_params(
                              RELIABLE_STREAM_PARAMS if args.transport == 'reliable' else None,
                              {'pose_estimator': {'platform_file': args.ekf_platform}},
                              {'recorder': {'topics': '[' + ', '.join(
                                  f"'{t}'" for t in args.record) + ']'}} if args.record else None))
    finally:
        rclpy.try_shutdown()
    print(summary(result, args.rss_bound, args.warmup), flush=True)
    ok = not result.problems(args.rss_bound)
    if not ok:
        for name, text in result.logs.items():
            print(f'--- {name} log (tail) ---\n' + '\n'.join(text.splitlines()[-15:]))
    if not args.keep:
        shutil.rmtree(workdir, ignore_errors=True)
    return 0 if ok else 1


if __name__ == '__main__':
    sys.exit(main())
