"""Time to collision between oriented outlines, each vehicle holding its velocity and heading.

Two rectangles that only translate (constant velocity vectors, constant headings) keep their
edge directions, so the separating-axis theorem needs the same four axes at every time: the two
edge normals of each box. On an axis n, box A's projection is the interval c_A.n +- r_A and box
B's is c_B.n + t w.n +- r_B (w = v_B - v_A, the relative velocity), so the projections overlap
exactly while |d + t s| <= R, with d = (c_B - c_A).n, s = w.n and R = r_A + r_B: a closed
interval of t (all t or none when s = 0). The outlines overlap exactly when all four
projections do; the time to collision is the start of the intersection of the four intervals
with [0, horizon]:

* 0 when the outlines overlap (or touch) now;
* inf when the intersection is empty (the outlines never touch within the horizon).

Touching counts as contact, as in ``geometry.boxes_overlap`` and ``geometry.pair_gap``. One
compiled call per step (``ttc_kernel``) takes the ego's box and velocity and the others' box
arrays and their velocities in their own frames (speed along the heading, lateral speed to the
left, as SUMO's VAR_SPEED and VAR_SPEED_LAT: the vector of ``Surroundings.velocities_xy``),
and returns the smallest TTC and the index of the box that holds it. The numpy reference is
``reference.ttc_reference``; tests/core/test_ttc_fast.py holds the kernel to it, to a
time-stepped overlap check, to hand-worked cases and to commonroad-crime's ``TTCStar``
(tests/fixtures/ttc_oracle.json, made by tests/fixtures/make_ttc_oracle.py).
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from odgpf_sumo.core.geometry import Boxes
from odgpf_sumo.core.jit import kernel


class TimeToCollision(NamedTuple):
    """The smallest time to collision to a set of boxes."""

    ttc_s: float
    """Earliest time at which the outlines touch [s]: 0 when they overlap now, inf when never within
    the horizon."""
    index: int  # type: ignore[assignment]  # a field named like tuple.index: the box's index
    """Index of the box that holds it (-1 when ``ttc_s`` is inf)."""


@kernel
def ttc_kernel(x: float, y: float, yaw: float, hl: float, hw: float, speed: float, lat_speed: float, xs: np.ndarray,
               ys: np.ndarray, yaws: np.ndarray, lengths: np.ndarray, widths: np.ndarray, speeds: np.ndarray,
               lat_speeds: np.ndarray, horizon_s: float) -> tuple[float, int]:
    """(smallest TTC [s], index of its box or -1) of the box (x, y, yaw, half length, half width) moving at
    (speed, lat_speed) in its own frame, against boxes i moving at (speeds[i], lat_speeds[i]) in theirs."""
    ca, sa = math.cos(yaw), math.sin(yaw)
    vax, vay = speed * ca - lat_speed * sa, speed * sa + lat_speed * ca
    a_radius = math.hypot(hl, hw)
    best, best_i = math.inf, -1
    for i in range(xs.shape[0]):
        cb, sb = math.cos(yaws[i]), math.sin(yaws[i])
        wx = speeds[i] * cb - lat_speeds[i] * sb - vax
        wy = speeds[i] * sb + lat_speeds[i] * cb - vay
        dx, dy = xs[i] - x, ys[i] - y
        bl, bw = 0.5 * lengths[i], 0.5 * widths[i]
        reach = min(horizon_s, best) * math.hypot(wx, wy) + a_radius + math.hypot(bl, bw)
        if dx * dx + dy * dy > reach * reach:
            continue  # the bounding circles cannot meet before the horizon (or the best so far)
        lo, hi = 0.0, horizon_s
        for k in range(4):
            if k == 0:
                nx, ny = ca, sa
            elif k == 1:
                nx, ny = -sa, ca
            elif k == 2:
                nx, ny = cb, sb
            else:
                nx, ny = -sb, cb
            r = (hl * abs(ca * nx + sa * ny) + hw * abs(-sa * nx + ca * ny)
                 + bl * abs(cb * nx + sb * ny) + bw * abs(-sb * nx + cb * ny))
            d = dx * nx + dy * ny
            s = wx * nx + wy * ny
            if s == 0.0:
                if abs(d) > r:
                    lo = math.inf  # separated on this axis for ever
                    break
                continue
            t1, t2 = (-r - d) / s, (r - d) / s
            if t1 > t2:
                t1, t2 = t2, t1
            if t1 > lo:
                lo = t1
            if t2 < hi:
                hi = t2
            if lo > hi:
                break
        if lo <= hi and lo < best:
            best, best_i = lo, i
    return best, best_i


def time_to_collision(one: Boxes, speed_mps: float, lateral_speed_mps: float, others: Boxes,
                      speeds_mps: np.ndarray, lateral_speeds_mps: np.ndarray, horizon_s: float) -> TimeToCollision:
    """The ``TimeToCollision`` of box ``one`` (a single box) to ``others``, every velocity in its vehicle's
    frame (speed along the heading, lateral speed to the left) [m/s]."""
    if len(others) == 0:
        return TimeToCollision(math.inf, -1)
    ttc, index = ttc_kernel(
        float(one.x_m[0]), float(one.y_m[0]), float(one.yaw_rad[0]), 0.5 * float(one.length_m[0]),
        0.5 * float(one.width_m[0]), float(speed_mps), float(lateral_speed_mps), others.x_m, others.y_m,
        others.yaw_rad, others.length_m, others.width_m, np.ascontiguousarray(speeds_mps, dtype=float),
        np.ascontiguousarray(lateral_speeds_mps, dtype=float), float(horizon_s))
    return TimeToCollision(float(ttc), int(index))
