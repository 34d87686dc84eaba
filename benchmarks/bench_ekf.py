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
                                  est.cfg, 1, 0, *ws.arrays(), X_out, np.zeros((0, n, n)),
                                  info, innov)
        except ArithmeticError:  # a model kernel divided by zero: the run diverged
            return np.nan, np.nan, False
        dt = time.perf_counter() - t0
        best = min(best, dt)
        ok = bool(np.all(np.isfinite(X_out[1:])))
        subs = float(info[1:, kn.INFO_SUBSTEPS].mean())
    return best / (K - 1), subs, ok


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


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        description='Per-step cost of the compiled EKF2/EKF3 and of the filterpy twin.',
        epilog='example: ./tplatform exec python benchmarks/bench_ekf.py --duration 1',
        formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument('--duration', type=float, default=1.0,
                        help='simulated run length [s] (default 1)')
    parser.add_argument('--repeats', type=int, default=3, help='timed repeats (best is shown)')
    parser.add_argument('--twin-steps', type=int, default=400,
                        help='grid steps timed for the filterpy twin (default 400)')
    parser.add_argument('--platform', default='paper_appendix.yaml', help='platform file')
    args = parser.parse_args(argv)

    run = synthetic_run(platform_p(args.platform, 'EKF3'), duration=args.duration,
                        frequency=1.0, noise_std=1e-5, seed=1)
    print(f'synthetic run: {args.duration:g} s of the full model, l_DE noise 10 um; '
          f'times are the best of {args.repeats}')
    header = (f"{'model':5} {'integ':5} {'rate [Hz]':>9} {'us/step':>9} {'RT factor':>10} "
              f"{'substeps':>8} {'finite':>6} {'twin us':>9} {'speed-up':>8}")
    print(header)
    print('-' * len(header))
    for model in ('EKF2', 'EKF3'):
        mdl = build_model(model, args.platform)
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
                print(f'{model:5} {integ:5} {rate:9.0f} {per_step * 1e6:9.3f} '
                      f'{per_step * rate:10.4f} {subs:8.2f} {str(ok):>6} {twin_txt:>9} '
                      f'{ratio_txt:>8}')
    return 0


if __name__ == '__main__':
    raise SystemExit(main())
