"""What kind of collision a run ended in, and who started it: a pure function of both vehicles' motion
over the last second before contact (docs/method.md, "Collision type and initiator").

The types follow the manner-of-collision element of NHTSA's crash data (MMUCC C9 "Manner of Crash /
Collision Impact": front to rear, front to front, angle, sideswipe same direction, sideswipe opposite
direction), the first harmful event of the pre-crash scenarios of Najm et al. (2007, DOT HS 810 767); a
front-to-rear crash is split by which end the ego is, and a collision with the scenario's parked obstacle
(MMUCC: a parked motor vehicle, not one in transport) is its own type. Rear-to-side and rear-to-rear need a
reversing vehicle, which no run has.

The rule, in the frame of the lane at the contact (u along it, n across it, left positive):
- the heading difference gives the direction class: within SAME_DIRECTION_DEG same direction, beyond
  OPPOSITE_DIRECTION_DEG opposite, between them an angle crash;
- the two boxes, taken along u, touch through the face of their Minkowski sum that the relative position
  was beyond the step before contact: in line (longitudinal face) is front to rear or front to front, side
  by side (lateral face) a sideswipe;
- who moved sideways toward the other (across u, over the window, by LATERAL_MOVE_M or more), who closed
  the gap along u (the follower of a front-to-rear crash), whose lane the contact is in, and for an angle
  crash whose front struck, name the initiator.
"""

from __future__ import annotations

import enum
import math
from typing import NamedTuple

import numpy as np

from odgpf_sumo.core.encounters import ContactSide, Role, contact_side
from odgpf_sumo.core.geometry import Boxes

WINDOW_S = 1.0
"""The motion read before contact [s]."""
SAME_DIRECTION_DEG = 45.0
"""Headings within this of each other: the same direction [deg] (halfway between parallel and crossing)."""
OPPOSITE_DIRECTION_DEG = 135.0
"""Headings more than this apart: opposite directions [deg]."""
LATERAL_MOVE_M = 0.3
"""Moving this far sideways toward the other over the window counts as moving into it [m]: above a lane-keeping
wobble (SUMO's lane-based cars move 0 m), below the ego's swerves seen in traffic (5 m/s at 7-23 deg off the
lane for part of a second: 0.6-2 m)."""
LANE_CHANGE_FRACTION = 0.5
"""The other changed lane when it moved this fraction of a lane width across its own heading over the window
(or across the lane's direction while keeping within TURNING_DEG of it) [-]: its centre went at least halfway
to the next lane's centre."""
JUMP_M = 1.0
"""A sideways move this large within one step is a lane change (SUMO's instantaneous lane change is a
lane width, 3.2 m, in 0.05 s) [m]."""
TURNING_DEG = 10.0
"""A vehicle whose heading strays this far from the lane's is turning, and its displacement across the lane
is not read as a lane change [deg]."""
BRAKE_MPS2 = 3.0
"""A deceleration this strong in some step of the window is braking in reaction [m/s^2]: stronger than
SUMO's cars slowing for a junction with Krauss' comfortable deceleration, two-thirds of its 4.5 m/s^2
maximum."""
DEFAULT_LANE_WIDTH_M = 3.2
"""The lane width where the road model gives none (SUMO's default lane width) [m]."""
PARKED_MPS = 0.1
"""A scenario obstacle that never exceeds this speed in the window is the parked obstacle [m/s]."""


class CollisionType(enum.Enum):
    """The manner of a collision (MMUCC C9), from the ego's side."""

    STRUCK_FROM_BEHIND = "struck_from_behind"
    """Front to rear, the other's front into the ego's rear."""
    STRIKING_FROM_BEHIND = "striking_from_behind"
    """Front to rear, the ego's front into the other's rear."""
    SIDESWIPE_SAME = "sideswipe_same_direction"
    SIDESWIPE_OPPOSITE = "sideswipe_opposite_direction"
    HEAD_ON = "head_on"
    """Front to front, opposite directions."""
    ANGLE = "angle"
    """Crossing paths: headings between SAME_DIRECTION_DEG and OPPOSITE_DIRECTION_DEG apart."""
    PARKED_OBSTACLE = "parked_obstacle"
    """The scenario's parked obstacle (a moving scenario obstacle gets one of the types above)."""


class Initiator(enum.Enum):
    """Whose motion brought the two together."""

    EGO = "ego"
    OTHER = "other"
    BOTH = "both"


class Motion(NamedTuple):
    """One vehicle's last steps before contact, oldest first, the last one the contact step (equal-length
    arrays, one entry per step)."""

    x_m: np.ndarray
    """Box centre [m]."""
    y_m: np.ndarray
    yaw_rad: np.ndarray
    """Heading, counter-clockwise from x [rad]."""
    speed_mps: np.ndarray
    """Speed along the heading [m/s]."""
    lateral_speed_mps: np.ndarray
    """Speed across the heading, left positive [m/s] (SUMO's lateral speed; zeros for the ego)."""
    length_m: float
    width_m: float


