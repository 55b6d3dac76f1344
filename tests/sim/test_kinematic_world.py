"""The kinematic world (core.world): parked, moving and cutting-in obstacles at hand-worked positions, the one
cut-in law SUMO's cut-ins share, and the step loop through it (sim/rollout.py) stepped from outside."""

from __future__ import annotations

import gc
import math
import weakref
from dataclasses import replace

import numpy as np
import pytest

from odgpf_sumo.config import AttractiveKind, Config
from odgpf_sumo.config.obstacles import Direction, ObstacleConfig, Side
from odgpf_sumo.core.bicycle import BicycleState, Command
from odgpf_sumo.core.world import KinematicObstacle, KinematicWorld, cut_in_progress
from odgpf_sumo.sim.manoeuvre import ONCOMING_LANE_M, dry_run, dry_run_world
from odgpf_sumo.sim.metrics import EndReason
from odgpf_sumo.sim.obstacles import CutIns

EGO = BicycleState(0.0, 0.0, 0.0, 5.0)


def test_the_cut_in_law_is_a_cosine_ramp():
    assert cut_in_progress(1.0, 2.0, 3.0) == 0.0  # not yet
    assert cut_in_progress(2.0, 2.0, 3.0) == 0.0
    # a quarter of the way in time: (1 - cos(pi / 4)) / 2
    assert cut_in_progress(2.75, 2.0, 3.0) == pytest.approx(0.14644660940672624, abs=1e-15)
    assert cut_in_progress(3.5, 2.0, 3.0) == pytest.approx(0.5, abs=1e-15)
    assert cut_in_progress(5.0, 2.0, 3.0) == 1.0
    assert cut_in_progress(9.0, 2.0, 3.0) == 1.0


def test_a_parked_world_returns_the_same_boxes_and_no_velocities():
    world = KinematicWorld([KinematicObstacle("obstacle", 20.0, 0.5, 0.0, 4.79, 2.0)])
    first = world.observe()
    world.advance(EGO, 3.0)
    assert world.observe().boxes is first.boxes  # nothing rebuilt
    assert (first.boxes.x_m[0], first.boxes.y_m[0]) == (20.0, 0.5)
    assert first.velocities_xy is None and first.ids == ("obstacle",) and first.ego_pose is None
    assert world.vehicle_count() == 2 and not world.ego_collided() and world.frames is None


def test_a_moving_and_a_cutting_in_obstacle_where_they_should_be():
    """A slow lead 30 m ahead at 2 m/s; an oncoming car 60 m ahead, 3.5 m left, at 4 m/s; a car 20 m ahead at
    3 m/s that cuts in from the lane 3.5 m to the right at t = 2 s over 3 s."""
    obstacles = (ObstacleConfig(distance_m=30.0, offset_m=0.0, speed_mps=2.0),
                 ObstacleConfig(distance_m=60.0, offset_m=0.0, speed_mps=4.0, direction=Direction.ONCOMING),
                 ObstacleConfig(distance_m=20.0, offset_m=0.0, speed_mps=3.0, cut_in_at_s=2.0,
                                cut_in_from=Side.RIGHT, cut_in_duration_s=3.0))
    world = dry_run_world(obstacles, Config().vehicle)
    assert world.ids == ("obstacle", "obstacle1", "obstacle2")
    expected = {  # t: (lead x, oncoming x, cut-in x, cut-in y)
        0.0: (30.0, 60.0, 20.0, -3.5),
        2.0: (34.0, 52.0, 26.0, -3.5),
        3.5: (37.0, 46.0, 30.5, -1.75),  # half-way in time: half-way across
        5.0: (40.0, 40.0, 35.0, 0.0),
        7.0: (44.0, 32.0, 41.0, 0.0),
    }
    for t, (lead, oncoming, cut_x, cut_y) in expected.items():
        world.advance(EGO, t)
        b = world.observe().boxes
        assert b.x_m == pytest.approx([lead, oncoming, cut_x], abs=1e-12), t
        assert b.y_m == pytest.approx([0.0, ONCOMING_LANE_M, cut_y], abs=1e-12), t
        assert b.yaw_rad == pytest.approx([0.0, math.pi, 0.0])
    seen = world.observe()
    vx, vy = seen.velocities_xy()
    assert list(vx) == [2.0, -4.0, 3.0] and list(vy) == [0.0, 0.0, 0.0]
    assert seen.speed_mps == pytest.approx([2.0, 4.0, 3.0])  # along each one's heading


