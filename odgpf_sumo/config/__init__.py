"""Frozen, self-validating configuration, loaded from TOML with unknown keys rejected.

Every section is a frozen dataclass whose ``__post_init__`` checks its values.
``load_config`` reads a ``scenario.toml``; ``config_to_toml`` writes the effective
configuration back in the same format, so a run can be repeated from it.
"""

from __future__ import annotations

import dataclasses
import enum
import math
from dataclasses import dataclass, field as dc_field, fields, replace
from pathlib import Path
from typing import Any

from odgpf_sumo.config.bounds import (
    MAX_BODY_M,
    MAX_LENGTH_M,
    MAX_RATE,
    MAX_TIME_S,
    MAX_VEHICLES,
    Sign,
    at_most,
    bounded,
    check_fields,
    check_steps,
)
from odgpf_sumo.config.choices import AttractiveKind, LateralAcceleration, MinimumRule, SpeedLaw, TieSide, WidthMargin  # noqa: F401  (re-exported)
from odgpf_sumo.config.controller import ControllerConfig  # re-exported: its own module
from odgpf_sumo.config.metrics import MetricsConfig  # re-exported: its own module
from odgpf_sumo.config.obstacles import (
    ObstacleConfig,
    check_scenario_obstacles,
    merge_obstacles,
    obstacles_after_scenario,
)
from odgpf_sumo.config.tomlio import dict_to_toml, enum_member, read_toml, section_from_dict
from odgpf_sumo.errors import ConfigError


@dataclass(frozen=True)
class VehicleConfig:
    """Vehicle geometry and limits; defaults are the paper's Tesla Model 3.

    The body is CARLA's Model 3 bounding box (4.79 m x 2.16 m, mirrors included),
    the box the paper's lidar saw. The centre of gravity is the box centre.
    """

    wheelbase_m: float = bounded(3.632, Sign.POSITIVE, high=MAX_BODY_M)
    """Wheelbase L [m] (paper, Eq. 1)."""
    cog_to_rear_axle_m: float = bounded(1.816, Sign.POSITIVE, high=MAX_BODY_M)
    """Distance l_r from the rear axle to the centre of gravity [m] (paper, Eq. 2)."""
    track_width_m: float = bounded(2.027, Sign.POSITIVE, high=MAX_BODY_M)
    """Track width T [m] (paper, Eqs. 3, 5, 10)."""
    cog_height_m: float = bounded(0.635, Sign.POSITIVE, high=MAX_BODY_M)
    """Centre-of-gravity height H [m]; Eq. 5 with a_c,max = 15.657 m/s^2 gives 0.635 m."""
    length_m: float = bounded(4.79, Sign.POSITIVE, high=MAX_BODY_M)
    """Body length [m]."""
    width_m: float = bounded(2.16, Sign.POSITIVE, high=MAX_BODY_M)
    """Body width [m]."""
    max_steer_deg: float = bounded(35.0, Sign.POSITIVE, high=90.0, high_open=True)
    """Road-wheel steering limit [deg]."""
    max_steer_rate_dps: float = bounded(60.0, Sign.POSITIVE, high=MAX_RATE)
    """Road-wheel steering rate limit [deg/s]."""
    max_accel_mps2: float = bounded(3.0, Sign.POSITIVE, high=MAX_RATE)
    """Acceleration limit [m/s^2]."""
    max_decel_mps2: float = bounded(6.0, Sign.POSITIVE, high=MAX_RATE)
    """Braking limit [m/s^2]."""

    def __post_init__(self) -> None:
        check_fields(self, "vehicle.")
        if self.cog_to_rear_axle_m >= self.wheelbase_m:
            raise ConfigError("vehicle.cog_to_rear_axle_m must be smaller than vehicle.wheelbase_m")

    @property
    def max_lat_acc_mps2(self) -> float:
        """Rollover limit a_c,max = g T / (2 H) [m/s^2] (paper, Eq. 5)."""
        return GRAVITY_MPS2 * self.track_width_m / (2.0 * self.cog_height_m)


GRAVITY_MPS2 = 9.81
"""The paper's g [m/s^2]."""


