#!/usr/bin/env python3
"""The outside listener of bench_pipeline: a process that knows only standard messages.

Subscribes to the pose topic (geometry_msgs/PoseWithCovarianceStamped, best effort as a
controller would) and to /diagnostics (diagnostic_msgs/DiagnosticArray). For every pose it
keeps the receipt time on the system clock minus the header stamp (the measurement time of
the last electrical sample the estimate is conditioned on) [ns]. The measurement window
starts ``--warmup`` seconds after the first pose and lasts ``--duration`` seconds; at its
start and its end the last /diagnostics values of every status are kept. Then it writes
``--out`` (JSON) and exits.

The listener has to cost little, or it takes CPU from the pipeline it measures: it waits on
one rcl wait set, reused, takes the pose as CDR bytes and reads only the stamp.

Example:
    ./tplatform exec python benchmarks/pipeline_probe.py --duration 60 --out /tmp/probe.json
"""
from __future__ import annotations

import argparse
import json
import struct
import sys
import time
from pathlib import Path

import rclpy
from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import PoseWithCovarianceStamped
from rclpy.impl.implementation_singleton import rclpy_implementation as _rclpy
from rclpy.qos import QoSProfile, ReliabilityPolicy

NS = 1_000_000_000
# CDR: 4-byte encapsulation header, then std_msgs/Header: int32 sec, uint32 nanosec
STAMP = struct.Struct('<iI')


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog='pipeline_probe', description=__doc__.split('\n\n')[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter,
                                 epilog='\n\n'.join(__doc__.split('\n\n')[1:]))
    ap.add_argument('--pose-topic', default='/tplatform/pose')
    ap.add_argument('--warmup', type=float, default=10.0, help='seconds after the first pose (default 10)')
    ap.add_argument('--duration', type=float, default=60.0, help='seconds measured (default 60)')
    ap.add_argument('--timeout', type=float, default=120.0,
                    help='give up when no pose arrives for this long [s] (default 120)')
    ap.add_argument('--out', type=Path, required=True, help='JSON file written at the end')
    ap.add_argument('--started', type=Path, help='file created when the measurement window starts')
    args = ap.parse_args(argv)

    rclpy.init()
    node = rclpy.create_node('pipeline_probe')
    pose_sub = node.create_subscription(
        PoseWithCovarianceStamped, args.pose_topic, lambda _: None,
        QoSProfile(depth=1000, reliability=ReliabilityPolicy.BEST_EFFORT), raw=True)
    diag_sub = node.create_subscription(DiagnosticArray, '/diagnostics', lambda _: None,
                                        QoSProfile(depth=100, reliability=ReliabilityPolicy.RELIABLE))
    ws = _rclpy.WaitSet(2, 0, 0, 0, 0, 0, node.context.handle)
    latencies: list[int] = []
    stamps: list[int] = []
    diagnostics: dict[str, dict[str, str]] = {}
    at_start: dict[str, dict[str, str]] = {}
    t_first = t_start = t_end = None
    last_pose = time.monotonic()
    status = 'ok'
    try:
        while rclpy.ok():
            ws.clear_entities()
            ws.add_subscription(pose_sub.handle)
            ws.add_subscription(diag_sub.handle)
            ws.wait(100_000_000)
            now_mono = time.monotonic()
            while True:
                info = pose_sub.handle.take_message(pose_sub.msg_type, True)
                if info is None:
                    break
                recv = time.time_ns()
                last_pose = now_mono
                if t_first is None:
                    t_first = now_mono
                    t_start = t_first + args.warmup
                    t_end = t_start + args.duration
                if now_mono >= t_start:
                    if not at_start:
                        at_start = {k: dict(v) for k, v in diagnostics.items()}
                        at_start['_time'] = {'monotonic': repr(now_mono)}
                        if args.started is not None:
                            args.started.touch()
                    sec, nsec = STAMP.unpack_from(info[0], 4)
                    stamp = sec * NS + nsec
                    latencies.append(recv - stamp)
                    stamps.append(stamp)
            while True:
                info = diag_sub.handle.take_message(diag_sub.msg_type, False)
                if info is None:
                    break
                for st in info[0].status:
                    diagnostics[st.name] = {kv.key: kv.value for kv in st.values}
                    diagnostics[st.name]['_level'] = str(int.from_bytes(st.level, 'little')
                                                         if isinstance(st.level, bytes) else st.level)
            if t_end is not None and now_mono >= t_end:
                break
            if now_mono - last_pose > args.timeout:
                status = f'no pose for {args.timeout:g} s'
                break
    except KeyboardInterrupt:
        status = 'interrupted'
    finally:
        at_end = {k: dict(v) for k, v in diagnostics.items()}
        at_end['_time'] = {'monotonic': repr(time.monotonic())}
        args.out.write_text(json.dumps({
            'status': status, 'latency_ns': latencies, 'stamp_ns': stamps,
            'diagnostics_start': at_start, 'diagnostics_end': at_end}))
        node.destroy_node()
        rclpy.try_shutdown()
    return 0 if status == 'ok' else 1


if __name__ == '__main__':
    sys.exit(main())
