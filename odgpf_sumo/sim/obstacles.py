"""The scenario's obstacles on the road: where each stands (``place_obstacles``), how SUMO gets them
(``add_obstacles``) and the cut-ins while the ego drives (``CutIns``).

Same-direction obstacles stand at (distance_m, offset_m) in the path's frame, on whichever lane of
the stretch's edge holds that point, at their offset from that lane's centre; an oncoming one on the
lane of the opposite direction nearest to the path there. A moving obstacle is driven by SUMO at its
speed along its lane (SUMO's safe-speed and right-of-way rules stay on, lane changes off unless
``lane_change``) on a route straight on past the goal. SUMO's lane-based model keeps a lateral offset
set once with ``setLateralLanePosition``, also while driving and across lane changes (no sublane model
needed); a cut-in moves it across in steps of that offset and changes its lane where it crosses the
lane boundary.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from odgpf_sumo.config.obstacles import Direction, ObstacleConfig, Side
from odgpf_sumo.core.geometry import Boxes, boxes_overlap
from odgpf_sumo.core.path import StraightPath
from odgpf_sumo.core.road import Lane, RoadNetwork
from odgpf_sumo.core.road_area import RoadArea
from odgpf_sumo.core.world import cut_in_progress
from odgpf_sumo.errors import ScenarioError
from odgpf_sumo.sumo.simulation import OBSTACLE_ID, OBSTACLE_TYPE, LaneSpot

ON_ROAD_TOLERANCE_M = 0.05
"""An obstacle's outline may reach this far off the drivable area [m] (lane shapes are drawn to 1 cm)."""

ROUTE_BEYOND_M = 100.0
"""A moving obstacle's route goes straight on at least this far beyond where the run can take it [m]."""


def obstacle_id(index: int) -> str:
    """SUMO id of the scenario's obstacle ``index``: ``obstacle``, ``obstacle1``, ``obstacle2``, ...
    (a run tells obstacles from traffic by the placement's set of these ids, ``Placement.obstacle_ids``, never
    by the prefix: a route vehicle may be named ``obstacle_bus``)."""
    return OBSTACLE_ID if index == 0 else f"{OBSTACLE_ID}{index}"


@dataclass(frozen=True)
class PlacedObstacle:
    """One obstacle on the network (SUMO's x/y frame): its lane, its start and, for a cut-in, its target."""

    vehicle_id: str
    config: ObstacleConfig
    edge_id: str
    lane_index: int
    lane_pos_m: float
    """Its centre's position along its lane [m]."""
    lateral_m: float
    """Its centre left of its lane's centre, in its direction of travel (SUMO's lateral lane position) [m]."""
    x_m: float
    y_m: float
    yaw_rad: float
    length_m: float
    width_m: float
    route_edges: tuple[str, ...]
    cut_in_lane_index: int = -1
    """The lane a cut-in ends on (-1: none)."""
    cut_in_shift_m: float = 0.0
    """A cut-in's lateral move, left positive: from its start lane's centre to its target lane's [m]."""
    lane_width_m: float = 0.0
    """Width of a cut-in's start lane [m]."""

    @property
    def moving(self) -> bool:
        return self.config.speed_mps > 0.0

    @property
    def box(self) -> Boxes:
        return Boxes.of(self.x_m, self.y_m, self.yaw_rad, self.length_m, self.width_m)


def _project(lane: Lane, x: float, y: float) -> tuple[float, float, float, float, float]:
    """(position along the lane in SUMO's length [m], signed distance left of its centre line [m],
    heading there [rad], distance from the line's nearest point [m], shape scale)."""
    pts = lane.shape
    scale = lane.length_m / lane.shape_length_m if lane.shape_length_m > 0 else 1.0
    best, along = None, 0.0
    for (ax, ay), (bx, by) in zip(pts, pts[1:]):
        dx, dy = bx - ax, by - ay
        seg = math.hypot(dx, dy)
        if seg <= 1e-9:
            continue
        t = min(max(((x - ax) * dx + (y - ay) * dy) / (seg * seg), 0.0), 1.0)
        px, py = ax + t * dx, ay + t * dy
        d = math.hypot(x - px, y - py)
        if best is None or d < best[3] - 1e-9:
            lat = (dx * (y - ay) - dy * (x - ax)) / seg
            best = ((along + t * seg) * scale, lat, math.atan2(dy, dx), d, scale)
        along += seg
    if best is None:
        raise ScenarioError(f"lane {lane.lane_id} has no shape")
    return best


