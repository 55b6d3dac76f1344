"""The road boundaries' term (core/boundaries.py): edges from a hand-made road, rays and B(theta) by hand."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

from odgpf_sumo.config import AttractiveKind, Config, ConfigError, ControllerConfig, ScenarioConfig, config_from_dict
from odgpf_sumo.core.boundaries import (
    BoundaryTerm,
    CarriagewayEdges,
    boundary_repulsion_into,
    edge_pieces,
    ray_to_edge,
    reach_m,
)
from odgpf_sumo.core.geometry import Boxes
from odgpf_sumo.core.path import StraightPath
from odgpf_sumo.core.perception import Perception
from odgpf_sumo.core.potential import SQRT_E
from odgpf_sumo.core.road import Lane, RoadNetwork
from odgpf_sumo.core.road_area import RoadArea
from odgpf_sumo.core.sections import CoreSections

PATH = StraightPath(0.0, 0.0, 0.0, 70.0)
HL, HW = 2.0, 1.0  # a box 4 m x 2 m


def straight(e_m: float) -> np.ndarray:
    """One piece of edge at lateral position e_m from s = -100 to 200 m."""
    return np.array([[-100.0, e_m, 200.0, e_m]])


NONE = np.zeros((0, 4))


def b_of(theta_deg, left, right, s0=0.0, e0=0.0, alpha0=0.0, reach=6.0, height=1.0):
    theta = np.radians(np.atleast_1d(np.asarray(theta_deg, dtype=float)))
    out = np.zeros(theta.shape)
    boundary_repulsion_into(np.cos(theta), np.sin(theta), s0, e0, alpha0, HL, HW, left, right, reach, height, out)
    return out


def test_pieces_merge_straight_runs_and_break_at_gaps():
    s = np.arange(8.0)
    e = np.array([2.0, 2.0, 2.0, 3.0, 4.0, np.nan, 1.0, 1.0])
    # 0..2 flat, 2..4 rising by 1 per metre, a gap at 5, then 6..7 flat again
    assert edge_pieces(s, e).tolist() == [[0.0, 2.0, 2.0, 2.0], [2.0, 2.0, 4.0, 4.0], [6.0, 1.0, 7.0, 1.0]]
    assert edge_pieces(s, np.full(8, np.nan)).shape == (0, 4)


def test_a_ray_to_an_edge_by_hand():
    # left edge e = 2 (slope 0); from the origin at 30 degrees: 2 / sin 30 = 4 m
    c, s = math.cos(math.radians(30)), math.sin(math.radians(30))
    assert ray_to_edge(0.0, 0.0, c, s, -100.0, 2.0, 200.0, 0.0, 1.0, 50.0) == pytest.approx(4.0)
    assert ray_to_edge(0.0, 0.0, c, s, -100.0, 2.0, 200.0, 0.0, 1.0, 3.0) == 3.0  # beyond the limit
    assert ray_to_edge(0.0, 0.0, 1.0, 0.0, -100.0, 2.0, 200.0, 0.0, 1.0, 50.0) == 50.0  # parallel: never
    assert ray_to_edge(0.0, 0.0, c, -s, -100.0, 2.0, 200.0, 0.0, 1.0, 50.0) == 50.0  # turned away
    assert ray_to_edge(0.0, 2.5, c, -s, -100.0, 2.0, 200.0, 0.0, 1.0, 50.0) == 0.0  # already beyond it
    # the right edge e = -2 seen by a ray at -30 degrees; the left edge's side from below does not count
    assert ray_to_edge(0.0, 0.0, c, -s, -100.0, -2.0, 200.0, 0.0, -1.0, 50.0) == pytest.approx(4.0)
    # a converging edge from (0, 2) to (20, -2), slope -0.2: straight ahead it is crossed at s = 10
    assert ray_to_edge(0.0, 0.0, 1.0, 0.0, 0.0, 2.0, 20.0, -0.2, 1.0, 50.0) == pytest.approx(10.0)
    # a piece that ends before the ray gets there, or starts behind the point, is not hit
    assert ray_to_edge(0.0, 0.0, c, s, 0.0, 2.0, 3.0, 0.0, 1.0, 50.0) == 50.0
    assert ray_to_edge(0.0, 0.0, c, s, -10.0, 2.0, -1.0, 0.0, 1.0, 50.0) == 50.0


def test_b_of_theta_by_hand():
    # the box turned to 30 deg: its front-left corner at (2 cos 30 - sin 30, 2 sin 30 + cos 30) = (1.232, 1.866);
    # a left edge 1.5 m beyond that corner is reached after 1.5 / sin 30 = 3 m; with D_b = 6: B = H (1 - 3/6)
    e_left = 1.0 + math.sqrt(3.0) / 2.0 + 1.5
    b = b_of([30.0, 0.0, -30.0, 5.0], straight(e_left), NONE, height=10.0)
    assert b[0] == pytest.approx(5.0)
    # straight on the ray is parallel; turned right it runs away; at 5 deg the corner (1.17 m up) needs
    # (3.366 - 1.170) / sin 5 = 25 m > D_b
    assert b[1:].tolist() == [0.0, 0.0, 0.0]
    # the right edge mirrors it: the front-right corner at -30 deg
    assert b_of(-30.0, NONE, straight(-e_left), height=10.0)[0] == pytest.approx(5.0)
    # turned by the ego's own heading instead of the candidate's: the same number
    assert b_of(20.0, straight(e_left), NONE, alpha0=math.radians(10.0), height=10.0)[0] == pytest.approx(5.0)
    # the nearer of the two edges counts: right at 1.5 m beyond the corner at -30 deg, left far
    assert b_of(-30.0, straight(20.0), straight(-e_left), height=10.0)[0] == pytest.approx(5.0)


def test_a_corner_beyond_the_edge_gets_the_full_height_and_far_edges_nothing():
    # front-left corner straight on at e = 1: an edge at 0.5 is behind it -> d_b = 0 -> B = H
    assert b_of(0.0, straight(0.5), NONE, height=7.0)[0] == 7.0
    # edges farther than D_b + the box's half diagonal are never tested, and give exactly 0 everywhere
    far = b_of(np.arange(-60.0, 61.0), straight(6.0 + math.hypot(HL, HW) + 0.01), straight(-20.0))
    assert not far.any()


def test_the_ray_matches_a_brute_force_march():
    rng = np.random.default_rng(3)
    # a bent left edge and a straight right edge
    left = edge_pieces(np.array([-20.0, 5.0, 12.0, 30.0]), np.array([3.0, 3.0, 1.5, 4.0]))
    right = straight(-3.0)
    for _ in range(300):
        s0, e0, a0 = rng.uniform(-5, 15), rng.uniform(-1.5, 1.0), rng.uniform(-0.3, 0.3)
        th = rng.uniform(-60, 60)
        got = b_of(th, left, right, s0, e0, a0, reach=8.0, height=1.0)[0]
        d = _march(s0, e0, a0 + math.radians(th), left, right, 8.0)
        assert got == pytest.approx(1.0 - d / 8.0, abs=2e-3)


def _march(s0, e0, a, left, right, reach, step=1e-3):
    """The first distance along a at which a front corner is beyond its side's edge, by small steps."""
    ca, sa = math.cos(a), math.sin(a)

    def edge_at(pieces, s):
        for s_a, e_a, s_b, e_b in pieces:
            if s_a <= s <= s_b:
                return e_a + (e_b - e_a) * (s - s_a) / (s_b - s_a)
        return None

    t = 0.0
    while t < reach:
        for side, pieces in ((1.0, left), (-1.0, right)):
            cs = s0 + HL * ca - side * HW * sa + t * ca
            ce = e0 + HL * sa + side * HW * ca + t * sa
            e = edge_at(pieces, cs)
            if e is not None and side * (ce - e) >= 0.0:
                return t
        t += step
    return reach


