"""The drivable area around a scenario, as flat arrays, and the per-step check of a box against it.

``RoadArea.around(road, x, y, radius)`` keeps the lanes and junctions of a
``RoadNetwork`` near a point; ``RoadArea.check`` (one compiled call) says how far a
vehicle's outline reaches off the drivable area, and whether its centre is on a
lane closed to passenger cars or only on lanes running the other way.
``RoadArea.carriageway(heading)`` keeps only the lanes that run along a heading,
for the placement's room and the road-aware controller.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from odgpf_sumo.core.jit import kernel
from odgpf_sumo.core.road import RoadNetwork

SEGMENT_FIELDS = ("ax_m", "ay_m", "bx_m", "by_m", "half_width_m", "allowed", "internal", "heading_rad")
"""Columns of ``RoadArea.segments``: a lane segment's ends, half the lane's width, whether the lane
allows passenger cars (1/0), whether it lies inside a junction (1/0) and its heading [rad]."""

WRONG_WAY_DEG = 90.0
"""A lane runs against the ego when its heading is more than this off the ego's [deg]."""


@dataclass(frozen=True)
class RoadArea:
    """The lanes and junctions near a scenario, as flat arrays for ``road_check``.

    A lane covers the points within half its width of its centre line, with flat
    ends and round joints (a point within half the width of an interior vertex).
    A junction covers its polygon. The drivable area is every lane that allows
    passenger cars, inside junctions or not, and every junction polygon.
    """

    segments: np.ndarray
    """(m, 8) float rows of SEGMENT_FIELDS."""
    joints: np.ndarray
    """(k, 6) float rows: x, y [m] of an interior vertex of a lane, half the lane's width [m], allowed (1/0),
    internal (1/0), the heading of the segment that ends there [rad]."""
    junction_xy: np.ndarray
    """(p, 2) vertices of every junction polygon, one after the other [m]."""
    junction_start: np.ndarray
    """(q + 1,) int: polygon i is junction_xy[junction_start[i]:junction_start[i + 1]]."""

    @staticmethod
    def around(road: RoadNetwork, x_m: float, y_m: float, radius_m: float) -> "RoadArea":
        """The part of ``road`` within ``radius_m`` of (x, y): lanes with a segment that comes that close,
        junctions with a vertex or centre that close (the whole lane or polygon is kept)."""
        segs, joints = [], []
        for lane in road.lanes:
            pts = np.asarray(lane.shape, dtype=float)
            if len(pts) < 2 or not _near(pts, x_m, y_m, radius_m):
                continue
            half, allowed, internal = 0.5 * lane.width_m, float(lane.allows_passenger), float(lane.internal)
            for (ax, ay), (bx, by) in zip(pts[:-1], pts[1:]):
                if math.hypot(bx - ax, by - ay) <= 1e-9:
                    continue
                segs.append((ax, ay, bx, by, half, allowed, internal, math.atan2(by - ay, bx - ax)))
            headings = np.arctan2(np.diff(pts[:, 1]), np.diff(pts[:, 0]))
            joints += [(px, py, half, allowed, internal, h) for (px, py), h in zip(pts[1:-1], headings[:-1])]
        polys = [np.asarray(p, dtype=float) for p in road.junction_shapes
                 if len(p) >= 3 and _near(np.asarray(p, dtype=float), x_m, y_m, radius_m)]
        start = np.cumsum([0] + [len(p) for p in polys]).astype(np.int64)
        return RoadArea(np.array(segs, dtype=float).reshape(-1, len(SEGMENT_FIELDS)),
                        np.array(joints, dtype=float).reshape(-1, 6),
                        np.concatenate(polys) if polys else np.zeros((0, 2)), start)

    @staticmethod
    def of(road: RoadNetwork) -> "RoadArea":
        """Every lane and junction of ``road``."""
        return RoadArea.around(road, 0.0, 0.0, math.inf)

    def near(self, x_m: float, y_m: float, radius_m: float) -> "RoadArea":
        """The segments, joints and junctions of this area that come within ``radius_m`` of (x, y) [m]
        (bounding boxes; vectorised, for searches over many places)."""
        s = self.segments
        seg_ok = _box_near(np.minimum(s[:, 0], s[:, 2]) - s[:, 4], np.maximum(s[:, 0], s[:, 2]) + s[:, 4],
                           np.minimum(s[:, 1], s[:, 3]) - s[:, 4], np.maximum(s[:, 1], s[:, 3]) + s[:, 4],
                           x_m, y_m, radius_m)
        j = self.joints
        joint_ok = _box_near(j[:, 0] - j[:, 2], j[:, 0] + j[:, 2], j[:, 1] - j[:, 2], j[:, 1] + j[:, 2],
                             x_m, y_m, radius_m)
        polys = [self.junction_xy[a:b] for a, b in zip(self.junction_start[:-1], self.junction_start[1:])]
        polys = [p for p in polys if _near(p, x_m, y_m, radius_m)]
        start = np.cumsum([0] + [len(p) for p in polys]).astype(np.int64)
        return RoadArea(s[seg_ok], j[joint_ok], np.concatenate(polys) if polys else np.zeros((0, 2)), start)

    def carriageway(self, heading_rad: float) -> "RoadArea":
        """Only the lanes outside junctions that allow passenger cars and run within WRONG_WAY_DEG of
        ``heading_rad``; no junctions. The area a manoeuvre should stay on."""
        limit = math.cos(math.radians(WRONG_WAY_DEG))

        def keep(rows: np.ndarray, heading_col: int) -> np.ndarray:
            ok = (rows[:, 5 if heading_col == 7 else 3] > 0.5) & (rows[:, 6 if heading_col == 7 else 4] < 0.5)
            return rows[ok & (np.cos(rows[:, heading_col] - heading_rad) > limit)]

        return RoadArea(keep(self.segments, 7), keep(self.joints, 5), np.zeros((0, 2)), np.zeros(1, dtype=np.int64))

    def check(self, x_m: float, y_m: float, yaw_rad: float, length_m: float, width_m: float) -> "RoadCheck":
        """``road_check`` for a box with centre (x, y), heading ``yaw_rad``, ``length_m`` x ``width_m``."""
        off, forbidden, wrong = road_check(self.segments, self.joints, self.junction_xy, self.junction_start,
                                           float(x_m), float(y_m), float(yaw_rad), 0.5 * length_m, 0.5 * width_m)
        return RoadCheck(float(off), bool(forbidden), bool(wrong))


