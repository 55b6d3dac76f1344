"""The paper's Table I and Section V findings, from our own lidar, field and SUMO runs.

The reference numbers below are the paper's; nothing in odgpf_sumo/ knows them.
"""

import pytest

from odgpf_sumo.config import AttractiveKind, load_config
from odgpf_sumo.sim.driver import RunSetup, run_functions
from odgpf_sumo.sim.scenario import place_scenario
from odgpf_sumo.sumo.network import find_network, read_road_network

pytestmark = pytest.mark.sumo

TABLE_I_DEG = {"linear": -19.90, "parabola": -21.62, "exponential": -25.51, "modified": -22.40}


@pytest.fixture(scope="module")
def summary(network_dir):
    cfg = load_config(network_dir / "scenario.toml")
    net_file = find_network(network_dir)
    placement = place_scenario(read_road_network(net_file), cfg.scenario, cfg.vehicle)
    results = [r.result for r in run_functions(RunSetup(net_file, placement, cfg), list(AttractiveKind))]
    return {r.function: r.summary for r in results}


def test_table_i_within_half_a_degree(summary):
    for name, paper in TABLE_I_DEG.items():
        assert summary[name].initial_min_angle_deg == pytest.approx(paper, abs=0.5), name


def test_all_four_avoid_to_the_same_side(summary):
    # the obstacle is 0.5 m to the left: every minimum is a right turn (negative, counter-clockwise +)
    assert all(s.initial_min_angle_deg < 0 for s in summary.values())


def test_exponential_has_the_highest_peak_lateral_acceleration(summary):
    peak = {k: s.max_abs_lat_acc_mps2 for k, s in summary.items()}
    assert max(peak, key=peak.get) == "exponential"


def test_linear_keeps_the_smallest_gap(summary):
    gap = {k: s.min_gap_m for k, s in summary.items()}
    assert min(gap, key=gap.get) == "linear"
    assert gap["linear"] > 0


def test_exponential_deviates_most_and_modified_less(summary):
    dev = {k: s.max_lateral_deviation_m for k, s in summary.items()}
    assert max(dev, key=dev.get) == "exponential"
    assert dev["modified"] < dev["exponential"]


def test_no_function_reaches_the_rollover_limit(summary):
    for name, s in summary.items():
        assert s.rollover_margin > 1.0, name
        assert not s.collided and s.reached_goal, name
