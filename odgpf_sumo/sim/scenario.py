"""Where the scenario sits: its straight stretch of lane, the ego's path and the parked obstacle.

``place_scenario`` puts the scenario on the configured lane, or searches the
road model for the longest straight stretch where it fits.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Sequence

from odgpf_sumo.config import Config, ScenarioConfig, VehicleConfig
from odgpf_sumo.config.obstacles import Direction, ObstacleConfig
from odgpf_sumo.core.geometry import Boxes
from odgpf_sumo.core.path import StraightPath
from odgpf_sumo.core.road import Lane, RoadNetwork
from odgpf_sumo.core.road_area import RoadArea, lateral_room
from odgpf_sumo.errors import ScenarioError
from odgpf_sumo.sim.manoeuvre import Manoeuvre, manoeuvre
from odgpf_sumo.sim.obstacles import check_clear_of, place_obstacles

STRAIGHT_TOLERANCE_M = 0.05
"""A stretch of lane counts as straight while its shape stays within this of its chord [m]."""

END_MARGIN_M = 2.0
"""Clearance kept between the scenario and either end of its straight stretch [m]."""

ROUTE_BEYOND_GOAL_M = 100.0
"""The ego's SUMO route goes straight on at least this far beyond the goal [m]."""

ROAD_AREA_MARGIN_M = 40.0
"""The road model checked every step reaches this far beyond the path in every direction [m]."""


@dataclass(frozen=True)
class Placement:
    """The scenario placed on a network lane (all in SUMO's x/y frame, metres): the ego starts at the start of
    ``path``, which runs parallel to the lane; ``obstacles`` stand where ``sim.obstacles.place_obstacles`` put them.
    """

    lane_id: str
    edge_id: str
    lane_index: int
    ego_start_lane_pos_m: float
    path: StraightPath
    auto_chosen: bool
    route_edges: tuple[str, ...] = ()
    """The ego's SUMO route: its edge, then straight on beyond the goal, so that
    SUMO traffic sees it approach junctions. Empty means just ``edge_id``."""
    lane_width_m: float = math.inf
    """Width of the obstacle's lane [m]: the goal counts as reached only within this of the path."""
    road_area: RoadArea | None = None
    """The lanes and junctions around the path, for the per-step road checks (None: not checked)."""
    fit: "Fit | None" = None
    """How the stretch holds the manoeuvre (None: not judged)."""
    obstacles: tuple = ()
    """Every obstacle of the scenario on the road (sim.obstacles.PlacedObstacle), at least one once placed (the
    first is the reference obstacle, ``reference_obstacle``); empty only while the stretch is being chosen."""
    note: str = ""
    """Why the placement is not the configured one ('' when it is, or none was configured)."""

    @property
    def obstacle_ids(self) -> tuple[str, ...]:
        """SUMO ids of the scenario's obstacles: every other vehicle is traffic (the roles come from this set)."""
        return tuple(ob.vehicle_id for ob in self.obstacles)

    @property
    def fit_warning(self) -> str:
        """One line saying why the stretch cannot hold the manoeuvre ('' when it can or was not judged)."""
        if self.fit is None or self.fit.fits:
            return self.note
        either = (" passing on either side (the obstacles are mirror images about the path: the traffic decides "
                  "the side)") if self.fit.either_side else ""
        return (f"{self.note}; " if self.note else "") + (
            f"lane {self.lane_id} cannot hold the manoeuvre{either} ({self.fit.describe()}); the run will likely "
            f"leave the road (see left_road)")

    @property
    def ego_route(self) -> list[str]:
        """The ego's route as SUMO edge ids."""
        return list(self.route_edges) if self.route_edges else [self.edge_id]

    def describe(self) -> str:
        return (
            f"lane {self.lane_id}, ego centre at {self.ego_start_lane_pos_m:.1f} m along it, "
            f"heading {math.degrees(self.path.heading_rad):.1f} deg (counter-clockwise from east)"
        )


@dataclass(frozen=True)
class Stretch:
    """A straight part of a lane: from ``start_m`` to ``end_m`` along it."""

    lane_id: str
    edge_id: str
    lane_index: int
    lanes_on_edge: int
    start_m: float
    end_m: float
    x0_m: float
    y0_m: float
    heading_rad: float
    scale: float = 1.0
    """Lane length per metre of drawn shape (SUMO positions follow the lane length)."""

    @property
    def length_m(self) -> float:
        return self.end_m - self.start_m

    def xy_at(self, lane_pos_m: float, left_m: float = 0.0) -> tuple[float, float]:
        c, s = math.cos(self.heading_rad), math.sin(self.heading_rad)
        d = (lane_pos_m - self.start_m) / self.scale
        return self.x0_m + c * d - s * left_m, self.y0_m + s * d + c * left_m


