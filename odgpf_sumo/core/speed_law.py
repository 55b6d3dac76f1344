"""Longitudinal control beyond the paper: the speed laws of ``[controller] speed_law`` (docs/method.md, "Speed laws").

The paper's ego holds the scenario's speed (``SpeedLaw.CONSTANT``): then nothing here runs, and the runs are
the paper's, in traffic too. The other two laws set the acceleration the bicycle model integrates:

* ``FREE_DISTANCE``: the speed is at most sqrt(2 a_brake d_free), so that the ego can stop within d_free, the
  lidar's free distance along the chosen heading (the nearest return in a corridor of the ego's width, less
  half the ego's length, the mount's offset and a margin);
* ``FOLLOW``: the Intelligent Driver Model (Treiber, Hennecke & Helbing 2000) toward the nearest vehicle in
  the ego's corridor, at the scenario's speed as its desired speed.

Both are held to [vehicle] max_accel_mps2 / max_decel_mps2 and to [controller] max_jerk_mps3, except the
emergency stop: where the chosen heading has no free distance left (d_free <= 0), full braking at once.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING, Callable

import numpy as np

from odgpf_sumo.config.choices import SpeedLaw
from odgpf_sumo.core.bicycle import BicycleState
from odgpf_sumo.core.geometry import Boxes
from odgpf_sumo.core.sections import CoreSections

if TYPE_CHECKING:  # perception imports this module (Velocities)
    from odgpf_sumo.core.perception import Sensor

STOPPED_SPEED_MPS = 0.05
"""At or below this speed the ego stands still (``stopped_s``, ``[scenario] stopped_end_s``) [m/s]."""


def stopping_speed_limit_mps(free_m: float, brake_decel_mps2: float) -> float:
    """sqrt(2 a_brake d_free): the highest speed from which braking at ``brake_decel_mps2`` stops within
    ``free_m`` (0 where nothing is free) [m/s]."""
    return math.sqrt(2.0 * brake_decel_mps2 * free_m) if free_m > 0.0 else 0.0


def free_distance_m(ranges_m: np.ndarray, angles_deg: np.ndarray, heading_deg: float, range_m: float,
                    corridor_half_width_m: float) -> float:
    """The lidar's free distance along ``heading_deg`` (relative to the ego's heading, like the beams'
    ``angles_deg``): the smallest distance along that heading to a return within ``corridor_half_width_m`` of
    the line from the sensor along it; ``range_m`` (d_max) where there is none [m]."""
    hit = ranges_m < range_m
    if not hit.any():
        return float(range_m)
    phi = np.radians(angles_deg[hit] - heading_deg)
    r = ranges_m[hit]
    along, lateral = r * np.cos(phi), np.abs(r * np.sin(phi))
    inside = (along > 0.0) & (lateral <= corridor_half_width_m)
    return float(along[inside].min()) if inside.any() else float(range_m)


def idm_accel_mps2(speed_mps: float, desired_mps: float, gap_m: float, closing_mps: float, time_gap_s: float,
                   min_gap_m: float, max_accel_mps2: float, comfort_decel_mps2: float, exponent: float) -> float:
    """The IDM's acceleration (Treiber, Hennecke & Helbing 2000, Eqs. 2-3):
    a [1 - (v/v0)^delta - (s*/s)^2], s* = s0 + max(0, v T + v dv / (2 sqrt(a b))); without a leader
    (``gap_m`` inf) only the free-road term. ``closing_mps`` is dv = v - v_leader [m/s^2]."""
    free = 1.0 - (max(speed_mps, 0.0) / desired_mps) ** exponent
    if not math.isfinite(gap_m):
        free_accel: float = max_accel_mps2 * free
        return free_accel
    desired_gap = min_gap_m + max(0.0, speed_mps * time_gap_s
                                  + speed_mps * closing_mps / (2.0 * math.sqrt(max_accel_mps2 * comfort_decel_mps2)))
    accel: float = max_accel_mps2 * (free - (desired_gap / max(gap_m, 1e-3)) ** 2)
    return accel


def corridor_leader(x_m: float, y_m: float, yaw_rad: float, half_length_m: float, half_width_m: float,
                    others: Boxes, vx_mps: np.ndarray, vy_mps: np.ndarray) -> tuple[float, float]:
    """(bumper-to-bumper gap [m], speed along the ego's heading [m/s]) of the nearest vehicle ahead whose
    outline overlaps the ego's corridor (its width, along its heading); (inf, nan) without one."""
    if len(others) == 0:
        return math.inf, math.nan
    c, s = math.cos(yaw_rad), math.sin(yaw_rad)
    dx, dy = others.x_m - x_m, others.y_m - y_m
    along, lateral = dx * c + dy * s, -dx * s + dy * c
    rel = others.yaw_rad - yaw_rad
    half_lat = 0.5 * (others.length_m * np.abs(np.sin(rel)) + others.width_m * np.abs(np.cos(rel)))
    half_lon = 0.5 * (others.length_m * np.abs(np.cos(rel)) + others.width_m * np.abs(np.sin(rel)))
    gap = along - half_length_m - half_lon
    inside = (along > 0.0) & (np.abs(lateral) < half_width_m + half_lat)
    if not inside.any():
        return math.inf, math.nan
    i = int(np.flatnonzero(inside)[np.argmin(gap[inside])])
    return float(gap[i]), float(vx_mps[i] * c + vy_mps[i] * s)


Velocities = Callable[[], tuple[np.ndarray, np.ndarray]] | None
"""The others' velocities (vx, vy) [m/s], computed when asked for; None: they stand still."""


class SpeedControl:
    """One run's longitudinal control for a speed law other than CONSTANT (``of`` gives None for that one):
    holds the last acceleration asked for, for the jerk limit."""

    def __init__(self, sections: CoreSections, sensor: Sensor) -> None:
        lidar = sensor.lidar
        self.ctrl, self.vehicle, self.lidar, self.sensor = sections.controller, sections.vehicle, lidar, sensor
        self.law = sections.controller.speed_law
        self.desired_mps = sections.speed_mps
        self.dt_s = sections.step_s
        veh = sections.vehicle
        self._setback_m = 0.5 * veh.length_m - lidar.mount_x_m + sections.controller.free_margin_m
        self._half_width_m = 0.5 * veh.width_m
        self._previous = 0.0
        self.emergency = False
        """Whether the last step's acceleration was an emergency stop."""

    @staticmethod
    def of(sections: CoreSections, sensor: Sensor) -> "SpeedControl | None":
        """The control of the run's speed law with the perception's ``sensor`` (``lidar.LidarSensor``); None for
        CONSTANT."""
        return None if sections.controller.speed_law is SpeedLaw.CONSTANT else SpeedControl(sections, sensor)

    def free_m(self, state: BicycleState, chosen_deg: float, others: Boxes) -> float:
        """d_free along ``chosen_deg`` (relative) for the ego at ``state`` among ``others`` [m], from the ranges of
        the sensor's last ``sense`` (``Driver.plan``'s, at this state among these others: one cast a step)."""
        return free_distance_m(self.sensor.ranges, self.lidar.angles_deg, chosen_deg, self.lidar.range_m,
                               self._half_width_m) - self._setback_m

    def accel(self, state: BicycleState, chosen_deg: float, gain_per_s: float, others: Boxes,
              velocities: Velocities = None) -> float:
        """The acceleration to ask for this step [m/s^2]."""
        ctrl, veh, v = self.ctrl, self.vehicle, state.speed_mps
        free = self.free_m(state, chosen_deg, others) if math.isfinite(chosen_deg) else -1.0
        self.emergency = free <= 0.0
        if self.emergency:
            self._previous = 0.0 if v <= 0.0 else -veh.max_decel_mps2
            return -veh.max_decel_mps2
        if self.law is SpeedLaw.FREE_DISTANCE:
            limit = stopping_speed_limit_mps(free, ctrl.brake_decel_mps2)
            a = gain_per_s * (min(self.desired_mps, limit) - v)
            if v > limit:  # beyond the limit: the deceleration that stops within d_free, at least
                a = min(a, -v * v / (2.0 * free))
        else:
            vx, vy = velocities() if velocities is not None else (np.zeros(len(others)), np.zeros(len(others)))
            gap, lead = corridor_leader(state.x_m, state.y_m, state.yaw_rad, 0.5 * veh.length_m,
                                        0.5 * veh.width_m, others, vx, vy)
            a = idm_accel_mps2(v, self.desired_mps, gap, v - lead if math.isfinite(gap) else 0.0,
                               ctrl.idm_time_gap_s, ctrl.idm_min_gap_m, ctrl.idm_max_accel_mps2,
                               ctrl.idm_comfort_decel_mps2, ctrl.idm_exponent)
        a = max(-veh.max_decel_mps2, min(veh.max_accel_mps2, a))
        step = ctrl.max_jerk_mps3 * self.dt_s
        a = max(self._previous - step, min(self._previous + step, a))
        self._previous = 0.0 if v <= 0.0 and a < 0.0 else a  # standing, a braking request brakes nothing
        return a
