"""Shutdown as ``ros2 launch`` does it: a signal to every process of the launch file at once,
while the 1 kHz streams run (so some processes are inside a callback, a take or a publish).
Every node must exit with code 0 and print no traceback, every time.

The processes are the installed launch file's (simulator, the RLS and the EKF, composed in one
process by default, and, with record:=true, the recorder), started as ``./tplatform demo``
starts them; SIGTERM also with the RLS and the EKF in processes of their own (composed:=false).
Each round waits until the EKF has published a valid estimate (its own log says so), then
signals all of them at a moment drawn at random within the next 0.2 s."""
from __future__ import annotations

import random
import shutil
import signal
import subprocess
import time

import pytest

ROUNDS = {'SIGINT': 10, 'SIGTERM': 3}      # the default run; the long run: LONG_ROUNDS
LONG_ROUNDS = {'SIGINT': 50, 'SIGTERM': 10}
START_DEADLINE = 120.0      # [s] all four up and the estimate valid (loaded machine, cold start)
EXIT_DEADLINE = 30.0        # [s] for every process to exit after the signal


def _wait_valid(runs, deadline: float) -> None:
    from tplatform_estimation.nodes import holding

    ekf_action = holding([r.action for r in runs], 'pose_estimator')
    ekf = next(r for r in runs if r.action is ekf_action)
    end = time.monotonic() + deadline
    while time.monotonic() < end:
        dead = [r.node for r in runs if r.proc.poll() is not None]
        assert not dead, f'died before the signal: {dead}: ' + ' | '.join(
            r.log.read_text(errors='replace')[-2000:] for r in runs if r.node in dead)
        if 'estimate valid' in ekf.log.read_text(errors='replace'):
            return
        time.sleep(0.1)
    raise AssertionError('pose_estimator reported no valid estimate before the deadline: '
                         + ekf.log.read_text(errors='replace')[-2000:])


def _signal_all_and_wait(runs, sig: int) -> dict[str, int | str]:
    from tplatform_core.ros.cli import TEARDOWN_TIMEOUT

    for run in runs:                      # at once: no waiting between the processes
        run.proc.send_signal(sig)
    start = time.monotonic()
    # a node blocked in its native teardown is ended by its own watchdog after
    # TEARDOWN_TIMEOUT (exit 1, Python stacks only): take its native stacks before that
    native_at = start + 0.6 * TEARDOWN_TIMEOUT
    codes: dict[str, int | str] = {}
    sampled: set[str] = set()
    while len(codes) < len(runs) and time.monotonic() < start + EXIT_DEADLINE:
        for run in (r for r in runs if r.node not in codes):
            if run.proc.poll() is not None:
                codes[run.node] = run.proc.returncode
            elif run.node not in sampled and time.monotonic() > native_at:
                sampled.add(run.node)
                _native_stacks(run, f'still running {time.monotonic() - start:.1f} s after the signal')
        time.sleep(0.05)
    for run in runs:
        if run.node not in codes:
            _dump_stacks(run)
            run.proc.kill()
            run.proc.wait()
            codes[run.node] = 'hung'
    return codes


def _native_stacks(run, why: str) -> None:
    """Every thread's native stack (gdb, when installed), appended to the node's log."""
    gdb = shutil.which('gdb')
    if gdb is not None:
        out = subprocess.run([gdb, '-p', str(run.proc.pid), '-batch', '-ex', 'thread apply all bt'],
                             capture_output=True, text=True, timeout=60)
        with run.log.open('a') as log:
            log.write(f'\n--- gdb ({why}): thread apply all bt ---\n' + out.stdout[-20000:])


def _dump_stacks(run) -> None:
    """Where a hung node is: its native stacks and its Python stacks (SIGABRT: the nodes'
    faulthandler prints every thread's), appended to its log."""
    _native_stacks(run, f'not exited within {EXIT_DEADLINE:g} s')
    run.proc.send_signal(signal.SIGABRT)
    try:
        run.proc.wait(10.0)
    except subprocess.TimeoutExpired:
        pass


SIGNALS = pytest.mark.parametrize('sig', [signal.SIGINT, signal.SIGTERM], ids=['SIGINT', 'SIGTERM'])


@SIGNALS
def test_every_node_exits_cleanly_on_a_signal_to_all_at_once(sig, tmp_path):
    _rounds_exit_cleanly(sig, ROUNDS[sig.name], tmp_path)


@pytest.mark.long
@SIGNALS
def test_every_node_exits_cleanly_on_a_signal_to_all_at_once_many_times(sig, tmp_path):
    _rounds_exit_cleanly(sig, LONG_ROUNDS[sig.name], tmp_path)


def _rounds_exit_cleanly(sig: signal.Signals, rounds: int, tmp_path) -> None:
    from tplatform_estimation.cli.demo import LAUNCH_FILE, start
    from tplatform_estimation.launch_yaml import find_package_share, load_launch

    rng = random.Random(sig)
    composed = 'true' if sig == signal.SIGINT else 'false'     # the default, and apart
    failures = []
    for k in range(rounds):
        work = tmp_path / f'round_{k}'
        work.mkdir()
        launch = load_launch(find_package_share('tplatform_estimation') / 'launch' / LAUNCH_FILE,
                             {'scenario': 'steps', 'record': 'true', 'bag': str(work / 'bag'),
                              'composed': composed})
        runs = [start(action, work) for action in launch.nodes]
        try:
            _wait_valid(runs, START_DEADLINE)
            time.sleep(rng.uniform(0.0, 0.2))     # a random moment of the stream
            codes = _signal_all_and_wait(runs, sig)
        finally:
            for run in runs:
                if run.proc.poll() is None:
                    run.proc.kill()
                    run.proc.wait()
        tracebacks = [r.node for r in runs if 'Traceback' in r.log.read_text(errors='replace')]
        if any(c != 0 for c in codes.values()) or tracebacks:
            failures.append((k, codes, tracebacks,
                             {r.node: r.log.read_text(errors='replace')[-40000:] for r in runs
                              if codes[r.node] != 0 or r.node in tracebacks}))
    assert not failures, f'{len(failures)} of {rounds} rounds not clean: {failures}'
    assert [n.executable for n in launch.nodes][-1] == 'recorder'    # it was among them