@dataclass(frozen=True)
class LidarConfig:
    """The emulated 2D lidar."""

    fov_deg: float = bounded(360.0, Sign.POSITIVE, high=360.0)
    """Field of view [deg], centred on the vehicle's heading."""
    resolution_deg: float = bounded(0.5, Sign.POSITIVE, low=0.01, high=360.0)
    """Angle between neighbouring beams [deg]."""
    range_m: float = bounded(70.0, Sign.POSITIVE, high=MAX_RATE)
    """Maximum detection distance d_max [m] (Eq. 11)."""
    mount_x_m: float = bounded(0.0, low=-MAX_BODY_M, high=MAX_BODY_M)
    """Mount point ahead of the vehicle centre [m]."""
    mount_y_m: float = bounded(0.0, low=-MAX_BODY_M, high=MAX_BODY_M)
    """Mount point left of the vehicle centre [m]."""
    cluster_gap_m: float = bounded(1.0, Sign.POSITIVE, high=MAX_RATE)
    """Neighbouring returns whose ranges differ by more than this start a new obstacle [m]."""

    def __post_init__(self) -> None:
        check_fields(self, "lidar.")
        if self.resolution_deg > self.fov_deg:
            raise ConfigError("lidar.resolution_deg must not exceed lidar.fov_deg")


@dataclass(frozen=True)
class FieldConfig:
    """ODG-PF constants (Eqs. 6-12) and the candidate headings."""

    gamma_linear: float = bounded(1.8, Sign.POSITIVE, high=1e6)
    """gamma_l of Eq. 6 [1/deg]."""
    gamma_parabola: float = bounded(0.03, Sign.POSITIVE, high=1e6)
    """gamma_p of Eq. 7 [1/deg^2]."""
    gamma_exponential: float = bounded(1.08, Sign.POSITIVE, low=1.0, low_open=True, high=10.0)
    """gamma_e of Eq. 8, the base of an exponent in degrees."""
    gamma_modified_linear: float = bounded(0.8, Sign.POSITIVE, high=1e6)
    """Eq. 9's linear constant, the paper's gamma_cl [1/deg]."""
    gamma_modified_exponential: float = bounded(1.07, Sign.POSITIVE, low=1.0, low_open=True, high=10.0)
    """Eq. 9's exponential base, the paper's gamma_ce, of an exponent in degrees."""
    window_deg: float = bounded(60.0, Sign.POSITIVE, high=180.0)
    """Candidate headings span +-window around the current heading [deg]."""
    resolution_deg: float = bounded(0.1, Sign.POSITIVE, low=0.001, high=180.0)
    """Spacing of the candidate headings [deg]; the minimum is refined below it."""
    width_margin: WidthMargin = WidthMargin.FULL_TRACK
    """What Eq. 10 adds to the obstacle's half extent (see WidthMargin); TOML: 'full_track' or 'half_track'."""
    minimum_rule: MinimumRule = MinimumRule.GLOBAL
    """How the heading is picked from the field (see MinimumRule); TOML: 'global' or 'nearest_local'."""
    tie_side: TieSide = TieSide.OVERTAKING
    """The side a tie between minima goes to (see TieSide); TOML: 'overtaking', 'left' or 'right'. Outside a
    network (the pure core) OVERTAKING is the left, as in right-hand traffic."""
    predict_s: float = bounded(0.0, Sign.NON_NEGATIVE, high=60.0)
    """Beyond the paper: moving vehicles also repel from their outline swept over this long (core/prediction.py) [s]."""

    def __post_init__(self) -> None:
        # the enums' values are accepted too, as in TOML: FieldConfig(minimum_rule="nearest_local")
        object.__setattr__(self, "width_margin", enum_member("field.width_margin", WidthMargin, self.width_margin))
        object.__setattr__(self, "minimum_rule", enum_member("field.minimum_rule", MinimumRule, self.minimum_rule))
        object.__setattr__(self, "tie_side", enum_member("field.tie_side", TieSide, self.tie_side))
        check_fields(self, "field.")


