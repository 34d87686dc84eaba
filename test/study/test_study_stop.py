"""A study stopped while its pool runs units leaves no worker behind: SIGTERM unwinds the
study's process, which ends its workers; SIGKILL of that process ends them too (each
worker asked the kernel for SIGTERM when its parent dies). Waits are for conditions."""
from __future__ import annotations

import json
import signal
import subprocess
import time

import psutil
import pytest

from tplatform_testing import installed_executable

DEADLINE = 120.0


def _wait(condition, timeout: float, what: str) -> None:
    end = time.monotonic() + timeout
    while not condition():
        assert time.monotonic() < end, f'{what}: not reached in {timeout:.0f} s'
        time.sleep(0.1)


def _workers(proc: psutil.Process) -> list[psutil.Process]:
    """The spawned pool workers among ``proc``'s children (not the resource tracker)."""
    out = []
    for child in proc.children():
        try:
            cmd = ' '.join(child.cmdline())
        except psutil.NoSuchProcess:
            continue
        if 'spawn_main' in cmd:
            out.append(child)
    return out


@pytest.mark.parametrize('stop', [signal.SIGTERM, signal.SIGKILL], ids=['SIGTERM', 'SIGKILL'])
def test_a_stopped_study_leaves_no_pool_worker(tmp_path, stop):
    study = tmp_path / 'study.yaml'
    values = {'units': 6, 'calibration': 'shared', 'scenarios': ['steps'], 'duration': 4.0,
              'drift_kinds': ['dynamic'], 'drift_levels': [0.05]}
    study.write_text('/**/robustness:\n  ros__parameters:\n'
                     + ''.join(f'    {k}: {json.dumps(v)}\n' for k, v in values.items()))
    out = tmp_path / 'out'
    proc = subprocess.Popen([str(installed_executable('tplatform_study', 'robustness')),
                             str(study), '--out', str(out), '--workers', '2', '--quiet'],
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    try:
        parent = psutil.Process(proc.pid)
        _wait(lambda: len(_workers(parent)) == 2, DEADLINE, 'two pool workers started')
        workers = _workers(parent)
        # the workers run units (their folders appear), so they are past their start
        _wait(lambda: any((out / 'units').glob('u*/plant.yaml')), DEADLINE, 'a unit running')
        assert proc.poll() is None, proc.communicate()[0]
        proc.send_signal(stop)
        proc.wait(timeout=DEADLINE)
        gone, alive = psutil.wait_procs(workers, timeout=DEADLINE)
        assert not alive, f'workers still running after {stop.name}: {[p.pid for p in alive]}'
    finally:
        if proc.poll() is None:
            proc.kill()
        for child in psutil.Process().children(recursive=True):
            try:
                if 'spawn_main' in ' '.join(child.cmdline()):
                    child.kill()
            except psutil.NoSuchProcess:
                pass
    log = proc.communicate()[0]
    if stop is signal.SIGTERM:
        assert proc.returncode == 128 + signal.SIGTERM, log
