"""Oriented boxes in the plane: corners, exact overlap and outline-to-outline gaps.

A box is its centre (x, y) [m], yaw [rad, counter-clockwise from +x], length and
width [m]. Functions take arrays of boxes, shape (n,), and work without Python
loops over boxes.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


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
    def of(x_m, y_m, yaw_rad, length_m, width_m) -> "Boxes":
        arrays = [np.atleast_1d(np.asarray(a, dtype=float)) for a in (x_m, y_m, yaw_rad, length_m, width_m)]
        arrays = np.broadcast_arrays(*arrays)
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
    return np.einsum("nij,nkj->nki", rot, half) + centre


def _axes(corners: np.ndarray) -> np.ndarray:
    """The two edge normals of each box, shape (n, 2, 2)."""
    e = corners[:, [0, 1], :] - corners[:, [3, 0], :]
    return e / np.linalg.norm(e, axis=-1, keepdims=True)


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
    return ~separated.any(axis=1)


def _point_segment_distance(p: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Distance from points p to segments a-b, broadcasting over leading axes [m]."""
    ab = b - a
    denom = np.maximum(np.einsum("...d,...d->...", ab, ab), 1e-18)
    t = np.clip(np.einsum("...d,...d->...", p - a, ab) / denom, 0.0, 1.0)
    closest = a + t[..., None] * ab
    return np.linalg.norm(p - closest, axis=-1)


def outline_gaps(one: Boxes, others: Boxes) -> np.ndarray:
    """Smallest outline-to-outline distance from box ``one`` to each of ``others`` [m].

    Zero where the boxes overlap. Shape (n,).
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
