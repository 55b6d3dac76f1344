"""Making room in the simulation: which vehicles overlap a zone, and removing those that would keep the
ego or an obstacle from its spot (``Simulation`` inherits these; they run once per run, with plain getters)."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import numpy as np

from odgpf_sumo.core.geometry import Boxes, boxes_overlap, min_outline_gap
from odgpf_sumo.errors import ScenarioError
from odgpf_sumo.sumo import frames

if TYPE_CHECKING:
    from odgpf_sumo.sumo.simulation import LaneSpot


class Clearing:
    """``Simulation``'s methods that find and remove vehicles in the way (``self._conn``: its connection)."""

    _conn: Any = None
    """The libsumo module or a TraCI connection (neither has type information)."""

    def overlapping(self, zone: Boxes, keep: tuple[str, ...]) -> tuple[str, ...]:
        """The vehicles but ``keep`` whose box overlaps ``zone`` (one box), in sorted id order. Once per run:
        plain getters."""
        v = self._conn.vehicle
        ids = sorted(set(v.getIDList()) - set(keep))
        if not ids:
            return ()
        data = np.array([(*v.getPosition(i), v.getAngle(i), v.getLength(i), v.getWidth(i)) for i in ids])
        cx, cy, yaw = frames.sumo_to_pose(data[:, 0], data[:, 1], data[:, 2], data[:, 3])
        hit = boxes_overlap(zone, Boxes.of(cx, cy, yaw, data[:, 3], data[:, 4]))
        return tuple(i for i, h in zip(ids, hit) if h)

    def remove_overlapping(self, zone: Boxes, keep: tuple[str, ...]) -> tuple[str, ...]:
        """Remove every vehicle but ``keep`` whose box overlaps ``zone`` (one box); return their ids.

        Vehicles are examined in sorted id order, so the same state always loses the
        same vehicles.
        """
        v = self._conn.vehicle
        removed = self.overlapping(zone, keep)
        for i in removed:
            v.remove(i, self._conn.constants.REMOVE_VAPORIZED)
        return removed

    def remove_near(self, box: Boxes, clearance_m: float, keep: tuple[str, ...]) -> tuple[str, ...]:
        """Remove every vehicle but ``keep`` whose outline is within ``clearance_m`` of ``box``'s (one box) [m]."""
        v = self._conn.vehicle
        ids = sorted(set(v.getIDList()) - set(keep))
        removed = []
        x, y, yaw = float(box.x_m[0]), float(box.y_m[0]), float(box.yaw_rad[0])
        for i in ids:
            fx, fy = v.getPosition(i)
            cx, cy, cyaw = frames.sumo_to_pose(fx, fy, v.getAngle(i), v.getLength(i))
            other = Boxes.of(float(cx), float(cy), float(cyaw), v.getLength(i), v.getWidth(i))
            if min_outline_gap(x, y, yaw, float(box.length_m[0]), float(box.width_m[0]), other) <= clearance_m:
                removed.append(i)
        for i in removed:
            v.remove(i, self._conn.constants.REMOVE_VAPORIZED)
        return tuple(removed)

    def remove_passing(self, box: Boxes, speed_mps: float, horizon_s: float, step_s: float, clearance_m: float,
                       keep: tuple[str, ...]) -> tuple[str, ...]:
        """Remove every vehicle but ``keep`` whose outline comes within ``clearance_m`` of ``box``'s (one box)
        within ``horizon_s``, sampled every ``step_s``, both holding their headings and speeds (``box`` driving
        ``speed_mps`` along its yaw, each vehicle SUMO's speed along its angle); their ids, in sorted id order.
        Measured in ``box``'s moving frame: the vehicle's box at its relative displacement at each sample."""
        v = self._conn.vehicle
        x, y, yaw = float(box.x_m[0]), float(box.y_m[0]), float(box.yaw_rad[0])
        t = np.arange(0.0, horizon_s + 0.5 * step_s, step_s)
        own_vx, own_vy = speed_mps * np.cos(yaw), speed_mps * np.sin(yaw)
        removed = []
        for i in sorted(set(v.getIDList()) - set(keep)):
            fx, fy = v.getPosition(i)
            cx, cy, cyaw = frames.sumo_to_pose(fx, fy, v.getAngle(i), v.getLength(i))
            speed = v.getSpeed(i)
            rx, ry = speed * np.cos(cyaw) - own_vx, speed * np.sin(cyaw) - own_vy
            n = len(t)
            swept = Boxes(float(cx) + rx * t, float(cy) + ry * t, np.full(n, float(cyaw)), np.full(n, v.getLength(i)),
                          np.full(n, v.getWidth(i)))
            if min_outline_gap(x, y, yaw, float(box.length_m[0]), float(box.width_m[0]), swept) <= clearance_m:
                removed.append(i)
        for i in removed:
            v.remove(i, self._conn.constants.REMOVE_VAPORIZED)
        return tuple(removed)

    def clear_for_insertion(self, spot: LaneSpot, length_m: float, speed_mps: float, keep: tuple[str, ...],
                            margin_m: float = 1.0) -> tuple[str, ...]:
        """Remove the vehicles but ``keep`` on ``spot``'s lane that would make SUMO refuse to insert a car
        (``add_moving``'s: a copy of DEFAULT_VEHTYPE) ``length_m`` long there at ``speed_mps``; their ids.

        Removed are, in sorted id order: one whose extent along the lane overlaps the car's; a follower whose
        gap to the car's rear is below what it needs to follow it (SUMO's ``getSecureGap`` of the follower at
        its speed behind the car at ``speed_mps``, plus its minGap) plus ``margin_m``; a leader whose gap ahead
        of the car is below what the car needs behind it (``getSecureGap`` with the leader's car-following
        model, the car at ``speed_mps``) plus ``margin_m``. Once per run: plain getters."""
        v = self._conn.vehicle
        decel = self._conn.vehicletype.getDecel("DEFAULT_VEHTYPE")
        rear, front = spot.centre_pos_m - 0.5 * length_m, spot.centre_pos_m + 0.5 * length_m
        on_lane = self._conn.lane.getLastStepVehicleIDs(f"{spot.edge_id}_{spot.lane_index}")
        removed = []
        for i in sorted(set(on_lane) - set(keep)):
            head, speed = v.getLanePosition(i), v.getSpeed(i)
            tail = head - v.getLength(i)
            if head <= rear:
                blocks = rear - head < v.getSecureGap(i, speed, float(speed_mps), decel) + v.getMinGap(i) + margin_m
            elif tail >= front:
                blocks = tail - front < v.getSecureGap(i, float(speed_mps), speed, v.getDecel(i)) + margin_m
            else:
                blocks = True
            if blocks:
                removed.append(i)
        for i in removed:
            v.remove(i, self._conn.constants.REMOVE_VAPORIZED)
        return tuple(removed)

    def remove_pending(self, edge_id: str, keep: tuple[str, ...]) -> tuple[str, ...]:
        """Remove the vehicles but ``keep`` that wait to be inserted on ``edge_id`` (their route starts there);
        their ids. SUMO inserts an edge's waiting vehicles in order, so one that cannot go (a random trip's
        departure spot taken) holds back every later one on that edge, a scenario's obstacle too."""
        v = self._conn.vehicle
        removed = [i for i in sorted(set(self._conn.simulation.getPendingVehicles()) - set(keep))
                   if v.getRoute(i)[:1] == (edge_id,)]
        for i in removed:
            v.remove(i, self._conn.constants.REMOVE_VAPORIZED)
        return tuple(removed)

    def missing(self, ids: tuple[str, ...]) -> tuple[str, ...]:
        """Those of ``ids`` that are not (yet) in the simulation."""
        present = set(self._conn.vehicle.getIDList())
        return tuple(v for v in ids if v not in present)

    def check_inserted(self, ids: tuple[str, ...]) -> None:
        """Raise ScenarioError if SUMO could not insert one of ``ids`` (its spot was blocked)."""
        missing = self.missing(ids)
        if missing:
            raise ScenarioError(f"SUMO could not insert {', '.join(missing)} at the scenario's position")
