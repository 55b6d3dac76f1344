"""Where the scenario sits: the lane, the ego's straight path and the parked obstacle."""

from __future__ import annotations

from dataclasses import dataclass

from .path import StraightPath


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

    @property
    def ego_route(self) -> list[str]:
        """The ego's route as SUMO edge ids."""
        return list(self.route_edges) if self.route_edges else [self.edge_id]

    def describe(self) -> str:
        import math

        return (
            f"lane {self.lane_id}, ego centre at {self.ego_start_lane_pos_m:.1f} m along it, "
            f"heading {math.degrees(self.path.heading_rad):.1f} deg (counter-clockwise from east)"
        )