def _point(lane: Lane, pos_m: float, lateral_m: float) -> tuple[float, float, float]:
    """(x, y, heading) of the point ``lateral_m`` left of ``lane``'s centre at ``pos_m`` along it."""
    scale = lane.length_m / lane.shape_length_m if lane.shape_length_m > 0 else 1.0
    rest = pos_m / scale
    pts = lane.shape
    for (ax, ay), (bx, by) in zip(pts, pts[1:]):
        seg = math.hypot(bx - ax, by - ay)
        if seg <= 1e-9:
            continue
        if rest <= seg or (bx, by) == pts[-1]:
            h = math.atan2(by - ay, bx - ax)
            t = rest / seg
            return ax + t * (bx - ax) - math.sin(h) * lateral_m, ay + t * (by - ay) + math.cos(h) * lateral_m, h
        rest -= seg
    raise ScenarioError(f"lane {lane.lane_id} has no shape")  # pragma: no cover


def _nearest(lanes, x: float, y: float):
    """The lane whose centre line comes nearest (x, y), with its projection; None for no lane."""
    found = [(_project(lane, x, y), lane) for lane in lanes]
    return min(found, key=lambda f: (f[0][3], f[1].lane_id), default=None)


def place_obstacles(road: RoadNetwork, stretch, ego_start_m: float, path: StraightPath,
                    obstacles: tuple[ObstacleConfig, ...], body, max_time_s: float,
                    area: RoadArea | None = None) -> tuple[PlacedObstacle, ...]:
    """Every obstacle of the scenario on the road; ScenarioError when one does not fit.

    On the stretch's own lane an obstacle stands exactly ``distance_m`` along it from the ego's start
    (``scenario.Stretch``, as the single obstacle always did); elsewhere where its point projects."""
    edge_id = stretch.edge_id
    ref_offset = next((ob.offset_m for ob in obstacles if ob.direction is Direction.SAME), 0.0)
    edge_lanes = [lane for lane in road.drivable_lanes() if lane.edge_id == edge_id]
    c, s = math.cos(path.heading_rad), math.sin(path.heading_rad)
    placed = []
    for i, ob in enumerate(obstacles):
        length, width = ob.size(body)
        name = f"obstacle {i + 1} ({ob.distance_m:g} m ahead, {ob.offset_m:g} m left)"
        px, py = path.x0_m + c * ob.distance_m, path.y0_m + s * ob.distance_m
        shift, target_index, lane_width = 0.0, -1, 0.0
        if ob.direction is Direction.ONCOMING:
            opposite = [lane for lane in road.drivable_lanes()
                        if math.cos(_project(lane, px, py)[2] - path.heading_rad) < -0.9]
            near = _nearest(opposite, px, py)
            if near is None or near[0][3] > 20.0:
                raise ScenarioError(f"{name}: no lane of the opposite direction near the path")
            (pos, _, _, _, _), lane = near
            lateral = -ob.offset_m
        else:
            x, y = px - s * ob.offset_m, py + c * ob.offset_m
            near = _nearest(edge_lanes, x, y)
            if near is None:
                raise ScenarioError(f"{name}: edge {edge_id} has no lane for it")
            (pos, lateral, _, _, _), lane = near
            if lane.lane_id == stretch.lane_id:
                pos = ego_start_m + ob.distance_m
                lateral = ob.offset_m - ref_offset  # the path runs ref_offset right of this lane's centre
            if ob.cut_in_at_s is not None:
                target_index = lane.index
                step = 1 if (ob.cut_in_from is Side.LEFT) != road.lefthand else -1
                start = [ln for ln in edge_lanes if ln.index == lane.index + step]
                if not start:
                    raise ScenarioError(f"{name}: no lane on its {ob.cut_in_from.value} "
                                        f"to cut in from on edge {edge_id}")
                tx, ty, _ = _point(lane, pos, lateral)  # where it ends, ``lateral`` left of the target's centre
                pos = _project(start[0], tx, ty)[0]
                sx, sy, _ = _point(start[0], pos, lateral)  # where it starts: as far off its own lane's centre
                shift = (sx - tx) * math.sin(path.heading_rad) + (ty - sy) * math.cos(path.heading_rad)
                lane, lane_width = start[0], start[0].width_m
        if pos - 0.5 * length < 0.0 or pos + 0.5 * length > lane.length_m:
            raise ScenarioError(f"{name} does not fit on lane {lane.lane_id} ({lane.length_m:.1f} m long) at "
                                f"{pos:.1f} m along it")
        if lane.lane_id == stretch.lane_id and ob.cut_in_at_s is None:
            (x, y), heading = stretch.xy_at(pos, lateral), stretch.heading_rad
        else:
            x, y, heading = _point(lane, pos, lateral)
        if area is not None:
            check = area.check(x, y, heading, length, width)
            if check.off_road_m > ON_ROAD_TOLERANCE_M or check.wrong_way:
                raise ScenarioError(f"{name} does not fit the road: its outline reaches {check.off_road_m:.2f} m "
                                    f"off the drivable area" + (" and it stands against its lane" if check.wrong_way
                                                                else ""))
        reach = pos + ob.speed_mps * max_time_s + ROUTE_BEYOND_M
        route = road.straight_route(lane.edge_id, reach) if ob.speed_mps > 0 else (lane.edge_id,)
        placed.append(PlacedObstacle(obstacle_id(i), ob, lane.edge_id, lane.index, pos, lateral, x, y, heading,
                                     length, width, route, target_index, shift, lane_width))
    _check_apart(placed)
    return tuple(placed)


