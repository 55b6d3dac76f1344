"""The scenario's obstacles: one ``[[obstacles]]`` table each (shared by every layer, like config.py).

An obstacle is a vehicle the scenario puts on the road: parked (``speed_mps = 0``) or driven by
SUMO at its speed along its lane, in the ego's direction or oncoming, and optionally cutting into
the ego's lane at a given time. ``[scenario] obstacle_distance_m / obstacle_offset_m`` remain the
shorthand for one parked obstacle; ``merge_obstacles`` turns either form into the list.
"""

from __future__ import annotations

import enum
from dataclasses import dataclass
from typing import Any

from odgpf_sumo.config.bounds import MAX_LENGTH_M, Sign, bounded, check_fields, check_value, field_bounds
from odgpf_sumo.config.tomlio import enum_member
from odgpf_sumo.errors import ConfigError


class Direction(enum.Enum):
    """Which way an obstacle drives, relative to the ego's path."""

    SAME = "same"
    ONCOMING = "oncoming"


class Side(enum.Enum):
    LEFT = "left"
    RIGHT = "right"


@dataclass(frozen=True)
class ObstacleConfig:
    """One obstacle of the scenario (``[[obstacles]]``)."""

    distance_m: float = bounded(20.0, Sign.POSITIVE, high=MAX_LENGTH_M)
    """Its centre ahead of the ego's start centre, along the path [m] (oncoming ones too)."""
    offset_m: float = bounded(0.0, low=-MAX_LENGTH_M, high=MAX_LENGTH_M)
    """Its centre left of the path [m], signed; an oncoming one's: left of its lane's centre, seen from the ego.
    With ``cut_in_at_s``: where it ends after cutting in."""
    speed_mps: float = bounded(0.0, Sign.NON_NEGATIVE, high=MAX_LENGTH_M)
    """Along its lane [m/s]; 0: parked."""
    length_m: float | None = bounded(None, Sign.POSITIVE, high=MAX_LENGTH_M, optional=True)
    """Body length [m]; absent: the [vehicle] body's."""
    width_m: float | None = bounded(None, Sign.POSITIVE, high=MAX_LENGTH_M, optional=True)
    """Body width [m]; absent: the [vehicle] body's."""
    lane_change: bool = False
    """Whether SUMO may change its lane by itself (moving obstacles only)."""
    direction: Direction = Direction.SAME
    """``same`` or ``oncoming`` (on the nearest lane of the opposite direction)."""
    cut_in_at_s: float | None = bounded(None, Sign.NON_NEGATIVE, high=MAX_LENGTH_M, optional=True)
    """At this time after the ego's start it changes from the neighbouring lane (``cut_in_from``) to
    ``offset_m`` from the path [s]; absent: it never changes lane by itself."""
    cut_in_from: Side = Side.LEFT
    """With ``cut_in_at_s``: the side of the neighbouring lane it starts on (``left`` or ``right``)."""
    cut_in_duration_s: float = bounded(3.0, Sign.POSITIVE, high=MAX_LENGTH_M)
    """How long its lateral move takes [s]."""

    def __post_init__(self) -> None:
        object.__setattr__(self, "direction", _member("direction", Direction, self.direction))
        object.__setattr__(self, "cut_in_from", _member("cut_in_from", Side, self.cut_in_from))
        check_fields(self, "obstacle ")  # every number (m, m/s, s) at most MAX_LENGTH_M in size
        if not isinstance(self.lane_change, bool):
            raise ConfigError("obstacle lane_change must be true or false")
        if self.cut_in_at_s is not None and self.direction is Direction.ONCOMING:
            raise ConfigError("an oncoming obstacle cannot cut in (cut_in_at_s)")

    @property
    def parked(self) -> bool:
        return self.speed_mps == 0.0

    def size(self, body) -> tuple[float, float]:
        """(length, width) [m], the [vehicle] ``body``'s where absent."""
        return (body.length_m if self.length_m is None else self.length_m,
                body.width_m if self.width_m is None else self.width_m)


def _member(name: str, kind: type[enum.Enum], value: Any) -> Any:
    return enum_member(f"obstacle {name}", kind, value)


PAPER_OBSTACLE = ObstacleConfig(distance_m=20.0, offset_m=0.5)
"""The paper's parked car: 20 m ahead, 0.5 m to the left of the path."""