@dataclass(frozen=True)
class RoadCheck:
    """Where a vehicle's box is, against the road."""

    off_road_m: float
    """How far the box's outline reaches outside the drivable area [m]; 0 when it is all on it."""
    on_forbidden_lane: bool
    """The centre is on a lane that does not allow passenger cars and on no drivable area."""
    wrong_way: bool
    """The centre is only on lanes that run against the box's heading (more than WRONG_WAY_DEG off)."""


def _box_near(x0: np.ndarray, x1: np.ndarray, y0: np.ndarray, y1: np.ndarray, x_m: float,
              y_m: float, radius_m: float) -> np.ndarray:
    """Which boxes [x0, x1] x [y0, y1] come within ``radius_m`` of (x, y)."""
    dx = np.maximum(np.maximum(x0 - x_m, 0.0), x_m - x1)
    dy = np.maximum(np.maximum(y0 - y_m, 0.0), y_m - y1)
    out: np.ndarray = np.hypot(dx, dy) <= radius_m
    return out


def _near(points: np.ndarray, x_m: float, y_m: float, radius_m: float) -> bool:
    """Whether a polyline or polygon comes within ``radius_m`` of (x, y) (bounding-box test) [m]."""
    lo, hi = points.min(axis=0), points.max(axis=0)
    dx = max(lo[0] - x_m, 0.0, x_m - hi[0])
    dy = max(lo[1] - y_m, 0.0, y_m - hi[1])
    return math.hypot(dx, dy) <= radius_m


@kernel
def _segment_distance(px: float, py: float, ax: float, ay: float, bx: float, by: float) -> tuple[float, float]:
    """(distance from p to segment a-b [m], the projection's parameter t, unclamped)."""
    ux, uy = bx - ax, by - ay
    t = ((px - ax) * ux + (py - ay) * uy) / (ux * ux + uy * uy)
    tc = min(1.0, max(0.0, t))
    return math.hypot(px - ax - tc * ux, py - ay - tc * uy), t


@kernel
def _strip_distance(px: float, py: float, ax: float, ay: float, bx: float, by: float, half: float) -> float:
    """Distance from p to the rectangle around segment a-b that reaches ``half`` to either side, with
    flat ends (0 inside) [m]."""
    ux, uy = bx - ax, by - ay
    length = math.hypot(ux, uy)
    u = ((px - ax) * ux + (py - ay) * uy) / length
    v = (-(px - ax) * uy + (py - ay) * ux) / length
    du = max(0.0, -u, u - length)
    dv = max(0.0, abs(v) - half)
    return math.hypot(du, dv)


@kernel
def _polygon_distance(px: float, py: float, xy: np.ndarray, lo: int, hi: int) -> tuple[bool, float]:
    """(inside: bool, distance to the outline [m]) of point p and polygon xy[lo:hi] (even-odd rule)."""
    inside = False
    best = math.inf
    j = hi - 1
    for i in range(lo, hi):
        xi, yi, xj, yj = xy[i, 0], xy[i, 1], xy[j, 0], xy[j, 1]
        if (yi > py) != (yj > py) and px < (xj - xi) * (py - yi) / (yj - yi) + xi:
            inside = not inside
        if xi != xj or yi != yj:
            d, _ = _segment_distance(px, py, xj, yj, xi, yi)
            if d < best:
                best = d
        j = i
    return inside, best