def _check_apart(placed: list[PlacedObstacle]) -> None:
    for i, a in enumerate(placed):
        for j in range(i + 1, len(placed)):
            if bool(boxes_overlap(a.box, placed[j].box)[0]):
                raise ScenarioError(f"obstacles {i + 1} and {j + 1} overlap where they start")


def check_clear_of(placed: tuple[PlacedObstacle, ...], ego: Boxes) -> None:
    """ScenarioError when an obstacle's box overlaps the ego's start box."""
    for i, ob in enumerate(placed):
        if bool(boxes_overlap(ego, ob.box)[0]):
            raise ScenarioError(f"obstacle {i + 1} overlaps the ego where it starts")


class _Body:
    """An obstacle's size, as Simulation's vehicle types take it."""

    def __init__(self, length_m: float, width_m: float) -> None:
        self.length_m, self.width_m = length_m, width_m


def waits_in_warm_up(ob: PlacedObstacle) -> bool:
    """Whether ``ob`` stands where it starts during a traffic warm-up: every obstacle but a moving oncoming one
    (not the first), which would block the opposite lane for the whole warm-up, so that its traffic queued
    behind it and followed it into the run as a platoon (on a road with one lane per direction it cannot
    pass). That one is inserted at the run's start instead (``start_moving``). The first obstacle always
    waits: the warm-up's look for traffic near the ego (sim.traffic) hangs on it."""
    return not (ob.moving and ob.config.direction is Direction.ONCOMING and ob.vehicle_id != OBSTACLE_ID)


def add_obstacles(sim, placed: tuple[PlacedObstacle, ...], body, *, moving: bool | None = None,
                  warm_up: bool = False, only: tuple[str, ...] | None = None) -> tuple[str, ...]:
    """Add the obstacles (``moving``: only the moving ones, or only the parked ones; None: all; ``only``: only
    these ids) to ``sim``; their ids. ``warm_up``: those that ``waits_in_warm_up``, the moving ones among them
    parked where they start (a traffic warm-up's stand-ins, which ``start_moving`` sets driving). The first
    parked one is added exactly as the paper's obstacle always was."""
    ids = []
    for i, ob in enumerate(placed):
        if moving is not None and ob.moving != moving:
            continue
        if (only is not None and ob.vehicle_id not in only) or (warm_up and not waits_in_warm_up(ob)):
            continue
        spot = LaneSpot(ob.edge_id, ob.lane_index, ob.lane_pos_m)
        same_body = (ob.length_m, ob.width_m) == (body.length_m, body.width_m)
        size = body if same_body else _Body(ob.length_m, ob.width_m)
        type_id = OBSTACLE_TYPE if i == 0 else f"{OBSTACLE_TYPE}{i}"
        if ob.moving and not warm_up:
            sim.add_moving(ob.vehicle_id, list(ob.route_edges), spot, size, ob.config.speed_mps,
                           ob.config.lane_change, type_id)
        else:
            sim.add_parked(ob.vehicle_id, spot, size, type_id)
        ids.append(ob.vehicle_id)
    return tuple(ids)


INSERT_CLEARANCE_M = 2.0
"""Traffic whose outline comes this close to a moving obstacle inserted at a run's start is removed first, on
any lane (sim.traffic's START_CLEARANCE_M for the ego) [m]."""


def start_moving(sim, placed: tuple[PlacedObstacle, ...], body) -> tuple[str, ...]:
    """After a warm-up, the moving obstacles start; the traffic vehicles removed for them (their ids).

    One that waited as a parked stand-in (``waits_in_warm_up``) drives on where it stands
    (``Simulation.resume_parked``: its stop ends, it takes its route, speed and lane-change mode): nothing is
    inserted, so the traffic queued behind or beside it stays, and SUMO cannot refuse it at its speed in a
    busy lane (which a removed stand-in and a newly inserted car risked). One that did not (an oncoming one)
    is inserted at its start as on an empty road, after the traffic that would keep SUMO from inserting it
    there at its speed is removed (``Simulation.clear_for_insertion``: on its lane, overlapping, or too
    close behind or ahead for the speeds), and the traffic within INSERT_CLEARANCE_M of its box."""
    keep = tuple(ob.vehicle_id for ob in placed)
    removed: tuple[str, ...] = ()
    late = []
    for ob in placed:
        if not ob.moving:
            continue
        if waits_in_warm_up(ob):
            sim.resume_parked(ob.vehicle_id, list(ob.route_edges), ob.config.speed_mps, ob.config.lane_change)
            continue
        removed += sim.clear_for_insertion(LaneSpot(ob.edge_id, ob.lane_index, ob.lane_pos_m), ob.length_m,
                                           ob.config.speed_mps, (*keep, *removed))
        removed += sim.remove_near(ob.box, INSERT_CLEARANCE_M, (*keep, *removed))
        late.append(ob.vehicle_id)
    if late:
        add_obstacles(sim, placed, body, only=tuple(late))
    return removed


