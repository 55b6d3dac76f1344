"""A 2D lidar emulated by ray casting against oriented boxes, and clustering of its returns.

Angles are degrees, counter-clockwise positive, relative to the sensor's heading.
A beam that hits nothing returns exactly the range limit d_max.
"""

from __future__ import annotations

import bisect
import math
from dataclasses import dataclass, field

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


_EDGE_RAD = 1e-9
"""Each box's beam interval is widened by this much [rad], so that a beam through its edge is still tested."""

_NO_PAIRS = (np.zeros(0, dtype=np.intp), np.zeros(0, dtype=np.intp))
_ZERO_INDEX = np.zeros(1, dtype=np.intp)

SCALAR_BOX_LIMIT = 20
"""Up to this many boxes (before the range cull), each box's beam interval is worked out
with plain floats: for scenes like the context subscription's (boxes up to ~90 m, most
within range) that is cheaper than the two dozen numpy calls of the vectorised setup
(benchmarks/lidar_scaling.py). The beams are intersected with numpy either way."""

_TWO_PI = 2.0 * math.pi


@dataclass(frozen=True)
class BeamTable:
    """Beam directions in the forms the caster needs, computed once per sensor.

    ``angles_deg`` ascending within [-180, 180]; ``angles_rad`` the same in radians;
    ``two_turns_rad`` the radians followed by the radians + 2 pi, so that an angular
    interval that runs past +180 deg is still one index range.
    """

    angles_deg: np.ndarray
    angles_rad: np.ndarray
    two_turns_rad: np.ndarray
    two_turns_list: tuple[float, ...]
    """``two_turns_rad`` as plain floats, for bisect."""

    @staticmethod
    def of(angles_deg: np.ndarray) -> "BeamTable":
        angles_deg = np.asarray(angles_deg, dtype=float)
        if angles_deg.ndim != 1 or angles_deg.size == 0:
            raise ValueError("beam angles must be a non-empty 1-D array")
        if np.any(angles_deg[1:] < angles_deg[:-1]) or angles_deg[0] < -180.0 or angles_deg[-1] > 180.0:
            raise ValueError("beam angles must be ascending and within [-180, 180] deg")
        rad = np.deg2rad(angles_deg)
        turns = np.concatenate((rad, rad + 2.0 * np.pi))
        return BeamTable(angles_deg, rad, turns, tuple(turns.tolist()))


def _beam_pairs(two_turns_rad: np.ndarray, n_beams: int, lo_rad: np.ndarray, hi_rad: np.ndarray):
    """(box, beam) index pairs: every beam whose angle lies in its box's interval [lo, hi] [rad].

    ``lo`` is in [-pi, pi) and ``hi - lo`` at most 2 pi (plus a little); a beam may
    appear twice for one box.
    """
    first = two_turns_rad.searchsorted(lo_rad, side="left")
    counts = two_turns_rad.searchsorted(hi_rad, side="right") - first
    ends = counts.cumsum()
    total = int(ends[-1])
    if total == 0:
        return _NO_PAIRS
    box = np.arange(lo_rad.shape[0]).repeat(counts)
    beam = np.arange(total)
    beam += (first - (ends - counts))[box]
    beam %= n_beams
    return box, beam


def cast_rays(origin_xy, heading_rad: float, angles_deg, boxes: Boxes, range_m: float) -> np.ndarray:
    """Range of every beam to the nearest box [m], capped at ``range_m``, for beams in any order.

    A sensor inside a box reads 0. The beams are wrapped to [-180, 180) and sorted
    for ``cast_rays_table`` (which a ``Lidar`` calls directly with its own table),
    and the ranges come back in the order of ``angles_deg``.
    """
    angles = np.asarray(angles_deg, dtype=float)
    outside = (angles < -180.0) | (angles > 180.0)
    wrapped = np.where(outside, (angles + 180.0) % 360.0 - 180.0, angles) if outside.any() else angles
    order = np.argsort(wrapped, kind="stable")
    ranges = np.empty(angles.shape)
    ranges[order] = cast_rays_table(origin_xy, heading_rad, BeamTable.of(wrapped[order]), boxes, range_m)
    return ranges


