"""The controller seam (core.control): user controllers by reference, checked once, pickled by reference, and
driven in the pure core through the same ``plan``/``act`` as ODG-PF."""

from __future__ import annotations

import math
import pickle
import sys
from pathlib import Path

import numpy as np
import pytest

from odgpf_sumo.config import AttractiveKind, Config
from odgpf_sumo.core.bicycle import BicycleState, Command
from odgpf_sumo.core.control import (
    ControllerDriver,
    ControllerError,
    Observation,
    UserController,
    driver_for,
    resolve_controllers,
)
from odgpf_sumo.core.drive import Driver
from odgpf_sumo.core.geometry import Boxes
from odgpf_sumo.core.path import StraightPath
from odgpf_sumo.core.sections import CoreSections

FIXTURES = Path(__file__).resolve().parents[1] / "fixtures"


@pytest.fixture(autouse=True)
def fixtures_on_path():
    sys.path.insert(0, str(FIXTURES))
    yield
    sys.path.remove(str(FIXTURES))


def test_a_controller_is_resolved_by_reference_and_labelled_by_its_declared_name():
    (spec,) = resolve_controllers(["odgpf", "pursuit_brake:PurePursuit"], CoreSections.of(Config()))
    assert spec.name == "pursuit" and spec.reference == "pursuit_brake:PurePursuit"
    assert spec.entry == "pursuit_brake:PurePursuit" and len(spec.source_sha256) == 64
    assert spec.search_path == str(FIXTURES)
    (named,) = resolve_controllers(["mine=pursuit_brake:PurePursuit"], CoreSections.of(Config()))
    assert named.name == "mine" and named.entry == "mine=pursuit_brake:PurePursuit"
    assert resolve_controllers(["odgpf"], CoreSections.of(Config())) == ()


@pytest.mark.parametrize("entry, message", [
    ("nosuch_module_xyz:Thing", "controller nosuch_module_xyz:Thing: cannot import module nosuch_module_xyz"),
    ("pursuit_brake:Nothing", "has no attribute Nothing"),
    ("mpc", "unknown controller 'mpc'"),
    ("pursuit_brake:Broken", "step must return a core.bicycle.Command"),
    ("linear=pursuit_brake:PurePursuit", "not a built-in function's"),
    ("math:pi", "not callable"),
])
def test_a_bad_controller_is_one_error_line(entry, message):
    with pytest.raises(ControllerError, match=message) as info:
        resolve_controllers([entry], CoreSections.of(Config()))
    assert "\n" not in str(info.value)


def test_two_controllers_of_one_name_are_refused():
    with pytest.raises(ControllerError, match="two controllers are named 'pursuit'"):
        resolve_controllers(["pursuit_brake:PurePursuit", "pursuit_brake:PurePursuit"], CoreSections.of(Config()))


def test_it_travels_by_reference_and_the_receiver_imports_it():
    (spec,) = resolve_controllers(["pursuit_brake:PurePursuit"], CoreSections.of(Config()))
    back = pickle.loads(pickle.dumps(spec))
    assert back.factory is None and back == spec and back.entry == spec.entry == "pursuit_brake:PurePursuit"
    assert type(back.make()).__name__ == "PurePursuit"


def test_a_changed_source_is_refused_by_the_receiver():
    (spec,) = resolve_controllers(["pursuit_brake:PurePursuit"], CoreSections.of(Config()))
    stale = UserController(spec.name, spec.reference, "0" * 64, spec.search_path)
    import odgpf_sumo.core.functions as functions

    functions._CACHE.pop(spec.reference, None)
    with pytest.raises(ControllerError, match="controller pursuit: the source of module pursuit_brake changed"):
        stale.make()


def test_driver_for_gives_odgpf_for_a_function_and_the_seam_for_a_controller():
    assert isinstance(driver_for(AttractiveKind.LINEAR, CoreSections.of(Config())), Driver)
    (spec,) = resolve_controllers(["pursuit_brake:PurePursuit"], CoreSections.of(Config()))
    driver = driver_for(spec, CoreSections.of(Config()))
    assert isinstance(driver, ControllerDriver) and driver.name == "pursuit"


class _Recording:
    """Keeps every observation; drives straight on at the speed it has."""

    def reset(self, context):
        self.context, self.seen = context, []

    def step(self, obs):
        self.seen.append(obs)
        return Command(0.0, 0.0)


def test_the_observation_is_the_scene_in_plain_data():
    config = Config()
    veh = config.vehicle
    spec = UserController("rec", "x:y", factory=_Recording)
    driver = ControllerDriver(spec, CoreSections.of(config))
    path = StraightPath(0.0, 0.0, 0.0, 70.0)
    car = Boxes.of(20.0, 0.0, 0.0, veh.length_m, veh.width_m)
    calls = []
    def velocities():
        return calls.append(1) or (np.array([3.0]), np.array([0.0]))
    plan = driver.plan(0, BicycleState(0.0, 0.0, 0.0, 5.0), path, car, velocities)
    obs = driver.controller.seen[0]
    assert isinstance(obs, Observation) and driver.controller.context.goal_line_m == 70.0
    # the car's rear 20 - 2.395 = 17.605 m from the lidar at the centre; the gap to the ego's front 15.21 m
    assert float(obs.ranges_m.min()) == pytest.approx(17.605)
    assert obs.min_gap_m == pytest.approx(15.21) and plan.min_gap_m == pytest.approx(15.21)
    assert len(obs.obstacles) == 1 and plan.n_obstacles == 1 and math.isnan(plan.chosen_deg)
    assert obs.beam_angles_deg.shape == obs.ranges_m.shape
    assert obs.target_deg == pytest.approx(0.0) and obs.goal_xy == (70.0, 0.0)
    assert calls == []  # the velocities are computed only when read
    assert obs.velocities_xy[0].tolist() == [3.0] and obs.velocities_xy[0].tolist() == [3.0] and calls == [1]
    after = driver.act(BicycleState(0.0, 0.0, 0.0, 5.0), plan.chosen_deg)
    assert after.x_m == pytest.approx(0.25) and after.speed_mps == 5.0  # 5 m/s x 0.05 s, no acceleration


def test_pure_pursuit_with_its_brake_stops_behind_a_parked_car_in_the_pure_core():
    config = Config()
    veh, dt = config.vehicle, config.simulation.step_length_s
    (spec,) = resolve_controllers(["pursuit_brake:PurePursuit"], CoreSections.of(config))
    driver = driver_for(spec, CoreSections.of(config))
    path = StraightPath(0.0, 0.0, 0.0, 70.0)
    car = Boxes.of(30.0, 0.0, 0.0, veh.length_m, veh.width_m)
    state, gaps = BicycleState(0.0, 0.0, 0.0, config.scenario.speed_mps), []
    for k in range(int(10.0 / dt)):
        plan = driver.plan(k, state, path, car)
        gaps.append(plan.min_gap_m)
        state = driver.act(state, plan.chosen_deg)
    # it brakes where the free distance ahead (the car's rear 27.605 m from the centre) falls to the stopping
    # distance at 6 m/s^2 plus half its length and 2 m: 25/12 + 2.395 + 2 = 6.48 m; stopped 5/12 = 2.1 m on
    assert state.speed_mps == 0.0 and min(gaps) > 0.0
    assert 27.605 - 2.395 - state.x_m == pytest.approx(6.48 - 2.395 - 25 / 12, abs=0.3)
