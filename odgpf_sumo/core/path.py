"""The straight reference path from the ego's start to its goal."""

from __future__ import annotations

import math
from dataclasses import dataclass


@dataclass(frozen=True)
class StraightPath:
    """A straight line from (x0, y0) along ``heading_rad`` for ``length_m`` metres."""

    x0_m: float
    y0_m: float
    heading_rad: float
    length_m: float

    def to_path_frame(self, x_m: float, y_m: float) -> tuple[float, float]:
        """(s, e): distance along the path and offset to its left [m]."""
        c, s = math.cos(self.heading_rad), math.sin(self.heading_rad)
        dx, dy = x_m - self.x0_m, y_m - self.y0_m
        return c * dx + s * dy, -s * dx + c * dy

    def point_at(self, s_m: float, offset_m: float = 0.0) -> tuple[float, float]:
        """The point ``s_m`` along the path and ``offset_m`` to its left [m]."""
        c, s = math.cos(self.heading_rad), math.sin(self.heading_rad)
        return self.x0_m + c * s_m - s * offset_m, self.y0_m + s * s_m + c * offset_m

    @property
    def goal_xy(self) -> tuple[float, float]:
        return self.point_at(self.length_m)
