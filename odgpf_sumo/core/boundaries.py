"""The edges of the ego's carriageway as a repulsive term per candidate heading (beyond the paper).

Once per run, ``CarriagewayEdges.along`` measures, at stations every
STATION_M along the reference path, how far the same-direction passenger
lanes (``RoadArea.carriageway``) reach to the left and to the right of the path
(``road_area.lateral_room``), and keeps each side as a polyline in the path's
frame (s along the path, e to its left), merged into pieces where the stations
lie on one straight line. Stations whose path point is off the carriageway (a
junction) or whose edge is farther than ROOM_LIMIT_M leave a gap: no edge there.

Every step, ``boundary_into`` (compiled) adds to the field, for each
candidate heading theta_i, with the ego's box turned to theta_i at its current
centre:

    d_b(theta_i) = min(D_b, distance along theta_i from the front-left corner to the left edge,
                            distance along theta_i from the front-right corner to the right edge)
    B(theta_i)   = (d_max - d_b(theta_i) d_max / D_b) e^{1/2}       (0 where d_b = D_b)

that is Eq. 12's height (d_max - d) e^{1/2} of a one-beam obstacle at the
boundary, with the boundary's distance scaled from its reach D_b to the lidar's
range d_max: a heading that would take the outline over the edge at once gets
the height of an obstacle touching the ego, one that keeps clear of it for D_b
or more gets nothing (docs/method.md, "Road boundaries (beyond the paper)").
A corner already beyond an edge gives d_b = 0.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from odgpf_sumo.core.jit import kernel
from odgpf_sumo.core.path import StraightPath
from odgpf_sumo.core.road_area import RoadArea, lateral_room
from odgpf_sumo.core.sections import CoreSections

SQRT_E = math.exp(0.5)
"""Eq. 12's exp(1/2) (as ``potential.SQRT_E``)."""

STATION_M = 0.5
"""The carriageway's room is measured every this far along the path [m]."""

ROOM_LIMIT_M = 20.0
"""An edge farther than this from the path counts as none [m] (``lateral_room``'s limit)."""

MERGE_TOLERANCE_M = 0.01
"""Stations within this of the chord between two stations become one straight piece [m]."""


MIN_SPEED_MPS = 0.05
"""D_b = t_b max(v, this): at a standstill the look-ahead stays positive (``speed_law.STOPPED_SPEED_MPS``) [m/s]."""


def reach_m(sections: CoreSections) -> float:
    """D_b = t_b v: ``controller.boundary_time_s`` at the scenario's speed [m] (the edges' extent; each step's D_b
    is at the ego's current speed, ``boundary_into``)."""
    return sections.controller.boundary_time_s * sections.speed_mps


def edge_pieces(s_m: np.ndarray, e_m: np.ndarray, tolerance_m: float = MERGE_TOLERANCE_M) -> np.ndarray:
    """(k, 4) rows (s_a, e_a, s_b, e_b) of the polyline through (s_m, e_m), NaN e breaking it, ascending s; a
    piece runs from one station as far as every station in between stays within ``tolerance_m`` of its chord."""
    s, e = np.asarray(s_m, dtype=float), np.asarray(e_m, dtype=float)
    rows = []
    i, n = 0, len(s)
    while i < n - 1:
        if not (math.isfinite(e[i]) and math.isfinite(e[i + 1])):
            i += 1
            continue
        j = i + 1
        while j + 1 < n and math.isfinite(e[j + 1]):
            k = (e[j + 1] - e[i]) / (s[j + 1] - s[i])
            if np.all(np.abs(e[i + 1:j + 1] - (e[i] + k * (s[i + 1:j + 1] - s[i]))) <= tolerance_m):
                j += 1
            else:
                break
        rows.append((s[i], e[i], s[j], e[j]))
        i = j
    return np.array(rows, dtype=float).reshape(-1, 4)


