#!/usr/bin/env python3
"""Pose accuracy of the live service, measured from outside as a user gets it.

Starts the live pipeline in one of two ways and measures it with a separate subscriber
process (tools/live_accuracy_probe.py) that knows only /tplatform/pose
(geometry_msgs/PoseWithCovarianceStamped) and the camera /tplatform/ground_truth:

* ``launch``: the node actions of the installed self_sensing.launch.yaml with the launch
  arguments scenario:=S model:=M, parsed by tplatform_estimation.launch_yaml and started
  with the command lines of cli/demo.py (amplifier_sim, capacitance_estimator,
  pose_estimator; the recorder only with --recorder, it costs CPU);
* ``nodes``: node by node as README's robot-PC section says, each with its parameter file
  of config/ and nothing else but ``-p scenario:=S -p autostart:=true`` (amplifier_sim, a
  lifecycle node that otherwise waits for configure/activate) and ``-p model:=M``
  (pose_estimator).

The probe ends by the header stamps (the simulation's time, slower than the wall clock on
a loaded machine), once the camera covers settle + duration seconds after the first pose,
and prints one JSON line; this tool turns it into one table row per run: RMS errors
q_x, q_y [mm] and alpha [deg] at the camera frames, poses, frames, gaps of the pose stream,
and the Table I targets (alpha: EKF3 <= 0.5 deg undisturbed, <= 0.8 deg under
manual_pushing; EKF2 <= 0.6 / 0.9 deg; q_x <= 0.6 mm undisturbed). A run that publishes no
pose at all is reported as such. Beside the errors, each row says where pose gaps come from,
from the nodes' own /diagnostics counters (RLS samples lost, EKF inputs missing, times the
estimate became invalid; on a loaded machine the sensor-data streams drop messages) and what
the EKF ran (integrator, platform file). ``--reliable-streams`` reruns a case with reliable
deep queues into the estimators, to tell load-induced losses from estimator errors. Every
process's log stays in the work folder (<case>/logs/<node>.log, the probe's received
streams in <case>/streams.npz), and a node that dies is named with its log.

Examples:
    ./tplatform exec python tools/live_accuracy.py --mode launch --scenario steps --model EKF3 --duration 30
    ./tplatform exec python tools/live_accuracy.py --mode nodes --scenario manual_pushing --model EKF2
    ./tplatform exec python tools/live_accuracy.py --all --duration 20 --keep out/live_accuracy
    ./tplatform exec python tools/live_accuracy.py --mode launch nodes --scenario steps \
        manual_pushing --model EKF2 EKF3 --duration 15
"""
from __future__ import annotations

from collections.abc import Mapping

import argparse
import functools
import json
import math
import signal
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import TextIO

from domain_lease import NoFreeDomain, ros_environment

from live_pipeline.processes import (CONFIG, RELIABLE_STREAM_PARAMS, NodeRun, installed_executable,
                                     workspace_env)
from tplatform_hw_sim.parameters import load_values
from tplatform_estimation.launch_yaml import find_package_share
from tplatform_estimation.cli.demo import executable_path
from tplatform_estimation.launch_yaml import load_launch
from tplatform_estimation.nodes import held_nodes

PROBE = Path(__file__).resolve().parent / 'live_accuracy_probe.py'
LAUNCH_FILE = 'self_sensing.launch.yaml'

SCENARIOS = ('sine', 'modulated_sine', 'steps', 'stairs', 'manual_pushing')
MODELS = ('EKF2', 'EKF3')
MODES = ('launch', 'nodes')
#: Scenarios with an external disturbance (Table I's looser targets).
DISTURBED = frozenset({'manual_pushing'})

#: Table I targets of alpha RMS [deg] by (model, disturbed).
ALPHA_TARGET_DEG = {('EKF3', False): 0.5, ('EKF3', True): 0.8,
                    ('EKF2', False): 0.6, ('EKF2', True): 0.9}
#: Table I target of q_x RMS on the undisturbed scenarios [mm].
QX_TARGET_MM = 0.6
#: Share of the camera frames in the window that must lie inside the span of the poses.
MIN_COVERAGE = 0.95
#: Share of the camera frames of the window (duration x frame rate) that must arrive.
MIN_FRAMES = 0.9

