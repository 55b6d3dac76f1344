"""Traffic demand: departure times from route files, seeded random trips, Little's law, focused trips."""

import math
import xml.etree.ElementTree as ET
from dataclasses import replace
from pathlib import Path

import pytest

from odgpf_sumo.errors import ConfigError
from odgpf_sumo.sumo import traffic
from odgpf_sumo.sumo.network import read_network
from odgpf_sumo.sumo.traffic import Demand, earliest_departure_s, random_demand, random_trips

COLOGNE = Path(__file__).resolve().parents[2] / "networks" / "cologne8"


def test_earliest_departure_of_vehicles_trips_and_flows(tmp_path):
    routes = tmp_path / "r.rou.xml"
    routes.write_text('<routes><vType id="a"/><trip id="t" depart="130.5" from="x" to="y"/>'
                      '<flow id="f" begin="120" end="200" number="3" from="x" to="y"/>'
                      '<vehicle id="v" depart="triggered" route="r"/></routes>')
    assert earliest_departure_s(routes) == 120.0


def test_cologne_demand_begins_at_seven():
    assert earliest_departure_s(COLOGNE / "cologne8.rou.xml") == 25200.0


def test_a_route_file_without_departures_is_an_error(tmp_path):
    routes = tmp_path / "r.rou.xml"
    routes.write_text("<routes/>")
    with pytest.raises(ConfigError, match="no vehicle"):
        earliest_departure_s(routes)


@pytest.fixture(scope="module")
def square_net(network_dir):
    net_file = (network_dir / "square_crossroad.net.xml").resolve()
    return net_file, read_network(net_file)


def _demand(net_file, cache_dir, **kw):
    base = Demand(label="10", begin_s=0.0, net_file=net_file, vehicles=10, period_s=2.0, end_s=20.0,
                  min_distance_m=280.0, cache_dir=cache_dir)
    return replace(base, **kw)


def test_random_trips_depart_every_period(square_net, tmp_path):
    # from 0 s to 20 s, one trip every 2 s: ten trips at 0, 2, ..., 18 s
    path = random_trips(_demand(square_net[0], tmp_path), seed=5)
    trips = ET.parse(path).getroot().findall("trip")
    assert [float(t.get("depart")) for t in trips] == [2.0 * i for i in range(10)]
    assert all(t.get("from") != t.get("to") and t.get("departLane") == "best" for t in trips)


def test_random_trips_are_seeded_and_cached(square_net, tmp_path):
    net_file = square_net[0]
    a = random_trips(_demand(net_file, tmp_path / "a"), seed=1)
    b = random_trips(_demand(net_file, tmp_path / "b"), seed=1)
    c = random_trips(_demand(net_file, tmp_path / "a"), seed=2)
    assert a.read_bytes() == b.read_bytes()
    assert a.read_bytes() != c.read_bytes()
    stamp = a.stat().st_mtime_ns
    assert random_trips(_demand(net_file, tmp_path / "a"), seed=1) == a and a.stat().st_mtime_ns == stamp
    # another period is another demand, in another cache file
    assert random_trips(_demand(net_file, tmp_path / "a", period_s=4.0), seed=1) != a


def test_period_follows_littles_law(square_net, tmp_path):
    net_file, net = square_net
    demand = random_demand(net_file, 50, 0.0, 100.0, tmp_path)
    free_flow = traffic.free_flow_trip_time_s(net_file, net, demand.min_distance_m)
    assert demand.period_s == pytest.approx(traffic.DELAY_FACTOR * free_flow / 50)
    # a trip is no faster than the straight line between its ends at 50 km/h
    assert free_flow > demand.min_distance_m / 13.89
    assert list(tmp_path.iterdir()) == []  # planning writes nothing; trips come per seed


def _midpoints(net):
    out = {}
    for edge in net.getEdges():
        shape = edge.getShape()
        out[edge.getID()] = (0.5 * (shape[0][0] + shape[-1][0]), 0.5 * (shape[0][1] + shape[-1][1]))
    return out