@dataclass(frozen=True)
class ScenarioConfig:
    """Where the scenario sits in the network, and its obstacles (TOML: ``[[obstacles]]``,
    odgpf_sumo/config/obstacles.py).

    The first same-direction obstacle stands on the centre of ``lane``; the ego's straight path runs
    parallel to it, that obstacle's ``offset_m`` to its right; the others stand at their offsets from the path.
    An empty ``lane`` means: pick the straight stretch where it fits best.
    """

    lane: str = ""
    """SUMO lane id that holds the obstacle; '' picks one automatically."""
    ego_start_m: float = bounded(-1.0, low=-MAX_LENGTH_M, high=MAX_LENGTH_M)
    """Ego centre's position along the lane [m]; negative picks one automatically."""
    obstacles: tuple[ObstacleConfig, ...] = ()
    """The obstacles; none given: the paper's parked car. The shorthand below gives one parked obstacle."""
    obstacle_distance_m: float | None = None  # its centre ahead of the ego centre [m]
    obstacle_offset_m: float | None = None  # its centre left of the ego's path [m]
    goal_distance_m: float = bounded(70.0, Sign.POSITIVE, high=MAX_LENGTH_M)
    """Goal straight ahead of the ego's start [m]."""
    speed_mps: float = bounded(5.0, Sign.POSITIVE, high=100.0)
    """The ego's target and initial speed [m/s]."""
    goal_tolerance_m: float = bounded(0.0, Sign.NON_NEGATIVE, high=MAX_LENGTH_M)
    """The goal is reached when the ego centre is this close to the goal line [m]."""
    max_time_s: float = bounded(60.0, Sign.POSITIVE, high=MAX_TIME_S)
    """A run that has not reached the goal by then stops [s]."""
    stopped_end_s: float = bounded(5.0, Sign.POSITIVE, high=MAX_TIME_S)
    """A run whose ego stands still (core.speed_law.STOPPED_SPEED_MPS) this long ends as stopped (end_reason);
    only a speed law other than the paper's constant one can stop it [s]."""
    require_fit: bool = False
    """Refuse a stretch without room for the manoeuvre on same-direction passenger lanes, instead of
    taking the best one with a warning (README, "Valid runs")."""

    def __post_init__(self) -> None:
        if not isinstance(self.lane, str):
            raise ConfigError("scenario.lane must be a string")
        if not isinstance(self.require_fit, bool):
            raise ConfigError("scenario.require_fit must be true or false")
        check_fields(self, "scenario.")
        if any(c in self.lane for c in "\n\r\0"):
            raise ConfigError(f"scenario.lane must be one line, got {self.lane!r}")
        check_scenario_obstacles(self)  # sets obstacles, clears the shorthand


MAX_SEED = 2**31 - 1
"""SUMO reads --seed as a 32-bit signed integer."""


@dataclass(frozen=True)
class SimulationConfig:
    """How SUMO runs."""

    step_length_s: float = bounded(0.05, Sign.POSITIVE, low=0.001, high=1.0)  # SUMO counts in ms
    """SUMO step and integration step [s]."""
    seed: int = bounded(0, low=0, high=MAX_SEED, integer=True)
    """SUMO's random seed and the traffic seed."""
    additional_files: tuple[str, ...] = ()
    """SUMO additional files loaded with the network (``--additional``), absolute paths."""
    lateral_resolution_m: float = bounded(0.0, Sign.NON_NEGATIVE, high=100.0)
    """SUMO's sublane model (``--lateral-resolution``), stripes this wide [m]; 0: off (docs/batch.md)."""
    lane_change_duration_s: float = bounded(-1.0, high=600.0)
    """SUMO's continuous lane change of the lane-based model (``--lanechange.duration``): a lane change takes
    this long [s]; 0: instantaneous; negative: DEFAULT_LANE_CHANGE_DURATION_S in runs with traffic unless the
    sublane model is on, else 0 (``lane_change_duration_in``; docs/batch.md#the-sublane-model)."""

    def __post_init__(self) -> None:
        check_fields(self, "simulation.")
        if self.lane_change_duration_s > 0 and self.lateral_resolution_m > 0:
            raise ConfigError("simulation.lane_change_duration_s (--lane-change-duration) and "
                              "simulation.lateral_resolution_m (--lateral-resolution) exclude each other: SUMO's "
                              "continuous lane change is for its lane-based model; give one of them")
        object.__setattr__(self, "additional_files", _strings("simulation.additional_files", self.additional_files))


DEFAULT_LANE_CHANGE_DURATION_S = 2.0
"""A traffic vehicle's lane change takes this long unless configured (docs/batch.md#the-sublane-model) [s]."""