@kernel
def _point_state(px: float, py: float, yaw: float, segments: np.ndarray, joints: np.ndarray, junction_xy: np.ndarray,
                 junction_start: np.ndarray) -> tuple[float, bool, bool]:
    """(distance outside the drivable area [m], on a forbidden lane only, on against-running lanes only)."""
    outside = math.inf
    on_allowed = False
    on_forbidden = False
    along = False
    against = False
    cos_limit = math.cos(math.radians(WRONG_WAY_DEG))
    for i in range(segments.shape[0]):
        half, allowed, internal = segments[i, 4], segments[i, 5] > 0.5, segments[i, 6] > 0.5
        d = _strip_distance(px, py, segments[i, 0], segments[i, 1], segments[i, 2], segments[i, 3], half)
        if allowed and d < outside:
            outside = d
        if d <= 0.0:
            if allowed:
                on_allowed = True
                if not internal:
                    if math.cos(segments[i, 7] - yaw) >= cos_limit:
                        along = True
                    else:
                        against = True
            else:
                on_forbidden = True
    for i in range(joints.shape[0]):
        d = math.hypot(px - joints[i, 0], py - joints[i, 1]) - joints[i, 2]
        if joints[i, 3] > 0.5 and d < outside:
            outside = d
        if d <= 0.0:
            if joints[i, 3] > 0.5:
                on_allowed = True
            else:
                on_forbidden = True
    in_junction = False
    for k in range(junction_start.shape[0] - 1):
        inside, d = _polygon_distance(px, py, junction_xy, junction_start[k], junction_start[k + 1])
        if inside:
            in_junction = True
        elif d < outside:
            outside = d
    if on_allowed or in_junction:
        outside = 0.0
    outside = max(outside, 0.0)
    forbidden = on_forbidden and not on_allowed and not in_junction
    wrong = against and not along and not in_junction
    return outside, forbidden, wrong


@kernel
def road_check(segments: np.ndarray, joints: np.ndarray, junction_xy: np.ndarray, junction_start: np.ndarray, x: float,
               y: float, yaw: float, half_length: float, half_width: float) -> tuple[float, bool, bool]:
    """(off_road_m, on_forbidden_lane, wrong_way) of a box against the road (see ``RoadCheck``).

    The outline is sampled at its four corners and the middle of each side; the
    centre decides the lane flags. A point's distance outside is its exact distance
    to the union of the lanes' strips, their round joints and the junction polygons."""
    c, s = math.cos(yaw), math.sin(yaw)
    worst = 0.0
    for k in range(8):
        if k < 4:
            u = half_length if k == 0 or k == 3 else -half_length
            v = half_width if k < 2 else -half_width
        else:
            u = (half_length, 0.0, -half_length, 0.0)[k - 4]
            v = (0.0, half_width, 0.0, -half_width)[k - 4]
        off, _, _ = _point_state(x + c * u - s * v, y + s * u + c * v, yaw, segments, joints, junction_xy,
                                 junction_start)
        if off > worst:
            worst = off
    _, forbidden, wrong = _point_state(x, y, yaw, segments, joints, junction_xy, junction_start)
    return worst, forbidden, wrong


ROOM_STEP_M = 0.05
"""Lateral step of ``lateral_room``'s walk [m]."""


@kernel
def lateral_room_kernel(segments: np.ndarray, joints: np.ndarray, junction_xy: np.ndarray, junction_start: np.ndarray,
                        x: float, y: float, heading: float, step: float, limit: float) -> tuple[float, float]:
    """(room to the left [m], room to the right [m]) of (x, y): how far one can walk along the
    left and right normals of ``heading`` and stay on the area, in steps of ``step``, at most ``limit``."""
    nx, ny = -math.sin(heading), math.cos(heading)
    room = np.zeros(2)
    for side in range(2):
        sign = 1.0 if side == 0 else -1.0
        o = 0.0
        while o + step <= limit:
            off, _, _ = _point_state(x + sign * (o + step) * nx, y + sign * (o + step) * ny, heading, segments,
                                     joints, junction_xy, junction_start)
            if off > 0.0:
                break
            o += step
        room[side] = o
    return room[0], room[1]


def lateral_room(area: RoadArea, x_m: float, y_m: float, heading_rad: float,
                 limit_m: float = 20.0) -> tuple[float, float]:
    """(left, right) room [m] from (x, y) across ``heading_rad`` on ``area`` (to ROOM_STEP_M; 0 if off it)."""
    off, _, _ = _point_state(float(x_m), float(y_m), float(heading_rad), area.segments, area.joints,
                             area.junction_xy, area.junction_start)
    if off > 0.0:
        return 0.0, 0.0
    left, right = lateral_room_kernel(area.segments, area.joints, area.junction_xy, area.junction_start,
                                      float(x_m), float(y_m), float(heading_rad), ROOM_STEP_M, float(limit_m))
    return float(left), float(right)
