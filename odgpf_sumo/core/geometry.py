"""Oriented boxes in the plane: corners, exact overlap and outline-to-outline gaps.

A box is its centre (x, y) [m], yaw [rad, counter-clockwise from +x], length and
width [m]. Functions take arrays of boxes, shape (n,): the corners and overlap in
numpy, the gaps in compiled loops (``pair_gap`` per pair), checked against
``reference.outline_gaps_reference``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from odgpf_sumo.core.jit import kernel


@dataclass(frozen=True)
class Boxes:
    """n oriented rectangles; every field is a float array of shape (n,)."""

    x_m: np.ndarray
    y_m: np.ndarray
    yaw_rad: np.ndarray
    length_m: np.ndarray
    width_m: np.ndarray

    def __len__(self) -> int:
        return int(self.x_m.shape[0])

    @staticmethod
    def empty() -> "Boxes":
        z = np.zeros(0)
        return Boxes(z, z, z, z, z)

    @staticmethod
    def of(x_m: npt.ArrayLike, y_m: npt.ArrayLike, yaw_rad: npt.ArrayLike, length_m: npt.ArrayLike,
           width_m: npt.ArrayLike) -> "Boxes":
        """Boxes from scalars or arrays, broadcast to one shape (n,)."""
        values = (x_m, y_m, yaw_rad, length_m, width_m)
        if all(isinstance(v, (float, int)) for v in values):  # one box: skip broadcasting (hot path)
            return Boxes(*[np.array([float(v)]) for v in values])  # type: ignore[arg-type]  # float or int here
        arrays = np.broadcast_arrays(*[np.atleast_1d(np.asarray(a, dtype=float)) for a in values])
        return Boxes(*[np.ascontiguousarray(a) for a in arrays])

    def select(self, mask: np.ndarray) -> "Boxes":
        return Boxes(self.x_m[mask], self.y_m[mask], self.yaw_rad[mask], self.length_m[mask], self.width_m[mask])


_CORNER_SIGNS = np.array([[1.0, 1.0], [-1.0, 1.0], [-1.0, -1.0], [1.0, -1.0]])


def box_corners(boxes: Boxes) -> np.ndarray:
    """Corners of each box, counter-clockwise, shape (n, 4, 2) [m]."""
    half = np.stack([boxes.length_m, boxes.width_m], axis=-1)[:, None, :] * 0.5 * _CORNER_SIGNS
    c, s = np.cos(boxes.yaw_rad), np.sin(boxes.yaw_rad)
    rot = np.stack([np.stack([c, -s], -1), np.stack([s, c], -1)], -2)  # (n, 2, 2)
    centre = np.stack([boxes.x_m, boxes.y_m], axis=-1)[:, None, :]
    corners: np.ndarray = np.einsum("nij,nkj->nki", rot, half) + centre
    return corners


def _axes(corners: np.ndarray) -> np.ndarray:
    """The two edge normals of each box, shape (n, 2, 2)."""
    e = corners[:, [0, 1], :] - corners[:, [3, 0], :]
    normals: np.ndarray = e / np.linalg.norm(e, axis=-1, keepdims=True)
    return normals


def boxes_overlap(one: Boxes, others: Boxes) -> np.ndarray:
    """Whether box ``one`` (a single box) overlaps each of ``others``: exact separating-axis test.

    Touching outlines count as overlapping. Returns a bool array of shape (n,).
    """
    if len(others) == 0:
        return np.zeros(0, dtype=bool)
    a = box_corners(one)[0]  # (4, 2)
    b = box_corners(others)  # (n, 4, 2)
    axes = np.concatenate([np.broadcast_to(_axes(a[None])[0], (len(others), 2, 2)), _axes(b)], axis=1)  # (n,4,2)
    pa = np.einsum("nad,kd->nak", axes, a)  # (n, 4 axes, 4 corners)
    pb = np.einsum("nad,nkd->nak", axes, b)
    separated = (pa.max(-1) < pb.min(-1)) | (pb.max(-1) < pa.min(-1))
    overlap: np.ndarray = ~separated.any(axis=1)
    return overlap


@kernel
def _corners_to_box(cu: float, cv: float, exu: float, exv: float, eyu: float, eyv: float,
                    hx: float, hy: float) -> float:
    """Smallest distance from the corners (cu, cv) +- (exu, exv) +- (eyu, eyv) to the box |u|<=hx, |v|<=hy [m]."""
    best = math.inf
    for corner in range(4):
        sx = 1.0 if corner == 0 or corner == 3 else -1.0
        sy = 1.0 if corner < 2 else -1.0
        du = abs(cu + sx * exu + sy * eyu) - hx
        dv = abs(cv + sx * exv + sy * eyv) - hy
        d = math.hypot(du if du > 0.0 else 0.0, dv if dv > 0.0 else 0.0)
        if d < best:
            best = d
    return best


@kernel
def pair_gap(ax: float, ay: float, ayaw: float, ahx: float, ahy: float,
             bx: float, by: float, byaw: float, bhx: float, bhy: float) -> float:
    """Smallest outline-to-outline distance of two boxes given as centre, yaw and half extents [m]; 0 on overlap.

    Touching counts as overlap. Each box is expressed in the other's frame once:
    overlap is the separating-axis test on the two boxes' four axes, and the gap
    of two disjoint rectangles is the smallest distance from a corner of one to
    the other (a convex-polygon distance is always reached at a vertex). Compiled.
    """
    ac, as_ = math.cos(ayaw), math.sin(ayaw)
    dx, dy = bx - ax, by - ay
    cu, cv = ac * dx + as_ * dy, -as_ * dx + ac * dy
    phi = byaw - ayaw
    c, s = math.cos(phi), math.sin(phi)
    ca, sa = abs(c), abs(s)
    du, dv = -(c * cu + s * cv), -(-s * cu + c * cv)
    if (abs(cu) <= ahx + bhx * ca + bhy * sa and abs(cv) <= ahy + bhx * sa + bhy * ca
            and abs(du) <= bhx + ahx * ca + ahy * sa and abs(dv) <= bhy + ahx * sa + ahy * ca):
        return 0.0  # no separating axis: the boxes overlap or touch
    return min(_corners_to_box(cu, cv, bhx * c, bhx * s, -bhy * s, bhy * c, ahx, ahy),
               _corners_to_box(du, dv, ahx * c, -ahx * s, ahy * s, ahy * c, bhx, bhy))


@kernel
def min_gap_kernel(x: float, y: float, yaw: float, ahx: float, ahy: float, xs: np.ndarray, ys: np.ndarray,
                   yaws: np.ndarray, lengths: np.ndarray, widths: np.ndarray) -> float:
    n = xs.shape[0]
    a_radius = math.hypot(ahx, ahy)
    lower = np.empty(n)
    first = 0
    for i in range(n):  # a lower bound of each gap (bounding circles)
        lower[i] = math.hypot(xs[i] - x, ys[i] - y) - 0.5 * math.hypot(lengths[i], widths[i]) - a_radius
        if lower[i] < lower[first]:
            first = i
    best = pair_gap(x, y, yaw, ahx, ahy, xs[first], ys[first], yaws[first], 0.5 * lengths[first], 0.5 * widths[first])
    for i in range(n):
        if i != first and lower[i] < best + 1e-9:  # slack for rounding in the bound
            g = pair_gap(x, y, yaw, ahx, ahy, xs[i], ys[i], yaws[i], 0.5 * lengths[i], 0.5 * widths[i])
            if g < best:
                best = g
    return best


def min_outline_gap(x_m: float, y_m: float, yaw_rad: float, length_m: float, width_m: float, others: Boxes) -> float:
    """Smallest outline-to-outline distance from the box at (x, y, yaw, length, width) to ``others`` [m].

    The smallest ``pair_gap`` to any of ``others`` (inf without others; 0 on
    overlap), but only boxes that can hold the minimum are measured exactly: the
    box with the smallest bounding-circle distance is measured first, and then
    only the boxes whose bounding-circle distance is below the smallest gap so far.
    One compiled call.
    """
    if len(others) == 0:
        return math.inf
    return float(min_gap_kernel(float(x_m), float(y_m), float(yaw_rad), 0.5 * length_m, 0.5 * width_m,
                                 others.x_m, others.y_m, others.yaw_rad, others.length_m, others.width_m))
