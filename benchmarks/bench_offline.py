"""Speed of the offline tools on one core: evaluate's estimators per bag, calibrate per step.

For each bag: the time to read it, then the compute time (wall and CPU) of everything
``evaluate`` runs on it (RLS, EKF3, EKF2, open-loop Model), by the compiled whole-run
chain (``evaluation.stream_chain``, where this tree has it) and by the node-order chain
(``evaluation.chain.SelfSensingChain``, one call per message), and how many times real
time that is (recording duration / compute; CPU time is the figure that a loaded
machine does not distort). With ``--calibrate BAG`` also ``calibrate``'s wall and CPU time
per step (all steps, into a temporary folder: Table I's configurations as ``calibrate BAG``,
with ``--standard-set`` Fig. 8's sweep as ``calibrate BAG --standard-set``; step 5 stops
tuning a configuration after its wall-time budget, so on a loaded machine it does fewer
passes). Numba compile time is not
included: the kernels are loaded from the cache (``warm_kernels``) and every path is run
once on the first 0.2 s of the first bag before the timings.

    taskset -c 0 env NUMBA_NUM_THREADS=1 ./tplatform exec python benchmarks/bench_offline.py \\
        bags/steps bags/manual_pushing --calibrate bags/sine
"""
from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

import numpy as np

from tplatform_estimation.ekf.baselines import run_open_loop
from tplatform_estimation.ekf.estimator import PoseEstimator
from tplatform_estimation.evaluation.chain import SelfSensingChain
from tplatform_estimation.evaluation.inputs import load_inputs
from tplatform_estimation.evaluation.recording import load_recording
from tplatform_estimation.evaluation.signals import estimator_inputs

try:
    from tplatform_estimation.evaluation.stream_chain import run_chain
except ImportError:          # a tree without the compiled chain: node order only
    run_chain = None


class Clock:
    """Wall and CPU seconds of a block of code."""

    def __enter__(self) -> 'Clock':
        self.w0, self.c0 = time.perf_counter(), time.process_time()
        return self

    def __exit__(self, *exc) -> None:
        self.wall = time.perf_counter() - self.w0
        self.cpu = time.process_time() - self.c0


def open_loop(rec, act, inputs):
    """evaluate's open-loop Model column (run.evaluate_recording)."""
    cfg = inputs.open_loop()
    t_act, u_act = estimator_inputs(act)
    x6 = np.concatenate([rec.truth_at(float(t_act[0])), np.zeros(3)])
    return run_open_loop(cfg, t_act, u_act, PoseEstimator(cfg).model.state_from_full(x6))


#: per part of the last compiled run: label -> wall seconds
PARTS: dict[str, float] = {}


def compiled(rec, inputs, lmap, configs):
    res = run_chain(rec, inputs.rls, lmap, configs)
    with Clock() as ol:
        open_loop(rec, res.actuator, inputs)
    if hasattr(res, 'rls_s'):
        PARTS.clear()
        PARTS['RLS'] = res.rls_s
        PARTS.update({label: est.compute_s for label, est in res.estimates.items()})
        PARTS['Model (open loop)'] = ol.wall
    return res


def reference(rec, inputs, lmap, configs):
    chain = SelfSensingChain(inputs.rls, lmap, configs)
    chain.feed(rec)
    open_loop(rec, chain.actuator_trace(), inputs)
    return chain


def bench_bags(bags: list[Path], repeat: int) -> None:
    inputs = load_inputs()
    lmap = inputs.length_map
    configs = inputs.table_estimators()
    paths = [('node order', reference)]
    if run_chain is not None:
        paths.insert(0, ('compiled', compiled))
    warm = load_recording(bags[0], max_duration=0.2)
    for _, run in paths:
        run(warm, inputs, lmap, configs)
    print(f'{"bag":16} {"dur [s]":>8} {"read [s]":>9} {"chain":<11} {"wall [s]":>9} '
          f'{"cpu [s]":>8} {"x real time (wall)":>19} {"x real time (cpu)":>18}')
    for bag in bags:
        with Clock() as c:
            rec = load_recording(bag)
        for label, run in paths:
            walls, cpus = [], []
            for _ in range(repeat):
                with Clock() as k:
                    run(rec, inputs, lmap, configs)
                walls.append(k.wall)
                cpus.append(k.cpu)
            w, u = float(np.median(walls)), float(np.median(cpus))
            print(f'{rec.name:16} {rec.duration:8.1f} {c.wall:9.1f} {label:<11} {w:9.2f} '
                  f'{u:8.2f} {rec.duration / w:19.1f} {rec.duration / u:18.1f}', flush=True)
            if label == 'compiled' and PARTS:
                # the last run's parts: which estimator bounds the real-time factor
                print('    parts: ' + ', '.join(f'{k} {v:.3f} s ({rec.duration / v:.0f}x)'
                                             for k, v in PARTS.items() if v > 0.0), flush=True)


def bench_calibrate(bag: Path, standard_set: bool) -> None:
    """calibrate's steps one after the other (each one run_pipeline call that computes it and
    loads the steps before it from their records), wall and CPU time of each."""
    from tplatform_estimation.calibration.pipeline import STEP_NAMES, run_pipeline  # noqa: PLC0415
    from tplatform_estimation.calibration.tuning import (STANDARD_SET,  # noqa: PLC0415
                                                         TABLE_TUNING_SET)
    configs = STANDARD_SET if standard_set else TABLE_TUNING_SET
    what = f'{bag}{" --standard-set" if standard_set else ""}'
    rows = []
    with tempfile.TemporaryDirectory() as out:
        for name in STEP_NAMES:
            with Clock() as c:
                run_pipeline(bag, out, steps=[name], configs=configs, log=lambda s: None,
                             progress=False)
            rows.append((name, c.wall, c.cpu))
            print(f'calibrate {what} step {name:16} wall {c.wall:7.1f} s  cpu {c.cpu:7.1f} s',
                  flush=True)
    print(f'calibrate {what} total{"":17} wall {sum(r[1] for r in rows):7.1f} s  '
          f'cpu {sum(r[2] for r in rows):7.1f} s')


def main() -> None:
    ap = argparse.ArgumentParser(
        description=__doc__.split('\n')[0],
        epilog='example: bench_offline.py bags/steps --calibrate bags/sine [--standard-set]')
    ap.add_argument('bags', nargs='*', type=Path)
    ap.add_argument('--repeat', type=int, default=3, metavar='N',
                    help='runs per bag and chain (the median is printed; default 3)')
    ap.add_argument('--calibrate', type=Path, default=None, metavar='BAG',
                    help='also time calibrate on this bag, per step')
    ap.add_argument('--standard-set', action='store_true',
                    help="with --calibrate: Fig. 8's sweep (calibrate --standard-set), not only "
                         "Table I's configurations")
    args = ap.parse_args()
    if args.bags:
        bench_bags(args.bags, max(1, args.repeat))
    if args.calibrate is not None:
        bench_calibrate(args.calibrate, args.standard_set)


if __name__ == '__main__':
    main()
