"""Replaying an ego trajectory through SUMO with a chosen moveToXY matchThreshold, and comparing replays.

A trajectory is the exact list of ``moveToXY`` arguments (front-bumper x, y and
navigation angle) that an episode issued, one per SUMO step: either captured
from a real run by ``RecordingConnection`` or made up (``lateral_sweep``,
``lane_follow`` along ``turn_lanes`` / ``wander_lanes``). ``replay`` puts it into a fresh simulation that ``setup``
prepares exactly as the run did (load, traffic removed, obstacle, ego added),
calls ``moveToXY(..., keepRoute=2, matchThreshold)`` and one ``simulationStep``
per entry, and records after every step what SUMO made of the ego and of every
other vehicle (``observe``). ``first_difference`` compares two such records
exactly, float for float.

Used by benchmarks/match_threshold.py.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass
from typing import Callable, Sequence

import numpy as np

from odgpf_sumo.sumo import frames
from odgpf_sumo.sumo import vehicles, world
from odgpf_sumo.sumo.launch import KEEP_ROUTE_ANY_POSITION

SUMO_DEFAULT_THRESHOLD_M = 100.0
"""libsumo's default matchThreshold of vehicle.moveToXY [m]."""

EGO_FIELDS = ("lane_id", "lane_pos_m", "lateral_lane_pos_m", "x_m", "y_m", "angle_deg", "speed_mps", "route_index")
"""What ``observe`` records of the ego after each step (SUMO's getters, in this order)."""

Move = tuple[float, float, float]
"""One moveToXY call: front-bumper x [m], y [m], navigation angle [deg]."""


@dataclass(frozen=True)
class Observation:
    """SUMO's view after one step: the ego's fields (EGO_FIELDS), every other vehicle, collisions."""

    ego: tuple
    ids: tuple[str, ...]
    """Every vehicle in the network but the ego, sorted."""
    lanes: tuple[str, ...]
    """Their lane ids, in ``ids`` order."""
    others: np.ndarray
    """(len(ids), 3): x [m], y [m], speed [m/s] (front bumper, SUMO's frame)."""
    collisions: tuple[tuple[str, str], ...]


def observe(conn) -> Observation:
    """Read the ego's EGO_FIELDS and every other vehicle's position, speed and lane (plain getters)."""
    v = conn.vehicle
    ego_id = vehicles.EGO_ID
    x, y = v.getPosition(ego_id)
    ego = (v.getLaneID(ego_id), v.getLanePosition(ego_id), v.getLateralLanePosition(ego_id), x, y,
           v.getAngle(ego_id), v.getSpeed(ego_id), v.getRouteIndex(ego_id))
    ids = tuple(sorted(i for i in v.getIDList() if i != ego_id))
    others = np.array([(*v.getPosition(i), v.getSpeed(i)) for i in ids], dtype=float).reshape(-1, 3)
    lanes = tuple(v.getLaneID(i) for i in ids)
    collisions = tuple(sorted((c.collider, c.victim) for c in conn.simulation.getCollisions()))
    return Observation(ego, ids, lanes, others, collisions)


def first_difference(base: Sequence[Observation], other: Sequence[Observation]) -> dict | None:
    """The first step at which ``other`` differs from ``base`` in any recorded value, or None.

    Floats are compared exactly. The answer names the step (0 = after the first
    moveToXY's step), what differed and both values.
    """
    for k, (a, b) in enumerate(zip(base, other)):
        for name, va, vb in zip(EGO_FIELDS, a.ego, b.ego):
            if va != vb:
                return {"step": k, "what": f"ego.{name}", "base": va, "value": vb}
        if a.ids != b.ids:
            return {"step": k, "what": "traffic.ids", "base": sorted(set(a.ids) - set(b.ids))[:5],
                    "value": sorted(set(b.ids) - set(a.ids))[:5]}
        for i, (la, lb) in enumerate(zip(a.lanes, b.lanes)):
            if la != lb:
                return {"step": k, "what": f"traffic.{a.ids[i]}.lane_id", "base": la, "value": lb}
        if not np.array_equal(a.others, b.others):
            i, j = map(int, np.argwhere(a.others != b.others)[0])
            return {"step": k, "what": f"traffic.{a.ids[i]}.{('x_m', 'y_m', 'speed_mps')[j]}",
                    "base": float(a.others[i, j]), "value": float(b.others[i, j])}
        if a.collisions != b.collisions:
            return {"step": k, "what": "collisions", "base": a.collisions, "value": b.collisions}
    if len(base) != len(other):
        return {"step": min(len(base), len(other)), "what": "steps", "base": len(base), "value": len(other)}
    return None


