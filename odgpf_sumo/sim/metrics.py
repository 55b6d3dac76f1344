"""Per-step records of a run, kept in preallocated arrays, and the run's summary."""

from __future__ import annotations

import enum
import math
from dataclasses import dataclass, fields
from typing import TypedDict

import numpy as np

from odgpf_sumo.config import MetricsConfig
from odgpf_sumo.config.choices import LateralAcceleration
from odgpf_sumo.core.bicycle import lateral_accelerations
from odgpf_sumo.core.controller import wrap_deg
from odgpf_sumo.core.encounters import ContactSide, Role
from odgpf_sumo.core.speed_law import STOPPED_SPEED_MPS

TIMESERIES_COLUMNS = (
    "t_s", "x_m", "y_m", "heading_deg", "yaw_rate_dps", "steer_deg", "speed_mps", "lat_acc_mps2",
    "desired_heading_deg", "min_gap_m", "n_obstacles", "path_s_m", "path_offset_m", "sumo_position_error_m",
    "off_road_m", "on_forbidden_lane", "wrong_way", "ttc_s", "slip_deg", "slip_rate_dps", "lat_acc_yaw_mps2",
    "lat_acc_cg_mps2", "lat_acc_eq4_slip_mps2", "lat_acc_eq4_yaw_mps2",
)
"""Columns recorded every step. x/y are the ego's centre in SUMO's frame; headings are
relative to the reference path, counter-clockwise positive; path_offset_m is left of the path.
off_road_m is how far the ego's outline reaches outside the drivable area; on_forbidden_lane and
wrong_way are 0/1 flags (see core.road.RoadCheck). ttc_s is the time to collision of the ego's outline with
any other vehicle's, each holding its velocity and heading (core.ttc; inf when none within [metrics]
ttc_horizon_s). slip_deg is Eq. 2's beta, slip_rate_dps its backward
difference over the last step (as yaw_rate_dps); lat_acc_<reading>_mps2 are Eq. 4's four readings
(choices.LateralAcceleration) and lat_acc_mps2 repeats the configured one ([metrics] lateral_acceleration)."""

LAT_ACC_COLUMNS = {r: f"lat_acc_{r.value}_mps2" for r in LateralAcceleration}
"""The timeseries column of each reading of Eq. 4."""

FLAG_COLUMNS = ("n_obstacles", "on_forbidden_lane", "wrong_way")
"""Timeseries columns written as integers."""

TEXT_COLUMNS = ("function", "collision_with_id", "collision_with_role", "collision_kind", "collision_type",
                "collision_initiator", "min_ttc_with_role", "end_reason")
"""Summary columns that hold text (empty where there is nothing to say)."""


def timeseries_row(t_s: float, state, path, chosen_deg: float, min_gap_m: float, n_obstacles: int,
                   sumo_error_m: float, road, ttc_s: float, slip_rad: float,
                   reading: LateralAcceleration = LateralAcceleration.YAW) -> tuple[tuple, float]:
    """(one TIMESERIES_COLUMNS row, the ego's distance along the path [m]) for the ego at ``state``
    (core.bicycle.BicycleState) on ``path`` (core.path.StraightPath); ``road``: (off road [m], on a forbidden
    lane, the wrong way); ``slip_rad``: Eq. 2's beta at the state's steering angle (core.bicycle.slip_angle_rad);
    ``reading``: the lateral acceleration lat_acc_mps2 repeats."""
    s, offset = path.to_path_frame(state.x_m, state.y_m)
    heading = wrap_deg(math.degrees(state.yaw_rad - path.heading_rad))
    lat = lateral_accelerations(state.speed_mps, state.yaw_rate_radps, state.slip_rate_radps)
    return (
        t_s, state.x_m, state.y_m, heading, math.degrees(state.yaw_rate_radps), math.degrees(state.steer_rad),
        state.speed_mps, lat[_READING_INDEX[reading]], heading + chosen_deg, min_gap_m, n_obstacles, s, offset,
        sumo_error_m, *road, ttc_s, math.degrees(slip_rad), math.degrees(state.slip_rate_radps), *lat,
    ), s