def lane_stretches(lane: Lane) -> list[Stretch]:
    """The straight stretches of ``lane``, in its direction of travel.

    A stretch runs from one vertex of the lane's shape as far as every vertex in
    between stays within STRAIGHT_TOLERANCE_M of the chord from its first to its
    last vertex; the next stretch starts where it ends. Its heading is the chord's,
    so an obstacle put on the stretch stands where it was asked to within that tolerance.
    """
    pts = [p for i, p in enumerate(lane.shape) if i == 0 or math.dist(p, lane.shape[i - 1]) > 1e-9]
    # sumolib lane lengths follow the drawn shape; positions along the lane are scaled to it
    shape_len = lane.shape_length_m
    scale = lane.length_m / shape_len if shape_len > 0 else 1.0
    along = [0.0]
    for a, b in zip(pts, pts[1:]):
        along.append(along[-1] + math.dist(a, b) * scale)
    out: list[Stretch] = []
    first = 0
    while first < len(pts) - 1:
        last = first + 1
        while last + 1 < len(pts) and _within_chord(pts[first:last + 2]):
            last += 1
        (x0, y0), (x1, y1) = pts[first], pts[last]
        chord = math.hypot(x1 - x0, y1 - y0)
        out.append(Stretch(lane.lane_id, lane.edge_id, lane.index, lane.lanes_on_edge, along[first], along[last],
                           x0, y0, math.atan2(y1 - y0, x1 - x0),
                           (along[last] - along[first]) / chord if chord > 0 else scale))
        first = last
    return out


def _within_chord(points) -> bool:
    """Whether every point lies within STRAIGHT_TOLERANCE_M of the chord from the first to the last."""
    (x0, y0), (x1, y1) = points[0], points[-1]
    chord = math.hypot(x1 - x0, y1 - y0)
    if chord <= 1e-9:
        return False
    return all(abs((x1 - x0) * (y - y0) - (y1 - y0) * (x - x0)) / chord <= STRAIGHT_TOLERANCE_M
               for x, y in points[1:-1])


def _required_span(scenario: ScenarioConfig, vehicle: VehicleConfig) -> tuple[float, float]:
    """How far the scenario reaches behind and ahead of the ego's start centre [m]."""
    behind = 0.5 * vehicle.length_m + END_MARGIN_M
    farthest = max(ob.distance_m for ob in scenario.obstacles)
    ahead = max(scenario.goal_distance_m, farthest) + 0.5 * vehicle.length_m + END_MARGIN_M
    return behind, ahead


ROOM_STATION_M = 10.0
"""The room on the carriageway is measured every this far along the scenario's span [m]."""


@dataclass(frozen=True)
class Fit:
    """How a stretch holds the manoeuvre: the room on same-direction passenger lanes beside the obstacle's
    lane centre over the scenario's span, and what is missing of what the manoeuvre needs [m]."""

    left_room_m: float
    right_room_m: float
    lacks_left_m: float = 0.0
    lacks_right_m: float = 0.0
    either_side: bool = False
    """Whether the need holds the pass on either side (``Manoeuvre.either_side``)."""

    @property
    def fits(self) -> bool:
        return self.lacks_left_m <= 0.0 and self.lacks_right_m <= 0.0

    @property
    def shortfall_m(self) -> float:
        return max(self.lacks_left_m, self.lacks_right_m)

    def describe(self) -> str:
        lacks = [f"{m:.1f} m on the {side}" for side, m in (("left", self.lacks_left_m),
                                                            ("right", self.lacks_right_m)) if m > 0]
        room = f"room {self.left_room_m:.1f} m left, {self.right_room_m:.1f} m right of the obstacle's lane centre"
        return room + (f", lacks {' and '.join(lacks)}" if lacks else "")


def stretch_fit(area: RoadArea, stretch: Stretch, ego_start_m: float, behind_m: float, ahead_m: float,
                need: Manoeuvre | None) -> Fit:
    """The room beside ``stretch`` from ``behind_m`` before to ``ahead_m`` after ``ego_start_m`` [m]."""
    s0, s1 = ego_start_m - behind_m, ego_start_m + ahead_m
    n = max(1, int(math.ceil((s1 - s0) / ROOM_STATION_M)))
    mid_x, mid_y = stretch.xy_at(0.5 * (s0 + s1))
    near = area.near(mid_x, mid_y, 0.5 * (s1 - s0) / stretch.scale + ROAD_AREA_MARGIN_M)
    near = near.carriageway(stretch.heading_rad)
    left = right = math.inf
    for i in range(n + 1):
        x, y = stretch.xy_at(s0 + (s1 - s0) * i / n)
        l_room, r_room = lateral_room(near, x, y, stretch.heading_rad)
        left, right = min(left, l_room), min(right, r_room)
    lacks = need.lacks(left, right) if need is not None else (0.0, 0.0)
    return Fit(left, right, *lacks, either_side=need is not None and need.either_side)


