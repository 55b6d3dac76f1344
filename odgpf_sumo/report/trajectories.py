"""Reading a finished run back for its animation: trajectories.csv, the reference path, the frames' times.

``trajectories.csv`` holds one row per function, step and vehicle: ``function, t_s,
vehicle_id, role, x_m, y_m, heading_deg, speed_mps, length_m, width_m``; ``role`` is
ego, obstacle or traffic, x/y are box centres in SUMO's frame and ``heading_deg``
is relative to the reference path, counter-clockwise positive. The reference
path itself comes from ``timeseries.csv`` (the ego's path_s_m / path_offset_m
beside its x/y pin the straight line down exactly).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import cast

import numpy as np
import pandas as pd

from odgpf_sumo.core.encounters import Role
from odgpf_sumo.core.path import StraightPath
from odgpf_sumo.errors import UserError

TRAJECTORY_FILE = "trajectories.csv"
TRAJECTORY_COLUMNS = ("function", "t_s", "vehicle_id", "role", "x_m", "y_m", "heading_deg", "speed_mps",
                      "length_m", "width_m")
ROLES = tuple(r.value for r in Role)
"""trajectories.csv's roles: core.encounters.Role's values."""


def read_trajectories(path: Path) -> pd.DataFrame:
    """trajectories.csv, checked (UserError, one line, if it is missing or lacks a column)."""
    if not path.is_file():
        raise UserError(f"{path} not found: the run has no trajectories (re-run it with this version)")
    frame = pd.read_csv(path)
    missing = [c for c in TRAJECTORY_COLUMNS if c not in frame.columns]
    if missing:
        raise UserError(f"{path} lacks the column(s) {', '.join(missing)}")
    unknown = sorted(set(frame["role"]) - set(ROLES))
    if unknown:
        raise UserError(f"{path}: unknown role(s) {', '.join(map(str, unknown))}")
    frame["function"] = frame["function"].astype(str)
    frame["vehicle_id"] = frame["vehicle_id"].astype(str)
    return frame


def reference_path(timeseries: pd.DataFrame, length_m: float) -> StraightPath:
    """The straight reference path of one function's run from its timeseries rows.

    Each row gives the ego's centre (x, y) and its (s, e) in the path's frame, so
    x0 = x - c s + sn e, y0 = y - sn s - c e; the heading is the direction of the
    displacement between the first and the farthest row, turned back by the
    path-frame angle between them."""
    first = timeseries.iloc[0]
    far = timeseries.iloc[int(np.argmax(timeseries["path_s_m"].to_numpy()))]
    dx, dy = far["x_m"] - first["x_m"], far["y_m"] - first["y_m"]
    ds, de = far["path_s_m"] - first["path_s_m"], far["path_offset_m"] - first["path_offset_m"]
    heading = math.atan2(dy, dx) - math.atan2(de, ds) if math.hypot(ds, de) > 1e-6 else 0.0
    c, sn = math.cos(heading), math.sin(heading)
    s, e = first["path_s_m"], first["path_offset_m"]
    return StraightPath(first["x_m"] - c * s + sn * e, first["y_m"] - sn * s - c * e, heading, length_m)


@dataclass(frozen=True)
class Track:
    """One function's run, by step: every vehicle's box and the ego's state."""

    function: str
    times_s: np.ndarray
    """The steps' times [s], ascending."""
    rows: list[pd.DataFrame]
    """Per step, its vehicles (trajectories.csv's rows at that time)."""
    path: StraightPath

    def index_at(self, t_s: float) -> int:
        """The last step at or before ``t_s`` (the first one before the run starts, the last after it ends)."""
        i = int(np.searchsorted(self.times_s, t_s + 1e-9, side="right")) - 1
        return min(max(i, 0), len(self.times_s) - 1)


def tracks(results_dir: Path, goal_distance_m: float, functions: list[str] | None = None) -> list[Track]:
    """Each function's Track from ``results_dir``'s trajectories.csv and timeseries.csv, in the run's order."""
    traj = read_trajectories(results_dir / TRAJECTORY_FILE)
    ts_path = results_dir / "timeseries.csv"
    if not ts_path.is_file():
        raise UserError(f"{ts_path} not found")
    ts = pd.read_csv(ts_path)
    present = set(traj["function"])
    names = [f for f in dict.fromkeys(ts["function"].astype(str)) if f in present]  # the run's order
    if functions is not None:
        unknown = [f for f in functions if f not in names]
        if unknown:
            raise UserError(f"--function {', '.join(unknown)}: the run has {', '.join(names)}")
        names = functions
    found = []
    for name in names:
        rows = traj[traj["function"] == name]
        own = ts[ts["function"] == name]
        if own.empty:
            raise UserError(f"timeseries.csv has no rows of {name}")
        groups = {cast(float, t): g for t, g in rows.groupby("t_s", sort=True)}  # t_s: floats
        times = np.array(sorted(groups), dtype=float)
        found.append(Track(name, times, [groups[t] for t in times], reference_path(own, goal_distance_m)))
    return found


def frame_times(tracks_: list[Track], fps: float | None) -> np.ndarray:
    """The animation's frame times [s]: every step (fps None), or ``fps`` frames per simulated second."""
    end = max(float(t.times_s[-1]) for t in tracks_)
    if fps is None:
        steps = np.unique(np.concatenate([t.times_s for t in tracks_]))
        return steps
    count = int(math.floor(end * fps + 1e-9)) + 1
    return np.arange(count) / float(fps)


__all__ = ["ROLES", "TRAJECTORY_COLUMNS", "TRAJECTORY_FILE", "Track", "frame_times", "read_trajectories",
           "reference_path", "tracks"]
