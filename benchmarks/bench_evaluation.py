"""Speed of the offline evaluation chain (the same core calls as the live nodes), per bag.

Prints, for each bag: the time to read it, and the compute time and real-time factor
(compute / recording duration) of the RLS alone, and of the chain with the pose
estimator in each Table I configuration (EKF3 RK45 and EKF2 RK4 at 1 kHz), driven
message by message as the nodes are (one ``process_block`` and one ``step`` call per
message). The live nodes must stay below a real-time factor of 1 on this path.

    ./tplatform exec python benchmarks/bench_evaluation.py bags/steps bags/manual_pushing
"""
from __future__ import annotations

import argparse
import time
from pathlib import Path

from tplatform_estimation.evaluation.chain import SelfSensingChain
from tplatform_estimation.evaluation.inputs import load_inputs
from tplatform_estimation.evaluation.recording import load_recording
from tplatform_estimation.evaluation.run import fit_length_map_on


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0],
                                 epilog='example: bench_evaluation.py bags/steps --max-duration 10')
    ap.add_argument('bags', nargs='+', type=Path)
    ap.add_argument('--max-duration', type=float, default=None, metavar='S')
    args = ap.parse_args()
    inputs = load_inputs()
    lmap = inputs.length_map
    if lmap is None:
        lmap = fit_length_map_on(load_recording(Path('bags/sine')), inputs)
    configs = inputs.table_estimators()
    # warm-up: compile / load every kernel outside the timings
    warm = load_recording(args.bags[0], max_duration=0.2)
    SelfSensingChain(inputs.rls, lmap, configs).feed(warm)
    print(f'{"bag":16} {"dur [s]":>8} {"read [s]":>9} {"path":<14} {"compute [s]":>12} '
          f'{"RTF":>7} {"us/message":>11}')
    for bag in args.bags:
        t0 = time.perf_counter()
        rec = load_recording(bag, max_duration=args.max_duration)
        read = time.perf_counter() - t0
        runs = [('RLS only', {})] + [(f'RLS + {k}', {k: v}) for k, v in configs.items()]
        for label, cfgs in runs:
            chain = SelfSensingChain(inputs.rls, lmap, cfgs)
            t0 = time.perf_counter()
            chain.feed(rec)
            dt = time.perf_counter() - t0
            print(f'{rec.name:16} {rec.duration:8.1f} {read:9.1f} {label:<14} {dt:12.2f} '
                  f'{dt / rec.duration:7.3f} {dt / rec.blocks * 1e6:11.1f}')


if __name__ == '__main__':
    main()
