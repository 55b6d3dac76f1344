"""Valid experiments on real roads: the paper run stays on its carriageway, runs that leave the road
say so, the goal counts only near the path, and a collision names whom and where it touched."""

from __future__ import annotations

import math
import subprocess
import sys
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from odgpf_sumo.config import AttractiveKind, load_config
from odgpf_sumo.sim.driver import RunSetup, run_functions
from odgpf_sumo.sim.manoeuvre import MARGIN_M, manoeuvre
from odgpf_sumo.sim.metrics import TIMESERIES_COLUMNS
from odgpf_sumo.sim.scenario import place_for, place_scenario
from odgpf_sumo.sumo.launch import sumo_binary
from odgpf_sumo.sumo.network import find_network, read_road_network

pytestmark = pytest.mark.sumo

ROOT = Path(__file__).resolve().parents[2]


def _column(result, name):
    return result.timeseries[:, TIMESERIES_COLUMNS.index(name)]


@pytest.fixture(scope="module")
def paper(network_dir):
    cfg = load_config(network_dir / "scenario.toml")
    net_file = find_network(network_dir)
    placement = place_scenario(read_road_network(net_file), cfg.scenario, cfg.vehicle)
    return placement, cfg, [r.result for r in run_functions(RunSetup(net_file, placement, cfg), list(AttractiveKind))]


def test_the_paper_run_stays_on_same_direction_passenger_lanes(paper):
    placement, cfg, results = paper
    carriageway = placement.road_area.carriageway(placement.path.heading_rad)
    for r in results:
        assert not r.summary.left_road, r.function
        assert r.summary.off_road_s == r.summary.wrong_way_s == r.summary.forbidden_lane_s == 0.0
        x, y = _column(r, "x_m"), _column(r, "y_m")
        yaw = placement.path.heading_rad + np.radians(_column(r, "heading_deg"))
        worst = max(carriageway.check(a, b, c, cfg.vehicle.length_m, cfg.vehicle.width_m).off_road_m
                    for a, b, c in zip(x, y, yaw))
        assert worst == 0.0, r.function  # every outline point on an eastbound car lane, every step
        assert r.summary.reached_goal


def test_the_same_run_on_a_two_lane_block_leaves_the_road_and_says_so(paper, network_dir):
    placement, cfg, _ = paper
    narrow = replace(cfg, scenario=replace(cfg.scenario, lane="n2_2_to_n3_2_1", ego_start_m=40.0))
    net_file = find_network(network_dir)
    placed = place_for(read_road_network(net_file), narrow, [AttractiveKind.EXPONENTIAL])
    assert "cannot hold the manoeuvre" in placed.fit_warning
    (run,) = run_functions(RunSetup(net_file, placed, narrow), [AttractiveKind.EXPONENTIAL])
    s = run.result.summary
    assert s.left_road and s.off_road_s > 0 and s.max_off_road_m > 1.0
    off = _column(run.result, "off_road_m")
    assert s.off_road_s == pytest.approx(np.count_nonzero(off > 0) * cfg.simulation.step_length_s)
    assert s.max_off_road_m == pytest.approx(off.max())


def test_the_goal_counts_only_within_a_lane_width_of_the_path(paper, network_dir):
    """With the goal 4 m past the obstacle and a slow heading controller (tau = 2 s), the exponential ego
    crosses the goal line 5 m right of its path."""
    placement, cfg, _ = paper
    short = replace(cfg, scenario=replace(cfg.scenario, goal_distance_m=24.0),
                    controller=replace(cfg.controller, heading_time_constant_s=2.0))
    net_file = find_network(network_dir)
    placed = place_scenario(read_road_network(net_file), short.scenario, short.vehicle)
    (run,) = run_functions(RunSetup(net_file, placed, short), [AttractiveKind.EXPONENTIAL])
    s, offset = run.result.summary, _column(run.result, "path_offset_m")
    assert _column(run.result, "path_s_m")[-1] >= 24.0  # it did get to the goal line
    assert abs(offset[-1]) > placed.lane_width_m == pytest.approx(3.2)
    assert not s.reached_goal and math.isnan(s.time_to_goal_s)


def test_a_blind_ego_hits_the_obstacle_with_its_front(paper, network_dir):
    """A lidar that reaches 1 m sees the parked car only when it is too late."""
    placement, cfg, _ = paper
    blind = replace(cfg, lidar=replace(cfg.lidar, range_m=1.0))
    (run,) = run_functions(RunSetup(find_network(network_dir), placement, blind), [AttractiveKind.LINEAR])
    s = run.result.summary
    assert s.collided and s.min_gap_obstacle_m == 0.0 and math.isinf(s.min_gap_traffic_m)
    assert (s.collision_with_id, s.collision_with_role, s.collision_kind) == ("obstacle", "obstacle", "ego_front")
    assert (s.collision_type, s.collision_initiator, s.other_lane_change, s.other_reacted) == (
        "parked_obstacle", "ego", False, False)
    from odgpf_sumo.report.validity import collision_warnings, run_warnings

    assert run_warnings(s) == ["linear: collided with obstacle obstacle: parked_obstacle, initiated by ego"]
    assert collision_warnings([s.as_row(), {**s.as_row(), "collided": False}]) == [
        "linear: 1 of 2 runs collided: 1 parked_obstacle by ego"]


