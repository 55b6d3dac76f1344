"""Reading the ego's surroundings from SUMO with one context subscription per step."""

from __future__ import annotations

import numpy as np

from .. import frames
from ..geometry import Boxes


def _context_vars(tc) -> list[int]:
    return [tc.VAR_POSITION, tc.VAR_ANGLE, tc.VAR_LENGTH, tc.VAR_WIDTH]


def subscribe_surroundings(conn, ego_id: str, radius_m: float) -> None:
    """Subscribe to position, angle, length and width of every vehicle within ``radius_m`` of the ego.

    SUMO measures the radius from the ego's front bumper to the others' front
    bumpers, so callers pass the lidar range plus a margin of vehicle lengths.
    """
    tc = conn.constants
    conn.vehicle.subscribeContext(ego_id, tc.CMD_GET_VEHICLE_VARIABLE, float(radius_m), _context_vars(tc))
    # the ego's own pose, separately: SUMO leaves an ego that is off every lane out of its context results
    conn.vehicle.subscribe(ego_id, [tc.VAR_POSITION, tc.VAR_ANGLE, tc.VAR_LENGTH])


def read_surroundings(conn, ego_id: str) -> tuple[Boxes, tuple[float, float, float] | None]:
    """Boxes of every subscribed vehicle but the ego, and the ego's own pose as SUMO sees it.

    Poses are in the controller's convention (box centre, yaw in radians); the
    ego's pose is (x_m, y_m, yaw_rad), or None if SUMO does not report it.
    The others keep the subscription's order. All rows, the ego's last, are
    converted in one compiled call (``frames.sumo_rows_to_boxes``).
    """
    tc = conn.constants
    pos, ang, length, width = tc.VAR_POSITION, tc.VAR_ANGLE, tc.VAR_LENGTH, tc.VAR_WIDTH
    result = conn.vehicle.getContextSubscriptionResults(ego_id)
    rows = [(*v[pos], v[ang], v[length], v[width]) for vid, v in result.items() if vid != ego_id]
    n = len(rows)
    ego = conn.vehicle.getSubscriptionResults(ego_id)
    if ego:
        rows.append((*ego[pos], ego[ang], ego[length], 0.0))
    if not rows:
        return Boxes.empty(), None
    data = frames.sumo_rows_to_boxes(np.array(rows, dtype=float))
    boxes = Boxes(data[0, :n], data[1, :n], data[2, :n], data[3, :n], data[4, :n])
    ego_pose = (float(data[0, n]), float(data[1, n]), float(data[2, n])) if ego else None
    return boxes, ego_pose


def ego_in_sumo_collision(conn, ego_id: str) -> bool:
    """Whether SUMO reported a collision involving the ego in the last step."""
    return any(ego_id in (c.collider, c.victim) for c in conn.simulation.getCollisions())
