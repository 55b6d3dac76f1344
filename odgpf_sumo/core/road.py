"""The road as plain data: lanes with their shapes, widths, permissions and neighbours.

Built from a SUMO network by ``odgpf_sumo.sumo.network.read_road_network`` (the
only place that reads sumolib); everything above works on this model alone.
Positions are SUMO's x/y frame [m]. A lane's shape runs in its direction of
travel; its ``index`` counts from the outer edge of the carriageway (0: the
right-most lane in right-hand traffic, the left-most in left-hand traffic).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from odgpf_sumo.core.jit import kernel

Point = tuple[float, float]


@dataclass(frozen=True)
class Lane:
    """One lane of the network."""

    lane_id: str
    edge_id: str
    index: int
    """SUMO's lane index on its edge (0 at the outer edge of the carriageway)."""
    lanes_on_edge: int
    shape: tuple[Point, ...]
    """The lane's centre line, in its direction of travel [m]."""
    length_m: float
    """SUMO's lane length [m] (positions along the lane follow it, not the drawn shape)."""
    width_m: float
    allows_passenger: bool
    """Whether a passenger car may drive on it (SUMO's vClass permissions)."""
    internal: bool = False
    """A lane inside a junction."""

    @property
    def shape_length_m(self) -> float:
        """Length of the drawn centre line [m]."""
        return sum(math.dist(a, b) for a, b in zip(self.shape, self.shape[1:]))


@dataclass(frozen=True)
class RoadNetwork:
    """The lanes of a network and how its edges continue straight on."""

    lanes: tuple[Lane, ...]
    edge_length_m: dict[str, float] = field(default_factory=dict)
    """Each normal edge's length [m]."""
    straight_successors: dict[str, tuple[str, ...]] = field(default_factory=dict)
    """Per edge, the edges that it continues into straight on ('s' connections) and that allow
    passenger cars, sorted by id."""
    lefthand: bool = False
    """Whether the network drives on the left (SUMO's ``lefthand="true"``)."""
    junction_shapes: tuple[tuple[Point, ...], ...] = ()
    """The polygon of every junction that has one [m]."""

    def lane(self, lane_id: str) -> Lane | None:
        for lane in self.lanes:
            if lane.lane_id == lane_id:
                return lane
        return None

    def drivable_lanes(self) -> list[Lane]:
        """Lanes outside junctions that allow passenger cars, in the network file's order."""
        return [lane for lane in self.lanes if not lane.internal and lane.allows_passenger]

    def straight_route(self, edge_id: str, min_length_m: float) -> tuple[str, ...]:
        """``edge_id``, then the edges reached by going straight on, until the route is at least
        ``min_length_m`` long [m] or no edge goes straight on.

        Where several edges go straight on, the one with the smallest id is taken, so
        the route is the same every time.
        """
        route = [edge_id]
        length = self.edge_length_m[edge_id]
        while length < min_length_m:
            ahead = self.straight_successors.get(route[-1], ())
            if not ahead or ahead[0] in route:
                break
            route.append(ahead[0])
            length += self.edge_length_m[ahead[0]]
        return tuple(route)


# --- the drivable area, as arrays for the per-step check ------------------------------------------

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
    """(k, 4) float rows: x, y [m] of an interior vertex of a lane, half the lane's width [m], allowed (1/0)."""
    junction_xy: np.ndarray
    """(p, 2) vertices of every junction polygon, one after the other [m]."""
    junction_start: np.ndarray
    """(q + 1,) int: polygon i is junction_xy[junction_start[i]:junction_start[i + 1]]."""

    @staticmethod
    def around(road: "RoadNetwork", x_m: float, y_m: float, radius_m: float) -> "RoadArea":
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
            joints += [(px, py, half, allowed) for px, py in pts[1:-1]]
        polys = [np.asarray(p, dtype=float) for p in road.junction_shapes
                 if len(p) >= 3 and _near(np.asarray(p, dtype=float), x_m, y_m, radius_m)]
        start = np.cumsum([0] + [len(p) for p in polys]).astype(np.int64)
        return RoadArea(np.array(segs, dtype=float).reshape(-1, len(SEGMENT_FIELDS)),
                        np.array(joints, dtype=float).reshape(-1, 4),
                        np.concatenate(polys) if polys else np.zeros((0, 2)), start)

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


def _near(points: np.ndarray, x_m: float, y_m: float, radius_m: float) -> bool:
    """Whether a polyline or polygon comes within ``radius_m`` of (x, y) (bounding-box test) [m]."""
    lo, hi = points.min(axis=0), points.max(axis=0)
    dx = max(lo[0] - x_m, 0.0, x_m - hi[0])
    dy = max(lo[1] - y_m, 0.0, y_m - hi[1])
    return math.hypot(dx, dy) <= radius_m


@kernel
def _segment_distance(px, py, ax, ay, bx, by):
    """(distance from p to segment a-b [m], the projection's parameter t, unclamped)."""
    ux, uy = bx - ax, by - ay
    t = ((px - ax) * ux + (py - ay) * uy) / (ux * ux + uy * uy)
    tc = min(1.0, max(0.0, t))
    return math.hypot(px - ax - tc * ux, py - ay - tc * uy), t


@kernel
def _polygon_distance(px, py, xy, lo, hi):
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
def _point_state(px, py, yaw, segments, joints, junction_xy, junction_start):
    """(distance outside the drivable area [m], on a forbidden lane only, on against-running lanes only)."""
    outside = math.inf
    on_allowed = False
    on_forbidden = False
    along = False
    against = False
    cos_limit = math.cos(math.radians(WRONG_WAY_DEG))
    for i in range(segments.shape[0]):
        half, allowed, internal = segments[i, 4], segments[i, 5] > 0.5, segments[i, 6] > 0.5
        d, t = _segment_distance(px, py, segments[i, 0], segments[i, 1], segments[i, 2], segments[i, 3])
        if allowed and d - half < outside:
            outside = d - half
        if d <= half and 0.0 <= t <= 1.0:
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
        d = math.hypot(px - joints[i, 0], py - joints[i, 1])
        if d <= joints[i, 2]:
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
def road_check(segments, joints, junction_xy, junction_start, x, y, yaw, half_length, half_width):
    """(off_road_m, on_forbidden_lane, wrong_way) of a box against the road (see ``RoadCheck``).

    The outline is sampled at its four corners and the middle of each side; the
    centre decides the lane flags. A point's distance outside is exact inside the
    lanes' reach and, beyond a lane's flat end, the distance to its round-capped
    centre line less half its width (never more than the true distance)."""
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
