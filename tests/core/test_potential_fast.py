"""The fast field (exp instead of power, negligible obstacles skipped) against the literal Eqs. 6-12.

Tolerance: attractive values within ATT_RTOL relative, repulsive values within
REP_ATOL absolute (NEGLIGIBLE_REPULSION per skipped obstacle, plus rounding), and
the chosen heading within HEADING_TOL_DEG of the heading the reference field gives.
"""

from __future__ import annotations

import numpy as np
import pytest

from odgpf_sumo.config import AttractiveKind, FieldConfig, MinimumRule, WidthMargin
from odgpf_sumo.core.lidar import Detections
from odgpf_sumo.core.minimum import _refine  # the private helper under test
from odgpf_sumo.core.potential import (
    BUILTIN_ATTRACTIVE,
    NEGLIGIBLE_REPULSION,
    attractive,
    builtin,
    builtin_attractive,
    candidate_headings_deg,
    evaluate_field,
    repulsive,
)
from odgpf_sumo.core.reference import attractive_reference, choose_reference, repulsive_reference

ATT_RTOL = 1e-12
REP_ATOL = 1e-9
HEADING_TOL_DEG = 1e-6
D_MAX, TRACK_M = 70.0, 2.027
FULL = WidthMargin.FULL_TRACK


def random_obstacles(rng, k):
    return Detections(rng.uniform(0.5, D_MAX, k), rng.uniform(0.5, 40.0, k), rng.uniform(-180.0, 180.0, k))


@pytest.mark.parametrize("kind", list(AttractiveKind))
def test_attractive_matches_literal_equations(kind):
    cfg = FieldConfig()
    delta = np.linspace(-180.0, 180.0, 3601)
    np.testing.assert_allclose(attractive(kind, delta, cfg), attractive_reference(kind, delta, cfg), rtol=ATT_RTOL)


def test_attractive_values_worked_by_hand():
    cfg = FieldConfig()
    assert attractive(AttractiveKind.LINEAR, np.array([-10.0]), cfg)[0] == pytest.approx(18.0)
    assert attractive(AttractiveKind.EXPONENTIAL, np.array([10.0]), cfg)[0] == pytest.approx(1.08 ** 10)
    assert attractive(AttractiveKind.MODIFIED, np.array([10.0]), cfg)[0] == pytest.approx(8.0 + 1.07 ** 10)


def test_repulsive_matches_full_sum_on_random_obstacles():
    rng = np.random.default_rng(3)
    theta = candidate_headings_deg(FieldConfig())
    skipped_any = False
    for _ in range(200):
        obs = random_obstacles(rng, int(rng.integers(0, 25)))
        fast = repulsive(theta, obs, D_MAX, TRACK_M, FULL)
        ref = repulsive_reference(theta, obs, D_MAX, TRACK_M, FULL)
        np.testing.assert_allclose(fast, ref, rtol=0, atol=REP_ATOL)
        skipped_any |= bool(np.any(np.abs(obs.centre_deg) > 150))
    assert skipped_any
    assert NEGLIGIBLE_REPULSION * 25 < REP_ATOL


def test_obstacle_behind_is_skipped_but_one_ahead_is_not():
    theta = candidate_headings_deg(FieldConfig())
    behind = Detections(np.array([10.0]), np.array([10.0]), np.array([179.0]))
    both = Detections(np.array([10.0, 20.0]), np.array([10.0, 12.0]), np.array([179.0, 5.0]))
    ahead = Detections(np.array([20.0]), np.array([12.0]), np.array([5.0]))
    np.testing.assert_allclose(repulsive(theta, both, D_MAX, TRACK_M, FULL),
                               repulsive(theta, ahead, D_MAX, TRACK_M, FULL), rtol=0, atol=REP_ATOL)
    # height (d_max - d) exp(1/2) at the centre
    i = int(np.argmin(np.abs(theta - 5.0)))
    assert repulsive(theta, ahead, D_MAX, TRACK_M, FULL)[i] == pytest.approx(50.0 * np.exp(0.5))
    assert repulsive(theta, behind, D_MAX, TRACK_M, FULL).max() < 1e-6


@pytest.mark.parametrize("rule", list(MinimumRule))
def test_chosen_heading_matches_reference_field(rule):
    rng = np.random.default_rng(11)
    cfg = FieldConfig(minimum_rule=rule)
    theta = candidate_headings_deg(cfg)
    for _ in range(100):
        obs = random_obstacles(rng, int(rng.integers(0, 8)))
        target = float(rng.uniform(-30, 30))
        for kind in AttractiveKind:
            field = evaluate_field(kind, obs, target, cfg, D_MAX, TRACK_M, theta)
            total = attractive_reference(kind, theta - target, cfg) + repulsive_reference(
                theta, obs, D_MAX, TRACK_M, cfg.width_margin)
            chosen, global_min = choose_reference(theta, total, target, rule)
            assert field.global_min_deg == pytest.approx(global_min, abs=HEADING_TOL_DEG)
            assert field.chosen_deg == pytest.approx(chosen, abs=HEADING_TOL_DEG)
            # random scenes never tie: the global minimum is the grid's lowest heading, refined
            assert global_min == pytest.approx(_refine(theta, total, int(np.argmin(total))), abs=HEADING_TOL_DEG)
            np.testing.assert_allclose(field.total, total, rtol=1e-12, atol=REP_ATOL)


