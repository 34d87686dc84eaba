"""One declaration per parameter: name, unit, default, range and meaning.

Nodes declare their ROS parameters from a :class:`ParamTable` (see
``tplatform_core.ros.parameters``); command-line tools and tests read the
same YAML files through :meth:`ParamTable.load_yaml`, so a value means the same
thing everywhere and is checked by the same code. The YAML files are ROS 2
parameter files (``/**/node_name: {ros__parameters: {...}}``, the node in any namespace) so
that ``--ros-args --params-file FILE`` takes them unchanged.

This module imports no rclpy.
"""
from __future__ import annotations

import math
import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Union

import yaml

Scalar = Union[bool, int, float, str]
Value = Union[Scalar, tuple]


class ParameterError(ValueError):
    """A parameter value or parameter file that cannot be used; the message names the key."""


@dataclass(frozen=True)
class ParamSpec:
    """Declaration of one parameter.

    ``default`` fixes the type: bool, int, float, str, or a tuple (an array) of
    ``item`` (float or str). ``low``/``high`` are inclusive bounds for numbers and
    for every element of a float array; ``choices`` restricts a string (or every
    element of a string array); ``length`` fixes the length of an array (``None``:
    any length, at least one for float arrays).
    """

    name: str
    default: Value
    unit: str
    doc: str
    low: float | None = None
    high: float | None = None
    choices: tuple[str, ...] = ()
    length: int | None = None
    read_only: bool = False
    item: type = float
    #: The value normally comes from a calibration (the node's file leaves it commented
    #: out, so that a value given there or on the command line is an explicit override).
    calibrated: bool = False

    def __post_init__(self) -> None:
        # A declaration must satisfy itself; this catches typos in tables.
        self.validate(self.default)

    @property
    def kind(self) -> type:
        """Python type of the value: bool, int, float, str or tuple (of floats)."""
        return type(self.default) if not isinstance(self.default, tuple) else tuple

    def range_text(self) -> str:
        """Human-readable allowed range, for error messages and YAML comments."""
        if self.choices and self.kind is str:
            return 'one of ' + ', '.join(repr(c) for c in self.choices)
        if self.kind in (bool, str):
            return 'any ' + self.kind.__name__
        lo = '-inf' if self.low is None else f'{self.low:g}'
        hi = '+inf' if self.high is None else f'{self.high:g}'
        text = f'[{lo}, {hi}]'
        if self.kind is tuple:
            if self.item is str:
                return 'a list of strings' + (
                    ', each one of ' + ', '.join(repr(c) for c in self.choices) if self.choices else '')
            size = f'{self.length} numbers' if self.length else 'numbers'
            text = f'{size}, each in {text}'
        return text

    def _fail(self, value: Any, why: str) -> ParameterError:
        return ParameterError(
            f"parameter '{self.name}': {why} (got {value!r}; allowed: {self.range_text()}"
            + (f' {self.unit}' if self.unit and self.unit != '-' else '') + ')')

    def _number(self, value: Any, integer: bool) -> float | int:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise self._fail(value, 'not a number')
        if integer and not float(value).is_integer():
            raise self._fail(value, 'not an integer')
        if not math.isfinite(value):
            raise self._fail(value, 'not finite')
        if self.low is not None and value < self.low:
            raise self._fail(value, 'below the minimum')
        if self.high is not None and value > self.high:
            raise self._fail(value, 'above the maximum')
        return int(value) if integer else float(value)

    def validate(self, value: Any) -> Value:
        """Return ``value`` converted to this parameter's type, or raise ParameterError."""
        kind = self.kind
        if kind is bool:
            if not isinstance(value, bool):
                raise self._fail(value, 'not a boolean')
            return value
        if kind is str:
            if not isinstance(value, str):
                raise self._fail(value, 'not a string')
            if self.choices and value not in self.choices:
                raise self._fail(value, 'not an allowed choice')
            return value
        if kind is tuple:
            if isinstance(value, (str, bytes)) or not isinstance(value, Sequence):
                raise self._fail(value, 'not a list')
            if self.item is str:
                if not all(isinstance(v, str) for v in value):
                    raise self._fail(value, 'not a list of strings')
                if self.choices and any(v not in self.choices for v in value):
                    raise self._fail(value, 'has an element that is not an allowed choice')
                if self.length is not None and len(value) != self.length:
                    raise self._fail(value, f'needs exactly {self.length} strings')
                return tuple(value)
            items = tuple(self._number(v, integer=False) for v in value)
            if self.length is not None and len(items) != self.length:
                raise self._fail(value, f'needs exactly {self.length} numbers')
            if not items:
                raise self._fail(value, 'is empty')
            return items
        return self._number(value, integer=kind is int)


