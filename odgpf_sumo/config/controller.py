"""The [controller] section of the configuration (re-exported by odgpf_sumo.config).

Its own module so that config.py stays under the 400 lines of tests/test_layers.py;
shared by every layer like config.py, and it imports only errors.py.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from odgpf_sumo.config.choices import SpeedLaw
from odgpf_sumo.config.tomlio import enum_member
from odgpf_sumo.errors import ConfigError


def _check(name: str, value: float, positive: bool) -> None:
    ok = isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)
    if not ok or value < 0 or (positive and value == 0):
        kind = "positive" if positive else "non-negative"
        raise ConfigError(f"controller.{name} must be a {kind} number, got {value!r}")


def _at_most(name: str, value: float, high: float) -> None:
    if value > high:
        raise ConfigError(f"controller.{name} must be at most {high:g}, got {value!r}")


@dataclass(frozen=True)
class ControllerConfig:
    """Turning the field's minimum into steering and throttle.

    The last four keys are open timing parameters of the paper (its controller is not given;
    docs/paper-comparison.md, "Searching the timing"); their defaults are the plain controller
    of docs/method.md, step 5, which costs nothing extra per step.
    """

    heading_time_constant_s: float = 0.5
    """The yaw rate asked for is the heading error divided by this [s] (the P term)."""
    lookahead_m: float = 20.0
    """The attractive field points at the reference path this far ahead [m]."""
    speed_gain_per_s: float = 1.0
    """Acceleration per unit speed error [1/s]."""
    road_boundaries: bool = False
    """Beyond the paper: the edges of the ego's carriageway repel (docs/method.md, "Road boundaries")."""
    boundary_time_s: float = 0.6
    """t_b: a heading whose outline would reach the edge within D_b = t_b x the scenario speed is repelled [s]."""
    field_period_steps: int = 1
    """The lidar scan and the field pick a new heading every this many steps (a lidar turning at
    1 / (N x step) Hz); in between the chosen heading is held, as a direction in the plane [-]."""
    steer_lag_s: float = 0.0
    """First-order lag (time constant) between the steering request and the steering rate limiter [s]; 0: none."""
    heading_integral_per_s2: float = 0.0
    """PID heading control: yaw rate asked for += this x the heading error's integral [1/s^2]; 0: none."""
    heading_derivative: float = 0.0
    """PID heading control: yaw rate asked for += this x the heading error's rate [-]; 0: none."""
    # beyond the paper: the speed laws (core.speed_law, docs/method.md "Speed laws"); none of the keys below
    # acts with the default speed_law = "constant", the paper's
    speed_law: SpeedLaw = SpeedLaw.CONSTANT
    """How the speed is set: 'constant' (the paper's), 'free_distance' or 'follow' (see choices.SpeedLaw)."""
    brake_decel_mps2: float = 4.0
    """a_brake of free_distance: the speed is at most sqrt(2 a_brake d_free) [m/s^2]."""
    free_margin_m: float = 1.0
    """d_free is the lidar's free distance along the chosen heading less half the ego's length and this [m]."""
    max_jerk_mps3: float = 10.0
    """The acceleration asked for changes by at most this per second (not in an emergency stop) [m/s^3]."""
    idm_time_gap_s: float = 1.5
    """IDM's desired time gap T (follow) [s]."""
    idm_min_gap_m: float = 2.0
    """IDM's minimum gap s0 (follow) [m]."""
    idm_max_accel_mps2: float = 0.73
    """IDM's maximum acceleration a (follow) [m/s^2]."""
    idm_comfort_decel_mps2: float = 1.67
    """IDM's comfortable deceleration b (follow) [m/s^2]."""
    idm_exponent: float = 4.0
    """IDM's acceleration exponent delta (follow) [-]."""

    def __post_init__(self) -> None:
        object.__setattr__(self, "speed_law", enum_member("controller.speed_law", SpeedLaw, self.speed_law))
        for name in ("brake_decel_mps2", "max_jerk_mps3", "idm_time_gap_s", "idm_max_accel_mps2",
                     "idm_comfort_decel_mps2", "idm_exponent"):
            _check(name, getattr(self, name), positive=True)
            _at_most(name, getattr(self, name), 10_000.0)
        for name in ("free_margin_m", "idm_min_gap_m"):
            _check(name, getattr(self, name), positive=False)
            _at_most(name, getattr(self, name), 1000.0)
        for name in ("heading_time_constant_s", "lookahead_m", "speed_gain_per_s", "boundary_time_s"):
            _check(name, getattr(self, name), positive=True)
        for name in ("heading_time_constant_s", "speed_gain_per_s", "boundary_time_s", "steer_lag_s",
                     "heading_integral_per_s2", "heading_derivative"):
            _at_most(name, getattr(self, name), 1000.0)
        _at_most("lookahead_m", self.lookahead_m, 100_000.0)  # config.MAX_LENGTH_M
        for name in ("steer_lag_s", "heading_integral_per_s2", "heading_derivative"):
            _check(name, getattr(self, name), positive=False)
        n = self.field_period_steps
        if not isinstance(n, int) or isinstance(n, bool) or not 1 <= n <= 10_000:
            raise ConfigError(f"controller.field_period_steps must be a positive integer, got {n!r}")

    @property
    def plain(self) -> bool:
        """Whether the step is the plain P controller of docs/method.md (no hold, lag or I/D terms)."""
        return (self.field_period_steps == 1 and self.steer_lag_s == 0.0 and self.heading_integral_per_s2 == 0.0
                and self.heading_derivative == 0.0)