#: Share of missed EKF inputs above which a failed row is marked as a CPU-starved run.
LOAD_NOTE_SHARE = 0.05

#: Seconds a node gets to exit after SIGINT before it is killed [s].
STOP_TIMEOUT_S = 15.0


@functools.lru_cache(maxsize=1)
def camera_frame_rate_hz() -> float:
    """camera_frame_rate of config/hw_sim/amplifier_sim.yaml [Hz]."""
    return float(load_values(CONFIG / 'hw_sim' / 'amplifier_sim.yaml', {})['camera_frame_rate'])


@dataclass(frozen=True)
class Case:
    """One measured run: start mode, amplifier_sim scenario, EKF model and the window [s]."""

    mode: str
    scenario: str
    model: str
    duration_s: float = 15.0
    settle_s: float = 2.0
    recorder: bool = False
    #: reliable deep queues driver -> RLS -> EKF (live_pipeline.processes.RELIABLE_STREAM_PARAMS) on top of the
    #: start mode: a diagnosis of load-induced losses, not what a user starts
    reliable_streams: bool = False

    def __post_init__(self) -> None:
        if self.mode not in MODES:
            raise ValueError(f'mode {self.mode!r}: one of {MODES}')
        if self.scenario not in SCENARIOS:
            raise ValueError(f'scenario {self.scenario!r}: one of {SCENARIOS}')
        if self.model not in MODELS:
            raise ValueError(f'model {self.model!r}: one of {MODELS}')
        if not (self.duration_s > 0 and self.settle_s >= 0):
            raise ValueError('duration must be positive and settle not negative')

    @property
    def name(self) -> str:
        return f'{self.mode}-{self.scenario}-{self.model}' + ('-reliable' if self.reliable_streams else '')

    def expected_frames(self) -> int:
        """Camera frames in the window: duration x camera_frame_rate of amplifier_sim.yaml."""
        return int(self.duration_s * camera_frame_rate_hz())

    def targets(self) -> dict[str, float]:
        """Table I bounds of this run: alpha_deg [deg] and, undisturbed, q_x_mm [mm]."""
        disturbed = self.scenario in DISTURBED
        out = {'alpha_deg': ALPHA_TARGET_DEG[(self.model, disturbed)]}
        if not disturbed:
            out['q_x_mm'] = QX_TARGET_MM
        return out