@dataclass(frozen=True)
class CarriagewayEdges:
    """The left and right edges of the carriageway along a straight path, in the path's frame."""

    path: StraightPath
    left: np.ndarray
    """(k, 4) pieces (s_a, e_a, s_b, e_b) of the left edge [m], e positive to the left of the path."""
    right: np.ndarray
    """The same for the right edge (e negative where it is right of the path)."""

    @staticmethod
    def along(area: RoadArea, path: StraightPath, behind_m: float, ahead_m: float,
              station_m: float = STATION_M) -> "CarriagewayEdges":
        """The edges of ``area``'s carriageway in the path's direction, from ``behind_m`` before the path's
        start to ``ahead_m`` beyond its end."""
        lanes = area.carriageway(path.heading_rad)
        n = int(math.ceil((path.length_m + behind_m + ahead_m) / station_m))
        s = -behind_m + station_m * np.arange(n + 1)
        left, right = np.full(n + 1, np.nan), np.full(n + 1, np.nan)
        for j, sj in enumerate(s):
            x, y = path.point_at(float(sj))
            room_l, room_r = lateral_room(lanes, x, y, path.heading_rad, ROOM_LIMIT_M)
            if room_l > 0.0 or room_r > 0.0:  # (0, 0): the path point is off the carriageway
                left[j] = room_l if room_l + station_m < ROOM_LIMIT_M else np.nan
                right[j] = -room_r if room_r + station_m < ROOM_LIMIT_M else np.nan
        return CarriagewayEdges(path, edge_pieces(s, left), edge_pieces(s, right))

    @staticmethod
    def for_run(area: RoadArea | None, path: StraightPath, sections: CoreSections) -> "CarriagewayEdges | None":
        """With ``controller.road_boundaries`` and a road model, the edges along ``path`` reaching D_b and a body
        length beyond either end; otherwise None (the paper's field)."""
        if not sections.controller.road_boundaries or area is None:
            return None
        margin = reach_m(sections) + sections.vehicle.length_m
        return CarriagewayEdges.along(area, path, margin, margin)

    def pose_in_path_frame(self, x_m: float, y_m: float, yaw_rad: float) -> tuple[float, float, float]:
        """(s [m], e [m], heading relative to the path [rad]) of a pose in SUMO's frame."""
        s, e = self.path.to_path_frame(x_m, y_m)
        return s, e, yaw_rad - self.path.heading_rad


@kernel
def ray_to_edge(cs: float, ce: float, ca: float, sa: float, s_a: float, e_a: float, s_b: float, k: float,
                side: float, limit: float) -> float:
    """Distance along direction (ca, sa) from (cs, ce) to where it first crosses the piece from (s_a, e_a) to
    s_b of slope k = de/ds from inside, if that is below ``limit``, else ``limit`` [m]; 0 when the point is
    already outside. ``side`` +1: a left edge (outside is e above it), -1: a right edge (e below it)."""
    if abs(ca) > 1e-12:
        t_lo, t_hi = (s_a - cs) / ca, (s_b - cs) / ca
        if t_lo > t_hi:
            t_lo, t_hi = t_hi, t_lo
    elif s_a <= cs <= s_b:
        t_lo, t_hi = -math.inf, math.inf
    else:
        return limit
    t_lo, t_hi = max(t_lo, 0.0), min(t_hi, limit)
    if t_lo > t_hi:
        return limit
    f0 = side * (ce - e_a - k * (cs - s_a))  # >= 0: outside, at t = 0
    slope = side * (sa - k * ca)
    if f0 + slope * t_lo >= 0.0:
        return t_lo
    if slope > 0.0:
        t = -f0 / slope
        if t <= t_hi:
            return t
    return limit


@kernel
def pieces_near(left: np.ndarray, right: np.ndarray, s0: float, e0: float, radius: float) -> np.ndarray:
    """(n, 5) rows (s_a, e_a, s_b, k, side) of the pieces of ``left`` (side +1) and ``right`` (side -1) that a
    point within ``radius`` of (s0, e0) can reach or lie beyond: their s span comes within ``radius`` of s0,
    and (s0, e0) is outside their line or at most ``radius`` inside it; k = de/ds."""
    n_left = left.shape[0]
    rows = np.empty((n_left + right.shape[0], 5))
    n = 0
    for p in range(rows.shape[0]):
        side = 1.0 if p < n_left else -1.0
        s_a, e_a, s_b, e_b = (left[p, 0], left[p, 1], left[p, 2], left[p, 3]) if p < n_left else (
            right[p - n_left, 0], right[p - n_left, 1], right[p - n_left, 2], right[p - n_left, 3])
        if s_b < s0 - radius or s_a > s0 + radius:
            continue
        k = (e_b - e_a) / (s_b - s_a)
        if side * (e0 - e_a - k * (s0 - s_a)) >= -radius * math.sqrt(1.0 + k * k):
            rows[n, 0], rows[n, 1], rows[n, 2], rows[n, 3], rows[n, 4] = s_a, e_a, s_b, k, side
            n += 1
    return rows[:n]