class RecordingConnection:
    """The libsumo module as ``run_episode`` uses it, keeping every moveToXY's (x, y, angle) and,
    after every step, an ``observe`` of SUMO's state (so that a replay can be checked against the run)."""

    def __init__(self, conn) -> None:
        self._conn = conn
        self.moves: list[Move] = []
        self.observations: list[Observation] = []
        self.vehicle = _RecordingVehicle(conn.vehicle, self.moves)
        self.simulation = conn.simulation
        self.constants = conn.constants

    def simulationStep(self, *args) -> None:  # noqa: N802 - libsumo's name
        self._conn.simulationStep(*args)
        self.observations.append(observe(self._conn))

    def __getattr__(self, name):  # route, vehicletype, ... as they are
        return getattr(self._conn, name)


class _RecordingVehicle:
    def __init__(self, vehicle, moves: list[Move]) -> None:
        self._vehicle = vehicle
        self._moves = moves

    def moveToXY(self, veh_id, edge_id, lane, x, y, angle, keep_route, *rest):  # noqa: N802 - libsumo's name
        if veh_id != vehicles.EGO_ID or keep_route != KEEP_ROUTE_ANY_POSITION or rest or edge_id != "" or lane != -1:
            raise RuntimeError("unexpected moveToXY call: the replay assumes the episode's own call")
        self._moves.append((x, y, angle))
        self._vehicle.moveToXY(veh_id, edge_id, lane, x, y, angle, keep_route)

    def __getattr__(self, name):
        return getattr(self._vehicle, name)


@dataclass(frozen=True)
class Replay:
    observations: tuple[Observation, ...]
    move_ns: np.ndarray
    """Time of each moveToXY call alone [ns]."""

    @property
    def move_median_us(self) -> float:
        return float(np.median(self.move_ns)) / 1e3


def replay(setup: Callable[[], object], moves: Sequence[Move], threshold_m: float, subscribe_radius_m: float) -> Replay:
    """``moves`` through the simulation ``setup()`` returns (ego added, not yet moved), with ``threshold_m``.

    Like ``episode.place_ego``, the ego's subscriptions start after the first
    step (they do not change SUMO's dynamics, but the replay repeats the run's calls).
    """
    conn = setup()
    move = conn.vehicle.moveToXY
    ego, keep = vehicles.EGO_ID, KEEP_ROUTE_ANY_POSITION
    observations, move_ns = [], np.empty(len(moves), dtype=np.int64)
    for k, (x, y, angle) in enumerate(moves):
        if k == 1:
            world.subscribe_surroundings(conn, ego, subscribe_radius_m)
        t = time.perf_counter_ns()
        move(ego, "", -1, x, y, angle, keep, threshold_m)
        move_ns[k] = time.perf_counter_ns() - t
        conn.simulationStep()
        observations.append(observe(conn))
    return Replay(tuple(observations), move_ns)


def moves_from_poses(x_m, y_m, yaw_rad, length_m: float) -> list[Move]:
    """Centre poses -> moveToXY arguments, with the package's own conversion (frames.pose_to_sumo)."""
    fx, fy, angle = frames.pose_to_sumo(np.asarray(x_m, float), np.asarray(y_m, float), np.asarray(yaw_rad, float),
                                        length_m)
    return [(float(a), float(b), float(c)) for a, b, c in zip(fx, fy, angle)]