@dataclass
class Measurement:
    """What the probe measured on one run, and what went wrong around it."""

    case: Case
    status: str
    result: dict = field(default_factory=dict)
    errors: list[str] = field(default_factory=list)
    exit_codes: dict[str, int | None] = field(default_factory=dict)
    log_dir: Path | None = None
    wall_s: float = math.nan

    def value(self, key: str) -> float:
        v = self.result.get(key)
        return math.nan if v is None else float(v)

    def diagnostic(self, status_prefix: str, key: str) -> str | None:
        """The latest /diagnostics value ``key`` of the status whose name starts with
        ``status_prefix`` (e.g. 'pose_estimator: filter'), as the node sent it."""
        for name, values in self.result.get('diagnostics', {}).items():
            if name.startswith(status_prefix) and key in values:
                return values[key]
        return None

    def ekf_config(self) -> str:
        """Integrator and platform file the pose_estimator reported running."""
        integrator = self.diagnostic('pose_estimator', 'integrator') or '?'
        platform = self.diagnostic('pose_estimator', 'platform_file') or '?'
        return f'{integrator}, {Path(platform).name}'

    def pipeline_losses(self) -> str:
        """'RLS samples lost / EKF inputs missing / EKF became invalid', as the nodes counted
        them on /diagnostics ('?': the node does not report the counter)."""
        counts = [self.diagnostic('capacitance_estimator: input', 'lost_samples_total'),
                  self.diagnostic('pose_estimator', 'input_missing_total'),
                  self.diagnostic('pose_estimator', 'became_invalid_total')]
        return ' / '.join('?' if c is None else c for c in counts)

    def input_loss_share(self) -> float:
        """Share of the actuator states the EKF missed (input_missing / (messages + missing),
        its own counters over the whole run; NaN: not reported). On a CPU-starved machine the
        sensor-data streams drop messages and the estimate degrades with it."""
        missing = self.diagnostic('pose_estimator', 'input_missing_total')
        received = self.diagnostic('pose_estimator', 'messages_total')
        try:
            m, r = float(missing), float(received)
        except (TypeError, ValueError):
            return math.nan
        return m / (m + r) if m + r > 0 else math.nan

    def unclean_exits(self) -> dict[str, int | None]:
        """Processes that did not end with code 0 after SIGINT (None: still running)."""
        return {n: c for n, c in self.exit_codes.items() if c != 0}

    def failures(self, bounds: Mapping[str, float] | None = None) -> list[str]:
        """Why this run misses its targets (empty: it meets them); ``bounds`` replaces some
        of the Table I bounds of :meth:`Case.targets` (key: alpha_deg, q_x_mm)."""
        out = list(self.errors)
        poses = int(self.result.get('poses', 0))
        if self.status != 'ok':
            out.append(f'status {self.status}' + ('' if poses else ': no pose published'))
        elif poses == 0:
            out.append('no pose published')
        if self.result.get('nonfinite_poses'):
            out.append(f'{self.result["nonfinite_poses"]} poses are not finite')
        frames, compared = int(self.result.get('frames', 0)), int(self.result.get('compared', 0))
        if poses and frames < MIN_FRAMES * self.case.expected_frames():
            out.append(f'{frames} camera frames in the window, {self.case.expected_frames()} expected')
        if poses and compared < MIN_COVERAGE * max(frames, 1):
            out.append(f'only {compared} of {frames} camera frames inside the poses')
        for key, bound in {**self.case.targets(), **(bounds or {})}.items():
            v = self.value(key)
            if poses and not v <= bound:
                out.append(f'{key} {v:.3g} > {bound:g}')
        return out

    def row(self) -> str:
        r = self.result
        gaps = f'{r.get("gaps", 0)}' + (f' ({r["max_gap_ms"]:.0f} ms)' if r.get('gaps') else '')
        fails = [f.splitlines()[0] for f in self.failures()]
        verdict = 'PASS' if not fails else 'FAIL: ' + '; '.join(fails)
        loss = self.input_loss_share()
        if fails and loss > LOAD_NOTE_SHARE:
            verdict += f' [EKF missed {100 * loss:.0f} % of its inputs: CPU-starved run]'
        exits = self.unclean_exits()
        if exits:
            verdict += ' (exit codes ' + ', '.join(f'{n} {c}' for n, c in exits.items()) + ')'
        return ('| ' + ' | '.join([
            self.case.mode + (' (reliable)' if self.case.reliable_streams else ''),
            self.case.scenario, self.case.model, self.status,
            str(r.get('poses', 0)), str(r.get('frames', 0)), str(r.get('compared', 0)),
            _num(self.value('q_x_mm')), _num(self.value('q_y_mm')), _num(self.value('alpha_deg')),
            gaps, self.pipeline_losses(), self.ekf_config(), f'{self.wall_s:.0f}', verdict])
            + ' |')

    def report(self) -> str:
        """Row, failures, exit codes and the log folder: the text of an assertion message."""
        brief = {k: v for k, v in self.result.items() if k != 'diagnostics'}
        lines = [TABLE_HEADER, self.row(), f'exit codes: {self.exit_codes}',
                 f'probe: {json.dumps(brief)}', f'logs: {self.log_dir}']
        return '\n'.join(lines + self.errors)


TABLE_HEADER = ('| mode | scenario | model | status | poses | frames | compared | q_x mm | q_y mm '
                '| alpha deg | pose gaps (max) | RLS lost / EKF missing / invalid | EKF ran | wall s '
                '| verdict |\n' + '|---' * 15 + '|')


def _num(v: float) -> str:
    return '-' if math.isnan(v) else f'{v:.3f}' if abs(v) < 1e4 else f'{v:.3g}'


# --------------------------------------------------------------------------- start modes

def stream_args(case: Case, node: str) -> list[str]:
    """``-p`` arguments of the reliable streams for ``node`` (none unless case.reliable_streams)."""
    if not case.reliable_streams:
        return []
    out: list[str] = []
    for key, value in RELIABLE_STREAM_PARAMS.get(node, {}).items():
        out += ['-p', f'{key}:={value}']
    return out