class Scene(NamedTuple):
    """What the classifier needs about one collision."""

    ego: Motion
    other: Motion
    other_role: Role
    step_s: float
    """The time between entries of the motions [s]."""
    lane_heading_rad: float
    """The direction of the lane at the contact [rad]."""
    lane_width_m: float
    ego_in_other_lane: bool
    """The ego's centre was on the other's lane at contact."""
    other_in_ego_lane: bool
    """The other's centre was on the ego's lane at contact."""


class Collision(NamedTuple):
    """A collision's type and initiator, and what the other vehicle did in the window."""

    type: CollisionType
    initiator: Initiator
    other_lane_change: bool
    other_reacted: bool
    """The other braked (BRAKE_MPS2) or steered away from the ego (LATERAL_MOVE_M) in the window."""


def _wrap(a: float) -> float:
    return (a + math.pi) % (2.0 * math.pi) - math.pi


def classify(scene: Scene) -> Collision:
    """The ``Collision`` of ``scene`` (rule: module docstring and docs/method.md)."""
    ego, other = scene.ego, scene.other
    ux, uy = math.cos(scene.lane_heading_rad), math.sin(scene.lane_heading_rad)

    def along(m: Motion) -> np.ndarray:
        out: np.ndarray = m.x_m * ux + m.y_m * uy
        return out

    def across(m: Motion) -> np.ndarray:
        out: np.ndarray = -m.x_m * uy + m.y_m * ux
        return out

    s_e, s_o, n_e, n_o = along(ego), along(other), across(ego), across(other)
    lane_change = _lane_change(other, n_o, scene)
    braked = _max_deceleration(other.speed_mps, scene.step_s) >= BRAKE_MPS2
    # sideways toward the other: the sign of the other's offset at the window's start (at contact if they
    # started level)
    offset0, offset1 = n_o[0] - n_e[0], n_o[-1] - n_e[-1]
    side = math.copysign(1.0, offset0) if abs(offset0) > 0.1 else (math.copysign(1.0, offset1) if offset1 else 0.0)
    move_e, move_o = side * (n_e[-1] - n_e[0]), -side * (n_o[-1] - n_o[0])
    reacted = braked or move_o <= -LATERAL_MOVE_M
    moving = float(np.max(np.abs(other.speed_mps))) > PARKED_MPS or float(np.ptp(s_o)) > PARKED_MPS * WINDOW_S
    if scene.other_role is Role.OBSTACLE and not moving:
        return Collision(CollisionType.PARKED_OBSTACLE, Initiator.EGO, False, False)
    mover_e, mover_o = move_e >= LATERAL_MOVE_M, move_o >= LATERAL_MOVE_M or lane_change
    delta = abs(math.degrees(_wrap(float(other.yaw_rad[-1] - ego.yaw_rad[-1]))))
    # the side of the boxes' Minkowski sum (along u) the relative position was on the step before contact
    # (where they had not touched yet); the contact step's where there is no step before
    j = -2 if s_e.size >= 2 else -1
    ds, dn = s_o[j] - s_e[j], n_o[j] - n_e[j]
    in_line = abs(ds) / (0.5 * (ego.length_m + other.length_m)) >= abs(dn) / (0.5 * (ego.width_m + other.width_m))
    ds = s_o[-1] - s_e[-1] if abs(s_o[-1] - s_e[-1]) > 1e-9 else ds
    lanes = _by_lane(scene.ego_in_other_lane, scene.other_in_ego_lane)
    if delta <= SAME_DIRECTION_DEG and in_line:
        kind = CollisionType.STRIKING_FROM_BEHIND if ds > 0 else CollisionType.STRUCK_FROM_BEHIND
        follower = Initiator.EGO if ds > 0 else Initiator.OTHER
        who = _by_movers(mover_e, mover_o) or follower
    elif delta >= OPPOSITE_DIRECTION_DEG and in_line:
        kind, who = CollisionType.HEAD_ON, _by_movers(mover_e, mover_o) or lanes
    elif delta <= SAME_DIRECTION_DEG or delta >= OPPOSITE_DIRECTION_DEG:
        kind = CollisionType.SIDESWIPE_SAME if delta <= SAME_DIRECTION_DEG else CollisionType.SIDESWIPE_OPPOSITE
        who = _by_movers(mover_e, mover_o) or lanes
    else:
        kind, who = CollisionType.ANGLE, _striker(ego, other)
    return Collision(kind, who, bool(lane_change), bool(reacted))


def _by_movers(mover_e: bool, mover_o: bool) -> Initiator | None:
    """Who moved sideways toward the other; None if neither did."""
    if mover_e and mover_o:
        return Initiator.BOTH
    if mover_e or mover_o:
        return Initiator.EGO if mover_e else Initiator.OTHER
    return None


def _by_lane(ego_in_other_lane: bool, other_in_ego_lane: bool) -> Initiator:
    """The one whose centre was on the other's lane (and not the other way round); else both."""
    if ego_in_other_lane != other_in_ego_lane:
        return Initiator.EGO if ego_in_other_lane else Initiator.OTHER
    return Initiator.BOTH


