"""A 2D lidar emulated by ray casting against oriented boxes, and clustering of its returns.

Angles are degrees, counter-clockwise positive, relative to the sensor's heading.
A beam that hits nothing returns exactly the range limit d_max.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .geometry import Boxes


def beam_angles_deg(fov_deg: float, resolution_deg: float) -> np.ndarray:
    """Beam directions relative to the heading [deg], symmetric about 0.

    A full circle has round(360/res) beams starting at -180; a narrower field of
    view has beams at -fov/2, ..., +fov/2 inclusive.
    """
    n = max(1, int(round(fov_deg / resolution_deg)))
    if fov_deg >= 360.0:
        return -180.0 + resolution_deg * np.arange(n)
    return -0.5 * fov_deg + (fov_deg / n) * np.arange(n + 1)


def _cull(origin_xy: np.ndarray, boxes: Boxes, range_m: float) -> Boxes:
    """Drop boxes whose bounding circle lies wholly beyond the range."""
    if len(boxes) == 0:
        return boxes
    radius = 0.5 * np.hypot(boxes.length_m, boxes.width_m)
    dist = np.hypot(boxes.x_m - origin_xy[0], boxes.y_m - origin_xy[1])
    return boxes.select(dist - radius <= range_m)


def cast_rays(origin_xy, heading_rad: float, angles_deg: np.ndarray, boxes: Boxes, range_m: float) -> np.ndarray:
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


@dataclass(frozen=True)
class Obstacles:
    """Obstacles found in one scan, each an array of shape (k,).

    distance_m is d_k (the nearest return), sweep_deg is phi_k (the beams' angular
    extent, beams x resolution) and centre_deg is theta_k (midway between the
    first and last beam), all relative to the sensor's heading.
    """

    distance_m: np.ndarray
    sweep_deg: np.ndarray
    centre_deg: np.ndarray

    def __len__(self) -> int:
        return int(self.distance_m.shape[0])

    @staticmethod
    def empty() -> "Obstacles":
        z = np.zeros(0)
        return Obstacles(z, z, z)


def cluster_returns(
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


@dataclass(frozen=True)
class Lidar:
    """A configured sensor: beam angles computed once, then ``scan`` per step."""

    fov_deg: float
    resolution_deg: float
    range_m: float
    mount_x_m: float
    mount_y_m: float
    cluster_gap_m: float
    angles_deg: np.ndarray

    @staticmethod
    def from_config(cfg) -> "Lidar":
        """Build from a LidarConfig."""
        return Lidar(cfg.fov_deg, cfg.resolution_deg, cfg.range_m, cfg.mount_x_m, cfg.mount_y_m, cfg.cluster_gap_m,
                     beam_angles_deg(cfg.fov_deg, cfg.resolution_deg))

    def origin(self, x_m: float, y_m: float, yaw_rad: float) -> tuple[float, float]:
        """The mount point in the world for a vehicle centre at (x, y) with ``yaw_rad`` [m]."""
        c, s = np.cos(yaw_rad), np.sin(yaw_rad)
        return x_m + c * self.mount_x_m - s * self.mount_y_m, y_m + s * self.mount_x_m + c * self.mount_y_m

    def ranges(self, x_m: float, y_m: float, yaw_rad: float, boxes: Boxes) -> np.ndarray:
        """Range of every beam [m] for a vehicle centre at (x, y) heading ``yaw_rad``."""
        return cast_rays(self.origin(x_m, y_m, yaw_rad), yaw_rad, self.angles_deg, boxes, self.range_m)

    def obstacles(self, ranges_m: np.ndarray) -> Obstacles:
        """Cluster one scan into obstacles."""
        return cluster_returns(self.angles_deg, ranges_m, self.range_m, self.resolution_deg, self.cluster_gap_m,
                               full_circle=self.fov_deg >= 360.0)

    def scan(self, x_m: float, y_m: float, yaw_rad: float, boxes: Boxes) -> Obstacles:
        """Ranges and clustering in one call."""
        return self.obstacles(self.ranges(x_m, y_m, yaw_rad, boxes))