def test_gaps_split_into_obstacle_and_traffic(paper):
    _, _, results = paper
    for r in results:
        s = r.summary
        assert s.min_gap_m == s.min_gap_obstacle_m and s.traffic_in_range_s == 0.0
        assert s.collision_with_id == s.collision_kind == ""


# --- a network that nobody tuned for: a sidewalk, a bike lane, one lane back, left-hand too -----------

NODES = """<nodes><node id="w" x="0" y="0"/><node id="e" x="300" y="0"/></nodes>"""
EDGES = """<edges>
  <edge id="ab" from="w" to="e" numLanes="2" speed="13.9" sidewalkWidth="2.0" bikeLaneWidth="1.5"/>
  <edge id="ba" from="e" to="w" numLanes="1" speed="13.9"/>
</edges>"""


def _build(folder: Path, lefthand: bool) -> Path:
    folder.mkdir()
    (folder / "r.nod.xml").write_text(NODES)
    (folder / "r.edg.xml").write_text(EDGES)
    args = [sumo_binary("netconvert"), "-n", "r.nod.xml", "-e", "r.edg.xml", "-o", "r.net.xml", "--no-turnarounds"]
    subprocess.run(args + (["--lefthand"] if lefthand else []), cwd=folder, check=True, capture_output=True)
    return folder / "r.net.xml"


@pytest.mark.parametrize("lefthand", [False, True], ids=["right-hand", "left-hand"])
def test_placement_passes_into_the_car_lane_not_the_bike_lane(tmp_path, lefthand):
    net_file = _build(tmp_path / "net", lefthand)
    road = read_road_network(net_file)
    assert road.lefthand is lefthand
    cfg = load_config(ROOT / "networks" / "square_crossroad" / "scenario.toml")
    cfg = replace(cfg, scenario=replace(cfg.scenario, lane="", ego_start_m=-1.0, goal_distance_m=50.0))
    placed = place_for(road, cfg, [AttractiveKind.LINEAR])
    # the obstacle is on the ego's left, so the ego passes on its right: in right-hand traffic from the
    # inner car lane (index 3) into the outer one (2); in left-hand traffic the inner lane is to the right,
    # so from the outer car lane (2) into the inner one (3). Never next to the bike lane (index 1).
    assert placed.lane_id == ("ab_2" if lefthand else "ab_3")
    assert placed.fit.right_room_m == pytest.approx(1.6 + 3.2, abs=0.06)
    assert not placed.fit.fits  # linear needs about 6.3 m on the right: it will leave the road
    (run,) = run_functions(RunSetup(net_file, placed, cfg), [AttractiveKind.LINEAR])
    s = run.result.summary
    r = run.result
    carriageway = placed.road_area.carriageway(placed.path.heading_rad)
    yaw = placed.path.heading_rad + np.radians(_column(r, "heading_deg"))
    encroach = max(carriageway.check(a, b, c, cfg.vehicle.length_m, cfg.vehicle.width_m).off_road_m
                   for a, b, c in zip(_column(r, "x_m"), _column(r, "y_m"), yaw))
    # its outline left the carriageway by what the dry run in the pure core predicted (to the room's 5 cm steps)
    reach = manoeuvre([AttractiveKind.LINEAR], cfg).right_m - MARGIN_M
    assert encroach == pytest.approx(reach - placed.fit.right_room_m, abs=0.06) and encroach > 1.0
    if lefthand:
        # ... onto the oncoming lane, which is road: its centre stayed on its own side, so it is neither off
        # the road nor the wrong way (the placement's warning said the stretch lacks room)
        assert not s.left_road and s.wrong_way_s == 0.0
    else:
        # ... onto the bike lane and the sidewalk, which are not road for a car
        assert s.left_road and s.off_road_s > 0 and s.max_off_road_m == pytest.approx(encroach, abs=1e-9)


def test_cli_warns_and_require_fit_refuses(tmp_path):
    folder = _build(tmp_path / "net", False).parent
    out = tmp_path / "out"
    common = [sys.executable, str(ROOT / "run_scenario.py"), str(folder), "--functions", "linear", "--no-figures",
              "--goal-distance", "50"]
    refused = subprocess.run(common + ["--require-fit", "--out", str(out)], capture_output=True, text=True)
    assert refused.returncode == 2 and not out.exists()
    assert refused.stderr.count("\n") == 1 and refused.stderr.startswith("error: no straight stretch has room")
    ran = subprocess.run(common + ["--out", str(out)], capture_output=True, text=True)
    assert ran.returncode == 0, ran.stderr
    assert "cannot hold the manoeuvre" in ran.stderr and "off the drivable road" in ran.stderr


