"""Where the scenario sits: its straight stretch of lane, the ego's path and the parked obstacle.

``place_scenario`` puts the scenario on the configured lane, or searches the
road model for the longest straight stretch where it fits.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

from odgpf_sumo.config import ScenarioConfig, VehicleConfig
from odgpf_sumo.core.path import StraightPath
from odgpf_sumo.core.road import Lane, RoadArea, RoadNetwork
from odgpf_sumo.errors import ScenarioError

STRAIGHT_TOLERANCE_DEG = 0.5
"""Consecutive lane-shape segments that turn by less than this count as one straight stretch."""

END_MARGIN_M = 2.0
"""Clearance kept between the scenario and either end of its straight stretch [m]."""

ROUTE_BEYOND_GOAL_M = 100.0
"""The ego's SUMO route goes straight on at least this far beyond the goal [m]."""

ROAD_AREA_MARGIN_M = 40.0
"""The road model checked every step reaches this far beyond the path in every direction [m]."""


@dataclass(frozen=True)
class Placement:
    """The paper's scenario placed on a network lane (all in SUMO's x/y frame, metres).

    The obstacle stands on the lane centre at ``obstacle_lane_pos_m`` (its centre);
    the ego starts at the start of ``path``, which runs parallel to the lane.
    """

    lane_id: str
    edge_id: str
    lane_index: int
    ego_start_lane_pos_m: float
    obstacle_lane_pos_m: float
    obstacle_xy_m: tuple[float, float]
    path: StraightPath
    auto_chosen: bool
    route_edges: tuple[str, ...] = ()
    """The ego's SUMO route: its edge, then straight on beyond the goal, so that
    SUMO traffic sees it approach junctions. Empty means just ``edge_id``."""
    lane_width_m: float = math.inf
    """Width of the obstacle's lane [m]: the goal counts as reached only within this of the path."""
    road_area: RoadArea | None = None
    """The lanes and junctions around the path, for the per-step road checks (None: not checked)."""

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
    """The straight stretches of ``lane``, in its direction of travel."""
    shape = lane.shape
    # sumolib lane lengths follow the drawn shape; positions along the lane are scaled to it
    shape_len = lane.shape_length_m
    scale = lane.length_m / shape_len if shape_len > 0 else 1.0
    out: list[Stretch] = []

    def close(start_pos: float, end_pos: float, pt, heading: float) -> None:
        out.append(Stretch(lane.lane_id, lane.edge_id, lane.index, lane.lanes_on_edge,
                           start_pos, end_pos, pt[0], pt[1], heading, scale))

    pos = 0.0
    start_pos, start_pt, heading = 0.0, shape[0], None
    for a, b in zip(shape, shape[1:]):
        seg = math.dist(a, b)
        if seg <= 1e-9:
            continue
        h = math.atan2(b[1] - a[1], b[0] - a[0])
        if heading is None:
            heading = h
        elif abs(math.degrees((h - heading + math.pi) % (2 * math.pi) - math.pi)) > STRAIGHT_TOLERANCE_DEG:
            close(start_pos, pos, start_pt, heading)
            start_pos, start_pt, heading = pos, a, h
        pos += seg * scale
    if heading is not None:
        close(start_pos, pos, start_pt, heading)
    return out


def _required_span(scenario: ScenarioConfig, vehicle: VehicleConfig) -> tuple[float, float]:
    """How far the scenario reaches behind and ahead of the ego's start centre [m]."""
    behind = 0.5 * vehicle.length_m + END_MARGIN_M
    ahead = max(scenario.goal_distance_m, scenario.obstacle_distance_m) + 0.5 * vehicle.length_m + END_MARGIN_M
    return behind, ahead


def _has_passing_lane(stretch: Stretch, offset_m: float) -> bool:
    """Whether the side the ego will pass on (away from the obstacle) has a lane."""
    if offset_m > 0:  # obstacle on the ego's left: it passes on the right
        return stretch.lane_index >= 1
    if offset_m < 0:
        return stretch.lane_index < stretch.lanes_on_edge - 1
    return stretch.lanes_on_edge > 1


