"""calibrate: from one calibration bag to every file the estimators need (paper Section V-B).

Runs the five steps of :mod:`tplatform_estimation.calibration.pipeline` (length map,
kinematics, dynamics, tau_y, estimator noise) and writes their records and the files the
nodes read into ``--out`` (default ``config/calibration``).
"""
from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

from tplatform_estimation.ekf.config import INTEGRATORS

EPILOG = """examples:
  calibrate bags/sine                         # all steps, Table I's estimators, into config/calibration
  calibrate bags/sine --resume                # skip steps whose output matches this bag
  calibrate bags/sine --standard-set          # and every configuration of Fig. 8's sweep (slow)
  calibrate bags/sine --steps 5 --models EKF2 --rates 1000 --out /tmp/cal
  calibrate bags/sine --params config/calibration/calibrate.yaml

steps: 1 length_map, 2 kinematics, 3 dynamics, 4 reduced (tau_y), 5 noise (S_f, S_h),
6 estimator_noise (the noise the estimators run: tuned, velocity noise widened).
Steps 5 and 6 tune by default Table I's EKF3 Rosenbrock and EKF2 RK4 at 1 kHz (what the
nodes run by default, evaluate and a robustness study use) and the 400 Hz tunings they
start from. --standard-set: EKF2 and EKF3 x fwe, rk4, rk45 x 400, 1000, 3200, 25600 Hz and
EKF3 x rosenbrock at the same rates, so that Fig. 8 runs on calibrated noise everywhere
(benchmark tunes a configuration the calibration lacks itself, and says so);
--models/--integrators/--rates: a part of that set. Either way Table I's configurations
start their tuning from their own 400 Hz tunings.
Outputs: step<k>_<name>.yaml (result, fit quality, date, bag name and SHA-256),
length_map.yaml, platform_identified.yaml, noise_tuning.yaml, estimator_noise.yaml (read by
pose_estimator and evaluate).
"""


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog='calibrate', description=__doc__.split('\n')[0], epilog=EPILOG,
        formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument('bag', help='calibration bag (rosbag2 folder: electrical, applied '
                                    'voltage and camera topics)')
    parser.add_argument('--out', default='config/calibration', metavar='DIR',
                        help='output folder (default config/calibration)')
    parser.add_argument('--steps', nargs='+', metavar='STEP', default=None,
                        help='steps to compute (numbers or names; default all); the others '
                             'are loaded from their records in --out')
    parser.add_argument('--resume', action='store_true',
                        help='skip steps whose record exists and matches this bag, settings '
                             'and upstream steps')
    parser.add_argument('--params', metavar='FILE', default=None,
                        help='settings file (ROS 2 parameter format, section calibrate)')
    parser.add_argument('--rls-params', metavar='FILE', default=None,
                        help='capacitance_estimator parameter file for step 1 (default '
                             'config/estimation/capacitance_estimator.yaml if present)')
    parser.add_argument('--standard-set', action='store_true',
                        help="steps 5 and 6: the standard set (Fig. 8's sweep) instead of "
                             "Table I's configurations and the 400 Hz tunings they start from")
    parser.add_argument('--models', nargs='+', choices=('EKF2', 'EKF3'), default=None,
                        help='steps 5 and 6: the standard set for these models only')
    parser.add_argument('--integrators', nargs='+', choices=INTEGRATORS, default=None,
                        help="steps 5 and 6: the standard set for these integrators only "
                             "(the standard set's: fwe, rk4, rk45, and rosenbrock for EKF3)")
    parser.add_argument('--rates', nargs='+', type=float, default=None, metavar='HZ',
                        help='steps 5 and 6: the standard set at these update rates [Hz] only '
                             "(the standard set's: 400 1000 3200 25600)")
    parser.add_argument('--quiet', action='store_true', help='no progress bars')
    return parser


def tuning_configs(args: argparse.Namespace) -> list[tuple[str, str, float]]:
    """The (model, integrator, update rate [Hz]) that steps 5 and 6 tune for ``args``."""
    from tplatform_estimation.calibration.tuning import (STANDARD_RATES,  # noqa: PLC0415
                                                         STANDARD_SET, TABLE_TUNING_SET)
    if not (args.standard_set or args.models or args.integrators or args.rates):
        return list(TABLE_TUNING_SET)
    models = args.models or ['EKF2', 'EKF3']
    rates = args.rates or list(STANDARD_RATES)
    # each model with the integrators given, else with those of the standard set
    integrators = {m: args.integrators or list(dict.fromkeys(
        i for mm, i, _ in STANDARD_SET if mm == m)) for m in models}
    return [(m, i, r) for m in models for i in integrators[m] for r in rates]


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    # imported when a command runs, so that --help answers without loading the numerics
    from tplatform_estimation.calibration.bagdata import BadBagError  # noqa: PLC0415
    from tplatform_estimation.calibration.pipeline import (CALIBRATE_PARAMS,  # noqa: PLC0415
                                                           CalibrationError, run_pipeline)
    from tplatform_core.model.platform_params import PlatformParamsError  # noqa: PLC0415
    from tplatform_core.params import ParameterError  # noqa: PLC0415
    from tplatform_estimation.rls import CAPACITANCE_ESTIMATOR_PARAMS  # noqa: PLC0415
    t0 = time.perf_counter()
    try:
        values = CALIBRATE_PARAMS.load_yaml(args.params)
        rls_file = args.rls_params
        if rls_file is None:
            default = Path('config/estimation/capacitance_estimator.yaml')
            rls_file = default if default.is_file() else None
        rls_values = CAPACITANCE_ESTIMATOR_PARAMS.load_yaml(rls_file) if rls_file else {}
        configs = tuning_configs(args)
        if args.quiet:
            def log(msg: str) -> None:
                print(msg, flush=True)
        else:
            from tqdm import tqdm  # noqa: PLC0415

            def log(msg: str) -> None:
                tqdm.write(msg)
        result = run_pipeline(args.bag, args.out, steps=args.steps, resume=args.resume,
                              values=values, rls_values=rls_values, configs=configs, log=log,
                              progress=not args.quiet)
    except (BadBagError, CalibrationError, ParameterError, PlatformParamsError,
            FileNotFoundError) as exc:
        print(f'calibrate: {exc}', file=sys.stderr)
        return 1
    for s in result.steps:
        print(f'  step {s.name:10s} {"computed" if s.computed else "loaded  "} '
              f'{s.seconds:7.1f} s  {s.record}')
    print(f'calibrate: {len(result.files)} files in {result.out_dir}; wall time '
          f'{time.perf_counter() - t0:.0f} s')
    return 0


if __name__ == '__main__':
    raise SystemExit(main())
