#!/usr/bin/env python3
"""The project command: bootstrap the workspace, run its tests, its demo and its executables.

Standard library only: this runs before the venv exists.

    ./tplatform bootstrap        create .venv, install ROS 2 Jazzy + deps from PyPI, colcon build,
                                 compile the numba kernels into their cache
    ./tplatform test [ARGS]      bootstrap, then the full pytest suite (ARGS go to pytest)
    ./tplatform demo [ARGS]      bootstrap, then the live demo from self_sensing.launch.yaml
    ./tplatform run PKG EXE ...  bootstrap, then start install/PKG/lib/PKG/EXE like `ros2 run`
    ./tplatform exec CMD ...     bootstrap, then run any command in the workspace environment
    ./tplatform lock             regenerate requirements.txt from requirements.in in a scratch venv

Every step is idempotent: a stamp file records what was installed or built,
and a rerun with nothing changed does nothing. Everything started from here keeps
DDS discovery on this host (ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST) unless the
caller set it.
"""
from __future__ import annotations

import argparse
import ast
import fcntl
import hashlib
import os
import re
import shlex
import shutil
import subprocess
import sys
import sysconfig
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
PYTHON_VERSION = (3, 11)  # the ROS 2 Jazzy wheels on PyPI are cp311 only

# Overridable for tests of the bootstrap itself (a scratch venv, a bad requirements file).
VENV = Path(os.environ.get('TPLATFORM_VENV', ROOT / '.venv'))
REQUIREMENTS = Path(os.environ.get('TPLATFORM_REQUIREMENTS', ROOT / 'requirements.txt'))
BUILD_BASE = ROOT / 'build'
INSTALL_BASE = ROOT / 'install'
LOG_BASE = ROOT / 'log'

# Inputs of the colcon build: a change in any of them triggers a rebuild.
BUILD_INPUTS = ('src', 'config')
BUILD_SUFFIXES = {'.py', '.msg', '.srv', '.xml', '.txt', '.cfg', '.yaml', '.cmake', ''}


class StepError(RuntimeError):
    """A bootstrap step failed: ``step`` names it, ``advice`` says what to do."""

    def __init__(self, step: str, what: str, advice: str) -> None:
        super().__init__(f'{step}: {what}')
        self.step, self.what, self.advice = step, what, advice


def say(msg: str) -> None:
    print(f'[tplatform] {msg}', file=sys.stderr, flush=True)


def sha256_of(*parts: bytes) -> str:
    h = hashlib.sha256()
    for part in parts:
        h.update(part)
        h.update(b'\0')
    return h.hexdigest()


def stamp_ok(path: Path, digest: str) -> bool:
    return path.is_file() and path.read_text().strip() == digest


def run_step(step: str, cmd: list[str], advice: str, *, env: dict | None = None,
             log: Path | None = None, cwd: Path = ROOT) -> None:
    """Run ``cmd``; on failure raise StepError with the tail of its output."""
    say(f'{step}: {" ".join(shlex.quote(c) for c in cmd[:6])}{" ..." if len(cmd) > 6 else ""}')
    try:
        proc = subprocess.run(cmd, cwd=cwd, env=env, stdout=subprocess.PIPE,
                              stderr=subprocess.STDOUT, text=True)
    except FileNotFoundError as exc:
        raise StepError(step, f'cannot start {cmd[0]!r}: {exc.strerror}', advice) from None
    if log is not None:
        log.parent.mkdir(parents=True, exist_ok=True)
        log.write_text(proc.stdout)
    if proc.returncode != 0:
        tail = '\n'.join(proc.stdout.strip().splitlines()[-25:])
        where = f' (full output: {log})' if log else ''
        raise StepError(step, f'exit code {proc.returncode}{where}\n{tail}', advice)


# --------------------------------------------------------------------------- steps

def check_python() -> None:
    if sys.version_info[:2] != PYTHON_VERSION:
        raise StepError('check Python', f'this is Python {sys.version.split()[0]}, '
                        f'the ROS 2 Jazzy wheels need CPython {PYTHON_VERSION[0]}.{PYTHON_VERSION[1]}',
                        'run ./tplatform with a python3.11 first on PATH, or set TPLATFORM_PYTHON=/path/to/python3.11')
    try:
        import venv  # noqa: F401
        import ensurepip  # noqa: F401
    except ImportError:
        raise StepError('check Python', 'the venv/ensurepip modules are missing',
                        'install them (Debian: apt-get install python3.11-venv)') from None


