"""A 2D lidar emulated by ray casting against oriented boxes, and clustering of its returns.

Angles are degrees, counter-clockwise positive, relative to the sensor's heading.
A beam that hits nothing returns exactly the range limit d_max.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any, NamedTuple, Sequence

import numpy as np

from odgpf_sumo.config import LidarConfig
from odgpf_sumo.core import geometry
from odgpf_sumo.core.geometry import Boxes, min_gap_kernel, min_outline_gap
from odgpf_sumo.core.jit import composite, kernel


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

_TWO_PI = 2.0 * math.pi


@dataclass(frozen=True)
class BeamTable:
    """Beam directions in the forms the caster needs, computed once per sensor.

    ``angles_deg`` ascending within [-180, 180]; ``angles_rad`` the same in radians; ``two_turns_rad`` the
    radians followed by the radians + 2 pi, so that an angular interval that runs past +180 deg is one index range.
    """

    angles_deg: np.ndarray
    angles_rad: np.ndarray
    two_turns_rad: np.ndarray

    @staticmethod
    def of(angles_deg: np.ndarray) -> "BeamTable":
        angles_deg = np.asarray(angles_deg, dtype=float)
        if angles_deg.ndim != 1 or angles_deg.size == 0:
            raise ValueError("beam angles must be a non-empty 1-D array")
        if np.any(angles_deg[1:] < angles_deg[:-1]) or angles_deg[0] < -180.0 or angles_deg[-1] > 180.0:
            raise ValueError("beam angles must be ascending and within [-180, 180] deg")
        rad = np.deg2rad(angles_deg)
        turns = np.concatenate((rad, rad + 2.0 * np.pi))
        return BeamTable(angles_deg, rad, turns)


@kernel
def _fmin(a: float, b: float) -> float:
    """np.fmin: the smaller, ignoring a NaN."""
    if a != a:
        return b
    if b != b:
        return a
    return a if a < b else b


@kernel
def _fmax(a: float, b: float) -> float:
    """np.fmax: the larger, ignoring a NaN."""
    if a != a:
        return b
    if b != b:
        return a
    return a if a > b else b


@kernel
def cast_kernel(ox: float, oy: float, heading_rad: float, angles_rad: np.ndarray, two_turns_rad: np.ndarray,
                xs: np.ndarray, ys: np.ndarray, yaws: np.ndarray, lengths: np.ndarray, widths: np.ndarray,
                range_m: float, ranges: np.ndarray) -> None:
    """``cast_rays_table``'s loop, compiled: ``ranges`` (filled with ``range_m``) is lowered in place."""
    n = angles_rad.shape[0]
    for i in range(xs.shape[0]):
        rx, ry = xs[i] - ox, ys[i] - oy
        dist = math.hypot(rx, ry)
        radius = 0.5 * math.hypot(lengths[i], widths[i])
        if dist - radius > range_m:
            continue
        # half the angle the bounding circle subtends; pi (every beam) from inside it
        half = (math.asin(radius / dist) if radius < dist else math.pi) + _EDGE_RAD
        lo = (math.atan2(ry, rx) - half + (math.pi - heading_rad)) % _TWO_PI - math.pi
        first = np.searchsorted(two_turns_rad, lo, side="left")
        stop = np.searchsorted(two_turns_rad, lo + (half + half), side="right")
        if stop <= first:
            continue
        yaw = yaws[i]
        c, s = math.cos(yaw), math.sin(yaw)
        ox_b, oy_b = -(c * rx + s * ry), s * rx - c * ry  # the sensor in the box's frame
        hx, hy = 0.5 * lengths[i], 0.5 * widths[i]
        near_x, far_x, near_y, far_y = -hx - ox_b, hx - ox_b, -hy - oy_b, hy - oy_b
        for j in range(first, stop):
            b = j - n if j >= n else j
            beam = heading_rad + angles_rad[b] - yaw
            inv_x, inv_y = 1.0 / math.cos(beam), 1.0 / math.sin(beam)
            tx1, tx2 = near_x * inv_x, far_x * inv_x
            ty1, ty2 = near_y * inv_y, far_y * inv_y
            t_enter = _fmax(_fmin(tx1, tx2), _fmin(ty1, ty2))
            t_exit = _fmin(_fmax(tx1, tx2), _fmax(ty1, ty2))
            # a hit leaves the box at or after entering it and not behind the sensor (the reference's test)
            if t_enter < 0.0:
                t_enter = 0.0
            if t_exit < t_enter:
                continue
            if not t_enter >= ranges[b]:
                ranges[b] = t_enter