def _pairs_vectorised(ox, oy, heading_rad, beams: BeamTable, boxes: Boxes, range_m: float):
    """(beam index, and the yaw and the four slab offsets of its box) for every beam-box pair, or None."""
    rx, ry = boxes.x_m - ox, boxes.y_m - oy
    dist = np.hypot(rx, ry)
    radius = np.hypot(boxes.length_m, boxes.width_m)
    radius *= 0.5
    near = dist - radius <= range_m
    if not near.all():
        if not near.any():
            return None
        boxes, rx, ry, dist, radius = boxes.select(near), rx[near], ry[near], dist[near], radius[near]
    # half the angle the bounding circle subtends; pi (every beam) from inside it
    with np.errstate(divide="ignore"):
        sin_half = radius / dist
    half = np.arcsin(np.minimum(sin_half, 1.0))
    if sin_half.max() >= 1.0:
        half[sin_half >= 1.0] = np.pi
    half += _EDGE_RAD
    lo = np.arctan2(ry, rx)
    lo -= half
    lo += math.pi - heading_rad
    lo %= _TWO_PI
    lo -= math.pi
    box_i, beam_i = _beam_pairs(beams.two_turns_rad, beams.angles_rad.shape[0], lo, lo + (half + half))
    if beam_i.shape[0] == 0:
        return None
    yaw = boxes.yaw_rad
    c, s = np.cos(yaw), np.sin(yaw)
    ox_b = -(c * rx + s * ry)  # sensor in each box's frame (the reference's c * -rx + s * -ry, exactly)
    oy_b = s * rx - c * ry
    hx, hy = 0.5 * boxes.length_m, 0.5 * boxes.width_m
    return (beam_i, yaw[box_i], (-hx - ox_b)[box_i], (hx - ox_b)[box_i], (-hy - oy_b)[box_i], (hy - oy_b)[box_i])


def _pairs_scalar(ox, oy, heading_rad, beams: BeamTable, boxes: Boxes, range_m: float):
    """``_pairs_vectorised`` with a loop over the (few) boxes in plain floats; same values."""
    xs, ys, yaws = boxes.x_m.tolist(), boxes.y_m.tolist(), boxes.yaw_rad.tolist()
    ls, ws = boxes.length_m.tolist(), boxes.width_m.tolist()
    cs, ss = np.cos(boxes.yaw_rad).tolist(), np.sin(boxes.yaw_rad).tolist()  # numpy's cos, as the reference
    turns = beams.two_turns_list
    firsts, counts, consts = [], [], []
    for i in range(len(xs)):
        rx, ry = xs[i] - ox, ys[i] - oy
        dist = math.hypot(rx, ry)
        radius = 0.5 * math.hypot(ls[i], ws[i])
        if dist - radius > range_m:
            continue
        half = (math.asin(radius / dist) if radius < dist else math.pi) + _EDGE_RAD
        lo = (math.atan2(ry, rx) - half + (math.pi - heading_rad)) % _TWO_PI - math.pi
        first = bisect.bisect_left(turns, lo)
        count = bisect.bisect_right(turns, lo + (half + half)) - first
        if count <= 0:
            continue
        c, s = cs[i], ss[i]
        ox_b, oy_b = -(c * rx + s * ry), s * rx - c * ry
        hx, hy = 0.5 * ls[i], 0.5 * ws[i]
        firsts.append(first)
        counts.append(count)
        consts.append((yaws[i], -hx - ox_b, hx - ox_b, -hy - oy_b, hy - oy_b))
    n = beams.angles_rad.shape[0]
    if not firsts:
        return None
    if len(firsts) == 1:
        beam_i = np.arange(firsts[0], firsts[0] + counts[0])
        beam_i %= n
        return (beam_i, *consts[0])
    counts_a = np.array(counts)
    ends = counts_a.cumsum()
    beam_i = np.arange(int(ends[-1]))
    beam_i += (np.array(firsts) - (ends - counts_a)).repeat(counts_a)
    beam_i %= n
    per_pair = np.array(consts).repeat(counts_a, axis=0)
    return (beam_i, per_pair[:, 0], per_pair[:, 1], per_pair[:, 2], per_pair[:, 3], per_pair[:, 4])


