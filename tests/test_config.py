import math
from dataclasses import replace
from pathlib import Path

import pytest

from odgpf_sumo.config import (
    AttractiveKind,
    Config,
    ConfigError,
    FieldConfig,
    MinimumRule,
    VehicleConfig,
    WidthMargin,
    config_from_dict,
    config_to_dict,
    config_to_toml,
    load_config,
)


def test_defaults_are_the_papers_model_3():
    v = VehicleConfig()
    assert (v.wheelbase_m, v.cog_to_rear_axle_m, v.track_width_m) == (3.632, 1.816, 2.027)
    # Eq. 5: a_c,max = g T / (2 H) = 9.81 * 2.027 / (2 * 0.635) = 15.657 m/s^2
    assert v.max_lat_acc_mps2 == pytest.approx(15.657, abs=5e-4)


def test_toml_round_trip(tmp_path: Path):
    cfg = config_from_dict({"scenario": {"speed_mps": 7, "lane": "a_0"}, "field": {"minimum_rule": "nearest_local"}})
    assert cfg.scenario.speed_mps == 7.0 and isinstance(cfg.scenario.speed_mps, float)
    assert cfg.field.minimum_rule is MinimumRule.NEAREST_LOCAL
    assert cfg.field.width_margin is WidthMargin.FULL_TRACK
    path = tmp_path / "c.toml"
    text = config_to_toml(cfg, "a header\nsecond line")
    assert 'minimum_rule = "nearest_local"' in text and 'width_margin = "full_track"' in text
    path.write_text(text)
    assert load_config(path) == cfg


def test_enum_fields_take_members_or_their_values():
    by_value = FieldConfig(minimum_rule="nearest_local", width_margin="half_track")
    assert by_value == FieldConfig(minimum_rule=MinimumRule.NEAREST_LOCAL, width_margin=WidthMargin.HALF_TRACK)
    assert by_value.minimum_rule is MinimumRule.NEAREST_LOCAL and by_value.width_margin is WidthMargin.HALF_TRACK
    assert replace(FieldConfig(), minimum_rule="nearest_local").minimum_rule is MinimumRule.NEAREST_LOCAL
    assert config_to_dict(Config())["field"]["minimum_rule"] == "global"
    on_top = config_from_dict({"field": {"width_margin": "half_track"}}, config_from_dict({"field": {
        "minimum_rule": "nearest_local"}}))
    assert (on_top.field.minimum_rule, on_top.field.width_margin) == (MinimumRule.NEAREST_LOCAL, WidthMargin.HALF_TRACK)
    with pytest.raises(ConfigError, match="field.width_margin must be one of full_track, half_track, got 'full'"):
        FieldConfig(width_margin="full")
    with pytest.raises(ConfigError, match="field.minimum_rule must be one of global, nearest_local"):
        FieldConfig(minimum_rule=WidthMargin.FULL_TRACK)


def test_committed_scenario_loads(network_dir: Path):
    cfg = load_config(network_dir / "scenario.toml")
    assert [(ob.distance_m, ob.offset_m, ob.speed_mps) for ob in cfg.scenario.obstacles] == [(20.0, 0.5, 0.0)]
    assert cfg.scenario.goal_distance_m == 70.0


@pytest.mark.parametrize("data, fragment", [
    ({"scenario": {"speed": 5}}, "unknown key scenario.speed"),
    ({"scenaro": {}}, "unknown section [scenaro]"),
    ({"scenario": {"speed_mps": -1}}, "scenario.speed_mps must be a positive number"),
    ({"scenario": {"speed_mps": "fast"}}, "scenario.speed_mps must be a number"),
    ({"scenario": {"speed_mps": True}}, "scenario.speed_mps must be a number"),
    ({"scenario": {"goal_distance_m": 10}}, "goal_distance_m must be beyond"),
    ({"field": {"minimum_rule": "lowest"}}, "field.minimum_rule must be one of global, nearest_local"),
    ({"field": {"width_margin": 1}}, "field.width_margin must be one of full_track, half_track, got 1"),
    ({"field": {"gamma_exponential": 0.9}}, "greater than 1"),
    ({"lidar": {"fov_deg": 400}}, "at most 360"),
    ({"simulation": {"seed": 1.5}}, "must be an integer"),
    ({"vehicle": {"cog_to_rear_axle_m": 4.0}}, "smaller than vehicle.wheelbase_m"),
    ({"vehicle": {"width_m": math.nan}}, "positive number"),
])
def test_bad_values_are_rejected_with_their_name(data, fragment):
    with pytest.raises(ConfigError) as err:
        config_from_dict(data)
    assert fragment in str(err.value)


def test_bad_toml_file_is_a_config_error(tmp_path: Path):
    path = tmp_path / "bad.toml"
    path.write_text("[scenario\nspeed_mps = 3")
    with pytest.raises(ConfigError, match="not valid TOML"):
        load_config(path)


def test_configs_are_frozen():
    cfg = Config()
    with pytest.raises(Exception):
        cfg.scenario.speed_mps = 3.0  # type: ignore[misc]


def test_kind_values_are_the_csv_names():
    assert [k.value for k in AttractiveKind] == ["linear", "parabola", "exponential", "modified"]


