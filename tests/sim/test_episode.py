"""The scenario in a real SUMO simulation."""

import math
from dataclasses import replace

import pytest

from odgpf_sumo.config import AttractiveKind, load_config
from odgpf_sumo.sim.driver import RunSetup, run_functions
from odgpf_sumo.sim.metrics import TIMESERIES_COLUMNS
from odgpf_sumo.sim.scenario import place_scenario
from odgpf_sumo.sumo.network import find_network, read_road_network

pytestmark = pytest.mark.sumo


@pytest.fixture(scope="module")
def setup(network_dir):
    cfg = load_config(network_dir / "scenario.toml")
    net_file = find_network(network_dir)
    placement = place_scenario(read_road_network(net_file), cfg.scenario, cfg.vehicle)
    return net_file, placement, cfg


@pytest.fixture(scope="module")
def results(setup):
    net_file, placement, cfg = setup
    return [r.result for r in run_functions(RunSetup(net_file, placement, cfg), list(AttractiveKind))]


def test_every_function_avoids_and_reaches_the_goal(results):
    assert [r.function for r in results] == ["linear", "parabola", "exponential", "modified"]
    for r in results:
        s = r.summary
        assert s.reached_goal and not s.collided, r.function
        assert s.min_gap_m > 0.3
        # 70 m at 5 m/s, a little more along a curved path
        assert 14.0 <= s.time_to_goal_s <= 15.0


def test_sumo_shows_the_ego_where_the_controller_put_it(results):
    for r in results:
        err = r.timeseries[:, TIMESERIES_COLUMNS.index("sumo_position_error_m")]
        assert not any(math.isnan(e) for e in err)
        assert max(err) < 1e-6, r.function


def test_the_lidar_sees_the_parked_obstacle_from_the_start(results, setup):
    _, placement, cfg = setup
    for r in results:
        assert len(r.initial_obstacles) == 1
        # the obstacle's near face is 20 - 4.79/2 = 17.605 m ahead of the ego's centre
        assert r.initial_obstacles.distance_m[0] == pytest.approx(17.605, abs=0.01)
        assert len(r.obstacle_boxes) == 1
        first = placement.obstacles[0]
        assert (r.obstacle_boxes.x_m[0], r.obstacle_boxes.y_m[0]) == pytest.approx((first.x_m, first.y_m))


def test_descending_to_the_nearest_minimum_makes_the_linear_function_crash(setup):
    net_file, placement, cfg = setup
    cfg = replace(cfg, field=replace(cfg.field, minimum_rule="nearest_local"))
    (linear,) = [r.result for r in run_functions(RunSetup(net_file, placement, cfg), [AttractiveKind.LINEAR])]
    assert linear.summary.collided and not linear.summary.reached_goal
    assert linear.summary.min_gap_m == 0.0
    # it never left its path before the crash
    offsets = linear.timeseries[:, TIMESERIES_COLUMNS.index("path_offset_m")]
    assert max(abs(offsets)) < 0.05