def launch_file() -> Path:
    """The installed self_sensing.launch.yaml (share/tplatform_estimation/launch)."""
    return find_package_share('tplatform_estimation') / 'launch' / LAUNCH_FILE


def launch_nodes(case: Case, workdir: Path, env: dict[str, str]) -> list[NodeRun]:
    """The launch file's node actions with scenario:=S model:=M, as cli/demo.py starts them
    (the recorder, writing workdir/bag, only with ``case.recorder``)."""

    desc = load_launch(launch_file(), {'scenario': case.scenario, 'model': case.model,
                                       'bag': str(workdir / 'bag'),
                                       'record': 'true' if case.recorder else 'false'})
    runs = []
    for action in desc.nodes:
        name = action.name or action.executable
        extra: list[str] = []
        held = held_nodes(action.executable, action.name)
        for node in held:
            args = stream_args(case, node)
            if len(held) > 1:          # a composed process: -p NODE:KEY:=VALUE for each node
                args = [a if a == '-p' else f'{node}:{a}' for a in args]
            extra += args
        argv = [str(executable_path(action)), *action.ros_arguments(), *extra]
        runs.append(NodeRun(name, argv, workdir / 'logs' / f'{name}.log', env))
    return runs


def readme_nodes(case: Case, workdir: Path, env: dict[str, str]) -> list[NodeRun]:
    """The README's robot-PC commands, node by node: each node's parameter file of config/,
    plus scenario:=S and autostart:=true for amplifier_sim and model:=M for pose_estimator,
    nothing else."""
    def node(pkg: str, exe: str, params_file: Path, *values: str) -> NodeRun:
        argv = [str(installed_executable(pkg, exe)), '--ros-args', '--params-file', str(params_file)]
        for v in values:
            argv += ['-p', v]
        return NodeRun(exe, argv + stream_args(case, exe), workdir / 'logs' / f'{exe}.log', env)

    runs = [node('tplatform_hw_sim', 'amplifier_sim', CONFIG / 'hw_sim' / 'amplifier_sim.yaml',
                 f'scenario:={case.scenario}', 'autostart:=true'),
            node('tplatform_estimation', 'capacitance_estimator',
                 CONFIG / 'estimation' / 'capacitance_estimator.yaml'),
            node('tplatform_estimation', 'pose_estimator',
                 CONFIG / 'estimation' / 'pose_estimator.yaml', f'model:={case.model}')]
    if case.recorder:
        runs.append(NodeRun('recorder', [str(installed_executable('tplatform_estimation', 'recorder')),
                                         '--ros-args', '-p', f'output:={workdir / "bag"}'],
                            workdir / 'logs' / 'recorder.log', env))
    return runs


def pipeline_nodes(case: Case, workdir: Path, env: dict[str, str]) -> list[NodeRun]:
    return (launch_nodes if case.mode == 'launch' else readme_nodes)(case, workdir, env)


# --------------------------------------------------------------------------- the probe

def probe_timeout_s(case: Case, no_pose_grace_s: float) -> float:
    """Wall-clock bound of the probe [s]: start-up plus three times the simulated time
    that the longest ending (no pose) needs; the stamps, not this bound, end a normal run."""
    return 180.0 + 3.0 * (case.settle_s + case.duration_s + no_pose_grace_s)


def probe_run(case: Case, workdir: Path, env: dict[str, str], timeout_s: float,
              no_pose_grace_s: float) -> NodeRun:
    argv = [sys.executable, str(PROBE), '--duration', str(case.duration_s),
            '--settle', str(case.settle_s), '--timeout', str(timeout_s),
            '--no-pose-grace', str(no_pose_grace_s), '--save', str(workdir / 'streams.npz')]
    return NodeRun('probe', argv, workdir / 'logs' / 'probe.log', env)


def probe_result(log_text: str) -> dict | None:
    """The probe's JSON line: the last line of its log that parses as an object with 'status'."""
    for line in reversed(log_text.splitlines()):
        if line.startswith('{'):
            try:
                record = json.loads(line)
            except json.JSONDecodeError:
                continue
            if isinstance(record, dict) and 'status' in record:
                return record
    return None


