"""The controller's timing keys (ControllerConfig: field period, steering lag, PID): defaults are the plain
controller, each key does what its docstring says."""

from __future__ import annotations

import math

import pytest

from odgpf_sumo.config import ConfigError, VehicleConfig, config_from_dict
from odgpf_sumo.config.controller import ControllerConfig
from odgpf_sumo.core.bicycle import BicycleState
from odgpf_sumo.core.controller import TimedController, command_for

VEH = VehicleConfig()
STATE = BicycleState(0.0, 0.0, 0.0, 5.0)


def test_the_defaults_are_the_plain_controller():
    assert ControllerConfig().plain and TimedController.of(ControllerConfig(), VEH, 0.05) is None
    for key, value in (("field_period_steps", 2), ("steer_lag_s", 0.1), ("heading_integral_per_s2", 0.1),
                       ("heading_derivative", 0.1)):
        assert TimedController.of(ControllerConfig(**{key: value}), VEH, 0.05) is not None


@pytest.mark.parametrize("key,value", [("field_period_steps", 0), ("field_period_steps", 1.5),
                                       ("steer_lag_s", -0.1), ("heading_derivative", math.nan),
                                       ("heading_integral_per_s2", True)])
def test_bad_values_are_refused(key, value):
    with pytest.raises(ConfigError, match=f"controller.{key}"):
        ControllerConfig(**{key: value})


def test_toml_reads_the_keys():
    c = config_from_dict({"controller": {"field_period_steps": 4, "steer_lag_s": 0.2}}).controller
    assert (c.field_period_steps, c.steer_lag_s, c.heading_derivative) == (4, 0.2, 0.0)


def test_hold_keeps_the_chosen_direction_in_the_plane_between_refreshes():
    t = TimedController(ControllerConfig(field_period_steps=3), VEH, 0.05)
    assert t.hold(0, -20.0, 0.0) == -20.0
    assert t.hold(1, 5.0, math.radians(-5.0)) == pytest.approx(-15.0)  # the field's 5 is ignored
    assert t.hold(2, 5.0, math.radians(-12.0)) == pytest.approx(-8.0)
    assert t.hold(3, 5.0, math.radians(-12.0)) == 5.0  # refreshed


def test_a_zero_gain_timed_controller_gives_command_for():
    ctrl = ControllerConfig(field_period_steps=2)
    t = TimedController(ctrl, VEH, 0.05)
    for chosen in (-20.0, -10.0, 3.0):
        assert t.command(chosen, STATE, 5.0) == command_for(chosen, STATE, 5.0, ctrl, VEH)


def test_the_steering_lag_is_first_order():
    ctrl = ControllerConfig(steer_lag_s=0.5)
    t = TimedController(ctrl, VEH, 0.05)
    full = command_for(-20.0, STATE, 5.0, ctrl, VEH).steer_rad
    first = t.command(-20.0, STATE, 5.0).steer_rad
    assert first == pytest.approx(full * (1 - math.exp(-0.1)))
    for _ in range(200):
        last = t.command(-20.0, STATE, 5.0).steer_rad
    assert last == pytest.approx(full)


def test_the_pid_terms():
    ctrl = ControllerConfig(heading_integral_per_s2=2.0, heading_derivative=0.5)
    t = TimedController(ctrl, VEH, 0.1)
    plain = ControllerConfig()
    t.command(-10.0, STATE, 5.0)  # no derivative kick on the first step; integral -10 deg x 0.1 s
    second = t.command(-5.0, STATE, 5.0)
    e = math.radians(-5.0)
    want = e / 0.5 + 2.0 * math.radians(-15.0) * 0.1 + 0.5 * math.radians(5.0) / 0.1
    # the P-only command for the same yaw rate: chosen = want x tau
    assert second.steer_rad == pytest.approx(command_for(math.degrees(want * 0.5), STATE, 5.0, plain, VEH).steer_rad)
