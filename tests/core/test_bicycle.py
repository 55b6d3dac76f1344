import math

import pytest

from odgpf_sumo.config import LateralAcceleration, VehicleConfig
from odgpf_sumo.core.bicycle import (
    BicycleState,
    Command,
    LateralAccelerations,
    lateral_acceleration_mps2,
    lateral_accelerations,
    slip_angle_rad,
    steer_for_yaw_rate,
    step,
    yaw_rate_radps,
)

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


# -- Eq. 4's four readings (issue 21), worked by hand at 5 m/s, dt = 0.05 s, l_r / L = 1.816 / 3.632 = 0.5 --------

def _readings(state):
    return lateral_accelerations(state.speed_mps, state.yaw_rate_radps, state.slip_rate_radps)


def test_steady_turn_readings_agree_up_to_their_constant_terms():
    # tan(delta) = 0.2 held: tan(beta) = 0.1, beta = 0.0996687 rad, sin(beta) = 0.0995037, beta_dot = 0
    delta = math.atan(0.2)
    s = step(BicycleState(0.0, 0.0, 0.0, 5.0, steer_rad=delta), Command(delta, 0.0), VEH, 0.05)
    assert s.slip_rate_radps == 0.0
    # psi_dot = 5 * 0.0995037 / 1.816 = 0.273964 rad/s; v psi_dot = 1.369820 m/s^2
    yaw, cg, eq4_slip, eq4_yaw = _readings(s)
    assert yaw == pytest.approx(1.369820, abs=1e-6)
    assert cg == yaw and eq4_slip == yaw  # beta_dot = 0: the cg and the literal slip reading are the yaw one
    assert eq4_yaw == pytest.approx(1.369820 + 0.273964, abs=1e-6)  # plus the constant psi_dot


def test_steering_ramp_readings_differ_by_the_slip_rate():
    # 60 deg/s from straight: the wheel turns 3 deg, then 6 deg
    s1 = step(BicycleState(0.0, 0.0, 0.0, 5.0), Command(math.radians(80.0), 0.0), VEH, 0.05)
    # beta_1 = atan(0.5 tan 3 deg) = 0.0261979 rad, beta_dot = 0.0261979 / 0.05 = 0.523958 rad/s,
    # psi_dot = 5 sin(beta_1) / 1.816 = 0.0721225 rad/s
    assert s1.slip_rate_radps == pytest.approx(0.523958, abs=1e-6)
    assert s1.yaw_rate_radps == pytest.approx(0.0721225, abs=1e-7)
    yaw, cg, eq4_slip, eq4_yaw = _readings(s1)
    assert yaw == pytest.approx(0.360613, abs=1e-6)
    assert cg == pytest.approx(0.360613 + 5 * 0.523958, abs=1e-5)  # 2.980402
    assert eq4_slip == pytest.approx(0.360613 + 0.523958, abs=1e-6)  # 0.884571
    assert eq4_yaw == pytest.approx(0.360613 + 0.0721225, abs=1e-6)  # 0.432735
    # 3 -> 6 deg: beta_2 = atan(0.5 tan 6 deg) = 0.0525038 rad, beta_dot = (0.0525038 - 0.0261979) / 0.05
    s2 = step(s1, Command(math.radians(80.0), 0.0), VEH, 0.05)
    assert s2.slip_rate_radps == pytest.approx(0.526118, abs=1e-6)
    yaw, cg, eq4_slip, _ = _readings(s2)
    assert yaw == pytest.approx(0.722463, abs=1e-6)
    assert cg - yaw == pytest.approx(5 * 0.526118, abs=1e-5)
    assert eq4_slip - yaw == pytest.approx(0.526118, abs=1e-6)


def test_steering_step_readings_differ_for_one_step_only():
    # a wheel without a rate limit jumps 0 -> 10 deg in one step: beta = atan(0.5 tan 10 deg) = 0.0879361 rad
    fast = VehicleConfig(max_steer_rate_dps=1e4)
    delta = math.radians(10.0)
    s1 = step(BicycleState(0.0, 0.0, 0.0, 5.0), Command(delta, 0.0), fast, 0.05)
    assert s1.slip_rate_radps == pytest.approx(0.0879361 / 0.05, abs=1e-5)  # 1.758722 rad/s
    yaw, cg, eq4_slip, eq4_yaw = _readings(s1)
    # psi_dot = 5 sin(0.0879361) / 1.816 = 0.241803 rad/s, v psi_dot = 1.209015 m/s^2
    assert yaw == pytest.approx(1.209015, abs=1e-6)
    assert cg == pytest.approx(1.209015 + 5 * 1.758722, abs=1e-5)  # 10.002627: the step's spike
    assert eq4_slip == pytest.approx(1.209015 + 1.758722, abs=1e-5)
    assert eq4_yaw == pytest.approx(1.209015 + 0.241803, abs=1e-6)
    s2 = step(s1, Command(delta, 0.0), fast, 0.05)  # held: beta_dot = 0, the readings agree again
    yaw, cg, eq4_slip, eq4_yaw = _readings(s2)
    assert s2.slip_rate_radps == 0.0 and cg == yaw and eq4_slip == yaw
    assert eq4_yaw == pytest.approx(yaw + s2.yaw_rate_radps)


def test_the_readings_follow_the_enums_order():
    # metrics picks lat_acc_mps2 by the enum's index into LateralAccelerations
    assert LateralAccelerations._fields == tuple(r.value for r in LateralAcceleration)
