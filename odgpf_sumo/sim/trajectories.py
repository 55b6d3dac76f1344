"""Every vehicle's trajectory in a run (trajectories.csv): the ego, every scenario obstacle and every
traffic vehicle within lidar range, one row per step and vehicle.

The loop keeps, per step, only references to what it read anyway (the surroundings' boxes and ids)
and, with moving obstacles, their poses; ``build`` makes the table once the run is over. Positions are
box centres in SUMO's x/y frame; headings are degrees relative to the reference path, counter-clockwise
positive (as in timeseries.csv). Parked obstacles stand where they were placed, at speed 0; a moving
obstacle's speed is SUMO's; a traffic vehicle's is SUMO's own speed along its heading (``VAR_SPEED`` from the
context subscription), not its displacement: an instantaneous lane change moves a car 3.2 m sideways in one
step, which read as 65.4 m/s.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from odgpf_sumo.core.encounters import Role
from odgpf_sumo.sumo.simulation import EGO_ID

COLUMNS = ("function", "t_s", "vehicle_id", "role", "x_m", "y_m", "heading_deg", "speed_mps", "length_m", "width_m")
"""trajectories.csv's columns."""


@dataclass(frozen=True)
class Trajectories:
    """One run's rows of trajectories.csv but ``function``: equal-length columns."""

    t_s: np.ndarray
    vehicle_id: tuple[str, ...]
    role: tuple[Role, ...]
    x_m: np.ndarray
    y_m: np.ndarray
    heading_deg: np.ndarray
    speed_mps: np.ndarray
    length_m: np.ndarray
    width_m: np.ndarray

    def __len__(self) -> int:
        return len(self.t_s)

    def columns(self) -> dict[str, object]:
        """The columns for a table: ``role`` as its CSV text (Role's values)."""
        return {"t_s": self.t_s, "vehicle_id": self.vehicle_id, "role": tuple(r.value for r in self.role),
                "x_m": self.x_m, "y_m": self.y_m,
                "heading_deg": self.heading_deg, "speed_mps": self.speed_mps, "length_m": self.length_m,
                "width_m": self.width_m}


def _wrap_deg(a: float | np.ndarray) -> np.ndarray:
    return (np.asarray(a) + 180.0) % 360.0 - 180.0


