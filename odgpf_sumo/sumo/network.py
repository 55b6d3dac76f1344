"""Reading a network folder with sumolib and placing the scenario on a straight lane."""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from pathlib import Path

from ..config import ScenarioConfig, VehicleConfig
from ..errors import NetworkError, ScenarioError
from ..path import StraightPath
from ..scenario import Placement

STRAIGHT_TOLERANCE_DEG = 0.5
"""Consecutive lane-shape segments that turn by less than this count as one straight stretch."""

END_MARGIN_M = 2.0
"""Clearance kept between the scenario and either end of its straight stretch [m]."""

ROUTE_BEYOND_GOAL_M = 100.0
"""The ego's SUMO route goes straight on at least this far beyond the goal [m]."""


def find_network(folder: Path) -> Path:
    """The ``.net.xml`` file in ``folder`` (the one named after the folder if there are several)."""
    if not folder.exists():
        raise NetworkError(f"no such folder: {folder}")
    if not folder.is_dir():
        raise NetworkError(f"not a folder: {folder}")
    nets = sorted(folder.glob("*.net.xml"))
    if not nets:
        raise NetworkError(f"no .net.xml file in {folder}")
    if len(nets) == 1:
        return nets[0]
    named = folder / f"{folder.resolve().name}.net.xml"
    if named in nets:
        return named
    raise NetworkError(f"several .net.xml files in {folder}: {', '.join(p.name for p in nets)}")


def read_network(net_file: Path):
    """Parse a network with sumolib; a broken file is a NetworkError."""
    import sumolib

    try:
        net = sumolib.net.readNet(str(net_file), withInternal=False)
    except Exception as exc:  # sumolib raises SAXParseException, KeyError, ValueError, ...
        reason = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
        raise NetworkError(f"cannot read {net_file}: {reason}") from None
    if not net.getEdges():
        raise NetworkError(f"{net_file} holds no edges")
    return net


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


def _lane_stretches(lane) -> list[Stretch]:
    shape = lane.getShape()
    edge = lane.getEdge()
    # sumolib lane lengths follow the drawn shape; positions along the lane are scaled to it
    shape_len = sum(math.dist(a, b) for a, b in zip(shape, shape[1:]))
    scale = lane.getLength() / shape_len if shape_len > 0 else 1.0
    out: list[Stretch] = []

    def close(start_pos: float, end_pos: float, pt, heading: float) -> None:
        out.append(Stretch(lane.getID(), edge.getID(), lane.getIndex(), len(edge.getLanes()),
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


def _drivable_lanes(net):
    for edge in net.getEdges():
        if edge.getFunction() == "internal":
            continue
        for lane in edge.getLanes():
            if lane.allows("passenger"):
                yield lane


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


def straight_route(net, edge_id: str, min_length_m: float) -> tuple[str, ...]:
    """``edge_id``, then the edges reached by going straight on ('s' connections),
    until the route is at least ``min_length_m`` long [m] or no edge goes straight on.

    Where several edges go straight on, the one with the smallest id is taken, so
    the route is the same every time.
    """
    edge = net.getEdge(edge_id)
    route = [edge]
    length = edge.getLength()
    while length < min_length_m:
        ahead = sorted(
            (to for to, conns in route[-1].getOutgoing().items()
             if any(c.getDirection() == "s" for c in conns) and to.allows("passenger")),
            key=lambda e: e.getID(),
        )
        if not ahead or ahead[0] in route:
            break
        route.append(ahead[0])
        length += ahead[0].getLength()
    return tuple(e.getID() for e in route)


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


def place_scenario(net, scenario: ScenarioConfig, vehicle: VehicleConfig) -> Placement:
    """Put the scenario on the configured lane, or on the longest straight stretch where it fits."""
    behind, ahead = _required_span(scenario, vehicle)
    if scenario.lane:
        try:
            lane = net.getLane(scenario.lane)
        except KeyError:
            raise ScenarioError(f"the network has no lane {scenario.lane!r}") from None
        stretches = _lane_stretches(lane)
        if scenario.ego_start_m >= 0:
            for st in stretches:
                if st.start_m <= scenario.ego_start_m <= st.end_m:
                    if scenario.ego_start_m - behind >= st.start_m and scenario.ego_start_m + ahead <= st.end_m:
                        return _with_route(net, _placement(st, scenario.ego_start_m, scenario, auto=False), scenario)
                    raise ScenarioError(
                        f"the scenario does not fit lane {scenario.lane}: it needs {behind:.1f} m behind and "
                        f"{ahead:.1f} m ahead of {scenario.ego_start_m:.1f} m on one straight stretch, which runs "
                        f"from {st.start_m:.1f} to {st.end_m:.1f} m"
                    )
            raise ScenarioError(f"ego_start_m {scenario.ego_start_m:.1f} m is beyond the end of lane {scenario.lane}")
    else:
        stretches = [st for lane in _drivable_lanes(net) for st in _lane_stretches(lane)]
    need = behind + ahead
    fitting = [st for st in stretches if st.length_m >= need]
    if not fitting:
        longest = max((st.length_m for st in stretches), default=0.0)
        raise ScenarioError(
            f"the scenario does not fit the network: it needs {need:.1f} m of straight lane, "
            f"the longest straight stretch is {longest:.1f} m"
        )
    fitting.sort(key=lambda st: (not _has_passing_lane(st, scenario.obstacle_offset_m), -round(st.length_m, 3), st.lane_id, st.start_m))
    best = fitting[0]
    ego_start = scenario.ego_start_m if scenario.ego_start_m >= 0 else best.start_m + behind + 0.5 * (best.length_m - need)
    if not (best.start_m + behind <= ego_start <= best.end_m - ahead):
        raise ScenarioError(f"the scenario does not fit lane {best.lane_id} at ego_start_m {ego_start:.1f} m")
    return _with_route(net, _placement(best, ego_start, scenario, auto=not scenario.lane), scenario)


def _with_route(net, placement: Placement, scenario: ScenarioConfig) -> Placement:
    need = placement.ego_start_lane_pos_m + scenario.goal_distance_m + ROUTE_BEYOND_GOAL_M
    return replace(placement, route_edges=straight_route(net, placement.edge_id, need))


def check_sumo_loads(net_file: Path) -> None:
    """Let the ``sumo`` binary load the network once, so a network that sumolib reads but SUMO
    rejects becomes a one-line NetworkError instead of a libsumo failure mid-run."""
    import subprocess

    from .launch import sumo_binary

    proc = subprocess.run([sumo_binary(), "-n", str(net_file), "--begin", "0", "--end", "0", "--no-step-log", "true",
                           "--no-warnings", "true"], capture_output=True, text=True)
    if proc.returncode != 0:
        lines = [ln.strip() for ln in (proc.stderr + proc.stdout).splitlines() if ln.strip()]
        reason = next((ln for ln in lines if ln.startswith("Error")), lines[0] if lines else f"exit {proc.returncode}")
        raise NetworkError(f"SUMO cannot load {net_file}: {reason}")
