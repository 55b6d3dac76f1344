"""The sane bounds of the configuration's numbers (README, "Bad input"): a value beyond them is a
ConfigError before anything runs, never an allocation of gigabytes, an overflow or a stall.

Each field declares its bounds once, where it is defined: ``bounded(default, ...)`` puts a ``Bounds`` in
the dataclass field's metadata, and ``check_fields`` (the one validator) walks a section's fields and checks
each value against its own: its sign (positive, non-negative or just finite), then its range. What depends
on two fields at once (the wheelbase and the rear axle, a run's number of steps) stays in the section.
"""

from __future__ import annotations

import dataclasses
import enum
import math
from typing import Any, NamedTuple

from odgpf_sumo.errors import ConfigError

MAX_LENGTH_M = 100_000.0
"""Distances along the road (goal, lookahead, positions, obstacles) are at most 100 km [m]."""
MAX_TIME_S = 86_400.0
"""Times (warm-up, a run's length) are at most one day [s]."""
MAX_STEPS = 2_000_000
"""A run has at most this many steps (scenario.max_time_s / simulation.step_length_s)."""
MAX_VEHICLES = 100_000
"""Random traffic of at most this many vehicles."""
MAX_BODY_M = 100.0
"""A vehicle's dimensions are at most this [m]."""
MAX_RATE = 10_000.0
"""Rates and accelerations (deg/s, m/s^2, m/s^3) and the lidar's reach [m] are at most this."""

BOUNDS_KEY = "bounds"
"""The field metadata key that holds a field's Bounds."""


class Sign(enum.Enum):
    """What a value must be before its range is checked (every one a finite number)."""

    POSITIVE = "positive"
    NON_NEGATIVE = "non-negative"
    FINITE = "finite"


class Bounds(NamedTuple):
    """One field's bounds: its sign, then ``low`` / ``high`` (None: none), each closed unless ``*_open``;
    ``integer``: an int, not a float; ``optional``: None (absent) passes."""

    sign: Sign = Sign.FINITE
    low: float | None = None
    high: float | None = None
    low_open: bool = False
    high_open: bool = False
    integer: bool = False
    optional: bool = False


def bounded(default: Any, sign: Sign = Sign.FINITE, *, low: float | None = None, high: float | None = None,
            low_open: bool = False, high_open: bool = False, integer: bool = False,
            optional: bool = False) -> Any:
    """A dataclass field with ``default`` whose value ``check_fields`` holds to these bounds (see Bounds)."""
    return dataclasses.field(default=default, metadata={
        BOUNDS_KEY: Bounds(sign, low, high, low_open, high_open, integer, optional)})


def _text(value: float) -> str:
    return str(value) if isinstance(value, int) else f"{value:g}"


def check_value(name: str, value: Any, bounds: Bounds) -> None:
    """ConfigError (its message naming ``name``) unless ``value`` keeps ``bounds``."""
    if value is None and bounds.optional:
        return
    number = isinstance(value, int) if bounds.integer else isinstance(value, (int, float)) and math.isfinite(value)
    if (isinstance(value, bool) or not number or (bounds.sign is Sign.POSITIVE and value <= 0)
            or (bounds.sign is Sign.NON_NEGATIVE and value < 0)):
        what = "integer" if bounds.integer else "number"
        article = "an" if bounds.sign is Sign.FINITE and bounds.integer else "a"
        kind = "" if bounds.sign is Sign.FINITE and bounds.integer else f"{bounds.sign.value} "
        raise ConfigError(f"{name} must be {article} {kind}{what}, got {value!r}")
    low, high = bounds.low, bounds.high
    if low is not None and bounds.low_open and value <= low:
        raise ConfigError(f"{name} must be greater than {_text(low)}, got {value!r}")
    if high is not None and bounds.high_open and value >= high:
        raise ConfigError(f"{name} must be below {_text(high)}, got {value!r}")
    closed_low = low if low is not None and not bounds.low_open else None
    if (high is not None and not bounds.high_open and value > high) or (closed_low is not None and value < closed_low):
        if closed_low is None:
            assert high is not None  # the test above: the value is beyond a closed bound
            span = f"at most {_text(high)}"
        else:
            span = f"from {_text(closed_low)} to {_text(high)}" if high is not None else f"at least {_text(closed_low)}"
        raise ConfigError(f"{name} must be {span}, got {value!r}")


def check_fields(section: Any, prefix: str) -> None:
    """The one validator: every field of the dataclass ``section`` that declares Bounds (``bounded``),
    in the fields' order; a message names the field as ``prefix`` + its name (e.g. ``vehicle.``)."""
    for f in dataclasses.fields(section):
        bounds = f.metadata.get(BOUNDS_KEY)
        if bounds is not None:
            check_value(prefix + f.name, getattr(section, f.name), bounds)


def field_bounds(section: type, name: str) -> Bounds:
    """The Bounds the dataclass ``section`` declares for its field ``name``."""
    return next(f.metadata[BOUNDS_KEY] for f in dataclasses.fields(section) if f.name == name)


def at_most(name: str, value: float, high: float) -> None:
    """ConfigError unless ``value`` is at most ``high`` (for a bound that holds only in some settings)."""
    if value > high:
        raise ConfigError(f"{name} must be at most {_text(high)}, got {value!r}")


def check_steps(max_time_s: float, step_length_s: float) -> None:
    steps = max_time_s / step_length_s
    if steps > MAX_STEPS:
        raise ConfigError(f"scenario.max_time_s / simulation.step_length_s must be at most {MAX_STEPS} steps, "
                          f"got {steps:.0f}")
