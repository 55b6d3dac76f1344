"""The environment's own settings (beside the run's ``Config``): the reward's weights and the episode's ends.

Frozen and validated like the configuration's sections (``odgpf_sumo.config``); ``EnvConfig.of`` reads a
mapping, so ``gymnasium.make(..., env={"end_off_road": False, "reward": {"collision": 50.0}})`` works.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field, fields
from typing import Any, Mapping

from odgpf_sumo.config.bounds import Sign, bounded, check_fields
from odgpf_sumo.errors import ConfigError


@dataclass(frozen=True)
class RewardConfig:
    """The default reward's weights (docs/gym.md, "Reward"). Each step's reward is

    ``progress_per_m * (s' - s) - collision * [collided] - leave_road * [ended off the road]
    - off_road_per_m_s * off_road_m * dt - jerk_per_mps3_s * |jerk| * dt``

    with ``s`` the ego's distance along the path and ``jerk`` the change of its longitudinal acceleration per
    step, from the recorded speeds (as summary.csv's ``max_abs_jerk_mps3``)."""

    progress_per_m: float = bounded(1.0, Sign.NON_NEGATIVE)
    """Reward per metre of progress along the reference path [1/m]."""
    collision: float = bounded(100.0, Sign.NON_NEGATIVE)
    """Penalty of the step that collides [-]."""
    leave_road: float = bounded(100.0, Sign.NON_NEGATIVE)
    """Penalty of the step that ends the episode off the road (``EnvConfig.end_off_road``) [-]."""
    off_road_per_m_s: float = bounded(1.0, Sign.NON_NEGATIVE)
    """Penalty per metre the ego's outline reaches outside the drivable area, per second [1/(m s)]."""
    jerk_per_mps3_s: float = bounded(0.01, Sign.NON_NEGATIVE)
    """Penalty per m/s^3 of longitudinal jerk, per second [s^2/m]."""

    def __post_init__(self) -> None:
        check_fields(self, "env.reward.")


@dataclass(frozen=True)
class EnvConfig:
    """How the environment ends an episode and rewards a step."""

    end_off_road: bool = True
    """End the episode (terminated) on the first step whose ``off_road_m`` exceeds ``off_road_tolerance_m``;
    False: drive on as ``run_scenario`` does (it never ends a run off the road)."""
    off_road_tolerance_m: float = bounded(0.0, Sign.NON_NEGATIVE)
    """How far the ego's outline may reach outside the drivable area before ``end_off_road`` ends it [m]."""
    reward: RewardConfig = field(default_factory=RewardConfig)

    def __post_init__(self) -> None:
        if not isinstance(self.end_off_road, bool):
            raise ConfigError(f"env.end_off_road must be true or false, got {self.end_off_road!r}")
        check_fields(self, "env.")
        if not isinstance(self.reward, RewardConfig):
            raise ConfigError("env.reward must be a RewardConfig")

    @staticmethod
    def of(value: EnvConfig | Mapping[str, Any] | None) -> EnvConfig:
        """An ``EnvConfig`` from itself, None (the defaults) or a mapping of its keys (``reward`` a mapping too);
        an unknown key is a ConfigError naming it."""
        if value is None:
            return EnvConfig()
        if isinstance(value, EnvConfig):
            return value
        if not isinstance(value, Mapping):
            raise ConfigError(f"env must be an EnvConfig or a mapping, got {type(value).__name__}")
        _check_keys("env", value, EnvConfig)
        data = dict(value)
        reward = data.get("reward")
        if reward is not None and not isinstance(reward, RewardConfig):
            if not isinstance(reward, Mapping):
                raise ConfigError(f"env.reward must be a mapping, got {type(reward).__name__}")
            _check_keys("env.reward", reward, RewardConfig)
            data["reward"] = RewardConfig(**reward)
        return EnvConfig(**data)

    def as_dict(self) -> dict[str, Any]:
        """Plain data, as ``info["env"]`` records it."""
        return asdict(self)


__all__ = ["EnvConfig", "RewardConfig"]


def _check_keys(prefix: str, value: Mapping[str, Any], section: type) -> None:
    """ConfigError naming the first key of ``value`` that is not a field of the dataclass ``section``."""
    known = {f.name for f in fields(section)}
    unknown = sorted(set(value) - known)
    if unknown:
        raise ConfigError(f"unknown {prefix} key {unknown[0]!r} (known: {', '.join(sorted(known))})")
