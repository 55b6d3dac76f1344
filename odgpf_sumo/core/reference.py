"""The oracles the compiled kernels are held to, and the test-only helpers; no production code calls this.

Each reference is the straightforward numpy form of what a kernel computes:

* ``outline_gaps_reference``: every corner against every edge, plus a separating-axis
  test (``geometry.pair_gap`` / ``min_outline_gap`` must agree);
* ``cast_rays_reference``: every beam against every box with the slab method, and
  ``cluster_returns_reference``: clustering on the full beam array (``lidar``);
* ``half_width_deg``, ``attractive_reference`` and ``repulsive_reference``: Eqs. 6-12
  written out literally (``potential``), and ``choose_reference``: the minimum rule with its
  tie-break (``minimum.choose``);
* ``ttc_reference``: the separating-axis intervals of the relative motion from the corners'
  projections, vectorised over the boxes, velocities as world vectors (``ttc.ttc_kernel``).

The helpers run the compiled kernels on inputs the per-step path never sees:
``outline_gaps`` (the gap to each box, not only the smallest) and ``cast_rays``
(beams in any order). The tolerances are in tests/core/test_*_fast.py.
"""

from __future__ import annotations

from typing import Sequence

import numpy as np
import numpy.typing as npt

from odgpf_sumo.config import AttractiveKind, FieldConfig, MinimumRule, TieSide, WidthMargin
from odgpf_sumo.core.geometry import Boxes, box_corners, boxes_overlap, pair_gap
from odgpf_sumo.core.lidar import BeamTable, Detections, cast_rays_table
from odgpf_sumo.core.minimum import TIE_HEADING_DEG, TIE_RTOL
from odgpf_sumo.core.potential import SQRT_E, width_margin_m

XY = Sequence[float] | np.ndarray
"""A point or a vector (x, y)."""


