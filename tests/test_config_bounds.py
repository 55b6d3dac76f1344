"""Each configuration field's bounds, declared once in its field's metadata and checked by the one
validator (issue 22, item 4): bounds.bounded / check_fields / check_value."""

from __future__ import annotations

import dataclasses
import math

import pytest

from odgpf_sumo.config import (
    MAX_SEED,
    ControllerConfig,
    FieldConfig,
    LidarConfig,
    MetricsConfig,
    ScenarioConfig,
    SimulationConfig,
    TrafficConfig,
    VehicleConfig,
    config_from_dict,
)
from odgpf_sumo.config.bounds import (
    BOUNDS_KEY,
    MAX_LENGTH_M,
    Bounds,
    Sign,
    bounded,
    check_fields,
    check_value,
    field_bounds,
)
from odgpf_sumo.config.obstacles import ObstacleConfig
from odgpf_sumo.errors import ConfigError

SECTIONS = (VehicleConfig, LidarConfig, FieldConfig, ScenarioConfig, SimulationConfig, TrafficConfig,
            ControllerConfig, MetricsConfig, ObstacleConfig)
UNBOUNDED = {
    "ScenarioConfig.obstacle_distance_m", "ScenarioConfig.obstacle_offset_m",  # ObstacleConfig's own bounds
    "TrafficConfig.warmup_max_s",  # bounded only while the warm-up waits for traffic (its __post_init__)
}


def test_every_number_of_every_section_declares_its_bounds():
    missing = [f"{cls.__name__}.{f.name}" for cls in SECTIONS for f in dataclasses.fields(cls)
               if f.type in ("float", "int", "float | None") and BOUNDS_KEY not in f.metadata]
    assert sorted(missing) == sorted(UNBOUNDED)


def test_the_100_km_bound_is_one_constant():
    assert MAX_LENGTH_M == 100_000.0
    for cls, name in ((ScenarioConfig, "goal_distance_m"), (ScenarioConfig, "goal_tolerance_m"),
                      (ControllerConfig, "lookahead_m"), (ObstacleConfig, "distance_m"),
                      (ObstacleConfig, "cut_in_at_s")):
        assert field_bounds(cls, name).high is MAX_LENGTH_M, (cls, name)
    assert field_bounds(ScenarioConfig, "ego_start_m")[1:3] == (-MAX_LENGTH_M, MAX_LENGTH_M)
    with pytest.raises(ConfigError, match=r"^controller.lookahead_m must be at most 100000, got 100000.5$"):
        ControllerConfig(lookahead_m=100_000.5)


@pytest.mark.parametrize("bounds, value, message", [
    (Bounds(Sign.POSITIVE), 0.0, "x must be a positive number, got 0.0"),
    (Bounds(Sign.POSITIVE), math.inf, "x must be a positive number, got inf"),
    (Bounds(Sign.NON_NEGATIVE), -0.5, "x must be a non-negative number, got -0.5"),
    (Bounds(Sign.FINITE), math.nan, "x must be a finite number, got nan"),
    (Bounds(Sign.FINITE), True, "x must be a finite number, got True"),
    (Bounds(Sign.FINITE), "1", "x must be a finite number, got '1'"),
    (Bounds(Sign.POSITIVE, high=100.0), 100.5, "x must be at most 100, got 100.5"),
    (Bounds(Sign.POSITIVE, low=0.01, high=360.0), 0.005, "x must be from 0.01 to 360, got 0.005"),
    (Bounds(Sign.POSITIVE, low=1.0, low_open=True, high=10.0), 1.0, "x must be greater than 1, got 1.0"),
    (Bounds(Sign.POSITIVE, low=1.0, low_open=True, high=10.0), 10.5, "x must be at most 10, got 10.5"),
    (Bounds(Sign.POSITIVE, high=90.0, high_open=True), 90.0, "x must be below 90, got 90.0"),
    (Bounds(Sign.NON_NEGATIVE, integer=True), 1.0, "x must be a non-negative integer, got 1.0"),
    (Bounds(Sign.POSITIVE, integer=True, high=10_000), 0, "x must be a positive integer, got 0"),
    (Bounds(low=0, high=MAX_SEED, integer=True), -1, "x must be from 0 to 2147483647, got -1"),
    (Bounds(low=0, high=MAX_SEED, integer=True), 2.5, "x must be an integer, got 2.5"),
    (Bounds(Sign.POSITIVE), None, "x must be a positive number, got None"),
])
def test_one_value_against_its_bounds(bounds, value, message):
    with pytest.raises(ConfigError) as caught:
        check_value("x", value, bounds)
    assert str(caught.value) == message