_READING_INDEX = {r: i for i, r in enumerate(LateralAcceleration)}
"""Each reading's place in core.bicycle.LateralAccelerations (the enum's order)."""


def run_ends(collided: bool, s_m: float, goal_line_m: float, k: int, max_steps: int,
             stopped: bool = False) -> tuple[bool, bool]:
    """(the run ends after step ``k``, the ego crossed the goal line): a collision, the goal line at
    ``goal_line_m`` along the path (the path's length less the goal tolerance), standing still for
    ``[scenario] stopped_end_s`` (``stopped``) or the last step ends it."""
    at_goal = not collided and s_m >= goal_line_m
    return collided or at_goal or stopped or k == max_steps - 1, at_goal


class EndReason(enum.Enum):
    """Why a run ended (summary.csv's ``end_reason``)."""

    GOAL = "goal"
    GOAL_OFF_PATH = "goal_off_path"
    """It crossed the goal line more than a lane width off the path (``reached_goal`` does not count it)."""
    COLLISION = "collision"
    TIMEOUT = "timeout"
    STOPPED = "stopped"
    """It stood still for ``[scenario] stopped_end_s``."""


class StillTimer:
    """How long the ego has stood still (speed at most core.speed_law.STOPPED_SPEED_MPS), step by step."""

    def __init__(self, stopped_end_s: float, dt_s: float) -> None:
        self._needed = max(1, int(math.ceil(stopped_end_s / dt_s - 1e-9)))
        self._still = 0

    def update(self, speed_mps: float) -> bool:
        """Whether, with this step's speed, the ego has stood still for ``stopped_end_s``."""
        self._still = self._still + 1 if speed_mps <= STOPPED_SPEED_MPS else 0
        return self._still >= self._needed


class Recorder:
    """Rows of TIMESERIES_COLUMNS in one array allocated up front (no growth per step)."""

    def __init__(self, max_steps: int) -> None:
        self._data = np.full((max_steps, len(TIMESERIES_COLUMNS)), np.nan)
        self._n = 0

    def append(self, row: tuple[float, ...]) -> None:
        if self._n >= self._data.shape[0]:
            raise RuntimeError("recorder is full")  # the episode sizes it for max_time_s
        self._data[self._n] = row
        self._n += 1

    def __len__(self) -> int:
        return self._n

    def column(self, name: str) -> np.ndarray:
        return self._data[: self._n, TIMESERIES_COLUMNS.index(name)]

    def array(self) -> np.ndarray:
        """The recorded rows, shape (steps, columns) (a view, not a copy)."""
        return self._data[: self._n]


@dataclass(frozen=True)
class Contact:
    """The first collision of a run: with whom, and which part of the ego touched."""

    vehicle_id: str
    role: Role
    """Role.OBSTACLE or Role.TRAFFIC."""
    kind: ContactSide
    """The part of the ego that touched first."""
    collision: object = None
    """Its core.collisions.Collision (type, initiator, other_lane_change, other_reacted), or None where the
    other's last second is unknown."""


@dataclass(frozen=True)
class RunOutcome:
    """What the episode loop knows at its end, besides the recorded rows."""

    reached_goal: bool
    collided: bool
    sumo_reported_collision: bool
    time_to_goal_s: float
    initial_min_angle_deg: float
    step_s: float = 0.05
    """The recording step [s]: each recorded step stands for this much time."""
    min_gap_obstacle_m: float = math.inf
    min_gap_traffic_m: float = math.inf
    traffic_in_range_steps: int = 0
    contact: Contact | None = None
    crossed_goal: bool = False
    """Whether it crossed the goal line (on the path or not)."""
    stopped: bool = False
    """Whether it ended standing still for ``[scenario] stopped_end_s``."""
    min_ttc_role: Role | None = None
    """The role of the vehicle that held the run's smallest ``ttc_s``; None when it stayed inf."""
    ttc_threshold_s: float = MetricsConfig.ttc_threshold_s
    """[metrics] ttc_threshold_s: ``ttc_below_s`` and ``near_miss`` count time to collision below it [s]."""

    @property
    def end_reason(self) -> EndReason:
        if self.collided:
            return EndReason.COLLISION
        if self.reached_goal:
            return EndReason.GOAL
        if self.crossed_goal:
            return EndReason.GOAL_OFF_PATH
        return EndReason.STOPPED if self.stopped else EndReason.TIMEOUT


