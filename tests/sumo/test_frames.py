import math

import numpy as np
import pytest

from odgpf_sumo.sumo import frames


@pytest.mark.parametrize("navi, yaw", [(0.0, math.pi / 2), (90.0, 0.0), (180.0, -math.pi / 2), (270.0, math.pi)])
def test_navigation_degrees_to_yaw(navi, yaw):
    # north is +y (yaw 90 deg), east is +x (yaw 0); SUMO turns clockwise
    assert frames.navi_deg_to_yaw_rad(navi) == pytest.approx(yaw)
    assert frames.yaw_rad_to_navi_deg(yaw) == pytest.approx(navi % 360.0)


def test_front_bumper_and_centre():
    # a 4 m car heading north with its front bumper at (10, 20) has its centre at (10, 18)
    cx, cy, yaw = frames.sumo_to_pose(10.0, 20.0, 0.0, 4.0)
    assert (cx, cy) == pytest.approx((10.0, 18.0))
    fx, fy, angle = frames.pose_to_sumo(cx, cy, yaw, 4.0)
    assert (fx, fy, angle) == pytest.approx((10.0, 20.0, 0.0))


def test_round_trip_on_arrays():
    rng = np.random.default_rng(1)
    x, y = rng.uniform(-100, 100, 50), rng.uniform(-100, 100, 50)
    angle, length = rng.uniform(0, 360, 50), rng.uniform(2, 15, 50)
    back = frames.pose_to_sumo(*frames.sumo_to_pose(x, y, angle, length), length)
    assert np.allclose(back[0], x) and np.allclose(back[1], y)
    assert np.allclose((back[2] - angle + 180) % 360 - 180, 0.0, atol=1e-9)


def test_rows_kernel_equals_the_array_functions():
    rng = np.random.default_rng(2)
    rows = np.column_stack([rng.uniform(-500, 500, 40), rng.uniform(-500, 500, 40), rng.uniform(0, 360, 40),
                            rng.uniform(2, 15, 40), rng.uniform(1, 3, 40)])
    rows[0, 2], rows[1, 2] = 0.0, 270.0  # north, and due west (yaw pi, the edge of (-pi, pi])
    out = frames.sumo_rows_to_boxes(rows)
    cx, cy, yaw = frames.sumo_to_pose(rows[:, 0], rows[:, 1], rows[:, 2], rows[:, 3])
    np.testing.assert_allclose(out[0], cx, rtol=0, atol=1e-9)
    np.testing.assert_allclose(out[1], cy, rtol=0, atol=1e-9)
    np.testing.assert_allclose(out[2], yaw, rtol=0, atol=1e-12)
    assert out[2, 1] == pytest.approx(math.pi)
    assert np.array_equal(out[3:], rows[:, 3:].T)
    assert frames.sumo_rows_to_boxes(np.zeros((0, 5))).shape == (5, 0)


def test_scalar_pose_to_sumo_equals_the_array_function():
    for yaw in (-3.0, -math.pi / 2, 0.0, 0.3, math.pi / 2, math.pi, 7.0):
        fast = frames.pose_to_sumo_scalar(12.5, -3.25, yaw, 4.79)
        ref = frames.pose_to_sumo(12.5, -3.25, yaw, 4.79)
        assert fast == pytest.approx(tuple(float(v) for v in ref), abs=1e-12)
        assert all(isinstance(v, float) for v in fast)
