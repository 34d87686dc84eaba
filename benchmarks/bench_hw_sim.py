"""Benchmarks of the simulated hardware (tplatform_hw_sim); prints numbers, asserts nothing.

offline: simulation speed of the core (plant + electrical at 10 kHz output), with and
         without writing the bag; target at least 10x faster than real time.
live:    starts the installed amplifier_sim node for --seconds (default 60) and measures, from
         a subscriber in this process: blocks received, sequence gaps, the node's own publishing
         lag p50/p99/max (from /diagnostics), receive lag, and the node's CPU share.

Examples:
    ./tplatform exec python benchmarks/bench_hw_sim.py offline --seconds 20
    ./tplatform exec python benchmarks/bench_hw_sim.py live --seconds 60
"""
from __future__ import annotations

import argparse
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]


def bench_offline(args: argparse.Namespace) -> None:
    from tplatform_hw_sim.offline import simulate_to_bag
    from tplatform_hw_sim.parameters import load_values
    from tplatform_hw_sim.simulator import HardwareSimulator, blocks_for

    overrides = {'scenario': args.scenario}
    if args.plant:
        overrides['plant_file'] = args.plant
    values = load_values(None, overrides)
    sim = HardwareSimulator(values)
    sim.next_block()                       # compile / load the numba cache
    n_blocks = blocks_for(args.seconds, values)
    # wall time depends on what else runs on the machine; CPU time of this process does less
    t0, c0 = time.perf_counter(), time.process_time()
    for _ in range(n_blocks):
        sim.next_block()
    core, core_cpu = time.perf_counter() - t0, time.process_time() - c0
    sim_s = n_blocks * sim.n * sim.ts
    print(f'offline core ({args.scenario}, {sim_s:.1f} s simulated, {sim.n_sub} electrical '
          f'substeps, {sim.plant_sub} plant step per sample, '
          f"{sim.counters.as_dict()['samples_plant_refined']} samples refined): "
          f'{core:.3f} s wall = {sim_s / core:.1f}x real time; {core_cpu:.3f} s CPU = '
          f'{sim_s / core_cpu:.1f}x ({core_cpu / (n_blocks * sim.n) * 1e6:.2f} us CPU per sample)')
    with tempfile.TemporaryDirectory() as tmp:
        t0, c0 = time.perf_counter(), time.process_time()
        summary = simulate_to_bag(values, Path(tmp) / 'bag', args.seconds)
        full, full_cpu = time.perf_counter() - t0, time.process_time() - c0
        size = sum(f.stat().st_size for f in (Path(tmp) / 'bag').rglob('*') if f.is_file())
    print(f'offline to bag (MCAP, zstd): {full:.3f} s wall = {sim_s / full:.1f}x real time; '
          f'{full_cpu:.3f} s CPU = {sim_s / full_cpu:.1f}x; {summary.messages} messages, '
          f'{size / 1e6:.2f} MB ({size / sim_s / 1e3:.0f} kB/s)')
    load = os.getloadavg()[0]
    print(f'load average during the run: {load:.1f} on {os.cpu_count()} cores')


def _cpu_seconds(pid: int) -> float:
    fields = Path(f'/proc/{pid}/stat').read_text().rsplit(')', 1)[1].split()
    ticks = os.sysconf('SC_CLK_TCK')
    return (int(fields[11]) + int(fields[12])) / ticks      # utime + stime


