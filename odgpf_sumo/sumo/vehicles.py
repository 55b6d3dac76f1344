"""Adding the ego and the parked obstacle to SUMO, and moving the ego each step."""

from __future__ import annotations

import numpy as np

from .. import frames
from ..bicycle import BicycleState
from ..config import VehicleConfig
from ..errors import ScenarioError
from ..geometry import Boxes, boxes_overlap
from ..scenario import Placement
from .launch import KEEP_ROUTE_ANY_POSITION, STOP_ON_LANE

EGO_ID = "ego"
OBSTACLE_ID = "obstacle"
EGO_TYPE = "odgpf_ego"
OBSTACLE_TYPE = "odgpf_obstacle"
PARKED_DURATION_S = 1.0e7
"""The obstacle's stop lasts far longer than any run [s]."""


def add_vehicle_type(conn, type_id: str, vehicle: VehicleConfig, color: tuple[int, int, int, int]) -> None:
    """A passenger-car type with the configured body size and no minimum gap."""
    conn.vehicletype.copy("DEFAULT_VEHTYPE", type_id)
    conn.vehicletype.setLength(type_id, vehicle.length_m)
    conn.vehicletype.setWidth(type_id, vehicle.width_m)
    conn.vehicletype.setMinGap(type_id, 0.0)
    conn.vehicletype.setColor(type_id, color)


def add_obstacle(conn, placement: Placement, vehicle: VehicleConfig) -> None:
    """Park the obstacle on its lane with a plain lane stop, centre at ``obstacle_lane_pos_m``."""
    add_vehicle_type(conn, OBSTACLE_TYPE, vehicle, (200, 40, 40, 255))
    route_id = f"{OBSTACLE_ID}_route"
    conn.route.add(route_id, [placement.edge_id])
    front = placement.obstacle_lane_pos_m + 0.5 * vehicle.length_m
    conn.vehicle.add(OBSTACLE_ID, route_id, OBSTACLE_TYPE, depart="now", departLane=str(placement.lane_index),
                     departPos=repr(front), departSpeed="0")
    conn.vehicle.setStop(OBSTACLE_ID, placement.edge_id, pos=front, laneIndex=placement.lane_index,
                         duration=PARKED_DURATION_S, flags=STOP_ON_LANE)


def add_ego(conn, placement: Placement, vehicle: VehicleConfig) -> None:
    """Insert the ego on its lane with the placement's route; SUMO's own driver model is switched off for it."""
    add_vehicle_type(conn, EGO_TYPE, vehicle, (40, 120, 220, 255))
    route_id = f"{EGO_ID}_route"
    conn.route.add(route_id, placement.ego_route)
    front = placement.ego_start_lane_pos_m + 0.5 * vehicle.length_m
    # departSpeed 0: SUMO would refuse a fast insertion close behind the parked obstacle; moveToXY
    # sets the ego's pose from the first step on, and SUMO derives its speed from the displacement
    conn.vehicle.add(EGO_ID, route_id, EGO_TYPE, depart="now", departLane=str(placement.lane_index),
                     departPos=repr(front), departSpeed="0")
    conn.vehicle.setSpeedMode(EGO_ID, 0)
    conn.vehicle.setLaneChangeMode(EGO_ID, 0)


def remove_overlapping(conn, zone: Boxes, keep: tuple[str, ...]) -> tuple[str, ...]:
    """Remove every vehicle but ``keep`` whose box overlaps ``zone`` (one box); return their ids.

    Vehicles are examined in sorted id order, so the same state always loses the
    same vehicles. This runs once per run, so plain getters are fine here.
    """
    ids = sorted(set(conn.vehicle.getIDList()) - set(keep))
    if not ids:
        return ()
    data = np.array([(*conn.vehicle.getPosition(v), conn.vehicle.getAngle(v), conn.vehicle.getLength(v),
                      conn.vehicle.getWidth(v)) for v in ids])
    cx, cy, yaw = frames.sumo_to_pose(data[:, 0], data[:, 1], data[:, 2], data[:, 3])
    hit = boxes_overlap(zone, Boxes.of(cx, cy, yaw, data[:, 3], data[:, 4]))
    removed = tuple(v for v, h in zip(ids, hit) if h)
    for v in removed:
        conn.vehicle.remove(v, conn.constants.REMOVE_VAPORIZED)
    return removed


def check_inserted(conn, ids: tuple[str, ...]) -> None:
    """Raise if SUMO could not insert one of ``ids`` (its spot was blocked)."""
    present = set(conn.vehicle.getIDList())
    missing = [v for v in ids if v not in present]
    if missing:
        raise ScenarioError(f"SUMO could not insert {', '.join(missing)} at the scenario's position")


def move_ego(conn, state: BicycleState, vehicle: VehicleConfig) -> None:
    """Place the ego at ``state`` exactly; SUMO shows it there after the next step."""
    x, y, angle = frames.pose_to_sumo_scalar(state.x_m, state.y_m, state.yaw_rad, vehicle.length_m)
    conn.vehicle.moveToXY(EGO_ID, "", -1, x, y, angle, KEEP_ROUTE_ANY_POSITION)
