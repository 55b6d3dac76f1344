"""The start clearance over the run's first second (sim.traffic.START_HORIZON_S): a car that would pass within
START_CLEARANCE_M of the ego in it goes at the start, hand-worked on a stand-in connection, and the seed that
sent all four functions head-on into an oncoming car in the sublane model loses the car that closed its
passing side."""

from __future__ import annotations

from dataclasses import replace
from types import SimpleNamespace

import pytest

from odgpf_sumo.core.geometry import Boxes, min_outline_gap
from odgpf_sumo.sim.traffic import START_CLEARANCE_M, START_HORIZON_S
from odgpf_sumo.sumo.simulation import Simulation

EGO_LENGTH_M, EGO_WIDTH_M, CAR_LENGTH_M, CAR_WIDTH_M = 4.0, 2.0, 5.0, 1.8
LANE_GAP_M = 0.5
"""Between the ego's right side and the cars' left sides [m]."""
CAR_Y_M = -(0.5 * EGO_WIDTH_M + LANE_GAP_M + 0.5 * CAR_WIDTH_M)


class StandIn:
    """The few libsumo calls ``remove_passing`` makes, over cars given as (centre x, centre y, SUMO angle, speed)."""

    def __init__(self, cars):
        self.cars = dict(cars)
        self.constants = SimpleNamespace(REMOVE_VAPORIZED=2)
        v = SimpleNamespace()
        v.getIDList = lambda: list(self.cars)
        v.getPosition = self._front
        v.getAngle = lambda i: self.cars[i][2]
        v.getLength = lambda i: CAR_LENGTH_M
        v.getWidth = lambda i: CAR_WIDTH_M
        v.getSpeed = lambda i: self.cars[i][3]
        v.remove = lambda i, reason: self.cars.pop(i)
        self.vehicle = v

    def _front(self, i):
        x, y, angle, _ = self.cars[i]
        east = 1.0 if angle == 90.0 else -1.0  # the cars drive east (90) or west (270)
        return (x + east * 0.5 * CAR_LENGTH_M, y)


def ego_box() -> Boxes:
    return Boxes.of(0.0, 0.0, 0.0, EGO_LENGTH_M, EGO_WIDTH_M)


def test_a_car_that_would_pass_close_in_the_first_second_goes_and_one_a_second_later_stays():
    assert (START_CLEARANCE_M, START_HORIZON_S) == (2.0, 1.0)
    # the ego drives east at 5 m/s; every car is 0.5 m right of it (inside the 2 m clearance beside it)
    rear = -0.5 * EGO_LENGTH_M
    cars = {
        # overtaking at 14 m/s: 9 m/s faster; its front 8 m behind the ego's rear reaches the rear at 0.89 s
        "overtaking": (rear - 8.0 - 0.5 * CAR_LENGTH_M, CAR_Y_M, 90.0, 14.0),
        # the same 12 m behind: after 1 s its front is still 3 m behind, 3.04 m from the ego's corner
        "later": (rear - 12.0 - 0.5 * CAR_LENGTH_M, CAR_Y_M, 90.0, 14.0),
        # standing 4.5 m ahead of the ego's front: the ego comes within 0.5 m of its corner at 0.9 s
        "standing": (0.5 * EGO_LENGTH_M + 4.5 + 0.5 * CAR_LENGTH_M, CAR_Y_M, 90.0, 0.0),
        # standing 8 m ahead: 3 m ahead after 1 s (3.04 m corner to corner)
        "standing_far": (0.5 * EGO_LENGTH_M + 8.0 + 0.5 * CAR_LENGTH_M, CAR_Y_M, 90.0, 0.0),
        # oncoming at 13 m/s, 1.7 m left of the ego (outlines; the next lane): 22 m ahead, it closes 18 m/s
        "oncoming": (0.5 * EGO_LENGTH_M + 22.0 + 0.5 * CAR_LENGTH_M, 0.5 * EGO_WIDTH_M + 1.7 + 0.5 * CAR_WIDTH_M,
                     270.0, 13.0),
        # and 16 m ahead: abreast of the ego after 0.89 s, 1.7 m beside it
        "oncoming_near": (0.5 * EGO_LENGTH_M + 16.0 + 0.5 * CAR_LENGTH_M,
                          0.5 * EGO_WIDTH_M + 1.7 + 0.5 * CAR_WIDTH_M, 270.0, 13.0),
    }
    conn = StandIn(cars)
    removed = Simulation(conn).remove_passing(ego_box(), 5.0, START_HORIZON_S, 0.05, START_CLEARANCE_M, ())
    assert removed == ("oncoming_near", "overtaking", "standing")
    assert sorted(conn.cars) == ["later", "oncoming", "standing_far"]


def test_kept_vehicles_are_left_alone():
    conn = StandIn({"obstacle": (6.0, CAR_Y_M, 90.0, 0.0)})
    assert Simulation(conn).remove_passing(ego_box(), 5.0, 1.0, 0.05, 2.0, ("obstacle",)) == ()
    assert list(conn.cars) == ["obstacle"]


@pytest.mark.sumo
def test_the_car_that_closed_seed_14s_passing_side_in_the_sublane_model_goes_at_the_start(network_dir, tmp_path):
    """Seed 14 at 100 vehicles with --lateral-resolution 0.8 sent all four functions head-on into the oncoming
    t211 at 1.35 s: t198 came up on the ego's right at 14.7 m/s from 1-3 m behind, 0.5 m beside it, and closed
    the side the ego passes the obstacle on. The start clearance of the moment leaves t198; its first second
    does not."""
    from odgpf_sumo.config import load_config
    from odgpf_sumo.sim.context import RunContext
    from odgpf_sumo.sim.driver import RunSetup, warm_up_seed
    from odgpf_sumo.sim.scenario import place_scenario
    from odgpf_sumo.sim.traffic import build_demand
    from odgpf_sumo.sumo.network import read_road_network

    config = load_config(network_dir / "scenario.toml")
    config = replace(config, traffic=replace(config.traffic, vehicles=100),
                     simulation=replace(config.simulation, lateral_resolution_m=0.8))
    net_file = (network_dir / "square_crossroad.net.xml").resolve()
    placement = place_scenario(read_road_network(net_file), config.scenario, config.vehicle)
    setup = RunSetup(net_file, placement, config, build_demand(net_file, config, tmp_path / "cache"))
    sim = Simulation()
    try:
        warm_up_seed(sim, setup, 14, tmp_path / "state.xml")
        sim.reset(setup.run_args(14, "linear", tmp_path / "state.xml"))
        assert "t198" not in sim.overlapping(RunContext.of(placement, config).start_zone(), placement.obstacle_ids)
        x, y, yaw, speed = sim.poses(["t198"])[0]
        conn = sim.raw.vehicle
        ego = RunContext.of(placement, config).start_box()
        gap = min_outline_gap(float(ego.x_m[0]), float(ego.y_m[0]), float(ego.yaw_rad[0]), config.vehicle.length_m,
                              config.vehicle.width_m,
                              Boxes.of(x, y, yaw, conn.getLength("t198"), conn.getWidth("t198")))
        assert START_CLEARANCE_M < gap < START_CLEARANCE_M + 1.0 and speed > 14.0  # just outside, fast
        assert RunContext.of(placement, config).clear_start(sim) == ("t198",)
        assert "t211" in sim.vehicle_ids()  # the oncoming car passes 1.7 m beside a straight-driving ego: it stays
    finally:
        sim.close()