@kernel
def boundary_repulsion_into(cos_theta: np.ndarray, sin_theta: np.ndarray, s0: float, e0: float, alpha0: float,
                            half_length: float, half_width: float, left: np.ndarray, right: np.ndarray, reach: float,
                            height: float, out: np.ndarray) -> None:
    """out[i] += B(theta_i) (module docstring) for the ego's centre at (s0, e0) in the path's frame, heading
    ``alpha0`` relative to the path [rad]; ``cos_theta``, ``sin_theta``: of the candidate headings theta_i;
    ``height``: d_max e^{1/2}; ``reach``: D_b [m]. Only the pieces a corner's ray can reach are tested
    (``pieces_near``): none near, no work."""
    near = pieces_near(left, right, s0, e0, reach + math.hypot(half_length, half_width))
    if near.shape[0] == 0:
        return
    c0, s0_ = math.cos(alpha0), math.sin(alpha0)
    for i in range(cos_theta.shape[0]):
        ca = c0 * cos_theta[i] - s0_ * sin_theta[i]  # cos(alpha0 + theta_i)
        sa = s0_ * cos_theta[i] + c0 * sin_theta[i]
        d = reach
        for p in range(near.shape[0]):
            side = near[p, 4]  # the front corner on that side: left for the left edge, right for the right
            cs = s0 + half_length * ca - side * half_width * sa
            ce = e0 + half_length * sa + side * half_width * ca
            d = ray_to_edge(cs, ce, ca, sa, near[p, 0], near[p, 1], near[p, 2], near[p, 3], side, d)
        if d < reach:
            out[i] += height * (1.0 - d / reach)


class BoundaryArgs(NamedTuple):
    """The boundary term's arguments for one run (``boundary_into``): the path's frame, the candidate headings'
    cosines and sines, the ego's half extents, the edges, t_b and the height. No edge pieces: no term."""

    x0_m: float
    y0_m: float
    heading_rad: float
    """The path's start and heading (``StraightPath``)."""
    cos_theta: np.ndarray
    sin_theta: np.ndarray
    """cos and sin of the candidate headings."""
    half_length_m: float
    half_width_m: float
    left: np.ndarray
    right: np.ndarray
    """``CarriagewayEdges.left``, ``.right``: (k, 4) pieces."""
    time_s: float
    """t_b [s] (``controller.boundary_time_s``): D_b = t_b v at the ego's current speed v."""
    height: float
    """d_max e^{1/2}."""

    @staticmethod
    def none() -> "BoundaryArgs":
        """No edges: the term adds nothing (``perception._plan`` passes None instead, and compiles the piece away;
        benchmarks/kernel_args.py compares the two)."""
        z1, z2 = np.zeros(0), np.zeros((0, 4))
        return BoundaryArgs(0.0, 0.0, 0.0, z1, z1, 0.0, 0.0, z2, z2, 1.0, 0.0)


@kernel
def boundary_into(args: BoundaryArgs, x_m: float, y_m: float, yaw_rad: float, speed_mps: float,
                  out: np.ndarray) -> None:
    """out[i] += B(theta_i) for the ego at (x, y) heading ``yaw_rad`` in SUMO's frame at ``speed_mps``
    (``boundary_repulsion_into`` in the path's frame, ``CarriagewayEdges.pose_in_path_frame``, D_b = t_b
    max(v, MIN_SPEED_MPS)); without edge pieces, nothing."""
    if args.left.shape[0] + args.right.shape[0] == 0:
        return
    c, s = math.cos(args.heading_rad), math.sin(args.heading_rad)
    dx, dy = x_m - args.x0_m, y_m - args.y0_m
    boundary_repulsion_into(args.cos_theta, args.sin_theta, c * dx + s * dy, -s * dx + c * dy,
                            yaw_rad - args.heading_rad, args.half_length_m, args.half_width_m, args.left, args.right,
                            args.time_s * max(speed_mps, MIN_SPEED_MPS), args.height, out)


@dataclass(frozen=True)
class BoundaryTerm:
    """The boundary term's constants for one run: the edges and ``boundary_into``'s arguments."""

    edges: CarriagewayEdges
    args: BoundaryArgs

    @property
    def height(self) -> float:
        """d_max e^{1/2}."""
        return self.args.height

    def reach_m(self, speed_mps: float) -> float:
        """D_b at ``speed_mps`` [m]."""
        return self.args.time_s * max(speed_mps, MIN_SPEED_MPS)

    @staticmethod
    def of(edges: CarriagewayEdges, length_m: float, width_m: float, time_s: float, range_m: float,
           theta_deg: np.ndarray) -> "BoundaryTerm":
        rad = np.radians(np.asarray(theta_deg, dtype=float))
        path = edges.path
        return BoundaryTerm(edges, BoundaryArgs(float(path.x0_m), float(path.y0_m), float(path.heading_rad),
                                                np.cos(rad), np.sin(rad), 0.5 * length_m, 0.5 * width_m,
                                                edges.left, edges.right, float(time_s), float(range_m) * SQRT_E))

    def repulsion(self, x_m: float, y_m: float, yaw_rad: float, speed_mps: float) -> np.ndarray:
        """B(theta_i) at every candidate heading (relative to ``yaw_rad``) for the ego at (x, y) [m] at
        ``speed_mps``."""
        out = np.zeros_like(self.args.cos_theta)
        boundary_into(self.args, float(x_m), float(y_m), float(yaw_rad), float(speed_mps), out)
        return out
