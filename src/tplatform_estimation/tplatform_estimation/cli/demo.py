"""Live demo: the processes of self_sensing.launch.yaml on the default scenario, then a summary.

Starts the simulated amplifier, the RLS node, the EKF node and a recorder as
separate processes (read from the installed launch file, so ``ros2 launch`` on a
robot PC runs the very same set), lets them run, stops them, and prints what
pose_estimator ran (model, integrator, update rate, noise source and calibration,
as the node reports them), the messages the bag holds, and the pose RMS error of
the live estimate against the simulated camera, with the paths of the bag and the
plot it wrote. A run without a valid estimate says why (a node that died, an input
that never arrived, the filter's last diagnostics) and exits with code 1.

With ``--namespace robot_a`` every node runs in /robot_a (topics /robot_a/tplatform/...,
statuses robot_a/pose_estimator: ...) and the summary reads that namespace's topics and
statuses from the bag.
"""
from __future__ import annotations

import argparse
import os
import signal
import subprocess
import sys
import time
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any
from rosbags.highlevel import AnyReader
import numpy as np

from tplatform_core import bagio, topics
from tplatform_core.ros.diagnostics import qualified_node_name, status_name
from tplatform_core.topics import DIAGNOSTICS_TOPIC
from tplatform_estimation.launch_yaml import LaunchError, NodeAction, find_package_share, load_launch
from tplatform_estimation.nodes import held_nodes, holding
from tplatform_estimation.evaluation.metrics import pose_rms_errors

LAUNCH_FILE = 'self_sensing.launch.yaml'

POSE_NODE = 'pose_estimator'
RLS_NODE = 'capacitance_estimator'
FILTER_TASK = 'filter'
STARTUP_LINE = 'estimating [q; q_dot] with'
STARTED_MARK = '[INFO]'
NOT_REPORTED = 'not reported'
LEVEL_NAMES = {0: 'OK', 1: 'WARN', 2: 'ERROR', 3: 'STALE'}
# What pose_estimator ran: (label, key of its filter status on /diagnostics).
RAN_KEYS = (
    ('model', 'model'),
    ('integrator', 'integrator'),
    ('update rate [Hz]', 'update_rate [Hz]'),
    ('noise source', 'noise_source'),
    ('calibration', 'calibration'),
    ('calibration files', 'calibration_files'),
    ('configuration warnings', 'configuration_warnings'),
)
LOG_TAIL_LINES = 15
POLL_PERIOD = 0.5       # how often the demo looks for a node that died [s]
PROGRESS_PERIOD = 5.0   # how often it says how long is left [s]


# --------------------------------------------------------------------------- processes

@dataclass
class Running:
    action: NodeAction
    proc: subprocess.Popen
    log: Path
    died: bool = False      # exited before the demo stopped it

    @property
    def node(self) -> str:
        return self.action.name or self.action.executable


def executable_path(action: NodeAction) -> Path:
    """install/PKG/lib/PKG/EXE: the file that ``ros2 run PKG EXE`` starts."""
    share = find_package_share(action.package)
    return share.parent.parent / 'lib' / action.package / action.executable


def read_log(path: Path) -> str:
    return path.read_text(errors='replace') if path.exists() else ''


def not_built_reason(run: Running) -> str | None:
    text = read_log(run.log)
    if 'ModuleNotFoundError' in text and 'tplatform' in text:
        line = next((ln for ln in text.splitlines() if 'ModuleNotFoundError' in ln), '')
        return f'{run.action.package}/{run.action.executable} is not built yet ({line.strip()})'
    return None


def node_environment(base: dict[str, str] | None = None) -> dict[str, str]:
    """The environment of the started nodes: DDS discovery stays on this host
    (ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST) unless the caller set it otherwise."""
    env = dict(os.environ if base is None else base)
    env.setdefault('ROS_AUTOMATIC_DISCOVERY_RANGE', 'LOCALHOST')
    return env


def start(action: NodeAction, log_dir: Path) -> Running:
    exe = executable_path(action)
    if not exe.exists():
        raise SystemExit(f'demo: {action.package}/{action.executable} is not built yet '
                         f'(no {exe}); run ./tplatform bootstrap')
    log = log_dir / f'{action.name or action.executable}.log'
    handle = log.open('w')
    proc = subprocess.Popen([str(exe), *action.ros_arguments()], stdout=handle,
                            stderr=subprocess.STDOUT, env=node_environment())
    return Running(action, proc, log)