def cast_rays_table(
    origin_xy, heading_rad: float, beams: BeamTable, boxes: Boxes, range_m: float,
    scalar_box_limit: int = SCALAR_BOX_LIMIT,
) -> np.ndarray:
    """``cast_rays`` with the beam table computed beforehand (the per-step path).

    Boxes wholly beyond the range are dropped. A remaining box can only be hit
    by the beams inside the angle its bounding circle subtends (every beam if
    the sensor is inside that circle); only those beams are intersected with
    it, by the slab method in the box's own frame. This gives exactly the
    ranges of ``lidar_reference.cast_rays_reference``, which tests every beam
    against every box with the same arithmetic. ``scalar_box_limit`` picks how
    the intervals are worked out (see SCALAR_BOX_LIMIT); it does not change the result.
    """
    ox, oy = float(origin_xy[0]), float(origin_xy[1])
    ranges = np.empty(beams.angles_rad.shape[0])
    ranges.fill(range_m)
    m = len(boxes)
    if m == 0:
        return ranges
    find = _pairs_scalar if m <= scalar_box_limit else _pairs_vectorised
    pairs = find(ox, oy, heading_rad, beams, boxes, range_m)
    if pairs is None:
        return ranges
    beam_i, yaw, near_x, far_x, near_y, far_y = pairs
    beam = heading_rad + beams.angles_rad[beam_i]
    beam -= yaw
    with np.errstate(divide="ignore", invalid="ignore"):
        inv_x, inv_y = 1.0 / np.cos(beam), 1.0 / np.sin(beam)
        tx1, tx2 = near_x * inv_x, far_x * inv_x
        ty1, ty2 = near_y * inv_y, far_y * inv_y
    t_enter = np.fmax(np.fmin(tx1, tx2), np.fmin(ty1, ty2))
    t_exit = np.fmin(np.fmax(tx1, tx2), np.fmax(ty1, ty2))
    # a hit leaves the box at or after entering it and not behind the sensor (the reference's test)
    np.maximum(t_enter, 0.0, out=t_enter)
    t_enter[t_exit < t_enter] = np.inf
    np.minimum.at(ranges, beam_i, t_enter)
    return ranges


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
    first and last beam is one obstacle, and the obstacles are listed from the
    first beam without a return on.

    Works on the beams with a return only; gives what
    ``lidar_reference.cluster_returns_reference`` gives, in the same order.
    """
    idx = (ranges_m < range_m).nonzero()[0]
    n_hit = idx.shape[0]
    if n_hit == 0:
        return Obstacles.empty()
    r = ranges_m[idx]
    breaks = ((idx[1:] - idx[:-1] != 1) | (np.abs(r[1:] - r[:-1]) > gap_m)).nonzero()[0]
    breaks += 1
    starts = np.concatenate((_ZERO_INDEX, breaks))
    ends = np.concatenate((breaks, (n_hit,)))
    distance = np.minimum.reduceat(r, starts)
    count = ends - starts
    first = angles_deg[idx[starts]]
    last = angles_deg[idx[ends - 1]]
    n = ranges_m.shape[0]
    if full_circle and n_hit < n and idx[0] == 0 and idx[-1] == n - 1 and abs(r[0] - r[-1]) <= gap_m:
        # the last obstacle runs on into the first; list from the first beam without a return,
        # counting the beams before it one turn later (+360 deg), as the reference does
        shift = int((idx != np.arange(n_hit)).argmax())  # the first beam without a return
        distance[-1] = min(distance[-1], distance[0])
        count[-1] += count[0]
        last[-1] = last[0] + 360.0
        distance, count, first, last = distance[1:], count[1:], first[1:], last[1:]
        early = int(np.count_nonzero(idx[starts[1:]] < shift))  # obstacles inside the leading run
        if early:
            first[:early] += 360.0
            last[:early] += 360.0
            order = np.roll(np.arange(first.shape[0]), -early)
            distance, count, first, last = distance[order], count[order], first[order], last[order]
    centre = first + last
    centre *= 0.5
    centre += 180.0
    centre %= 360.0
    centre -= 180.0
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
    beams: BeamTable = field(init=False, repr=False, compare=False)
    """Derived from ``angles_deg`` at construction."""

    def __post_init__(self) -> None:
        object.__setattr__(self, "beams", BeamTable.of(self.angles_deg))

    @staticmethod
    def from_config(cfg) -> "Lidar":
        """Build from a LidarConfig."""
        return Lidar(cfg.fov_deg, cfg.resolution_deg, cfg.range_m, cfg.mount_x_m, cfg.mount_y_m, cfg.cluster_gap_m,
                     beam_angles_deg(cfg.fov_deg, cfg.resolution_deg))

    def origin(self, x_m: float, y_m: float, yaw_rad: float) -> tuple[float, float]:
        """The mount point in the world for a vehicle centre at (x, y) with ``yaw_rad`` [m]."""
        c, s = math.cos(yaw_rad), math.sin(yaw_rad)
        return x_m + c * self.mount_x_m - s * self.mount_y_m, y_m + s * self.mount_x_m + c * self.mount_y_m

    def ranges(self, x_m: float, y_m: float, yaw_rad: float, boxes: Boxes) -> np.ndarray:
        """Range of every beam [m] for a vehicle centre at (x, y) heading ``yaw_rad``."""
        return cast_rays_table(self.origin(x_m, y_m, yaw_rad), yaw_rad, self.beams, boxes, self.range_m)

    def obstacles(self, ranges_m: np.ndarray) -> Obstacles:
        """Cluster one scan into obstacles."""
        return cluster_returns(self.angles_deg, ranges_m, self.range_m, self.resolution_deg, self.cluster_gap_m,
                               full_circle=self.fov_deg >= 360.0)

    def scan(self, x_m: float, y_m: float, yaw_rad: float, boxes: Boxes) -> Obstacles:
        """Ranges and clustering in one call."""
        return self.obstacles(self.ranges(x_m, y_m, yaw_rad, boxes))
