"""Per-step records of a run, kept in preallocated arrays, and the run's summary."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

TIMESERIES_COLUMNS = (
    "t_s", "x_m", "y_m", "heading_deg", "yaw_rate_dps", "steer_deg", "speed_mps", "lat_acc_mps2",
    "desired_heading_deg", "min_gap_m", "n_obstacles", "path_s_m", "path_offset_m", "sumo_position_error_m",
)
"""Columns recorded every step. x/y are the ego's centre in SUMO's frame; headings are
relative to the reference path, counter-clockwise positive; path_offset_m is left of the path."""

SUMMARY_COLUMNS = (
    "function", "reached_goal", "collided", "min_gap_m", "max_abs_lat_acc_mps2", "max_abs_yaw_rate_dps",
    "max_abs_heading_deg", "max_lateral_deviation_m", "time_to_goal_s", "initial_min_angle_deg",
    "rollover_margin", "sumo_reported_collision", "max_sumo_position_error_m", "steps",
)


class Recorder:
    """Rows of TIMESERIES_COLUMNS in one array allocated up front (no growth per step)."""

    def __init__(self, max_steps: int) -> None:
        self._data = np.full((max_steps, len(TIMESERIES_COLUMNS)), np.nan)
        self._n = 0

    def append(self, row: tuple[float, ...]) -> None:
        if self._n >= self._data.shape[0]:
            raise RuntimeError("recorder is full")  # the episode sizes it for max_time_s
        self._data[self._n] = row
        self._n += 1

    def __len__(self) -> int:
        return self._n

    def column(self, name: str) -> np.ndarray:
        return self._data[: self._n, TIMESERIES_COLUMNS.index(name)]

    def array(self) -> np.ndarray:
        """The recorded rows, shape (steps, columns) (a view, not a copy)."""
        return self._data[: self._n]


@dataclass(frozen=True)
class RunOutcome:
    """What the episode loop knows at its end, besides the recorded rows."""

    reached_goal: bool
    collided: bool
    sumo_reported_collision: bool
    time_to_goal_s: float
    initial_min_angle_deg: float


def _max_abs(values: np.ndarray) -> float:
    return float(np.max(np.abs(values))) if values.size else math.nan


def summarize(function: str, rec: Recorder, outcome: RunOutcome, max_lat_acc_mps2: float) -> dict[str, object]:
    """One summary row (SUMMARY_COLUMNS) from a run's records."""
    gaps = rec.column("min_gap_m")
    peak_lat = _max_abs(rec.column("lat_acc_mps2"))
    errors = rec.column("sumo_position_error_m")
    finite_errors = errors[np.isfinite(errors)]
    return {
        "function": function,
        "reached_goal": outcome.reached_goal,
        "collided": outcome.collided,
        "min_gap_m": float(np.min(gaps)) if gaps.size else math.inf,
        "max_abs_lat_acc_mps2": peak_lat,
        "max_abs_yaw_rate_dps": _max_abs(rec.column("yaw_rate_dps")),
        "max_abs_heading_deg": _max_abs(rec.column("heading_deg")),
        "max_lateral_deviation_m": _max_abs(rec.column("path_offset_m")),
        "time_to_goal_s": outcome.time_to_goal_s,
        "initial_min_angle_deg": outcome.initial_min_angle_deg,
        "rollover_margin": max_lat_acc_mps2 / peak_lat if peak_lat > 0 else math.inf,
        "sumo_reported_collision": outcome.sumo_reported_collision,
        "max_sumo_position_error_m": float(finite_errors.max()) if finite_errors.size else math.nan,
        "steps": len(rec),
    }
