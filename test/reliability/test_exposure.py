"""DDS discovery stays on this host: everything ./tplatform starts (exec, run, test, demo) and
every node the demo starts from the launch file runs with ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST
unless the caller set it otherwise."""
from __future__ import annotations

import os
import subprocess
import time
from pathlib import Path

import psutil
import pytest

from tplatform_testing import ROOT

PRINT_RANGE = 'import os; print("RANGE=" + os.environ.get("ROS_AUTOMATIC_DISCOVERY_RANGE", "<unset>"))'


def _env_without_range(**extra: str) -> dict[str, str]:
    env = {k: v for k, v in os.environ.items() if k != 'ROS_AUTOMATIC_DISCOVERY_RANGE'}
    env.update(extra)
    return env


@pytest.mark.parametrize('given,expected', [(None, 'LOCALHOST'), ('SUBNET', 'SUBNET')])
def test_tplatform_exec_keeps_discovery_on_this_host_unless_asked(given, expected):
    env = _env_without_range(**({'ROS_AUTOMATIC_DISCOVERY_RANGE': given} if given else {}))
    out = subprocess.run([str(ROOT / 'tplatform'), 'exec', 'python', '-c', PRINT_RANGE], env=env,
                         capture_output=True, text=True, timeout=600)
    assert out.returncode == 0, out.stderr[-2000:]
    assert f'RANGE={expected}' in out.stdout


@pytest.mark.parametrize('given,expected', [(None, 'LOCALHOST'), ('SUBNET', 'SUBNET')])
def test_demo_node_environment(monkeypatch, given, expected):
    from tplatform_estimation.cli import demo
    monkeypatch.delenv('ROS_AUTOMATIC_DISCOVERY_RANGE', raising=False)
    if given:
        monkeypatch.setenv('ROS_AUTOMATIC_DISCOVERY_RANGE', given)
    assert demo.node_environment()['ROS_AUTOMATIC_DISCOVERY_RANGE'] == expected


#: The demo's processes: the simulator, the RLS and the EKF composed (the launch file's
#: default), the recorder.
PROCESSES = ('amplifier_sim', 'self_sensing', 'recorder')


def test_every_process_of_the_demo_runs_localhost_only(tmp_path, spare_domain_id):
    """The real demo, started without the variable: every node process it starts (from the
    installed launch file) has ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST in its environment."""
    env = _env_without_range()
    env['ROS_DOMAIN_ID'] = str(spare_domain_id)
    demo = subprocess.Popen([str(ROOT / 'tplatform'), 'demo', '--duration', '6', '--out',
                             str(tmp_path / 'demo')], env=env, stdout=subprocess.PIPE,
                            stderr=subprocess.STDOUT, text=True)
    seen: dict[str, str] = {}
    try:
        deadline = time.monotonic() + 300.0
        while time.monotonic() < deadline and demo.poll() is None and len(seen) < len(PROCESSES):
            try:
                for child in psutil.Process(demo.pid).children(recursive=True):
                    try:
                        # the executable (a python script: its interpreter first), not an
                        # argument (the recorder's output_prefix is bags/self_sensing)
                        exe = {Path(a).name for a in child.cmdline()[:2]}
                        name = next((n for n in PROCESSES if n in exe), None)
                        if name and name not in seen:
                            seen[name] = child.environ().get('ROS_AUTOMATIC_DISCOVERY_RANGE', '<unset>')
                    except (psutil.NoSuchProcess, psutil.AccessDenied):
                        continue
            except psutil.NoSuchProcess:
                break
            time.sleep(0.2)
    finally:
        try:
            out, _ = demo.communicate(timeout=300)
        except subprocess.TimeoutExpired:
            demo.kill()
            out, _ = demo.communicate()
    assert set(seen) == set(PROCESSES), (seen, out[-3000:])
    assert set(seen.values()) == {'LOCALHOST'}, seen