def bench_live(args: argparse.Namespace) -> None:
    import rclpy
    from diagnostic_msgs.msg import DiagnosticArray
    from rclpy.executors import SingleThreadedExecutor
    from rclpy.qos import QoSProfile, ReliabilityPolicy
    from tplatform_interfaces.msg import ElectricalSamples

    exe = ROOT / 'install' / 'tplatform_hw_sim' / 'lib' / 'tplatform_hw_sim' / 'amplifier_sim'
    argv = [str(exe), '--ros-args', '--params-file',
            str(ROOT / 'config' / 'hw_sim' / 'amplifier_sim.yaml'), '-p',
            f'scenario:={args.scenario}', '-p', 'autostart:=true']
    if args.plant:
        argv += ['-p', f'plant_file:={Path(args.plant).resolve()}']
    env = dict(os.environ)
    env.setdefault('ROS_AUTOMATIC_DISCOVERY_RANGE', 'LOCALHOST')
    proc = subprocess.Popen(argv, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                            text=True)
    rclpy.init()
    node = rclpy.create_node('bench_hw_sim_listener')
    seqs: list[int] = []
    recv_lag: list[float] = []
    diag: list[dict[str, str]] = []
    block_ns = [0]

    def on_block(msg: ElectricalSamples) -> None:
        now = node.get_clock().now().nanoseconds
        stamp = msg.header.stamp.sec * 10**9 + msg.header.stamp.nanosec
        n = len(msg.voltage_1)
        block_ns[0] = int(round(n * msg.sample_period * 1e9))
        seqs.append(msg.first_sequence)
        recv_lag.append((now - stamp - block_ns[0]) / 1e9)

    def on_diag(msg: DiagnosticArray) -> None:
        for st in msg.status:
            if st.name.startswith('amplifier_sim'):
                diag.append({kv.key: kv.value for kv in st.values})

    # best effort like the publisher, with a deep reader history so that a busy machine
    # delays this subscriber's callbacks instead of overwriting samples
    qos = QoSProfile(depth=500, reliability=ReliabilityPolicy.BEST_EFFORT)
    node.create_subscription(ElectricalSamples, '/tplatform/electrical', on_block, qos)
    node.create_subscription(DiagnosticArray, '/diagnostics', on_diag, 10)
    ex = SingleThreadedExecutor()
    ex.add_node(node)
    # wait for the first block (start-up: imports, numba cache, plant equilibrium)
    deadline = time.monotonic() + 120.0
    while not seqs and time.monotonic() < deadline and proc.poll() is None:
        ex.spin_once(timeout_sec=0.1)
    if not seqs:
        proc.terminate()
        print('live: no block received; node output:\n' + (proc.stdout.read() or ''))
        return
    seqs.clear()
    recv_lag.clear()
    diag.clear()
    # spin() in a thread keeps up with a few thousand messages/s; spin_once in a loop does not
    import threading
    spinner = threading.Thread(target=ex.spin, daemon=True)
    cpu0, wall0 = _cpu_seconds(proc.pid), time.monotonic()
    spinner.start()
    time.sleep(args.seconds)
    cpu1, wall1 = _cpu_seconds(proc.pid), time.monotonic()
    ex.shutdown(timeout_sec=1.0)
    proc.send_signal(subprocess.signal.SIGINT)
    try:
        proc.wait(10)
    except subprocess.TimeoutExpired:
        proc.kill()
    node.destroy_node()
    rclpy.shutdown()
    s = np.array(seqs, dtype=np.int64)
    d = np.diff(s)
    n = d[0] if d.size else 0
    gaps = int(np.sum(d != n)) if d.size else 0
    missing = int(np.sum(np.maximum(d - n, 0)) // n) if d.size and n else 0
    lag = np.array(recv_lag) * 1e3
    wall = wall1 - wall0
    print(f'live ({args.scenario}, {wall:.1f} s): {s.size} blocks received '
          f'({s.size / wall:.1f} per s), sequence gaps {gaps} ({missing} blocks missing at '
          f'the subscriber)')
    print(f'  receive lag after block complete [ms]: p50 {np.percentile(lag, 50):.3f}, '
          f'p99 {np.percentile(lag, 99):.3f}, max {lag.max():.3f}')
    if diag:
        p50 = np.array([float(x['lag_p50_ms']) for x in diag])
        p99 = np.array([float(x['lag_p99_ms']) for x in diag])
        print(f'  node publishing lag [ms] over {len(diag)} diagnostics reports: p50 median '
              f'{np.median(p50):.3f}, p99 median {np.median(p99):.3f}, p99 worst {p99.max():.3f}, '
              f'max since start {float(diag[-1]["lag_max_ms_since_start"]):.3f}; blocks published '
              f'{diag[-1]["blocks_published"]}')
        print('  per-report p99 [ms]: ' + ' '.join(f'{x:.1f}' for x in p99))
    print(f'  node CPU share: {(cpu1 - cpu0) / wall * 100:.1f} % of one core '
          f'({os.cpu_count()} cores on this machine, load average {os.getloadavg()[0]:.1f})')


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split('\n')[0], epilog=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = parser.add_subparsers(dest='what', required=True)
    off = sub.add_parser('offline', help='simulation speed without ROS')
    off.add_argument('--seconds', type=float, default=20.0)
    off.add_argument('--scenario', default='sine')
    off.add_argument('--plant', default=None, help='platform file (default plant_default.yaml)')
    live = sub.add_parser('live', help='the running node')
    live.add_argument('--seconds', type=float, default=60.0)
    live.add_argument('--scenario', default='sine')
    live.add_argument('--plant', default=None)
    args = parser.parse_args(argv)
    if args.what == 'offline':
        bench_offline(args)
    else:
        bench_live(args)
    return 0


if __name__ == '__main__':
    sys.exit(main())
