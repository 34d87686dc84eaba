#!/usr/bin/env python3
"""Cost and latency of the live pipeline as users start it: the launch file's processes.

Starts the nodes of the installed self_sensing.launch.yaml (amplifier_sim,
capacitance_estimator and pose_estimator, by default composed in one process, and, unless
--no-record, the recorder), exactly as ``./tplatform demo`` and ``ros2 launch`` do
(--separate: the RLS and the EKF in processes of their own, composed:=false), plus an outside listener
(benchmarks/pipeline_probe.py) that knows only standard messages. After a warm-up it
measures for --duration seconds and prints, from one run:

* each process's CPU share (CPU seconds per wall second, 1.0 = one core; psutil), and
  the share of it spent in the numerics (the CPU time the nodes report inside their core
  calls: driver simulation, RLS, EKF), where a node reports it;
* latency from the measurement (the pose's header stamp: the last electrical sample the
  estimate is conditioned on) to the pose's receipt at the listener: p50, p90, p99, max;
* losses in the window: electrical samples lost (RLS lost_samples_total), actuator states
  missing at the EKF (input_missing_total), poses missing at the listener (stamp steps),
  gaps in the recorder's bag (electrical first_sequence; the EKF's state, pose and twist
  by their stamps).

Goals of the service on this machine (printed beside the numbers, never judged here):
three nodes <= 0.6 core, recorder <= 0.2 core, latency p50 <= 1.5 ms and p99 <= 5 ms, zero losses.

Examples:
    ./tplatform exec python benchmarks/bench_pipeline.py --duration 600
    ./tplatform exec python benchmarks/bench_pipeline.py --duration 60 --no-record --model EKF3
    ./tplatform exec python benchmarks/bench_pipeline.py --duration 120 --no-record --separate
    ./tplatform exec python benchmarks/bench_pipeline.py --duration 60 --record-reliability best_effort
"""
from __future__ import annotations

import argparse
import json
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import psutil

from pipeline_probe import NS, STAMP
from tplatform_core import topics
from tplatform_estimation.cli.demo import LAUNCH_FILE, node_environment, start, stop
from tplatform_estimation.launch_yaml import LaunchError, find_package_share, load_launch
from tplatform_estimation.nodes import held_nodes

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent / 'tools'))   # the live-run harness: its bag figures
NODES = ('amplifier_sim', 'capacitance_estimator', 'pose_estimator')
NODE_STATUS = {'amplifier_sim': 'amplifier_sim: driver',
               'capacitance_estimator': 'capacitance_estimator: input /tplatform/electrical',
               'pose_estimator': 'pose_estimator: filter'}
#: The EKF's 1 kHz outputs, counted in the bag by their stamps.
EKF_OUTPUTS = (topics.STATE_TOPIC, topics.POSE_TOPIC, topics.TWIST_TOPIC)
GOAL_NODES_CORES = 0.6
GOAL_RECORDER_CORES = 0.2
GOAL_P50_MS = 1.5
GOAL_P99_MS = 5.0


def cpu_seconds(pid: int) -> float:
    """User + system CPU time of ``pid`` and its children [s]."""
    try:
        proc = psutil.Process(pid)
        total = sum(proc.cpu_times()[:2])
        for child in proc.children(recursive=True):
            total += sum(child.cpu_times()[:2])
        return total
    except psutil.NoSuchProcess:
        return float('nan')


def value(report: dict, status: str, key: str) -> float:
    try:
        return float(report[status][key])
    except (KeyError, ValueError):
        return float('nan')


def missing_by_stamps(stamps_ns: np.ndarray) -> tuple[float, int]:
    """(median stamp step [ns], messages missing between the first and the last stamp at
    that step); (nan, 0) for fewer than two stamps."""
    steps = np.diff(np.sort(stamps_ns))
    if not steps.size:
        return float('nan'), 0
    step = float(np.median(steps))
    return step, int(np.sum(np.maximum(np.round(steps / step) - 1, 0)))