def _placement(stretch: Stretch, ego_start: float, scenario: ScenarioConfig, auto: bool) -> Placement:
    path_x0, path_y0 = stretch.xy_at(ego_start, -scenario.obstacle_offset_m)
    path = StraightPath(path_x0, path_y0, stretch.heading_rad, scenario.goal_distance_m)
    obstacle_pos = ego_start + scenario.obstacle_distance_m
    return Placement(
        lane_id=stretch.lane_id,
        edge_id=stretch.edge_id,
        lane_index=stretch.lane_index,
        ego_start_lane_pos_m=ego_start,
        obstacle_lane_pos_m=obstacle_pos,
        obstacle_xy_m=stretch.xy_at(obstacle_pos),
        path=path,
        auto_chosen=auto,
    )


def place_scenario(road: RoadNetwork, scenario: ScenarioConfig, vehicle: VehicleConfig) -> Placement:
    """Put the scenario on the configured lane, or on the longest straight stretch where it fits."""
    behind, ahead = _required_span(scenario, vehicle)
    if scenario.lane:
        lane = road.lane(scenario.lane)
        if lane is None:
            raise ScenarioError(f"the network has no lane {scenario.lane!r}")
        stretches = lane_stretches(lane)
        if scenario.ego_start_m >= 0:
            for st in stretches:
                if st.start_m <= scenario.ego_start_m <= st.end_m:
                    if scenario.ego_start_m - behind >= st.start_m and scenario.ego_start_m + ahead <= st.end_m:
                        return _with_route(road, _placement(st, scenario.ego_start_m, scenario, auto=False), scenario)
                    raise ScenarioError(
                        f"the scenario does not fit lane {scenario.lane}: it needs {behind:.1f} m behind and "
                        f"{ahead:.1f} m ahead of {scenario.ego_start_m:.1f} m on one straight stretch, which runs "
                        f"from {st.start_m:.1f} to {st.end_m:.1f} m"
                    )
            raise ScenarioError(f"ego_start_m {scenario.ego_start_m:.1f} m is beyond the end of lane {scenario.lane}")
    else:
        stretches = [st for lane in road.drivable_lanes() for st in lane_stretches(lane)]
    need = behind + ahead
    fitting = [st for st in stretches if st.length_m >= need]
    if not fitting:
        longest = max((st.length_m for st in stretches), default=0.0)
        raise ScenarioError(
            f"the scenario does not fit the network: it needs {need:.1f} m of straight lane, "
            f"the longest straight stretch is {longest:.1f} m"
        )
    fitting.sort(key=lambda st: (not _has_passing_lane(st, scenario.obstacle_offset_m), -round(st.length_m, 3),
                                 st.lane_id, st.start_m))
    best = fitting[0]
    ego_start = (scenario.ego_start_m if scenario.ego_start_m >= 0
                 else best.start_m + behind + 0.5 * (best.length_m - need))
    if not (best.start_m + behind <= ego_start <= best.end_m - ahead):
        raise ScenarioError(f"the scenario does not fit lane {best.lane_id} at ego_start_m {ego_start:.1f} m")
    return _with_route(road, _placement(best, ego_start, scenario, auto=not scenario.lane), scenario)


def _with_route(road: RoadNetwork, placement: Placement, scenario: ScenarioConfig) -> Placement:
    """The placement with its SUMO route, its lane's width and the road model around its path."""
    need = placement.ego_start_lane_pos_m + scenario.goal_distance_m + ROUTE_BEYOND_GOAL_M
    path = placement.path
    mid_x, mid_y = path.point_at(0.5 * path.length_m)
    area = RoadArea.around(road, mid_x, mid_y, 0.5 * path.length_m + ROAD_AREA_MARGIN_M)
    return replace(placement, route_edges=road.straight_route(placement.edge_id, need),
                   lane_width_m=road.lane(placement.lane_id).width_m, road_area=area)