def _placement(stretch: Stretch, ego_start: float, scenario: ScenarioConfig, auto: bool,
               fit: Fit | None = None) -> Placement:
    ref = reference_obstacle(scenario)
    path_x0, path_y0 = stretch.xy_at(ego_start, -ref.offset_m)
    path = StraightPath(path_x0, path_y0, stretch.heading_rad, scenario.goal_distance_m)
    return Placement(
        lane_id=stretch.lane_id,
        edge_id=stretch.edge_id,
        lane_index=stretch.lane_index,
        ego_start_lane_pos_m=ego_start,
        path=path,
        auto_chosen=auto,
        fit=fit,
    )


def reference_obstacle(scenario: ScenarioConfig) -> ObstacleConfig:
    """The obstacle on the placement lane's centre: the first of the ego's direction (its ``offset_m`` sets
    the path's offset from that centre; without one, the path runs on it)."""
    same = [ob for ob in scenario.obstacles if ob.direction is Direction.SAME]
    return same[0] if same else ObstacleConfig(distance_m=scenario.obstacles[0].distance_m)


def place_scenario(road: RoadNetwork, scenario: ScenarioConfig, vehicle: VehicleConfig,
                   need: Manoeuvre | None = None, *, require_fit: bool = False,
                   preferred_edges: frozenset[str] = frozenset()) -> Placement:
    """Put the scenario on the configured lane, or on the best straight stretch where it fits.

    Stretches that are long enough are ranked: first those with room for ``need`` (the manoeuvre's
    width on each side, from ``manoeuvre.manoeuvre``) on same-direction passenger lanes, then, with
    a demand, those on ``preferred_edges``, then the longest. Where none has the room, the one that
    lacks least is taken and the placement's ``fit`` says what it lacks; ``require_fit`` refuses
    instead (ScenarioError naming the best candidates)."""
    behind, ahead = _required_span(scenario, vehicle)
    area = RoadArea.of(road)
    if scenario.lane:
        lane = road.lane(scenario.lane)
        if lane is None:
            raise ScenarioError(f"the network has no lane {scenario.lane!r}")
        if lane.internal or not lane.allows_passenger:
            raise ScenarioError(f"lane {scenario.lane} " + ("is inside a junction" if lane.internal else
                                "does not allow passenger cars (a sidewalk, bike, bus or rail lane)")
                                + ": the obstacle and the ego need a drivable lane")
        stretches = lane_stretches(lane)
        if scenario.ego_start_m >= 0:
            for st in stretches:
                if st.start_m <= scenario.ego_start_m <= st.end_m:
                    if scenario.ego_start_m - behind >= st.start_m and scenario.ego_start_m + ahead <= st.end_m:
                        fit = stretch_fit(area, st, scenario.ego_start_m, behind, ahead, need)
                        _refuse_unfit(require_fit, [(st, fit)])
                        return _with_route(road, _placement(st, scenario.ego_start_m, scenario, auto=False, fit=fit),
                                           scenario, vehicle, st)
                    raise ScenarioError(
                        f"the scenario does not fit lane {scenario.lane}: it needs {behind:.1f} m behind and "
                        f"{ahead:.1f} m ahead of {scenario.ego_start_m:.1f} m on one straight stretch, which runs "
                        f"from {st.start_m:.1f} to {st.end_m:.1f} m"
                    )
            raise ScenarioError(f"ego_start_m {scenario.ego_start_m:.1f} m is beyond the end of lane {scenario.lane}")
    else:
        stretches = [st for lane in road.drivable_lanes() for st in lane_stretches(lane)]
    need_m = behind + ahead
    fitting = [st for st in stretches if st.length_m >= need_m]
    if not fitting:
        longest = max((st.length_m for st in stretches), default=0.0)
        raise ScenarioError(
            f"the scenario does not fit the network: it needs {need_m:.1f} m of straight lane, "
            f"the longest straight stretch is {longest:.1f} m"
        )

    def ego_start(st: Stretch) -> float:
        return scenario.ego_start_m if scenario.ego_start_m >= 0 else st.start_m + behind + 0.5 * (st.length_m - need_m)

    rated = [(st, stretch_fit(area, st, ego_start(st), behind, ahead, need)) for st in fitting
             if st.start_m + behind <= ego_start(st) <= st.end_m - ahead]
    if not rated:
        raise ScenarioError(f"the scenario does not fit any lane at ego_start_m {scenario.ego_start_m:.1f} m")
    rated.sort(key=lambda sf: (not sf[1].fits, round(sf[1].shortfall_m, 2), sf[0].edge_id not in preferred_edges,
                               -round(sf[0].length_m, 3), sf[0].lane_id, sf[0].start_m))
    _refuse_unfit(require_fit, rated)
    first_error = None
    for best, fit in rated:  # the best stretch on which every obstacle fits
        try:
            return _with_route(road, _placement(best, ego_start(best), scenario, auto=not scenario.lane, fit=fit),
                               scenario, vehicle, best)
        except ScenarioError as exc:
            first_error = first_error or exc
            if scenario.lane:
                break
    raise ScenarioError(f"the obstacles do not fit on any straight stretch; on the best: {first_error}")


