import math

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from odgpf_sumo.config import LidarConfig
from odgpf_sumo.core.geometry import Boxes
from odgpf_sumo.core.lidar import Lidar, beam_angles_deg, cluster_returns
from odgpf_sumo.core.reference import cast_rays

ANGLES = beam_angles_deg(360.0, 0.5)


def test_beam_angles():
    assert len(ANGLES) == 720 and ANGLES[0] == -180.0 and 0.0 in ANGLES
    narrow = beam_angles_deg(180.0, 1.0)
    assert len(narrow) == 181 and narrow[0] == -90.0 and narrow[-1] == 90.0


def test_ray_hits_the_near_face_and_a_ray_misses():
    box = Boxes.of(10.0, 0.0, 0.0, 2.0, 2.0)
    angles = np.array([0.0, 90.0, 5.0])
    r = cast_rays((0.0, 0.0), 0.0, angles, box, 70.0)
    # straight ahead: the near face at x = 9; sideways: nothing, so d_max; 5 deg: 9 / cos(5 deg)
    assert r == pytest.approx([9.0, 70.0, 9.0 / math.cos(math.radians(5.0))])


def test_ray_in_a_rotated_frame():
    # heading north, a box 10 m north: beam 0 (straight ahead) hits at 9 m
    r = cast_rays((0.0, 0.0), math.pi / 2, np.array([0.0, -90.0]), Boxes.of(0.0, 10.0, 0.3, 2.0, 2.0), 70.0)
    assert r[0] == pytest.approx(10.0 - 1.0 / math.cos(0.3), abs=1e-9)
    assert r[1] == 70.0


def test_box_beyond_range_and_sensor_inside_a_box():
    assert cast_rays((0.0, 0.0), 0.0, np.array([0.0]), Boxes.of(80.0, 0.0, 0.0, 2.0, 2.0), 70.0)[0] == 70.0
    assert cast_rays((0.0, 0.0), 0.0, np.array([0.0, 90.0]),
                     Boxes.of(0.0, 0.0, 0.0, 2.0, 2.0), 70.0) == pytest.approx([0.0, 0.0])


def test_cluster_of_one_box_ahead():
    box = Boxes.of(10.0, 0.0, 0.0, 2.0, 2.0)
    r = cast_rays((0.0, 0.0), 0.0, ANGLES, box, 70.0)
    obs = cluster_returns(ANGLES, r, 70.0, 0.5, 1.0, full_circle=True)
    # near face spans +-atan(1/9) = +-6.34 deg: beams -6.0 .. 6.0, 25 beams of 0.5 deg
    assert len(obs) == 1
    assert obs.distance_m[0] == pytest.approx(9.0)
    assert obs.sweep_deg[0] == pytest.approx(12.5)
    assert obs.centre_deg[0] == pytest.approx(0.0)


def test_range_jump_splits_neighbouring_returns():
    # a near box just left of the axis, a far one reaching just across it: no beam between them misses
    boxes = Boxes.of([10.0, 20.0], [1.05, -0.9], [0.0, 0.0], [2.0, 2.0], [2.0, 2.0])
    r = cast_rays((0.0, 0.0), 0.0, ANGLES, boxes, 70.0)
    i0 = int(np.flatnonzero(ANGLES == 0.0)[0])
    assert r[i0] == pytest.approx(19.0) and r[i0 + 1] == pytest.approx(9.0 / math.cos(math.radians(0.5)))
    obs = cluster_returns(ANGLES, r, 70.0, 0.5, 1.0, full_circle=True)
    assert len(obs) == 2
    near = int(np.argmin(obs.distance_m))
    assert obs.distance_m[near] == pytest.approx(9.0 / math.cos(math.radians(0.5)))
    assert obs.distance_m[1 - near] == pytest.approx(19.0)
    assert obs.centre_deg[near] > 0 > obs.centre_deg[1 - near]


def test_obstacle_behind_straddles_the_scan_seam():
    r = cast_rays((0.0, 0.0), 0.0, ANGLES, Boxes.of(-10.0, 0.0, 0.0, 2.0, 2.0), 70.0)
    obs = cluster_returns(ANGLES, r, 70.0, 0.5, 1.0, full_circle=True)
    assert len(obs) == 1
    assert abs(abs(obs.centre_deg[0]) - 180.0) < 1e-9
    assert obs.sweep_deg[0] == pytest.approx(12.5)


def test_no_returns():
    r = np.full(ANGLES.shape, 70.0)
    assert len(cluster_returns(ANGLES, r, 70.0, 0.5, 1.0, True)) == 0


def test_mount_point_moves_the_origin():
    lidar = Lidar.from_config(LidarConfig(mount_x_m=1.5))
    assert lidar.origin(0.0, 0.0, math.pi / 2) == pytest.approx((0.0, 1.5))


boxes_strategy = st.lists(
    st.tuples(st.floats(-90, 90), st.floats(-90, 90), st.floats(-math.pi, math.pi),
              st.floats(0.5, 15), st.floats(0.5, 4)),
    min_size=0, max_size=12,
)


@settings(max_examples=60, deadline=None)
@given(boxes_strategy, st.floats(-math.pi, math.pi), st.floats(5, 80))
def test_ranges_never_exceed_d_max(boxes, heading, d_max):
    b = Boxes.of(*zip(*boxes)) if boxes else Boxes.empty()
    r = cast_rays((0.0, 0.0), heading, ANGLES, b, d_max)
    assert np.all(r <= d_max) and np.all(r >= 0.0)
    obs = cluster_returns(ANGLES, r, d_max, 0.5, 1.0, True)
    assert np.all(obs.distance_m < d_max)
    assert np.all(obs.sweep_deg > 0) and obs.sweep_deg.sum() <= 360.0 + 1e-9


def test_returns_lie_on_the_near_faces_of_what_the_beams_hit():
    # a 2 m x 2 m box centred 10 m ahead of a vehicle heading north (yaw 90 deg): seen from the origin it
    # spans atan(1/9) = 6.34 deg either side, so the 0.5 deg beams from -6 to +6 deg hit its near face at
    # y = 9 m; nothing else returns
    lidar = Lidar.from_config(LidarConfig(fov_deg=360.0, resolution_deg=0.5, range_m=70.0))
    box = Boxes.of(0.0, 10.0, 0.0, 2.0, 2.0)
    points = lidar.returns_xy(0.0, 0.0, math.pi / 2, box)
    assert len(points) == 25
    assert np.allclose(points[:, 1], 9.0) and np.all(np.abs(points[:, 0]) <= 1.0)
    assert points[:, 0] == pytest.approx(9.0 * np.tan(np.radians(np.arange(-6.0, 6.5, 0.5)))[::-1])
    assert lidar.returns_xy(0.0, 0.0, 0.0, Boxes.empty()).shape == (0, 2)
