"""The default reward (docs/gym.md, "Reward"), a pure function of the step's metrics row and the one before.

The terms are kept apart (``RewardTerms``), so ``info["reward_terms"]`` records each step's, and a user who
wants another reward can recompute it from the rows (a wrapper over the environment).
"""

from __future__ import annotations

import math
from typing import NamedTuple

from odgpf_sumo.core.speed_law import STOPPED_SPEED_MPS
from odgpf_sumo.env.settings import RewardConfig


class RewardTerms(NamedTuple):
    """One step's reward, term by term (each already weighted and signed; ``total`` is their sum)."""

    progress: float
    collision: float
    leave_road: float
    off_road: float
    jerk: float

    @property
    def total(self) -> float:
        return self.progress + self.collision + self.leave_road + self.off_road + self.jerk


class Motion(NamedTuple):
    """What the reward keeps from the rows so far: the last row's distance along the path and speed, the
    acceleration over the last step and the speed before it (NaN until there are two rows)."""

    s_m: float
    speed_mps: float
    accel_mps2: float = math.nan
    speed_before_mps: float = math.nan

    def after(self, s_m: float, speed_mps: float, dt_s: float) -> Motion:
        """The motion once the row at ``s_m``, ``speed_mps`` follows, ``dt_s`` later."""
        return Motion(s_m, speed_mps, (speed_mps - self.speed_mps) / dt_s, self.speed_mps)


def jerk_mps3(before: Motion, now: Motion, dt_s: float) -> float:
    """The change of the longitudinal acceleration from ``before``'s step to ``now``'s [m/s^3]: 0 without two
    accelerations yet, or where one of their three speeds is a standstill (at most STOPPED_SPEED_MPS), which
    summary.csv's ``max_abs_jerk_mps3`` leaves out too."""
    if math.isnan(before.accel_mps2) or math.isnan(now.accel_mps2):
        return 0.0
    if min(before.speed_before_mps, before.speed_mps, now.speed_mps) <= STOPPED_SPEED_MPS:
        return 0.0
    return (now.accel_mps2 - before.accel_mps2) / dt_s


def step_reward(weights: RewardConfig, before: Motion, s_m: float, speed_mps: float, off_road_m: float,
                collided: bool, left_road: bool, dt_s: float) -> tuple[RewardTerms, Motion]:
    """(the terms of the step from ``before`` to the row at ``s_m``, ``speed_mps``, ``off_road_m``; the motion to
    keep for the next step). ``collided``: this step collides; ``left_road``: it ends the episode off the road."""
    now = before.after(s_m, speed_mps, dt_s)
    terms = RewardTerms(weights.progress_per_m * (s_m - before.s_m),
                        -weights.collision if collided else 0.0,
                        -weights.leave_road if left_road else 0.0,
                        -weights.off_road_per_m_s * max(0.0, off_road_m) * dt_s,
                        -weights.jerk_per_mps3_s * abs(jerk_mps3(before, now, dt_s)) * dt_s)
    return terms, now


__all__ = ["Motion", "RewardTerms", "jerk_mps3", "step_reward"]
