"""Runs in surrounding SUMO traffic: warm-up, passing the obstacle, the ego's start, pairing, reloads."""

import math
from dataclasses import replace

import numpy as np
import pytest

from odgpf_sumo.config import AttractiveKind, load_config
from odgpf_sumo.core.geometry import Boxes, min_outline_gap
from odgpf_sumo.sim.context import RunContext
from odgpf_sumo.sim.driver import SCENARIO_VEHICLES, RunSetup, run_from_state, run_functions, warm_up_seed
from odgpf_sumo.sim.episode import place_ego, place_vehicles
from odgpf_sumo.sim.obstacles import add_obstacles
from odgpf_sumo.sim.scenario import place_scenario
from odgpf_sumo.sim.traffic import START_CLEARANCE_M, build_demand
from odgpf_sumo.sumo import frames
from odgpf_sumo.sumo.launch import sumo_args
from odgpf_sumo.sumo.network import read_road_network
from odgpf_sumo.sumo.simulation import EGO_ID, OBSTACLE_ID, Simulation

pytestmark = pytest.mark.sumo

N_VEHICLES = 100


@pytest.fixture(scope="module")
def setup(network_dir, tmp_path_factory):
    config = load_config(network_dir / "scenario.toml")
    config = replace(config, traffic=replace(config.traffic, vehicles=N_VEHICLES))
    net_file = network_dir / "square_crossroad.net.xml"
    placement = place_scenario(read_road_network(net_file), config.scenario, config.vehicle)
    return RunSetup(net_file.resolve(), placement, config,
                    build_demand(net_file.resolve(), config, tmp_path_factory.mktemp("traffic")))


@pytest.fixture(scope="module")
def session():
    s = Simulation()
    yield s
    s.close()


def test_warm_up_fills_the_network_to_about_n(setup, session, tmp_path):
    warm_up_seed(session, setup, 0, tmp_path / "state.xml")
    conn = session.raw
    assert conn.simulation.getTime() == setup.config.traffic.warmup_s
    assert 0.7 * N_VEHICLES <= conn.vehicle.getIDCount() - 1 <= 1.3 * N_VEHICLES
    assert conn.vehicle.getStops(OBSTACLE_ID)  # still parked


def test_traffic_passes_the_parked_obstacle_by_changing_lanes(setup, session):
    conn = session.reset(setup.sumo_args(1, 1.0)).raw
    placement = setup.placement
    add_obstacles(session, placement.obstacles, setup.config.vehicle)
    edge, obstacle_pos = placement.edge_id, placement.obstacles[0].lane_pos_m
    behind, moved_over, passed = set(), set(), set()
    for _ in range(300):
        conn.simulationStep()
        for index in range(4):  # the scenario's edge has four lanes
            for v in conn.lane.getLastStepVehicleIDs(f"{edge}_{index}"):
                if v == OBSTACLE_ID:
                    continue
                pos = conn.vehicle.getLanePosition(v)
                if index == placement.lane_index and pos < obstacle_pos - 3:
                    behind.add(v)
                if index != placement.lane_index and v in behind:
                    moved_over.add(v)
                if pos > obstacle_pos + 5 and v in moved_over:
                    passed.add(v)
    assert len(passed) >= 1
    assert conn.vehicle.getLanePosition(OBSTACLE_ID) == pytest.approx(
        placement.obstacles[0].lane_pos_m + 0.5 * setup.config.vehicle.length_m)


def test_traffic_brakes_behind_the_ego(setup, session, network_dir):
    """A SUMO vehicle 40 m behind the ego at 50 km/h follows it: the ego is its leader and it slows down."""
    config, placement = setup.config, setup.placement
    conn = session.reset(sumo_args(network_dir / "square_crossroad.net.xml", 0.05, 0)).raw
    state = place_vehicles(session, placement, config)
    conn.route.add("follow", placement.ego_route)
    conn.vehicle.add("follower", "follow", depart="now", departLane=str(placement.lane_index),
                     departPos=repr(placement.ego_start_lane_pos_m - 40.0), departSpeed="13.89")
    conn.vehicle.setLaneChangeMode("follower", 0)  # it stays behind the ego rather than overtaking it
    gaps, crashes = [], 0
    for _ in range(60):  # 3 s straight on at 5 m/s: the ego stays clear of the obstacle 20 m ahead
        state = replace(state, x_m=state.x_m + state.speed_mps * 0.05 * math.cos(placement.path.heading_rad),
                        y_m=state.y_m + state.speed_mps * 0.05 * math.sin(placement.path.heading_rad))
        session.move(EGO_ID, state.x_m, state.y_m, state.yaw_rad, config.vehicle.length_m)
        conn.simulationStep()
        leader = conn.vehicle.getLeader("follower")
        if leader and leader[0] == EGO_ID:
            gaps.append(leader[1])
        crashes += sum("follower" in (c.collider, c.victim) for c in conn.simulation.getCollisions())
    assert len(gaps) == 60  # the ego was its leader throughout
    assert min(gaps) > 0.0
    assert conn.vehicle.getSpeed("follower") < 10.0  # down from 13.89 m/s towards the ego's 5 m/s
    assert crashes == 0 and not session.in_collision(EGO_ID)