def test_the_warm_up_waits_for_traffic_by_default_within_its_bounds():
    tr = Config().traffic
    assert (tr.warmup_s, tr.warmup_until_traffic, tr.warmup_max_s) == (300.0, True, 3600.0)
    assert Config().simulation.lateral_resolution_m == 0.0  # SUMO's lane-based model
    with pytest.raises(ConfigError, match="traffic.warmup_max_s must be finite, at least warmup_s"):
        config_from_dict({"traffic": {"warmup_s": 600, "warmup_max_s": 500}})
    with pytest.raises(ConfigError, match="traffic.warmup_max_s"):
        config_from_dict({"traffic": {"warmup_max_s": math.inf}})
    # a fixed warm-up does not wait, so its maximum does not matter
    fixed = config_from_dict({"traffic": {"warmup_s": 5000, "warmup_until_traffic": False}}).traffic
    assert (fixed.warmup_s, fixed.warmup_until_traffic) == (5000.0, False)
    with pytest.raises(ConfigError, match="traffic.warmup_until_traffic must be true or false"):
        config_from_dict({"traffic": {"warmup_until_traffic": "auto"}})
    with pytest.raises(ConfigError, match="simulation.lateral_resolution_m must be a non-negative number"):
        config_from_dict({"simulation": {"lateral_resolution_m": -0.8}})
    back = config_from_dict({"simulation": {"lateral_resolution_m": 0.8}, "traffic": {"warmup_max_s": 900}})
    assert (back.simulation.lateral_resolution_m, back.traffic.warmup_max_s) == (0.8, 900.0)


def test_traffic_changes_lane_in_two_seconds_by_default_and_the_sublane_model_excludes_it():
    from odgpf_sumo.config import lane_change_duration_in

    sim = Config().simulation
    assert sim.lane_change_duration_s == -1.0  # automatic: ...
    assert lane_change_duration_in(sim, traffic=True) == 2.0  # ... 2 s in traffic
    assert lane_change_duration_in(sim, traffic=False) == 0.0  # ... and none without (the paper's runs)
    sublane = config_from_dict({"simulation": {"lateral_resolution_m": 0.8}}).simulation
    assert lane_change_duration_in(sublane, traffic=True) == 0.0
    given = config_from_dict({"simulation": {"lane_change_duration_s": 3}}).simulation
    assert lane_change_duration_in(given, traffic=True) == lane_change_duration_in(given, traffic=False) == 3.0
    assert lane_change_duration_in(config_from_dict({"simulation": {"lane_change_duration_s": 0}}).simulation,
                                   traffic=True) == 0.0
    with pytest.raises(ConfigError, match="lane_change_duration_s .* and simulation.lateral_resolution_m .* exclude"):
        config_from_dict({"simulation": {"lateral_resolution_m": 0.8, "lane_change_duration_s": 2}})
    with pytest.raises(ConfigError, match="simulation.lane_change_duration_s must be at most 600"):
        config_from_dict({"simulation": {"lane_change_duration_s": 601}})
    with pytest.raises(ConfigError, match="simulation.lane_change_duration_s must be a finite number"):
        config_from_dict({"simulation": {"lane_change_duration_s": math.nan}})


def test_lateral_acceleration_reading(tmp_path: Path):
    from odgpf_sumo.config import LateralAcceleration

    assert Config().metrics.lateral_acceleration is LateralAcceleration.YAW
    cfg = config_from_dict({"metrics": {"lateral_acceleration": "eq4_slip"}})
    assert cfg.metrics.lateral_acceleration is LateralAcceleration.EQ4_SLIP
    path = tmp_path / "c.toml"
    path.write_text(config_to_toml(cfg))
    assert 'lateral_acceleration = "eq4_slip"' in path.read_text() and load_config(path) == cfg
    with pytest.raises(ConfigError, match="metrics.lateral_acceleration must be one of yaw, cg, eq4_slip, eq4_yaw"):
        config_from_dict({"metrics": {"lateral_acceleration": "body"}})


def test_route_files_are_a_list_and_the_old_comma_joined_route_file_still_loads(tmp_path: Path):
    new = tmp_path / "new.toml"
    new.write_text('[traffic]\nroute_files = ["a.rou.xml", "b.rou.xml"]\n')
    old = tmp_path / "old.toml"  # a config.toml written before route_files
    old.write_text('[traffic]\nroute_file = "a.rou.xml, b.rou.xml"\nwarmup_s = 60.0\n')
    assert load_config(new).traffic.route_files == ("a.rou.xml", "b.rou.xml")
    assert load_config(old).traffic == replace(load_config(new).traffic, warmup_s=60.0)
    assert config_from_dict({"traffic": {"route_file": ""}}).traffic.route_files == ()
    assert not config_from_dict({"traffic": {"route_file": ""}}).traffic.enabled
    # written back, it is the new key, and it reads back unchanged
    again = tmp_path / "again.toml"
    again.write_text(config_to_toml(load_config(old)))
    assert "route_files = [" in again.read_text() and load_config(again) == load_config(old)
    for bad, match in (({"route_files": "a.rou.xml"}, "traffic.route_files must be a list"),
                       ({"route_files": ["a.xml,b.xml"]}, "one path per string"),
                       ({"route_file": "a.xml", "route_files": ["b.xml"]}, "not beside traffic.route_files"),
                       ({"route_files": ["a.xml"], "vehicles": 5}, "exclude each other")):
        with pytest.raises(ConfigError, match=match):
            config_from_dict({"traffic": bad})
