"""Who is near the ego: outline gaps to the scenario's obstacles and to traffic, traffic in lidar range,
and which part of the ego touched first in a collision.

``ROLE_OBSTACLE`` and ``ROLE_TRAFFIC`` mark each other vehicle's box. One compiled
call per step (``encounter_kernel``) gives the two smallest gaps, the box that
holds the smallest one, and whether a traffic box's outline comes within the
lidar's range of the sensor.
"""

from __future__ import annotations

import enum
import math
from typing import Collection, NamedTuple, Sequence

import numpy as np

from odgpf_sumo.core import geometry
from odgpf_sumo.core.geometry import Boxes, box_corners, pair_gap
from odgpf_sumo.core.jit import composite

ROLE_OBSTACLE = 0
ROLE_TRAFFIC = 1


class Role(enum.Enum):
    """What a vehicle is to the run (the values are the CSV text: trajectories.csv's ``role``, summary.csv's
    ``collision_with_role`` and ``min_ttc_with_role``)."""

    EGO = "ego"
    OBSTACLE = "obstacle"
    TRAFFIC = "traffic"


def role_codes(ids: Sequence[str], obstacle_ids: Collection[str]) -> np.ndarray:
    """``ROLE_OBSTACLE`` for each id in ``obstacle_ids`` (the placement's), ``ROLE_TRAFFIC`` for every other one:
    by the set, never by an id's prefix (a route vehicle named ``obstacle_bus`` is traffic)."""
    return np.fromiter((ROLE_OBSTACLE if i in obstacle_ids else ROLE_TRAFFIC for i in ids), dtype=np.int64,
                       count=len(ids))


class ContactSide(enum.Enum):
    """Which part of the ego's outline touched another vehicle first."""

    FRONT = "ego_front"
    SIDE = "ego_side"
    REAR = "ego_rear"


class Encounter(NamedTuple):
    """One step's encounters."""

    gap_obstacle_m: float
    """Smallest outline gap to a scenario obstacle [m] (inf without one)."""
    gap_traffic_m: float
    """Smallest outline gap to a traffic vehicle [m] (inf without one)."""
    nearest: int
    """Index of the box with the smallest gap (-1 without boxes)."""
    traffic_in_range: bool
    """Some traffic vehicle's outline is within the lidar's range of the sensor."""


@composite(geometry)
def encounter_kernel(x: float, y: float, yaw: float, ahx: float, ahy: float, xs: np.ndarray, ys: np.ndarray,
                     yaws: np.ndarray, lengths: np.ndarray, widths: np.ndarray, roles: np.ndarray, sx: float, sy: float,
                     range_m: float) -> tuple[float, float, int, bool]:
    """(gap to obstacles [m], gap to traffic [m], index of the nearest box, traffic within range)."""
    best = np.array([math.inf, math.inf])
    nearest = -1
    nearest_gap = math.inf
    in_range = False
    a_radius = math.hypot(ahx, ahy)
    for i in range(xs.shape[0]):
        role = roles[i]
        radius = 0.5 * math.hypot(lengths[i], widths[i])
        centre_dist = math.hypot(xs[i] - x, ys[i] - y)
        if role == ROLE_TRAFFIC and not in_range and math.hypot(xs[i] - sx, ys[i] - sy) - radius <= range_m:
            # the sensor-to-outline distance: the box's own frame, clamped to its half extents
            c, s = math.cos(yaws[i]), math.sin(yaws[i])
            du, dv = c * (sx - xs[i]) + s * (sy - ys[i]), -s * (sx - xs[i]) + c * (sy - ys[i])
            ex = max(abs(du) - 0.5 * lengths[i], 0.0)
            ey = max(abs(dv) - 0.5 * widths[i], 0.0)
            if math.hypot(ex, ey) <= range_m:
                in_range = True
        if centre_dist - radius - a_radius >= best[role] and centre_dist - radius - a_radius >= nearest_gap:
            continue  # its bounding circle is farther than both minima so far
        g = pair_gap(x, y, yaw, ahx, ahy, xs[i], ys[i], yaws[i], 0.5 * lengths[i], 0.5 * widths[i])
        if g < best[role]:
            best[role] = g
        if g < nearest_gap:
            nearest_gap, nearest = g, i
    return best[0], best[1], nearest, in_range


def encounters(x_m: float, y_m: float, yaw_rad: float, length_m: float, width_m: float, others: Boxes,
               roles: np.ndarray, sensor_xy: tuple[float, float], range_m: float) -> Encounter:
    """The step's ``Encounter`` for the ego box at (x, y, yaw, length, width) among ``others``."""
    if len(others) == 0:
        return Encounter(math.inf, math.inf, -1, False)
    g_obs, g_tr, nearest, in_range = encounter_kernel(
        float(x_m), float(y_m), float(yaw_rad), 0.5 * length_m, 0.5 * width_m, others.x_m, others.y_m,
        others.yaw_rad, others.length_m, others.width_m, roles, float(sensor_xy[0]), float(sensor_xy[1]),
        float(range_m))
    return Encounter(float(g_obs), float(g_tr), int(nearest), bool(in_range))


def contact_side(ego: Boxes, other: Boxes) -> ContactSide:
    """Which side of the ego's box is nearest to where ``other`` touches it (both single boxes).

    The contact point is the centroid of the two boxes' intersection (the other's
    nearest corner if they only touch); it is expressed in the ego's frame and the
    nearest of the ego's front, rear and side edges names the side.
    """
    a, b = box_corners(ego)[0], box_corners(other)[0]
    region = _clip(b, a)
    point = region.mean(axis=0) if len(region) else b[np.argmin(np.hypot(*(b - a.mean(axis=0)).T))]
    c, s = math.cos(float(ego.yaw_rad[0])), math.sin(float(ego.yaw_rad[0]))
    dx, dy = point[0] - float(ego.x_m[0]), point[1] - float(ego.y_m[0])
    u, v = c * dx + s * dy, -s * dx + c * dy
    hl, hw = 0.5 * float(ego.length_m[0]), 0.5 * float(ego.width_m[0])
    front, rear, side = hl - u, u + hl, hw - abs(v)
    if front <= min(rear, side):
        return ContactSide.FRONT
    if rear <= side:
        return ContactSide.REAR
    return ContactSide.SIDE


def _clip(subject: np.ndarray, clip: np.ndarray) -> np.ndarray:
    """Sutherland-Hodgman: the part of convex polygon ``subject`` inside convex ``clip`` (both counter-clockwise)."""
    out = [tuple(p) for p in subject]
    for i in range(len(clip)):
        a, b = clip[i], clip[(i + 1) % len(clip)]
        inside = [((b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0])) >= 0.0 for p in out]
        nxt = []
        for j, p in enumerate(out):
            q = out[j - 1]
            if inside[j]:
                if not inside[j - 1]:
                    nxt.append(_cross_point(q, p, a, b))
                nxt.append(p)
            elif inside[j - 1]:
                nxt.append(_cross_point(q, p, a, b))
        out = nxt
        if not out:
            break
    return np.array(out, dtype=float).reshape(-1, 2)


def _cross_point(p: Sequence[float], q: Sequence[float], a: Sequence[float], b: Sequence[float]) -> tuple[float, float]:
    """Where segment p-q crosses the line through a and b."""
    d1 = (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0])
    d2 = (b[0] - a[0]) * (q[1] - a[1]) - (b[1] - a[1]) * (q[0] - a[0])
    t = d1 / (d1 - d2)
    return (p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1]))