@pytest.mark.parametrize("bounds, value", [
    (Bounds(Sign.POSITIVE, high=100.0), 100.0), (Bounds(Sign.NON_NEGATIVE), 0), (Bounds(Sign.FINITE), -1e300),
    (Bounds(Sign.POSITIVE, low=1.0, low_open=True), 1.0000001), (Bounds(Sign.POSITIVE, high=90.0, high_open=True),
                                                                  89.99),
    (Bounds(low=0, high=MAX_SEED, integer=True), MAX_SEED), (Bounds(Sign.POSITIVE, optional=True), None),
])
def test_values_within_their_bounds_pass(bounds, value):
    check_value("x", value, bounds)


def test_the_validator_walks_the_fields_metadata_in_order():
    @dataclasses.dataclass(frozen=True)
    class Toy:
        a_m: float = bounded(1.0, Sign.POSITIVE, high=5.0)
        free: str = "not checked"
        b_s: float | None = bounded(None, Sign.NON_NEGATIVE, optional=True)

    check_fields(Toy(), "toy.")
    assert Toy.a_m == 1.0 and field_bounds(Toy, "a_m") == Bounds(Sign.POSITIVE, high=5.0)
    with pytest.raises(ConfigError, match=r"^toy.a_m must be at most 5, got 6.0$"):
        check_fields(Toy(a_m=6.0, b_s=-1.0), "toy.")  # the first field first
    with pytest.raises(ConfigError, match=r"^toy.b_s must be a non-negative number, got -1.0$"):
        check_fields(Toy(b_s=-1.0), "toy.")


def test_the_sections_report_their_fields_bounds():
    # through the constructors and through TOML, as before the bounds moved into the fields
    with pytest.raises(ConfigError, match=r"^vehicle.max_steer_deg must be below 90, got 90.0$"):
        VehicleConfig(max_steer_deg=90.0)
    with pytest.raises(ConfigError, match=r"^field.gamma_exponential must be greater than 1, got 0.9$"):
        config_from_dict({"field": {"gamma_exponential": 0.9}})
    with pytest.raises(ConfigError, match=r"^simulation.seed must be from 0 to 2147483647, got -1$"):
        config_from_dict({"simulation": {"seed": -1}})
    with pytest.raises(ConfigError, match=r"^traffic.vehicles must be at most 100000, got 100001$"):
        TrafficConfig(vehicles=100_001)
    with pytest.raises(ConfigError, match=r"^obstacle offset_m must be from -100000 to 100000, got -100001.0$"):
        ObstacleConfig(offset_m=-100_001.0)
    with pytest.raises(ConfigError, match=r"^scenario.obstacle_distance_m must be a positive number, got 0$"):
        config_from_dict({"scenario": {"obstacle_distance_m": 0}})  # the shorthand: the obstacle's own bounds
    with pytest.raises(ConfigError, match=r"^traffic.warmup_max_s must be at most 86400, got 90000.0$"):
        TrafficConfig(warmup_max_s=90_000.0)
    TrafficConfig(warmup_until_traffic=False, warmup_max_s=90_000.0)  # unused then: not checked
    assert VehicleConfig().length_m == 4.79 and MetricsConfig.ttc_threshold_s == 1.5  # the defaults stay
