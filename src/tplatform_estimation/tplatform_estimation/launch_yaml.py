"""The subset of the ROS 2 YAML launch format that this project's launch files use.

On a robot PC, ``ros2 launch tplatform_estimation self_sensing.launch.yaml`` runs
the file with launch_ros. Machines without launch (PyPI ROS) start the same
processes from the same file through :func:`load_launch`, so the two cannot
diverge. Supported, with launch_ros's meaning:

* top level: a ``launch:`` list of actions;
* ``arg`` (name, default, description), at the top level only;
* ``node`` (pkg, exec, name, namespace, output, args, ros_args, param: ``from`` files and
  ``name``/``value`` pairs, remap: ``from``/``to``);
* ``group`` (``children``: a list of actions, or the list itself; ``scoped``, default true:
  a namespace pushed inside ends with the group);
* ``push-ros-namespace`` (namespace: relative to the one pushed before, or absolute);
* ``if`` / ``unless`` on any action: the substituted text must be true/false/1/0 (any case),
  as launch's IfCondition / UnlessCondition require;
* substitutions ``$(var NAME)``, ``$(find-pkg-share PKG)``, ``$(env NAME [DEFAULT])``.

Anything else (other actions or keys, ``$(eval ...)``, nested substitutions) is an error,
never silently ignored: a construct this parser skipped would start a different system
here than ``ros2 launch`` does on the robot.
"""
from __future__ import annotations

import os
import re
import shlex
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

_SUBST = re.compile(r'\$\(([a-z-]+)\s*([^)]*)\)')
_CONDITION_KEYS = {'if', 'unless'}
_ARG_KEYS = {'name', 'default', 'description'}
_NODE_KEYS = {'pkg', 'exec', 'name', 'namespace', 'output', 'args', 'ros_args', 'param',
              'remap'} | _CONDITION_KEYS
_GROUP_KEYS = {'children', 'scoped'} | _CONDITION_KEYS
_PUSH_NS_KEYS = {'namespace'} | _CONDITION_KEYS
# launch.conditions: the only texts an if/unless condition may evaluate to.
_TRUE, _FALSE = ('true', '1'), ('false', '0')


class LaunchError(ValueError):
    """A launch file outside the supported subset, or an unresolved substitution."""


@dataclass(frozen=True)
class LaunchArg:
    name: str
    default: str | None
    description: str = ''


@dataclass(frozen=True)
class NodeAction:
    """One node of a launch file, with every substitution resolved; ``namespace`` is the
    node's full namespace (pushed namespaces included), None for the root namespace."""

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

    def param(self, key: str) -> str | None:
        """The value given to parameter ``key`` (the last one, as on a command line), or None."""
        values = [v for k, v in self.params if k == key]
        return values[-1] if values else None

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
            # '' as a YAML empty string: a bare 'key:=' is no value to rcl (launch_ros
            # turns an empty substitution into '' the same way)
            out += ['-p', f'{key}:={value}' if value != '' else f"{key}:=''"]
        for src, dst in self.remaps:
            out += ['-r', f'{src}:={dst}']
        return out + list(self.extra_ros_arguments)


@dataclass(frozen=True)
class LaunchDescription:
    args: tuple[LaunchArg, ...]
    nodes: tuple[NodeAction, ...]
    values: Mapping[str, str] = field(default_factory=dict)

    def node(self, executable: str) -> NodeAction | None:
        """The (first) node that runs ``executable``, None when the file starts none."""
        return next((n for n in self.nodes if n.executable == executable), None)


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


def evaluate_condition(text: str) -> bool:
    """A substituted ``if``/``unless`` text as launch evaluates it: true/1 or false/0, any case."""
    word = text.strip().lower()
    if word in _TRUE:
        return True
    if word in _FALSE:
        return False
    raise LaunchError(f'condition {text!r} is neither true nor false (expected one of '
                      f'{", ".join(_TRUE + _FALSE)}, any case)')


def push_namespace(current: str, pushed: str) -> str:
    """launch_ros's push-ros-namespace: a relative ``pushed`` goes under ``current``, an
    absolute one replaces it; trailing '/' dropped; '' is the root namespace."""
    combined = pushed if pushed.startswith('/') else f'{current}/{pushed}'
    return combined.rstrip('/')


@dataclass
class _Scope:
    """What the actions parsed so far have set: launch argument values and the namespace."""

    values: dict[str, str]
    namespace: str = ''

    def copy(self) -> _Scope:
        return _Scope(dict(self.values), self.namespace)


