"""Reading the context subscription into boxes, with a stand-in for libsumo's result dict."""

from __future__ import annotations

import math
from types import SimpleNamespace

import numpy as np
import pytest

from odgpf_sumo.sumo.simulation import Simulation

TC = SimpleNamespace(VAR_POSITION=0x42, VAR_ANGLE=0x43, VAR_LENGTH=0x44, VAR_WIDTH=0x4D, VAR_SPEED=0x40,
                     VAR_SPEED_LAT=0x32, CMD_GET_VEHICLE_VARIABLE=0xA4)


def fake_conn(result):
    """libsumo's context results for ``result``; the ego's own subscription holds its row if present."""
    others = {vid: v for vid, v in result.items() if vid != "ego"}
    own = {k: v for k, v in result.get("ego", {}).items() if k in (TC.VAR_POSITION, TC.VAR_ANGLE, TC.VAR_LENGTH)}
    vehicle = SimpleNamespace(getContextSubscriptionResults=lambda ego_id: others,
                              getSubscriptionResults=lambda ego_id: own)
    return SimpleNamespace(constants=TC, vehicle=vehicle)


def row(x, y, angle, length, width, speed=0.0, lateral_speed=0.0):
    return {TC.VAR_POSITION: (x, y), TC.VAR_ANGLE: angle, TC.VAR_LENGTH: length, TC.VAR_WIDTH: width,
            TC.VAR_SPEED: speed, TC.VAR_SPEED_LAT: lateral_speed}


def test_front_bumper_and_navigation_angle_become_centre_and_yaw():
    result = {"a": row(10.0, 0.0, 90.0, 4.0, 2.0), "ego": row(0.0, 0.0, 0.0, 4.79, 2.16),
              "b": row(0.0, 20.0, 180.0, 5.0, 1.8)}
    boxes, ego = Simulation(fake_conn(result)).read_surroundings("ego")
    assert len(boxes) == 2
    # "a" heads east (90 navi deg): its centre is 2 m behind the front bumper
    assert (boxes.x_m[0], boxes.y_m[0], boxes.yaw_rad[0]) == pytest.approx((8.0, 0.0, 0.0))
    # "b" heads south (180 navi deg): centre 2.5 m north of its front
    assert (boxes.x_m[1], boxes.y_m[1]) == pytest.approx((0.0, 22.5))
    assert abs(boxes.yaw_rad[1]) == pytest.approx(math.pi / 2)
    assert np.array_equal(boxes.length_m, [4.0, 5.0]) and np.array_equal(boxes.width_m, [2.0, 1.8])
    # the ego heads north: centre 2.395 m south of its front
    assert ego == pytest.approx((0.0, -2.395, math.pi / 2))


def test_ego_alone_and_nothing_subscribed():
    boxes, ego = Simulation(fake_conn({"ego": row(1.0, 2.0, 90.0, 4.0, 2.0)})).read_surroundings("ego")
    assert len(boxes) == 0 and ego == pytest.approx((-1.0, 2.0, 0.0))
    boxes, ego = Simulation(fake_conn({})).read_surroundings("ego")
    assert len(boxes) == 0 and ego is None


def test_speeds_become_velocity_vectors():
    # "a" heads east at 10 m/s, drifting left (north) at 1 m/s; "b" heads north (navi 0) at 4 m/s
    result = {"a": row(10.0, 0.0, 90.0, 4.0, 2.0, 10.0, 1.0), "ego": row(0.0, 0.0, 0.0, 4.79, 2.16),
              "b": row(0.0, 20.0, 0.0, 5.0, 1.8, 4.0)}
    found = Simulation(fake_conn(result)).surroundings("ego")
    assert found.ids == ("a", "b")
    assert np.array_equal(found.speed_mps, [10.0, 4.0]) and np.array_equal(found.lateral_speed_mps, [1.0, 0.0])
    vx, vy = found.velocities_xy()
    assert vx == pytest.approx([10.0, 0.0], abs=1e-12) and vy == pytest.approx([1.0, 4.0])
