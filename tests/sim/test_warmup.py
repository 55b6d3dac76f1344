"""The warm-up that waits for traffic near the ego (--warmup auto), its bounds, and what it leaves unchanged."""

import json
import subprocess
import sys
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
from conftest import ROOT

from odgpf_sumo.config import AttractiveKind, load_config
from odgpf_sumo.sim.context import RunContext
from odgpf_sumo.sim.driver import RunSetup, run_from_state, run_functions, warm_up_seed
from odgpf_sumo.sim.scenario import place_scenario
from odgpf_sumo.sim.traffic import build_demand
from odgpf_sumo.sumo.network import read_road_network
from odgpf_sumo.sumo.simulation import OBSTACLE_ID, Nearby, Simulation

SPARSE = 5
"""So few vehicles that at 300 s none is near the ego in some seeds."""
SPARSE_SEED = 3
"""A seed of SPARSE vehicles whose traffic comes near the ego only after 300 s (511 s, measured)."""


def _config(network_dir, **traffic):
    config = load_config(network_dir / "scenario.toml")
    return replace(config, traffic=replace(config.traffic, **traffic))


@pytest.fixture(scope="module")
def placement(network_dir):
    config = _config(network_dir)
    return place_scenario(read_road_network(network_dir / "square_crossroad.net.xml"), config.scenario,
                          config.vehicle)


def _setup(network_dir, placement, cache, **traffic) -> RunSetup:
    config = _config(network_dir, **traffic)
    net_file = (network_dir / "square_crossroad.net.xml").resolve()
    return RunSetup(net_file, placement, config, build_demand(net_file, config, cache))


@pytest.fixture(scope="module")
def session():
    s = Simulation()
    yield s
    s.close()


def test_traffic_near_is_the_ego_s_stretch_or_lidar_range_of_its_start(network_dir, placement):
    config = _config(network_dir)
    path, edge, start = placement.path, placement.edge_id, placement.ego_start_lane_pos_m
    far_x, far_y = path.point_at(-300.0)

    def near(x, y, edge_id, lane_pos, vid="t1"):
        return RunContext.of(placement, config).traffic_near((Nearby(vid, x, y, edge_id, lane_pos),))

    assert not RunContext.of(placement, config).traffic_near(())
    # the obstacle itself does not count, even on the stretch
    first = placement.obstacles[0]
    assert not near(first.x_m, first.y_m, edge, first.lane_pos_m, vid=OBSTACLE_ID)
    # by the placement's set of ids, not the prefix: a route vehicle named "obstacle_bus" there is traffic
    assert near(first.x_m, first.y_m, edge, first.lane_pos_m, vid="obstacle_bus")
    # on the ego's edge, from the rear of its start box to the goal
    assert near(far_x, far_y, edge, start - 2.0) and near(far_x, far_y, edge, start + path.length_m)
    assert not near(far_x, far_y, edge, start - 3.0) and not near(far_x, far_y, edge, start + path.length_m + 1.0)
    assert not near(far_x, far_y, "elsewhere", start + 10.0)
    # anywhere within lidar range of the start
    assert near(*path.point_at(-69.0), "elsewhere", 0.0) and near(*path.point_at(0.0, 69.0), "elsewhere", 0.0)
    assert not near(*path.point_at(-71.0), "elsewhere", 0.0)
    assert RunContext.of(placement, config).nearby_radius_m() >= 20.0 + config.lidar.range_m  # the obstacle 20 m ahead


def _nearby_now(sim: Simulation, placement, config) -> tuple[Nearby, ...]:
    """Every vehicle near the obstacle at this moment (a subscription's first results come at once)."""
    radius = RunContext.of(placement, config).nearby_radius_m()
    sim.subscribe_nearby(OBSTACLE_ID, radius)
    found = sim.nearby(OBSTACLE_ID)
    sim.unsubscribe_nearby(OBSTACLE_ID, radius)
    return found


@pytest.mark.sumo
def test_the_warm_up_goes_on_until_traffic_is_near_the_ego(network_dir, placement, session, tmp_path):
    cache = tmp_path / "cache"
    auto = _setup(network_dir, placement, cache, vehicles=SPARSE)
    used = warm_up_seed(session, auto, SPARSE_SEED, tmp_path / "auto.xml")
    assert 300.0 < used < auto.config.traffic.warmup_max_s
    assert session.time_s == used  # random traffic begins at 0
    assert RunContext.of(placement, auto.config).traffic_near(_nearby_now(session, placement, auto.config))
    # one step earlier no traffic was near: a fixed warm-up of that length sees none
    before = _setup(network_dir, placement, cache, vehicles=SPARSE, warmup_s=used - 1.0, warmup_until_traffic=False)
    assert warm_up_seed(session, before, SPARSE_SEED, tmp_path / "before.xml") == used - 1.0
    assert not RunContext.of(placement, auto.config).traffic_near(_nearby_now(session, placement, auto.config))
    # a fixed warm-up stops at warmup_s, and warmup_max_s bounds the wait
    fixed = _setup(network_dir, placement, cache, vehicles=SPARSE, warmup_until_traffic=False)
    assert warm_up_seed(session, fixed, SPARSE_SEED, tmp_path / "fixed.xml") == 300.0
    capped = _setup(network_dir, placement, cache, vehicles=SPARSE, warmup_max_s=used - 10.0)
    assert warm_up_seed(session, capped, SPARSE_SEED, tmp_path / "capped.xml") == used - 10.0