SHORTHAND = ("obstacle_distance_m", "obstacle_offset_m")
"""[scenario] keys that give one parked obstacle."""


def shorthand_obstacle(distance_m: float | None, offset_m: float | None,
                       base: tuple[ObstacleConfig, ...] = ()) -> ObstacleConfig:
    """One parked obstacle from the shorthand; a key left out keeps the single parked obstacle of
    ``base``'s value, else the paper's."""
    ref = base[0] if len(base) == 1 and base[0].parked and base[0].direction is Direction.SAME else PAPER_OBSTACLE
    return ObstacleConfig(ref.distance_m if distance_m is None else distance_m,
                          ref.offset_m if offset_m is None else offset_m)


def merge_obstacles(data: dict[str, Any], base: tuple[ObstacleConfig, ...]) -> dict[str, Any]:
    """``data`` (a TOML document as a dict) with its obstacles, in either form, as ``[scenario] obstacles``.

    ``[[obstacles]]`` and the shorthand in one document is an error; either replaces ``base``'s obstacles."""
    if "obstacles" not in data and not (isinstance(data.get("scenario"), dict)
                                        and any(k in data["scenario"] for k in SHORTHAND)):
        return data
    data = dict(data)
    table = data.pop("obstacles", None)
    scenario = dict(data.get("scenario", {})) if isinstance(data.get("scenario", {}), dict) else data["scenario"]
    if not isinstance(scenario, dict):
        return data  # config_from_dict reports it
    if "obstacles" in scenario:
        raise ConfigError("give the obstacles as [[obstacles]] tables, not as scenario.obstacles")
    short = {k: scenario.pop(k) for k in SHORTHAND if k in scenario}
    if table is not None and short:
        raise ConfigError(f"give the obstacles either as [[obstacles]] or as scenario.{'/'.join(SHORTHAND)} "
                          "(one parked obstacle), not both")
    if table is not None:
        if not isinstance(table, (list, tuple)) or not table or not all(isinstance(t, dict) for t in table):
            raise ConfigError("[[obstacles]] must be one or more tables")
        scenario["obstacles"] = list(table)
    else:
        for k, v in short.items():  # the obstacle's own bounds, under the shorthand's name
            check_value(f"scenario.{k}", v, field_bounds(ObstacleConfig, k.removeprefix("obstacle_")))
        scenario["obstacles"] = [shorthand_obstacle(short.get(SHORTHAND[0]), short.get(SHORTHAND[1]), base)]
    data["scenario"] = scenario
    return data


def obstacles_after_scenario(tables: dict[str, Any]) -> dict[str, Any]:
    """Plain tables of a configuration with [scenario]'s obstacles moved out, as the list ``obstacles`` right
    after it (TOML: ``[[obstacles]]``)."""
    out: dict[str, Any] = {}
    for name, table in tables.items():
        out[name] = table
        if name == "scenario":
            out["obstacles"] = list(table.pop("obstacles"))
    return out


def check_scenario_obstacles(scenario) -> tuple[ObstacleConfig, ...]:
    """Set a ScenarioConfig's obstacles (the shorthand's one, else the list, else the paper's), checked
    against its goal, and clear its shorthand; returns them."""
    distance, offset = scenario.obstacle_distance_m, scenario.obstacle_offset_m
    obstacles = tuple(scenario.obstacles)
    if distance is not None or offset is not None:
        if obstacles:
            raise ConfigError("give the obstacles either as obstacles or as obstacle_distance_m/obstacle_offset_m, "
                              "not both")
        obstacles = (shorthand_obstacle(distance, offset),)
    obstacles = obstacles or (PAPER_OBSTACLE,)
    for i, ob in enumerate(obstacles):
        if not isinstance(ob, ObstacleConfig):
            raise ConfigError(f"obstacles[{i}] must be an ObstacleConfig")
        if ob.distance_m >= scenario.goal_distance_m:
            raise ConfigError(f"obstacles[{i}].distance_m ({ob.distance_m:g} m) must be short of the goal: "
                              f"scenario.goal_distance_m must be beyond it ({scenario.goal_distance_m:g} m)")
    object.__setattr__(scenario, "obstacles", obstacles)
    object.__setattr__(scenario, "obstacle_distance_m", None)
    object.__setattr__(scenario, "obstacle_offset_m", None)
    return obstacles
