"""Placement on hand-made roads (no SUMO): straightness by the chord, one-lane edges, the room it needs."""

from __future__ import annotations

import math

import pytest

from odgpf_sumo.config import ScenarioConfig, VehicleConfig
from odgpf_sumo.core.road import Lane, RoadNetwork
from odgpf_sumo.errors import ScenarioError
from odgpf_sumo.sim.manoeuvre import Manoeuvre
from odgpf_sumo.sim.scenario import STRAIGHT_TOLERANCE_M, lane_stretches, place_scenario


def _lane(lane_id, shape, width=3.2, index=0, lanes=1):
    length = sum(math.dist(a, b) for a, b in zip(shape, shape[1:]))
    return Lane(lane_id, lane_id.rsplit("_", 1)[0], index, lanes, tuple(shape), length, width, True)


def test_a_slight_bend_that_adds_up_splits_the_stretch():
    """Segments of 20 m turning 0.3 degrees each: each turn is below the old 0.5 degree rule, but after
    a few of them the shape leaves the chord by more than 5 cm."""
    pts, heading = [(0.0, 0.0)], 0.0
    for _ in range(10):
        x, y = pts[-1]
        pts.append((x + 20.0 * math.cos(heading), y + 20.0 * math.sin(heading)))
        heading += math.radians(0.3)
    stretches = lane_stretches(_lane("bend_0", pts))
    assert len(stretches) > 1
    for st in stretches:  # every stretch stays within the tolerance of its own chord
        x0, y0, h = st.x0_m, st.y0_m, st.heading_rad
        inside = [p for p in pts if st.start_m - 1e-6 <= _along(pts, p) <= st.end_m + 1e-6]
        for px, py in inside:
            assert abs(-math.sin(h) * (px - x0) + math.cos(h) * (py - y0)) <= STRAIGHT_TOLERANCE_M + 1e-9


def _along(pts, p):
    """Distance along the polyline ``pts`` to its vertex ``p`` [m]."""
    i = pts.index(p)
    return sum(math.dist(a, b) for a, b in zip(pts[:i], pts[1:i + 1]))


def test_a_straight_lane_of_many_vertices_is_one_stretch_and_the_obstacle_is_where_asked():
    pts = [(10.0 * i, 0.0) for i in range(21)]  # 200 m, collinear vertices
    (st,) = lane_stretches(_lane("s_0", pts))
    assert (st.start_m, st.end_m) == pytest.approx((0.0, 200.0))
    road = RoadNetwork((_lane("s_0", pts),), edge_length_m={"s": 200.0})
    p = place_scenario(road, ScenarioConfig(lane="s_0", ego_start_m=50.0, obstacle_offset_m=0.5), VehicleConfig())
    assert (p.obstacles[0].x_m, p.obstacles[0].y_m) == pytest.approx((70.0, 0.0))
    assert p.path.y0_m == pytest.approx(-0.5)  # the path 0.5 m right of the obstacle's lane centre


def test_a_one_lane_edge_cannot_hold_a_manoeuvre_and_says_what_it_lacks():
    road = RoadNetwork((_lane("one_0", [(0.0, 0.0), (200.0, 0.0)]),), edge_length_m={"one": 200.0})
    need = Manoeuvre(left_m=0.9, right_m=6.0)
    p = place_scenario(road, ScenarioConfig(), VehicleConfig(), need)
    assert p.auto_chosen and not p.fit.fits
    assert p.fit.right_room_m == pytest.approx(1.6, abs=0.06)
    assert p.fit.lacks_right_m == pytest.approx(6.0 - p.fit.right_room_m)
    assert "lacks 4.4 m on the right" in p.fit_warning
    with pytest.raises(ScenarioError, match="one_0 at 0-200 m"):
        place_scenario(road, ScenarioConfig(), VehicleConfig(), need, require_fit=True)


def test_the_stretch_with_room_wins_over_a_longer_one_without():
    long_one = _lane("long_0", [(0.0, 100.0), (400.0, 100.0)])
    wide = (_lane("wide_0", [(0.0, 0.0), (200.0, 0.0)], index=0, lanes=2),
            _lane("wide_1", [(0.0, 3.2), (200.0, 3.2)], index=1, lanes=2))
    road = RoadNetwork((long_one, *wide), edge_length_m={"long": 400.0, "wide": 200.0})
    need = Manoeuvre(left_m=0.9, right_m=4.5)
    p = place_scenario(road, ScenarioConfig(), VehicleConfig(), need)
    assert p.lane_id == "wide_1" and p.fit.fits  # room right 1.6 + 3.2 = 4.8 >= 4.5
    # without a need (not judged), the longest stretch is taken as before
    assert place_scenario(road, ScenarioConfig(), VehicleConfig()).lane_id == "long_0"
    # a demand that uses only the long edge does not outweigh the room
    assert place_scenario(road, ScenarioConfig(), VehicleConfig(), need,
                          preferred_edges=frozenset({"long"})).lane_id == "wide_1"


def test_mirror_symmetric_layouts():
    from odgpf_sumo.config.obstacles import Direction, ObstacleConfig
    from odgpf_sumo.sim.manoeuvre import mirror_symmetric

    body = VehicleConfig()
    ahead = ObstacleConfig(distance_m=20.0, offset_m=0.0, speed_mps=2.0)
    pair = (ObstacleConfig(distance_m=30.0, offset_m=1.5), ObstacleConfig(distance_m=30.0, offset_m=-1.5))
    assert mirror_symmetric((ahead,), body)
    assert mirror_symmetric((ahead, *pair), body)  # a gate: twins at +-1.5 m
    assert not mirror_symmetric((ObstacleConfig(distance_m=20.0, offset_m=0.5),), body)  # the paper's
    assert not mirror_symmetric(pair[:1] * 2, body)  # both on one side
    assert not mirror_symmetric((pair[0], ObstacleConfig(distance_m=30.0, offset_m=-1.5, width_m=1.0)), body)
    assert not mirror_symmetric((ahead, ObstacleConfig(distance_m=60.0, speed_mps=8.0,
                                                        direction=Direction.ONCOMING)), body)
    assert not mirror_symmetric((ObstacleConfig(distance_m=20.0, speed_mps=3.0, cut_in_at_s=2.0),), body)