# --------------------------------------------------------------------------- one run

def node_failure(run: NodeRun, tail_lines: int = 12) -> str:
    """'NAME exited with code C; log PATH' and the log's last lines."""
    tail = '\n'.join('    ' + ln for ln in run.log().splitlines()[-tail_lines:])
    return f'{run.name} exited with code {run.proc.returncode}; log {run.log_path}\n{tail}'


def stop_all(runs: list[NodeRun], timeout_s: float = STOP_TIMEOUT_S) -> dict[str, int | None]:
    """SIGINT to every live process at once, then wait; SIGKILL after ``timeout_s``.
    Returns the exit codes (negative: the signal that ended it)."""
    for run in runs:
        if run.alive():
            run.proc.send_signal(signal.SIGINT)
    deadline = time.monotonic() + timeout_s
    for run in runs:
        if run.proc is not None:
            try:
                run.proc.wait(max(0.1, deadline - time.monotonic()))
            except subprocess.TimeoutExpired:
                run.kill()
    return {run.name: None if run.proc is None else run.proc.returncode for run in runs}


def check_built(runs: list[NodeRun]) -> list[str]:
    return [f'{run.name}: {run.argv[0]} does not exist (run ./tplatform bootstrap)'
            for run in runs if run.name != 'probe' and not Path(run.argv[0]).exists()]


def run_case(case: Case, workdir: Path, *, env: dict[str, str] | None = None,
             no_pose_grace_s: float = 30.0, out: TextIO | None = None) -> Measurement:
    """Start the probe, then the pipeline of ``case``; wait for the probe's verdict (or a
    node's death, or the wall-clock bound); stop everything and return the measurement.
    Logs: workdir/logs/<node>.log."""
    workdir = Path(workdir)
    env = workspace_env(env)
    timeout_s = probe_timeout_s(case, no_pose_grace_s)
    probe = probe_run(case, workdir, env, timeout_s, no_pose_grace_s)
    nodes = pipeline_nodes(case, workdir, env)
    m = Measurement(case, 'not started', log_dir=workdir / 'logs')
    missing = check_built(nodes)
    if missing:
        m.errors += missing
        return m
    t0 = time.monotonic()
    try:
        probe.start()
        for run in sorted(nodes, key=lambda r: r.name != 'recorder'):
            run.start()
        m.errors += wait_for_probe(probe, nodes, timeout_s + 30.0)
    finally:
        recorder = [r for r in nodes if r.name == 'recorder']
        m.exit_codes = stop_all([probe] + [r for r in nodes if r not in recorder])
        m.exit_codes.update(stop_all(recorder))
        m.wall_s = time.monotonic() - t0
    result = probe_result(probe.log())
    if result is None:
        m.status = 'no_result'
        m.errors.append(f'the probe printed no result; log {probe.log_path}')
    else:
        m.result = result
        m.status = result['status']
    if out is not None:
        print(m.row(), file=out, flush=True)
    return m


def wait_for_probe(probe: NodeRun, nodes: list[NodeRun], timeout_s: float,
                   poll_s: float = 0.5) -> list[str]:
    """Until the probe exits: a node that dies stops the probe (it prints what it has), a
    probe beyond ``timeout_s`` wall-clock seconds is stopped. Returns what went wrong."""
    errors: list[str] = []
    reported: set[str] = set()
    deadline = time.monotonic() + timeout_s
    while probe.alive():
        dead = [r for r in nodes if not r.alive() and r.name not in reported]
        for run in dead:
            reported.add(run.name)
            errors.append(node_failure(run))
        if dead:
            probe.proc.send_signal(signal.SIGINT)
        if time.monotonic() > deadline:
            errors.append(f'the probe did not finish within {timeout_s:.0f} s; log {probe.log_path}')
            probe.stop(STOP_TIMEOUT_S)
            break
        time.sleep(poll_s)
    if probe.proc.returncode not in (0, None):
        errors.append(node_failure(probe))
    return errors


# --------------------------------------------------------------------------- many runs

def all_cases(duration_s: float, settle_s: float = 2.0, *, scenarios=SCENARIOS, models=MODELS,
              modes=MODES, recorder: bool = False, reliable_streams: bool = False) -> list[Case]:
    """Every mode x scenario x model (mode outermost)."""
    return [Case(mode, s, model, duration_s, settle_s, recorder, reliable_streams)
            for mode in modes for s in scenarios for model in models]


