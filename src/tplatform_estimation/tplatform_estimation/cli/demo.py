"""Live demo: the processes of self_sensing.launch.yaml on the default scenario, then a summary.

Starts the simulated amplifier, the RLS node, the EKF node and a recorder as
separate processes (read from the installed launch file, so ``ros2 launch`` on a
robot PC runs the very same set), lets them run, stops them, and prints the pose
RMS error of the live estimate against the simulated camera, with the paths of
the bag and the plot it wrote.
"""
from __future__ import annotations

import argparse
import os
import signal
import subprocess
import sys
import time
from dataclasses import dataclass
from pathlib import Path

from tplatform_estimation.launch_yaml import LaunchError, NodeAction, find_package_share, load_launch

LAUNCH_FILE = 'self_sensing.launch.yaml'


@dataclass
class Running:
    action: NodeAction
    proc: subprocess.Popen
    log: Path


def executable_path(action: NodeAction) -> Path:
    """install/PKG/lib/PKG/EXE: the file that ``ros2 run PKG EXE`` starts."""
    share = find_package_share(action.package)
    return share.parent.parent / 'lib' / action.package / action.executable


def not_built_reason(run: Running) -> str | None:
    text = run.log.read_text(errors='replace') if run.log.exists() else ''
    if 'ModuleNotFoundError' in text and 'tplatform' in text:
        line = next((ln for ln in text.splitlines() if 'ModuleNotFoundError' in ln), '')
        return f'{run.action.package}/{run.action.executable} is not built yet ({line.strip()})'
    return None


def node_environment(base: dict[str, str] | None = None) -> dict[str, str]:
    """The environment of the started nodes: DDS discovery stays on this host
    (ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST) unless the caller set it otherwise."""
    env = dict(os.environ if base is None else base)
    env.setdefault('ROS_AUTOMATIC_DISCOVERY_RANGE', 'LOCALHOST')
    return env


def start(action: NodeAction, log_dir: Path) -> Running:
    exe = executable_path(action)
    if not exe.exists():
        raise SystemExit(f'demo: {action.package}/{action.executable} is not built yet '
                         f'(no {exe}); run ./tplatform bootstrap')
    log = log_dir / f'{action.name or action.executable}.log'
    handle = log.open('w')
    proc = subprocess.Popen([str(exe), *action.ros_arguments()], stdout=handle,
                            stderr=subprocess.STDOUT, env=node_environment())
    return Running(action, proc, log)


def stop(runs: list[Running], timeout: float = 15.0) -> None:
    for run in runs:
        if run.proc.poll() is None:
            run.proc.send_signal(signal.SIGINT)
    deadline = time.monotonic() + timeout
    for run in runs:
        try:
            run.proc.wait(max(0.1, deadline - time.monotonic()))
        except subprocess.TimeoutExpired:
            run.proc.kill()
            run.proc.wait()


