"""How wide the manoeuvre is: a dry run of the selected functions in the pure core, without SUMO.

The scenario is laid out on an empty plane: the ego's straight path from the
origin along +x, every obstacle ``distance_m`` ahead and ``offset_m`` to the left
(an oncoming one ONCOMING_LANE_M further left, a cut-in one starting a lane over), the
moving ones moving at their speed. Each function drives it with the same
perception, controller and bicycle model as a run in SUMO (which moves nothing
else here, so the ego's path is the same as on an empty road). The outline's
farthest reach to either side, measured from the reference obstacle's lane centre
(the first of the ego's direction), is what the placement needs of room on the carriageway.

Where the obstacles are mirror images of themselves about the path (a lead dead ahead, say), the field's
two sides tie and only the tie rule makes the dry run pass on one side (``core.minimum``, the side of
``field.tie_side``: the network's overtaking side). On
an empty road that is the side a run takes; with traffic, whatever it puts within lidar range breaks the
tie either way, so ``manoeuvre(..., either_side=True)`` asks for the mirrored manoeuvre's room as well
(docs/method.md, placement).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Iterable, Sequence

import numpy as np

from odgpf_sumo.config import AttractiveKind, Config, VehicleConfig
from odgpf_sumo.config.obstacles import Direction, ObstacleConfig, Side
from odgpf_sumo.core.control import driver_for
from odgpf_sumo.core.geometry import Boxes, box_corners
from odgpf_sumo.core.path import StraightPath
from odgpf_sumo.core.sections import CoreSections
from odgpf_sumo.core.world import KinematicObstacle, KinematicWorld
from odgpf_sumo.sim.obstacles import obstacle_id
from odgpf_sumo.sim.rollout import Course, Rollout

ONCOMING_LANE_M = 3.5
"""The dry run puts an oncoming lane's centre, and a cut-in's start lane, this far beside the path's [m]."""

MARGIN_M = 0.1
"""Added to the dry run's reach on each side: the placement's room is measured to ROOM_STEP_M [m]."""


@dataclass(frozen=True)
class Manoeuvre:
    """Room the manoeuvre needs on each side of the obstacle's lane centre [m]."""

    left_m: float
    right_m: float
    by_function: tuple[tuple[str, float, float], ...] = ()
    """(function, left [m], right [m]) of each function's dry run."""
    either_side: bool = False
    """Whether the need holds the mirrored manoeuvre too (mirror-symmetric obstacles, with traffic)."""

    def lacks(self, left_room_m: float, right_room_m: float) -> tuple[float, float]:
        """(missing on the left, missing on the right) [m] for the given room; (0, 0) when it fits."""
        return max(0.0, self.left_m - left_room_m), max(0.0, self.right_m - right_room_m)


def dry_run_world(obstacles: Sequence[ObstacleConfig], vehicle: VehicleConfig) -> KinematicWorld:
    """The scenario's obstacles laid out on the empty plane of the dry run (the module's docstring): each
    ``distance_m`` along +x and ``offset_m`` left of the path (an oncoming one ONCOMING_LANE_M further left,
    facing -x when it moves), moving at its speed; a cut-in starts ONCOMING_LANE_M to its ``cut_in_from`` side
    and moves onto its line (``core.world.cut_in_progress``). Its ids are the SUMO run's (``obstacle_id``)."""
    found = []
    for i, ob in enumerate(obstacles):
        oncoming = ob.direction is Direction.ONCOMING
        length, width = ob.size(vehicle)
        v = ob.speed_mps * (-1.0 if oncoming else 1.0)
        side = (1.0 if ob.cut_in_from is Side.LEFT else -1.0) * ONCOMING_LANE_M
        found.append(KinematicObstacle(obstacle_id(i), float(ob.distance_m),
                                       ob.offset_m + (ONCOMING_LANE_M if oncoming else 0.0),
                                       math.pi if v < 0 else 0.0, float(length), float(width), v, 0.0,
                                       ob.cut_in_at_s, ob.cut_in_duration_s, (0.0, side)))
    return KinematicWorld(found)