def test_uneven_and_unordered_grids_take_the_exact_path():
    # the multiplicative stepping needs a uniform ascending grid; any other grid gets exp at every heading
    from odgpf_sumo.core.potential import uniform_step

    rng = np.random.default_rng(5)
    uniform = candidate_headings_deg(FieldConfig())
    assert uniform_step(uniform) == pytest.approx(0.1)
    uneven = np.sort(rng.uniform(-60.0, 60.0, 900))
    shuffled = rng.permutation(uniform)
    assert uniform_step(uneven) == 0.0 and uniform_step(shuffled) == 0.0
    obs = random_obstacles(rng, 6)
    for theta in (uneven, shuffled):
        np.testing.assert_allclose(repulsive(theta, obs, D_MAX, TRACK_M, FULL),
                                   repulsive_reference(theta, obs, D_MAX, TRACK_M, FULL), rtol=0, atol=REP_ATOL)
        for kind in AttractiveKind:
            np.testing.assert_allclose(attractive(kind, theta - 7.3, FieldConfig()),
                                       attractive_reference(kind, theta - 7.3, FieldConfig()), rtol=ATT_RTOL)


def test_stepped_exponentials_stay_within_tolerance_on_narrow_and_wide_gaussians():
    theta = candidate_headings_deg(FieldConfig())
    # sigma from about 1.7 deg (a thin far obstacle) to about 80 deg (a wide near one)
    obs = Detections(np.array([69.9, 0.6, 35.0]), np.array([0.5, 150.0, 10.0]), np.array([-33.3, 12.345, 59.95]))
    fast = repulsive(theta, obs, D_MAX, TRACK_M, FULL)
    np.testing.assert_allclose(fast, repulsive_reference(theta, obs, D_MAX, TRACK_M, FULL), rtol=0,
                               atol=REP_ATOL)
    wide = FieldConfig(window_deg=180.0, resolution_deg=0.05)  # 7201 headings, 225 anchors
    theta = candidate_headings_deg(wide)
    for kind in (AttractiveKind.EXPONENTIAL, AttractiveKind.MODIFIED):
        np.testing.assert_allclose(attractive(kind, theta - 0.123, wide),
                                   attractive_reference(kind, theta - 0.123, wide),
                                   rtol=ATT_RTOL)


def test_every_builtin_has_a_kernel_and_its_constants():
    cfg = FieldConfig()
    assert set(BUILTIN_ATTRACTIVE) == set(AttractiveKind)
    assert builtin(AttractiveKind.LINEAR).constants(cfg) == (cfg.gamma_linear, 0.0)
    a, b = builtin(AttractiveKind.MODIFIED).constants(cfg)
    assert a == cfg.gamma_modified_linear and b == pytest.approx(np.log(cfg.gamma_modified_exponential))
    with pytest.raises(ValueError):
        builtin("linear")  # type: ignore[arg-type]


@pytest.mark.parametrize("kind", list(AttractiveKind))
def test_builtin_kernel_on_headings_about_a_target_matches_the_literal_equations(kind):
    cfg = FieldConfig()
    theta = candidate_headings_deg(cfg)
    for target in (-37.25, 0.0, 12.3):
        np.testing.assert_allclose(builtin_attractive(kind, cfg, theta, target),
                                   attractive_reference(kind, theta - target, cfg), rtol=ATT_RTOL)
    # by hand: |theta - target| = 10 deg at theta = 0 for target -10
    i = int(np.argmin(np.abs(theta)))
    expected = {AttractiveKind.LINEAR: 18.0, AttractiveKind.PARABOLA: 3.0, AttractiveKind.EXPONENTIAL: 1.08 ** 10,
                AttractiveKind.MODIFIED: 8.0 + 1.07 ** 10}[kind]
    assert builtin_attractive(kind, cfg, theta, -10.0)[i] == pytest.approx(expected, rel=1e-12)


@pytest.mark.parametrize("rule", list(MinimumRule))
def test_the_one_field_kernel_matches_the_reference_for_builtin_user_and_extra_pieces(rule):
    # built-in values and a user's (any array) take the same path; ``extra`` (e.g. the road boundaries) adds
    # to the repulsive field before the choice
    from odgpf_sumo.core.potential import field_from_attractive
    from odgpf_sumo.core.reference import field_reference

    rng = np.random.default_rng(17)
    cfg = FieldConfig(minimum_rule=rule)
    theta = candidate_headings_deg(cfg)
    for trial in range(60):
        obs = random_obstacles(rng, int(rng.integers(0, 8)))
        target = float(rng.uniform(-30, 30))
        user = 0.3 * np.abs(theta - target) ** 1.5
        extra = None if trial % 2 else np.where(theta > rng.uniform(-40, 40), rng.uniform(0, 90), 0.0)
        for att in (attractive_reference(AttractiveKind.MODIFIED, theta - target, cfg), user):
            field = field_from_attractive(att, obs, cfg, D_MAX, TRACK_M, theta, target, extra)
            total, chosen, global_min = field_reference(att, obs, theta, target, cfg, D_MAX, TRACK_M, extra)
            np.testing.assert_allclose(field.total, total, rtol=1e-12, atol=REP_ATOL)
            assert field.chosen_deg == pytest.approx(chosen, abs=HEADING_TOL_DEG)
            assert field.global_min_deg == pytest.approx(global_min, abs=HEADING_TOL_DEG)
    # by hand: no obstacle, a linear pull to 4 deg and a wall of 1000 above 2 deg: the minimum moves to 2 deg
    wall = np.where(theta > 2.0 + 1e-9, 1000.0, 0.0)
    field = field_from_attractive(1.8 * np.abs(theta - 4.0), Detections.empty(), cfg, D_MAX, TRACK_M, theta, 4.0, wall)
    assert field.global_min_deg == pytest.approx(2.0, abs=0.1)
    assert field.repulsive.max() == 1000.0
