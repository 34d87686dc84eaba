"""Cost of one EKF step (predict + update) from the compiled loop, and the filterpy twin.

For EKF2 and EKF3, each integrator (fwe, rk4, rk45) and update rates 400 Hz,
1 kHz, 3.2 kHz and 25.6 kHz, the compiled offline loop (``kernels.run``) is
timed over a synthetic run of the full model (l_DE with noise); the cost per
step is the loop time divided by the steps. The filterpy twin (numpy
prediction + filterpy update, EKF2 and EKF3 with fwe/rk4) is timed on the
same data. Also printed: the real-time factor (compute time / run duration),
the mean integrator substeps, and whether the run stayed finite.

Targets (docs, issue 6): EKF2-RK4 <= 2 us, EKF3-RK4 <= 4 us per step, and at
least 20x faster than the twin. The paper's MATLAB EKF2-RK4 at 400 Hz: ~10 us.
"""
from __future__ import annotations

import argparse
import time

import numpy as np

from tplatform_estimation.ekf import kernels as kn
from tplatform_estimation.ekf.config import PoseEstimatorConfig
from tplatform_estimation.ekf.estimator import PoseEstimator
from tplatform_estimation.ekf.filterpy_twin import FilterpyTwin
from tplatform_estimation.ekf.models import build_model, platform_p
from tplatform_estimation.ekf.simulation import synthetic_run

RATES = (400.0, 1000.0, 3200.0, 25600.0)
INTEGRATORS = ('fwe', 'rk4', 'rk45')


def grid_inputs(est: PoseEstimator, run, rate: float):
    """Measurements interpolated onto the update grid, as run_offline does."""
    h = 1.0 / rate
    K = int(np.floor((run.t[-1] - run.t[0]) * rate + 1e-9)) + 1
    grid = run.t[0] + h * np.arange(K)
    Z = np.ascontiguousarray(np.stack([np.interp(grid, run.t, run.z[:, r]) for r in range(2)], 1))
    U = np.ascontiguousarray(np.stack([np.interp(grid, run.t, run.u[:, r]) for r in range(2)], 1))
    return h, Z, U


def time_compiled(est: PoseEstimator, run, rate: float, repeats: int) -> tuple[float, float, bool]:
    """(seconds per step, mean substeps, finite) of the compiled loop, best of repeats."""
    h, Z, U = grid_inputs(est, run, rate)
    K = Z.shape[0]
    M = np.ones_like(Z)
    n = est.model.n
    x0 = est.model.state_from_full(run.x[0])
    best = np.inf
    ok = True
    subs = 0.0
    for _ in range(repeats + 1):  # first round compiles / warms up
        ws = kn.FilterWorkspace.allocate(n, 2, est.config.nis_window)
        x = x0.copy()
        P = est.P0.copy()
        X_out = np.empty((K, n))
        info = np.zeros((K, kn.INFO_SIZE))
        innov = np.zeros((K, 2))
        t0 = time.perf_counter()
        try:
            est.model.kernels.run(x, P, h, U, Z, M, np.zeros(3), est.Sf, est.Sh, est.model.p,
                                  est.kernel_cfg, 1, 0, *ws.arrays(), X_out, np.zeros((0, n, n)),
                                  info, innov)
        except ArithmeticError:  # a model kernel divided by zero: the run diverged
            return np.nan, np.nan, False
        dt = time.perf_counter() - t0
        best = min(best, dt)
        ok = bool(np.all(np.isfinite(X_out[1:])))
        subs = float(info[1:, kn.INFO_SUBSTEPS].mean())
    return best / (K - 1), subs, ok


