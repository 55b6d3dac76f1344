"""core.collisions: every type and initiator on hand-made last seconds (positions worked out by hand)."""

import math

import numpy as np
import pytest

from odgpf_sumo.core.collisions import CollisionType, Initiator, Motion, Scene, classify, lane_frame
from odgpf_sumo.core.encounters import Role

DT = 0.05
STEPS = 21  # t = -1.0 ... 0.0 s
T = np.linspace(-1.0, 0.0, STEPS)
L, W = 4.5, 1.8


def line(x0, y0, vx, vy, yaw=None, speed=None, lat=0.0):
    """A vehicle at (x0, y0) at contact (t = 0) that moved at (vx, vy) over the last second."""
    yaw = math.atan2(vy, vx) if yaw is None else yaw
    speed = math.hypot(vx, vy) if speed is None else speed
    return Motion(x0 + vx * T, y0 + vy * T, np.full(STEPS, yaw), np.full(STEPS, float(speed)),
                  np.full(STEPS, float(lat)), L, W)


def scene(ego, other, role=Role.TRAFFIC, heading=0.0, ego_in=False, other_in=False):
    return Scene(ego, other, role, DT, heading, 3.2, ego_in, other_in)


def test_faster_follower_strikes_the_ego_from_behind():
    # ego 5 m/s ending at x = 0; the follower 12 m/s ending 4.4 m behind (0.1 m overlap): in line, same lane
    got = classify(scene(line(0, 0, 5, 0), line(-4.4, 0, 12, 0), ego_in=True, other_in=True))
    assert (got.type, got.initiator, got.other_lane_change, got.other_reacted) == (
        CollisionType.STRUCK_FROM_BEHIND, Initiator.OTHER, False, False)
    assert type(got.other_lane_change) is bool and type(got.other_reacted) is bool


def test_ego_strikes_a_slower_car_ahead():
    got = classify(scene(line(0, 0, 10, 0), line(4.4, 0, 3, 0), ego_in=True, other_in=True))
    assert (got.type, got.initiator) == (CollisionType.STRIKING_FROM_BEHIND, Initiator.EGO)


def test_ego_swerving_in_front_of_a_car_is_struck_from_behind_but_initiated_by_the_ego():
    # the ego came 1.5 m across from the next lane (y 1.5 -> 0) over the second: it moved toward the other
    ego = line(0, 0, 5, -1.5, yaw=0.0, speed=5.0)
    got = classify(scene(ego, line(-4.4, 0, 12, 0), ego_in=True, other_in=True))
    assert (got.type, got.initiator) == (CollisionType.STRUCK_FROM_BEHIND, Initiator.EGO)


def test_ego_swerving_into_a_car_beside_it_is_a_sideswipe_by_the_ego():
    # the other in the lane to the right (y = -3.15); the ego drifted 1.4 m right (0 -> -1.4), level with it
    ego = line(0, -1.4, 5, -1.4)
    other = line(0.5, -3.15, 5, 0)
    got = classify(scene(ego, other))
    assert (got.type, got.initiator, got.other_lane_change) == (
        CollisionType.SIDESWIPE_SAME, Initiator.EGO, False)


def test_a_car_jumping_into_the_ego_lane_is_a_sideswipe_by_it_with_a_lane_change():
    # SUMO's instantaneous lane change: 3.2 m across in the last step, onto the ego's lane 1 m ahead of it
    other = line(1.0, -3.2, 6, 0)
    other.y_m[-1] = 0.0
    got = classify(scene(line(0, 0, 5, 0), other, ego_in=True, other_in=True))
    assert (got.type, got.initiator, got.other_lane_change, got.other_reacted) == (
        CollisionType.SIDESWIPE_SAME, Initiator.OTHER, True, False)


def test_a_continuous_lane_change_is_read_from_the_lateral_speed():
    # 1.8 m/s sideways across its own heading for a second: more than half a lane width (3.2 m)
    other = line(0.5, -1.7, 6, 1.8, yaw=0.0, speed=6.0, lat=1.8)
    got = classify(scene(line(0, 0, 6, 0), other))
    assert (got.type, got.initiator, got.other_lane_change) == (CollisionType.SIDESWIPE_SAME, Initiator.OTHER, True)


def test_both_moving_sideways_toward_each_other():
    got = classify(scene(line(0, -0.6, 5, -0.6), line(0, -2.35, 5, 0.6)))
    assert (got.type, got.initiator, got.other_lane_change) == (CollisionType.SIDESWIPE_SAME, Initiator.BOTH, False)


def test_a_sideswipe_without_sideways_moves_goes_to_whoever_was_in_the_others_lane():
    ego, other = line(0, 0, 5, 0), line(0.5, -1.75, 5, 0)
    assert classify(scene(ego, other, ego_in=True)).initiator is Initiator.EGO
    assert classify(scene(ego, other, other_in=True)).initiator is Initiator.OTHER
    assert classify(scene(ego, other)).initiator is Initiator.BOTH


def test_head_on_in_the_oncoming_lane():
    # ego on the oncoming car's lane, both in line, closing at 15 m/s
    ego, other = line(0, 0, 5, 0), line(4.4, 0, -10, 0)
    got = classify(scene(ego, other, ego_in=True))
    assert (got.type, got.initiator) == (CollisionType.HEAD_ON, Initiator.EGO)
    assert classify(scene(ego, other, other_in=True)).initiator is Initiator.OTHER