def stop(runs: list[Running], timeout: float = 15.0) -> None:
    for run in runs:
        if run.proc.poll() is None:
            run.proc.send_signal(signal.SIGINT)
    deadline = time.monotonic() + timeout
    for run in runs:
        try:
            run.proc.wait(max(0.1, deadline - time.monotonic()))
        except subprocess.TimeoutExpired:
            run.proc.kill()
            run.proc.wait()


def run_for(runs: list[Running], duration: float) -> list[Running]:
    """Let the nodes run for ``duration`` [s]; the nodes that died (then at once)."""
    t_end = time.monotonic() + duration
    next_progress = time.monotonic() + PROGRESS_PERIOD
    while (left := t_end - time.monotonic()) > 0.0:
        time.sleep(min(POLL_PERIOD, left))
        dead = [r for r in runs if r.proc.poll() is not None]
        if dead:
            for r in dead:
                r.died = True
            return dead
        if time.monotonic() >= next_progress and t_end - time.monotonic() > 0.5:
            next_progress += PROGRESS_PERIOD
            print(f'demo: running, {t_end - time.monotonic():.0f} s left', flush=True)
    return []


# --------------------------------------------------------------------------- what a run left

@dataclass(frozen=True)
class Status:
    """One DiagnosticStatus: level 0 OK, 1 WARN, 2 ERROR, 3 STALE; values as KeyValue text."""

    name: str
    level: int
    message: str
    values: Mapping[str, str] = field(default_factory=dict)

    @property
    def level_name(self) -> str:
        return LEVEL_NAMES.get(self.level, f'level {self.level}')

    def value(self, key: str) -> str:
        return self.values.get(key, NOT_REPORTED)


@dataclass(frozen=True)
class NodeExit:
    """How a node ended: ``code`` None while it still runs; ``died`` before the demo stopped it."""

    node: str
    code: int | None
    died: bool


@dataclass(frozen=True)
class RunRecord:
    """What a demo run left behind, as the summary and the explanation read it."""

    counts: Mapping[str, int]            # messages per topic in the bag
    valid_states: int                    # tplatform/state messages with valid true
    statuses: Mapping[str, Status]       # the last diagnostics status of each name
    exits: Sequence[NodeExit] = ()
    logs: Mapping[str, str] = field(default_factory=dict)   # node -> its log text
    bag_problems: Sequence[str] = ()     # the bag is missing or partly unreadable
    namespace: str = '/'                 # of the nodes (launch argument namespace)

    def topic(self, name: str) -> str:
        """The fully qualified name of a topic of topics (tplatform/state) in the run's namespace."""
        return topics.qualified(name, self.namespace)

    def count(self, topic: str) -> int:
        """Messages in the bag of ``topic``: a relative name is taken in the run's namespace."""
        return int(self.counts.get(self.topic(topic), 0))

    @property
    def filter_status(self) -> Status | None:
        return self.statuses.get(status_name(self.namespace, POSE_NODE, FILTER_TASK))

    def started(self, node: str) -> bool:
        """Whether the node got as far as logging (its first INFO line comes once it runs)."""
        return STARTED_MARK in self.logs.get(node, '')


def status_from_msg(msg: Any) -> Status:
    """A diagnostic_msgs/DiagnosticStatus (rclpy or rosbags object) -> Status."""
    return Status(str(msg.name), int(msg.level), str(msg.message),
                  {str(kv.key): str(kv.value) for kv in msg.values})


def last_statuses(arrays: Iterable[Any]) -> dict[str, Status]:
    """The last status of each name in a sequence of DiagnosticArray messages."""
    out: dict[str, Status] = {}
    for arr in arrays:
        for st in arr.status:
            status = status_from_msg(st)
            out[status.name] = status
    return out


def startup_line(log: str) -> str | None:
    """pose_estimator's start-up INFO line, from 'estimating [q; q_dot] with' on."""
    for line in log.splitlines():
        at = line.find(STARTUP_LINE)
        if at >= 0:
            return line[at:].strip()
    return None


def log_tail(text: str, lines: int = LOG_TAIL_LINES) -> list[str]:
    return text.rstrip().splitlines()[-lines:] if text.strip() else []


def to_int(text: str | None) -> int | None:
    try:
        return int(float(text)) if text is not None else None
    except ValueError:
        return None


