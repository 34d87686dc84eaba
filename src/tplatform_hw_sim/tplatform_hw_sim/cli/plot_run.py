"""plot_run: plot a simulated (or recorded) run from its bag: drive voltages, q and l_DE from the camera,
and print the motion envelope (the paper's Fig. 5 quantities).
"""
from __future__ import annotations

import argparse
import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from tplatform_core.topics import APPLIED_VOLTAGE_TOPIC, GROUND_TRUTH_TOPIC
from tplatform_core.bagio import read_messages, stamp_ns
from tplatform_core.bagio import BagError

EPILOG = """example:
  python -m tplatform_hw_sim.cli.plot_run bags/sine --out bags/sine_envelope.png
"""


@dataclass(frozen=True)
class Envelope:
    """Range of the motion: alpha [rad], q_x and q_y [m]; snap-throughs counted as sign changes of alpha."""

    alpha_min: float
    alpha_max: float
    qx_range: float
    qy_range: float
    alpha_sign_changes: int

    def text(self) -> str:
        return (f'alpha {np.degrees(self.alpha_min):+.1f} .. {np.degrees(self.alpha_max):+.1f} deg, '
                f'q_x range {self.qx_range * 1e3:.1f} mm, q_y range {self.qy_range * 1e3:.2f} mm, '
                f'{self.alpha_sign_changes} snap-throughs')


def envelope(q: np.ndarray) -> Envelope:
    """Envelope of a trajectory q (n, 3) [m, m, rad]."""
    alpha = q[:, 2]
    sign = np.sign(alpha[np.abs(alpha) > np.radians(2.0)])   # ignore noise around 0
    return Envelope(float(alpha.min()), float(alpha.max()), float(np.ptp(q[:, 0])),
                    float(np.ptp(q[:, 1])), int(np.sum(sign[1:] != sign[:-1])))


def plot_run(t_v: np.ndarray, voltage: np.ndarray, t_q: np.ndarray, q: np.ndarray,
             length: np.ndarray, out: str | Path, title: str = '') -> None:
    """Four panels over time [s]: drive voltage [kV], alpha [deg], q_x, q_y [mm], l_DE [mm]; PNG."""
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(4, 1, figsize=(8, 9), sharex=True)
    ax[0].plot(t_v, voltage[:, 0] / 1e3, label='DEA 1')
    ax[0].plot(t_v, voltage[:, 1] / 1e3, label='DEA 2')
    ax[0].set_ylabel('drive [kV]')
    ax[0].legend(loc='upper right')
    ax[1].plot(t_q, np.degrees(q[:, 2]), 'k')
    ax[1].set_ylabel('alpha [deg]')
    ax[2].plot(t_q, q[:, 0] * 1e3, label='q_x')
    ax[2].plot(t_q, q[:, 1] * 1e3, label='q_y')
    ax[2].set_ylabel('position [mm]')
    ax[2].legend(loc='upper right')
    ax[3].plot(t_q, length[:, 0] * 1e3, label='l_DE1')
    ax[3].plot(t_q, length[:, 1] * 1e3, label='l_DE2')
    ax[3].set_ylabel('length [mm]')
    ax[3].set_xlabel('time [s]')
    ax[3].legend(loc='upper right')
    for a in ax:
        a.grid(True, alpha=0.3)
    ax[0].set_title(title or 'simulated run (camera ground truth)')
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)


def read_run(bag: str | Path) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """(t_v, applied voltage (n, 2), t_q, q (m, 3), l_DE (m, 2)) from a bag; times from its first stamp."""
    t_v, v, t_q, q, length = [], [], [], [], []
    for m in read_messages(bag, [APPLIED_VOLTAGE_TOPIC, GROUND_TRUTH_TOPIC]):
        if m.topic == APPLIED_VOLTAGE_TOPIC:
            t_v.append(stamp_ns(m.msg.header.stamp))
            v.append(np.asarray(m.msg.voltage))
        else:
            t_q.append(stamp_ns(m.msg.header.stamp))
            q.append(np.asarray(m.msg.q))
            length.append(np.asarray(m.msg.length))
    t0 = min(t_v[0], t_q[0])
    return ((np.array(t_v) - t0) * 1e-9, np.array(v), (np.array(t_q) - t0) * 1e-9, np.array(q),
            np.array(length))


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog='plot_run', description=__doc__.split('\n')[0],
                                     epilog=EPILOG,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument('bag', help='bag with /tplatform/applied_voltage and /tplatform/ground_truth')
    parser.add_argument('--out', required=True, metavar='PNG', help='image to write')
    args = parser.parse_args(argv)
    try:
        t_v, v, t_q, q, length = read_run(args.bag)
    except (BagError, IndexError) as exc:
        print(f'plot_run: {exc or "bag has no voltage or camera messages"}', file=sys.stderr)
        return 1
    env = envelope(q)
    plot_run(t_v, v, t_q, q, length, args.out, title=f'{Path(args.bag).name}: {env.text()}')
    print(f'{args.bag}: {env.text()}; wrote {args.out}')
    return 0


if __name__ == '__main__':
    raise SystemExit(main())
