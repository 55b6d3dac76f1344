"""The [controller] section of the configuration (re-exported by odgpf_sumo.config).

Its own module so that config/__init__.py stays under the 400 lines of tests/test_layers.py;
shared by every layer like the configuration, and it imports only bounds.py, choices.py and tomlio.py.
"""

from __future__ import annotations

from dataclasses import dataclass

from odgpf_sumo.config.bounds import MAX_LENGTH_M, MAX_RATE, Sign, bounded, check_fields
from odgpf_sumo.config.choices import SpeedLaw
from odgpf_sumo.config.tomlio import enum_member


@dataclass(frozen=True)
class ControllerConfig:
    """Turning the field's minimum into steering and throttle.

    The last four keys are open timing parameters of the paper (its controller is not given;
    docs/paper-comparison.md, "Searching the timing"); their defaults are the plain controller
    of docs/method.md, step 5, which costs nothing extra per step.
    """

    heading_time_constant_s: float = bounded(0.5, Sign.POSITIVE, high=1000.0)
    """The yaw rate asked for is the heading error divided by this [s] (the P term)."""
    lookahead_m: float = bounded(20.0, Sign.POSITIVE, high=MAX_LENGTH_M)
    """The attractive field points at the reference path this far ahead [m]."""
    speed_gain_per_s: float = bounded(1.0, Sign.POSITIVE, high=1000.0)
    """Acceleration per unit speed error [1/s]."""
    road_boundaries: bool = False
    """Beyond the paper: the edges of the ego's carriageway repel (docs/method.md, "Road boundaries")."""
    boundary_time_s: float = bounded(0.6, Sign.POSITIVE, high=1000.0)
    """t_b: a heading whose outline would reach the edge within D_b = t_b x the scenario speed is repelled [s]."""
    field_period_steps: int = bounded(1, Sign.POSITIVE, high=10_000, integer=True)
    """The lidar scan and the field pick a new heading every this many steps (a lidar turning at
    1 / (N x step) Hz); in between the chosen heading is held, as a direction in the plane [-]."""
    steer_lag_s: float = bounded(0.0, Sign.NON_NEGATIVE, high=1000.0)
    """First-order lag (time constant) between the steering request and the steering rate limiter [s]; 0: none."""
    heading_integral_per_s2: float = bounded(0.0, Sign.NON_NEGATIVE, high=1000.0)
    """PID heading control: yaw rate asked for += this x the heading error's integral [1/s^2]; 0: none."""
    heading_derivative: float = bounded(0.0, Sign.NON_NEGATIVE, high=1000.0)
    """PID heading control: yaw rate asked for += this x the heading error's rate [-]; 0: none."""
    # beyond the paper: the speed laws (core.speed_law, docs/method.md "Speed laws"); none of the keys below
    # acts with the default speed_law = "constant", the paper's
    speed_law: SpeedLaw = SpeedLaw.CONSTANT
    """How the speed is set: 'constant' (the paper's), 'free_distance' or 'follow' (see choices.SpeedLaw)."""
    brake_decel_mps2: float = bounded(4.0, Sign.POSITIVE, high=MAX_RATE)
    """a_brake of free_distance: the speed is at most sqrt(2 a_brake d_free) [m/s^2]."""
    free_margin_m: float = bounded(1.0, Sign.NON_NEGATIVE, high=1000.0)
    """d_free is the lidar's free distance along the chosen heading less half the ego's length and this [m]."""
    max_jerk_mps3: float = bounded(10.0, Sign.POSITIVE, high=MAX_RATE)
    """The acceleration asked for changes by at most this per second (not in an emergency stop) [m/s^3]."""
    idm_time_gap_s: float = bounded(1.5, Sign.POSITIVE, high=MAX_RATE)
    """IDM's desired time gap T (follow) [s]."""
    idm_min_gap_m: float = bounded(2.0, Sign.NON_NEGATIVE, high=1000.0)
    """IDM's minimum gap s0 (follow) [m]."""
    idm_max_accel_mps2: float = bounded(0.73, Sign.POSITIVE, high=MAX_RATE)
    """IDM's maximum acceleration a (follow) [m/s^2]."""
    idm_comfort_decel_mps2: float = bounded(1.67, Sign.POSITIVE, high=MAX_RATE)
    """IDM's comfortable deceleration b (follow) [m/s^2]."""
    idm_exponent: float = bounded(4.0, Sign.POSITIVE, high=MAX_RATE)
    """IDM's acceleration exponent delta (follow) [-]."""

    def __post_init__(self) -> None:
        object.__setattr__(self, "speed_law", enum_member("controller.speed_law", SpeedLaw, self.speed_law))
        check_fields(self, "controller.")

    @property
    def plain(self) -> bool:
        """Whether the step is the plain P controller of docs/method.md (no hold, lag or I/D terms)."""
        return (self.field_period_steps == 1 and self.steer_lag_s == 0.0 and self.heading_integral_per_s2 == 0.0
                and self.heading_derivative == 0.0)