def lane_change_duration_in(simulation: SimulationConfig, traffic: bool) -> float:
    """The ``--lanechange.duration`` a run uses [s] (0: none): ``simulation.lane_change_duration_s`` if given
    (0 or more), else DEFAULT_LANE_CHANGE_DURATION_S in a run with ``traffic`` on the lane-based model, else 0."""
    if simulation.lane_change_duration_s >= 0:
        return float(simulation.lane_change_duration_s)
    return DEFAULT_LANE_CHANGE_DURATION_S if traffic and simulation.lateral_resolution_m <= 0 else 0.0


@dataclass(frozen=True)
class TrafficConfig:
    """Surrounding traffic, its warm-up, the ego's clear start (sim/traffic.py); no vehicles nor route_files: none."""

    vehicles: int = bounded(0, Sign.NON_NEGATIVE, high=MAX_VEHICLES, integer=True)
    """Random traffic: about this many vehicles in the network, from SUMO's randomTrips [-]."""
    route_files: tuple[str, ...] = ()
    """A given demand (SUMO routes or trips, one path per entry) instead of random traffic; () for none. The key
    before it, ``route_file`` (one string, the files comma-joined), still loads (``config_from_dict``)."""
    begin_s: float = bounded(-1.0, low=-365 * MAX_TIME_S, high=365 * MAX_TIME_S)
    """Simulation begin [s]; negative: 0 for random traffic, the earliest departure of route_files."""
    warmup_s: float = bounded(300.0, Sign.NON_NEGATIVE, high=MAX_TIME_S)
    """Traffic runs at least this long around the parked obstacle before the ego starts [s] (docs/batch.md)."""
    warmup_until_traffic: bool = True
    """Then on until traffic is on the ego's stretch or in lidar range of its start (--warmup auto)."""
    warmup_max_s: float = 3600.0
    """The longest warm-up while it waits for traffic [s]."""
    warmup_step_s: float = bounded(1.0, Sign.POSITIVE, low=0.001, high=60.0)
    """SUMO's step during the warm-up [s] (SUMO's default); the runs use simulation.step_length_s."""
    clear_behind_m: float = bounded(15.0, Sign.NON_NEGATIVE, high=1000.0)
    """The start zone reaches this far behind the ego's box [m] (a follower's braking room)."""
    clear_ahead_m: float = bounded(2.0, Sign.NON_NEGATIVE, high=1000.0)
    """The start zone reaches this far ahead of the ego's box [m]."""

    def __post_init__(self) -> None:
        check_fields(self, "traffic.")
        object.__setattr__(self, "route_files", _strings("traffic.route_files", self.route_files))
        if any("," in p for p in self.route_files):  # SUMO's -r joins them with commas
            raise ConfigError(f"traffic.route_files: one path per string, without commas, got {self.route_files!r}")
        if self.vehicles and self.route_files:
            raise ConfigError("traffic.vehicles and traffic.route_files exclude each other")
        if self.warmup_until_traffic:  # the longest warm-up counts only while it waits for traffic
            if not self.warmup_s <= self.warmup_max_s < math.inf:
                raise ConfigError(f"traffic.warmup_max_s must be finite, at least warmup_s, got {self.warmup_max_s!r}")
            at_most("traffic.warmup_max_s", self.warmup_max_s, MAX_TIME_S)

    @property
    def enabled(self) -> bool:
        """Whether there is any surrounding traffic."""
        return bool(self.vehicles or self.route_files)


def _strings(name: str, value: Any) -> tuple[str, ...]:
    """A list of non-empty strings as a tuple; ConfigError otherwise."""
    if isinstance(value, str) or not isinstance(value, (list, tuple)) or not all(
            isinstance(v, str) and v.strip() for v in value):
        raise ConfigError(f"{name} must be a list of non-empty strings, got {value!r}")
    return tuple(value)