def lane(lane_id, y, width, heading_east=True, length=200.0, allows=True):
    shape = ((0.0, y), (length, y)) if heading_east else ((length, y), (0.0, y))
    return Lane(lane_id, lane_id.rsplit("_", 1)[0], 0, 1, shape, length, width, allows, False)


def test_edges_of_a_hand_made_carriageway():
    # two eastbound 3.2 m lanes (centres y = -1.6, -4.8), a westbound one (y = +1.6) and a sidewalk
    # (y = -7.4): the carriageway runs from y = -6.4 to 0; the path 1.1 m right of the left lane's centre
    road = RoadNetwork((lane("east_0", -4.8, 3.2), lane("east_1", -1.6, 3.2),
                        lane("west_0", 1.6, 3.2, heading_east=False), lane("side_0", -7.4, 2.0, allows=False)))
    path = StraightPath(20.0, -2.7, 0.0, 70.0)
    edges = CarriagewayEdges.along(RoadArea.of(road), path, 10.0, 10.0)
    # the room is walked in 5 cm steps: 2.7 m to the left (to y = 0), 3.7 m to the right (to -6.4)
    assert edges.left.shape == (1, 4) and edges.right.shape == (1, 4)
    assert edges.left[0].tolist() == pytest.approx([-10.0, 2.7, 80.0, 2.7], abs=1e-9)
    assert edges.right[0].tolist() == pytest.approx([-10.0, -3.7, 80.0, -3.7], abs=1e-9)
    # past the lanes' end at x = 200 the path is off the carriageway: no edge there
    long_path = StraightPath(150.0, -2.7, 0.0, 60.0)
    ends = CarriagewayEdges.along(RoadArea.of(road), long_path, 0.0, 0.0)
    assert ends.left[-1, 2] == pytest.approx(50.0)  # the last station on the lanes, 200 - 150 m


def test_off_by_default_and_validated():
    assert ControllerConfig().road_boundaries is False
    assert CarriagewayEdges.for_run(RoadArea.of(RoadNetwork(())), PATH, CoreSections.of(Config())) is None
    assert Perception.of(AttractiveKind.LINEAR, CoreSections.of(Config())).boundary is None
    with pytest.raises(ConfigError):
        ControllerConfig(boundary_time_s=0.0)
    with pytest.raises(ConfigError):
        config_from_dict({"controller": {"road_boundaries": "yes"}})
    on = config_from_dict({"controller": {"road_boundaries": True, "boundary_time_s": 0.8},
                           "scenario": {"speed_mps": 5.0}})
    assert reach_m(CoreSections.of(on)) == pytest.approx(4.0)


