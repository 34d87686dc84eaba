"""``equilibria``: static analysis of a T-Platform parameter file.

Prints every equilibrium (alpha within the searched range) at zero voltage and at
the given voltages, with its stability (Hessian of V(q) - sum_j gamma_j u_j l_DEj(q)),
then follows the equilibrium branch quasi-statically through the paper's calibration
cycle (alternating unipolar 0.1 Hz sines up to 2.9 kV, DEA 2 first, from the
right-deflected state) and writes a PNG of alpha versus voltage showing the
snap-throughs.
"""
from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

import numpy as np

from tplatform_core.model import statics
from tplatform_core.model.platform_params import PlatformParamsError, load_platform
from tplatform_core.params import ParameterError

EPILOG = """examples:
  equilibria --params config/platform/plant_default.yaml --out plant_default_cycle.png
  equilibria --params config/platform/paper_appendix.yaml --voltages 2900 0
  ros2 run tplatform_estimation equilibria --params FILE --settings my_statics.yaml

--settings takes a ROS 2 parameter file with an 'equilibria' section
(keys: """ + ', '.join(statics.STATICS_PARAMS.names()) + ')'


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog='equilibria', description=__doc__.split('\n\n')[0].strip() + '.',
        epilog=EPILOG, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument('--params', required=True, type=Path,
                        help='platform parameter file (config/platform/*.yaml)')
    parser.add_argument('--voltages', nargs=2, type=float, metavar=('V1', 'V2'),
                        help='also list the equilibria at these DEA voltages [V]')
    parser.add_argument('--out', type=Path, help='PNG of alpha versus voltage over the '
                        'calibration cycle (default: <params stem>_calibration_cycle.png)')
    parser.add_argument('--settings', type=Path,
                        help="ROS 2 parameter file with an 'equilibria' section")
    parser.add_argument('--no-plot', action='store_true', help='skip the sweep and the PNG')
    return parser


def _print_equilibria(title: str, equilibria: list[statics.Equilibrium]) -> None:
    print(title)
    if not equilibria:
        print('  none found')
    for eq in equilibria:
        print('  ' + eq.describe())
    stable = sum(e.stable for e in equilibria)
    print(f'  -> {stable} stable, {len(equilibria) - stable} unstable'
          + ('  (bistable)' if stable >= 2 else ''))


def _plot(sweep: statics.Sweep, out: Path, title: str) -> None:
    import matplotlib  # noqa: PLC0415  (only the CLI needs matplotlib)
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt  # noqa: PLC0415

    # Signed drive voltage: + for DEA 2 (right), - for DEA 1 (left); one of them is 0.
    signed = (sweep.voltages[:, 1] - sweep.voltages[:, 0]) / 1e3
    alpha = np.degrees(sweep.q[:, 2])
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(11, 4.2))
    ax1.plot(signed, alpha, color='tab:blue', lw=1.2)
    for k, jump in sweep.jumps():
        ax1.annotate('', xy=(signed[k], alpha[k]), xytext=(signed[k - 1], alpha[k - 1]),
                     arrowprops={'arrowstyle': '->', 'color': 'tab:red', 'lw': 1.5})
        ax1.text(signed[k], 0.5 * (alpha[k] + alpha[k - 1]), f' snap {math.degrees(jump):+.0f} deg',
                 color='tab:red', fontsize=8)
    ax1.set_xlabel('drive voltage v_DE2 - v_DE1 [kV]')
    ax1.set_ylabel('alpha [deg]')
    ax1.set_title('quasi-static equilibrium branch')
    ax1.grid(alpha=0.3)
    ax2.plot(sweep.t, alpha, color='tab:blue', label='alpha [deg]')
    ax2.plot(sweep.t, sweep.q[:, 0] * 1e3, color='tab:green', label='q_x [mm]')
    ax2.plot(sweep.t, sweep.q[:, 1] * 1e3, color='tab:orange', label='q_y [mm]')
    ax2b = ax2.twinx()
    ax2b.plot(sweep.t, sweep.voltages / 1e3, color='0.6', lw=0.8)
    ax2b.set_ylabel('v_DE1, v_DE2 [kV] (grey)')
    ax2.set_xlabel('t [s]')
    ax2.set_title('calibration cycle')
    ax2.legend(loc='upper right', fontsize=8)
    ax2.grid(alpha=0.3)
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)


def main(argv: list[str] | None = None) -> int:
    args = _parser().parse_args(argv)
    try:
        params = load_platform(args.params)
        settings = statics.STATICS_PARAMS.load_yaml(args.settings)
    except (PlatformParamsError, ParameterError) as exc:
        print(f'equilibria: {exc}', file=sys.stderr)
        return 2
    p = params.to_array()
    search = {'alpha_min': math.radians(settings['alpha_min']),
              'alpha_max': math.radians(settings['alpha_max']),
              'points': settings['alpha_points']}
    print(f'platform parameters: {args.params}')
    try:
        _print_equilibria(f"equilibria at 0 V (alpha in [{settings['alpha_min']:g}, "
                          f"{settings['alpha_max']:g}] deg):",
                          statics.find_equilibria([0.0, 0.0], p, **search))
        if args.voltages:
            v = np.asarray(args.voltages, dtype=float)
            if np.any(v < 0.0) or not np.all(np.isfinite(v)):
                print('equilibria: --voltages must be finite and non-negative [V]', file=sys.stderr)
                return 2
            _print_equilibria(f'equilibria at v_DE = [{v[0]:g}, {v[1]:g}] V:',
                              statics.find_equilibria(v * v, p, **search))
        if args.no_plot:
            return 0
        sweep = statics.calibration_sweep(
            p, peak_voltage=settings['peak_voltage'], frequency=settings['frequency'],
            periods=settings['periods'], points_per_period=settings['points_per_period'])
    except RuntimeError as exc:
        print(f'equilibria: static analysis failed: {exc}', file=sys.stderr)
        return 1
    q = sweep.q
    print(f"calibration cycle ({settings['periods']} x [DEA 2, DEA 1] unipolar "
          f"{settings['frequency']:g} Hz sines to {settings['peak_voltage']:g} V):")
    print(f'  alpha {math.degrees(q[:, 2].min()):+.2f} .. {math.degrees(q[:, 2].max()):+.2f} deg, '
          f'q_x range {np.ptp(q[:, 0]) * 1e3:.2f} mm, q_y range {np.ptp(q[:, 1]) * 1e3:.2f} mm')
    jumps = sweep.jumps()
    for k, jump in jumps:
        which = 'DEA 2' if sweep.voltages[k, 1] > 0 else 'DEA 1'
        print(f'  snap-through at t = {sweep.t[k]:.2f} s, {which} at '
              f'{sweep.voltages[k].max():.0f} V: alpha {math.degrees(q[k - 1, 2]):+.2f} -> '
              f'{math.degrees(q[k, 2]):+.2f} deg')
    if not jumps:
        print('  no snap-through')
    out = args.out or Path(f'{args.params.stem}_calibration_cycle.png')
    _plot(sweep, out, f'{args.params.name}: alpha over the calibration cycle')
    print(f'wrote {out}')
    return 0


if __name__ == '__main__':
    sys.exit(main())