def run_cases(cases: list[Case], workdir: Path, *, env: dict[str, str] | None = None,
              out: TextIO = sys.stdout) -> list[Measurement]:
    """Run the cases one after another (one pipeline at a time), a table row each as it ends."""
    print(TABLE_HEADER, file=out, flush=True)
    return [run_case(case, Path(workdir) / case.name, env=env, out=out) for case in cases]


def table(measurements: list[Measurement]) -> str:
    return '\n'.join([TABLE_HEADER] + [m.row() for m in measurements])


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog='live_accuracy', description=__doc__.split('\n\n')[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter,
                                 epilog='\n\n'.join(__doc__.split('\n\n')[1:]))
    ap.add_argument('--mode', nargs='+', choices=MODES, default=['launch'],
                    help='launch: the launch file; nodes: README node by node (default launch)')
    ap.add_argument('--scenario', nargs='+', choices=SCENARIOS, default=['steps'],
                    help='default steps')
    ap.add_argument('--model', nargs='+', choices=MODELS, default=['EKF3'], help='default EKF3')
    ap.add_argument('--duration', type=float, default=30.0,
                    help='seconds of camera frames compared, after the settle time [s] (default 30)')
    ap.add_argument('--settle', type=float, default=2.0,
                    help='seconds after the first pose left out [s] (default 2)')
    ap.add_argument('--all', action='store_true',
                    help='every scenario x model x mode, one table (else the product of the '
                         'values given to --mode, --scenario, --model)')
    ap.add_argument('--recorder', action='store_true', help='also start the recorder (costs CPU)')
    ap.add_argument('--reliable-streams', action='store_true',
                    help='diagnosis: reliable deep queues driver -> RLS -> EKF (qos_overrides '
                         'parameters) on top of the start mode, so that a loaded machine makes '
                         'the pipeline lag instead of dropping input; not what a user starts')
    ap.add_argument('--keep', type=Path, default=None,
                    help='work folder for the logs (default: a new temporary folder, kept)')
    ap.add_argument('--json', action='store_true', help='also print every measurement as JSON')
    args = ap.parse_args(argv)
    if args.duration <= 0 or args.settle < 0:
        ap.error('--duration must be positive and --settle not negative')
    chosen = {} if args.all else {'modes': args.mode, 'scenarios': args.scenario,
                                  'models': args.model}
    cases = all_cases(args.duration, args.settle, recorder=args.recorder,
                      reliable_streams=args.reliable_streams, **chosen)
    workdir = (args.keep or Path(tempfile.mkdtemp(prefix='tplatform_live_accuracy_'))).resolve()
    workdir.mkdir(parents=True, exist_ok=True)
    # The nodes' environment: DDS on this host, and a leased ROS_DOMAIN_ID of its own unless
    # the caller set one (./tplatform test's), held until the last run ends.
    try:
        with ros_environment(workspace_env()) as env:
            print(f'live_accuracy: {len(cases)} run(s) on ROS_DOMAIN_ID={env["ROS_DOMAIN_ID"]}, '
                  f'ROS_AUTOMATIC_DISCOVERY_RANGE={env["ROS_AUTOMATIC_DISCOVERY_RANGE"]}; '
                  f'launch file {launch_file()}; logs in {workdir}', flush=True)
            measurements = run_cases(cases, workdir, env=env)
    except NoFreeDomain as exc:
        print(f'live_accuracy: {exc}', file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print('live_accuracy: interrupted (the processes of the current run were stopped)',
              file=sys.stderr)
        return 130
    print('\n' + table(measurements))
    for m in measurements:
        for err in m.errors:
            print(f'{m.case.name}: {err}')
        if args.json:
            print(json.dumps({'case': m.case.__dict__, 'status': m.status, 'result': m.result,
                              'exit_codes': m.exit_codes, 'wall_s': round(m.wall_s, 1)}))
    print(f'logs: {workdir}')
    return 0 if all(not m.failures() for m in measurements) else 1


if __name__ == '__main__':
    sys.exit(main())
