"""benchmark: the paper's Fig. 8 (accuracy and real-time factor per integrator and update frequency).

For EKF2 and EKF3, each integrator (fwe, rk4, rk45) and each update frequency, the
filter (noise tuned for that configuration where the calibration has it, or tuned
here with --tune-budget) runs offline over the actuator signals of every bag (the
RLS output of the node chain); printed: mean alpha RMS error over the bags, the
real-time factor (compute time / experiment duration), mean integrator substeps,
diverged configurations. Then the filterpy twin is timed on the same grid steps
and the ratio to the compiled filter is printed. Writes fig8.png and fig8.json.
"""
from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

from tplatform_estimation.ekf.config import INTEGRATORS

EPILOG = """examples:
  ros2 run tplatform_estimation benchmark bags/sine bags/modulated_sine bags/steps \\
      bags/stairs bags/manual_pushing --out results/fig8
  benchmark bags/*/ --full --out results/fig8_full      # 7 rates, whole bags (long)
  benchmark bags/sine bags/steps --rates 400 3200 --max-duration 5 --out /tmp/fig8

Default: rates 400 Hz, 1 kHz, 3.2 kHz, 25.6 kHz (Fig. 8) on the first 8 s of each bag, which keeps
the run within a few minutes on 2 cores; --full: 400 Hz to 25.6 kHz in octaves on
whole bags.
"""


def build_parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(prog='benchmark', description=__doc__.split('\n')[0],
                                 epilog=EPILOG, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('bags', nargs='+', type=Path, metavar='BAG')
    ap.add_argument('--calibration', type=Path, default=None, metavar='DIR',
                    help='calibration folder (default config/calibration)')
    ap.add_argument('--out', type=Path, default=Path('benchmark'), metavar='DIR')
    ap.add_argument('--rates', type=float, nargs='+', default=None, metavar='HZ')
    ap.add_argument('--models', nargs='+', default=['EKF2', 'EKF3'], choices=['EKF2', 'EKF3'])
    ap.add_argument('--integrators', nargs='+', default=['fwe', 'rk4', 'rk45'],
                    choices=INTEGRATORS,
                    help="default: the paper's three (Fig. 8); rosenbrock also")
    ap.add_argument('--max-duration', type=float, default=8.0, metavar='S',
                    help='use the first S seconds of each bag (default 8; 0 = whole bags)')
    ap.add_argument('--full', action='store_true',
                    help='all rates 400 Hz .. 25.6 kHz and whole bags')
    ap.add_argument('--tune-budget', type=int, default=12, metavar='N',
                    help='tune S_f/S_h with at most N filter passes on the calibration bag where '
                         'the calibration has no tuned noise (default 12; 0: node file values)')
    ap.add_argument('--twin-steps', type=int, default=2000, metavar='N',
                    help='grid steps on which the filterpy twin is timed (default 2000)')
    ap.add_argument('--quiet', action='store_true')
    return ap


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    # imported when a command runs, so that --help answers without loading the numerics
    from tplatform_core.bagio import BagError  # noqa: PLC0415
    from tplatform_estimation.evaluation import fig8  # noqa: PLC0415
    from tplatform_estimation.evaluation.inputs import InputsError, load_inputs  # noqa: PLC0415
    from tplatform_estimation.evaluation.recording import RecordingError, load_recording  # noqa: PLC0415
    from tplatform_estimation.evaluation.run import fit_length_map_on  # noqa: PLC0415

    rates = args.rates or (fig8.RATES if args.full else fig8.DEFAULT_RATES)
    max_dur = None if args.full or args.max_duration <= 0 else args.max_duration
    say = (lambda s: None) if args.quiet else (lambda s: print(f'benchmark: {s}', flush=True))
    t_start = time.perf_counter()
    try:
        inputs = load_inputs(args.calibration)
        recs = [load_recording(b, max_duration=max_dur) for b in args.bags]
        lmap = inputs.length_map
        cal = next((r for r in recs if r.name == 'sine'), None)
        cal_full = load_recording(cal.path) if cal is not None else None
        if lmap is None:
            if cal is None:
                raise ValueError('no length map in the calibration folder and no sine bag to fit one')
            # the fit needs the whole calibration run (both actuators driven)
            lmap = fit_length_map_on(cal_full, inputs)
            say(f'length map fitted on {cal.path} (none in the calibration folder)')
        calibration = fig8.bag_signals(cal_full, inputs, lmap) if cal_full is not None else None
        bags = []
        for r in recs:
            bags.append(fig8.bag_signals(r, inputs, lmap))
            say(f'{r.name}: {bags[-1].duration:.1f} s of actuator signals')
    except (InputsError, RecordingError, BagError, ValueError, FileNotFoundError) as exc:
        print(f'benchmark: {exc}', file=sys.stderr)
        return 1
    results = fig8.sweep(inputs, bags, models=args.models, integrators=args.integrators,
                         rates=rates, tune_budget=args.tune_budget, calibration=calibration,
                         progress=say)
    total = sum(b.duration for b in bags)
    print(f'\nFig. 8 (simulated runs): {len(bags)} bags, {total:.1f} s of data '
          f'({", ".join(b.name for b in bags)})')
    print(fig8.format_table(results))
    twins = []
    for model, integ, rate in (('EKF2', 'rk4', 1000.0), ('EKF3', 'rk4', 25600.0)):
        if model not in args.models:
            continue
        cfg = next((r.config for r in results if (r.model, r.integrator, r.rate) ==
                    (model, integ, rate)), None) or inputs.estimator(model, integ, rate)
        tt = fig8.time_twin(cfg, bags[0], args.twin_steps)
        twins.append(tt)
    if twins:
        print('\nfilterpy twin on the same grid steps (first bag):')
        for tt in twins:
            print(f'  {tt.model}-{tt.integrator.upper()} at {tt.rate:g} Hz, {tt.steps} steps: '
                  f'compiled {tt.compiled_us:.2f} us/step, twin {tt.twin_us:.1f} us/step, '
                  f'ratio {tt.ratio:.0f}x (max relative state difference {tt.max_state_diff:.1e})')
    args.out.mkdir(parents=True, exist_ok=True)
    fig8.plot(results, args.out / 'fig8.png')
    doc = {'bags': [str(b) for b in args.bags], 'max_duration_s': max_dur, 'rates_hz': list(rates),
           'simulated': True, 'results': [r.as_dict() for r in results],
           'twin': [{**tt.__dict__, 'ratio': tt.ratio} for tt in twins]}
    from tplatform_estimation.evaluation.report import jsonable  # noqa: PLC0415
    (args.out / 'fig8.json').write_text(json.dumps(jsonable(doc), indent=2) + '\n')
    print(f'\nwrote {args.out / "fig8.png"}, {args.out / "fig8.json"} '
          f'({time.perf_counter() - t_start:.0f} s)')
    return 0


if __name__ == '__main__':
    sys.exit(main())