def _max_abs(values: np.ndarray) -> float:
    return float(np.max(np.abs(values))) if values.size else math.nan


@dataclass(frozen=True)
class Summary:
    """One run's summary: summary.csv's row (and runs.csv's metrics), a field per column, in the columns' order
    (SUMMARY_COLUMNS is read from these fields). README's Outputs section says what each means. The values keep
    the types the run produced them in (numpy bools and floats among them): ``as_row()`` is what summary.csv
    and runs.csv write."""

    function: str
    reached_goal: bool
    collided: bool
    min_gap_m: float
    max_abs_lat_acc_mps2: float
    max_abs_lat_acc_time_s: float
    max_abs_yaw_rate_dps: float
    max_abs_heading_deg: float
    max_lateral_deviation_m: float
    time_to_goal_s: float
    initial_min_angle_deg: float
    rollover_margin: float
    left_road: bool
    off_road_s: float
    max_off_road_m: float
    forbidden_lane_s: float
    wrong_way_s: float
    min_ttc_s: float
    min_ttc_with_role: str
    """Role.value of the vehicle that held min_ttc_s; empty when it stayed inf."""
    ttc_below_s: float
    near_miss: bool
    min_gap_obstacle_m: float
    min_gap_traffic_m: float
    traffic_in_range_s: float
    collision_with_id: str
    collision_with_role: str
    collision_kind: str
    collision_type: str
    collision_initiator: str
    other_lane_change: bool | None
    """None (an empty cell) without a collision."""
    other_reacted: bool | None
    sumo_reported_collision: bool
    max_sumo_position_error_m: float
    steps: int
    end_reason: str
    """EndReason.value."""
    min_speed_mps: float
    peak_decel_mps2: float
    max_abs_jerk_mps3: float
    stopped_s: float

    def as_row(self) -> dict[str, object]:
        """{column: value} in SUMMARY_COLUMNS' order: the row summary.csv and runs.csv write."""
        return {name: getattr(self, name) for name in SUMMARY_COLUMNS}


SUMMARY_COLUMNS = tuple(f.name for f in fields(Summary))
"""summary.csv's columns: Summary's fields, in order."""