@dataclass(frozen=True)
class RunConfig:
    """What a run runs."""

    functions: tuple[str, ...] = tuple(k.value for k in AttractiveKind)
    """Attractive functions: built-in names (linear, parabola, exponential, modified; 'all' for the
    four) and your own as 'module:attr' or 'name=module:attr' (docs/api.md). Built-ins run first, in
    this order, then yours in the order given; each is compared with linear."""
    controllers: tuple[str, ...] = ()
    """Controllers other than ODG-PF that run beside the functions' ODG-PF runs: 'module:attr' (or
    'name=module:attr') of a core.control.Controller (docs/api.md); 'odgpf' names the ODG-PF runs themselves."""

    def __post_init__(self) -> None:
        object.__setattr__(self, "functions", _strings("run.functions", self.functions))
        if isinstance(self.controllers, list):
            object.__setattr__(self, "controllers", tuple(self.controllers))
        if self.controllers:
            object.__setattr__(self, "controllers", _strings("run.controllers", self.controllers))
        if not self.functions:
            raise ConfigError("run.functions must name at least one function")
        for entry in self.functions:
            if "," in entry or entry != entry.strip():
                raise ConfigError(f"run.functions: one function per string, got {entry!r}")


@dataclass(frozen=True)
class Config:
    """The whole effective configuration of a run."""

    scenario: ScenarioConfig = dc_field(default_factory=ScenarioConfig)
    vehicle: VehicleConfig = dc_field(default_factory=VehicleConfig)
    lidar: LidarConfig = dc_field(default_factory=LidarConfig)
    field: FieldConfig = dc_field(default_factory=FieldConfig)
    controller: ControllerConfig = dc_field(default_factory=ControllerConfig)
    simulation: SimulationConfig = dc_field(default_factory=SimulationConfig)
    traffic: TrafficConfig = dc_field(default_factory=TrafficConfig)
    run: RunConfig = dc_field(default_factory=RunConfig)
    metrics: MetricsConfig = dc_field(default_factory=MetricsConfig)

    def __post_init__(self) -> None:
        check_steps(self.scenario.max_time_s, self.simulation.step_length_s)


def config_from_dict(data: dict[str, Any], base: Config | None = None) -> Config:
    """Build a Config from nested dicts, on top of ``base`` (defaults when None)."""
    base = base or Config()
    data = merge_obstacles(data, base.scenario.obstacles)
    sections = {f.name: f for f in fields(Config)}
    unknown = sorted(set(data) - set(sections))
    if unknown:
        raise ConfigError(f"unknown section [{unknown[0]}] (known: {', '.join(sorted(sections))})")
    updates = {}
    for name, value in data.items():
        current = {f.name: getattr(getattr(base, name), f.name) for f in fields(getattr(base, name))}
        if not isinstance(value, dict):
            raise ConfigError(f"[{name}] must be a table")
        current.update(_old_route_file(value) if name == "traffic" else value)
        updates[name] = section_from_dict(type(getattr(base, name)), current, name)
    return replace(base, **updates)


def _old_route_file(traffic: dict[str, Any]) -> dict[str, Any]:
    """[traffic] with the old key ``route_file`` (a string, the files comma-joined) as ``route_files``."""
    if "route_file" not in traffic:
        return traffic
    if "route_files" in traffic or not isinstance(traffic["route_file"], str):
        raise ConfigError("traffic.route_file (the old key) must be a string, and not beside traffic.route_files")
    return {("route_files" if k == "route_file" else k): [p.strip() for p in v.split(",") if p.strip()]
            if k == "route_file" else v for k, v in traffic.items()}


def load_config(path: Path, base: Config | None = None) -> Config:
    """Read a TOML file into a Config; unknown sections and keys are errors."""
    # [provenance]: read past, a mismatch a warning; a real cycle (version imports config.tomlio)
    from odgpf_sumo.version import split_provenance  # noqa: PLC0415  (cycle: version -> config.tomlio -> config)

    data = split_provenance(path, read_toml(path))
    try:
        return config_from_dict(data, base)
    except ConfigError as exc:
        raise ConfigError(f"{path}: {exc}") from None


def config_to_dict(config: Config) -> dict[str, dict[str, Any]]:
    """The configuration as nested plain dicts; an enum field as its value (as in TOML), an absent one left out."""
    return obstacles_after_scenario({f.name: dataclasses.asdict(getattr(config, f.name), dict_factory=_plain_dict)
                                     for f in fields(Config)})


def _plain_dict(items: list[tuple[str, Any]]) -> dict[str, Any]:
    return {k: v.value if isinstance(v, enum.Enum) else v for k, v in items if v is not None}


def config_to_toml(config: Config, header: str = "") -> str:
    """The effective configuration as TOML that ``load_config`` reads back unchanged."""
    return dict_to_toml(config_to_dict(config), header)
