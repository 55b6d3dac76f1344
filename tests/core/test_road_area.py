"""The road model's per-step check and the room beside a lane, on hand-made roads (no SUMO)."""

from __future__ import annotations

import math

import pytest

from odgpf_sumo.core.road import Lane, RoadNetwork
from odgpf_sumo.core.road_area import RoadArea, lateral_room


def lane(lane_id, y, width, allows=True, heading_east=True, internal=False, length=200.0, index=0):
    shape = ((0.0, y), (length, y)) if heading_east else ((length, y), (0.0, y))
    return Lane(lane_id, lane_id.rsplit("_", 1)[0], index, 1, shape, length, width, allows, internal)


# an eastbound carriageway of two 3.2 m lanes (centres y = -1.6 and -4.8), a bike lane (1.5 m) and a
# sidewalk (2 m) beyond it, and one westbound lane (y = +1.6)
ROAD = RoadNetwork((
    lane("side_0", -8.9, 2.0, allows=False), lane("bike_0", -7.15, 1.5, allows=False),
    lane("east_0", -4.8, 3.2), lane("east_1", -1.6, 3.2), lane("west_0", 1.6, 3.2, heading_east=False),
))
AREA = RoadArea.of(ROAD)
L, W = 4.0, 2.0  # a box 4 m x 2 m


def test_a_box_inside_one_lane_or_across_two_is_on_the_road():
    assert AREA.check(50.0, -1.6, 0.0, L, W).off_road_m == 0.0
    across = AREA.check(50.0, -3.2, 0.0, L, W)  # centred on the line between the two eastbound lanes
    assert (across.off_road_m, across.on_forbidden_lane, across.wrong_way) == (0.0, False, False)


def test_how_far_the_outline_is_off_the_road_is_exact():
    # the drivable area ends at y = -6.4 (the bike lane is not drivable): a box centred at y = -6.9
    # reaches 1.0 m below its centre, to -7.9, i.e. 1.5 m off the road
    check = AREA.check(50.0, -6.9, 0.0, L, W)
    assert check.off_road_m == pytest.approx(1.5)
    assert check.on_forbidden_lane  # its centre is on the bike lane and on no car lane
    # turned by 90 degrees the box reaches 2 m below its centre: 2.5 m off
    assert AREA.check(50.0, -6.9, math.pi / 2, L, W).off_road_m == pytest.approx(2.5)


def test_the_sidewalk_is_forbidden_and_beyond_the_lanes_is_off_road():
    on_sidewalk = AREA.check(50.0, -8.9, 0.0, L, W)
    assert on_sidewalk.on_forbidden_lane and on_sidewalk.off_road_m == pytest.approx(8.9 + 1.0 - 6.4)
    beyond = AREA.check(50.0, 20.0, 0.0, L, W)  # north of the westbound lane, whose edge is y = 3.2
    assert beyond.off_road_m == pytest.approx(20.0 + 1.0 - 3.2) and not beyond.on_forbidden_lane
    past_the_end = AREA.check(203.0, -1.6, 0.0, L, W)  # flat lane ends at x = 200: the front is 5 m past it
    assert past_the_end.off_road_m == pytest.approx(5.0)


def test_wrong_way_is_the_centre_only_on_lanes_running_against_the_heading():
    east_on_west = AREA.check(50.0, 1.6, 0.0, L, W)
    assert east_on_west.wrong_way and east_on_west.off_road_m == 0.0
    assert not AREA.check(50.0, 1.6, math.pi, L, W).wrong_way  # westbound on the westbound lane
    # 80 degrees off its lane is not yet the wrong way; 100 degrees is
    assert not AREA.check(50.0, -1.6, math.radians(80), 0.1, 0.1).wrong_way
    assert AREA.check(50.0, -1.6, math.radians(100), 0.1, 0.1).wrong_way
    # on the median line, half on each direction, it is not only against its heading
    assert not AREA.check(50.0, 0.0, 0.0, L, W).wrong_way


def test_a_junction_polygon_is_drivable_and_not_the_wrong_way():
    road = RoadNetwork((lane("west_0", 1.6, 3.2, heading_east=False),),
                       junction_shapes=(((40.0, -10.0), (60.0, -10.0), (60.0, 10.0), (40.0, 10.0)),))
    area = RoadArea.of(road)
    inside = area.check(50.0, 0.0, 0.0, L, W)
    assert (inside.off_road_m, inside.wrong_way) == (0.0, False)
    assert area.check(50.0, 11.0, 0.0, L, W).off_road_m == pytest.approx(2.0)  # 12 m reach, polygon ends at 10


def test_bends_are_covered_by_round_joints():
    bent = Lane("b_0", "b", 0, 1, ((0.0, 0.0), (50.0, 0.0), (100.0, 20.0)), 104.0, 3.2, True)
    area = RoadArea.of(RoadNetwork((bent,)))
    # on the outside of the bend, 1.5 m from the vertex (50, 0) along its bisector: inside the round joint
    bisector = math.atan2(20.0, 50.0) / 2 - math.pi / 2
    assert area.check(50.0 + 1.5 * math.cos(bisector), 1.5 * math.sin(bisector), 0.0, 0.01, 0.01).off_road_m == 0.0


def test_room_beside_a_lane_counts_same_direction_car_lanes_only():
    carriageway = AREA.carriageway(0.0)
    left, right = lateral_room(carriageway, 50.0, -1.6, 0.0)
    assert left == pytest.approx(1.6, abs=0.06) and right == pytest.approx(4.8, abs=0.06)  # not the westbound lane
    left, right = lateral_room(carriageway, 50.0, -4.8, 0.0)
    assert right == pytest.approx(1.6, abs=0.06)  # the bike lane and the sidewalk give no room
    assert lateral_room(AREA.carriageway(math.pi), 50.0, 1.6, math.pi) == pytest.approx((1.6, 1.6), abs=0.06)


def test_near_keeps_only_what_is_close():
    near = AREA.near(50.0, -1.6, 5.0)  # east_1, east_0, west_0 and the bike lane (4.8 m away); not the sidewalk
    assert near.segments.shape[0] == 4
    assert AREA.near(1000.0, 1000.0, 5.0).segments.shape[0] == 0
