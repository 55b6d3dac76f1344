"""SUMO's conventions <-> the controller's: the only place that converts them.

SUMO reports a vehicle's position at the centre of its front bumper and its
angle in navigation degrees (0 = north, clockwise). The controller uses the
vehicle's centre and yaw in radians counter-clockwise from east (+x).
These functions work on floats and on numpy arrays alike.
"""

from __future__ import annotations

import math

import numpy as np

from odgpf_sumo.core.jit import kernel

Values = float | np.ndarray
"""A value or an array of values: the conversions below work on either, elementwise."""


def navi_deg_to_yaw_rad(angle_deg: Values) -> Values:
    """SUMO angle (navigation degrees) -> yaw [rad], counter-clockwise from +x, in (-pi, pi]."""
    yaw = np.deg2rad(90.0 - np.asarray(angle_deg, dtype=float))
    out: Values = -((-yaw + np.pi) % (2.0 * np.pi) - np.pi)
    return out


def yaw_rad_to_navi_deg(yaw_rad: Values) -> Values:
    """Yaw [rad] counter-clockwise from +x -> SUMO angle (navigation degrees) in [0, 360)."""
    out: Values = (90.0 - np.rad2deg(np.asarray(yaw_rad, dtype=float))) % 360.0
    return out


def front_to_centre(x_m: Values, y_m: Values, yaw_rad: Values, length_m: Values) -> tuple[Values, Values]:
    """Front-bumper position -> box centre [m], for a body of ``length_m`` along ``yaw_rad``."""
    half = 0.5 * np.asarray(length_m, dtype=float)
    return x_m - half * np.cos(yaw_rad), y_m - half * np.sin(yaw_rad)


def centre_to_front(x_m: Values, y_m: Values, yaw_rad: Values, length_m: Values) -> tuple[Values, Values]:
    """Box centre -> front-bumper position [m]."""
    half = 0.5 * np.asarray(length_m, dtype=float)
    return x_m + half * np.cos(yaw_rad), y_m + half * np.sin(yaw_rad)


def sumo_to_pose(x_m: Values, y_m: Values, angle_deg: Values, length_m: Values) -> tuple[Values, Values, Values]:
    """SUMO (front x, front y, navigation angle) -> controller (centre x, centre y, yaw rad)."""
    yaw = navi_deg_to_yaw_rad(angle_deg)
    cx, cy = front_to_centre(x_m, y_m, yaw, length_m)
    return cx, cy, yaw


def pose_to_sumo(x_m: Values, y_m: Values, yaw_rad: Values, length_m: Values) -> tuple[Values, Values, Values]:
    """Controller (centre x, centre y, yaw rad) -> SUMO (front x, front y, navigation angle)."""
    fx, fy = centre_to_front(x_m, y_m, yaw_rad, length_m)
    return fx, fy, yaw_rad_to_navi_deg(yaw_rad)


@kernel
def sumo_rows_to_boxes(rows: np.ndarray) -> np.ndarray:
    """Rows of SUMO (front x, front y, navigation angle, length, width, ...) -> (5, n) box arrays; columns
    past the fifth are ignored.

    The output rows are centre x [m], centre y [m], yaw [rad], length [m], width [m]:
    ``sumo_to_pose`` per row, compiled, for the context subscription's read-out.
    """
    n = rows.shape[0]
    out = np.empty((5, n))
    for i in range(n):
        yaw = np.deg2rad(90.0 - rows[i, 2])
        yaw = -((-yaw + np.pi) % (2.0 * np.pi) - np.pi)
        half = 0.5 * rows[i, 3]
        out[0, i] = rows[i, 0] - half * np.cos(yaw)
        out[1, i] = rows[i, 1] - half * np.sin(yaw)
        out[2, i] = yaw
        out[3, i] = rows[i, 3]
        out[4, i] = rows[i, 4]
    return out


def pose_to_sumo_scalar(x_m: float, y_m: float, yaw_rad: float, length_m: float) -> tuple[float, float, float]:
    """``pose_to_sumo`` for one pose in plain floats (the ego's per-step move; no numpy call)."""
    half = 0.5 * length_m
    return (x_m + half * math.cos(yaw_rad), y_m + half * math.sin(yaw_rad),
            (90.0 - math.degrees(yaw_rad)) % 360.0)