def _perceptions(kind, edges):
    config = replace(Config(), controller=replace(Config().controller, road_boundaries=True),
                     scenario=replace(ScenarioConfig(), speed_mps=5.0))
    return Perception.of(kind, CoreSections.of(config)), Perception.of(kind, CoreSections.of(config), edges)


@pytest.mark.parametrize("kind", list(AttractiveKind))
def test_far_edges_leave_the_paper_choice_exactly_and_near_ones_add_b(kind):
    obstacle = Boxes.of(20.0, 0.5, 0.0, 4.79, 2.16)
    far = CarriagewayEdges(PATH, straight(30.0), straight(-30.0))
    plain, bounded = _perceptions(kind, far)
    for y in (-1.0, 0.0, 0.7):
        assert bounded.step(3.0, y, 0.05, obstacle, 4.0) == plain.step(3.0, y, 0.05, obstacle, 4.0)
    near = CarriagewayEdges(PATH, straight(2.05), straight(-4.25))
    plain, bounded = _perceptions(kind, near)
    _, _, f_plain = plain.detailed(3.0, -2.5, -0.3, obstacle, 4.0)
    _, _, f_bound = bounded.detailed(3.0, -2.5, -0.3, obstacle, 4.0)
    extra = bounded.boundary.repulsion(3.0, -2.5, -0.3, 5.0)
    assert extra.max() > 0.0 and extra.max() <= bounded.boundary.height
    assert bounded.boundary.height == pytest.approx(70.0 * SQRT_E)
    assert bounded.boundary.reach_m(5.0) == pytest.approx(3.0)
    np.testing.assert_allclose(f_bound.repulsive, f_plain.repulsive + extra, rtol=0, atol=1e-9)
    # the one compiled call and the public path agree
    assert bounded.step(3.0, -2.5, -0.3, obstacle, 4.0)[2] == f_bound.chosen_deg


def test_a_user_function_gets_the_same_term():
    from odgpf_sumo.core.functions import resolve_functions

    def linear_copy(delta_deg):
        return 1.8 * delta_deg  # Eq. 6 with the default gamma_l

    near = CarriagewayEdges(PATH, straight(2.05), straight(-4.25))
    config = replace(Config(), controller=replace(Config().controller, road_boundaries=True))
    (user,) = resolve_functions([linear_copy])
    sections = CoreSections.of(config)
    mine, builtin = Perception.of(user, sections, near), Perception.of(AttractiveKind.LINEAR, sections, near)
    obstacle = Boxes.of(20.0, 0.5, 0.0, 4.79, 2.16)
    assert mine.step(3.0, -2.5, -0.3, obstacle, 4.0)[2] == pytest.approx(builtin.step(3.0, -2.5, -0.3, obstacle,
                                                                                         4.0)[2], abs=1e-9)
    assert isinstance(mine.boundary, BoundaryTerm)


def test_reach_follows_the_current_speed():
    # D_b = t_b v at the ego's current speed (issue 19): t_b = 0.6 s at 2.5 m/s is the same D_b, 1.5 m, as 0.3 s at
    # 5 m/s, so the same term bit for bit; at the scenario's speed (5 m/s) the step is the one without a speed
    near = CarriagewayEdges(PATH, straight(2.05), straight(-4.25))
    obstacle = Boxes.of(20.0, 0.5, 0.0, 4.79, 2.16)
    _, bounded = _perceptions(AttractiveKind.LINEAR, near)
    half = BoundaryTerm.of(near, 4.79, 2.16, 0.3, 70.0, bounded.theta_deg)
    assert bounded.boundary.reach_m(2.5) == pytest.approx(1.5) and half.reach_m(5.0) == pytest.approx(1.5)
    slow = bounded.boundary.repulsion(3.0, -2.5, -0.3, 2.5)
    assert np.array_equal(slow, half.repulsion(3.0, -2.5, -0.3, 5.0))
    assert not np.array_equal(slow, bounded.boundary.repulsion(3.0, -2.5, -0.3, 5.0))
    assert bounded.step(3.0, -2.5, -0.3, obstacle, 4.0) == bounded.step(3.0, -2.5, -0.3, obstacle, 4.0, None, 5.0)
    _, _, f_slow = bounded.detailed(3.0, -2.5, -0.3, obstacle, 4.0, None, 2.5)
    assert bounded.step(3.0, -2.5, -0.3, obstacle, 4.0, None, 2.5)[2] == f_slow.chosen_deg
    # standing still, D_b stays positive (t_b x 0.05 m/s): defined, and next to nothing
    assert bounded.boundary.reach_m(0.0) == pytest.approx(0.03)
    assert np.all(np.isfinite(bounded.boundary.repulsion(3.0, -2.5, -0.3, 0.0)))