def summarise(bag: Path, out: Path) -> int:
    """Pose RMS error of /tplatform/state against /tplatform/ground_truth, and a plot."""
    import numpy as np

    from tplatform_estimation import bagio
    from tplatform_estimation.evaluation.metrics import pose_rms_errors

    t_cam, q_cam, t_est, q_est = [], [], [], []
    for rec in bagio.read_messages(bag, topics=[bagio.GROUND_TRUTH_TOPIC, bagio.STATE_TOPIC]):
        t = bagio.stamp_ns(rec.msg.header.stamp) * 1e-9
        if rec.topic == bagio.GROUND_TRUTH_TOPIC:
            t_cam.append(t)
            q_cam.append(np.asarray(rec.msg.q))
        elif rec.msg.valid:
            t_est.append(t)
            q_est.append(np.asarray(rec.msg.q))
    if not t_est or not t_cam:
        print(f'demo: the bag {bag} has {len(t_cam)} camera frames and {len(t_est)} valid estimates; '
              'nothing to compare (see the node logs)')
        return 1
    order = np.argsort(t_est)
    t_est_a, q_est_a = np.asarray(t_est)[order], np.asarray(q_est)[order]
    t_cam_a, q_cam_a = np.asarray(t_cam), np.asarray(q_cam)
    err = pose_rms_errors(t_cam_a, q_cam_a, t_est_a, q_est_a, skip_s=1.0)

    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(3, 1, figsize=(9, 7), sharex=True)
    t0 = t_cam_a[0]
    scale = (1e3, 1e3, np.degrees(1.0))
    for ax, j, label in zip(axes, range(3), ('q_x [mm]', 'q_y [mm]', 'alpha [deg]')):
        ax.plot(t_cam_a - t0, q_cam_a[:, j] * scale[j], 'k--', lw=1, label='camera')
        ax.plot(t_est_a - t0, q_est_a[:, j] * scale[j], lw=1, label='self-sensing (live)')
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
    axes[0].legend(loc='best')
    axes[-1].set_xlabel('time [s]')
    fig.suptitle(f'Live demo: RMS q_x {err.q_x_mm:.2f} mm, q_y {err.q_y_mm:.2f} mm, '
                 f'alpha {err.alpha_deg:.2f} deg')
    fig.tight_layout()
    png = out / 'demo_pose.png'
    fig.savefig(png, dpi=110)
    print('\n=== T-Platform self-sensing demo ===')
    print(f'camera frames: {len(t_cam)}, pose estimates: {len(t_est)}, compared: {err.samples}')
    print(f'pose RMS error vs simulated camera: q_x {err.q_x_mm:.3f} mm, q_y {err.q_y_mm:.3f} mm, '
          f'alpha {err.alpha_deg:.3f} deg')
    print(f'bag:  {bag}')
    print(f'plot: {png}')
    return 0


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(
        prog='tplatform demo', description=__doc__.split('\n\n')[0],
        formatter_class=argparse.RawDescriptionHelpFormatter,
        epilog='example:\n  ./tplatform demo --scenario steps --duration 40 --model EKF3')
    ap.add_argument('--scenario', default=None, help='amplifier_sim scenario (default: the launch file\'s)')
    ap.add_argument('--model', default=None, help='EKF2 or EKF3 (default: the launch file\'s)')
    ap.add_argument('--duration', type=float, default=30.0, help='seconds to run (default 30)')
    ap.add_argument('--out', type=Path, default=None, help='output folder (default out/demo_<time>)')
    ap.add_argument('--launch', type=Path, default=None, help='launch file (default: the installed one)')
    args = ap.parse_args(argv)

    out = (args.out or Path('out') / time.strftime('demo_%Y%m%d_%H%M%S')).resolve()
    (out / 'logs').mkdir(parents=True, exist_ok=True)
    bag = out / 'bag'
    overrides = {'bag': str(bag)}
    if args.scenario:
        overrides['scenario'] = args.scenario
    if args.model:
        overrides['model'] = args.model
    try:
        launch_file = args.launch or find_package_share('tplatform_estimation') / 'launch' / LAUNCH_FILE
        desc = load_launch(launch_file, overrides)
    except LaunchError as exc:
        print(f'demo: {exc}', file=sys.stderr)
        return 2
    print(f'demo: {launch_file} -> {", ".join(n.executable for n in desc.nodes)}; '
          f'scenario {desc.values.get("scenario")}, {args.duration:.0f} s; logs in {out / "logs"}')

    # The recorder starts first and stops last, so the bag holds the whole run.
    order = sorted(desc.nodes, key=lambda n: n.executable != 'recorder')
    runs: list[Running] = []
    try:
        for action in order:
            runs.append(start(action, out / 'logs'))
        t_end = time.monotonic() + args.duration
        while time.monotonic() < t_end:
            time.sleep(min(5.0, max(0.0, t_end - time.monotonic())))
            dead = [r for r in runs if r.proc.poll() is not None]
            if dead:
                for r in dead:
                    reason = not_built_reason(r)
                    tail = '\n'.join(r.log.read_text(errors='replace').splitlines()[-15:])
                    print(f'demo: {reason}' if reason else
                          f'demo: {r.action.executable} exited with code {r.proc.returncode}:\n{tail}',
                          file=sys.stderr)
                stop(runs)
                return 3 if any(not_built_reason(r) for r in dead) else 1
            left = max(0.0, t_end - time.monotonic())
            print(f'demo: running, {left:.0f} s left', flush=True)
    except KeyboardInterrupt:
        print('demo: interrupted, stopping', file=sys.stderr)
    finally:
        recorder = [r for r in runs if r.action.executable == 'recorder']
        stop([r for r in runs if r not in recorder])
        time.sleep(0.5)
        stop(recorder)
    return summarise(bag, out)


if __name__ == '__main__':
    sys.exit(main())