def model_costs(model: str, p: np.ndarray, x: np.ndarray, u: np.ndarray,
                combined: bool = True) -> tuple[float, float]:
    """Seconds per evaluation of f + A and of h + C of the bound model (compiled loop):
    ``combined``: the kernels model_fA and model_hC that the filter calls (one CSE over
    f and A, h and C); else the separate model_f then model_A, model_h then model_C."""
    import importlib  # noqa: PLC0415

    from numba import njit  # noqa: PLC0415
    mod = importlib.import_module(kn.PLATFORM_KERNEL_MODULES[model])
    f, A, h, C = mod.model_f, mod.model_A, mod.model_h, mod.model_C
    fA, hC = mod.model_fA, mod.model_hC

    # two copies of p, alternated, and a varying x keep the compiler from hoisting
    # parameter-only subexpressions out of the loop (the filter cannot either)
    @njit
    def loop_fa(N, x, u, w, p2, fo, Ao):
        s = 0.0
        for i in range(N):
            for j in range(x.shape[0]):
                x[j] += 1e-15 * (1 - 2 * (i & 1))
            if combined:
                fA(x, u, w, p2[i & 1], fo, Ao)
            else:
                f(x, u, w, p2[i & 1], fo)
                A(x, u, w, p2[i & 1], Ao)
            s += fo[-1] + Ao[-1, -1]
        return s

    @njit
    def loop_hc(N, x, p2, ho, Co):
        s = 0.0
        for i in range(N):
            for j in range(x.shape[0]):
                x[j] += 1e-15 * (1 - 2 * (i & 1))
            if combined:
                hC(x, p2[i & 1], ho, Co)
            else:
                h(x, p2[i & 1], ho)
                C(x, p2[i & 1], Co)
            s += ho[0] + Co[0, 0]
        return s

    n = x.shape[0]
    w = np.zeros(3)
    p = np.ascontiguousarray(np.stack([p, p]))
    fo, Ao, ho, Co = np.zeros(n), np.zeros((n, n)), np.zeros(2), np.zeros((2, n))
    loop_fa(10, x.copy(), u, w, p, fo, Ao)
    loop_hc(10, x.copy(), p, ho, Co)
    N = 100000
    best_fa = best_hc = np.inf
    for _ in range(3):
        t0 = time.perf_counter()
        loop_fa(N, x.copy(), u, w, p, fo, Ao)
        best_fa = min(best_fa, (time.perf_counter() - t0) / N)
        t0 = time.perf_counter()
        loop_hc(N, x.copy(), p, ho, Co)
        best_hc = min(best_hc, (time.perf_counter() - t0) / N)
    return best_fa, best_hc


def time_twin(est: PoseEstimator, run, rate: float, integrator: str, steps: int) -> float:
    """Seconds per step of the filterpy twin over the first ``steps`` grid steps."""
    h, Z, U = grid_inputs(est, run, rate)
    steps = min(steps, Z.shape[0] - 1)
    twin = FilterpyTwin(est.model, est.Sf, est.Sh, est.model.state_from_full(run.x[0]), est.P0,
                        integrator=integrator, substeps=est.config.substeps)
    twin.step(h, U[0], U[1], Z[1])  # warm-up
    t0 = time.perf_counter()
    twin.run(h, U[: steps + 1], Z[: steps + 1])
    return (time.perf_counter() - t0) / steps


