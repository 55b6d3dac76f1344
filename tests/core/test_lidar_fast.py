"""The fast lidar (angular-interval caster, clustering on the returns only) against the reference.

Tolerance: ranges within RANGE_TOL_M of ``cast_rays_reference`` on every beam, and
obstacles (d_k, phi_k, theta_k) within RANGE_TOL_M / ANGLE_TOL_DEG of
``cluster_returns_reference``, in the same order. (Both use the same slab
arithmetic, so in practice they agree exactly; the tolerance is what we promise.)
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from odgpf_sumo.core.geometry import Boxes
from odgpf_sumo.core.lidar import BeamTable, Lidar, beam_angles_deg, cast_rays_table, cluster_returns
from odgpf_sumo.core.reference import cast_rays, cast_rays_reference, cluster_returns_reference

RANGE_TOL_M = 1e-9
ANGLE_TOL_DEG = 1e-9
D_MAX = 70.0


def random_boxes(rng: np.random.Generator, n: int, spread_m: float) -> Boxes:
    return Boxes.of(rng.uniform(-spread_m, spread_m, n), rng.uniform(-spread_m, spread_m, n),
                    rng.uniform(-math.pi, math.pi, n), rng.uniform(0.5, 12.0, n), rng.uniform(0.5, 3.0, n))


def assert_same_obstacles(fast, ref) -> None:
    assert len(fast) == len(ref)
    np.testing.assert_allclose(fast.distance_m, ref.distance_m, rtol=0, atol=RANGE_TOL_M)
    np.testing.assert_allclose(fast.sweep_deg, ref.sweep_deg, rtol=0, atol=ANGLE_TOL_DEG)
    np.testing.assert_allclose(fast.centre_deg, ref.centre_deg, rtol=0, atol=ANGLE_TOL_DEG)


@pytest.mark.parametrize("fov_deg,res_deg", [(360.0, 0.5), (360.0, 0.7), (359.0, 1.0), (270.0, 0.25), (90.0, 2.0)])
def test_ranges_and_clusters_match_reference_on_random_scenes(fov_deg, res_deg):
    rng = np.random.default_rng(12345)
    angles = beam_angles_deg(fov_deg, res_deg)
    full = fov_deg >= 360.0
    for _ in range(150):
        boxes = random_boxes(rng, int(rng.integers(0, 40)), float(rng.choice([4.0, 15.0, 90.0])))
        origin = rng.uniform(-3.0, 3.0, 2)
        heading = float(rng.uniform(-math.pi, math.pi))
        fast = cast_rays(origin, heading, angles, boxes, D_MAX)
        ref = cast_rays_reference(origin, heading, angles, boxes, D_MAX)
        np.testing.assert_allclose(fast, ref, rtol=0, atol=RANGE_TOL_M)
        for gap in (1.0, 0.2):
            assert_same_obstacles(cluster_returns(angles, ref, D_MAX, res_deg, gap, full),
                                  cluster_returns_reference(angles, ref, D_MAX, res_deg, gap, full))


def test_precomputed_beam_table_matches_reference():
    rng = np.random.default_rng(99)
    for fov_deg, res_deg in ((360.0, 0.5), (300.0, 1.0)):
        beams = BeamTable.of(beam_angles_deg(fov_deg, res_deg))
        for _ in range(100):
            boxes = random_boxes(rng, int(rng.integers(1, 15)), float(rng.choice([4.0, 15.0, 90.0])))
            origin = rng.uniform(-3.0, 3.0, 2)
            heading = float(rng.uniform(-math.pi, math.pi))
            np.testing.assert_allclose(
                cast_rays_table(origin, heading, beams, boxes, D_MAX),
                cast_rays_reference(origin, heading, beams.angles_deg, boxes, D_MAX), rtol=0, atol=RANGE_TOL_M)


@settings(max_examples=60, deadline=None, derandomize=True)
@given(x=st.floats(-80, 80), y=st.floats(-80, 80), yaw=st.floats(-4, 4), length=st.floats(0.3, 15),
       width=st.floats(0.3, 4), heading=st.floats(-4, 4))
def test_one_box_anywhere_matches_reference_and_never_exceeds_range(x, y, yaw, length, width, heading):
    angles = beam_angles_deg(360.0, 0.5)
    boxes = Boxes.of(x, y, yaw, length, width)
    fast = cast_rays((0.0, 0.0), heading, angles, boxes, D_MAX)
    np.testing.assert_allclose(fast, cast_rays_reference((0.0, 0.0), heading, angles, boxes, D_MAX),
                               rtol=0, atol=RANGE_TOL_M)
    assert fast.max() <= D_MAX and fast.min() >= 0.0


def test_box_straddling_the_back_is_one_obstacle_worked_by_hand():
    # a 2 m x 4 m box centred 10 m behind: its near face at x = -9 spans y in [-2, 2],
    # i.e. 180 +- atan(2/9) = 180 +- 12.53 deg: beams 167.5 ... 192.5 (51 beams of 0.5 deg)
    lidar = Lidar(360.0, 0.5, D_MAX, 0.0, 0.0, 1.0, beam_angles_deg(360.0, 0.5))
    boxes = Boxes.of(-10.0, 0.0, 0.0, 2.0, 4.0)
    ranges = lidar.ranges(0.0, 0.0, 0.0, boxes)
    assert ranges[0] == pytest.approx(9.0)  # the beam at -180 deg
    assert np.count_nonzero(ranges < D_MAX) == 51
    obstacles = lidar.obstacles(ranges)
    assert len(obstacles) == 1
    assert obstacles.distance_m[0] == pytest.approx(9.0)
    assert obstacles.sweep_deg[0] == pytest.approx(25.5)
    assert abs(obstacles.centre_deg[0]) == pytest.approx(180.0)


def test_wrapped_obstacle_with_a_jump_in_the_leading_run_keeps_the_reference_order():
    # behind: a near box across the +-180 boundary, a far box just left of it (beams after -180),
    # and one more obstacle ahead; the far box's range jump splits the leading run
    angles = beam_angles_deg(360.0, 0.5)
    boxes = Boxes.of([-8.0, -30.0, 20.0, -8.5], [0.0, -6.0, 3.0, 1.6], [0.0, 0.0, 0.3, 0.0],
                     [2.0, 3.0, 4.79, 2.0], [3.0, 8.0, 2.16, 0.6])
    ranges = cast_rays((0.0, 0.0), 0.0, angles, boxes, D_MAX)
    np.testing.assert_allclose(ranges, cast_rays_reference((0.0, 0.0), 0.0, angles, boxes, D_MAX),
                               rtol=0, atol=RANGE_TOL_M)
    fast = cluster_returns(angles, ranges, D_MAX, 0.5, 1.0, True)
    assert len(fast) >= 3
    assert_same_obstacles(fast, cluster_returns_reference(angles, ranges, D_MAX, 0.5, 1.0, True))


def test_sensor_inside_a_box_reads_zero_everywhere():
    angles = beam_angles_deg(360.0, 0.5)
    boxes = Boxes.of([0.5, 30.0], [0.2, 0.0], [0.4, 0.0], [4.79, 4.79], [2.16, 2.16])
    assert np.all(cast_rays((0.0, 0.0), 0.0, angles, boxes, D_MAX) == 0.0)


def test_box_outside_a_narrow_field_of_view_is_not_seen():
    angles = beam_angles_deg(90.0, 1.0)
    boxes = Boxes.of(-20.0, 0.0, 0.0, 4.79, 2.16)  # behind
    assert np.all(cast_rays((0.0, 0.0), 0.0, angles, boxes, D_MAX) == D_MAX)
    ahead = Boxes.of(20.0, 0.0, 0.0, 4.79, 2.16)
    assert cast_rays((0.0, 0.0), 0.0, angles, ahead, D_MAX)[45] == pytest.approx(20.0 - 4.79 / 2)


def test_boxes_beyond_range_and_empty_scene_give_the_range():
    angles = beam_angles_deg(360.0, 1.0)
    far = Boxes.of([100.0, 0.0], [0.0, -95.0], [0.0, 1.0], [4.79, 4.79], [2.16, 2.16])
    assert np.all(cast_rays((0.0, 0.0), 0.0, angles, far, D_MAX) == D_MAX)
    assert np.all(cast_rays((0.0, 0.0), 0.0, angles, Boxes.empty(), D_MAX) == D_MAX)
    assert len(cluster_returns(angles, np.full(angles.shape, D_MAX), D_MAX, 1.0, 1.0, True)) == 0


def test_beam_table_rejects_unsorted_or_out_of_range_angles():
    with pytest.raises(ValueError):
        BeamTable.of(np.array([0.0, -1.0]))
    with pytest.raises(ValueError):
        BeamTable.of(np.array([-190.0, 0.0]))


def test_cast_rays_takes_beams_in_any_order_and_wraps_them():
    boxes = Boxes.of([10.0, -10.0], [0.0, 0.0], [0.0, 0.0], [2.0, 2.0], [2.0, 2.0])
    ranges = cast_rays((0.0, 0.0), 0.0, np.array([5.0, 183.0, 0.0, -177.0, 180.0]), boxes, D_MAX)
    assert ranges[2] == pytest.approx(9.0) and ranges[4] == pytest.approx(9.0)
    assert ranges[0] == pytest.approx(9.0 / math.cos(math.radians(5.0)))
    assert ranges[1] == pytest.approx(ranges[3]) == pytest.approx(9.0 / math.cos(math.radians(3.0)))