def dry_run(function, config: Config) -> Rollout:
    """The dry run of ``function`` (not yet started): the one step loop through ``dry_run_world`` along a straight
    path from the origin along +x to the goal, with no road (``driver_for`` without edges)."""
    path = StraightPath(0.0, 0.0, 0.0, config.scenario.goal_distance_m)
    world = dry_run_world(config.scenario.obstacles, config.vehicle)
    course = Course(path, obstacle_ids=frozenset(world.ids))
    return Rollout(world, driver_for(function, CoreSections.of(config)), course, config, trajectories=False)


def dry_run_reach(function, config: Config) -> tuple[float, float]:
    """(left, right) reach of the ego's outline from the obstacle's lane centre [m] for one function: the
    farthest its corners come to either side over every step of its ``dry_run`` (to the run's end: a
    collision, the goal line, standing still or the last step)."""
    veh = config.vehicle
    ref = next((ob.offset_m for ob in config.scenario.obstacles if ob.direction is Direction.SAME), 0.0)
    rollout = dry_run(function, config)
    rollout.reset()
    low = high = 0.0
    while True:
        state = rollout.state
        corners = box_corners(Boxes.of(state.x_m, state.y_m, state.yaw_rad, veh.length_m, veh.width_m))[0]
        low, high = min(low, float(corners[:, 1].min())), max(high, float(corners[:, 1].max()))
        if rollout.done:
            return high - ref, ref - low
        rollout.step()


MIRROR_TOLERANCE_M = 1e-6
"""Obstacles whose distances, offsets (negated), speeds and sizes match within this are mirror images [m]."""


def mirror_symmetric(obstacles: Sequence[ObstacleConfig], vehicle: VehicleConfig) -> bool:
    """Whether the obstacles, as the dry run lays them out, are their own mirror image about the path: every
    one of the ego's direction has a twin (itself, when on the path) at the negated offset, none is oncoming
    (its lane is on one side) and none cuts in (it comes from one side). Then the field's two sides are equal
    and the side of the pass is the tie rule's."""
    if not obstacles or any(ob.direction is not Direction.SAME or ob.cut_in_at_s is not None for ob in obstacles):
        return False
    rows = [(ob.distance_m, ob.offset_m, ob.speed_mps, *ob.size(vehicle)) for ob in obstacles]
    unmatched = list(rows)
    for d, off, v, length, width in rows:
        twin = next((r for r in unmatched if all(abs(a - b) <= MIRROR_TOLERANCE_M
                                                 for a, b in zip(r, (d, -off, v, length, width)))), None)
        if twin is None:
            return False
        unmatched.remove(twin)
    return True


def manoeuvre(functions: Iterable, config: Config, *, either_side: bool = False) -> Manoeuvre:
    """The room that every one of ``functions`` needs, from their dry runs (plus MARGIN_M).

    With ``either_side`` (there is traffic to break a tie) and mirror-symmetric obstacles, each function's
    room is its larger side's on both sides: the mirrored dry run is the same run with left and right
    swapped, so it is not run again."""
    mirrored = either_side and mirror_symmetric(config.scenario.obstacles, config.vehicle)
    rows = []
    for function in functions:
        left, right = dry_run_reach(function, config)
        if mirrored:
            left = right = max(left, right)
        name = function.value if isinstance(function, AttractiveKind) else getattr(function, "name", str(function))
        rows.append((name, left + MARGIN_M, right + MARGIN_M))
    if not rows:
        return Manoeuvre(0.0, 0.0)
    lefts, rights = np.array([r[1] for r in rows]), np.array([r[2] for r in rows])
    return Manoeuvre(float(lefts.max()), float(rights.max()), tuple(rows), mirrored)
