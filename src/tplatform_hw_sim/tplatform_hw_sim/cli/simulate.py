"""simulate: write a scenario of the simulated hardware straight to a rosbag2 (MCAP, zstd), no ROS.

Same topics, types and stamps as a live recording of ``amplifier_sim``;
deterministic for a given seed and parameter file.
"""
from __future__ import annotations

import argparse
import shutil
import sys
from pathlib import Path

from tplatform_core.bagio import BagError
from tplatform_core.model.platform_params import PlatformParamsError
from tplatform_core.params import ParameterError
from tplatform_hw_sim.parameters import SCENARIOS, load_values
from tplatform_hw_sim.scenarios import DURATIONS

EPILOG = """examples:
  simulate --scenario sine --seed 1 --out bags/sine
  simulate --scenario steps --seed 2 --duration 10 --out /tmp/steps \\
      --plant config/platform/plant_default.yaml --params config/hw_sim/amplifier_sim.yaml

Durations default to one pass of the scenario (sine 40 s, modulated_sine 40 s,
steps 34 s, stairs 34 s, manual_pushing 30 s); external needs --duration and
holds 0 V drive (no commands arrive offline).
"""


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog='simulate', description=__doc__.split('\n')[0],
        epilog=EPILOG, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument('--scenario', choices=SCENARIOS, required=True, help='profile to run')
    parser.add_argument('--seed', type=int, default=None,
                        help='noise seed (default: the parameter file\'s, else 0)')
    parser.add_argument('--duration', type=float, default=None, metavar='S',
                        help='simulated time [s] (default: one pass of the scenario)')
    parser.add_argument('--out', required=True, metavar='BAG', help='bag folder to create')
    parser.add_argument('--plant', metavar='FILE', default=None,
                        help='platform parameter file (default config/platform/plant_default.yaml)')
    parser.add_argument('--params', metavar='FILE', default=None,
                        help='amplifier_sim parameter file (default: built-in defaults, which '
                             'equal config/hw_sim/amplifier_sim.yaml)')
    parser.add_argument('--start-time', type=float, default=0.0, metavar='S',
                        help='stamp of the first sample [s since the epoch] (default 0)')
    parser.add_argument('--force', action='store_true',
                        help='replace BAG if it exists (only if it is a rosbag2 folder)')
    parser.add_argument('--quiet', action='store_true', help='no progress bar')
    return parser


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    overrides: dict = {'scenario': args.scenario}
    if args.seed is not None:
        overrides['seed'] = args.seed
    if args.plant is not None:
        overrides['plant_file'] = args.plant
    duration = args.duration if args.duration is not None else DURATIONS[args.scenario]
    if not (duration > 0.0) or duration == float('inf'):
        print(f'simulate: --duration must be a positive number of seconds for scenario '
              f'{args.scenario!r}', file=sys.stderr)
        return 2
    out = Path(args.out)
    if out.exists():
        if not args.force:
            print(f'simulate: {out} exists; pass --force to replace it', file=sys.stderr)
            return 2
        if not (out / 'metadata.yaml').is_file():
            print(f'simulate: {out} exists and is not a rosbag2 folder; not replacing it',
                  file=sys.stderr)
            return 2
        shutil.rmtree(out)
    try:
        # imported when a command runs, so that --help answers without loading the numerics
        from tplatform_hw_sim.offline import simulate_to_bag
        values = load_values(args.params, overrides)
        summary = simulate_to_bag(values, out, duration,
                                  start_ns=int(round(args.start_time * 1e9)),
                                  progress=not args.quiet)
    except (ParameterError, PlatformParamsError, FileNotFoundError, BagError, ValueError) as exc:
        print(f'simulate: {exc}', file=sys.stderr)
        return 1
    size = sum(f.stat().st_size for f in out.rglob('*') if f.is_file())
    print(f'wrote {out}: {summary.duration_s:.1f} s, {summary.blocks} blocks, '
          f'{summary.frames} camera frames, {summary.messages} messages, {size / 1e6:.1f} MB')
    if summary.counters['command_timeouts'] or summary.counters['substeps_current_limited']:
        print(f'driver events: {summary.counters}')
    return 0


if __name__ == '__main__':
    raise SystemExit(main())