def summarize(function: str, rec: Recorder, outcome: RunOutcome, max_lat_acc_mps2: float) -> Summary:
    """One run's Summary from its records."""
    gaps = rec.column("min_gap_m")
    lat = rec.column("lat_acc_mps2")
    peak_lat = _max_abs(lat)
    errors = rec.column("sumo_position_error_m")
    finite_errors = errors[np.isfinite(errors)]
    dt = outcome.step_s
    off = rec.column("off_road_m")
    off_road_s = float(np.count_nonzero(off > 0.0)) * dt
    forbidden_lane_s = float(np.count_nonzero(rec.column("on_forbidden_lane") > 0.5)) * dt
    wrong_way_s = float(np.count_nonzero(rec.column("wrong_way") > 0.5)) * dt
    contact = outcome.contact
    ttc = rec.column("ttc_s")
    min_ttc = float(ttc.min()) if ttc.size else math.inf
    below = min_ttc < outcome.ttc_threshold_s
    return Summary(
        function=function,
        reached_goal=outcome.reached_goal,
        collided=outcome.collided,
        min_gap_m=float(np.min(gaps)) if gaps.size else math.inf,
        max_abs_lat_acc_mps2=peak_lat,
        max_abs_lat_acc_time_s=float(rec.column("t_s")[int(np.argmax(np.abs(lat)))]) if lat.size else math.nan,
        max_abs_yaw_rate_dps=_max_abs(rec.column("yaw_rate_dps")),
        max_abs_heading_deg=_max_abs(rec.column("heading_deg")),
        max_lateral_deviation_m=_max_abs(rec.column("path_offset_m")),
        time_to_goal_s=outcome.time_to_goal_s,
        initial_min_angle_deg=outcome.initial_min_angle_deg,
        rollover_margin=max_lat_acc_mps2 / peak_lat if peak_lat > 0 else math.inf,
        left_road=off_road_s > 0 or forbidden_lane_s > 0 or wrong_way_s > 0,
        off_road_s=off_road_s,
        max_off_road_m=float(off.max()) if off.size else 0.0,
        forbidden_lane_s=forbidden_lane_s,
        wrong_way_s=wrong_way_s,
        min_ttc_s=min_ttc,
        min_ttc_with_role=(outcome.min_ttc_role.value if outcome.min_ttc_role is not None and math.isfinite(min_ttc)
                           else ""),
        ttc_below_s=float(np.count_nonzero(ttc < outcome.ttc_threshold_s)) * dt,
        near_miss=bool(below and not outcome.collided),
        min_gap_obstacle_m=outcome.min_gap_obstacle_m,
        min_gap_traffic_m=outcome.min_gap_traffic_m,
        traffic_in_range_s=outcome.traffic_in_range_steps * dt,
        collision_with_id=contact.vehicle_id if contact else "",
        collision_with_role=contact.role.value if contact else "",
        collision_kind=contact.kind.value if contact else "",
        **_collision_columns(contact.collision if contact else None),
        sumo_reported_collision=outcome.sumo_reported_collision,
        max_sumo_position_error_m=float(finite_errors.max()) if finite_errors.size else math.nan,
        steps=len(rec),
        end_reason=outcome.end_reason.value,
        **speed_columns(rec.column("speed_mps"), dt),
    )


class SpeedColumns(TypedDict):
    """``speed_columns``' summary columns."""

    min_speed_mps: float
    peak_decel_mps2: float
    max_abs_jerk_mps3: float
    stopped_s: float


class CollisionColumns(TypedDict):
    """``_collision_columns``' summary columns."""

    collision_type: str
    collision_initiator: str
    other_lane_change: bool | None
    other_reacted: bool | None


def speed_columns(speed_mps: np.ndarray, dt_s: float) -> SpeedColumns:
    """min_speed_mps, peak_decel_mps2 (the largest drop of speed per step / dt, 0 if it never drops),
    max_abs_jerk_mps3 (the largest change of that acceleration per step / dt, over the steps whose three
    speeds are all above STOPPED_SPEED_MPS: the step that comes to a standstill, where the bicycle model's
    speed stops at zero, is left out) and stopped_s (steps at most STOPPED_SPEED_MPS x dt), from the
    recorded speeds."""
    if speed_mps.size == 0:
        return {"min_speed_mps": math.nan, "peak_decel_mps2": math.nan, "max_abs_jerk_mps3": math.nan,
                "stopped_s": 0.0}
    accel = np.diff(speed_mps) / dt_s
    jerk = np.diff(accel) / dt_s
    moving = speed_mps > STOPPED_SPEED_MPS
    jerk = jerk[moving[:-2] & moving[1:-1] & moving[2:]] if jerk.size else jerk
    return {"min_speed_mps": float(speed_mps.min()),
            "peak_decel_mps2": float(max(0.0, -accel.min())) if accel.size else 0.0,
            "max_abs_jerk_mps3": float(np.abs(jerk).max()) if jerk.size else 0.0,
            "stopped_s": float(np.count_nonzero(speed_mps <= STOPPED_SPEED_MPS)) * dt_s}


def _collision_columns(collision) -> CollisionColumns:
    """collision_type, collision_initiator (text, empty without a collision), other_lane_change, other_reacted
    (booleans, empty without one)."""
    if collision is None:
        return {"collision_type": "", "collision_initiator": "", "other_lane_change": None, "other_reacted": None}
    return {"collision_type": collision.type.value, "collision_initiator": collision.initiator.value,
            "other_lane_change": bool(collision.other_lane_change), "other_reacted": bool(collision.other_reacted)}