# --------------------------------------------------------------------------- what it ran

def ran_lines(rec: RunRecord) -> list[str]:
    """What pose_estimator ran, from its filter status on /diagnostics and its start-up line."""
    status = rec.filter_status
    source = ('its /diagnostics' if status is not None else
              'no /diagnostics in the bag' if DIAGNOSTICS_TOPIC not in rec.counts else
              'no filter status on /diagnostics')
    lines = [f'{POSE_NODE} ran ({source}):']
    width = max(len(label) for label, _ in RAN_KEYS) + 1
    for label, key in RAN_KEYS:
        value = status.value(key) if status is not None else NOT_REPORTED
        lines.append(f'  {label + ":":<{width}} {value if value.strip() else "none"}')
    line = startup_line(rec.logs.get(POSE_NODE, ''))
    lines.append(f'  {"log:":<{width}} {line or NOT_REPORTED}')
    return lines


def counts_line(rec: RunRecord) -> str:
    return (f'messages: {rec.topic(topics.STATE)} {rec.count(topics.STATE)} '
            f'({rec.valid_states} valid), {rec.topic(topics.POSE)} {rec.count(topics.POSE)}, '
            f'{rec.topic(topics.ACTUATOR_STATE)} {rec.count(topics.ACTUATOR_STATE)}, '
            f'camera frames {rec.count(topics.GROUND_TRUTH)}')


# --------------------------------------------------------------------------- why no estimate

def exit_lines(rec: RunRecord) -> list[str]:
    """The nodes that died during the run, with the last lines of their logs."""
    lines = []
    for ex in rec.exits:
        if not ex.died:
            continue
        lines.append(f'{ex.node} died during the run (exit code {ex.code}); the end of its log:')
        lines += [f'    {ln}' for ln in log_tail(rec.logs.get(ex.node, ''))] or ['    (empty)']
    return lines


def not_started_lines(rec: RunRecord) -> list[str]:
    """The nodes that were still starting (no INFO line yet) when the demo stopped them."""
    slow = [ex.node for ex in rec.exits if not ex.died and not rec.started(ex.node)]
    if not slow:
        return []
    return [f'{", ".join(slow)} had not finished starting when stopped (no INFO line in '
            f'{"their logs" if len(slow) > 1 else "its log"}); a longer --duration gives them time']


def rls_lines(rec: RunRecord) -> list[str]:
    """Why no tplatform/actuator_state arrived: capacitance_estimator's last statuses."""
    prefix = f'{qualified_node_name(rec.namespace, RLS_NODE)}:'
    rls = [s for name, s in sorted(rec.statuses.items()) if name.startswith(prefix)]
    if rls:
        return [f'  {s.name}: {s.level_name}: {s.message}' for s in rls]
    if DIAGNOSTICS_TOPIC not in rec.counts:
        return [f'  ({RLS_NODE}\'s diagnostics are not in the bag)']
    return [f'  {RLS_NODE} reported no diagnostics']


def received_input(rec: RunRecord) -> bool:
    """Whether pose_estimator got tplatform/actuator_state: its own count when it reported
    one, else the bag's."""
    status = rec.filter_status
    received = to_int(status.values.get('messages_total')) if status is not None else None
    return received > 0 if received is not None else rec.count(topics.ACTUATOR_STATE) > 0


def ran(rec: RunRecord, node: str) -> bool:
    """The node started and did not die."""
    return rec.started(node) and not any(ex.died for ex in rec.exits if ex.node == node)


def input_lines(rec: RunRecord) -> list[str]:
    """When pose_estimator ran but got no input: what capacitance_estimator reported."""
    if not ran(rec, POSE_NODE) or received_input(rec):
        return []
    lines = [f'{POSE_NODE} never received {rec.topic(topics.ACTUATOR_STATE)}; {RLS_NODE} reported:']
    lines += rls_lines(rec)
    if rec.counts and rec.count(topics.ELECTRICAL) == 0:
        source = ('amplifier_sim' if any(ex.node == 'amplifier_sim' for ex in rec.exits)
                  else 'the amplifier driver (no simulator started)')
        lines.append(f'  the bag has no {rec.topic(topics.ELECTRICAL)} either: '
                     f'{source} published nothing')
    return lines


