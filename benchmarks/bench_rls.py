#!/usr/bin/env python3
"""Benchmark of the RLS capacitance estimator (issue 5): prints numbers, asserts nothing.

1. offline: one compiled pass over a synthetic two-channel 10 kHz recording
   (CapacitanceEstimator.process_recording and process_block on the whole arrays),
   as the offline tools use it; real-time factor = recording duration / compute time.
2. blocks: the node's path without ROS, process_block per block of 10 samples (1 kHz);
   per-block time p50 / p99 and the real-time factor this path alone would allow.
3. live (--live, needs the built workspace): the installed capacitance_estimator node
   fed at 1 kHz over DDS from this process; its CPU share and processing time (from
   its /diagnostics) and the publish-to-receive latency of ActuatorState here.
4. calibration (--calibration, needs tplatform_hw_sim): the simulator's calibration
   scenario (sine); length map (25) fitted to the camera, reconstructed lengths against
   the true ones, RMS per actuator; the plot of Fig. 5(c) goes to out/rls/fig5c.png.
"""
from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import threading
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / 'src' / 'tplatform_estimation'))

from tplatform_estimation.rls import CapacitanceEstimator, synthetic  # noqa: E402

TS = 1e-4


def make_recording(duration: float, seed: int) -> synthetic.SyntheticRecording:
    c0 = synthetic.NOMINAL_CAPACITANCE
    chs = (synthetic.ChannelSpec(capacitance=synthetic.sinusoid(c0, 0.03 * c0, 5.0),
                                 drive=synthetic.sinusoid(1450.0, 1400.0, 0.1)),
           synthetic.ChannelSpec(capacitance=synthetic.sinusoid(c0, 0.03 * c0, 3.0),
                                 drive=synthetic.sinusoid(1450.0, -1400.0, 0.1)))
    return synthetic.simulate(duration, chs, seed=seed)


def bench_offline(rec, repeats: int) -> None:
    duration = rec.t.size * TS
    est = CapacitanceEstimator()
    est.warm_up()
    times_trace, times_plain = [], []
    for _ in range(repeats):
        est.reset()
        t0 = time.perf_counter()
        est.process_recording(rec.voltage, rec.current, TS)
        times_trace.append(time.perf_counter() - t0)
        est.reset()
        t0 = time.perf_counter()
        est.process_block(rec.voltage[0], rec.current[0], rec.voltage[1], rec.current[1], 0, 0, TS)
        times_plain.append(time.perf_counter() - t0)
    for name, ts in (('with per-sample trace', times_trace), ('final estimate only', times_plain)):
        best = min(ts)
        print(f'offline, {name:22s}: {duration:.0f} s of 2 x 10 kHz in {best * 1e3:7.2f} ms '
              f'(best of {repeats}; median {statistics.median(ts) * 1e3:.2f} ms) -> '
              f'{duration / best:8.0f}x real time, {best / (2 * rec.t.size) * 1e9:.1f} ns per '
              'sample and channel')


def bench_blocks(rec, n: int) -> None:
    est = CapacitanceEstimator()
    est.warm_up()
    blocks = [tuple(np.ascontiguousarray(a[j, s:s + n]) for j in range(2) for a in (rec.voltage, rec.current))
              for s in range(0, rec.t.size - n + 1, n)]
    per = np.empty(len(blocks))
    for b, (v1, i1, v2, i2) in enumerate(blocks):
        t0 = time.perf_counter()
        est.process_block(v1, i1, v2, i2, b * n, round(b * n * TS * 1e9), TS)
        per[b] = time.perf_counter() - t0
    total = per.sum()
    dur = len(blocks) * n * TS
    print(f'blocks of {n} (node path, no ROS): p50 {np.median(per) * 1e6:.1f} us, p99 '
          f'{np.percentile(per, 99) * 1e6:.1f} us, max {per.max() * 1e6:.1f} us per block -> '
          f'{dur / total:.0f}x real time ({total / dur * 100:.2f} % of one core at 1 kHz)')


