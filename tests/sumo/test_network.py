import re
import shutil
import subprocess
from pathlib import Path

import pytest

from odgpf_sumo.config import ScenarioConfig, VehicleConfig, load_config
from odgpf_sumo.errors import NetworkError, ScenarioError
from odgpf_sumo.sim.scenario import place_scenario
from odgpf_sumo.sumo.launch import sumo_binary
from odgpf_sumo.sumo.network import find_network, read_network, read_road_network

NAME = "square_crossroad"


def _strip_header(text: str) -> str:
    # netconvert writes a comment with the date and the configuration it read; the network follows it
    return re.sub(r"<!-- generated on.*?-->", "", text, count=1, flags=re.S)


def test_net_xml_matches_its_sources(network_dir: Path, tmp_path: Path):
    for suffix in (".nod.xml", ".edg.xml", ".typ.xml", ".netccfg"):
        shutil.copy(network_dir / f"{NAME}{suffix}", tmp_path)
    subprocess.run([sumo_binary("netconvert"), "-c", f"{NAME}.netccfg"], cwd=tmp_path, check=True,
                   capture_output=True)
    rebuilt = _strip_header((tmp_path / f"{NAME}.net.xml").read_text())
    committed = _strip_header((network_dir / f"{NAME}.net.xml").read_text())
    assert rebuilt == committed, "rebuild with: cd networks/square_crossroad && netconvert -c square_crossroad.netccfg"


def test_network_is_a_grid_with_two_lanes_per_direction(network_dir: Path):
    net = read_network(find_network(network_dir))
    edges = net.getEdges()
    assert len(edges) == 80  # 5 x 5 junctions: 40 blocks, one edge each way
    # two lanes everywhere but the paper scenario's eastbound block, which has four
    assert {e.getID(): len(e.getLanes()) for e in edges if len(e.getLanes()) != 2} == {"n1_2_to_n2_2": 4}
    crossroads = [n for n in net.getNodes() if len(n.getIncoming()) == 4 and len(n.getOutgoing()) == 4]
    assert len(crossroads) == 9


def test_committed_scenario_is_placed_as_configured(network_dir: Path):
    cfg = load_config(network_dir / "scenario.toml")
    road = read_road_network(find_network(network_dir))
    p = place_scenario(road, cfg.scenario, cfg.vehicle)
    lane = road.lane(cfg.scenario.lane)
    x0, y0 = lane.shape[0]
    assert (p.lane_id, p.auto_chosen) == (cfg.scenario.lane, False)
    # eastbound lane: the ego starts 50 m along it, 0.5 m to the right (south) of its centre
    assert p.path.x0_m == pytest.approx(x0 + 50.0) and p.path.y0_m == pytest.approx(y0 - 0.5)
    assert (p.obstacles[0].x_m, p.obstacles[0].y_m) == pytest.approx((x0 + 70.0, y0))
    assert p.path.goal_xy == pytest.approx((x0 + 120.0, y0 - 0.5))


def test_auto_placement_picks_the_stretch_with_room_for_the_manoeuvre(network_dir: Path):
    """Only the four-lane block has the 8.7 m that the exponential function's avoidance needs on one side."""
    from odgpf_sumo.config import AttractiveKind, Config
    from odgpf_sumo.sim.manoeuvre import manoeuvre

    net = read_road_network(find_network(network_dir))
    right = ScenarioConfig(obstacle_offset_m=0.5)
    need = manoeuvre(list(AttractiveKind), Config(scenario=right))
    assert 8.0 < need.right_m < 9.5 and need.left_m < 1.5
    p = place_scenario(net, right, VehicleConfig(), need)
    assert p.auto_chosen and p.lane_id == "n1_2_to_n2_2_3" and p.fit.fits  # obstacle on the left: passes right
    left = ScenarioConfig(obstacle_offset_m=-0.5)
    mirrored = place_scenario(net, left, VehicleConfig(), manoeuvre(list(AttractiveKind), Config(scenario=left)))
    assert mirrored.lane_id == "n1_2_to_n2_2_0" and mirrored.fit.fits
    # the room, measured on same-direction lanes of 3.2 m from the obstacle's lane centre (to 5 cm)
    assert p.fit.left_room_m == pytest.approx(1.6, abs=0.06) and p.fit.right_room_m == pytest.approx(11.2, abs=0.06)


def test_a_forced_lane_without_room_warns_or_refuses(network_dir: Path):
    from odgpf_sumo.config import AttractiveKind, Config
    from odgpf_sumo.sim.manoeuvre import manoeuvre

    net = read_road_network(find_network(network_dir))
    scen = ScenarioConfig(lane="n2_2_to_n3_2_1", ego_start_m=40.0)  # a two-lane block: 4.8 m on the right
    need = manoeuvre([AttractiveKind.EXPONENTIAL], Config(scenario=scen))
    p = place_scenario(net, scen, VehicleConfig(), need)
    assert not p.fit.fits and p.fit.lacks_right_m == pytest.approx(need.right_m - p.fit.right_room_m)
    assert "cannot hold the manoeuvre" in p.fit_warning
    with pytest.raises(ScenarioError, match="no straight stretch has room"):
        place_scenario(net, scen, VehicleConfig(), need, require_fit=True)


def test_scenario_that_does_not_fit(network_dir: Path):
    net = read_road_network(find_network(network_dir))
    with pytest.raises(ScenarioError, match="does not fit the network"):
        place_scenario(net, ScenarioConfig(obstacle_distance_m=100.0, goal_distance_m=400.0), VehicleConfig())
    with pytest.raises(ScenarioError, match="does not fit lane"):
        place_scenario(net, ScenarioConfig(lane="n1_2_to_n2_2_1", ego_start_m=150.0), VehicleConfig())
    with pytest.raises(ScenarioError, match="no lane"):
        place_scenario(net, ScenarioConfig(lane="nowhere_0", ego_start_m=10.0), VehicleConfig())


def test_bad_network_folders(tmp_path: Path):
    with pytest.raises(NetworkError, match="no such folder"):
        find_network(tmp_path / "missing")
    with pytest.raises(NetworkError, match="no .net.xml"):
        find_network(tmp_path)
    broken = tmp_path / "broken.net.xml"
    broken.write_text("<net><edge id='a'")
    with pytest.raises(NetworkError, match="cannot read"):
        read_network(find_network(tmp_path))
