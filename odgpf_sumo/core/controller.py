"""From the field's chosen heading to steering and throttle commands."""

from __future__ import annotations

import math

from odgpf_sumo.core.bicycle import BicycleState, Command, steer_for_yaw_rate
from odgpf_sumo.config import ControllerConfig, VehicleConfig
from odgpf_sumo.core.path import StraightPath


def wrap_deg(angle_deg: float) -> float:
    """Angle wrapped to [-180, 180) [deg]."""
    return (angle_deg + 180.0) % 360.0 - 180.0


def target_bearing_deg(state: BicycleState, path: StraightPath, lookahead_m: float) -> float:
    """Direction of the tracking point, relative to the heading [deg, counter-clockwise].

    The tracking point lies on the reference path ``lookahead_m`` ahead of the
    vehicle's projection onto it, and never beyond the goal.
    """
    s, _ = path.to_path_frame(state.x_m, state.y_m)
    tx, ty = path.point_at(min(s + lookahead_m, path.length_m))
    bearing = math.degrees(math.atan2(ty - state.y_m, tx - state.x_m) - state.yaw_rad)
    return wrap_deg(bearing)


def command_for(
    chosen_deg: float, state: BicycleState, target_speed_mps: float, ctrl: ControllerConfig, vehicle: VehicleConfig
) -> Command:
    """Steer so that the heading closes on ``chosen_deg`` (relative) in one time constant.

    The requested yaw rate is chosen/tau; the road-wheel angle that gives it
    follows from the bicycle model. Speed is proportional control.
    """
    yaw_rate = math.radians(chosen_deg) / ctrl.heading_time_constant_s
    steer = steer_for_yaw_rate(max(state.speed_mps, 0.1), yaw_rate, vehicle)
    accel = ctrl.speed_gain_per_s * (target_speed_mps - state.speed_mps)
    return Command(steer_rad=steer, accel_mps2=accel)