def check_toolchain() -> None:
    """colcon builds tplatform_interfaces with CMake and a C/C++ compiler (rosidl)."""
    missing = [tool for tool, alts in (('C compiler', ('cc', 'gcc', 'clang')),
                                       ('C++ compiler', ('c++', 'g++', 'clang++')),
                                       ('cmake', ('cmake',)), ('make', ('make', 'ninja')))
               if not any(shutil.which(a) for a in alts)]
    if missing:
        raise StepError('check build tools', 'not found on PATH: ' + ', '.join(missing),
                        'install them (Debian/Ubuntu: apt-get install build-essential cmake), '
                        'then rerun ./tplatform bootstrap')


def venv_python() -> Path:
    return VENV / 'bin' / 'python'


def ensure_venv() -> None:
    py = venv_python()
    if py.exists():
        probe = subprocess.run([str(py), '-c', 'import sys; print(sys.version_info[:2])'],
                               capture_output=True, text=True)
        if probe.returncode == 0:
            return
        say(f'create venv: {VENV} is broken, recreating it')
        shutil.rmtree(VENV)
    run_step('create venv', [sys.executable, '-m', 'venv', str(VENV)],
             f'check that {VENV.parent} is writable and has free disk space')


def ensure_requirements() -> None:
    stamp = VENV / '.tplatform-requirements'
    if not REQUIREMENTS.is_file():
        raise StepError('install Python packages', f'{REQUIREMENTS} does not exist',
                        'restore requirements.txt from git (git checkout requirements.txt)')
    digest = sha256_of(REQUIREMENTS.read_bytes(), sys.version.encode())
    if stamp_ok(stamp, digest):
        return
    pip = [str(venv_python()), '-m', 'pip', '--disable-pip-version-check']
    run_step('install Python packages', pip + ['install', '-q', '-r', str(REQUIREMENTS)],
             'pip could not install the pinned packages. Check that the package index is reachable '
             '(pip config list; proxy settings), and that every name and version in '
             f'{REQUIREMENTS.name} exists there; after editing requirements.in run ./tplatform lock',
             log=VENV / 'pip-install.log')
    stamp.unlink(missing_ok=True)
    (VENV / '.tplatform-cmake-patched').unlink(missing_ok=True)
    stamp.write_text(digest + '\n')


def patch_cmake_exports() -> None:
    """The wheels' CMake exports name include folders of the machine that built them.

    Rewrite them to this interpreter's include folder and numpy's (see
    shared/notes/ros2-jazzy-from-pypi.md), else CMake stops with "Imported target
    ... includes non-existent path".
    """
    stamp = VENV / '.tplatform-cmake-patched'
    probe = subprocess.run(
        [str(venv_python()), '-c',
         'import sysconfig, numpy; print(sysconfig.get_paths()["include"]); print(numpy.get_include())'],
        capture_output=True, text=True)
    if probe.returncode != 0:
        raise StepError('patch CMake exports', 'cannot import numpy in the venv:\n' + probe.stderr[-2000:],
                        'delete .venv and rerun ./tplatform bootstrap')
    py_include, np_include = probe.stdout.split()
    digest = sha256_of(py_include.encode(), np_include.encode())
    if stamp_ok(stamp, digest):
        return
    say('patch CMake exports: rewriting the wheels\' build-machine include paths')
    replacements = {
        '/opt/python/cp311-cp311/lib/python3.11/site-packages/numpy/_core/include': np_include,
        '/opt/python/cp311-cp311/include/python3.11': py_include,
    }
    for path in (VENV / 'share').rglob('*.cmake'):
        try:
            text = path.read_text()
        except (UnicodeDecodeError, OSError):
            continue
        new = text
        for old, rep in replacements.items():
            new = new.replace(old, rep)
        if new != text:
            path.write_text(new)
    stamp.write_text(digest + '\n')


def build_inputs_digest() -> str:
    h = hashlib.sha256()
    for top in BUILD_INPUTS:
        for path in sorted((ROOT / top).rglob('*')):
            if not path.is_file() or '__pycache__' in path.parts or path.suffix not in BUILD_SUFFIXES:
                continue
            h.update(str(path.relative_to(ROOT)).encode())
            h.update(path.read_bytes())
    h.update(REQUIREMENTS.read_bytes())
    return h.hexdigest()


def venv_env() -> dict[str, str]:
    env = dict(os.environ)
    env['VIRTUAL_ENV'] = str(VENV)
    env['PATH'] = f'{VENV / "bin"}{os.pathsep}{env.get("PATH", "")}'
    env.pop('PYTHONHOME', None)
    return env


