#!/usr/bin/env python3
"""Cost of one f + A evaluation of the full (12) and reduced (17) T-Platform models.

Prints, for each model, the time per f + A pair when called from Python (one call of
each kernel per evaluation, as a notebook or a Python loop would) and inside a
compiled numba loop, both as the separate kernels f then A (as the simulator calls
them) and as the combined kernel fA (one CSE over f and A, as the EKF calls it).
Targets inside a compiled loop: reduced <= 1 us, full <= 1.5 us. Example:

    PYTHONPATH=src/tplatform_estimation python benchmarks/bench_model.py --repeat 5
"""
from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np
from numba import njit

REPO = Path(__file__).resolve().parent.parent
try:
    from tplatform_core import model
except ImportError:
    sys.path.insert(0, str(REPO / 'src' / 'tplatform_estimation'))
    from tplatform_core import model


@njit(cache=True)
def _full_loop(xs, u, w, p, n):
    f = np.empty(6)
    A = np.empty((6, 6))
    acc = 0.0
    m = xs.shape[0]
    for k in range(n):
        x = xs[k % m]
        model.full_f(x, u, w, p, f)
        model.full_A(x, u, w, p, A)
        acc += f[3] + A[3, 2]
    return acc


@njit(cache=True)
def _reduced_loop(xis, u, p, n):
    f = np.empty(4)
    A = np.empty((4, 4))
    acc = 0.0
    m = xis.shape[0]
    for k in range(n):
        xi = xis[k % m]
        model.reduced_f(xi, u, p, f)
        model.reduced_A(xi, u, p, A)
        acc += f[2] + A[2, 1]
    return acc


@njit(cache=True)
def _full_loop_combined(xs, u, w, p, n):
    f = np.empty(6)
    A = np.empty((6, 6))
    acc = 0.0
    m = xs.shape[0]
    for k in range(n):
        x = xs[k % m]
        model.full_fA(x, u, w, p, f, A)
        acc += f[3] + A[3, 2]
    return acc


@njit(cache=True)
def _reduced_loop_combined(xis, u, p, n):
    f = np.empty(4)
    A = np.empty((4, 4))
    acc = 0.0
    m = xis.shape[0]
    for k in range(n):
        xi = xis[k % m]
        model.reduced_fA(xi, u, p, f, A)
        acc += f[2] + A[2, 1]
    return acc


def _states(rng: np.random.Generator, count: int) -> tuple[np.ndarray, np.ndarray]:
    qx = rng.uniform(-8e-3, 5e-3, count)
    alpha = rng.uniform(-0.25, 0.35, count)
    qy = rng.uniform(-1e-3, 0.0, count)
    rates = rng.normal(0.0, [0.02, 0.002, 1.0], (count, 3))
    xs = np.column_stack([qx, qy, alpha, rates])
    xis = np.column_stack([qx, alpha, rates[:, 0], rates[:, 2]])
    return np.ascontiguousarray(xs), np.ascontiguousarray(xis)


def best_of(fun, repeat: int) -> float:
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fun()
        times.append(time.perf_counter() - t0)
    return min(times)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        description='Benchmark f + A of the full and reduced T-Platform models.',
        epilog='example: python benchmarks/bench_model.py --params config/platform/plant_default.yaml')
    parser.add_argument('--params', type=Path, default=REPO / 'config/platform/plant_default.yaml')
    parser.add_argument('--n-compiled', type=int, default=1_000_000,
                        help='evaluations per compiled-loop run (default 1e6)')
    parser.add_argument('--n-python', type=int, default=20_000,
                        help='evaluations per Python-loop run (default 2e4)')
    parser.add_argument('--repeat', type=int, default=5, help='runs; the best is reported')
    args = parser.parse_args(argv)

    p = model.load_platform(args.params).to_array()
    xs, xis = _states(np.random.default_rng(0), 1024)
    u = np.array([1.5e6, 4.0e6])
    w = np.zeros(3)
    f6, A6, f4, A4 = np.empty(6), np.empty((6, 6)), np.empty(4), np.empty((4, 4))
    t0 = time.perf_counter()
    _full_loop(xs, u, w, p, 10)
    _reduced_loop(xis, u, p, 10)
    _full_loop_combined(xs, u, w, p, 10)
    _reduced_loop_combined(xis, u, p, 10)
    print(f'compile / cache load: {time.perf_counter() - t0:.2f} s')

    def py_full():
        full_f, full_A = model.full_f, model.full_A
        for k in range(args.n_python):
            x = xs[k & 1023]
            full_f(x, u, w, p, f6)
            full_A(x, u, w, p, A6)

    def py_reduced():
        reduced_f, reduced_A = model.reduced_f, model.reduced_A
        for k in range(args.n_python):
            xi = xis[k & 1023]
            reduced_f(xi, u, p, f4)
            reduced_A(xi, u, p, A4)

    def compiled(loop, states):
        return best_of(lambda: loop(states, args.n_compiled), args.repeat) / args.n_compiled

    rows = [
        ('full (12)', 'python', best_of(py_full, args.repeat) / args.n_python, None),
        ('full (12)', 'compiled, f+A', compiled(lambda s, k: _full_loop(s, u, w, p, k), xs), 1.5),
        ('full (12)', 'compiled, fA',
         compiled(lambda s, k: _full_loop_combined(s, u, w, p, k), xs), 1.5),
        ('reduced (17)', 'python', best_of(py_reduced, args.repeat) / args.n_python, None),
        ('reduced (17)', 'compiled, f+A', compiled(lambda s, k: _reduced_loop(s, u, p, k), xis),
         1.0),
        ('reduced (17)', 'compiled, fA',
         compiled(lambda s, k: _reduced_loop_combined(s, u, p, k), xis), 1.0),
    ]
    print(f'{"model":<14}{"called from":<18}{"f + A [us]":>12}  target')
    for name, where, seconds, target in rows:
        mark = '' if target is None else f'<= {target} us ' + ('ok' if seconds * 1e6 <= target else 'MISSED')
        print(f'{name:<14}{where:<18}{seconds * 1e6:>12.3f}  {mark}')
    return 0


if __name__ == '__main__':
    sys.exit(main())
