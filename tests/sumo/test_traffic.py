"""Traffic demand: departure times from route files, seeded random trips, Little's law."""

from dataclasses import replace
from pathlib import Path
import xml.etree.ElementTree as ET

import pytest

from odgpf_sumo.errors import ConfigError
from odgpf_sumo.sumo.network import read_network
from odgpf_sumo.sumo import traffic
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
