"""Ties between minima of the field (issue 13): values within the tie tolerance are a tie, broken by the
heading closer to the target, then the left one, alike in the compiled path and in ``core.reference``."""

from __future__ import annotations

import numpy as np
import pytest

from odgpf_sumo.config import AttractiveKind, FieldConfig, MinimumRule, TieSide
from odgpf_sumo.core.lidar import Detections
from odgpf_sumo.core.minimum import TIE_RTOL, choose
from odgpf_sumo.core.potential import candidate_headings_deg, evaluate_field, field_from_attractive
from odgpf_sumo.core.reference import attractive_reference, choose_reference, repulsive_reference

D_MAX, TRACK_M = 70.0, 2.027
RULES = list(MinimumRule)


def _reference(kind, obs, target, cfg, theta):
    total = attractive_reference(kind, theta - target, cfg) + repulsive_reference(theta, obs, D_MAX, TRACK_M,
                                                                                  cfg.width_margin)
    return choose_reference(theta, total, target, cfg.minimum_rule)


@pytest.mark.parametrize("rule", RULES)
@pytest.mark.parametrize("kind", list(AttractiveKind))
def test_a_mirror_symmetric_scene_takes_the_left_minimum_in_both_paths(kind, rule):
    # an obstacle dead ahead and the target straight on: two mirror-image minima of equal value
    cfg = FieldConfig(minimum_rule=rule)
    theta = candidate_headings_deg(cfg)
    obs = Detections(np.array([12.0]), np.array([18.0]), np.array([0.0]))
    field = evaluate_field(kind, obs, 0.0, cfg, D_MAX, TRACK_M, theta)
    i, j = np.argmin(field.total[theta < 0]), np.argmin(field.total[theta > 0])
    assert field.total[theta < 0][i] == pytest.approx(field.total[theta > 0][j], rel=1e-12)
    chosen, global_min = _reference(kind, obs, 0.0, cfg, theta)
    assert global_min > 5.0 and field.global_min_deg == pytest.approx(global_min, abs=1e-6)
    assert field.chosen_deg == pytest.approx(chosen, abs=1e-6)
    if rule is MinimumRule.NEAREST_LOCAL:
        # the kink of |theta| at 0 holds the others there (the Gaussian is flat at its centre); the parabola's
        # field descends both ways from 0, and the two ends tie: the left one
        assert chosen > 5.0 if kind is AttractiveKind.PARABOLA else chosen == pytest.approx(0.0, abs=1e-9)


def test_the_mirrored_scenes_random_ties_agree_with_the_reference():
    rng = np.random.default_rng(21)
    cfg = FieldConfig()
    theta = candidate_headings_deg(cfg)
    for _ in range(40):
        k = int(rng.integers(1, 4))
        d, phi, c = rng.uniform(3.0, 60.0, k), rng.uniform(1.0, 30.0, k), rng.uniform(-50.0, 50.0, k)
        obs = Detections(np.r_[d, d], np.r_[phi, phi], np.r_[c, -c])  # the scene and its mirror image
        for kind in AttractiveKind:
            field = evaluate_field(kind, obs, 0.0, cfg, D_MAX, TRACK_M, theta)
            _, global_min = _reference(kind, obs, 0.0, cfg, theta)
            assert field.global_min_deg >= -1e-9 and field.global_min_deg == pytest.approx(global_min, abs=1e-6)


def _two_wells(theta, left_deg, right_deg):
    return np.minimum((theta - left_deg) ** 2, (theta - right_deg) ** 2)