def test_vehicles_in_the_start_zone_are_removed(setup, session, network_dir):
    config, placement = setup.config, setup.placement
    conn = session.reset(sumo_args(network_dir / "square_crossroad.net.xml", 0.05, 0)).raw
    add_obstacles(session, placement.obstacles, config.vehicle)
    conn.route.add("r", [placement.edge_id])
    # 'inside' stands 8 m behind the ego's start (within clear_behind_m = 15 m), 'beside' in the next lane
    front = placement.ego_start_lane_pos_m - 8.0
    for vid, lane in (("inside", placement.lane_index), ("beside", placement.lane_index - 1)):
        conn.vehicle.add(vid, "r", depart="now", departLane=str(lane), departPos=repr(front), departSpeed="0")
    conn.simulationStep()
    removed = session.remove_overlapping(RunContext.of(placement, config).start_zone(), (OBSTACLE_ID,))
    assert removed == ("inside",)
    assert set(conn.vehicle.getIDList()) == {"beside", OBSTACLE_ID}
    place_ego(session, placement, config)
    assert set(conn.vehicle.getIDList()) == {"beside", OBSTACLE_ID, EGO_ID}


def test_vehicles_within_the_start_clearance_are_removed_too(setup, session, network_dir):
    """Beside the ego at its start, in the next lane: 0.5 m from its outline goes, 3 m stays; the start zone's
    vehicle and the near one both count."""
    config, placement = setup.config, setup.placement
    path, half_width = placement.path, 0.5 * config.vehicle.width_m
    conn = session.reset(sumo_args(network_dir / "square_crossroad.net.xml", 0.05, 0)).raw
    add_obstacles(session, placement.obstacles, config.vehicle)
    conn.route.add("r", [placement.edge_id])
    lanes = {"inside": placement.lane_index, "near": placement.lane_index - 1, "far": placement.lane_index - 2}
    for vid, lane in lanes.items():
        conn.vehicle.add(vid, "r", depart="now", departLane=str(lane), departSpeed="0",
                         departPos=repr(placement.ego_start_lane_pos_m - (8.0 if vid == "inside" else 0.0)))
        conn.vehicle.setLaneChangeMode(vid, 0)  # they stay where they are put
        conn.vehicle.setSpeed(vid, 0.0)
    conn.simulationStep()
    for vid, gap in (("near", 0.5), ("far", 3.0)):  # right of the ego, side by side, `gap` between the outlines
        x, y = path.point_at(0.0, -(half_width + gap + 0.5 * conn.vehicle.getWidth(vid)))
        session.move(vid, x, y, path.heading_rad, conn.vehicle.getLength(vid))
    conn.simulationStep()
    ego = RunContext.of(placement, config).start_box()
    for vid, gap in (("near", 0.5), ("far", 3.0)):
        x, y = conn.vehicle.getPosition(vid)
        cx, cy, yaw = frames.sumo_to_pose(x, y, conn.vehicle.getAngle(vid), conn.vehicle.getLength(vid))
        other = Boxes.of(float(cx), float(cy), float(yaw), conn.vehicle.getLength(vid), conn.vehicle.getWidth(vid))
        assert min_outline_gap(float(ego.x_m[0]), float(ego.y_m[0]), float(ego.yaw_rad[0]), config.vehicle.length_m,
                               config.vehicle.width_m, other) == pytest.approx(gap, abs=1e-6)
    assert START_CLEARANCE_M == 2.0
    assert RunContext.of(placement, config).clear_start(session) == ("inside", "near")
    assert set(conn.vehicle.getIDList()) == {"far", OBSTACLE_ID}


def test_the_functions_of_a_seed_start_in_identical_traffic(setup, session):
    kinds = [AttractiveKind.LINEAR, AttractiveKind.PARABOLA]
    runs = run_functions(setup, kinds, 3, session)
    other = run_functions(setup, kinds[:1], 4, session)[0]
    first, second = (r.result.obstacle_boxes for r in runs)
    assert len(first) >= 2  # the obstacle and traffic
    for name in ("x_m", "y_m", "yaw_rad", "length_m", "width_m"):
        assert np.array_equal(getattr(first, name), getattr(second, name))
    assert not np.array_equal(first.x_m, other.result.obstacle_boxes.x_m)
    assert 0.5 * N_VEHICLES < runs[0].mean_vehicles < 1.5 * N_VEHICLES


