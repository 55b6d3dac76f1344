"""The environment's pure parts, without SUMO: spaces, the observation of a seam Observation, the action's
mapping to a Command, the reward's terms, the settings, the registration."""

from __future__ import annotations

import math
import subprocess
import sys
from dataclasses import replace

import numpy as np
import pytest

gymnasium = pytest.importorskip("gymnasium", reason="the [gym] extra (gymnasium) is not installed")

from odgpf_sumo.config import Config, VehicleConfig  # noqa: E402
from odgpf_sumo.core.bicycle import BicycleState, Command  # noqa: E402
from odgpf_sumo.core.control import Observation  # noqa: E402
from odgpf_sumo.core.geometry import Boxes  # noqa: E402
from odgpf_sumo.core.lidar import Detections  # noqa: E402
from odgpf_sumo.core.path import StraightPath  # noqa: E402
from odgpf_sumo.env import ENV_ID, EnvConfig, RewardConfig  # noqa: E402
from odgpf_sumo.env.reward import Motion, jerk_mps3, step_reward  # noqa: E402
from odgpf_sumo.env.spaces import ActionLimits, action_space, flat, observation_space, observe, to_action, to_command  # noqa: E402
from odgpf_sumo.env.stepping import end_of  # noqa: E402
from odgpf_sumo.errors import ConfigError  # noqa: E402
from odgpf_sumo.sim.metrics import EndReason  # noqa: E402


def _observation(state: BicycleState, path: StraightPath, ranges) -> Observation:
    return Observation(3, 0.15, state, path, 0.0, Boxes.empty(), np.asarray(ranges, dtype=float),
                       np.array([-90.0, 0.0, 90.0]), Detections.empty(), 5.0)


def test_the_observation_space_has_every_configured_beam_and_the_vehicle_s_steering_limit():
    space = observation_space(Config())
    assert space["ranges_m"].shape == (720,)  # 360 deg at 0.5 deg
    assert space["ranges_m"].high.max() == 70.0 and space["ranges_m"].low.min() == 0.0
    assert space["steer_rad"].high[0] == pytest.approx(math.radians(35.0))
    assert space["heading_error_rad"].low[0] == -math.pi
    # the farthest the ego gets in 60 s from 5 m/s at 3 m/s^2: 5 * 60 + 3 * 60^2 / 2 = 5700 m, at 185 m/s
    assert space["speed_mps"].high[0] == 185.0 and space["lateral_offset_m"].high[0] == 5700.0
    assert (space["goal_distance_m"].low[0], space["goal_distance_m"].high[0]) == (70.0 - 5700.0, 70.0 + 5700.0)
    # a 90 deg lidar at 1 deg: 91 beams (-45 .. 45 inclusive)
    narrow = replace(Config(), lidar=replace(Config().lidar, fov_deg=90.0, resolution_deg=1.0))
    assert observation_space(narrow)["ranges_m"].shape == (91,)


def test_observe_works_the_path_frame_out_by_hand():
    # a path from (10, 20) heading 90 deg (north), 70 m long; the ego 30 m along it, 1.5 m to its left (west),
    # heading 100 deg: heading error +10 deg, goal line at 70 - 2 = 68 m, 38 m to go
    path = StraightPath(10.0, 20.0, math.pi / 2, 70.0)
    state = BicycleState(10.0 - 1.5, 50.0, math.radians(100.0), 4.0, steer_rad=0.1)
    seen = observe(_observation(state, path, [3.0, 70.0, 12.5]), goal_line_m=68.0)
    assert seen["ranges_m"].tolist() == [3.0, 70.0, 12.5]
    assert seen["speed_mps"][0] == 4.0 and seen["steer_rad"][0] == 0.1
    assert seen["heading_error_rad"][0] == pytest.approx(math.radians(10.0), abs=1e-12)
    assert seen["lateral_offset_m"][0] == pytest.approx(1.5, abs=1e-12)
    assert seen["goal_distance_m"][0] == pytest.approx(38.0, abs=1e-12)
    assert flat(seen).tolist() == pytest.approx([3.0, 70.0, 12.5, 4.0, 0.1, math.radians(10.0), 1.5, 38.0])


def test_the_heading_error_wraps_into_minus_pi_to_pi():
    path = StraightPath(0.0, 0.0, math.radians(170.0), 50.0)
    state = BicycleState(0.0, 0.0, math.radians(-170.0), 5.0)  # 20 deg counter-clockwise of the path
    seen = observe(_observation(state, path, [1.0, 1.0, 1.0]), 50.0)
    assert seen["heading_error_rad"][0] == pytest.approx(math.radians(20.0), abs=1e-12)


