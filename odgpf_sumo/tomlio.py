"""Generic TOML plumbing for frozen dataclass sections: typed loading and scalar writing.

``section_from_dict`` checks a TOML table against a dataclass's annotated fields
(unknown keys rejected, ints accepted for floats) and builds it; ``dict_to_toml``
writes one level of tables of scalars back. The project's schema is in config.py.
"""

from __future__ import annotations

import enum
from dataclasses import fields
from typing import Any, get_args, get_origin, get_type_hints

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
    if get_origin(annotation) is tuple and get_args(annotation) == (str, ...):  # a TOML list of strings
        if not isinstance(value, (list, tuple)) or not all(isinstance(v, str) for v in value):
            raise ConfigError(f"{name} must be a list of strings, got {value!r}")
        return tuple(value)
    raise ConfigError(f"{name}: unsupported type")  # pragma: no cover - schema bug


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
        escaped = value.replace("\\", "\\\\").replace('"', '\\"')
        return f'"{escaped}"'
    if isinstance(value, (tuple, list)):
        return "[" + ", ".join(_toml_value(v) for v in value) + "]"
    raise TypeError(f"cannot write {value!r} as TOML")


def dict_to_toml(data: dict[str, dict[str, Any]], header: str = "") -> str:
    """Write one level of tables of scalars (and lists of them) as TOML text."""
    lines = [f"# {line}" for line in header.splitlines()]
    for section, values in data.items():
        if lines:
            lines.append("")
        lines.append(f"[{section}]")
        lines.extend(f"{key} = {_toml_value(value)}" for key, value in values.items())
    return "\n".join(lines) + "\n"
