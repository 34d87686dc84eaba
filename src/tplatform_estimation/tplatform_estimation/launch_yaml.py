"""The subset of the ROS 2 YAML launch format that this project's launch files use.

On a robot PC, ``ros2 launch tplatform_estimation self_sensing.launch.yaml`` runs
the file with launch_ros. Machines without launch (PyPI ROS) start the same
processes from the same file through :func:`load_launch`, so the two cannot
diverge. Supported: top-level ``launch:`` list of ``arg`` (name, default,
description) and ``node`` (pkg, exec, name, namespace, output, args, ros_args,
param: ``from`` files and ``name``/``value`` pairs, remap: ``from``/``to``);
substitutions ``$(var NAME)``, ``$(find-pkg-share PKG)``, ``$(env NAME [DEFAULT])``.
Anything else is an error, never silently ignored.
"""
from __future__ import annotations

import os
import re
import shlex
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path

import yaml

_SUBST = re.compile(r'\$\(([a-z-]+)\s*([^)]*)\)')
_NODE_KEYS = {'pkg', 'exec', 'name', 'namespace', 'output', 'args', 'ros_args', 'param', 'remap'}


class LaunchError(ValueError):
    """A launch file outside the supported subset, or an unresolved substitution."""


@dataclass(frozen=True)
class LaunchArg:
    name: str
    default: str | None
    description: str = ''


@dataclass(frozen=True)
class NodeAction:
    """One node of a launch file, with every substitution resolved."""

    package: str
    executable: str
    name: str | None = None
    namespace: str | None = None
    output: str = 'log'
    arguments: tuple[str, ...] = ()
    params_files: tuple[str, ...] = ()
    params: tuple[tuple[str, str], ...] = ()
    remaps: tuple[tuple[str, str], ...] = ()
    extra_ros_arguments: tuple[str, ...] = ()

    def ros_arguments(self) -> list[str]:
        """The command-line arguments that ros2 launch gives this node's executable."""
        out = list(self.arguments) + ['--ros-args']
        if self.name:
            out += ['-r', f'__node:={self.name}']
        if self.namespace:
            out += ['-r', f'__ns:={self.namespace}']
        for path in self.params_files:
            out += ['--params-file', path]
        for key, value in self.params:
            out += ['-p', f'{key}:={value}']
        for src, dst in self.remaps:
            out += ['-r', f'{src}:={dst}']
        return out + list(self.extra_ros_arguments)


@dataclass(frozen=True)
class LaunchDescription:
    args: tuple[LaunchArg, ...]
    nodes: tuple[NodeAction, ...]
    values: Mapping[str, str] = field(default_factory=dict)


def find_package_share(package: str) -> Path:
    for prefix in os.environ.get('AMENT_PREFIX_PATH', '').split(os.pathsep):
        if prefix and (Path(prefix) / 'share' / package / 'package.xml').is_file():
            return Path(prefix) / 'share' / package
    raise LaunchError(f"$(find-pkg-share {package}): package not found on AMENT_PREFIX_PATH "
                      '(source install/setup.bash)')


def _substitute(text: str, values: Mapping[str, str]) -> str:
    def one(match: re.Match) -> str:
        kind, rest = match.group(1), match.group(2).strip()
        if kind == 'var':
            if rest not in values:
                raise LaunchError(f'$(var {rest}): no such launch argument')
            return values[rest]
        if kind == 'find-pkg-share':
            return str(find_package_share(rest))
        if kind == 'env':
            name, _, default = rest.partition(' ')
            if name in os.environ:
                return os.environ[name]
            if default:
                return default
            raise LaunchError(f'$(env {name}): not set and no default')
        raise LaunchError(f'unsupported substitution $({kind} ...)')
    return _SUBST.sub(one, str(text))


def load_launch(path: str | Path, overrides: Mapping[str, str] | None = None) -> LaunchDescription:
    """Parse a YAML launch file; ``overrides`` are ``name:=value`` launch arguments."""
    path = Path(path)
    doc = yaml.safe_load(path.read_text())
    if not isinstance(doc, dict) or not isinstance(doc.get('launch'), list):
        raise LaunchError(f'{path}: expected a top-level "launch:" list')
    overrides = dict(overrides or {})
    args: list[LaunchArg] = []
    values: dict[str, str] = {}
    nodes: list[NodeAction] = []
    for entry in doc['launch']:
        if not isinstance(entry, dict) or len(entry) != 1:
            raise LaunchError(f'{path}: each launch entry is a one-key mapping, got {entry!r}')
        (kind, body), = entry.items()
        if kind == 'arg':
            arg = LaunchArg(body['name'], None if body.get('default') is None else str(body['default']),
                            body.get('description', ''))
            args.append(arg)
            if arg.name in overrides:
                values[arg.name] = str(overrides.pop(arg.name))
            elif arg.default is not None:
                values[arg.name] = _substitute(arg.default, values)
            else:
                raise LaunchError(f'{path}: launch argument {arg.name!r} has no default and was not given')
        elif kind == 'node':
            unknown = set(body) - _NODE_KEYS
            if unknown:
                raise LaunchError(f'{path}: unsupported node keys {sorted(unknown)}')
            sub = lambda v: _substitute(v, values)  # noqa: E731
            files, params = [], []
            for item in body.get('param', []):
                if 'from' in item:
                    files.append(sub(item['from']))
                else:
                    params.append((item['name'], sub(item['value'])))
            nodes.append(NodeAction(
                package=body['pkg'], executable=body['exec'],
                name=sub(body['name']) if body.get('name') else None,
                namespace=sub(body['namespace']) if body.get('namespace') else None,
                output=body.get('output', 'log'),
                arguments=tuple(shlex.split(sub(body.get('args', '')))),
                params_files=tuple(files), params=tuple(params),
                remaps=tuple((sub(r['from']), sub(r['to'])) for r in body.get('remap', [])),
                extra_ros_arguments=tuple(shlex.split(sub(body.get('ros_args', ''))))))
        else:
            raise LaunchError(f'{path}: unsupported launch action {kind!r}')
    if overrides:
        raise LaunchError(f'{path}: unknown launch arguments {sorted(overrides)} '
                          f'(known: {[a.name for a in args]})')
    return LaunchDescription(tuple(args), tuple(nodes), values)