def test_actions_map_to_commands_within_the_vehicle_s_limits():
    limits = ActionLimits.of(VehicleConfig())  # 35 deg, +3 m/s^2, -6 m/s^2
    assert to_command([1.0, 1.0], limits) == Command(math.radians(35.0), 3.0)
    assert to_command([-0.5, -0.5], limits) == Command(-0.5 * math.radians(35.0), -3.0)
    assert to_command([7.0, -9.0], limits) == Command(math.radians(35.0), -6.0)  # clipped to the Box
    assert action_space().contains(np.array([0.2, -1.0]))
    with pytest.raises(ValueError):
        to_command([0.0, math.nan], limits)
    with pytest.raises(ValueError):
        to_command([0.0], limits)


def test_a_command_maps_to_an_action_and_back_to_itself():
    limits = ActionLimits.of(VehicleConfig())
    for command in (Command(0.123, 1.7), Command(-0.3, -4.2), Command(0.0, 0.0)):
        back = to_command(to_action(command, limits), limits)
        assert back.steer_rad == pytest.approx(command.steer_rad, abs=1e-15)
        assert back.accel_mps2 == pytest.approx(command.accel_mps2, abs=1e-15)
    # beyond the limits: the limit, which the bicycle model would have clipped it to anyway
    assert to_command(to_action(Command(1.5, -20.0), limits), limits) == Command(math.radians(35.0), -6.0)


def test_the_reward_terms_by_hand():
    w = RewardConfig(progress_per_m=2.0, collision=50.0, leave_road=30.0, off_road_per_m_s=4.0, jerk_per_mps3_s=0.5)
    dt = 0.05
    # two steps at 5 -> 5.1 m/s, then 5.1 -> 5.3: accelerations 2 and 4 m/s^2, jerk (4 - 2) / 0.05 = 40 m/s^3
    m0 = Motion(10.0, 5.0)
    terms1, m1 = step_reward(w, m0, 10.25, 5.1, 0.0, False, False, dt)
    assert terms1.progress == pytest.approx(0.5) and terms1.jerk == 0.0  # one acceleration only: no jerk yet
    assert m1.accel_mps2 == pytest.approx(2.0)
    terms2, m2 = step_reward(w, m1, 10.5, 5.3, 0.2, True, True, dt)
    assert jerk_mps3(m1, m2, dt) == pytest.approx(40.0)
    assert terms2.jerk == pytest.approx(-0.5 * 40.0 * dt)  # -1
    assert terms2.off_road == pytest.approx(-4.0 * 0.2 * dt)  # -0.04
    assert terms2.collision == -50.0 and terms2.leave_road == -30.0
    assert terms2.total == pytest.approx(0.5 - 50.0 - 30.0 - 0.04 - 1.0)


def test_no_jerk_at_a_standstill():
    dt = 0.05
    m1 = Motion(0.0, 0.0).after(0.0, 0.0, dt)  # standing: 0 -> 0
    m2 = m1.after(0.01, 0.2, dt)  # starting off: 0 -> 0.2 (one of the three speeds is a standstill)
    assert jerk_mps3(m1, m2, dt) == 0.0


def test_the_loop_s_ends_are_terminal_or_cuts():
    assert end_of(EndReason.GOAL) == ("goal", True)
    assert end_of(EndReason.COLLISION) == ("collision", True)
    assert end_of(EndReason.GOAL_OFF_PATH).terminated
    assert end_of(EndReason.TIMEOUT) == ("timeout", False)
    assert end_of(EndReason.STOPPED) == ("stopped", False)
    assert end_of(None) is None  # the run goes on


def test_env_settings_from_a_mapping_and_their_errors():
    s = EnvConfig.of({"end_off_road": False, "reward": {"collision": 10.0}})
    assert s == EnvConfig(end_off_road=False, reward=RewardConfig(collision=10.0))
    assert EnvConfig.of(None) == EnvConfig()
    assert s.as_dict()["reward"]["collision"] == 10.0
    with pytest.raises(ConfigError, match="unknown env key 'end_offroad'"):
        EnvConfig.of({"end_offroad": False})
    with pytest.raises(ConfigError, match="unknown env.reward key 'colision'"):
        EnvConfig.of({"reward": {"colision": 1.0}})
    with pytest.raises(ConfigError, match="env.reward.collision must be a non-negative number"):
        RewardConfig(collision=-1.0)
    with pytest.raises(ConfigError, match="true or false"):
        EnvConfig(end_off_road="no")


def test_make_by_module_and_id_registers_in_a_fresh_process():
    # gymnasium.make("odgpf_sumo.env:odgpf_sumo/Avoidance-v0") imports the package itself (as a vector env's
    # child does); nothing starts SUMO before reset
    code = ("import gymnasium\n"
            f"env = gymnasium.make('odgpf_sumo.env:{ENV_ID}', network='square_crossroad', traffic=0)\n"
            "print(env.spec.id, env.observation_space['ranges_m'].shape, env.unwrapped.stepper.sim)\n")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True, timeout=120)
    assert out.stdout.split() == [ENV_ID, "(720,)", "None"]
