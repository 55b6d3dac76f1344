"""The speed laws (core.speed_law) against hand-worked stopping distances, IDM accelerations and gaps, and the
run's end reason and speed columns (sim.metrics)."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

from odgpf_sumo.config import Config, SpeedLaw
from odgpf_sumo.core.bicycle import BicycleState
from odgpf_sumo.core.geometry import Boxes
from odgpf_sumo.core.lidar import LidarSensor
from odgpf_sumo.core.sections import CoreSections
from odgpf_sumo.core.speed_law import (
    SpeedControl,
    corridor_leader,
    free_distance_m,
    idm_accel_mps2,
    stopping_speed_limit_mps,
)
from odgpf_sumo.sim.metrics import EndReason, RunOutcome, StillTimer, speed_columns

IDM = dict(time_gap_s=1.5, min_gap_m=2.0, max_accel_mps2=0.73, comfort_decel_mps2=1.67, exponent=4.0)


def _config(law: SpeedLaw, speed_mps: float = 10.0) -> Config:
    c = Config()
    return replace(c, controller=replace(c.controller, speed_law=law),
                   scenario=replace(c.scenario, speed_mps=speed_mps))


def test_the_stopping_speed_limit_is_sqrt_2_a_d():
    assert stopping_speed_limit_mps(20.0, 6.0) == pytest.approx(math.sqrt(240.0))  # 15.49 m/s
    assert stopping_speed_limit_mps(20.0, 6.0) == pytest.approx(15.4919334, abs=1e-6)
    # from 15.49 m/s at 6 m/s^2 the ego stops in v^2 / (2 a) = 240 / 12 = 20 m
    assert stopping_speed_limit_mps(20.0, 6.0) ** 2 / (2 * 6.0) == pytest.approx(20.0)
    assert stopping_speed_limit_mps(3.125, 4.0) == pytest.approx(5.0)
    assert stopping_speed_limit_mps(0.0, 4.0) == 0.0 and stopping_speed_limit_mps(-1.0, 4.0) == 0.0


def test_the_free_distance_is_the_nearest_return_in_the_corridor_along_the_heading():
    angles = np.array([-30.0, 0.0, 10.0, 30.0])
    ranges = np.array([70.0, 25.0, 10.0, 70.0])
    # the 10 deg return lies 10 sin 10 = 1.74 m beside the 0 deg line: outside a 1.08 m corridor, inside 2 m
    assert free_distance_m(ranges, angles, 0.0, 70.0, 1.08) == pytest.approx(25.0)
    assert free_distance_m(ranges, angles, 0.0, 70.0, 2.0) == pytest.approx(10.0 * math.cos(math.radians(10.0)))
    # along 10 deg: that return is dead ahead at 10 m; the 0 deg one 25 sin 10 = 4.3 m beside
    assert free_distance_m(ranges, angles, 10.0, 70.0, 1.08) == pytest.approx(10.0)
    assert free_distance_m(np.full(4, 70.0), angles, 0.0, 70.0, 1.08) == 70.0  # nothing hit: d_max


def _control(config: Config) -> SpeedControl:
    """The control with the perception's sensor (``core.lidar.LidarSensor``), whose last sense it reads."""
    veh = config.vehicle
    return SpeedControl(CoreSections.of(config), LidarSensor.of(config.lidar, veh.length_m, veh.width_m))


def _sensed(control: SpeedControl, state: BicycleState, others: Boxes) -> SpeedControl:
    """``control`` after its sensor's sense at ``state`` among ``others`` (``Driver.plan`` does it each step)."""
    control.sensor.sense(state.x_m, state.y_m, state.yaw_rad, others)
    return control


def test_the_control_subtracts_half_the_length_and_the_margin():
    config = _config(SpeedLaw.FREE_DISTANCE)
    control = _control(config)
    veh = config.vehicle
    # a car of the ego's size 30 m ahead: its rear 30 - 2.395 = 27.605 m from the lidar at the ego's centre;
    # d_free = 27.605 - 2.395 (half the ego) - 1.0 (margin) = 24.21 m
    car = Boxes.of(30.0, 0.0, 0.0, veh.length_m, veh.width_m)
    state = BicycleState(0.0, 0.0, 0.0, 10.0)
    assert _sensed(control, state, car).free_m(state, 0.0, car) == pytest.approx(24.21, abs=1e-6)


