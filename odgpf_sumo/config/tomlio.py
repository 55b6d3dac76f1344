"""Generic TOML plumbing for frozen dataclass sections: typed loading and scalar writing.

``section_from_dict`` checks a TOML table against a dataclass's annotated fields
(unknown keys rejected, ints accepted for floats) and builds it; ``dict_to_toml``
writes one level of tables of scalars back. The project's schema is in config.py.
"""

from __future__ import annotations

import enum
import tomllib
from dataclasses import fields, is_dataclass
from pathlib import Path
from types import UnionType
from typing import Any, Union, get_args, get_origin, get_type_hints

from odgpf_sumo.errors import ConfigError


def enum_member(name: str, kind: type[enum.Enum], value: Any) -> Any:
    """The member of ``kind`` that ``value`` is or names (its ``.value``); ConfigError listing the values otherwise."""
    if isinstance(value, kind):
        return value
    for member in kind:
        if isinstance(value, str) and value == member.value:
            return member
    allowed = ", ".join(str(m.value) for m in kind)
    raise ConfigError(f"{name} must be one of {allowed}, got {value!r}")


def _coerce(name: str, annotation: Any, value: Any) -> Any:
    """Check a TOML value against a field's annotation; ints are accepted for floats, names for enums."""
    if isinstance(annotation, type) and issubclass(annotation, enum.Enum):
        return enum_member(name, annotation, value)
    if annotation is float:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise ConfigError(f"{name} must be a number, got {value!r}")
        return float(value)
    if annotation is int:
        if isinstance(value, bool) or not isinstance(value, int):
            raise ConfigError(f"{name} must be an integer, got {value!r}")
        return value
    if annotation is str:
        if not isinstance(value, str):
            raise ConfigError(f"{name} must be a string, got {value!r}")
        return value
    if annotation is bool:
        if not isinstance(value, bool):
            raise ConfigError(f"{name} must be true or false, got {value!r}")
        return value
    if get_origin(annotation) in (Union, UnionType) and type(None) in get_args(annotation):  # optional: absent
        inner = [a for a in get_args(annotation) if a is not type(None)]
        return None if value is None else _coerce(name, inner[0], value)
    args = get_args(annotation)
    item: type = args[0] if args else object
    if get_origin(annotation) is tuple and len(args) == 2 and args[1] is Ellipsis and is_dataclass(item):
        if not isinstance(value, (list, tuple)):  # a TOML array of tables
            raise ConfigError(f"{name} must be a list of tables, got {value!r}")
        return tuple(v if isinstance(v, item) else _table_item(f"{name}[{i}]", item, v)
                     for i, v in enumerate(value))
    if get_origin(annotation) is tuple and get_args(annotation) == (str, ...):  # a TOML list of strings
        if not isinstance(value, (list, tuple)) or not all(isinstance(v, str) for v in value):
            raise ConfigError(f"{name} must be a list of strings, got {value!r}")
        return tuple(value)
    raise ConfigError(f"{name}: unsupported type")  # pragma: no cover - schema bug


def _table_item(name: str, cls: type, value: Any) -> Any:
    """One table of an array of tables, its errors prefixed with where it is."""
    try:
        return section_from_dict(cls, value, name)
    except ConfigError as exc:
        text = str(exc)
        raise ConfigError(text if name in text else f"{name}: {text}") from None


def section_from_dict(cls: type, data: dict[str, Any], prefix: str) -> Any:
    if not isinstance(data, dict):
        raise ConfigError(f"[{prefix}] must be a table")
    hints = get_type_hints(cls)
    names = {f.name for f in fields(cls)}
    unknown = sorted(set(data) - names)
    if unknown:
        raise ConfigError(f"unknown key {prefix}.{unknown[0]} (known: {', '.join(sorted(names))})")
    kwargs = {k: _coerce(f"{prefix}.{k}", hints[k], v) for k, v in data.items()}
    return cls(**kwargs)


def read_toml(path: Path) -> dict[str, Any]:
    """A TOML file as a dict; ConfigError (one line) for a missing file, a folder, bytes that are not
    UTF-8 or not TOML, and a file that cannot be read."""
    try:
        with open(path, "rb") as f:
            return tomllib.load(f)
    except FileNotFoundError:
        raise ConfigError(f"no such configuration file: {path}") from None
    except IsADirectoryError:
        raise ConfigError(f"{path} is a folder, not a configuration file") from None
    except UnicodeDecodeError as exc:
        raise ConfigError(f"{path} is not valid TOML: not UTF-8 text (byte {exc.start})") from None
    except tomllib.TOMLDecodeError as exc:
        raise ConfigError(f"{path} is not valid TOML: {exc}") from None
    except OSError as exc:
        raise ConfigError(f"cannot read {path}: {exc.strerror or exc}") from None


_ESCAPES = {"\\": "\\\\", '"': '\\"', "\n": "\\n", "\t": "\\t", "\r": "\\r"}
"""TOML basic strings' escapes; other control characters are written as \\uXXXX."""


def _toml_value(value: Any) -> str:
    if isinstance(value, enum.Enum):  # written as its value, which _coerce reads back
        value = value.value
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        return repr(value)
    if isinstance(value, str):
        return '"' + "".join(_ESCAPES.get(c) or (f"\\u{ord(c):04x}" if ord(c) < 0x20 or ord(c) == 0x7f else c)
                             for c in value) + '"'
    if isinstance(value, (tuple, list)):
        return "[" + ", ".join(_toml_value(v) for v in value) + "]"
    raise TypeError(f"cannot write {value!r} as TOML")


def dict_to_toml(data: dict[str, dict[str, Any]], header: str = "") -> str:
    """Write one level of tables of scalars (and lists of them) as TOML text; a list of tables as ``[[name]]``."""
    lines = [f"# {line}" for line in header.splitlines()]
    for section, values in data.items():
        for table in values if isinstance(values, list) else [values]:  # a list: an array of tables
            if lines:
                lines.append("")
            lines.append(f"[[{section}]]" if isinstance(values, list) else f"[{section}]")
            lines.extend(f"{key} = {_toml_value(value)}" for key, value in table.items())
    return "\n".join(lines) + "\n"