@pytest.mark.sumo
def test_a_longer_warm_up_is_deterministic_and_reported_by_every_run(network_dir, placement, session, tmp_path):
    setup = _setup(network_dir, placement, tmp_path / "cache", vehicles=SPARSE)
    kinds = [AttractiveKind.LINEAR, AttractiveKind.EXPONENTIAL]
    first = run_functions(setup, kinds, SPARSE_SEED, session)
    again = run_functions(setup, kinds, SPARSE_SEED, session)
    assert {r.warmup_s for r in first} == {r.warmup_s for r in again} and first[0].warmup_s > 300.0
    for a, b in zip(first, again):
        assert a.result.summary == b.result.summary
        assert np.array_equal(a.result.timeseries, b.result.timeseries, equal_nan=True)
    assert min(r.result.summary.traffic_in_range_s for r in first) > 0.0  # the wait brought traffic near


_WARM_UP_SCRIPT = """
import sys
from dataclasses import replace
from pathlib import Path
from odgpf_sumo.config import load_config
from odgpf_sumo.sim.driver import RunSetup, warm_up_seed
from odgpf_sumo.sim.scenario import place_scenario
from odgpf_sumo.sim.traffic import build_demand
from odgpf_sumo.sumo.network import read_road_network
from odgpf_sumo.sumo.simulation import Simulation

network, seed, out = sys.argv[1], int(sys.argv[2]), sys.argv[5]
until, demand_until = sys.argv[3] == "1", sys.argv[4] == "1"
net_file = Path(network) / "square_crossroad.net.xml"
config = load_config(Path(network) / "scenario.toml")
placement = place_scenario(read_road_network(net_file), config.scenario, config.vehicle)
def traffic(until):
    return replace(config, traffic=replace(config.traffic, vehicles=100, warmup_until_traffic=until))
demand = build_demand(net_file, traffic(demand_until), Path(out).parent / "cache")
sim = Simulation()
print(warm_up_seed(sim, RunSetup(net_file, placement, traffic(until), demand), seed, Path(out)))
sim.close()
"""


def _warm_up_in_a_fresh_process(network_dir, seed: int, until: bool, demand_until: bool, out: Path) -> float:
    """A warm-up in a process of its own: SUMO's saved counts of random draws also count the draws of the
    warm-ups a process ran before (they survive ``load``), so only fresh processes give comparable bytes."""
    done = subprocess.run([sys.executable, "-c", _WARM_UP_SCRIPT, str(network_dir), str(seed), str(int(until)),
                           str(int(demand_until)), str(out)], cwd=ROOT, capture_output=True, text=True, check=True)
    return json.loads(done.stdout.strip().splitlines()[-1])


def _without_header(state: Path) -> bytes:
    """The saved state without its comment header (it holds the time of day)."""
    text = state.read_bytes()
    return text[text.index(b"-->") + 3:]


@pytest.mark.sumo
def test_traffic_near_at_300_s_gives_the_state_of_a_fixed_warm_up(network_dir, placement, session, tmp_path):
    """Seed 0 of 100 vehicles has traffic near the ego at 300 s: waiting for traffic then changes nothing.
    With the same demand the saved states are the same bytes; the default auto warm-up's demand runs on
    longer (its trips up to the old end are the same ones), and the runs from the two states are the same."""
    fixed, auto = tmp_path / "fixed.xml", tmp_path / "auto.xml"
    assert _warm_up_in_a_fresh_process(network_dir, 0, False, True, fixed) == 300.0
    assert _warm_up_in_a_fresh_process(network_dir, 0, True, True, auto) == 300.0
    assert _without_header(fixed) == _without_header(auto)
    today = tmp_path / "today.xml"  # a fixed warm-up with a fixed warm-up's shorter demand
    assert _warm_up_in_a_fresh_process(network_dir, 0, False, False, today) == 300.0
    runs = []
    for until, state in ((False, today), (True, auto)):
        config = _config(network_dir, vehicles=100, warmup_until_traffic=until)
        net_file = (network_dir / "square_crossroad.net.xml").resolve()
        setup = RunSetup(net_file, placement, config, build_demand(net_file, config, tmp_path / "cache"))
        runs.append(run_from_state(session, setup, 0, AttractiveKind.EXPONENTIAL, state))
    assert runs[0].result.summary == runs[1].result.summary
    assert np.array_equal(runs[0].result.timeseries, runs[1].result.timeseries, equal_nan=True)