def _point_segment_distance(p: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Distance from points p to segments a-b, broadcasting over leading axes [m]."""
    ab = b - a
    denom = np.maximum(np.einsum("...d,...d->...", ab, ab), 1e-18)
    t = np.clip(np.einsum("...d,...d->...", p - a, ab) / denom, 0.0, 1.0)
    closest = a + t[..., None] * ab
    out: np.ndarray = np.linalg.norm(p - closest, axis=-1)
    return out


def outline_gaps_reference(one: Boxes, others: Boxes) -> np.ndarray:
    """Smallest outline-to-outline distance from box ``one`` to each of ``others`` [m], zero on overlap.

    Every corner against every edge, plus a separating-axis test (``boxes_overlap``).
    """
    if len(others) == 0:
        return np.zeros(0)
    a = box_corners(one)[0]  # (4, 2)
    b = box_corners(others)  # (n, 4, 2)
    a_next = np.roll(a, -1, axis=0)
    b_next = np.roll(b, -1, axis=1)
    # corners of a against edges of b: (n, 4 corners, 4 edges)
    d1 = _point_segment_distance(a[None, :, None, :], b[:, None, :, :], b_next[:, None, :, :])
    # corners of b against edges of a
    d2 = _point_segment_distance(b[:, :, None, :], a[None, None, :, :], a_next[None, None, :, :])
    gaps = np.minimum(d1.min(axis=(1, 2)), d2.min(axis=(1, 2)))
    return np.where(boxes_overlap(one, others), 0.0, gaps)


def outline_gaps(one: Boxes, others: Boxes) -> np.ndarray:
    """The compiled ``pair_gap`` from box ``one`` to each of ``others`` [m], shape (n,); 0 on overlap or touch.

    The per-step path only needs the smallest gap (``geometry.min_outline_gap``);
    this gives every gap, for the tests.
    """
    ahx, ahy = 0.5 * float(one.length_m[0]), 0.5 * float(one.width_m[0])
    x, y, yaw = float(one.x_m[0]), float(one.y_m[0]), float(one.yaw_rad[0])
    return np.array([pair_gap(x, y, yaw, ahx, ahy, float(others.x_m[i]), float(others.y_m[i]),
                              float(others.yaw_rad[i]), 0.5 * float(others.length_m[i]),
                              0.5 * float(others.width_m[i])) for i in range(len(others))], dtype=float)


def cast_rays(origin_xy: XY, heading_rad: float, angles_deg: npt.ArrayLike, boxes: Boxes,
              range_m: float) -> np.ndarray:
    """The compiled caster for beams in any order: range of each beam to the nearest box [m], at most ``range_m``.

    A sensor inside a box reads 0. The beams are wrapped to [-180, 180) and sorted
    for ``lidar.cast_rays_table`` (which a ``Lidar`` calls directly with its own
    table), and the ranges come back in the order of ``angles_deg``.
    """
    angles = np.asarray(angles_deg, dtype=float)
    outside = (angles < -180.0) | (angles > 180.0)
    wrapped = np.where(outside, (angles + 180.0) % 360.0 - 180.0, angles) if outside.any() else angles
    order = np.argsort(wrapped, kind="stable")
    ranges = np.empty(angles.shape)
    ranges[order] = cast_rays_table(origin_xy, heading_rad, BeamTable.of(wrapped[order]), boxes, range_m)
    return ranges


def _cull(origin_xy: XY, boxes: Boxes, range_m: float) -> Boxes:
    """Drop boxes whose bounding circle lies wholly beyond the range."""
    if len(boxes) == 0:
        return boxes
    radius = 0.5 * np.hypot(boxes.length_m, boxes.width_m)
    dist = np.hypot(boxes.x_m - origin_xy[0], boxes.y_m - origin_xy[1])
    return boxes.select(dist - radius <= range_m)


def cast_rays_reference(origin_xy: XY, heading_rad: float, angles_deg: np.ndarray,
                        boxes: Boxes, range_m: float) -> np.ndarray:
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
    out: np.ndarray = np.minimum(ranges, t.min(axis=0))
    return out


def cluster_returns_reference(
    angles_deg: np.ndarray, ranges_m: np.ndarray, range_m: float, resolution_deg: float, gap_m: float, full_circle: bool
) -> Detections:
    """Group neighbouring returns into obstacles (Eqs. 10-12 need d_k, phi_k, theta_k).

    A new obstacle starts after a beam without a return or where the range jumps
    by more than ``gap_m``. On a full circle, an obstacle that straddles the
    first and last beam is one obstacle.
    """
    hit = ranges_m < range_m
    if not hit.any():
        return Detections.empty()
    angles = angles_deg.astype(float)
    ranges = ranges_m
    jump = np.abs(np.diff(ranges)) > gap_m
    starts_mask = hit.copy()
    starts_mask[1:] &= ~hit[:-1] | jump
    later_starts = np.flatnonzero(starts_mask[1:]) + 1
    if full_circle and (not hit.all() or later_starts.size):
        wraps = hit[0] and hit[-1] and abs(ranges[0] - ranges[-1]) <= gap_m
        if wraps:
            # rotate so that no obstacle straddles the array's end: from the first beam without a
            # return, or, where every beam returns, from the first range jump
            shift = int(np.flatnonzero(~hit)[0]) if not hit.all() else int(later_starts[0])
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
    return Detections(distance_m=distance, sweep_deg=count * float(resolution_deg), centre_deg=centre)


def half_width_deg(obstacles: Detections, track_width_m: float, width_margin: WidthMargin) -> np.ndarray:
    """sigma_k of Eq. 10 [deg]: the obstacle's angular half-width widened by the vehicle.

    The paper's text garbles Eq. 10; we read it as
    sigma_k = atan((d_k tan(phi_k / 2) + margin) / d_k), with margin = T
    (FULL_TRACK, which reproduces Table I) or T/2 (HALF_TRACK, Fig. 3's words).
    The compiled ``potential.repulsive_into`` computes it inline.
    """
    margin = width_margin_m(track_width_m, width_margin)
    d = np.maximum(obstacles.distance_m, 1e-3)
    # (d tan(phi/2) + margin) / d, with the d cancelled
    out: np.ndarray = np.rad2deg(np.arctan(np.tan(np.deg2rad(0.5 * obstacles.sweep_deg)) + margin / d))
    return out


def attractive_reference(kind: AttractiveKind, delta_deg: np.ndarray, cfg: FieldConfig) -> np.ndarray:
    """Eqs. 6-9 with ``np.power`` as written; ``potential.attractive`` is compared with it."""
    a = np.abs(delta_deg)
    out: np.ndarray
    if kind is AttractiveKind.LINEAR:
        out = cfg.gamma_linear * a
        return out
    if kind is AttractiveKind.PARABOLA:
        out = cfg.gamma_parabola * a * a
        return out
    if kind is AttractiveKind.EXPONENTIAL:
        out = np.power(cfg.gamma_exponential, a)
        return out
    if kind is AttractiveKind.MODIFIED:
        out = cfg.gamma_modified_linear * a + np.power(cfg.gamma_modified_exponential, a)
        return out
    raise ValueError(f"unknown attractive function {kind!r}")


def repulsive_reference(
    theta_deg: np.ndarray, obstacles: Detections, range_m: float, track_width_m: float, width_margin: WidthMargin
) -> np.ndarray:
    """Eq. 12 summed over every obstacle, written out literally; ``potential.repulsive`` is compared with it."""
    theta_deg = np.asarray(theta_deg, dtype=float)
    if len(obstacles) == 0:
        return np.zeros_like(theta_deg)
    sigma = half_width_deg(obstacles, track_width_m, width_margin)[:, None]
    height = (np.maximum(range_m - obstacles.distance_m, 0.0) * SQRT_E)[:, None]
    diff = obstacles.centre_deg[:, None] - theta_deg[None, :]
    out: np.ndarray = (height * np.exp(-(diff * diff) / (2.0 * sigma * sigma))).sum(axis=0)
    return out


def _refine_reference(theta: np.ndarray, total: np.ndarray, i: int) -> float:
    """The vertex of the parabola through headings i - 1, i, i + 1 (theta[i] at the grid's ends or where it opens
    downwards)."""
    if i <= 0 or i >= len(total) - 1:
        return float(theta[i])
    f0, f1, f2 = total[i - 1:i + 2]
    denom = f0 - 2.0 * f1 + f2
    return float(theta[i]) if denom <= 0 else float(theta[i] + 0.5 * (theta[1] - theta[0]) * (f0 - f2) / denom)


def _preferred(theta: np.ndarray, indices: np.ndarray, target_deg: float, tie_left: bool = True) -> int:
    """Of tied headings, the one closest to the target, then the left one (the largest theta), or with
    ``tie_left`` False the right one (the smallest)."""
    distance = np.abs(theta[indices] - target_deg)
    closest = indices[distance <= distance.min() + TIE_HEADING_DEG]
    return int(closest[np.argmax(theta[closest])] if tie_left else closest[np.argmin(theta[closest])])


def choose_reference(theta_deg: np.ndarray, total: np.ndarray, target_deg: float,
                     rule: MinimumRule = MinimumRule.GLOBAL, tie_left: bool = True) -> tuple[float, float]:
    """(the heading ``rule`` picks, the global minimum) [deg]: ``minimum.choose`` written out in numpy.

    Values within TIE_RTOL x max(1, |lowest value|) of each other tie. The global minimum: of the headings
    within that of the lowest value, the one closest to the target, then the left one (``tie_left``; else the
    right one). Nearest local: from
    the heading nearest 0 downhill towards the lower neighbour while each step lowers the field by more than
    the tolerance; where both neighbours are lower and tie, both ways, the lower end (a tie as before).
    """
    theta, total = np.asarray(theta_deg, dtype=float), np.asarray(total, dtype=float)
    tol = TIE_RTOL * max(1.0, abs(float(total.min())))
    best = _preferred(theta, np.flatnonzero(total <= total.min() + tol), target_deg, tie_left)
    global_min = _refine_reference(theta, total, best)
    if MinimumRule(rule) is MinimumRule.GLOBAL:
        return global_min, global_min

    def walk(i: int, step: int) -> int:
        while 0 <= i + step < len(total) and total[i + step] < total[i] - tol:
            i += step
        return i

    start = int(np.argmin(np.abs(theta)))
    ends = [walk(start, -1), walk(start, 1)]
    down = [total[e] < total[start] - tol for e in ends]
    if all(down) and abs(total[start - 1] - total[start + 1]) <= tol:
        low = min(total[e] for e in ends)
        i = _preferred(theta, np.array([e for e in ends if total[e] <= low + tol]), target_deg, tie_left)
    elif down[1] and (not down[0] or total[start + 1] < total[start - 1]):
        i = ends[1]
    else:
        i = ends[0]
    return _refine_reference(theta, total, i), global_min


def ttc_reference(one: Boxes, v_one_xy: XY, others: Boxes, vx_mps: np.ndarray, vy_mps: np.ndarray,
                  horizon_s: float) -> np.ndarray:
    """Time to collision of box ``one`` moving at the world vector ``v_one_xy`` to each of ``others``
    moving at (vx, vy) [s]: 0 on overlap, inf when they never touch within ``horizon_s``. Shape (n,).

    On each of the four edge normals, the corners' projections give both intervals; box b's moves at
    the relative velocity's projection s, and they overlap for t in [(a_lo - b_hi) / s, (a_hi - b_lo) / s].
    """
    if len(others) == 0:
        return np.zeros(0)
    n = len(others)
    a = box_corners(one)[0]  # (4, 2)
    b = box_corners(others)  # (n, 4, 2)
    edges = np.concatenate([np.broadcast_to(a[None, [0, 1]] - a[None, [3, 0]], (n, 2, 2)),
                            b[:, [0, 1]] - b[:, [3, 0]]], axis=1)  # (n, 4, 2): each box's two edge directions
    axes = edges / np.linalg.norm(edges, axis=-1, keepdims=True)  # an edge direction is the other edge's normal
    pa = np.einsum("nad,kd->nak", axes, a)
    pb = np.einsum("nad,nkd->nak", axes, b)
    a_lo, a_hi, b_lo, b_hi = pa.min(-1), pa.max(-1), pb.min(-1), pb.max(-1)
    w = np.stack([vx_mps - v_one_xy[0], vy_mps - v_one_xy[1]], axis=-1)  # (n, 2)
    s = np.einsum("nad,nd->na", axes, w)  # (n, 4)
    with np.errstate(divide="ignore", invalid="ignore"):
        t1, t2 = (a_lo - b_hi) / s, (a_hi - b_lo) / s
    still = s == 0.0
    apart = (b_lo > a_hi) | (b_hi < a_lo)
    lo = np.where(still, np.where(apart, np.inf, -np.inf), np.minimum(t1, t2))
    hi = np.where(still, np.where(apart, -np.inf, np.inf), np.maximum(t1, t2))
    start = np.maximum(lo.max(axis=1), 0.0)
    end = np.minimum(hi.min(axis=1), horizon_s)
    return np.where(start <= end, start, np.inf)


def field_reference(attractive_values: np.ndarray, obstacles: Detections, theta_deg: np.ndarray, target_deg: float,
                    cfg: FieldConfig, range_m: float, track_width_m: float,
                    extra: np.ndarray | None = None) -> tuple[np.ndarray, float, float]:
    """(total field, the heading the rule picks, the global minimum) for attractive values given at each
    heading (a built-in's ``attractive_reference`` or a user's): the literal Eq. 12 sum plus ``extra`` (the
    other repulsive pieces, e.g. the road boundaries'), then ``choose_reference``. ``potential.field_kernel``,
    the one field kernel of built-in and user functions, is compared with it."""
    theta = np.asarray(theta_deg, dtype=float)
    repulsive = repulsive_reference(theta, obstacles, range_m, track_width_m, cfg.width_margin)
    if extra is not None:
        repulsive = repulsive + np.asarray(extra, dtype=float)
    total = np.asarray(attractive_values, dtype=float) + repulsive
    chosen, global_min = choose_reference(theta, total, target_deg, cfg.minimum_rule,
                                          TieSide(cfg.tie_side) is not TieSide.RIGHT)
    return total, chosen, global_min
