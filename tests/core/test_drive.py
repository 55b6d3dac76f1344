"""The Driver: its plan is perception's choice (held by the timing), its act the bicycle step of the command."""

from __future__ import annotations

import math
from dataclasses import replace

import pytest

from odgpf_sumo.config import AttractiveKind, Config
from odgpf_sumo.core.bicycle import BicycleState, step
from odgpf_sumo.core.controller import command_for
from odgpf_sumo.core.drive import Driver
from odgpf_sumo.core.geometry import Boxes
from odgpf_sumo.core.path import StraightPath
from odgpf_sumo.core.perception import Perception
from odgpf_sumo.core.sections import CoreSections


def test_an_empty_road_plans_straight_at_the_target_and_acts_as_the_plain_controller():
    config = Config()
    driver = Driver(Perception.of(AttractiveKind.LINEAR, CoreSections.of(config)), CoreSections.of(config))
    assert driver.timed is None  # the defaults are the plain controller
    path = StraightPath(0.0, 0.0, 0.0, 70.0)
    state = BicycleState(0.0, 1.0, 0.0, config.scenario.speed_mps)  # 1 m left of the path, heading along it
    plan = driver.plan(0, state, path, Boxes.empty())
    # the target: 20 m ahead on the path, 1 m to the right: atan(1/20) = 2.862 deg clockwise
    assert plan.target_deg == pytest.approx(-math.degrees(math.atan2(1.0, 20.0)), abs=1e-9)
    assert plan.n_obstacles == 0 and math.isinf(plan.min_gap_m)
    assert plan.chosen_deg == pytest.approx(plan.target_deg, abs=0.05)  # no obstacle: the attractive minimum
    expected = step(state, command_for(plan.chosen_deg, state, config.scenario.speed_mps, config.controller,
                                       config.vehicle), config.vehicle, config.simulation.step_length_s)
    assert driver.act(state, plan.chosen_deg) == expected


def test_the_timing_holds_the_chosen_direction_between_field_updates():
    config = Config()
    config = replace(config, controller=replace(config.controller, field_period_steps=4))
    driver = Driver(Perception.of(AttractiveKind.LINEAR, CoreSections.of(config)), CoreSections.of(config))
    path = StraightPath(0.0, 0.0, 0.0, 70.0)
    state = BicycleState(0.0, 1.0, 0.0, config.scenario.speed_mps)
    first = driver.plan(0, state, path, Boxes.empty()).chosen_deg
    turned = replace(state, yaw_rad=math.radians(1.0))  # the ego turned 1 deg left since
    # step 1 is not a field update: the same direction in the plane, 1 deg more to the right of the ego
    assert driver.plan(1, turned, path, Boxes.empty()).chosen_deg == pytest.approx(first - 1.0, abs=1e-9)