def _cpu_seconds(pid: int) -> float:
    """User + system CPU time of a process [s] (Linux /proc)."""
    import os  # noqa: PLC0415
    fields = open(f'/proc/{pid}/stat').read().rsplit(')', 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf('SC_CLK_TCK')


def live_node(seconds: float, model: str, integrator: str, rate: float) -> None:
    """Start the installed pose_estimator, feed it ActuatorState at 1 kHz for ``seconds``,
    print the actuator_state -> pose latency (p50, p99) and the node's CPU share."""
    import os  # noqa: PLC0415
    import subprocess  # noqa: PLC0415
    import threading  # noqa: PLC0415
    from pathlib import Path  # noqa: PLC0415

    import rclpy  # noqa: PLC0415
    import rclpy.executors  # noqa: PLC0415
    from geometry_msgs.msg import PoseWithCovarianceStamped  # noqa: PLC0415
    from rclpy.qos import qos_profile_sensor_data  # noqa: PLC0415
    from tplatform_interfaces.msg import ActuatorState  # noqa: PLC0415

    root = Path(__file__).resolve().parent.parent
    exe = root / 'install/tplatform_estimation/lib/tplatform_estimation/pose_estimator'
    if not exe.exists():
        raise SystemExit(f'{exe} missing: run through ./tplatform exec (it builds)')
    os.environ.setdefault('ROS_AUTOMATIC_DISCOVERY_RANGE', 'LOCALHOST')
    run = synthetic_run(platform_p('paper_appendix.yaml', 'EKF3'), duration=seconds,
                        frequency=1.0, noise_std=1e-5, seed=2)
    proc = subprocess.Popen([str(exe), '--ros-args', '--params-file',
                             str(root / 'config/estimation/pose_estimator.yaml'),
                             '-p', f'model:={model}', '-p', f'integrator:={integrator}',
                             '-p', f'update_rate:={rate}'],
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    rclpy.init()
    node = rclpy.create_node('bench_pose_estimator')
    arrivals: dict[int, float] = {}
    try:
        pub = node.create_publisher(ActuatorState, '/tplatform/actuator_state',
                                    qos_profile_sensor_data)

        def on_pose(msg):
            arrivals[msg.header.stamp.sec * 10**9 + msg.header.stamp.nanosec] = \
                time.perf_counter()
        node.create_subscription(PoseWithCovarianceStamped, '/tplatform/pose', on_pose, 100)
        deadline = time.monotonic() + 60.0
        while pub.get_subscription_count() == 0 and time.monotonic() < deadline:
            rclpy.spin_once(node, timeout_sec=0.05)
        time.sleep(1.0)  # let the node finish its warm-up
        executor = rclpy.executors.SingleThreadedExecutor()
        executor.add_node(node)
        spinner = threading.Thread(target=executor.spin, daemon=True)
        spinner.start()
        stamp0 = 1_765_000_000_000_000_000
        sent: dict[int, float] = {}
        cpu0, wall0 = _cpu_seconds(proc.pid), time.monotonic()
        next_time = time.monotonic()
        for k in range(run.t.shape[0]):
            msg = ActuatorState()
            ns = stamp0 + k * 1_000_000
            msg.header.stamp.sec, msg.header.stamp.nanosec = divmod(ns, 10**9)
            msg.length = run.z[k]
            msg.drive_voltage = np.sqrt(run.u[k])
            msg.valid = [True, True]
            sent[ns] = time.perf_counter()
            pub.publish(msg)
            next_time += 1e-3
            time.sleep(max(0.0, next_time - time.monotonic()))
        time.sleep(0.5)
        cpu1, wall1 = _cpu_seconds(proc.pid), time.monotonic()
        executor.shutdown()
        spinner.join(timeout=5.0)
    finally:
        node.destroy_node()
        rclpy.try_shutdown()
        proc.send_signal(subprocess.signal.SIGINT)
        try:
            proc.wait(10)
        except subprocess.TimeoutExpired:
            proc.kill()
    lat = np.array([arrivals[s] - sent[s] for s in arrivals if s in sent])
    print(f'live pose_estimator ({model}, {integrator}, {rate:g} Hz), {seconds:g} s of '
          f'ActuatorState at 1 kHz: {lat.size} of {len(sent)} poses received')
    if lat.size:
        print(f'  latency actuator_state -> pose: p50 {np.median(lat) * 1e3:.3f} ms, '
              f'p99 {np.percentile(lat, 99) * 1e3:.3f} ms, max {lat.max() * 1e3:.3f} ms')
    print(f'  node CPU share: {(cpu1 - cpu0) / (wall1 - wall0) * 100:.1f} % of one core '
          f'(load average now {os.getloadavg()[0]:.1f})')


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        description='Per-step cost of the compiled EKF2/EKF3 and of the filterpy twin.',
        epilog='examples:\n  ./tplatform exec python benchmarks/bench_ekf.py --duration 1\n'
               '  ./tplatform exec python benchmarks/bench_ekf.py --live 5',
        formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument('--duration', type=float, default=1.0,
                        help='simulated run length [s] (default 1)')
    parser.add_argument('--repeats', type=int, default=3, help='timed repeats (best is shown)')
    parser.add_argument('--twin-steps', type=int, default=400,
                        help='grid steps timed for the filterpy twin (default 400)')
    parser.add_argument('--platform', default='paper_appendix.yaml', help='platform file')
    parser.add_argument('--live', type=float, default=0.0, metavar='SECONDS',
                        help='instead: stream SECONDS of 1 kHz ActuatorState to the installed '
                             'node and print latency and CPU share (needs ./tplatform exec)')
    parser.add_argument('--model', default='EKF2', help='--live: model (EKF2, EKF3)')
    parser.add_argument('--integrator', default='rk4', help='--live: integrator')
    parser.add_argument('--rate', type=float, default=1000.0, help='--live: update rate [Hz]')
    args = parser.parse_args(argv)
    if args.live > 0.0:
        live_node(args.live, args.model, args.integrator, args.rate)
        return 0

    run = synthetic_run(platform_p(args.platform, 'EKF3'), duration=args.duration,
                        frequency=1.0, noise_std=1e-5, seed=1)
    print(f'synthetic run: {args.duration:g} s of the full model, l_DE noise 10 um; '
          f'times are the best of {args.repeats}')
    floors = {}
    for model in ('EKF2', 'EKF3'):
        mdl = build_model(model, args.platform)
        x = mdl.state_from_full(run.x[0])
        fa_sep, hc_sep = model_costs(model, mdl.p, x, run.u[len(run.u) // 4], combined=False)
        fa, hc = model_costs(model, mdl.p, x, run.u[len(run.u) // 4])
        floors[model] = (fa, hc)
        print(f'{model}: one evaluation of f + A costs {fa * 1e6:.3f} us, of h + C '
              f'{hc * 1e6:.3f} us (combined kernels fA, hC the filter calls; separate '
              f'f then A {fa_sep * 1e6:.3f} us, h then C {hc_sep * 1e6:.3f} us)')
    print('floor = model evaluations per step x their cost (fwe 1, rk4 4, rk45 6 per attempt '
          'after the first): what the filter cannot go below with these kernels')
    header = (f"{'model':5} {'integ':5} {'rate [Hz]':>9} {'us/step':>9} {'floor us':>9} "
              f"{'RT factor':>10} {'substeps':>8} {'finite':>6} {'twin us':>9} {'speed-up':>8}")
    print(header)
    print('-' * len(header))
    for model in ('EKF2', 'EKF3'):
        mdl = build_model(model, args.platform)
        fa, hc = floors[model]
        for integ in INTEGRATORS:
            for rate in RATES:
                cfg = PoseEstimatorConfig.from_values(
                    {'model': model, 'integrator': integ, 'update_rate': rate,
                     'initial_state': 'x0', 'S_h': (1e-8, 1e-8), 'nis_alarm_level': 0.0})
                est = PoseEstimator(cfg, mdl)
                per_step, subs, ok = time_compiled(est, run, rate, args.repeats)
                twin_txt, ratio_txt = '-', '-'
                if integ != 'rk45' and ok:
                    tw = time_twin(est, run, rate, integ, args.twin_steps)
                    twin_txt = f'{tw * 1e6:9.1f}'
                    ratio_txt = f'{tw / per_step:7.0f}x'
                evals = {'fwe': 1.0, 'rk4': 4.0}.get(integ, 6.0 * subs + 1.0)
                floor = evals * fa + hc
                print(f'{model:5} {integ:5} {rate:9.0f} {per_step * 1e6:9.3f} '
                      f'{floor * 1e6:9.3f} {per_step * rate:10.4f} {subs:8.2f} {str(ok):>6} '
                      f'{twin_txt:>9} {ratio_txt:>8}')
    return 0


if __name__ == '__main__':
    raise SystemExit(main())