@pytest.mark.parametrize("rule", RULES)
def test_a_tie_goes_to_the_heading_closer_to_the_target(rule):
    cfg = FieldConfig(minimum_rule=rule)
    theta = candidate_headings_deg(cfg)
    att = _two_wells(theta, -20.0, 10.0) + 1.0  # minima of value 1 at -20 and +10, exactly equal
    for target, expected in ((5.0, 10.0), (-8.0, -20.0)):
        field = field_from_attractive(att, Detections.empty(), cfg, D_MAX, TRACK_M, theta, target)
        assert field.global_min_deg == pytest.approx(expected, abs=1e-9)
        assert choose_reference(theta, att, target, rule)[1] == pytest.approx(expected, abs=1e-9)
    # equally close (target midway): the left one
    field = field_from_attractive(att, Detections.empty(), cfg, D_MAX, TRACK_M, theta, -5.0)
    assert field.global_min_deg == pytest.approx(10.0, abs=1e-9)


def test_the_tie_tolerance_is_relative_to_the_lowest_value():
    cfg = FieldConfig()
    theta = candidate_headings_deg(cfg)
    att = _two_wells(theta, -20.0, 10.0) + 250.0
    scale = max(1.0, float(att.min()))
    i = int(np.argmin(np.abs(theta - 10.0)))
    for nudge, expected in ((0.1, 10.0), (10.0, -20.0)):  # in multiples of the tolerance: a tie, then not
        raised = att.copy()
        raised[i] += nudge * TIE_RTOL * scale
        for chosen in (choose(theta, raised, 5.0, False, True)[1], choose_reference(theta, raised, 5.0)[1]):
            assert chosen == pytest.approx(expected, abs=0.1)


def test_nearest_local_walks_towards_the_lower_neighbour_and_stops_on_a_tie():
    theta = np.arange(-5.0, 6.0)
    total = np.array([0.0, 9, 8, 7, 6, 5, 4, 3, 3, 2, 0])  # downhill to the right from 0, then flat at 2..3
    for path in (lambda: choose(theta, total, 0.0, True, True)[0],
                 lambda: choose_reference(theta, total, 0.0, MinimumRule.NEAREST_LOCAL)[0]):
        assert path() == pytest.approx(2.5, abs=1e-9)  # stopped at 2, refined to the flat's middle


@pytest.mark.parametrize("rule", RULES)
def test_tie_side_right_takes_the_right_of_two_equal_minima_in_both_paths(rule):
    # the wells of test_a_tie_goes_to_the_heading_closer_to_the_target, target midway: the left (+10) by
    # default and for OVERTAKING (outside a network: right-hand traffic), the right (-20) for RIGHT
    theta = candidate_headings_deg(FieldConfig())
    att = _two_wells(theta, -20.0, 10.0) + 1.0
    for side, expected in ((TieSide.OVERTAKING, 10.0), (TieSide.LEFT, 10.0), (TieSide.RIGHT, -20.0)):
        cfg = FieldConfig(minimum_rule=rule, tie_side=side)
        field = field_from_attractive(att, Detections.empty(), cfg, D_MAX, TRACK_M, theta, -5.0)
        assert field.global_min_deg == pytest.approx(expected, abs=1e-9)
        assert choose_reference(theta, att, -5.0, rule, side is not TieSide.RIGHT)[1] == pytest.approx(expected,
                                                                                                     abs=1e-9)
        assert choose(theta, att, -5.0, rule is MinimumRule.NEAREST_LOCAL, side is not TieSide.RIGHT)[1] == \
            pytest.approx(expected, abs=1e-9)


@pytest.mark.parametrize("kind", list(AttractiveKind))
def test_a_dead_ahead_obstacle_is_passed_on_the_right_with_tie_side_right(kind):
    theta = candidate_headings_deg(FieldConfig())
    obs = Detections(np.array([12.0]), np.array([18.0]), np.array([0.0]))
    left = evaluate_field(kind, obs, 0.0, FieldConfig(), D_MAX, TRACK_M, theta).global_min_deg
    right = evaluate_field(kind, obs, 0.0, FieldConfig(tie_side="right"), D_MAX, TRACK_M, theta).global_min_deg
    assert left > 5.0 and right == pytest.approx(-left, abs=1e-9)  # the mirror image