@dataclass(frozen=True)
class ParamTable:
    """The parameters of one node (or tool), with the node name used in YAML files."""

    node: str
    specs: tuple[ParamSpec, ...]

    def __post_init__(self) -> None:
        names = [s.name for s in self.specs]
        if len(set(names)) != len(names):
            raise ValueError(f'duplicate parameter names in table {self.node!r}')

    def __getitem__(self, name: str) -> ParamSpec:
        for spec in self.specs:
            if spec.name == name:
                return spec
        raise ParameterError(f"unknown parameter '{name}' for {self.node} "
                             f"(known: {', '.join(self.names())})")

    def __contains__(self, name: object) -> bool:
        return any(s.name == name for s in self.specs)

    def names(self) -> list[str]:
        return [s.name for s in self.specs]

    def defaults(self) -> dict[str, Value]:
        return {s.name: s.default for s in self.specs}

    def validate(self, values: Mapping[str, Any], *, partial: bool = False) -> dict[str, Value]:
        """Validate ``values``; unknown keys are errors. Missing keys take defaults
        unless ``partial``, in which case only the given keys are returned."""
        out: dict[str, Value] = {} if partial else self.defaults()
        for key, value in values.items():
            out[key] = self[key].validate(value)
        return out

    def load_yaml(self, path: str | Path | None, *, node: str | None = None,
                  overrides: Mapping[str, Any] | None = None) -> dict[str, Value]:
        """Defaults, then the values of ``path`` for this node, then ``overrides``.

        ``path`` is a ROS 2 parameter file: ``{node: {ros__parameters: {...}}}``;
        a ``/**`` section applies to every node. ``None`` means defaults only.
        """
        values: dict[str, Any] = {}
        if path is not None:
            values.update(read_ros_params_file(path, node or self.node))
        if overrides:
            values.update(overrides)
        try:
            return self.validate(values)
        except ParameterError as exc:
            where = f' in {path}' if path is not None else ''
            raise ParameterError(f'{exc}{where}') from None

    def to_yaml(self, values: Mapping[str, Any] | None = None) -> str:
        """A commented ROS 2 parameter file: meaning, unit, default and range of each key.

        The section is ``/**/<node>``: rcl matches a plain ``<node>`` key to the root
        namespace only, so a node started in /robot_a would silently run its defaults; the
        wildcard matches the node in any namespace, the root included."""
        vals = self.validate(values or {})
        lines = [f'{node_section(self.node)}:', '  ros__parameters:']
        for spec in self.specs:
            unit = '' if spec.unit in ('', '-') else f' [{spec.unit}]'
            lines.append(f'    # {spec.doc}{unit}')
            lines.append(f'    # default: {_yaml_scalar(spec.default)}; allowed: {spec.range_text()}')
            if spec.calibrated and spec.name not in (values or {}):
                lines.append('    # normally from the calibration; uncomment to override it')
                lines.append(f'    # {spec.name}: {_yaml_scalar(vals[spec.name])}')
            else:
                lines.append(f'    {spec.name}: {_yaml_scalar(vals[spec.name])}')
        return '\n'.join(lines) + '\n'


class Yaml12Loader(yaml.SafeLoader):
    """SafeLoader that reads ``1e-8`` as a float, as YAML 1.2 and ROS's parameter parser do
    (PyYAML's YAML 1.1 rules would make it a string)."""


Yaml12Loader.add_implicit_resolver(
    'tag:yaml.org,2002:float',
    re.compile(r"""^(?:[-+]?(?:[0-9][0-9_]*)\.[0-9_]*(?:[eE][-+]?[0-9]+)?
                   |[-+]?(?:[0-9][0-9_]*)(?:[eE][-+]?[0-9]+)
                   |\.[0-9_]+(?:[eE][-+]?[0-9]+)?
                   |[-+]?\.(?:inf|Inf|INF)
                   |\.(?:nan|NaN|NAN))$""", re.X),
    list('-+0123456789.'))


def load_yaml_text(text: str):
    """Parse YAML text with :class:`Yaml12Loader`."""
    return yaml.load(text, Loader=Yaml12Loader)  # noqa: S506 (a SafeLoader subclass)


def _yaml_scalar(value: Value) -> str:
    if isinstance(value, tuple):
        return '[' + ', '.join(_yaml_scalar(v) for v in value) + ']'
    if isinstance(value, float):
        text = repr(value)
        mantissa, e, exponent = text.partition('e')
        return (mantissa if '.' in mantissa else mantissa + '.0') + (e + exponent if e else '')
    return yaml.safe_dump(value, default_flow_style=True).strip().removesuffix('...').strip()


def node_section(node: str) -> str:
    """The key of ``node``'s section in the parameter files this project writes: the node in
    any namespace (rcl's ``/**`` wildcard)."""
    return f'/**/{node}'


def read_ros_params_file(path: str | Path, node: str) -> dict[str, Any]:
    """The ``ros__parameters`` of ``node`` in a ROS 2 parameter file: the sections ``/**``,
    ``/**/<node>``, ``<node>`` and ``/<node>`` (the ones rcl applies to the node in the root
    namespace), later ones winning as the more specific."""
    path = Path(path)
    try:
        doc = load_yaml_text(path.read_text())
    except OSError as exc:
        raise ParameterError(f'cannot read parameter file {path}: {exc.strerror}') from None
    except yaml.YAMLError as exc:
        raise ParameterError(f'parameter file {path} is not valid YAML: {exc}') from None
    if doc is None:
        return {}
    if not isinstance(doc, dict):
        raise ParameterError(f'parameter file {path}: top level must map node names to sections')
    values: dict[str, Any] = {}
    for key in ('/**', node_section(node), node, '/' + node):
        section = doc.get(key)
        if section is None:
            continue
        if not isinstance(section, dict) or not isinstance(section.get('ros__parameters'), dict):
            raise ParameterError(f"parameter file {path}: section '{key}' needs a "
                                 "'ros__parameters' mapping")
        values.update(section['ros__parameters'])
    return values