def cast_rays_table(origin_xy: Sequence[float] | np.ndarray, heading_rad: float, beams: BeamTable, boxes: Boxes,
                    range_m: float) -> np.ndarray:
    """Range of every beam of ``beams`` to the nearest box [m], capped at ``range_m``; 0 from inside a box.

    Boxes wholly beyond the range are dropped. A remaining box can only be hit
    by the beams inside the angle its bounding circle subtends (every beam if
    the sensor is inside that circle); only those beams are intersected with
    it, by the slab method in the box's own frame, with the arithmetic of
    ``reference.cast_rays_reference`` (which tests every beam against
    every box). One compiled loop (``cast_kernel``).
    """
    ranges = np.empty(beams.angles_rad.shape[0])
    ranges.fill(range_m)
    if len(boxes):
        cast_kernel(float(origin_xy[0]), float(origin_xy[1]), float(heading_rad), beams.angles_rad,
                     beams.two_turns_rad, boxes.x_m, boxes.y_m, boxes.yaw_rad, boxes.length_m, boxes.width_m,
                     float(range_m), ranges)
    return ranges


@dataclass(frozen=True)
class Detections:
    """Detections found in one scan, each an array of shape (k,).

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
    def empty() -> "Detections":
        z = np.zeros(0)
        return Detections(z, z, z)


Obstacles = Detections  # the old name of ``Detections`` (kept for code written against it)


@kernel
def cluster_kernel(angles_deg: np.ndarray, ranges_m: np.ndarray, range_m: float, resolution_deg: float, gap_m: float,
                   full_circle: bool) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``cluster_returns``'s loop, compiled: (d_k, phi_k, theta_k) arrays."""
    out = np.empty((3, ranges_m.shape[0]))
    m = cluster_into(angles_deg, ranges_m, range_m, resolution_deg, gap_m, full_circle, out)
    return out[0, :m].copy(), out[1, :m].copy(), out[2, :m].copy()


@kernel
def cluster_into(angles_deg: np.ndarray, ranges_m: np.ndarray, range_m: float, resolution_deg: float, gap_m: float,
                 full_circle: bool, out: np.ndarray) -> int:
    """``cluster_kernel`` into the first k places of the rows of ``out`` (3, beams): d_k, phi_k, theta_k; returns k."""
    n = ranges_m.shape[0]
    distance = np.empty(n)
    count = np.empty(n, dtype=np.int64)
    first = np.empty(n)
    last = np.empty(n)
    start = np.empty(n, dtype=np.int64)
    k = 0
    prev = -2
    prev_r = 0.0
    no_return = -1  # the first beam without a return
    for i in range(n):
        r = ranges_m[i]
        if not r < range_m:
            if no_return < 0:
                no_return = i
            continue
        if prev == i - 1 and not abs(r - prev_r) > gap_m:
            if r < distance[k - 1]:
                distance[k - 1] = r
            count[k - 1] += 1
            last[k - 1] = angles_deg[i]
        else:
            distance[k], count[k], first[k], last[k], start[k] = r, 1, angles_deg[i], angles_deg[i], i
            k += 1
        prev, prev_r = i, r
    lo = 0
    if no_return < 0 and k > 1:  # every beam returns: the first range jump plays the beam without a return
        no_return = start[1]
    if (full_circle and k > 1 and no_return >= 0 and ranges_m[0] < range_m and ranges_m[n - 1] < range_m
            and not abs(ranges_m[0] - ranges_m[n - 1]) > gap_m):
        # the last obstacle runs on into the first; list from the first beam without a return (or the
        # first jump), counting the beams before it one turn later (+360 deg), as the reference does
        if distance[0] < distance[k - 1]:
            distance[k - 1] = distance[0]
        count[k - 1] += count[0]
        last[k - 1] = last[0] + 360.0
        lo = 1
    m = k - lo
    out_d, out_sweep, out_centre = out[0], out[1], out[2]
    early = 0  # obstacles inside the leading run of returns, which go last
    if lo == 1:
        while lo + early < k and start[lo + early] < no_return:
            early += 1
    for j in range(m):
        src = lo + early + j if j < m - early else lo + j - (m - early)
        f, e = first[src], last[src]
        if j >= m - early:
            f += 360.0
            e += 360.0
        out_d[j] = distance[src]
        out_sweep[j] = count[src] * resolution_deg
        out_centre[j] = ((f + e) * 0.5 + 180.0) % 360.0 - 180.0
    return m