class TrajectoryLog:
    """What the loop keeps per step: ``add(boxes, ids, poses, speeds, lateral_speeds)`` (poses of the moving
    obstacles or None; the boxes' SUMO speeds and lateral speeds [m/s], or None). Only references to what the
    step read anyway: the collision classifier reads the last second back from ``frames``."""

    def __init__(self, placement) -> None:
        self.placed = placement.obstacles
        self.moving_ids = tuple(ob.vehicle_id for ob in self.placed if ob.moving)
        self.obstacle_ids = frozenset(placement.obstacle_ids)
        """Who is an obstacle: the placement's ids, never an id's prefix (anyone else is traffic)."""
        self.frames: list = []

    def add(self, boxes, ids, poses=None, speeds=None, lateral_speeds=None) -> None:
        self.frames.append((boxes, ids, poses, speeds, lateral_speeds))

    def build(self, timeseries: np.ndarray, columns: tuple[str, ...], path, body, lidar) -> Trajectories:
        """The table, from the run's timeseries (its rows of ``columns``) and the frames kept."""
        col = {c: i for i, c in enumerate(columns)}
        rows: list[tuple] = []
        last: dict[str, tuple[float, float, float]] = {}
        path_deg = math.degrees(path.heading_rad)
        steps = timeseries[:, col["t_s"]]
        pending: list[int] = []  # rows of traffic seen first, whose speed the next step gives (no SUMO speed)
        # a parked obstacle's row is the same every step but for t: worked out once
        parked = {ob.vehicle_id: (ob.vehicle_id, Role.OBSTACLE, ob.x_m, ob.y_m,
                                  float(_wrap_deg(math.degrees(ob.yaw_rad) - path_deg)), 0.0, ob.length_m, ob.width_m)
                  for ob in self.placed if not ob.moving}
        i_x, i_y, i_h, i_v = col["x_m"], col["y_m"], col["heading_deg"], col["speed_mps"]
        for k, (boxes, ids, poses, speeds, _) in enumerate(self.frames[:len(steps)]):
            t, ts = float(steps[k]), timeseries[k]
            x, y, yaw = ts[i_x], ts[i_y], math.radians(ts[i_h] + path_deg)
            rows.append((t, EGO_ID, Role.EGO, x, y, ts[i_h], ts[i_v], body.length_m, body.width_m))
            moving = dict(zip(self.moving_ids, poses)) if poses else {}
            for ob in self.placed:
                if not ob.moving:
                    rows.append((t, *parked[ob.vehicle_id]))
                    continue
                pose = moving.get(ob.vehicle_id)
                if pose is not None:
                    rows.append((t, ob.vehicle_id, Role.OBSTACLE, pose[0], pose[1],
                                 float(_wrap_deg(math.degrees(pose[2]) - path_deg)), pose[3], ob.length_m, ob.width_m))
            if all(vid in self.obstacle_ids for vid in ids):  # no traffic: spare the numpy below
                continue
            ox = x + math.cos(yaw) * lidar.mount_x_m - math.sin(yaw) * lidar.mount_y_m
            oy = y + math.sin(yaw) * lidar.mount_x_m + math.cos(yaw) * lidar.mount_y_m
            dx, dy = ox - boxes.x_m, oy - boxes.y_m
            c, s = np.cos(boxes.yaw_rad), np.sin(boxes.yaw_rad)
            lx, ly = np.abs(c * dx + s * dy) - 0.5 * boxes.length_m, np.abs(-s * dx + c * dy) - 0.5 * boxes.width_m
            reach = np.hypot(np.maximum(lx, 0.0), np.maximum(ly, 0.0))
            order = sorted(range(len(ids)), key=lambda i: ids[i])
            for i in order:
                vid = ids[i]
                if vid in self.obstacle_ids or reach[i] > lidar.range_m:
                    continue
                bx, by = float(boxes.x_m[i]), float(boxes.y_m[i])
                if speeds is not None and len(speeds) == len(ids):
                    speed = float(speeds[i])
                else:  # no SUMO speed given: the displacement over the step before
                    prev = last.get(vid)
                    speed = math.hypot(bx - prev[0], by - prev[1]) / (t - prev[2]) if prev and t > prev[2] else math.nan
                    if prev is None:
                        pending.append(len(rows))
                rows.append((t, vid, Role.TRAFFIC, bx, by, float(_wrap_deg(math.degrees(boxes.yaw_rad[i]) - path_deg)),
                             speed, float(boxes.length_m[i]), float(boxes.width_m[i])))
            for vid, (bx, by, bt) in [(ids[i], (float(boxes.x_m[i]), float(boxes.y_m[i]), t)) for i in order]:
                last[vid] = (bx, by, bt)
        self._first_speeds(rows, pending)
        if not rows:
            empty = np.zeros(0)
            return Trajectories(empty, (), (), empty, empty, empty, empty, empty, empty)
        cols = list(zip(*rows))
        def f(i):
            return np.asarray(cols[i], dtype=float)
        return Trajectories(f(0), tuple(cols[1]), tuple(cols[2]), f(3), f(4), f(5), f(6), f(7), f(8))

    @staticmethod
    def _first_speeds(rows: list[tuple], pending: list[int]) -> None:
        """A traffic vehicle's first row takes the speed of its second."""
        by_id: dict[str, list[int]] = {}
        for j in pending:
            by_id.setdefault(rows[j][1], []).append(j)
        later: dict[str, list[tuple[int, float]]] = {}
        for j, r in enumerate(rows):
            if r[1] in by_id and r[2] is Role.TRAFFIC and not math.isnan(r[6]):
                later.setdefault(r[1], []).append((j, r[6]))
        for vid, firsts in by_id.items():
            for j in firsts:
                nxt = next((v for jj, v in later.get(vid, []) if jj > j), math.nan)
                r = rows[j]
                rows[j] = (*r[:6], nxt, *r[7:])
