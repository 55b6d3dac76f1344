"""Straightforward reference implementations of the lidar, kept for tests and benchmarks.

``cast_rays_reference`` tests every beam against every box with the slab method;
``cluster_returns_reference`` clusters on the full beam array. The fast versions in
``lidar.py`` must agree with these (see tests/test_lidar_fast.py for the tolerance).
"""

from __future__ import annotations

import numpy as np

from odgpf_sumo.core.geometry import Boxes
from odgpf_sumo.core.lidar import Obstacles


def _cull(origin_xy: np.ndarray, boxes: Boxes, range_m: float) -> Boxes:
    """Drop boxes whose bounding circle lies wholly beyond the range."""
    if len(boxes) == 0:
        return boxes
    radius = 0.5 * np.hypot(boxes.length_m, boxes.width_m)
    dist = np.hypot(boxes.x_m - origin_xy[0], boxes.y_m - origin_xy[1])
    return boxes.select(dist - radius <= range_m)


def cast_rays_reference(origin_xy, heading_rad: float, angles_deg: np.ndarray, boxes: Boxes, range_m: float) -> np.ndarray:
    """Range of every beam to the nearest box [m], capped at ``range_m``.

    Slab intersection of all beams with all boxes at once, in each box's own frame.
    A sensor inside a box reads 0.
    """
    origin_xy = np.asarray(origin_xy, dtype=float)
    boxes = _cull(origin_xy, boxes, range_m)
    ranges = np.full(angles_deg.shape, float(range_m))
    if len(boxes) == 0:
        return ranges
    c, s = np.cos(boxes.yaw_rad), np.sin(boxes.yaw_rad)
    rel_x = origin_xy[0] - boxes.x_m
    rel_y = origin_xy[1] - boxes.y_m
    ox = (c * rel_x + s * rel_y)[:, None]  # sensor in each box's frame, (m, 1)
    oy = (-s * rel_x + c * rel_y)[:, None]
    beam = heading_rad + np.deg2rad(angles_deg)[None, :] - boxes.yaw_rad[:, None]  # (m, n)
    dx, dy = np.cos(beam), np.sin(beam)
    hx = 0.5 * boxes.length_m[:, None]
    hy = 0.5 * boxes.width_m[:, None]
    with np.errstate(divide="ignore", invalid="ignore"):
        inv_x, inv_y = 1.0 / dx, 1.0 / dy
        tx1, tx2 = (-hx - ox) * inv_x, (hx - ox) * inv_x
        ty1, ty2 = (-hy - oy) * inv_y, (hy - oy) * inv_y
    t_enter = np.fmax(np.fmin(tx1, tx2), np.fmin(ty1, ty2))
    t_exit = np.fmin(np.fmax(tx1, tx2), np.fmax(ty1, ty2))
    hit = (t_exit >= t_enter) & (t_exit >= 0.0)
    t = np.where(hit, np.maximum(t_enter, 0.0), np.inf)
    return np.minimum(ranges, t.min(axis=0))


def cluster_returns_reference(
    angles_deg: np.ndarray, ranges_m: np.ndarray, range_m: float, resolution_deg: float, gap_m: float, full_circle: bool
) -> Obstacles:
    """Group neighbouring returns into obstacles (Eqs. 10-12 need d_k, phi_k, theta_k).

    A new obstacle starts after a beam without a return or where the range jumps
    by more than ``gap_m``. On a full circle, an obstacle that straddles the
    first and last beam is one obstacle.
    """
    hit = ranges_m < range_m
    if not hit.any():
        return Obstacles.empty()
    angles = angles_deg.astype(float)
    ranges = ranges_m
    jump = np.abs(np.diff(ranges)) > gap_m
    starts_mask = hit.copy()
    starts_mask[1:] &= ~hit[:-1] | jump
    if full_circle and not hit.all():
        wraps = hit[0] and hit[-1] and abs(ranges[0] - ranges[-1]) <= gap_m
        if wraps:
            # rotate so that no obstacle straddles the array's end
            shift = int(np.flatnonzero(~hit)[0])
            angles = np.roll(angles, -shift)
            angles[-shift:] += 360.0
            ranges = np.roll(ranges, -shift)
            hit = np.roll(hit, -shift)
            starts_mask = np.roll(starts_mask, -shift)
            starts_mask[-shift] = False
    starts = np.flatnonzero(starts_mask)
    masked = np.where(hit, ranges, np.inf)
    distance = np.minimum.reduceat(masked, starts)
    count = np.add.reduceat(hit.astype(np.int64), starts)
    first = angles[starts]
    last = angles[starts + count - 1]
    centre = 0.5 * (first + last)
    centre = (centre + 180.0) % 360.0 - 180.0
    return Obstacles(distance_m=distance, sweep_deg=count * float(resolution_deg), centre_deg=centre)