def cluster_returns(
    angles_deg: np.ndarray, ranges_m: np.ndarray, range_m: float, resolution_deg: float, gap_m: float, full_circle: bool
) -> Detections:
    """Group neighbouring returns into obstacles (Eqs. 10-12 need d_k, phi_k, theta_k).

    A new obstacle starts after a beam without a return or where the range jumps
    by more than ``gap_m``. On a full circle, an obstacle that straddles the
    first and last beam is one obstacle, and the obstacles are listed from the
    first beam without a return on.

    One compiled pass over the beams; gives what
    ``reference.cluster_returns_reference`` gives, in the same order.
    """
    distance, sweep, centre = cluster_kernel(angles_deg, ranges_m, float(range_m), float(resolution_deg),
                                              float(gap_m), bool(full_circle))
    return Detections(distance_m=distance, sweep_deg=sweep, centre_deg=centre)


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
    def from_config(cfg: LidarConfig) -> "Lidar":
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

    def returns_xy(self, x_m: float, y_m: float, yaw_rad: float, boxes: Boxes) -> np.ndarray:
        """Where the beams that hit something hit, in the world frame: an (n, 2) array [m] (for drawing)."""
        ranges = self.ranges(x_m, y_m, yaw_rad, boxes)
        hit = ranges < self.range_m
        ox, oy = self.origin(x_m, y_m, yaw_rad)
        bearing = yaw_rad + np.radians(self.angles_deg[hit])
        return np.column_stack((ox + ranges[hit] * np.cos(bearing), oy + ranges[hit] * np.sin(bearing)))

    def obstacles(self, ranges_m: np.ndarray) -> Detections:
        """Cluster one scan into obstacles."""
        return cluster_returns(self.angles_deg, ranges_m, self.range_m, self.resolution_deg, self.cluster_gap_m,
                               full_circle=self.fov_deg >= 360.0)

    def scan(self, x_m: float, y_m: float, yaw_rad: float, boxes: Boxes) -> Detections:
        """Ranges and clustering in one call."""
        return self.obstacles(self.ranges(x_m, y_m, yaw_rad, boxes))


class LidarArgs(NamedTuple):
    """``sense_kernel``'s arguments that stay the same for a run, in its order (after the others' boxes)."""

    half_length_m: float
    half_width_m: float
    """The ego's half extents, for the outline gap [m]."""
    mount_x_m: float
    mount_y_m: float
    """The lidar's mount point in the ego's frame [m]."""
    angles_deg: np.ndarray
    """Beam directions relative to the heading, ascending [deg]."""
    angles_rad: np.ndarray
    """The same in radians."""
    two_turns_rad: np.ndarray
    """The radians followed by the radians + 2 pi (``BeamTable``)."""
    range_m: float
    """d_max [m]."""
    resolution_deg: float
    """Angle between neighbouring beams [deg]."""
    gap_m: float
    """Range jump that starts a new obstacle [m]."""
    full_circle: bool
    """Whether the beams cover 360 deg (an obstacle may straddle the first and last beam)."""