def filter_lines(rec: RunRecord) -> list[str]:
    """pose_estimator's last diagnostics, or the end of its log when there are none."""
    status = rec.filter_status
    if status is None and not rec.started(POSE_NODE):
        return []
    if status is None:
        where = ('the bag has no /diagnostics (the recorder did not record it)'
                 if DIAGNOSTICS_TOPIC not in rec.counts else
                 f'{POSE_NODE} published no filter status on /diagnostics')
        tail = log_tail(rec.logs.get(POSE_NODE, ''), 5)
        return [f'{where}; the end of its log:'] + ([f'    {ln}' for ln in tail] or ['    (empty)'])
    return [f'{POSE_NODE}\'s last status: {status.level_name}: {status.message}',
            f'  recoveries_total: {status.value("recoveries_total")}, '
            f'last_recovery: {status.value("last_recovery")}']


def explain_no_estimate(rec: RunRecord) -> list[str]:
    """Why a run published no valid estimate: dead nodes, a missing input, the filter's
    last report. Plain text lines, most telling first."""
    lines = [f'no valid estimate: {rec.count(topics.STATE)} {rec.topic(topics.STATE)} messages, '
             f'{rec.valid_states} of them valid; {rec.count(topics.POSE)} '
             f'{rec.topic(topics.POSE)} messages']
    lines += [f'bag: {p}' for p in rec.bag_problems]
    lines += exit_lines(rec)
    lines += not_started_lines(rec)
    lines += input_lines(rec)
    lines += filter_lines(rec)
    return lines


def stop_notes(rec: RunRecord) -> list[str]:
    """Nodes that ran, then ended with an error when the demo stopped them."""
    return [f'note: {ex.node} exited with code {ex.code} when stopped (see its log)'
            for ex in rec.exits if not ex.died and ex.code not in (0, None) and rec.started(ex.node)]


# --------------------------------------------------------------------------- the bag

@dataclass
class BagContent:
    counts: dict[str, int] = field(default_factory=dict)
    valid_states: int = 0
    statuses: dict[str, Status] = field(default_factory=dict)
    t_camera: list[float] = field(default_factory=list)
    q_camera: list[Any] = field(default_factory=list)
    t_est: list[float] = field(default_factory=list)
    q_est: list[Any] = field(default_factory=list)
    problems: list[str] = field(default_factory=list)


def bag_topic_counts(bag: Path) -> dict[str, int] | None:
    """Messages per topic from the bag's index; None when it cannot be read."""
    try:
        with AnyReader([bag], default_typestore=bagio.typestore()) as reader:
            counts: dict[str, int] = {}
            for conn in reader.connections:
                counts[conn.topic] = counts.get(conn.topic, 0) + int(conn.msgcount)
            return counts
    except Exception:  # noqa: BLE001 - rosbags raises several unrelated types on bad files
        return None


def read_bag(bag: Path, namespace: str = '/') -> BagContent:
    """Message counts, valid states, camera and estimated poses (of the platform in
    ``namespace``), last diagnostics."""
    content = BagContent()
    if not bag.exists():
        content.problems.append(f'{bag} was not written (see the recorder\'s log)')
        return content
    indexed = bag_topic_counts(bag)
    camera = topics.qualified(topics.GROUND_TRUTH, namespace)
    state = topics.qualified(topics.STATE, namespace)
    decoded = (camera, state, DIAGNOSTICS_TOPIC)
    wanted = None if indexed is None else [t for t in decoded if t in indexed]
    counts: dict[str, int] = {}
    arrays = []
    try:
        for rec in bagio.read_messages(bag, topics=wanted, problems=content.problems):
            counts[rec.topic] = counts.get(rec.topic, 0) + 1
            if rec.topic == DIAGNOSTICS_TOPIC:
                arrays.append(rec.msg)
                continue
            if rec.topic not in (camera, state):
                continue
            t = bagio.stamp_ns(rec.msg.header.stamp) * 1e-9
            if rec.topic == camera:
                content.t_camera.append(t)
                content.q_camera.append(np.asarray(rec.msg.q))
            elif rec.msg.valid:
                content.t_est.append(t)
                content.q_est.append(np.asarray(rec.msg.q))
    except bagio.BagError as exc:
        content.problems.append(str(exc))
    content.counts = indexed if indexed is not None else counts
    content.valid_states = len(content.t_est)
    content.statuses = last_statuses(arrays)
    return content


# --------------------------------------------------------------------------- the summary