def test_a_catalogue_scenario_leaves_a_folder_lane_without_room_for_its_manoeuvre(network_dir):
    """slow_lead's lead is straight ahead, so the ego passes it on the left (ties go left): the paper's
    lane 3, the left-most, has 1.6 m there, lane 0 of the same block 11.2 m."""
    from odgpf_sumo.sim.catalogue import scenario_file

    cfg = load_config(scenario_file("slow_lead"), base=load_config(network_dir / "scenario.toml"))
    road = read_road_network(find_network(network_dir))
    placed = place_for(road, cfg, list(AttractiveKind), fallback=True)
    assert placed.lane_id == "n1_2_to_n2_2_0" and placed.fit.fits
    assert "cannot hold this scenario's manoeuvre" in placed.note
    # without the fallback (a user's own scenario.toml) the configured lane stands, with the warning
    kept = place_for(road, cfg, list(AttractiveKind))
    assert kept.lane_id == "n1_2_to_n2_2_3" and "cannot hold the manoeuvre" in kept.fit_warning


def test_with_traffic_a_lead_dead_ahead_needs_room_for_a_pass_on_either_side(network_dir):
    """The lead is its own mirror image, so on the empty road only the tie rule sends the ego left; in
    traffic anything within lidar range breaks the tie, either way (docs/scenarios.md: 13 of 20 seeds
    went right from lane 0). The need is then each function's larger side on both sides, and the
    placement takes the lane that lacks least: lane 1 (7.9 m left, 4.7 m right), not lane 0 (1.6 m right)."""
    from odgpf_sumo.sim.catalogue import scenario_file

    cfg = load_config(scenario_file("slow_lead"), base=load_config(network_dir / "scenario.toml"))
    kinds = list(AttractiveKind)
    alone = manoeuvre(kinds, cfg)
    both = manoeuvre(kinds, cfg, either_side=True)
    assert not alone.either_side and both.either_side
    for (name, left, right), (name2, l2, r2) in zip(alone.by_function, both.by_function):
        assert name == name2 and l2 == r2 == max(left, right)
    assert alone.left_m > 5.0 > alone.right_m  # alone: the left pass
    busy = replace(cfg, traffic=replace(cfg.traffic, vehicles=100))
    road = read_road_network(find_network(network_dir))
    placed = place_for(road, busy, kinds, fallback=True)
    assert placed.lane_id == "n1_2_to_n2_2_1" and placed.fit.either_side and not placed.fit.fits
    assert "passing on either side" in placed.fit_warning
    assert place_for(road, cfg, kinds, fallback=True).lane_id == "n1_2_to_n2_2_0"
    # the paper's obstacle, 0.5 m to the left, is not symmetric: traffic does not change its need
    paper_cfg = load_config(network_dir / "scenario.toml")
    assert manoeuvre(kinds, paper_cfg, either_side=True) == manoeuvre(kinds, paper_cfg)


@pytest.mark.parametrize("lefthand", [False, True], ids=["right-hand", "left-hand"])
def test_a_lead_dead_ahead_is_passed_on_the_networks_overtaking_side(tmp_path, lefthand):
    """The tie rule's side follows the network (field.tie_side = overtaking): left in right-hand traffic,
    right in left-hand traffic; the run's config.toml records the side it took, and a given side stands."""
    from odgpf_sumo import run_scenario
    from odgpf_sumo.config import TieSide

    folder = _build(tmp_path / "net", lefthand).parent
    (folder / "scenario.toml").write_text(
        "[scenario]\ngoal_distance_m = 60.0\nmax_time_s = 6.0\n\n"
        "[[obstacles]]\ndistance_m = 20.0\noffset_m = 0.0\nspeed_mps = 2.0\n")
    out = tmp_path / "out"
    results = run_scenario(folder, functions=["linear"], out=out, figures=False)
    first_swerve = results.runs[0].result.summary.initial_min_angle_deg
    assert (first_swerve < -5.0) if lefthand else (first_swerve > 5.0)
    assert results.config.field.tie_side is (TieSide.RIGHT if lefthand else TieSide.LEFT)
    assert f'tie_side = "{"right" if lefthand else "left"}"' in (out / "config.toml").read_text()
    given = run_scenario(folder, functions=["linear"], overrides={"field": {"tie_side": "left"}})
    assert given.runs[0].result.summary.initial_min_angle_deg == pytest.approx(abs(first_swerve), abs=1e-9)
