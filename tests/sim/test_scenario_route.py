"""The ego's SUMO route: its edge, then straight on."""

from odgpf_sumo.config import load_config
from odgpf_sumo.sim.scenario import place_scenario
from odgpf_sumo.sumo.network import read_road_network


def test_straight_route_goes_on_east_and_stops_at_the_border(network_dir):
    road = read_road_network(network_dir / "square_crossroad.net.xml")
    # eastbound at y = 400: n1_2 -> n2_2 -> n3_2 -> n4_2, where the grid ends (no edge goes on east)
    assert road.straight_route("n1_2_to_n2_2", 10_000.0) == ("n1_2_to_n2_2", "n2_2_to_n3_2", "n3_2_to_n4_2")
    # long enough after the first edge: nothing added
    assert road.straight_route("n1_2_to_n2_2", 10.0) == ("n1_2_to_n2_2",)


def test_placement_carries_the_route(network_dir):
    config = load_config(network_dir / "scenario.toml")
    road = read_road_network(network_dir / "square_crossroad.net.xml")
    placement = place_scenario(road, config.scenario, config.vehicle)
    assert placement.ego_route == ["n1_2_to_n2_2", "n2_2_to_n3_2"]