class _Lateral:
    """A stand-in Simulation that records set_lateral."""

    def __init__(self) -> None:
        self.calls = []

    def set_lateral(self, vehicle_id, lateral_m, lane_index=None):
        self.calls.append((vehicle_id, lateral_m, lane_index))


def test_sumo_cut_ins_move_by_the_same_law():
    cfg = ObstacleConfig(distance_m=20.0, speed_mps=3.0, cut_in_at_s=2.0, cut_in_from=Side.RIGHT,
                         cut_in_duration_s=3.0)

    class Placed:  # the PlacedObstacle fields CutIns reads
        vehicle_id, config, lateral_m, cut_in_shift_m, cut_in_lane_index = "obstacle", cfg, 0.0, 3.2, 1

    sim, cut = _Lateral(), CutIns((Placed(),))
    for t in (1.0, 2.75, 3.8, 5.0):
        cut.step(sim, t)
    # 2.75 s: 3.2 * 0.1464... across, still in its start lane; 3.8 s (0.6 of the time): (1 + cos(0.4 pi)) / 2 =
    # 0.6545 of 3.2 m, past half-way: its lane changes and the offset is from the target lane's centre,
    # 2.0944 - 3.2; 5 s: on the target lane's centre; then it is done
    assert [c[0] for c in sim.calls] == ["obstacle"] * 3
    assert sim.calls[0][1] == pytest.approx(3.2 * 0.14644660940672624, abs=1e-12) and sim.calls[0][2] is None
    assert sim.calls[1][1] == pytest.approx(3.2 * 0.6545084971874737 - 3.2, abs=1e-12) and sim.calls[1][2] == 1
    assert sim.calls[2][1] == pytest.approx(0.0, abs=1e-12) and sim.calls[2][2] is None
    assert not cut


def _cut_in_config() -> Config:
    cfg = Config()
    ob = ObstacleConfig(distance_m=20.0, speed_mps=3.0, cut_in_at_s=2.0, cut_in_from=Side.RIGHT)
    return replace(cfg, scenario=replace(cfg.scenario, obstacles=(ob,)))


def test_the_loop_through_the_kinematic_world_steps_as_it_runs():
    cfg = _cut_in_config()
    whole = dry_run(AttractiveKind.LINEAR, cfg).run()
    stepped = dry_run(AttractiveKind.LINEAR, cfg)
    stepped.reset()
    while not stepped.done:
        stepped.step(stepped.driver_command())
    assert np.allclose(stepped.finish().timeseries, whole.timeseries, rtol=0.0, atol=1e-9, equal_nan=True)
    assert stepped.end_reason.value == whole.summary.end_reason
    assert stepped.end_reason in (EndReason.GOAL, EndReason.COLLISION)
    # the world was advanced to each step's time: the cut-in 3 m/s from 20 m ahead
    dt = cfg.simulation.step_length_s
    assert stepped.world.observe().boxes.x_m[0] == pytest.approx(20.0 + 3.0 * stepped.k * dt, abs=1e-9)


def test_an_overriding_command_in_the_kinematic_world():
    cfg = _cut_in_config()
    veh, dt = cfg.vehicle, cfg.simulation.step_length_s
    rollout = dry_run(AttractiveKind.LINEAR, cfg)
    rollout.reset()
    view = rollout.step(Command(0.0, -veh.max_decel_mps2))
    assert view.state.speed_mps == pytest.approx(5.0 - veh.max_decel_mps2 * dt, abs=1e-12)
    # mean speed over the step, straight on: x = (5 + v1) / 2 dt
    assert view.state.x_m == pytest.approx(0.5 * (5.0 + view.state.speed_mps) * dt, abs=1e-12)
    with pytest.raises(RuntimeError):
        dry_run(AttractiveKind.LINEAR, cfg).step()  # before reset


def test_a_finished_rollout_is_freed_at_once():
    """No reference cycle is left (the loop's generator is dropped at the end): a run's steps and boxes go with
    the rollout, not at the garbage collector's next pass."""
    gc.disable()
    try:
        rollout = dry_run(AttractiveKind.LINEAR, _cut_in_config())
        rollout.run()
        ref = weakref.ref(rollout)
        del rollout
        assert ref() is None
    finally:
        gc.enable()
