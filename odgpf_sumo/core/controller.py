"""From the field's chosen heading to steering and throttle commands."""

from __future__ import annotations

import math

from odgpf_sumo.config import ControllerConfig, VehicleConfig
from odgpf_sumo.core.bicycle import BicycleState, Command, steer_for_yaw_rate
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


class TimedController:
    """The controller with the open timing parameters (ControllerConfig.plain is False): one per run.

    ``hold`` turns the field's choice into the heading to steer to: the field picks every
    ``field_period_steps`` steps and that direction in the plane is held in between. ``command``
    is ``command_for`` with a PID heading law (P = 1/tau, plus the I and D terms) and a first-order
    lag on the steering request. ``of`` gives None for the plain controller: the episode then calls
    ``command_for`` as always, at no extra cost.
    """

    def __init__(self, ctrl: ControllerConfig, vehicle: VehicleConfig, dt_s: float) -> None:
        self.ctrl, self.vehicle, self.dt_s = ctrl, vehicle, dt_s
        self._held_rad = 0.0
        self._integral = 0.0
        self._previous: float | None = None
        self._steer = 0.0
        self._alpha = 1.0 - math.exp(-dt_s / ctrl.steer_lag_s) if ctrl.steer_lag_s > 0 else 1.0

    @staticmethod
    def of(ctrl: ControllerConfig, vehicle: VehicleConfig, dt_s: float) -> "TimedController | None":
        return None if ctrl.plain else TimedController(ctrl, vehicle, dt_s)

    def hold(self, k: int, chosen_deg: float, yaw_rad: float) -> float:
        """The heading to steer to at step ``k`` [deg, relative], from the field's ``chosen_deg`` when it refreshes."""
        if k % self.ctrl.field_period_steps == 0:
            self._held_rad = yaw_rad + math.radians(chosen_deg)
            return chosen_deg
        return wrap_deg(math.degrees(self._held_rad - yaw_rad))

    def command(self, chosen_deg: float, state: BicycleState, target_speed_mps: float) -> Command:
        ctrl, dt = self.ctrl, self.dt_s
        error = math.radians(chosen_deg)
        self._integral += error * dt
        rate = 0.0 if self._previous is None else (error - self._previous) / dt
        self._previous = error
        yaw_rate = (error / ctrl.heading_time_constant_s + ctrl.heading_integral_per_s2 * self._integral
                    + ctrl.heading_derivative * rate)
        steer = steer_for_yaw_rate(max(state.speed_mps, 0.1), yaw_rate, self.vehicle)
        self._steer = steer if self._alpha == 1.0 else self._steer + self._alpha * (steer - self._steer)
        accel = ctrl.speed_gain_per_s * (target_speed_mps - state.speed_mps)
        return Command(steer_rad=self._steer, accel_mps2=accel)
