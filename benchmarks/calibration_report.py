"""Acceptance numbers of the calibration (issue 7): identified vs true parameters, hold-out errors.

1. Each identified parameter (config/calibration/platform_identified.yaml) beside the
   simulated plant's true value and the relative error. The plant file is read HERE ONLY,
   for this report: the calibration pipeline never reads it.
2. The calibrated estimators (and the open-loop identified model) on the evaluation bags,
   which the calibration never saw: RMS errors against the camera (mm, mm, deg).

    ./tplatform exec python benchmarks/calibration_report.py
    ./tplatform exec python benchmarks/calibration_report.py --bags bags/steps --skip-table
"""
from __future__ import annotations

import argparse
import math
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
EVALUATION_BAGS = ('modulated_sine', 'steps', 'stairs', 'manual_pushing')
IDENTIFIED = ('a', 'b', 'v', 'w', 'b_top', 'l_cr', 'C', 'eta', 'd_x', 'd_y', 'd_alpha', 'tau_y')


def parameter_table(identified, plant, start) -> str:
    rows = ['| parameter | start (appendix) | identified | plant (true) | rel. error |',
            '|---|---|---|---|---|']

    def add(name, s, i, t):
        rel = abs(i - t) / abs(t) if t != 0 else math.inf
        rows.append(f'| {name} | {s:.6g} | {i:.6g} | {t:.6g} | {100 * rel:.1f} % |')

    for key in IDENTIFIED:
        s, i, t = getattr(start, key), getattr(identified, key), getattr(plant, key)
        if key == 'C':
            for j in range(2):
                for h in range(3):
                    add(f'C_{h + 1}{j + 1} [Pa]', s[j][h], i[j][h], t[j][h])
        elif isinstance(i, tuple):
            for j in range(2):
                add(f'{key}_{j + 1}', s[j], i[j], t[j])
        else:
            add(key, s, i, t)
    return '\n'.join(rows)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split('\n')[0], epilog=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument('--calibration', default=str(ROOT / 'config' / 'calibration'))
    parser.add_argument('--bags', nargs='+', default=[str(ROOT / 'bags' / b)
                                                      for b in EVALUATION_BAGS])
    parser.add_argument('--skip-table', action='store_true')
    args = parser.parse_args()
    from tplatform_estimation.calibration.holdout import evaluate_on_bags, format_rows
    from tplatform_core.model import load_platform
    from tplatform_estimation.rls import CAPACITANCE_ESTIMATOR_PARAMS
    cal = Path(args.calibration)
    if not args.skip_table:
        identified = load_platform(cal / 'platform_identified.yaml')
        plant = load_platform(ROOT / 'config' / 'platform' / 'plant_default.yaml')  # report only
        start = load_platform(ROOT / 'config' / 'platform' / 'paper_appendix.yaml')
        print(parameter_table(identified, plant, start))
        print()
    rls = CAPACITANCE_ESTIMATOR_PARAMS.load_yaml(ROOT / 'config' / 'estimation'
                                                 / 'capacitance_estimator.yaml')
    t0 = time.perf_counter()
    rows = evaluate_on_bags(args.bags, cal, rls_values=rls)
    print(format_rows(rows))
    print(f'\n({time.perf_counter() - t0:.0f} s)')
    return 0


if __name__ == '__main__':
    raise SystemExit(main())