def bag_stamp_gaps(bag: Path, topics: tuple[str, ...]) -> dict[str, tuple[int, int]]:
    """For each topic: (messages in the bag, messages missing by their header stamps)."""
    from rosbags.highlevel import AnyReader  # noqa: PLC0415 - only when a bag was recorded

    out = {}
    with AnyReader([bag]) as reader:
        for topic in topics:
            conns = [c for c in reader.connections if c.topic == topic]
            stamps = np.array([sec * NS + nanosec for _, _, raw in reader.messages(connections=conns)
                               for sec, nanosec in [STAMP.unpack_from(raw, 4)]], dtype=np.int64)
            out[topic] = (stamps.size, missing_by_stamps(stamps)[1])
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog='bench_pipeline', description=__doc__.split('\n\n')[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter,
                                 epilog='\n\n'.join(__doc__.split('\n\n')[1:]))
    ap.add_argument('--duration', type=float, default=600.0, help='seconds measured (default 600)')
    ap.add_argument('--warmup', type=float, default=15.0,
                    help='seconds after the first pose before measuring (default 15)')
    ap.add_argument('--scenario', default='steps', help='amplifier_sim scenario (default steps)')
    ap.add_argument('--model', default='EKF2', choices=('EKF2', 'EKF3'))
    ap.add_argument('--no-record', action='store_true', help='leave the recorder out')
    ap.add_argument('--record-reliability', choices=('publishers', 'best_effort'),
                    help="the recorder's reliability (default: the launch file's)")
    layout = ap.add_mutually_exclusive_group()
    layout.add_argument('--composed', dest='composed', action='store_const', const='true',
                        help='the RLS and the EKF in one process (launch argument '
                             'composed:=true, the default of the launch file)')
    layout.add_argument('--separate', dest='composed', action='store_const', const='false',
                        help='the RLS and the EKF each in its own process (composed:=false)')
    ap.add_argument('--keep', type=Path, help='folder for logs, probe data and bag (default: temporary)')
    args = ap.parse_args(argv)

    work = args.keep or Path(tempfile.mkdtemp(prefix='bench_pipeline_'))
    work.mkdir(parents=True, exist_ok=True)
    bag = work / 'bag'
    path = find_package_share('tplatform_estimation') / 'launch' / LAUNCH_FILE
    values = {'scenario': args.scenario, 'model': args.model, 'bag': str(bag)}
    if args.composed is not None:
        values['composed'] = args.composed
    try:        # a launch file with a record argument: say it; one without always records
        record = {'record': 'false' if args.no_record else 'true'}
        if args.record_reliability:
            record['record_reliability'] = args.record_reliability
        launch = load_launch(path, {**values, **record})
    except LaunchError:
        launch = load_launch(path, values)
    actions = [a for a in launch.nodes if not (args.no_record and a.executable == 'recorder')]
    probe_out = work / 'probe.json'
    started = work / 'probe.started'
    env = node_environment()
    print(f'bench_pipeline: {", ".join(a.executable for a in actions)} + listener; '
          f'scenario {args.scenario}, {args.model}; warm-up {args.warmup:g} s, '
          f'measuring {args.duration:g} s; files in {work}', flush=True)
    runs = [start(a, work) for a in actions]
    probe = subprocess.Popen([sys.executable, str(HERE / 'pipeline_probe.py'),
                              '--warmup', str(args.warmup), '--duration', str(args.duration),
                              '--out', str(probe_out), '--started', str(started)], env=env,
                             stdout=(work / 'probe.log').open('w'), stderr=subprocess.STDOUT)
    # the CPU window follows the listener's: it starts warm-up seconds after the first pose
    cpu0: dict[str, float] = {}
    t0 = t1 = None
    deadline = time.monotonic() + args.warmup + args.duration + 180.0
    while probe.poll() is None and time.monotonic() < deadline:
        time.sleep(0.2)
        if t0 is None and started.exists():
            t0 = time.monotonic()
            cpu0 = {r.node: cpu_seconds(r.proc.pid) for r in runs}
    t1 = time.monotonic()
    cpu1 = {r.node: cpu_seconds(r.proc.pid) for r in runs}
    if probe.poll() is None:
        probe.kill()
    dead = [r.node for r in runs if r.proc.poll() is not None]
    stop(runs)
    codes = {r.node: r.proc.returncode for r in runs}
    if not probe_out.exists():
        print(f'bench_pipeline: the listener wrote nothing (see {work / "probe.log"})')
        return 1
    data = json.loads(probe_out.read_text())
    if data['status'] != 'ok' or t0 is None:
        print(f'bench_pipeline: measurement failed: {data["status"]}; nodes dead: {dead}')
        return 1
    wall = t1 - t0
    print(f'\nCPU over {wall:.1f} s (1.0 = one core of {psutil.cpu_count()}):')
    print(f'  {"process":24s} {"CPU":>7s} {"numerics":>9s}')
    start_d, end_d = data['diagnostics_start'], data['diagnostics_end']
    three = 0.0
    for r in runs:
        share = (cpu1[r.node] - cpu0[r.node]) / wall
        held = held_nodes(r.action.executable, r.action.name)
        held_status = [NODE_STATUS[n] for n in held if n in NODE_STATUS]
        numerics = float('nan')
        if held_status:
            three += share
            # cpu_time_total is the process's CPU clock, the same for every node it holds
            d_cpu = max(value(end_d, st, 'cpu_time_total [s]') - value(start_d, st, 'cpu_time_total [s]')
                        for st in held_status)
            d_num = 0.0
            for status in held_status:
                d_num += (value(end_d, status, 'numerics_time_total [s]')
                          - value(start_d, status, 'numerics_time_total [s]'))
            numerics = d_num / d_cpu if d_cpu > 0 else float('nan')
        num_text = 'n/a' if np.isnan(numerics) else f'{100 * numerics:7.1f} %'
        label = r.node if len(held) == 1 else f'{r.node} ({" + ".join(held)})'
        print(f'  {label:24s} {share:7.3f} {num_text:>9s}')
    print(f'  {"three nodes":24s} {three:7.3f}   (goal <= {GOAL_NODES_CORES}; recorder <= {GOAL_RECORDER_CORES})')

    lat = np.asarray(data['latency_ns'], dtype=np.float64) * 1e-6
    stamps = np.asarray(data['stamp_ns'], dtype=np.int64)
    step, missing = missing_by_stamps(stamps)
    if lat.size:
        p50, p90, p99 = np.percentile(lat, [50, 90, 99])
        print(f'\nlatency measurement -> pose at the listener [ms] over {lat.size} poses: '
              f'p50 {p50:.2f}  p90 {p90:.2f}  p99 {p99:.2f}  max {lat.max():.2f}   '
              f'(goal p50 <= {GOAL_P50_MS}, p99 <= {GOAL_P99_MS})')
    rls, ekf = NODE_STATUS['capacitance_estimator'], NODE_STATUS['pose_estimator']

    def delta(status: str, key: str) -> str:
        d = value(end_d, status, key) - value(start_d, status, key)
        return 'n/a' if np.isnan(d) else f'{d:.0f} (since start {value(end_d, status, key):.0f})'

    print('\nlosses in the window:')
    print(f'  electrical samples lost (RLS):      {delta(rls, "lost_samples_total")}')
    print(f'  actuator states missing (EKF):      {delta(ekf, "input_missing_total")}')
    print(f'  poses missing at the listener:      {missing} (pose period {step * 1e-6:.3f} ms)')
    if not args.no_record and bag.exists():
        from live_pipeline.figures import bag_gaps  # noqa: PLC0415 - from tools/ (path above)
        blocks, _, gap = bag_gaps(bag)
        print(f'  samples missing in the bag:         {gap} ({blocks} electrical blocks recorded)')
        # the whole bag, start-up included: the EKF's missing inputs are missing there too
        for topic, (n, gone) in bag_stamp_gaps(bag, EKF_OUTPUTS).items():
            print(f'  {topic.rsplit("/", 1)[-1] + " missing in the bag:":36s}{gone} '
                  f'({n} recorded over the whole run)')
    if dead:
        print(f'\nnodes that died during the run: {", ".join(dead)}')
    bad = {n: c for n, c in codes.items() if c != 0}
    print(f'exit codes: {codes}' + ('' if not bad else '  <- not clean'))
    return 0 if not dead else 1


if __name__ == '__main__':
    sys.exit(main())
