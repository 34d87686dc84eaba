"""Every installed executable (what `ros2 run PKG EXE` starts) answers --help with an example,
quickly and without starting ROS or the compiler."""
from __future__ import annotations

import subprocess

import pytest

from tplatform_testing import ROOT

EXECUTABLES = sorted((pkg.name, exe.name)
                     for pkg in (ROOT / 'install').iterdir() if (pkg / 'lib' / pkg.name).is_dir()
                     for exe in (pkg / 'lib' / pkg.name).iterdir() if exe.is_file())


def test_every_package_installs_executables():
    pkgs = {p for p, _ in EXECUTABLES}
    assert {'tplatform_estimation', 'tplatform_hw_sim'} <= pkgs
    assert ('tplatform_estimation', 'warm_kernels') in EXECUTABLES


@pytest.mark.parametrize('pkg,exe', EXECUTABLES, ids=[f'{p}/{e}' for p, e in EXECUTABLES])
def test_help_has_an_example(pkg, exe):
    proc = subprocess.run([str(ROOT / 'install' / pkg / 'lib' / pkg / exe), '--help'],
                          capture_output=True, text=True, timeout=60)
    assert proc.returncode == 0, proc.stderr
    text = proc.stdout.lower()
    assert 'example' in text and f'{exe}' in text, proc.stdout
    assert 'warm_kernels ready' not in proc.stdout     # --help compiles nothing
