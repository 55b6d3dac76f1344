"""The road-aware controller in SUMO (controller.road_boundaries, beyond the paper): on square_crossroad's
two-lane block, where the paper's field leaves the road, the four functions avoid within the carriageway."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from odgpf_sumo.config import AttractiveKind, load_config
from odgpf_sumo.sim.driver import RunSetup, run_functions
from odgpf_sumo.sim.metrics import TIMESERIES_COLUMNS
from odgpf_sumo.sim.scenario import place_for
from odgpf_sumo.sumo.network import find_network, read_road_network

pytestmark = pytest.mark.sumo


def _column(result, name):
    return result.timeseries[:, TIMESERIES_COLUMNS.index(name)]


def _narrow_runs(network_dir, road_boundaries: bool):
    cfg = load_config(network_dir / "scenario.toml")
    cfg = replace(cfg, scenario=replace(cfg.scenario, lane="n2_2_to_n3_2_1", ego_start_m=40.0),
                  controller=replace(cfg.controller, road_boundaries=road_boundaries))
    net_file = find_network(network_dir)
    placed = place_for(read_road_network(net_file), cfg, list(AttractiveKind))
    assert "cannot hold the manoeuvre" in placed.fit_warning  # the dry run does not know the road
    return placed, cfg, [r.result for r in run_functions(RunSetup(net_file, placed, cfg), list(AttractiveKind))]


def test_on_the_two_lane_block_the_edges_keep_every_function_on_its_carriageway(network_dir):
    placed, cfg, results = _narrow_runs(network_dir, True)
    carriageway = placed.road_area.carriageway(placed.path.heading_rad)
    for r in results:
        s = r.summary
        assert not s.left_road and s.off_road_s == 0.0 and s.wrong_way_s == 0.0, r.function
        assert not s.collided and s.min_gap_m > 0.2 and s.reached_goal, r.function
        x, y = _column(r, "x_m"), _column(r, "y_m")
        yaw = placed.path.heading_rad + np.radians(_column(r, "heading_deg"))
        worst = max(carriageway.check(a, b, c, cfg.vehicle.length_m, cfg.vehicle.width_m).off_road_m
                    for a, b, c in zip(x, y, yaw))
        assert worst == 0.0, r.function  # every outline point on an eastbound car lane, every step
        # at t = 0 the edges are beyond D_b = 3 m along every heading: Table I's angle is the paper's
        assert s.initial_min_angle_deg == pytest.approx(
            {"linear": -19.88, "parabola": -21.68, "exponential": -25.65, "modified": -22.49}[r.function], abs=0.01)


def test_without_them_every_function_leaves_the_two_lane_block(network_dir):
    _, _, results = _narrow_runs(network_dir, False)
    for r in results:
        assert r.summary.left_road and r.summary.max_off_road_m > 1.0, r.function