class _Parser:
    def __init__(self, path: Path, overrides: Mapping[str, str]) -> None:
        self.path = path
        self.overrides = dict(overrides)
        self.args: list[LaunchArg] = []
        self.nodes: list[NodeAction] = []

    def error(self, text: str) -> LaunchError:
        return LaunchError(f'{self.path}: {text}')

    def actions(self, entries: Any, scope: _Scope, *, top: bool) -> None:
        if not isinstance(entries, list):
            raise self.error(f'expected a list of actions, got {entries!r}')
        for entry in entries:
            if not isinstance(entry, dict) or len(entry) != 1:
                raise self.error(f'each launch entry is a one-key mapping, got {entry!r}')
            (kind, body), = entry.items()
            if kind == 'arg':
                if not top:
                    raise self.error('arg is supported at the top level only')
                self.arg(body, scope)
            elif kind == 'node':
                self.node(body, scope)
            elif kind == 'group':
                self.group(body, scope)
            elif kind == 'push-ros-namespace':
                self.push_ros_namespace(body, scope)
            else:
                raise self.error(f'unsupported launch action {kind!r}')

    def check_keys(self, kind: str, body: Any, allowed: set[str]) -> dict:
        if not isinstance(body, dict):
            raise self.error(f'{kind}: expected a mapping, got {body!r}')
        unknown = set(body) - allowed
        if unknown:
            raise self.error(f'unsupported {kind} keys {sorted(unknown)}')
        return body

    def enabled(self, kind: str, body: dict, scope: _Scope) -> bool:
        """The action's if/unless condition (true without one)."""
        if 'if' in body and 'unless' in body:
            raise self.error(f"{kind}: 'if' and 'unless' cannot be used together")
        for key, want in (('if', True), ('unless', False)):
            if key in body:
                if not isinstance(body[key], str):
                    # launch_yaml reads conditions as text; a YAML bool is refused there
                    raise self.error(f"{kind}: '{key}' must be text such as $(var x) or "
                                     f"'true', got {body[key]!r}")
                try:
                    return evaluate_condition(_substitute(body[key], scope.values)) == want
                except LaunchError as exc:
                    raise self.error(f'{kind}: {key}: {exc}') from None
        return True

    def arg(self, body: Any, scope: _Scope) -> None:
        body = self.check_keys('arg', body, _ARG_KEYS)
        if 'name' not in body:
            raise self.error(f'arg without a name: {body!r}')
        default = body.get('default')
        arg = LaunchArg(str(body['name']), None if default is None else str(default),
                        str(body.get('description', '')))
        self.args.append(arg)
        if arg.name in self.overrides:
            scope.values[arg.name] = str(self.overrides.pop(arg.name))
        elif arg.default is not None:
            scope.values[arg.name] = _substitute(arg.default, scope.values)
        else:
            raise self.error(f'launch argument {arg.name!r} has no default and was not given')

    def group(self, body: Any, scope: _Scope) -> None:
        if isinstance(body, list):          # the short form: the list of children itself
            body = {'children': body}
        body = self.check_keys('group', body, _GROUP_KEYS)
        if not self.enabled('group', body, scope):
            return
        scoped = body.get('scoped', True)
        if isinstance(scoped, str):
            scoped = evaluate_condition(_substitute(scoped, scope.values))
        elif not isinstance(scoped, bool):
            raise self.error(f'group: scoped must be true or false, got {scoped!r}')
        if 'children' not in body:
            raise self.error('group without children')
        inner = scope.copy() if scoped else scope
        self.actions(body['children'], inner, top=False)

    def push_ros_namespace(self, body: Any, scope: _Scope) -> None:
        body = self.check_keys('push-ros-namespace', body, _PUSH_NS_KEYS)
        if 'namespace' not in body:
            raise self.error('push-ros-namespace without a namespace')
        if self.enabled('push-ros-namespace', body, scope):
            pushed = _substitute(body['namespace'], scope.values)
            scope.namespace = push_namespace(scope.namespace, pushed)

    def node(self, body: Any, scope: _Scope) -> None:
        body = self.check_keys('node', body, _NODE_KEYS)
        if not self.enabled('node', body, scope):
            return
        sub = lambda v: _substitute(v, scope.values)  # noqa: E731
        files, params = [], []
        for item in body.get('param', []):
            if isinstance(item, dict) and set(item) == {'from'}:
                files.append(sub(item['from']))
            elif isinstance(item, dict) and set(item) == {'name', 'value'}:
                params.append((str(item['name']), sub(item['value'])))
            else:
                raise self.error(f'node {body.get("name") or body.get("exec")}: a param is '
                                 f'{{from: FILE}} or {{name: N, value: V}}, got {item!r}')
        # the node's own namespace is relative to the pushed one unless absolute
        own = sub(body['namespace']) if body.get('namespace') else ''
        namespace = push_namespace(scope.namespace, own) if own or scope.namespace else ''
        self.nodes.append(NodeAction(
            package=body['pkg'], executable=body['exec'],
            name=sub(body['name']) if body.get('name') else None,
            namespace=namespace or None,
            output=body.get('output', 'log'),
            arguments=tuple(shlex.split(sub(body.get('args', '')))),
            params_files=tuple(files), params=tuple(params),
            remaps=tuple((sub(r['from']), sub(r['to'])) for r in body.get('remap', [])),
            extra_ros_arguments=tuple(shlex.split(sub(body.get('ros_args', ''))))))


def load_launch(path: str | Path, overrides: Mapping[str, str] | None = None) -> LaunchDescription:
    """Parse a YAML launch file; ``overrides`` are ``name:=value`` launch arguments. The
    nodes are those whose conditions hold, in the order of the file."""
    path = Path(path)
    doc = yaml.safe_load(path.read_text())
    if not isinstance(doc, dict) or not isinstance(doc.get('launch'), list):
        raise LaunchError(f'{path}: expected a top-level "launch:" list')
    parser = _Parser(path, overrides or {})
    scope = _Scope({})
    parser.actions(doc['launch'], scope, top=True)
    if parser.overrides:
        raise LaunchError(f'{path}: unknown launch arguments {sorted(parser.overrides)} '
                          f'(known: {[a.name for a in parser.args]})')
    return LaunchDescription(tuple(parser.args), tuple(parser.nodes), scope.values)
