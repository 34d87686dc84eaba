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
import shutil
import sys
import tempfile
from pathlib import Path

import rclpy

from live_pipeline.length_map import fit_simulated_length_map
from live_pipeline.processes import RELIABLE_STREAM_PARAMS, merge_params
from live_pipeline.soak_run import DEFAULT_RSS_BOUND_MB, DEFAULT_WARMUP_S, run_soak, summary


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