def polyline_poses(points: np.ndarray, step_m: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Points every ``step_m`` along a polyline (k, 2), each with the heading of its segment [rad]."""
    seg = np.diff(points, axis=0)
    seg_len = np.hypot(seg[:, 0], seg[:, 1])
    keep = seg_len > 1e-9
    seg, seg_len, starts = seg[keep], seg_len[keep], points[:-1][keep]
    cum = np.concatenate(([0.0], np.cumsum(seg_len)))
    s = np.arange(0.0, cum[-1], step_m)
    i = np.clip(np.searchsorted(cum, s, side="right") - 1, 0, len(seg) - 1)
    f = (s - cum[i]) / seg_len[i]
    xy = starts[i] + f[:, None] * seg[i]
    return xy[:, 0], xy[:, 1], np.arctan2(seg[i, 1], seg[i, 0])


def lateral_sweep(start_xy: tuple[float, float], heading_rad: float, offsets_m: Sequence[float], slope: float,
                  step_m: float, crab: bool) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Centre poses that drift sideways from ``start_xy`` through the lateral ``offsets_m`` in turn
    (left of ``heading_rad``), ``slope`` metres sideways per metre ahead, ``step_m`` apart along the
    motion. ``crab``: the body keeps ``heading_rad``; otherwise it points where it moves."""
    c, s = math.cos(heading_rad), math.sin(heading_rad)
    ahead, side = [0.0], [float(offsets_m[0])]
    for target in offsets_m[1:]:
        ahead.append(ahead[-1] + abs(target - side[-1]) / slope)
        side.append(float(target))
    ahead, side = np.array(ahead), np.array(side)
    pts = np.column_stack((start_xy[0] + c * ahead - s * side, start_xy[1] + s * ahead + c * side))
    x, y, yaw = polyline_poses(pts, step_m)
    if crab:
        yaw = np.full_like(yaw, heading_rad)
    return x, y, yaw


def lane_follow(net, lane_ids: Sequence[str], start_m: float, length_m: float, step_m: float):
    """Centre poses along the centre lines of consecutive lanes (sumolib shapes, internal lanes included),
    from ``start_m`` along the first for ``length_m`` metres, ``step_m`` apart."""
    pts = []
    for lid in lane_ids:
        shape = np.array(net.getLane(lid).getShape(), dtype=float)
        pts.extend(shape if not pts else shape[1:] if np.allclose(shape[0], pts[-1]) else shape)
    x, y, yaw = polyline_poses(np.array(pts), step_m)
    s = np.arange(len(x)) * step_m
    keep = (s >= start_m) & (s <= start_m + length_m)
    return x[keep], y[keep], yaw[keep]


def turn_lanes(net, from_lane_id: str, direction: str, to_lane_id: str = "") -> list[str]:
    """``from_lane_id``, the internal lanes of its connection in ``direction`` (sumolib: 'r', 'l', 's';
    to ``to_lane_id`` if given) and the lane it leads to; ``net`` must be read with internal lanes."""
    lane = net.getLane(from_lane_id)
    (conn,) = [c for c in lane.getOutgoing() if c.getDirection() == direction
               and to_lane_id in ("", c.getToLane().getID())]
    ids = [from_lane_id]
    via = conn.getViaLaneID()
    while via:
        ids.append(via)
        (nxt,) = net.getLane(via).getOutgoing()
        via = nxt.getViaLaneID()
    return ids + [conn.getToLane().getID()]


def wander_lanes(net, first_lane_id: str, length_m: float) -> list[str]:
    """Lanes from ``first_lane_id`` on, through junctions (internal lanes included), for ``length_m``:
    at each lane a connection onto an edge not visited yet, preferring one that does not lead into a
    dead end, then single-lane edges (where SUMO has the fewest candidates), then turns, then the lowest id."""
    ids, seen, total = [first_lane_id], {net.getLane(first_lane_id).getEdge().getID()}, 0.0
    lane = net.getLane(first_lane_id)
    while total < length_m:
        cons = [c for c in lane.getOutgoing() if c.getToLane().getEdge().getID() not in seen
                and c.getToLane().allows("passenger")]
        if not cons:
            break
        cons.sort(key=lambda c: (not c.getToLane().getOutgoing(), len(c.getToLane().getEdge().getLanes()) > 1,
                                 c.getDirection() not in "lr", c.getToLane().getID()))
        chain = turn_lanes(net, lane.getID(), cons[0].getDirection(), cons[0].getToLane().getID())
        ids.extend(chain[1:])
        lane = net.getLane(chain[-1])
        seen.add(lane.getEdge().getID())
        total += sum(net.getLane(i).getLength() for i in chain[1:])
    return ids