def ensure_build(force: bool = False) -> None:
    stamp = INSTALL_BASE / '.tplatform-build'
    digest = build_inputs_digest()
    if not force and stamp_ok(stamp, digest):
        return
    check_toolchain()
    env = venv_env()
    env['AMENT_PREFIX_PATH'] = str(VENV)
    env['CMAKE_PREFIX_PATH'] = str(VENV)
    env.pop('COLCON_PREFIX_PATH', None)
    env.setdefault('ROS_AUTOMATIC_DISCOVERY_RANGE', 'LOCALHOST')
    run_step('colcon build',
             [str(VENV / 'bin' / 'colcon'), '--log-base', str(LOG_BASE), 'build',
              '--base-paths', 'src', '--build-base', str(BUILD_BASE),
              '--install-base', str(INSTALL_BASE), '--event-handlers', 'console_direct-',
              '--cmake-args', f'-DPython3_EXECUTABLE={venv_python()}', '-DBUILD_TESTING=OFF'],
             'read the error above; a package that does not build is a bug in src/. '
             'If CMake names a missing package, delete .venv and rerun ./tplatform bootstrap',
             env=env, log=LOG_BASE / 'tplatform-colcon-build.log')
    stamp.write_text(digest + '\n')


NUMBA_IMPORT = re.compile(rb'^[ \t]*(import|from)[ \t]+numba\b', re.MULTILINE)


def project_modules() -> dict[str, Path]:
    """Every Python module of the packages in src/, by its dotted name."""
    out: dict[str, Path] = {}
    for package_dir in sorted((ROOT / 'src').iterdir()):
        for path in sorted(package_dir.glob('*/**/*.py')):
            parts = path.relative_to(package_dir).with_suffix('').parts
            if parts[-1] == '__init__':
                parts = parts[:-1]
            out['.'.join(parts)] = path
    return out