def test_free_distance_brakes_at_the_limit_and_holds_the_jerk_limit():
    config = _config(SpeedLaw.FREE_DISTANCE, speed_mps=10.0)
    veh = config.vehicle
    control = _control(config)
    # d_free = 8.21 m (the car 14 m ahead): the limit is sqrt(2 x 4 x 8.21) = 8.10 m/s < 10 m/s; beyond it the
    # deceleration that stops within d_free, 100 / (2 x 8.21) = 6.09 m/s^2, clipped to 6, then the jerk
    # limit: 10 m/s^3 x 0.05 s = 0.5 m/s^2 a step from 0
    car = Boxes.of(14.0, 0.0, 0.0, veh.length_m, veh.width_m)
    state = BicycleState(0.0, 0.0, 0.0, 10.0)
    asked = [_sensed(control, state, car).accel(state, 0.0, 1.0, car) for _ in range(14)]
    assert asked[:12] == pytest.approx([-0.5 * (i + 1) for i in range(12)])
    assert asked[12:] == pytest.approx([-6.0, -6.0])
    assert not control.emergency
    # far from anything: toward the scenario's speed at speed_gain x error, within the jerk limit
    free = _control(config)
    slow, near = BicycleState(0.0, 0.0, 0.0, 9.0), BicycleState(0.0, 0.0, 0.0, 9.8)
    assert _sensed(free, slow, Boxes.empty()).accel(slow, 0.0, 1.0, Boxes.empty()) == pytest.approx(0.5)
    assert _sensed(free, near, Boxes.empty()).accel(near, 0.0, 1.0, Boxes.empty()) == pytest.approx(0.2)


def test_no_free_distance_is_an_emergency_stop_without_the_jerk_limit():
    config = _config(SpeedLaw.FREE_DISTANCE)
    veh = config.vehicle
    control = _control(config)
    # the car's rear 5.0 m ahead of the centre: d_free = 5.0 - 2.395 - 1.0 = 1.6 m > 0; at 4.0 m: 0.6 m; 3.3: -0.1
    car = Boxes.of(3.3 + 0.5 * veh.length_m, 0.0, 0.0, veh.length_m, veh.width_m)
    state = BicycleState(0.0, 0.0, 0.0, 5.0)
    assert _sensed(control, state, car).accel(state, 0.0, 1.0, car) == -veh.max_decel_mps2
    assert control.emergency


def test_idm_accelerations_worked_by_hand():
    # free road at half the desired speed: a [1 - (1/2)^4] = 0.73 x 0.9375 = 0.684375
    assert idm_accel_mps2(5.0, 10.0, math.inf, 0.0, **IDM) == pytest.approx(0.684375)
    # at the desired speed, 20 m behind a leader at the same speed: s* = 2 + 10 x 1.5 = 17 m,
    # a = -0.73 (17/20)^2 = -0.527425
    assert idm_accel_mps2(10.0, 10.0, 20.0, 0.0, **IDM) == pytest.approx(-0.527425)
    # closing at 2 m/s: s* = 17 + 10 x 2 / (2 sqrt(0.73 x 1.67)) = 17 + 9.05692 = 26.05692 m,
    # a = -0.73 (26.05692 / 20)^2 = -1.239107
    assert idm_accel_mps2(10.0, 10.0, 20.0, 2.0, **IDM) == pytest.approx(-1.239107, abs=1e-6)


def test_the_idm_equilibrium_gap():
    # following at 5 m/s (desired 10): a = 0 where (s*/s)^2 = 1 - (5/10)^4, s* = 2 + 7.5 = 9.5 m,
    # so s = 9.5 / sqrt(0.9375) = 9.81156 m; nearer it brakes, farther it speeds up
    gap = 9.5 / math.sqrt(0.9375)
    assert gap == pytest.approx(9.81156, abs=1e-5)
    assert idm_accel_mps2(5.0, 10.0, gap, 0.0, **IDM) == pytest.approx(0.0, abs=1e-12)
    assert idm_accel_mps2(5.0, 10.0, gap - 1.0, 0.0, **IDM) < 0.0 < idm_accel_mps2(5.0, 10.0, gap + 1.0, 0.0, **IDM)
    # at a standstill the gap wanted is s0 = 2 m
    assert idm_accel_mps2(0.0, 10.0, 2.0, 0.0, **IDM) == pytest.approx(0.0)


