import math

import pytest

from odgpf_sumo.core.bicycle import (
    BicycleState, Command, lateral_acceleration_mps2, slip_angle_rad, steer_for_yaw_rate, step, yaw_rate_radps,
)
from odgpf_sumo.config import VehicleConfig

VEH = VehicleConfig()


def test_straight_step():
    # 10 m/s for 0.05 s straight ahead along +x: 0.5 m
    s = step(BicycleState(0.0, 0.0, 0.0, 10.0), Command(0.0, 0.0), VEH, 0.05)
    assert (s.x_m, s.y_m, s.yaw_rad, s.speed_mps) == pytest.approx((0.5, 0.0, 0.0, 10.0))


def test_steady_turn_step():
    delta = math.radians(10.0)
    # beta = atan(1.816 tan(10 deg) / 3.632) = atan(0.0881634) = 5.0383 deg
    assert math.degrees(slip_angle_rad(delta, VEH)) == pytest.approx(5.0383, abs=1e-4)
    s0 = BicycleState(0.0, 0.0, 0.0, 10.0, steer_rad=delta)
    s1 = step(s0, Command(delta, 0.0), VEH, 0.05)
    beta = math.radians(5.03832)
    # yaw rate = v sin(beta) / l_r = 10 * 0.0878217 / 1.816 = 0.483600 rad/s
    assert s1.yaw_rate_radps == pytest.approx(0.48360, abs=1e-5)
    assert s1.yaw_rad == pytest.approx(0.48360 * 0.05, abs=1e-6)
    assert s1.x_m == pytest.approx(0.5 * math.cos(beta), abs=1e-6)
    assert s1.y_m == pytest.approx(0.5 * math.sin(beta), abs=1e-6)
    # a_c = v * psi_dot = 4.836 m/s^2
    assert lateral_acceleration_mps2(10.0, s1.yaw_rate_radps) == pytest.approx(4.8360, abs=1e-4)


def test_steering_rate_and_angle_limits():
    # 60 deg/s for 0.05 s: the wheel turns 3 deg towards a 35 deg request
    s = step(BicycleState(0.0, 0.0, 0.0, 5.0), Command(math.radians(80.0), 0.0), VEH, 0.05)
    assert math.degrees(s.steer_rad) == pytest.approx(3.0)
    s = BicycleState(0.0, 0.0, 0.0, 5.0, steer_rad=math.radians(34.0))
    assert math.degrees(step(s, Command(math.radians(80.0), 0.0), VEH, 0.05).steer_rad) == pytest.approx(35.0)


def test_speed_never_negative_and_accel_clipped():
    s = step(BicycleState(0.0, 0.0, 0.0, 0.1), Command(0.0, -100.0), VEH, 0.05)
    assert s.speed_mps == 0.0
    s = step(BicycleState(0.0, 0.0, 0.0, 5.0), Command(0.0, 100.0), VEH, 0.05)
    assert s.speed_mps == pytest.approx(5.0 + VEH.max_accel_mps2 * 0.05)


def test_steer_for_yaw_rate_inverts_the_model():
    for rate in (-0.5, 0.1, 0.3):
        delta = steer_for_yaw_rate(8.0, rate, VEH)
        assert yaw_rate_radps(8.0, delta, VEH) == pytest.approx(rate)