def bench_live(rec, seconds: float) -> None:
    import rclpy
    import rclpy.executors
    from diagnostic_msgs.msg import DiagnosticArray
    from rclpy.qos import qos_profile_sensor_data
    from tplatform_interfaces.msg import ActuatorState, ElectricalSamples

    exe = ROOT / 'install' / 'tplatform_estimation' / 'lib' / 'tplatform_estimation' / 'capacitance_estimator'
    env = dict(os.environ)
    env.setdefault('ROS_AUTOMATIC_DISCOVERY_RANGE', 'LOCALHOST')
    env.setdefault('ROS_DOMAIN_ID', str(150 + os.getpid() % 50))
    os.environ.update({k: env[k] for k in ('ROS_AUTOMATIC_DISCOVERY_RANGE', 'ROS_DOMAIN_ID')})
    proc = subprocess.Popen([str(exe), '--ros-args', '-p', f'diagnostics_period:={seconds / 2:g}'],
                            env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    rclpy.init()
    node = rclpy.create_node('bench_rls_live')
    sent: dict[int, float] = {}
    latency: list[float] = []
    diags: list = []
    pub = node.create_publisher(ElectricalSamples, '/tplatform/electrical', qos_profile_sensor_data)

    def on_state(msg):
        t = sent.get(msg.last_sequence)
        if t is not None:
            latency.append(time.perf_counter() - t)
    node.create_subscription(ActuatorState, '/tplatform/actuator_state', on_state, qos_profile_sensor_data)
    node.create_subscription(DiagnosticArray, '/diagnostics', diags.append, 10)
    executor = rclpy.executors.SingleThreadedExecutor()
    executor.add_node(node)
    spinner = threading.Thread(target=executor.spin, daemon=True)
    spinner.start()
    try:
        deadline = time.monotonic() + 30
        while pub.get_subscription_count() == 0 and time.monotonic() < deadline:
            time.sleep(0.05)
        time.sleep(1.0)
        diags.clear()
        n = 10
        n_blocks = int(seconds / (n * TS))
        next_t = time.monotonic()
        for b in range(n_blocks):
            s = (b * n) % (rec.t.size - n)
            msg = ElectricalSamples()
            msg.header.stamp.sec, msg.header.stamp.nanosec = divmod(round(b * n * TS * 1e9), 10**9)
            msg.sample_period = TS
            msg.first_sequence = b * n
            msg.voltage_1 = rec.voltage[0, s:s + n].tolist()
            msg.current_1 = rec.current[0, s:s + n].tolist()
            msg.voltage_2 = rec.voltage[1, s:s + n].tolist()
            msg.current_2 = rec.current[1, s:s + n].tolist()
            sent[b * n + n - 1] = time.perf_counter()
            pub.publish(msg)
            next_t += n * TS
            time.sleep(max(0.0, next_t - time.monotonic()))
        time.sleep(max(1.0, seconds / 2))
    finally:
        executor.shutdown()
        node.destroy_node()
        rclpy.try_shutdown()
        proc.send_signal(subprocess.signal.SIGINT)
        try:
            proc.wait(10)
        except subprocess.TimeoutExpired:
            proc.kill()
    inputs = [{v.key: v.value for v in st.values} for arr in diags for st in arr.status
              if 'input' in st.name]
    lat = np.array(latency) * 1e3
    print(f'live node, {seconds:.0f} s at 1 kHz: {len(latency)} of {n_blocks} ActuatorState received; '
          f'publish-to-receive latency p50 {np.median(lat):.2f} ms, p99 {np.percentile(lat, 99):.2f} ms')
    if inputs:
        kv = max(inputs, key=lambda d: float(d.get('block_rate [1/s]', 0)))
        print(f'live node diagnostics (busiest period): block rate {kv["block_rate [1/s]"]}/s, CPU share '
              f'{float(kv["cpu_share"]) * 100:.1f} % of one core, processing time per block p50 '
              f'{float(kv["processing_time_p50 [s]"]) * 1e6:.0f} us, max '
              f'{float(kv["processing_time_max [s]"]) * 1e6:.0f} us')


def bench_calibration(seconds: float, out: Path) -> None:
    sys.path.insert(0, str(ROOT / 'src' / 'tplatform_hw_sim'))
    from tplatform_hw_sim.parameters import load_values
    from tplatform_hw_sim.simulator import HardwareSimulator, blocks_for

    from tplatform_estimation.rls.offline import (calibrate_length_map, estimate_series,
                                                  plot_length_calibration)
    values = load_values(None, {'scenario': 'sine'})
    sim = HardwareSimulator(values)
    blocks, cam_t, cam_l, true_t, true_l = [], [], [], [], []
    t0 = time.perf_counter()
    for _ in range(blocks_for(seconds, values)):
        o = sim.next_block()
        blocks.append(o.electrical)
        cam_t += [f.stamp_ns * 1e-9 for f in o.frames]
        cam_l += [f.length for f in o.frames]
        true_t.append(o.electrical.stamp_ns * 1e-9 + np.arange(o.electrical.voltage_1.size) * TS)
        true_l.append(o.length[:-1])
    t_sim = time.perf_counter() - t0
    cam_t, cam_l = np.array(cam_t), np.array(cam_l).T
    true_t, true_l = np.concatenate(true_t), np.concatenate(true_l).T
    t0 = time.perf_counter()
    series = estimate_series(blocks)
    t_est = time.perf_counter() - t0
    fit, _, ok = calibrate_length_map(series, cam_t, cam_l, source=f'hw_sim sine {seconds:g} s')
    recon = fit.length_map.evaluate_both(series.capacitance, series.drive_voltage)
    truth = np.stack([np.interp(series.t, true_t, true_l[j]) for j in range(2)])
    use = series.valid & (series.t > 0.1)
    rms = [np.sqrt(np.mean((recon[j, use[j]] - truth[j, use[j]]) ** 2)) for j in range(2)]
    png = plot_length_calibration(series, fit, cam_t, cam_l, out / 'fig5c.png', true_t, true_l)
    print(f'calibration scenario (sine, {seconds:g} s; simulated in {t_sim:.1f} s, {len(blocks)} '
          f'blocks estimated in {t_est:.2f} s incl. Python per block): {int(ok.sum())} camera frames '
          f'used; length RMS vs true at 1 kHz: {rms[0] * 1e3:.4f} mm (actuator 1), '
          f'{rms[1] * 1e3:.4f} mm (actuator 2); fit residual vs camera: '
          f'{fit.length_map.residual_rms[0] * 1e3:.4f} / {fit.length_map.residual_rms[1] * 1e3:.4f} mm; '
          f'plot {png}')


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter,
        epilog='example:\n  python benchmarks/bench_rls.py --duration 20\n'
               '  ./tplatform exec python benchmarks/bench_rls.py --live 10 --calibration 40')
    parser.add_argument('--duration', type=float, default=20.0,
                        help='seconds of synthetic 10 kHz data for the offline pass (default 20)')
    parser.add_argument('--repeats', type=int, default=5, help='offline repetitions (default 5)')
    parser.add_argument('--block', type=int, default=10, help='samples per block (default 10)')
    parser.add_argument('--live', type=float, default=0.0, metavar='SECONDS',
                        help='also run the installed node live for SECONDS (needs the workspace)')
    parser.add_argument('--calibration', type=float, default=0.0, metavar='SECONDS',
                        help='also run the simulator\'s calibration scenario for SECONDS (e.g. 40)')
    parser.add_argument('--out', type=Path, default=ROOT / 'out' / 'rls',
                        help='folder for the Fig. 5(c) plot (default out/rls)')
    parser.add_argument('--seed', type=int, default=0)
    args = parser.parse_args(argv)
    t0 = time.perf_counter()
    rec = make_recording(args.duration, args.seed)
    print(f'synthetic recording: {args.duration:g} s, 2 channels at 10 kHz '
          f'(generated in {time.perf_counter() - t0:.1f} s); {os.cpu_count()} CPUs, load average '
          f'{os.getloadavg()[0]:.1f}')
    bench_offline(rec, args.repeats)
    bench_blocks(rec, args.block)
    if args.live > 0:
        bench_live(rec, args.live)
    if args.calibration > 0:
        bench_calibration(args.calibration, args.out)
    return 0


if __name__ == '__main__':
    sys.exit(main())
