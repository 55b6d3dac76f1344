"""The sane bounds of the configuration's numbers (README, "Bad input"): a value beyond them is a
ConfigError before anything runs, never an allocation of gigabytes, an overflow or a stall.

``BOUNDS`` maps ``section.key`` to (lowest, highest) on top of each section's own sign checks
(config.py); ``check_bounds`` applies a section's.
"""

from __future__ import annotations

import math
from typing import Any

from odgpf_sumo.errors import ConfigError

MAX_LENGTH_M = 100_000.0
"""Distances along the road (goal, lookahead, positions) are at most 100 km [m]."""
MAX_TIME_S = 86_400.0
"""Times (warm-up, a run's length) are at most one day [s]."""
MAX_STEPS = 2_000_000
"""A run has at most this many steps (scenario.max_time_s / simulation.step_length_s)."""
MAX_VEHICLES = 100_000
"""Random traffic of at most this many vehicles."""

_BODY = {k: (None, 100.0) for k in ("wheelbase_m", "cog_to_rear_axle_m", "track_width_m", "cog_height_m",
                                    "length_m", "width_m")}
BOUNDS: dict[str, dict[str, tuple[float | None, float]]] = {
    "vehicle": {**_BODY, "max_steer_rate_dps": (None, 10_000.0), "max_accel_mps2": (None, 10_000.0),
                "max_decel_mps2": (None, 10_000.0)},
    "lidar": {"resolution_deg": (0.01, 360.0), "range_m": (None, 10_000.0), "cluster_gap_m": (None, 10_000.0),
              "mount_x_m": (-100.0, 100.0), "mount_y_m": (-100.0, 100.0)},
    "field": {"resolution_deg": (0.001, 180.0), "gamma_linear": (None, 1e6), "gamma_parabola": (None, 1e6),
              "gamma_modified_linear": (None, 1e6), "gamma_exponential": (None, 10.0),
              "gamma_modified_exponential": (None, 10.0), "predict_s": (None, 60.0)},
    "scenario": {"ego_start_m": (-MAX_LENGTH_M, MAX_LENGTH_M), "goal_distance_m": (None, MAX_LENGTH_M),
                 "speed_mps": (None, 100.0), "goal_tolerance_m": (None, MAX_LENGTH_M),
                 "max_time_s": (None, MAX_TIME_S), "stopped_end_s": (None, MAX_TIME_S)},
    "simulation": {"step_length_s": (0.001, 1.0), "lateral_resolution_m": (None, 100.0),  # SUMO counts in ms
                   "lane_change_duration_s": (None, 600.0)},
    "traffic": {"vehicles": (None, MAX_VEHICLES), "begin_s": (-365 * MAX_TIME_S, 365 * MAX_TIME_S),
                "warmup_s": (None, MAX_TIME_S), "warmup_step_s": (0.001, 60.0),
                "clear_behind_m": (None, 1000.0), "clear_ahead_m": (None, 1000.0)},
    "metrics": {"ttc_threshold_s": (None, 3600.0), "ttc_horizon_s": (None, 3600.0)},
}


def positive(name: str, value: float) -> None:
    """ConfigError unless ``value`` is a finite number above zero."""
    if not (isinstance(value, (int, float)) and math.isfinite(value) and value > 0):
        raise ConfigError(f"{name} must be a positive number, got {value!r}")


def non_negative(name: str, value: float) -> None:
    if not (isinstance(value, (int, float)) and math.isfinite(value) and value >= 0):
        raise ConfigError(f"{name} must be a non-negative number, got {value!r}")


def finite(name: str, value: float) -> None:
    if not (isinstance(value, (int, float)) and math.isfinite(value)):
        raise ConfigError(f"{name} must be a finite number, got {value!r}")


def at_most(name: str, value: float, high: float, low: float | None = None) -> None:
    """ConfigError unless ``value`` is at most ``high`` (and at least ``low``)."""
    if value > high or (low is not None and value < low):
        span = f"from {low:g} to {high:g}" if low is not None else f"at most {high:g}"
        raise ConfigError(f"{name} must be {span}, got {value!r}")


def check_bounds(section: str, values: Any) -> None:
    """Apply ``BOUNDS[section]`` to the dataclass ``values`` (its own sign checks come first)."""
    for key, (low, high) in BOUNDS.get(section, {}).items():
        at_most(f"{section}.{key}", getattr(values, key), high, low)
    if section == "traffic" and values.warmup_until_traffic:
        at_most("traffic.warmup_max_s", values.warmup_max_s, MAX_TIME_S)
    if section == "scenario" and any(c in values.lane for c in "\n\r\0"):
        raise ConfigError(f"scenario.lane must be one line, got {values.lane!r}")


def check_steps(max_time_s: float, step_length_s: float) -> None:
    steps = max_time_s / step_length_s
    if steps > MAX_STEPS:
        raise ConfigError(f"scenario.max_time_s / simulation.step_length_s must be at most {MAX_STEPS} steps, "
                          f"got {steps:.0f}")