def test_the_leader_is_the_nearest_vehicle_in_the_corridor():
    # ego 4.79 x 2.16 at the origin heading +x; a car 24.79 m ahead (gap 20 m) at 8 m/s, one in the next lane
    # 3.5 m left (outside: 1.08 + 1.08 < 3.5), one behind
    others = Boxes(np.array([24.79, 10.0, -10.0]), np.array([0.5, 3.5, 0.0]), np.zeros(3), np.full(3, 4.79),
                   np.full(3, 2.16))
    vx, vy = np.array([8.0, 20.0, 20.0]), np.zeros(3)
    gap, lead = corridor_leader(0.0, 0.0, 0.0, 2.395, 1.08, others, vx, vy)
    assert gap == pytest.approx(20.0) and lead == pytest.approx(8.0)
    gap, lead = corridor_leader(0.0, 0.0, 0.0, 2.395, 1.08,
                                others.select(np.array([False, True, True])), vx[1:], vy[1:])
    assert gap == math.inf and math.isnan(lead)


def test_follow_asks_idm_toward_the_leader_within_the_jerk_limit():
    config = _config(SpeedLaw.FOLLOW, speed_mps=10.0)
    veh = config.vehicle
    control = _control(config)
    lead = Boxes.of(20.0 + veh.length_m, 0.0, 0.0, veh.length_m, veh.width_m)  # gap 20 m
    state = BicycleState(0.0, 0.0, 0.0, 10.0)
    def moving():
        return (np.array([10.0]), np.array([0.0]))
    _sensed(control, state, lead)
    assert control.accel(state, 0.0, 1.0, lead, moving) == pytest.approx(-0.5)  # -0.527, jerk-limited
    assert _sensed(control, state, lead).accel(state, 0.0, 1.0, lead, moving) == pytest.approx(-0.527425)
    # parked (no velocities): closing at 10 m/s, s* = 17 + 100 / 2.20826 = 62.284 m: hard braking (-6 clipped),
    # reached by the jerk limit
    parked = _control(config)
    assert _sensed(parked, state, lead).accel(state, 0.0, 1.0, lead) == pytest.approx(-0.5)


def test_constant_is_no_control_at_all():
    assert SpeedControl.of(CoreSections.of(Config()), _control(Config()).sensor) is None


@pytest.mark.parametrize("outcome, reason", [
    (RunOutcome(True, False, False, 10.0, 0.0, crossed_goal=True), EndReason.GOAL),
    (RunOutcome(False, False, False, math.nan, 0.0, crossed_goal=True), EndReason.GOAL_OFF_PATH),
    (RunOutcome(False, True, False, math.nan, 0.0), EndReason.COLLISION),
    (RunOutcome(False, True, False, math.nan, 0.0, stopped=True), EndReason.COLLISION),
    (RunOutcome(False, False, False, math.nan, 0.0), EndReason.TIMEOUT),
    (RunOutcome(False, False, False, math.nan, 0.0, stopped=True), EndReason.STOPPED),
])
def test_end_reasons(outcome, reason):
    assert outcome.end_reason is reason


def test_standing_still_for_stopped_end_s_ends_the_run():
    still = StillTimer(0.2, 0.05)  # 4 steps
    assert [still.update(v) for v in (0.0, 0.0, 0.0, 1.0, 0.0, 0.04, 0.05, 0.0)] == [
        False, False, False, False, False, False, False, True]


def test_the_speed_columns_worked_by_hand():
    # dt 0.5 s: accelerations (0, -2, -4, 0) m/s^2, jerks (-4, -4, 8) m/s^3
    cols = speed_columns(np.array([5.0, 5.0, 4.0, 2.0, 2.0]), 0.5)
    assert cols == {"min_speed_mps": 2.0, "peak_decel_mps2": 4.0, "max_abs_jerk_mps3": 8.0, "stopped_s": 0.0}
    # coming to a standstill: the jerk of the last step (speed stops at 0) is left out; two steps stand still
    cols = speed_columns(np.array([3.0, 2.0, 1.0, 0.0, 0.0]), 1.0)
    assert cols == {"min_speed_mps": 0.0, "peak_decel_mps2": 1.0, "max_abs_jerk_mps3": 0.0, "stopped_s": 2.0}
    assert speed_columns(np.full(10, 5.0), 0.05)["peak_decel_mps2"] == 0.0


def test_the_free_distance_reads_the_steps_one_cast():
    # the ranges the fused step's sensor wrote are the lidar's own cast (the numpy path it replaced), exactly
    config = _config(SpeedLaw.FREE_DISTANCE)
    control = _control(config)
    rng = np.random.default_rng(3)
    for _ in range(20):
        n = int(rng.integers(0, 6))
        others = Boxes.of(rng.uniform(-30, 30, n), rng.uniform(-8, 8, n), rng.uniform(-3, 3, n), 4.5, 1.8)
        state = BicycleState(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-0.4, 0.4), 5.0)
        _sensed(control, state, others)
        assert np.array_equal(control.sensor.ranges, control.lidar.ranges(state.x_m, state.y_m, state.yaw_rad, others))