def place_for(road: RoadNetwork, config: Config, functions: Sequence, route_files: Sequence[Path] = (),
              *, fallback: bool = False) -> Placement:
    """``place_scenario`` with the room that ``functions``' manoeuvre needs (a dry run in the pure core),
    ``scenario.require_fit``, and a preference for the edges that the demand in ``route_files`` uses.
    With ``fallback``, a configured lane and start that cannot hold the scenario give way to automatic
    placement, and the placement's ``note`` says so (a catalogue scenario on a network's scenario.toml)."""
    need = manoeuvre(functions, config, either_side=config.traffic.enabled)
    edges = demand_edges(route_files)
    auto = replace(config.scenario, lane="", ego_start_m=-1.0)
    try:
        placed = place_scenario(road, config.scenario, config.vehicle, need, require_fit=config.scenario.require_fit,
                                preferred_edges=edges)
    except ScenarioError as exc:
        if not (fallback and config.scenario.lane):
            raise
        placed = place_scenario(road, auto, config.vehicle, need, require_fit=config.scenario.require_fit,
                                preferred_edges=edges)
        return replace(placed, note=f"the scenario does not fit lane {config.scenario.lane} ({exc}); "
                                    f"placed automatically on {placed.lane_id}")
    if fallback and config.scenario.lane and placed.fit is not None and not placed.fit.fits:
        # the folder's lane holds the scenario but not its manoeuvre (e.g. a catalogue scenario that passes
        # on the other side): a stretch with the room, where there is one, or that lacks less of it
        other = place_scenario(road, auto, config.vehicle, need, require_fit=False, preferred_edges=edges)
        if other.fit is not None and (other.fit.fits or
                                      round(other.fit.shortfall_m, 2) < round(placed.fit.shortfall_m, 2)):
            return replace(other, note=f"lane {config.scenario.lane} cannot hold this scenario's manoeuvre "
                                       f"({placed.fit.describe()}); placed automatically on {other.lane_id}")
    return placed


def demand_edges(route_files: Sequence[Path]) -> frozenset[str]:
    """Every edge that a route, or a trip's or flow's first or last edge, in ``route_files`` names."""
    edges: set[str] = set()
    for path in route_files:
        try:
            for _, elem in ET.iterparse(path):
                if elem.tag == "route":
                    edges.update(elem.get("edges", "").split())
                elif elem.tag in ("trip", "flow"):
                    edges.update(e for e in (elem.get("from"), elem.get("to")) if e)
                elem.clear()
        except (OSError, ET.ParseError):
            continue  # the demand's own reader reports a broken file
    return frozenset(edges)


def _refuse_unfit(require_fit: bool, rated: list[tuple[Stretch, Fit]]) -> None:
    """With ``require_fit``, a ScenarioError naming up to three best candidates when none has the room."""
    if require_fit and not rated[0][1].fits:
        best = "; ".join(f"{st.lane_id} at {st.start_m:.0f}-{st.end_m:.0f} m: {fit.describe()}"
                         for st, fit in rated[:3])
        raise ScenarioError(f"no straight stretch has room for the manoeuvre (--require-fit); best: {best}")


def _with_route(road: RoadNetwork, placement: Placement, scenario: ScenarioConfig, vehicle: VehicleConfig,
                stretch: Stretch) -> Placement:
    """The placement with its SUMO route, its lane's width, the road model around its path and its obstacles
    (ScenarioError when one does not fit)."""
    need = placement.ego_start_lane_pos_m + scenario.goal_distance_m + ROUTE_BEYOND_GOAL_M
    path = placement.path
    mid_x, mid_y = path.point_at(0.5 * path.length_m)
    area = RoadArea.of(road).near(mid_x, mid_y, 0.5 * path.length_m + ROAD_AREA_MARGIN_M)
    placed = place_obstacles(road, stretch, placement.ego_start_lane_pos_m, path, scenario.obstacles, vehicle,
                             scenario.max_time_s, area)
    check_clear_of(placed, Boxes.of(path.x0_m, path.y0_m, path.heading_rad, vehicle.length_m, vehicle.width_m))
    lane = road.lane(placement.lane_id)
    if lane is None:
        raise ScenarioError(f"lane {placement.lane_id} is not in the network")
    return replace(placement, route_edges=road.straight_route(placement.edge_id, need),
                   lane_width_m=lane.width_m, road_area=area, obstacles=placed)