def make_room(sim, placed: tuple[PlacedObstacle, ...], ids: tuple[str, ...]) -> tuple[str, ...]:
    """For each of the obstacles ``ids`` that SUMO has not inserted (a traffic vehicle stood on its spot as the
    warm-up began, e.g. a random trip departing there), remove what keeps it out (``clear_for_insertion`` as a
    parked car, and the vehicles waiting on its edge ahead of it); the ids removed (none when all are in).
    The obstacle, still waiting, goes in at the next step."""
    missing = set(sim.missing(ids))
    keep = tuple(ob.vehicle_id for ob in placed)
    removed: tuple[str, ...] = ()
    for ob in placed:
        if ob.vehicle_id in missing:
            removed += sim.clear_for_insertion(LaneSpot(ob.edge_id, ob.lane_index, ob.lane_pos_m), ob.length_m, 0.0,
                                               (*keep, *removed))
            removed += sim.remove_pending(ob.edge_id, (*keep, *removed))
    return removed


def clear_late_edges(sim, placed: tuple[PlacedObstacle, ...]) -> tuple[str, ...]:
    """At a warm-up's end, remove the traffic still waiting to be inserted on the edge of an obstacle that is
    inserted at the run's start (not ``waits_in_warm_up``); their ids. SUMO inserts an edge's waiting vehicles
    in order, so one whose departure spot is taken would hold that obstacle back at the start."""
    keep = tuple(ob.vehicle_id for ob in placed)
    removed: tuple[str, ...] = ()
    for ob in placed:
        if not waits_in_warm_up(ob):
            removed += sim.remove_pending(ob.edge_id, (*keep, *removed))
    return removed


def set_laterals(sim, placed: tuple[PlacedObstacle, ...], ids: tuple[str, ...]) -> None:
    """Give the inserted obstacles ``ids`` their lateral offsets (none for one on its lane's centre)."""
    for ob in placed:
        if ob.vehicle_id in ids and abs(ob.lateral_m) > 1e-9:
            sim.set_lateral(ob.vehicle_id, ob.lateral_m)


def _cut_in_window(ob: PlacedObstacle) -> tuple[float, float]:
    """(start, duration) [s] of the cut-in of ``ob``, an obstacle that cuts in (its ``cut_in_at_s`` is set)."""
    at_s = ob.config.cut_in_at_s
    if at_s is None:
        raise ValueError(f"{ob.vehicle_id} does not cut in")
    return at_s, ob.config.cut_in_duration_s


class CutIns:
    """The cut-ins of a run: each step, an obstacle whose ``cut_in_at_s`` has come moves across towards
    its target lane (a smooth, cosine-shaped lateral move over ``cut_in_duration_s``: core.world.cut_in_progress)
    and changes lane
    where it is nearer the target lane's centre than its own. Empty (and free) without cut-ins."""

    def __init__(self, placed: tuple[PlacedObstacle, ...]) -> None:
        self.todo = [ob for ob in placed if ob.cut_in_lane_index >= 0]
        self.changed: set[str] = set()

    def __bool__(self) -> bool:
        return bool(self.todo)

    def step(self, sim, t_s: float) -> None:
        for ob in self.todo:
            at_s, duration_s = _cut_in_window(ob)
            if t_s < at_s:
                continue
            # in the start lane's frame; the one cut-in law (the dry run's kinematic world moves by it too)
            across = ob.lateral_m + ob.cut_in_shift_m * cut_in_progress(t_s, at_s, duration_s)
            if ob.vehicle_id not in self.changed and abs(across - ob.cut_in_shift_m) < abs(across):
                self.changed.add(ob.vehicle_id)
                sim.set_lateral(ob.vehicle_id, across - ob.cut_in_shift_m, ob.cut_in_lane_index)
            elif ob.vehicle_id in self.changed:
                sim.set_lateral(ob.vehicle_id, across - ob.cut_in_shift_m)
            else:
                sim.set_lateral(ob.vehicle_id, across)
        self.todo = [ob for ob in self.todo if t_s < sum(_cut_in_window(ob))]  # before its start + duration