def imported_project_modules(path: Path, name: str, modules: dict[str, Path]) -> set[str]:
    """The modules of ``modules`` that the source at ``path`` (module ``name``) imports."""
    package = name if path.name == '__init__.py' else name.rpartition('.')[0]
    found: set[str] = set()
    for node in ast.walk(ast.parse(path.read_bytes(), str(path))):
        if isinstance(node, ast.Import):
            targets = [alias.name for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ''
            if node.level:
                anchor = package.split('.')[:len(package.split('.')) - node.level + 1]
                base = '.'.join([*anchor, base] if base else anchor)
            targets = [base] + [f'{base}.{alias.name}' for alias in node.names]
        else:
            continue
        for target in targets:
            # the module itself and the packages it is in (their __init__ runs first)
            parts = target.split('.')
            found.update('.'.join(parts[:k]) for k in range(1, len(parts) + 1)
                         if '.'.join(parts[:k]) in modules)
    return found


def kernel_sources() -> list[Path]:
    """The source files that define numba kernels and every project module they import,
    directly or not: a compiled kernel freezes the module globals it reads (constants, other
    kernels) as they were when it was compiled."""
    modules = project_modules()
    todo = [name for name, path in modules.items() if NUMBA_IMPORT.search(path.read_bytes())]
    sources: set[str] = set()
    while todo:
        name = todo.pop()
        if name not in sources:
            sources.add(name)
            todo.extend(imported_project_modules(modules[name], name, modules) - sources)
    return sorted(modules[name] for name in sources)


def kernel_sources_digest() -> str:
    """Digest of :func:`kernel_sources`, their paths and contents."""
    h = hashlib.sha256()
    for path in kernel_sources():
        h.update(str(path.relative_to(ROOT)).encode())
        h.update(path.read_bytes())
    return h.hexdigest()


def drop_stale_kernel_caches() -> bool:
    """Delete the numba caches of the install when a kernel source changed: numba checks
    only the cached function's own file, so a caller compiled against a changed kernel of
    another module would keep running the old one. True when caches were dropped."""
    stamp = INSTALL_BASE / '.tplatform-kernel-sources'
    digest = kernel_sources_digest()
    if stamp_ok(stamp, digest):
        return False
    stale = [p for pattern in ('*.nbi', '*.nbc') for p in INSTALL_BASE.rglob(pattern)]
    for path in stale:
        path.unlink()
    if stale:
        say(f'kernel sources changed: {len(stale)} numba cache files removed')
    stamp.write_text(digest + '\n')
    return True


def ensure_kernels() -> None:
    """Compile the numba kernels of the nodes into their cache once per build, so that no
    node start, model switch or test waits 15-20 s for the compiler."""
    stamp = INSTALL_BASE / '.tplatform-kernels'
    digest = (INSTALL_BASE / '.tplatform-build').read_text().strip()
    if drop_stale_kernel_caches():
        stamp.unlink(missing_ok=True)
    if stamp_ok(stamp, digest):
        return
    env = workspace_env()
    for pkg in ('tplatform_estimation', 'tplatform_hw_sim'):
        run_step(f'compile kernels ({pkg})', [str(installed_executable(pkg, 'warm_kernels'))],
                 'read the error above: a kernel that does not compile is a bug in src/',
                 env=env, log=LOG_BASE / f'tplatform-warm-{pkg}.log')
    stamp.write_text(digest + '\n')


def bootstrap(force_build: bool = False) -> None:
    check_python()
    # One bootstrap at a time: two concurrent colcon builds into one install/ corrupt it.
    with open(ROOT / '.tplatform-bootstrap.lock', 'w') as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        ensure_venv()
        ensure_requirements()
        patch_cmake_exports()
        ensure_build(force=force_build)
        ensure_kernels()


# --------------------------------------------------------------------------- environment

def workspace_env() -> dict[str, str]:
    """The environment of `source .venv/bin/activate; source install/setup.bash`."""
    script = (f'source {shlex.quote(str(VENV / "bin" / "activate"))} && '
              f'export AMENT_PREFIX_PATH={shlex.quote(str(VENV))} && '
              f'source {shlex.quote(str(INSTALL_BASE / "setup.bash"))} && env -0')
    proc = subprocess.run(['bash', '-c', script], capture_output=True, env=dict(os.environ))
    if proc.returncode != 0:
        raise StepError('workspace environment', proc.stderr.decode(errors='replace')[-2000:],
                        'rerun ./tplatform bootstrap')
    env = dict(item.split('=', 1) for item in proc.stdout.decode().split('\0') if '=' in item)
    env.setdefault('ROS_AUTOMATIC_DISCOVERY_RANGE', 'LOCALHOST')
    env['TPLATFORM_ROOT'] = str(ROOT)
    env.setdefault('MPLBACKEND', 'Agg')
    return env


def exec_in_workspace(argv: list[str], env: dict[str, str]) -> int:
    try:
        return subprocess.call(argv, env=env)
    except KeyboardInterrupt:
        return 130


def installed_executable(pkg: str, exe: str) -> Path:
    path = INSTALL_BASE / pkg / 'lib' / pkg / exe
    if not path.exists():
        lib = INSTALL_BASE / pkg / 'lib' / pkg
        if not (INSTALL_BASE / pkg).exists():
            known = sorted(p.name for p in INSTALL_BASE.iterdir() if p.is_dir()) if INSTALL_BASE.exists() else []
            raise SystemExit(f"tplatform run: package '{pkg}' not found (installed: {', '.join(known)})")
        exes = sorted(p.name for p in lib.iterdir()) if lib.exists() else []
        raise SystemExit(f"tplatform run: no executable '{exe}' in package '{pkg}' "
                         f"(available: {', '.join(exes) or 'none'})")
    return path


# --------------------------------------------------------------------------- commands

def cmd_bootstrap(args: argparse.Namespace) -> int:
    bootstrap(force_build=args.force_build)
    say(f'workspace ready: {INSTALL_BASE}')
    return 0


def cmd_test(args: argparse.Namespace) -> int:
    bootstrap()
    env = workspace_env()
    # tools/domain_lease.py takes the ROS_DOMAIN_ID lease with domain_coordinator, which is
    # in the venv (this script is standard library only). It replaces this process, so that
    # the process holding the lease is the one that waits for pytest, Ctrl-C included.
    argv = [str(venv_python()), str(ROOT / 'tools' / 'domain_lease.py'), '--label', 'tplatform',
            '--', str(venv_python()), '-m', 'pytest', *(args.pytest_args or ['test'])]
    sys.stdout.flush()
    sys.stderr.flush()
    os.execve(argv[0], argv, env)


def cmd_run(args: argparse.Namespace) -> int:
    bootstrap()
    env = workspace_env()
    exe = installed_executable(args.package, args.executable)
    # Replace this process by the executable (as the shell would), so that signals and
    # the exit code are the node's own, and a supervisor sees one process.
    sys.stdout.flush()
    sys.stderr.flush()
    os.execve(str(exe), [str(exe), *args.args], env)


def cmd_exec(args: argparse.Namespace) -> int:
    bootstrap()
    if not args.command:
        raise SystemExit('tplatform exec: give a command, e.g. ./tplatform exec python -m pytest test/model')
    return exec_in_workspace(args.command, workspace_env())


def cmd_demo(args: argparse.Namespace) -> int:
    bootstrap()
    env = workspace_env()
    return exec_in_workspace([str(venv_python()), '-m', 'tplatform_estimation.cli.demo', *args.demo_args], env)


def cmd_lock(args: argparse.Namespace) -> int:
    """Resolve requirements.in with pip (no install) and pin every distribution it would fetch.

    ``pip freeze`` cannot be used: the ROS wheels carry nested egg-info records
    (rclpy, action_msgs, ...) that are not distributions on the index.
    """
    check_python()
    with tempfile.TemporaryDirectory() as tmp:
        report = Path(tmp) / 'report.json'
        run_step('lock: resolve requirements.in',
                 [sys.executable, '-m', 'pip', 'install', '--dry-run', '--ignore-installed', '-q',
                  '--report', str(report), '-r', str(ROOT / 'requirements.in')],
                 'a name in requirements.in cannot be resolved; fix it')
        import json
        items = json.loads(report.read_text())['install']
    pins = sorted(f"{it['metadata']['name']}=={it['metadata']['version']}" for it in items)
    header = ('# Pinned, complete set of Python packages installed by ./tplatform bootstrap.\n'
              "# Generated from requirements.in by './tplatform lock' "
              f'(CPython {sys.version_info[0]}.{sys.version_info[1]}, {sysconfig.get_platform()}). '
              'Do not edit by hand.\n')
    (ROOT / 'requirements.txt').write_text(header + '\n'.join(pins) + '\n')
    say(f'wrote requirements.txt ({len(pins)} pins)')
    return 0


def parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(
        prog='tplatform', description=__doc__.split('\n\n')[0],
        formatter_class=argparse.RawDescriptionHelpFormatter,
        epilog='examples:\n  ./tplatform demo\n  ./tplatform test -k model\n'
               '  ./tplatform run tplatform_estimation pose_estimator --ros-args '
               '--params-file config/estimation/pose_estimator.yaml\n'
               '  ./tplatform exec python -m pytest test/model -q')
    sub = ap.add_subparsers(dest='command', required=True)
    p = sub.add_parser('bootstrap', help='create .venv, install pinned packages, colcon build')
    p.add_argument('--force-build', action='store_true', help='colcon build even if nothing changed')
    p.set_defaults(func=cmd_bootstrap)
    p = sub.add_parser('test', help='bootstrap, then run the pytest suite (extra args go to pytest)')
    p.add_argument('pytest_args', nargs=argparse.REMAINDER)
    p.set_defaults(func=cmd_test)
    p = sub.add_parser('demo', help='bootstrap, then run the live demo (simulator, RLS, EKF)')
    p.add_argument('demo_args', nargs=argparse.REMAINDER)
    p.set_defaults(func=cmd_demo)
    p = sub.add_parser('run', help='start an installed executable, like `ros2 run PKG EXE ARGS`')
    p.add_argument('package')
    p.add_argument('executable')
    p.add_argument('args', nargs=argparse.REMAINDER)
    p.set_defaults(func=cmd_run)
    p = sub.add_parser('exec', help='run a command in the workspace environment')
    p.add_argument('command', nargs=argparse.REMAINDER)
    p.set_defaults(func=cmd_exec)
    p = sub.add_parser('lock', help='regenerate requirements.txt from requirements.in')
    p.set_defaults(func=cmd_lock)
    return ap


def main(argv: list[str] | None = None) -> int:
    os.environ.setdefault('ROS_AUTOMATIC_DISCOVERY_RANGE', 'LOCALHOST')
    argv = sys.argv[1:] if argv is None else argv
    # Arguments after these subcommands belong to the program they start (pytest, the
    # demo, the executable), options included; argparse's REMAINDER drops leading options.
    # A leading -h/--help is tplatform's own for test and exec, the demo's for demo.
    passthrough = {'test': 'pytest_args', 'demo': 'demo_args', 'exec': 'command'}
    own_help = {'test', 'exec'}
    if argv and argv[0] in passthrough and not (argv[0] in own_help and
                                                {'-h', '--help'} & set(argv[1:2])):
        args = parser().parse_args(argv[:1])
        setattr(args, passthrough[argv[0]], argv[1:])
    elif len(argv) >= 3 and argv[0] == 'run' and not argv[1].startswith('-'):
        args = parser().parse_args(argv[:3])
        args.args = argv[3:]
    else:
        args = parser().parse_args(argv)
    try:
        return args.func(args)
    except StepError as exc:
        print(f'\ntplatform: bootstrap step "{exc.step}" failed: {exc.what}\n'
              f'What to do: {exc.advice}', file=sys.stderr)
        return 2


if __name__ == '__main__':
    sys.exit(main())
