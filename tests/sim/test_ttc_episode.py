"""ttc_s and the run's TTC measures in real SUMO runs: the parked obstacle, and slow_lead's lead whose speed
SUMO reports (VAR_SPEED in the context subscription)."""

import math

import pytest

from odgpf_sumo.config import AttractiveKind, load_config
from odgpf_sumo.sim.catalogue import scenario_file
from odgpf_sumo.sim.driver import RunSetup, run_functions
from odgpf_sumo.sim.metrics import TIMESERIES_COLUMNS
from odgpf_sumo.sim.scenario import place_for
from odgpf_sumo.sumo.network import find_network, read_road_network

pytestmark = pytest.mark.sumo

TTC = TIMESERIES_COLUMNS.index("ttc_s")
LENGTH_M = 4.79  # the ego's and the obstacles' length (config.VehicleConfig)


def _run(network_dir, scenario=None):
    base = load_config(network_dir / "scenario.toml")
    cfg = load_config(scenario_file(scenario), base=base) if scenario else base
    net_file = find_network(network_dir)
    placed = place_for(read_road_network(net_file), cfg, [AttractiveKind.LINEAR], fallback=True)
    return run_functions(RunSetup(net_file, placed, cfg), [AttractiveKind.LINEAR])[0].result


def test_the_parked_obstacle_straight_ahead(network_dir):
    r = _run(network_dir)
    # at t = 0 the ego heads straight at the parked car 20 m ahead (centres): 20 - 4.79 m at 5 m/s
    assert r.timeseries[0, TTC] == pytest.approx((20.0 - LENGTH_M) / 5.0, abs=1e-6)
    s = r.summary
    assert 0.0 < s.min_ttc_s <= r.timeseries[0, TTC] and s.min_ttc_with_role == "obstacle"
    assert not s.collided and s.near_miss == (s.min_ttc_s < 1.5)
    # once the ego has turned away and passed, nothing is on a collision course
    assert math.isinf(r.timeseries[-1, TTC])


def test_the_slow_lead_closes_at_the_speed_difference(network_dir):
    r = _run(network_dir, "slow_lead")
    # the lead drives 2 m/s straight ahead, placed 20 m ahead (centres) and 0.1 m further by t = 0 (the two
    # SUMO steps that insert the ego): its gap closing at 5 - 2 m/s
    gap = r.timeseries[0, TIMESERIES_COLUMNS.index("min_gap_m")]
    assert gap == pytest.approx(20.1 - LENGTH_M, abs=1e-6)
    assert r.timeseries[0, TTC] == pytest.approx(gap / 3.0, abs=1e-6)
    assert r.summary.min_ttc_with_role == "obstacle"