def pose_error_lines(content: BagContent, out: Path) -> list[str]:
    """Pose RMS error of the valid tplatform/state against tplatform/ground_truth; writes the plot."""

    order = np.argsort(content.t_est)
    t_est, q_est = np.asarray(content.t_est)[order], np.asarray(content.q_est)[order]
    t_camera, q_camera = np.asarray(content.t_camera), np.asarray(content.q_camera)
    err = pose_rms_errors(t_camera, q_camera, t_est, q_est, skip_s=1.0)
    png = plot_poses(t_camera, q_camera, t_est, q_est, err, out)
    return [f'compared: {err.samples} camera frames',
            f'pose RMS error vs simulated camera: q_x {err.q_x_mm:.3f} mm, q_y {err.q_y_mm:.3f} mm, '
            f'alpha {err.alpha_deg:.3f} deg',
            f'plot: {png}']


def plot_poses(t_camera: Any, q_camera: Any, t_est: Any, q_est: Any, err: Any, out: Path) -> Path:
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(3, 1, figsize=(9, 7), sharex=True)
    t0 = t_camera[0]
    scale = (1e3, 1e3, np.degrees(1.0))
    for ax, j, label in zip(axes, range(3), ('q_x [mm]', 'q_y [mm]', 'alpha [deg]')):
        ax.plot(t_camera - t0, q_camera[:, j] * scale[j], 'k--', lw=1, label='camera')
        ax.plot(t_est - t0, q_est[:, j] * scale[j], lw=1, label='self-sensing (live)')
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
    axes[0].legend(loc='best')
    axes[-1].set_xlabel('time [s]')
    fig.suptitle(f'Live demo: RMS q_x {err.q_x_mm:.2f} mm, q_y {err.q_y_mm:.2f} mm, '
                 f'alpha {err.alpha_deg:.2f} deg')
    fig.tight_layout()
    png = out / 'demo_pose.png'
    fig.savefig(png, dpi=110)
    plt.close(fig)
    return png


def summarise(bag: Path, out: Path, runs: Sequence[Running], namespace: str = '/',
              sim: bool = True) -> int:
    """Print what ran, the message counts and the pose error (or why there is none);
    0 when valid estimates were compared with the camera and no node died. Without the
    simulator (``sim`` false) a run without camera frames is not a failure: the driver has
    no camera, so there is nothing to compare with."""
    content = read_bag(bag, namespace)
    # a composed process stands for each of its nodes: its exit and its log are theirs
    held = [(r, name) for r in runs for name in held_nodes(r.action.executable, r.action.name)]
    rec = RunRecord(content.counts, content.valid_states, content.statuses,
                    [NodeExit(name, r.proc.poll(), r.died) for r, name in held],
                    {name: read_log(r.log) for r, name in held}, content.problems, namespace)
    print('\n=== T-Platform self-sensing demo ===')
    for line in ran_lines(rec) + [counts_line(rec)] + stop_notes(rec):
        print(line)
    if not content.t_est:
        for line in explain_no_estimate(rec):
            print(f'demo: {line}')
        print(f'bag:  {bag}\nlogs: {out / "logs"}')
        return 1
    if not content.t_camera:
        camera = rec.topic(topics.GROUND_TRUTH)
        print(f'demo: the simulated camera published no {camera}: nothing to compare'
              if sim else f'demo: no {camera} (no simulator): pose error not measured')
        for line in exit_lines(rec):
            print(line)
        print(f'bag:  {bag}')
        return 1 if sim or any(ex.died for ex in rec.exits) else 0
    for line in pose_error_lines(content, out) + exit_lines(rec):
        print(line)
    print(f'bag:  {bag}')
    return 1 if any(ex.died for ex in rec.exits) else 0


# --------------------------------------------------------------------------- command line

EPILOG = """\
The options are the launch file's arguments (sim, namespace, use_sim_time, scenario, seed,
model, integrator; default: the launch file's); record is always true and bag the run's own
folder, since the summary reads that bag.

examples:
  ./tplatform demo --scenario steps --duration 40 --model EKF3
  ./tplatform demo --namespace robot_a --integrator rk45 --seed 3
  ./tplatform demo --no-sim --duration 60     # while the driver (or bag_player BAG) publishes
"""


def parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(
        prog='tplatform demo', description=__doc__,
        formatter_class=argparse.RawDescriptionHelpFormatter, epilog=EPILOG)
    ap.add_argument('--scenario', default=None, help='amplifier_sim scenario (default: the launch file\'s)')
    ap.add_argument('--seed', default=None, help='seed of the simulated noise (default: the launch file\'s)')
    ap.add_argument('--model', default=None, help='EKF2 or EKF3 (default: the launch file\'s)')
    ap.add_argument('--integrator', default=None,
                    help='pose_estimator integrator: auto, fwe, rk4, rk45, rosenbrock '
                         '(default: the launch file\'s)')
    ap.add_argument('--namespace', default=None, metavar='NS',
                    help='namespace of every node, e.g. robot_a (default: the launch file\'s, the root)')
    ap.add_argument('--sim', action=argparse.BooleanOptionalAction, default=None,
                    help='start amplifier_sim (default: the launch file\'s, yes); --no-sim: the '
                         'amplifier driver or a bag_player started by you publishes the samples, '
                         'and without its camera the pose error is not measured')
    ap.add_argument('--use-sim-time', action='store_true',
                    help='use_sim_time:=true for every node; needs --no-sim and a /clock '
                         'publisher of yours (the simulator paces on the node clock)')
    ap.add_argument('--duration', type=float, default=30.0, help='seconds to run (default 30)')
    ap.add_argument('--out', type=Path, default=None, help='output folder (default out/demo_<time>)')
    ap.add_argument('--launch', type=Path, default=None, help='launch file (default: the installed one)')
    return ap


def launch_overrides(args: argparse.Namespace, bag: Path) -> dict[str, str]:
    """The launch arguments of a demo run: the options given, a recorder into ``bag``."""
    overrides = {'bag': str(bag), 'record': 'true'}
    for key in ('scenario', 'seed', 'model', 'integrator', 'namespace'):
        if getattr(args, key) is not None:
            overrides[key] = str(getattr(args, key))
    if args.sim is not None:
        overrides['sim'] = 'true' if args.sim else 'false'
    if args.use_sim_time:
        overrides['use_sim_time'] = 'true'
    return overrides


def main(argv: list[str] | None = None) -> int:
    ap = parser()
    args = ap.parse_args(argv)
    if args.use_sim_time and args.sim is not False:
        ap.error('--use-sim-time needs --no-sim: nothing here publishes /clock, and the '
                 'simulator paces on the node clock, so it would never start')
    out = (args.out or Path('out') / time.strftime('demo_%Y%m%d_%H%M%S')).resolve()
    (out / 'logs').mkdir(parents=True, exist_ok=True)
    bag = out / 'bag'
    try:
        launch_file = args.launch or find_package_share('tplatform_estimation') / 'launch' / LAUNCH_FILE
        desc = load_launch(launch_file, launch_overrides(args, bag))
    except LaunchError as exc:
        print(f'demo: {exc}', file=sys.stderr)
        return 2
    pose = holding(desc.nodes, POSE_NODE)
    namespace = topics.normalise_namespace(pose.namespace if pose is not None else None)
    sim = desc.node('amplifier_sim') is not None
    print(f'demo: {launch_file} -> {", ".join(n.executable for n in desc.nodes)}; '
          + (f'scenario {desc.values.get("scenario")}' if sim else 'no simulator')
          + f', namespace {namespace}, {args.duration:.0f} s; logs in {out / "logs"}')
    if not sim:
        print(f'demo: start the amplifier driver (or bag_player BAG --namespace {namespace}) '
              f'now: the estimators wait for {topics.qualified(topics.ELECTRICAL, namespace)}')

    # The recorder starts first and stops last, so the bag holds the whole run.
    order = sorted(desc.nodes, key=lambda n: n.executable != 'recorder')
    runs: list[Running] = []
    try:
        for action in order:
            runs.append(start(action, out / 'logs'))
        for r in run_for(runs, args.duration):
            print(f'demo: {not_built_reason(r) or f"{r.node} exited with code {r.proc.returncode}"}; '
                  'stopping', file=sys.stderr)
    except KeyboardInterrupt:
        print('demo: interrupted, stopping', file=sys.stderr)
    finally:
        recorder = [r for r in runs if r.action.executable == 'recorder']
        stop([r for r in runs if r not in recorder])
        time.sleep(0.5)
        stop(recorder)
    if any(r.died and not_built_reason(r) for r in runs):
        return 3
    return summarise(bag, out, runs, namespace, sim)


if __name__ == '__main__':
    sys.exit(main())
