"""The ego's driver for one run, in the pure core: the heading the field picks (held by the controller's
timing) and the bicycle step that steers to it.

The SUMO episode (sim/episode.py), the placement's dry run (sim/manoeuvre.py) and the calibration's
pure-core run (sim/core_run.py) all drive the ego through one ``Driver``, so they cannot drift apart:
each step ``plan`` (target bearing, perception, the timing's hold), then ``act`` (command, bicycle step).
"""

from __future__ import annotations

from typing import NamedTuple

from odgpf_sumo.core.bicycle import BicycleState, Command, step
from odgpf_sumo.core.controller import TimedController, command_for, target_bearing_deg
from odgpf_sumo.core.geometry import Boxes
from odgpf_sumo.core.path import StraightPath
from odgpf_sumo.core.perception import Perception
from odgpf_sumo.core.sections import CoreSections
from odgpf_sumo.core.speed_law import SpeedControl, Velocities


class Plan(NamedTuple):
    """One step's sensing and choice."""

    min_gap_m: float
    """The ego's smallest outline gap to the others [m]."""
    n_obstacles: int
    """Detections the lidar's clustering found [-]."""
    chosen_deg: float
    """The heading to steer to, relative to the ego's [deg] (after the timing's hold)."""
    target_deg: float
    """The attractive field's target direction, relative to the ego's heading [deg]."""


class Driver:
    """``perception``'s choices turned into the ego's motion with the run's controller, vehicle, speed and step
    (``sections``). Holds the timing's state (``TimedController``), so one per run."""

    def __init__(self, perception: Perception, sections: CoreSections) -> None:
        veh, dt = sections.vehicle, sections.step_s
        self.perception = perception
        self.timed = TimedController.of(sections.controller, veh, dt)
        """None: the plain controller (docs/method.md, step 5)."""
        self._controller, self._vehicle, self._dt_s = sections.controller, veh, dt
        self._speed_mps = sections.speed_mps
        self._lookahead_m = sections.controller.lookahead_m
        self.speed = SpeedControl.of(sections, perception.sensor)
        """The speed law's control (core.speed_law); None: the paper's constant speed, nothing extra per step."""
        self._seen: tuple[Boxes, Velocities] = (Boxes.empty(), None)

    @property
    def name(self) -> str:
        """The run's label in the CSV files: the attractive function's name."""
        return self.perception.name

    def plan(self, k: int, state: BicycleState, path: StraightPath, others: Boxes,
             velocities: Velocities = None) -> Plan:
        """Step ``k``'s target, sensing and chosen heading for the ego at ``state`` among ``others`` (whose
        ``velocities`` a speed law may ask for)."""
        target = target_bearing_deg(state, path, self._lookahead_m)
        min_gap, n_obstacles, chosen = self.perception.step(state.x_m, state.y_m, state.yaw_rad, others, target,
                                                            velocities, state.speed_mps)
        if self.timed is not None:
            chosen = self.timed.hold(k, chosen, state.yaw_rad)
        if self.speed is not None:
            self._seen = (others, velocities)
        return Plan(min_gap, n_obstacles, chosen, target)

    def command(self, state: BicycleState, chosen_deg: float) -> Command:
        """The command that steers to ``chosen_deg`` (relative) at the scenario's speed (or at the speed law's
        acceleration). Advances the timing's and the speed law's state: call it once per step."""
        command = (command_for(chosen_deg, state, self._speed_mps, self._controller, self._vehicle)
                   if self.timed is None else self.timed.command(chosen_deg, state, self._speed_mps))
        if self.speed is not None:
            accel = self.speed.accel(state, chosen_deg, self._controller.speed_gain_per_s, *self._seen)
            command = Command(command.steer_rad, accel)
        return command

    def act(self, state: BicycleState, chosen_deg: float) -> BicycleState:
        """The ego's state one step on under ``command(state, chosen_deg)``."""
        return step(state, self.command(state, chosen_deg), self._vehicle, self._dt_s)
