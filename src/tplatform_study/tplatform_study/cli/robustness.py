"""robustness: simulate many units with spread and drifts, calibrate and evaluate each, tabulate.

Every unit is drawn from the study's seed, simulated, calibrated (or given the shared
calibration), changed by each drift case and evaluated on the study's scenarios with every
estimator of Table I; then the tables and figures of :mod:`tplatform_study.report` are
written into the output folder. A stopped study resumes where it stopped.
"""
from __future__ import annotations

import argparse
import os
import signal
import sys
from pathlib import Path

EPILOG = """examples:
  robustness config/study/robustness.yaml --out results/robustness
  robustness config/study/robustness.yaml --out /tmp/small --units 4 --workers 2
  robustness STUDY.yaml --out results/r1 --scheduler tcp://10.0.0.5:8786
  robustness --report-only --out results/robustness

The study file is a ROS 2 parameter file (section /**/robustness); every key, its unit,
default and range are in config/study/robustness.yaml. Re-running the same command goes
on with the units not yet done; an output folder of another study is refused. With
--scheduler the units run on the workers of that Dask cluster, which need this workspace
installed (the same build and the same kernels) and one math thread each
(OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1).
"""


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog='robustness', description=__doc__.split('\n')[0],
                                     epilog=EPILOG,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument('study', nargs='?', help='study file (YAML)')
    parser.add_argument('--out', required=True, metavar='DIR', help='output folder')
    parser.add_argument('--units', type=int, default=None, metavar='N',
                        help="override the study's number of units")
    parser.add_argument('--workers', type=int, default=None, metavar='N',
                        help='processes on this machine (default: every core; 1: this process)')
    parser.add_argument('--scheduler', default=None, metavar='ADDR',
                        help='Dask scheduler address: run the units on that cluster')
    parser.add_argument('--report-only', action='store_true',
                        help='only (re)write the tables and figures from the stored results')
    parser.add_argument('--quiet', action='store_true', help='no progress bar')
    return parser


def _exit_on_sigterm(signum: int, frame: object) -> None:
    # SystemExit unwinds like Ctrl-C: the results so far are stored, the workers stopped
    raise SystemExit(128 + signum)


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    signal.signal(signal.SIGTERM, _exit_on_sigterm)
    # before numpy is imported: one math thread (see tplatform_study.runner)
    from tplatform_study.runner import SINGLE_THREAD_ENV  # noqa: PLC0415
    for key, value in SINGLE_THREAD_ENV.items():
        os.environ.setdefault(key, value)
    from tplatform_study import report  # noqa: PLC0415 - after the environment is set
    from tplatform_study.runner import run_study  # noqa: PLC0415
    from tplatform_study.spec import StudyFileError, load_study  # noqa: PLC0415
    from tplatform_study.store import STUDY_FILE, ResultStore, StoreError  # noqa: PLC0415
    out = Path(args.out)
    study = args.study
    if study is None:
        if not args.report_only:
            print('robustness: give a study file (or --report-only with an existing --out)',
                  file=sys.stderr)
            return 2
        study = out / STUDY_FILE
    if args.units is not None and args.units < 1:
        print('robustness: --units must be at least 1', file=sys.stderr)
        return 2
    try:
        spec = load_study(study, {'units': args.units} if args.units is not None else None)
    except StudyFileError as exc:
        print(f'robustness: {exc}', file=sys.stderr)
        return 2
    try:
        if not args.report_only:
            status = run_study(spec, str(out), workers=args.workers, scheduler=args.scheduler,
                               progress=not args.quiet)
            print(f'robustness: {status.ran} units run, {status.resumed} resumed, '
                  f'{len(status.failed or [])} failed')
        results = ResultStore(out, spec).results()
    except (StoreError, RuntimeError, OSError) as exc:
        print(f'robustness: {exc}', file=sys.stderr)
        return 1
    if not results:
        print(f'robustness: no results of this study in {out}', file=sys.stderr)
        return 1
    paths = report.write_tables(results, out) + report.write_figures(results, out)
    print('wrote ' + ', '.join(str(p) for p in paths))
    failed = [r['unit'] for r in results if 'error' in r]
    return 1 if failed else 0


if __name__ == '__main__':
    raise SystemExit(main())
