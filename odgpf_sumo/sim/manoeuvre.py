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
from odgpf_sumo.core.bicycle import BicycleState
from odgpf_sumo.core.control import driver_for
from odgpf_sumo.core.geometry import Boxes, box_corners
from odgpf_sumo.core.path import StraightPath
from odgpf_sumo.core.sections import CoreSections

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


def dry_run_reach(function, config: Config) -> tuple[float, float]:
    """(left, right) reach of the ego's outline from the obstacle's lane centre [m] for one function."""
    scen, veh, dt = config.scenario, config.vehicle, config.simulation.step_length_s
    path = StraightPath(0.0, 0.0, 0.0, scen.goal_distance_m)
    obs = scen.obstacles
    ref = next((ob.offset_m for ob in obs if ob.direction is Direction.SAME), 0.0)
    sizes = np.array([ob.size(veh) for ob in obs], dtype=float)
    x0 = np.array([ob.distance_m for ob in obs], dtype=float)
    y1 = np.array([ob.offset_m + (ONCOMING_LANE_M if ob.direction is Direction.ONCOMING else 0.0) for ob in obs])
    v = np.array([ob.speed_mps * (-1.0 if ob.direction is Direction.ONCOMING else 1.0) for ob in obs])
    yaw = np.where(v < 0, math.pi, 0.0)
    cut = [(i, ob) for i, ob in enumerate(obs) if ob.cut_in_at_s is not None]
    side = {i: (1.0 if ob.cut_in_from is Side.LEFT else -1.0) * ONCOMING_LANE_M for i, ob in cut}
    moving = bool(np.any(v != 0.0)) or bool(cut)
    if len(obs) == 1 and not moving:  # the paper's case, as it always was
        obstacle = Boxes.of(x0[0], y1[0], 0.0, sizes[0, 0], sizes[0, 1])
    driver = driver_for(function, CoreSections.of(config))
    velocities = None
    state = BicycleState(0.0, 0.0, 0.0, scen.speed_mps)
    low = high = 0.0
    for k in range(int(math.ceil(scen.max_time_s / dt)) + 1):
        if len(obs) > 1 or moving:
            t = k * dt
            y = y1.copy()
            for i, ob in cut:
                f = min(1.0, max(0.0, (t - ob.cut_in_at_s) / ob.cut_in_duration_s))
                y[i] += side[i] * (1.0 - 0.5 * (1.0 - math.cos(math.pi * f)))
            obstacle = Boxes(x0 + v * t, y, yaw, sizes[:, 0], sizes[:, 1])
            velocities = (lambda: (v, np.zeros_like(v))) if moving else None  # a cut-in's lateral motion left out
        corners = box_corners(Boxes.of(state.x_m, state.y_m, state.yaw_rad, veh.length_m, veh.width_m))[0]
        low, high = min(low, float(corners[:, 1].min())), max(high, float(corners[:, 1].max()))
        gap, _, chosen, _ = driver.plan(k, state, path, obstacle, velocities)
        if gap <= 0.0 or state.x_m >= path.length_m - scen.goal_tolerance_m:
            break
        state = driver.act(state, chosen)
    return high - ref, ref - low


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
