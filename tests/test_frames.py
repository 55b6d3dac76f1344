import math

import numpy as np
import pytest

from odgpf_sumo import frames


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