def test_sideswipe_opposite_direction():
    # the ego drifted 0.5 m left into an oncoming car passing 2.28 m left of its end point: level at contact,
    # 0.02 m overlap across, none the step before (1.805 m apart)
    got = classify(scene(line(0, 0.5, 5, 0.5), line(0, 2.28, -10, 0)))
    assert (got.type, got.initiator) == (CollisionType.SIDESWIPE_OPPOSITE, Initiator.EGO)


def test_angle_the_crossing_car_whose_front_strikes_the_ego_side():
    # the other heads north (+y) into the ego's right side: its front edge 0.05 m past the ego's side (y = -0.9)
    other = line(0, -0.9 - 2.25 + 0.05, 0, 8)
    got = classify(scene(line(0, 0, 5, 0), other))
    assert (got.type, got.initiator) == (CollisionType.ANGLE, Initiator.OTHER)
    # the ego's front into the side of a car crossing ahead of it
    other = line(2.25 + 0.9 - 0.05, 0, 0, 8)
    assert classify(scene(line(0, 0, 5, 0), other)).initiator is Initiator.EGO


def test_the_parked_obstacle():
    parked = Motion(np.full(STEPS, 5.0), np.zeros(STEPS), np.zeros(STEPS), np.zeros(STEPS), np.zeros(STEPS), L, W)
    got = classify(scene(line(0.6, 0, 5, 0), parked, role=Role.OBSTACLE))
    assert (got.type, got.initiator, got.other_lane_change, got.other_reacted) == (
        CollisionType.PARKED_OBSTACLE, Initiator.EGO, False, False)


def test_a_moving_obstacle_gets_a_geometric_type():
    got = classify(scene(line(0, 0, 8, 0), line(4.4, 0, 3, 0), role=Role.OBSTACLE, ego_in=True, other_in=True))
    assert (got.type, got.initiator) == (CollisionType.STRIKING_FROM_BEHIND, Initiator.EGO)


def test_a_stopped_traffic_car_is_not_the_parked_obstacle():
    stopped = Motion(np.full(STEPS, 4.4), np.zeros(STEPS), np.zeros(STEPS), np.zeros(STEPS), np.zeros(STEPS), L, W)
    got = classify(scene(line(0, 0, 5, 0), stopped))
    assert (got.type, got.initiator) == (CollisionType.STRIKING_FROM_BEHIND, Initiator.EGO)


def test_other_reacted_braking_and_steering():
    other = line(-4.4, 0, 12, 0)
    braking = other._replace(speed_mps=np.concatenate([np.full(11, 12.0), 12.0 - 0.2 * np.arange(1, 11)]))
    assert classify(scene(line(0, 0, 5, 0), braking)).other_reacted  # 0.2 m/s per 0.05 s: 4 m/s^2
    gentle = other._replace(speed_mps=12.0 - 0.1 * np.arange(STEPS))  # 2 m/s^2
    assert not classify(scene(line(0, 0, 5, 0), gentle)).other_reacted
    # a car beside the ego steering 0.5 m away from it (the ego drifting toward it faster)
    got = classify(scene(line(0, -1.0, 5, -1.2), line(0, -2.75, 5, -0.5)))
    assert got.other_reacted and got.initiator is Initiator.EGO


SEGMENTS = np.array([
    # ax, ay, bx, by, half width, allowed, internal, heading
    [-50.0, 0.0, 50.0, 0.0, 1.6, 1.0, 0.0, 0.0],        # lane 0, eastbound, centre y = 0
    [-50.0, 3.2, 50.0, 3.2, 1.6, 1.0, 0.0, 0.0],        # lane 1, eastbound, y = 3.2
    [50.0, 6.4, -50.0, 6.4, 1.6, 1.0, 0.0, math.pi],    # westbound, y = 6.4
])


def test_lane_frame_from_the_road_model():
    f = lane_frame(SEGMENTS, (0.0, 0.0, 0.1), (3.0, 3.2, 0.0), 3.0)
    assert (f.heading_rad, f.width_m, f.ego_in_other_lane, f.other_in_ego_lane) == (0.0, 3.2, False, False)
    f = lane_frame(SEGMENTS, (0.0, 0.0, 0.0), (3.0, 1.5, 0.0), 3.0)  # the other's centre on lane 0: its own lane
    assert (f.ego_in_other_lane, f.other_in_ego_lane) == (True, True)
    f = lane_frame(SEGMENTS, (0.0, 2.0, 0.0), (-4.0, 3.2, 0.0), 3.0)  # ego straddling into lane 1 (2.0 > 1.6)
    assert (f.ego_in_other_lane, f.other_in_ego_lane) == (True, True)
    # the ego on the westbound lane heading east: no lane of its own; the oncoming car's lane gives the frame
    f = lane_frame(SEGMENTS, (0.0, 6.4, 0.0), (4.4, 6.4, math.pi), 3.0)
    assert (f.heading_rad, f.ego_in_other_lane, f.other_in_ego_lane) == (pytest.approx(math.pi), True, False)
    f = lane_frame(np.zeros((0, 8)), (0.0, 0.0, 0.3), (1.0, 1.0, 0.0), 3.0)
    assert (f.heading_rad, f.width_m, f.ego_in_other_lane) == (0.3, 3.0, False)