@composite(geometry)
def sense_kernel(x: float, y: float, yaw: float, bx: np.ndarray, by: np.ndarray, byaw: np.ndarray, blen: np.ndarray,
                 bwid: np.ndarray, ahx: float, ahy: float, mount_x: float, mount_y: float, angles_deg: np.ndarray,
                 angles_rad: np.ndarray, two_turns_rad: np.ndarray, range_m: float, resolution_deg: float, gap_m: float,
                 full_circle: bool, ranges: np.ndarray, detections: np.ndarray) -> tuple[float, int]:
    """One step's sensing in one compiled call: (smallest outline gap [m], number of obstacles k) for the ego at
    (x, y, yaw) among the boxes, the obstacles' distances [m], sweeps [deg] and centres [deg] into the first k
    places of the rows of ``detections`` (3, one place per beam), each beam's range into ``ranges``. ``LidarArgs``
    after the boxes, flat, not the named tuple: numba types a NamedTuple argument in Python on every call, and
    returning arrays to Python costs more than writing into the sensor's own (docs/performance.md)."""
    c, s = math.cos(yaw), math.sin(yaw)
    ox, oy = x + c * mount_x - s * mount_y, y + s * mount_x + c * mount_y  # ``Lidar.origin``
    min_gap = math.inf
    ranges[:] = range_m
    if bx.shape[0] > 0:
        min_gap = min_gap_kernel(x, y, yaw, ahx, ahy, bx, by, byaw, blen, bwid)
        cast_kernel(ox, oy, yaw, angles_rad, two_turns_rad, bx, by, byaw, blen, bwid, range_m, ranges)
    return min_gap, cluster_into(angles_deg, ranges, range_m, resolution_deg, gap_m, full_circle, detections)


@dataclass(frozen=True)
class LidarSensor:
    """The ego's lidar as the perception's sensor: ``sense`` is the step's one compiled call, writing into
    ``detections``; ``scan`` gives the same numbers through the public functions. A second sensor is another
    class with these members (``perception.Sensor``)."""

    lidar: Lidar
    half_length_m: float
    half_width_m: float
    """The ego's half extents [m]."""
    args: LidarArgs = field(init=False, repr=False, compare=False)
    """Derived at construction."""
    detections: np.ndarray = field(init=False, repr=False, compare=False)
    """(3, beams) rows of distances [m], sweeps [deg], centres [deg]: ``sense`` writes the step's obstacles into
    their first places, one place per beam (the most a scan can find)."""
    ranges: np.ndarray = field(init=False, repr=False, compare=False)
    """Every beam's range [m] of the last ``sense`` (the speed laws' free distance reads it: one cast a step)."""
    _flat: tuple[Any, ...] = field(init=False, repr=False, compare=False)
    """``sense_kernel``'s arguments after the boxes: ``args`` and ``detections``."""

    def __post_init__(self) -> None:
        lidar, beams = self.lidar, self.lidar.beams
        object.__setattr__(self, "args", LidarArgs(
            float(self.half_length_m), float(self.half_width_m), float(lidar.mount_x_m), float(lidar.mount_y_m),
            beams.angles_deg, beams.angles_rad, beams.two_turns_rad, float(lidar.range_m),
            float(lidar.resolution_deg), float(lidar.cluster_gap_m), lidar.fov_deg >= 360.0))
        n = beams.angles_deg.shape[0]
        object.__setattr__(self, "detections", np.zeros((3, n)))
        object.__setattr__(self, "ranges", np.full(n, float(lidar.range_m)))
        object.__setattr__(self, "_flat", tuple(self.args) + (self.ranges, self.detections))

    @staticmethod
    def of(cfg: LidarConfig, length_m: float, width_m: float) -> "LidarSensor":
        """From a LidarConfig, for an ego of ``length_m`` x ``width_m``."""
        return LidarSensor(Lidar.from_config(cfg), 0.5 * length_m, 0.5 * width_m)

    @property
    def range_m(self) -> float:
        """d_max [m]: a detection's distance is below it."""
        return self.lidar.range_m

    def sense(self, x_m: float, y_m: float, yaw_rad: float, others: Boxes) -> tuple[float, int]:
        """(smallest outline gap [m], number of obstacles k) for the ego at (x, y, yaw); the obstacles in the first
        k places of the rows of ``detections``."""
        return sense_kernel(x_m, y_m, yaw_rad, others.x_m, others.y_m, others.yaw_rad, others.length_m,
                            others.width_m, *self._flat)

    def scan(self, x_m: float, y_m: float, yaw_rad: float, others: Boxes) -> tuple[float, Detections]:
        """``sense``'s numbers through the public functions: (smallest outline gap [m], the obstacles)."""
        gap = min_outline_gap(x_m, y_m, yaw_rad, 2.0 * self.half_length_m, 2.0 * self.half_width_m, others)
        return gap, self.lidar.scan(x_m, y_m, yaw_rad, others)
