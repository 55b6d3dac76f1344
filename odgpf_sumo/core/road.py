"""The road as plain data: lanes with their shapes, widths, permissions and neighbours.

Built from a SUMO network by ``odgpf_sumo.sumo.network.read_road_network`` (the
only place that reads sumolib); everything above works on this model alone.
Positions are SUMO's x/y frame [m]. A lane's shape runs in its direction of
travel; its ``index`` counts from the outer edge of the carriageway (0: the
right-most lane in right-hand traffic, the left-most in left-hand traffic).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

Point = tuple[float, float]


@dataclass(frozen=True)
class Lane:
    """One lane of the network."""

    lane_id: str
    edge_id: str
    index: int
    """SUMO's lane index on its edge (0 at the outer edge of the carriageway)."""
    lanes_on_edge: int
    shape: tuple[Point, ...]
    """The lane's centre line, in its direction of travel [m]."""
    length_m: float
    """SUMO's lane length [m] (positions along the lane follow it, not the drawn shape)."""
    width_m: float
    allows_passenger: bool
    """Whether a passenger car may drive on it (SUMO's vClass permissions)."""
    internal: bool = False
    """A lane inside a junction."""

    @property
    def shape_length_m(self) -> float:
        """Length of the drawn centre line [m]."""
        return sum(math.dist(a, b) for a, b in zip(self.shape, self.shape[1:]))


@dataclass(frozen=True)
class RoadNetwork:
    """The lanes of a network and how its edges continue straight on."""

    lanes: tuple[Lane, ...]
    edge_length_m: dict[str, float] = field(default_factory=dict)
    """Each normal edge's length [m]."""
    straight_successors: dict[str, tuple[str, ...]] = field(default_factory=dict)
    """Per edge, the edges that it continues into straight on ('s' connections) and that allow
    passenger cars, sorted by id."""
    lefthand: bool = False
    """Whether the network drives on the left (SUMO's ``lefthand="true"``)."""
    junction_shapes: tuple[tuple[Point, ...], ...] = ()
    """The polygon of every junction that has one [m]."""

    def lane(self, lane_id: str) -> Lane | None:
        for lane in self.lanes:
            if lane.lane_id == lane_id:
                return lane
        return None

    def drivable_lanes(self) -> list[Lane]:
        """Lanes outside junctions that allow passenger cars, in the network file's order."""
        return [lane for lane in self.lanes if not lane.internal and lane.allows_passenger]

    def straight_route(self, edge_id: str, min_length_m: float) -> tuple[str, ...]:
        """``edge_id``, then the edges reached by going straight on, until the route is at least
        ``min_length_m`` long [m] or no edge goes straight on.

        Where several edges go straight on, the one with the smallest id is taken, so
        the route is the same every time.
        """
        route = [edge_id]
        length = self.edge_length_m[edge_id]
        while length < min_length_m:
            ahead = self.straight_successors.get(route[-1], ())
            if not ahead or ahead[0] in route:
                break
            route.append(ahead[0])
            length += self.edge_length_m[ahead[0]]
        return tuple(route)