def _striker(ego: Motion, other: Motion) -> Initiator:
    """An angle crash: the one whose front touched (MMUCC: the front of one into the side of the other)."""
    a = Boxes.of(float(ego.x_m[-1]), float(ego.y_m[-1]), float(ego.yaw_rad[-1]), ego.length_m, ego.width_m)
    b = Boxes.of(float(other.x_m[-1]), float(other.y_m[-1]), float(other.yaw_rad[-1]), other.length_m,
                 other.width_m)
    front_e, front_o = contact_side(a, b) is ContactSide.FRONT, contact_side(b, a) is ContactSide.FRONT
    return _by_movers(front_e, front_o) or Initiator.BOTH


def _max_deceleration(speed_mps: np.ndarray, step_s: float) -> float:
    """The strongest slowing between consecutive entries [m/s^2] (0 with fewer than two)."""
    if speed_mps.size < 2:
        return 0.0
    return float(max(0.0, -np.min(np.diff(speed_mps)) / step_s))


def _lane_change(other: Motion, n_o: np.ndarray, scene: Scene) -> bool:
    """Whether the other moved a lane change's worth sideways in the window (LANE_CHANGE_FRACTION, JUMP_M)."""
    if other.x_m.size < 2:
        return False
    dx, dy = np.diff(other.x_m), np.diff(other.y_m)
    yaw = other.yaw_rad[:-1]
    perpendicular = -np.sin(yaw) * dx + np.cos(yaw) * dy  # each step's move across the heading it had
    if float(np.max(np.abs(perpendicular))) >= JUMP_M:
        return True
    crossed = max(abs(float(perpendicular.sum())), abs(float(other.lateral_speed_mps[:-1].sum())) * scene.step_s)
    off_lane = np.abs(np.degrees(np.angle(np.exp(1j * (other.yaw_rad - scene.lane_heading_rad)))))
    straight = float(np.max(np.minimum(off_lane, 180.0 - off_lane))) < TURNING_DEG
    if straight:
        crossed = max(crossed, abs(float(n_o[-1] - n_o[0])))
    return crossed >= LANE_CHANGE_FRACTION * scene.lane_width_m


class LaneFrame(NamedTuple):
    """The lane frame at a contact, from the road model."""

    heading_rad: float
    """The ego's own lane's direction; the other's where the ego is on no lane running its way; the ego's
    heading where neither is on one [rad]."""
    width_m: float
    ego_in_other_lane: bool
    other_in_ego_lane: bool


ALONG_TOLERANCE_M = 0.5
"""A point this far beyond a lane segment's flat end still counts as on it (the joint between segments) [m]."""


def _own_lane(segments: np.ndarray, x: float, y: float, yaw: float) -> int:
    """The row of ``segments`` (core.road_area.SEGMENT_FIELDS) of the lane the point is on and that runs within
    90 deg of ``yaw``, the best-aligned one where several are; -1 if none."""
    ax, ay, bx, by, half = segments[:, 0], segments[:, 1], segments[:, 2], segments[:, 3], segments[:, 4]
    ux, uy = bx - ax, by - ay
    length = np.hypot(ux, uy)
    u = ((x - ax) * ux + (y - ay) * uy) / length
    v = (-(x - ax) * uy + (y - ay) * ux) / length
    on = ((u >= -ALONG_TOLERANCE_M) & (u <= length + ALONG_TOLERANCE_M) & (np.abs(v) <= half)
          & (segments[:, 5] > 0.5))
    align = np.cos(segments[:, 7] - yaw)
    score = np.where(on & (align > 0.0), align, -np.inf)
    return int(np.argmax(score)) if score.size and np.isfinite(score.max()) else -1


def _on_line(segment: np.ndarray, x: float, y: float) -> bool:
    """Whether (x, y) is within half the lane's width of the segment's line (extended along it)."""
    ax, ay, bx, by, half = segment[:5]
    length = math.hypot(bx - ax, by - ay)
    out: bool = abs((-(x - ax) * (by - ay) + (y - ay) * (bx - ax)) / length) <= half
    return out


def lane_frame(segments: np.ndarray, ego_pose: tuple[float, float, float], other_pose: tuple[float, float, float],
               default_width_m: float) -> LaneFrame:
    """The ``LaneFrame`` for the ego and the other at (x_m, y_m, yaw_rad) on the road's lane segments
    (``RoadArea.segments``); ``default_width_m`` where neither is on a lane."""
    i_e = _own_lane(segments, *ego_pose) if segments.size else -1
    i_o = _own_lane(segments, *other_pose) if segments.size else -1
    ref = i_e if i_e >= 0 else i_o
    heading = float(segments[ref, 7]) if ref >= 0 else float(ego_pose[2])
    width = 2.0 * float(segments[ref, 4]) if ref >= 0 else float(default_width_m)
    ego_in_other = i_o >= 0 and _on_line(segments[i_o], ego_pose[0], ego_pose[1])
    other_in_ego = i_e >= 0 and _on_line(segments[i_e], other_pose[0], other_pose[1])
    return LaneFrame(heading, width, bool(ego_in_other), bool(other_in_ego))
