
import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from odgpf_sumo.config import AttractiveKind, FieldConfig, MinimumRule, WidthMargin
from odgpf_sumo.core.geometry import Boxes
from odgpf_sumo.core.lidar import Detections, beam_angles_deg, cluster_returns
from odgpf_sumo.core.potential import SQRT_E, attractive, candidate_headings_deg, evaluate_field, repulsive
from odgpf_sumo.core.reference import cast_rays, half_width_deg

CFG = FieldConfig()
T = 2.027


@pytest.mark.parametrize("kind, angle, value", [
    (AttractiveKind.LINEAR, 10.0, 18.0),                 # 1.8 * 10
    (AttractiveKind.LINEAR, -20.0, 36.0),
    (AttractiveKind.PARABOLA, 10.0, 3.0),                # 0.03 * 10^2
    (AttractiveKind.PARABOLA, -20.0, 12.0),
    (AttractiveKind.EXPONENTIAL, 0.0, 1.0),              # 1.08^0
    (AttractiveKind.EXPONENTIAL, 10.0, 2.158925),        # 1.08^10
    (AttractiveKind.MODIFIED, 10.0, 9.967151),           # 0.8 * 10 + 1.07^10
    (AttractiveKind.MODIFIED, -60.0, 48.0 + 57.946427),  # 0.8 * 60 + 1.07^60
])
def test_attractive_functions_by_hand(kind, angle, value):
    assert attractive(kind, np.array([angle]), CFG)[0] == pytest.approx(value, rel=1e-6)


def test_the_papers_constants_meet_near_60_degrees():
    # the paper tuned the constants to match the linear value at the largest heading: all near 108 at 60 deg
    values = [attractive(k, np.array([60.0]), CFG)[0] for k in AttractiveKind]
    assert max(values) - min(values) < 7.0


def test_sigma_of_eq_10_by_hand():
    obs = Detections(np.array([10.0]), np.array([20.0]), np.array([0.0]))
    # atan((10 tan(10 deg) + 2.027) / 10) = atan(0.379027) = 20.7581 deg
    assert half_width_deg(obs, T, WidthMargin.FULL_TRACK)[0] == pytest.approx(20.7581, abs=1e-4)
    # with T/2: atan(0.277677) = 15.5188 deg
    assert half_width_deg(obs, T, WidthMargin.HALF_TRACK)[0] == pytest.approx(15.5188, abs=1e-4)


def test_gaussian_at_its_centre_and_at_sigma():
    obs = Detections(np.array([10.0]), np.array([20.0]), np.array([5.0]))
    sigma = half_width_deg(obs, T, WidthMargin.FULL_TRACK)[0]
    rep = repulsive(np.array([5.0, 5.0 + sigma, 5.0 - sigma]), obs, 70.0, T, WidthMargin.FULL_TRACK)
    # height (d_max - d_k) e^(1/2) = 60 * 1.648721 at the centre; at +-sigma it falls by e^(-1/2) to 60
    assert rep[0] == pytest.approx(60.0 * SQRT_E)
    assert rep[1:] == pytest.approx([60.0, 60.0])


def test_candidate_grid_is_symmetric_and_holds_zero():
    grid = candidate_headings_deg(CFG)
    assert grid[0] == pytest.approx(-60.0) and grid[-1] == pytest.approx(60.0) and 0.0 in grid
    assert np.allclose(grid, -grid[::-1])


def _paper_obstacles():
    angles = beam_angles_deg(360.0, 0.5)
    r = cast_rays((0.0, 0.0), 0.0, angles, Boxes.of(20.0, 0.5, 0.0, 4.79, 2.16), 70.0)
    return cluster_returns(angles, r, 70.0, 0.5, 1.0, True)


def test_minimum_rule_changes_the_linear_outcome():
    obs = _paper_obstacles()
    glob = evaluate_field(AttractiveKind.LINEAR, obs, 0.0, FieldConfig(minimum_rule=MinimumRule.GLOBAL), 70.0, T)
    local = evaluate_field(AttractiveKind.LINEAR, obs, 0.0, FieldConfig(minimum_rule=MinimumRule.NEAREST_LOCAL), 70.0,
                           T)
    # the linear kink at 0 (slope 1.8/deg) beats the repulsive slope: descending from 0 stays at 0
    assert abs(local.chosen_deg) < 0.2
    assert glob.chosen_deg == pytest.approx(glob.global_min_deg) and glob.chosen_deg < -15.0
    assert local.global_min_deg == pytest.approx(glob.global_min_deg)


def test_no_obstacle_steers_to_the_target():
    f = evaluate_field(AttractiveKind.PARABOLA, Detections.empty(), 3.05, CFG, 70.0, T)
    assert f.chosen_deg == pytest.approx(3.05, abs=1e-6)
    assert np.all(f.repulsive == 0.0)


@settings(max_examples=60, deadline=None)
@given(
    st.lists(st.tuples(st.floats(1.0, 69.0), st.floats(0.5, 60.0), st.floats(-90.0, 90.0)), min_size=0, max_size=6),
    st.sampled_from(list(AttractiveKind)),
)
def test_field_is_symmetric_under_mirroring(obstacles, kind):
    if obstacles:
        d, phi, th = (np.array(v) for v in zip(*obstacles))
    else:
        d = phi = th = np.zeros(0)
    obs, mirrored = Detections(d, phi, th), Detections(d, phi, -th)
    theta = candidate_headings_deg(CFG)
    f = evaluate_field(kind, obs, 0.0, CFG, 70.0, T, theta)
    g = evaluate_field(kind, mirrored, 0.0, CFG, 70.0, T, theta)
    assert np.allclose(f.total, g.total[::-1], rtol=1e-12, atol=1e-9)
    # a mirror-symmetric field has two mirror-image minima; the values there are equal
    assert f.total.min() == pytest.approx(g.total.min())