def test_focus_weights_fall_off_with_distance(square_net):
    net = square_net[1]
    mid = _midpoints(net)
    edge_id = sorted(mid)[0]
    focus = traffic.Focus(*mid[edge_id], scale_m=250.0, floor=0.05)
    weights = focus.edge_weights(net)
    assert weights[edge_id] == pytest.approx(1.05)  # at the point: floor + exp(0)
    for e, w in weights.items():  # 0.05 + exp(-(d / 250)^2)
        d = math.dist(mid[e], mid[edge_id])
        assert w == pytest.approx(0.05 + math.exp(-((d / 250.0) ** 2)))
    with pytest.raises(ConfigError):
        traffic.Focus(0.0, 0.0, scale_m=0.0)


def test_focused_trips_start_and_end_near_the_focus(square_net, tmp_path):
    # square_crossroad: 5 x 5 junctions 200 m apart, 80 edges; 8 of them (4 streets, both directions) touch
    # the centre junction, their midpoints 100 m from it. Uniform, they get about 8/80 of the trips' ends.
    # Focused there with a 150 m scale, each weighs 0.05 + exp(-(100/150)^2) = 0.69 and no other more than
    # 0.05 + exp(-(221/150)^2) = 0.16: the eight hold half of all the weight (0.50). A trip whose ends are
    # closer than min_distance (280 m) is drawn again, which takes a little of that, but well over 0.3 stays
    net_file, net = square_net
    (x0, y0), (x1, y1) = net.getBBoxXY()
    centre = (0.5 * (x0 + x1), 0.5 * (y0 + y1))
    near = {e for e, m in _midpoints(net).items() if math.dist(m, centre) < 150.0}
    assert len(near) == 8
    demand = _demand(net_file, tmp_path, vehicles=200, period_s=0.5, end_s=100.0)
    focused = replace(demand, focus=traffic.Focus(*centre, scale_m=150.0))
    shares = {}
    for name, d in (("uniform", demand), ("focused", focused)):
        trips = ET.parse(random_trips(d, seed=3)).getroot().findall("trip")
        assert len(trips) == 200
        shares[name] = [sum(t.get(end) in near for t in trips) / len(trips) for end in ("from", "to")]
    weights = focused.focus.edge_weights(net)
    assert sum(weights[e] for e in near) / sum(weights.values()) == pytest.approx(0.50, abs=0.01)
    assert all(s < 0.15 for s in shares["uniform"])
    assert all(s > 0.3 for s in shares["focused"])


def test_a_focus_is_part_of_the_cache_key_only_when_set(square_net, tmp_path):
    net_file = square_net[0]
    plain = random_trips(_demand(net_file, tmp_path), seed=1)
    # an unfocused demand keeps the key it had before focus existed
    d = _demand(net_file, tmp_path)
    old_key = traffic._key(traffic.GENERATOR_VERSION, traffic._file_digest(net_file), d.vehicles, d.period_s,
                           d.begin_s, d.end_s, d.min_distance_m, traffic.TRIP_ATTRIBUTES)
    assert plain.parent.name == f"traffic-10-{old_key}"
    a = random_trips(_demand(net_file, tmp_path, focus=traffic.Focus(0.0, 0.0)), seed=1)
    b = random_trips(_demand(net_file, tmp_path, focus=traffic.Focus(0.0, 0.0, scale_m=100.0)), seed=1)
    assert len({plain, a, b}) == 3


def test_a_road_of_dead_ends_gets_one_edge_trips(tmp_path):
    # two_lane_road: one edge each way, both from a dead end to a dead end. randomTrips finds no trip
    # there unless fringe edges may start and end trips; then every trip stays on its one edge
    net_file = Path(__file__).resolve().parents[2] / "networks" / "two_lane_road" / "two_lane_road.net.xml"
    demand = random_demand(net_file, 10, 0.0, 60.0, tmp_path)
    assert demand.allow_fringe
    # Little's law over one-edge trips from the road's ends: the whole edge (1 km) at 13.89 m/s
    assert demand.period_s * 10 / traffic.DELAY_FACTOR == pytest.approx(1000.0 / 13.89, rel=1e-3)
    trips = ET.parse(random_trips(demand, seed=3)).getroot().findall("trip")
    assert len(trips) >= 5
    assert {t.get("from") for t in trips} == {"west_to_east", "east_to_west"}
    assert all(t.get("from") == t.get("to") and t.get("departPos") is None for t in trips)


def test_square_crossroad_keeps_trips_between_edges(square_net, tmp_path):
    # the fringe option is only for networks that need it: square_crossroad's demand (and cache key) is as before
    assert not random_demand(square_net[0], 10, 0.0, 60.0, tmp_path).allow_fringe
