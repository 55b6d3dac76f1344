"""The environment's spaces: the observation built from the controller seam's ``Observation``, and the action
mapped to the seam's ``Command`` within the ``[vehicle]`` limits (docs/gym.md, "Spaces").

Both are float64, so that a command mapped to an action and back is the same command to the last few bits
(the ODG-PF policy through the environment reproduces ``run_scenario``'s trajectory to 1e-9).
"""

from __future__ import annotations

import math
from typing import NamedTuple

import gymnasium
import numpy as np

from odgpf_sumo.config import Config, VehicleConfig
from odgpf_sumo.core.bicycle import Command
from odgpf_sumo.core.control import Observation
from odgpf_sumo.core.lidar import beam_angles_deg

SCALARS = ("speed_mps", "steer_rad", "heading_error_rad", "lateral_offset_m", "goal_distance_m")
"""The observation's one-value entries besides ``ranges_m``, in the order ``flat`` puts them after the ranges."""


def observation_space(config: Config) -> gymnasium.spaces.Dict:
    """``ranges_m`` (every configured beam, [0, lidar.range_m]), ``speed_mps``, ``steer_rad`` (within
    +-vehicle.max_steer_deg), ``heading_error_rad`` ([-pi, pi], counter-clockwise from the path's heading),
    ``lateral_offset_m`` (left of the path positive), ``goal_distance_m`` (along the path to the goal line,
    negative past it); each a float64 Box, the scalars of shape (1,), bounded by what the ego can reach in an
    episode (``reach``)."""
    beams = len(beam_angles_deg(config.lidar.fov_deg, config.lidar.resolution_deg))
    steer = math.radians(config.vehicle.max_steer_deg)
    top_mps, reach_m = reach(config)
    goal_line_m = config.scenario.goal_distance_m - config.scenario.goal_tolerance_m

    def one(low: float, high: float) -> gymnasium.spaces.Box:
        return gymnasium.spaces.Box(low, high, shape=(1,), dtype=np.float64)

    return gymnasium.spaces.Dict({
        "ranges_m": gymnasium.spaces.Box(0.0, float(config.lidar.range_m), shape=(beams,), dtype=np.float64),
        "speed_mps": one(0.0, top_mps),
        "steer_rad": one(-steer, steer),
        "heading_error_rad": one(-math.pi, math.pi),
        "lateral_offset_m": one(-reach_m, reach_m),
        "goal_distance_m": one(goal_line_m - reach_m, goal_line_m + reach_m),
    })


def reach(config: Config) -> tuple[float, float]:
    """(the highest speed [m/s], the farthest distance [m]) the ego can reach in one episode: from the scenario's
    speed at ``[vehicle] max_accel_mps2`` for ``[scenario] max_time_s``; the observation's finite bounds."""
    v0, a, t = config.scenario.speed_mps, config.vehicle.max_accel_mps2, config.scenario.max_time_s
    return v0 + a * t, v0 * t + 0.5 * a * t * t


def observe(observation: Observation, goal_line_m: float) -> dict[str, np.ndarray]:
    """The environment's observation of one step of the seam's ``observation``; ``goal_line_m``: where along the
    path the run reaches the goal (the path's length less ``[scenario] goal_tolerance_m``)."""
    state, path = observation.state, observation.path
    s_m, offset_m = path.to_path_frame(state.x_m, state.y_m)
    heading = math.remainder(state.yaw_rad - path.heading_rad, 2.0 * math.pi)
    return {
        "ranges_m": np.array(observation.ranges_m, dtype=np.float64),
        "speed_mps": np.array([state.speed_mps]),
        "steer_rad": np.array([state.steer_rad]),
        "heading_error_rad": np.array([heading]),
        "lateral_offset_m": np.array([offset_m]),
        "goal_distance_m": np.array([goal_line_m - s_m]),
    }


def flat(observed: dict[str, np.ndarray]) -> np.ndarray:
    """The observation as one vector: the ranges, then ``SCALARS`` in order (what
    ``gymnasium.wrappers.FlattenObservation`` gives, in the Dict's sorted-key order, is another order)."""
    return np.concatenate([observed["ranges_m"], *(observed[k] for k in SCALARS)])


class ActionLimits(NamedTuple):
    """The physical values of an action of +-1 (``[vehicle]``)."""

    max_steer_rad: float
    max_accel_mps2: float
    max_decel_mps2: float

    @staticmethod
    def of(vehicle: VehicleConfig) -> ActionLimits:
        return ActionLimits(math.radians(vehicle.max_steer_deg), vehicle.max_accel_mps2, vehicle.max_decel_mps2)


def action_space() -> gymnasium.spaces.Box:
    """Two values in [-1, 1], float64: the requested road-wheel angle (+1: ``max_steer_deg`` to the left) and the
    requested longitudinal acceleration (+1: ``max_accel_mps2``, -1: ``max_decel_mps2`` of braking)."""
    return gymnasium.spaces.Box(-1.0, 1.0, shape=(2,), dtype=np.float64)


def to_command(action, limits: ActionLimits) -> Command:
    """The seam's ``Command`` of ``action`` (clipped to [-1, 1]; the bicycle model then limits the steering rate
    and keeps the speed non-negative, as for any controller)."""
    try:
        steer, accel = (float(v) for v in np.ravel(action))
    except (TypeError, ValueError):
        steer = accel = math.nan
    if not (math.isfinite(steer) and math.isfinite(accel)):
        raise ValueError(f"an action is two finite numbers (steering, acceleration), got {action!r}")
    steer, accel = min(1.0, max(-1.0, steer)), min(1.0, max(-1.0, accel))
    return Command(steer * limits.max_steer_rad,
                   accel * (limits.max_accel_mps2 if accel >= 0.0 else limits.max_decel_mps2))


def to_action(command: Command, limits: ActionLimits) -> np.ndarray:
    """The action that ``to_command`` maps back to ``command`` (clipped to the limits, which the bicycle model
    would clip it to anyway)."""
    steer = command.steer_rad / limits.max_steer_rad
    accel = command.accel_mps2 / (limits.max_accel_mps2 if command.accel_mps2 >= 0.0 else limits.max_decel_mps2)
    return np.array([min(1.0, max(-1.0, steer)), min(1.0, max(-1.0, accel))])


__all__ = ["SCALARS", "ActionLimits", "action_space", "flat", "observation_space", "observe", "reach", "to_action",
           "to_command"]