def test_a_run_from_a_state_does_not_depend_on_what_ran_before(setup, session, tmp_path):
    state = tmp_path / "s2.xml"
    warm_up_seed(session, setup, 2, state)
    after = run_from_state(session, setup, 2, AttractiveKind.EXPONENTIAL, state)
    fresh_session = Simulation()
    try:
        fresh = run_from_state(fresh_session, setup, 2, AttractiveKind.EXPONENTIAL, state)
    finally:
        fresh_session.close()
    # the process that warmed up (and ran other seeds before) gives the same run as a new one
    assert after.result.summary == fresh.result.summary
    assert np.array_equal(after.result.timeseries, fresh.result.timeseries, equal_nan=True)


def test_the_lidar_sees_every_vehicle_in_range(setup, session, tmp_path):
    state = tmp_path / "s5.xml"
    warm_up_seed(session, setup, 5, state)
    conn = session.reset(setup.sumo_args(5, setup.config.simulation.step_length_s, state)).raw
    session.remove_overlapping(RunContext.of(setup.placement, setup.config).start_zone(), (OBSTACLE_ID,))
    ego = place_ego(session, setup.placement, setup.config)
    boxes, _ = session.read_surroundings(EGO_ID)
    range_m = setup.config.lidar.range_m
    near = 0
    for v in conn.vehicle.getIDList():
        if v == EGO_ID:
            continue
        x, y = conn.vehicle.getPosition(v)
        if math.hypot(x - ego.x_m, y - ego.y_m) < range_m:
            near += 1
            assert np.any(np.isclose(boxes.length_m, conn.vehicle.getLength(v)))
    assert len(boxes) >= near >= SCENARIO_VEHICLES - 1


def test_traffic_standing_between_the_ego_and_its_obstacle_is_counted_and_warned(tmp_path):
    """A car stopped in the ego's lane 15 m ahead of the ego, 10 m short of the parked obstacle, is what the ego
    meets first: ahead_at_start counts it and a warning says so; one stopped in the other lane is not counted."""
    from pathlib import Path

    from odgpf_sumo import run_scenario
    from odgpf_sumo.api.inputs import prepare

    network = Path(__file__).resolve().parents[2] / "networks" / "two_lane_road"
    overrides = {"scenario": {"obstacle_distance_m": 25.0, "obstacle_offset_m": 0.0, "goal_distance_m": 50.0,
                              "max_time_s": 4.0}}
    placement = prepare(network, functions=["linear"], overrides=overrides).placement
    ahead = placement.ego_start_lane_pos_m + 15.0 + 2.5  # the car's front: its centre 15 m ahead of the ego's
    other = "west_to_east" if placement.edge_id == "east_to_west" else "east_to_west"
    counts = {}
    for edge, pos in ((placement.edge_id, ahead), (other, 1000.0 - ahead + 5.0)):
        routes = tmp_path / f"{edge}.rou.xml"
        routes.write_text(f"""<routes><vehicle id="stopped" depart="0" departPos="{pos}" departSpeed="0">
  <route edges="{edge}"/><stop lane="{edge}_0" endPos="{pos}" duration="100000"/></vehicle></routes>\n""")
        results = run_scenario(network, functions=["linear"], traffic_file=routes, overrides=overrides,
                               figures=False)
        counts[edge] = results.runs[0].ahead_at_start
        assert any("stood in the ego's lane" in w for w in results.warnings) is (edge == placement.edge_id)
    assert counts == {placement.edge_id: 1, other: 0}


def test_a_car_on_the_obstacles_spot_as_the_warm_up_begins_makes_way(tmp_path):
    """A route file's car that departs, at the demand's first second, where the parked obstacle goes kept SUMO
    from inserting the obstacle ('could not insert obstacle'); the warm-up now removes it and the obstacle goes
    in a warm-up step later."""
    from pathlib import Path

    from odgpf_sumo import run_scenario
    from odgpf_sumo.api.inputs import prepare

    network = Path(__file__).resolve().parents[2] / "networks" / "two_lane_road"
    overrides = {"scenario": {"obstacle_distance_m": 25.0, "obstacle_offset_m": 0.0, "goal_distance_m": 50.0,
                              "max_time_s": 4.0}}
    placement = prepare(network, functions=["linear"], overrides=overrides).placement
    front = placement.obstacles[0].lane_pos_m + 2.0
    routes = tmp_path / "squatter.rou.xml"
    routes.write_text(f"""<routes><vehicle id="squatter" depart="0" departPos="{front}" departSpeed="0">
  <route edges="{placement.edge_id}"/><stop lane="{placement.edge_id}_0" endPos="{front}" duration="100000"/>
  </vehicle></routes>\n""")
    results = run_scenario(network, functions=["linear"], traffic_file=routes, overrides=overrides, figures=False)
    (run,) = results.runs
    assert run.result.summary.min_gap_obstacle_m > 0.5 and run.ahead_at_start == 0
    assert run.mean_vehicles == pytest.approx(0.0)  # the squatter is gone; nothing else drives
