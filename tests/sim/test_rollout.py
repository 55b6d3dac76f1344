"""The one step loop stepped from outside (sim/rollout.py), in SUMO: ``step()`` is run_scenario's run, driving with
``step(driver_command())`` is the same run, and an overriding command moves the ego as the bicycle model says."""

from __future__ import annotations

import math

import numpy as np
import pytest

from odgpf_sumo.config import AttractiveKind, load_config
from odgpf_sumo.core.bicycle import Command
from odgpf_sumo.core.control import Observation
from odgpf_sumo.sim import rollout as rollout_module
from odgpf_sumo.sim.driver import RunSetup, prepare_run, run_functions
from odgpf_sumo.sim.metrics import TIMESERIES_COLUMNS, EndReason
from odgpf_sumo.sim.scenario import place_scenario
from odgpf_sumo.sumo.network import find_network, read_road_network
from odgpf_sumo.sumo.simulation import Simulation

pytestmark = pytest.mark.sumo

SPEED = TIMESERIES_COLUMNS.index("speed_mps")


@pytest.fixture(scope="module")
def setup(network_dir):
    cfg = load_config(network_dir / "scenario.toml")
    net_file = find_network(network_dir)
    return RunSetup(net_file, place_scenario(read_road_network(net_file), cfg.scenario, cfg.vehicle), cfg)


@pytest.fixture(scope="module")
def sim():
    s = Simulation()
    yield s
    s.close()


@pytest.fixture(scope="module")
def reference(setup):
    """run_scenario's run of linear (run_functions, its own simulation)."""
    return run_functions(setup, [AttractiveKind.LINEAR])[0].result


def test_stepping_with_none_is_the_run_and_builds_no_observation(setup, sim, reference, monkeypatch):
    built = []
    monkeypatch.setattr(rollout_module, "Observation", lambda *a: built.append(a))
    rollout = prepare_run(sim, setup, setup.config.simulation.seed, AttractiveKind.LINEAR).rollout
    view = rollout.reset()
    assert (view.k, view.t_s, view.done) == (0, 0.0, False)
    while not rollout.done:
        view = rollout.step()
    result = rollout.finish()
    assert built == []  # the ODG-PF path builds no Observation
    assert view.end_reason is EndReason.GOAL and rollout.end_reason is EndReason.GOAL
    assert np.array_equal(result.timeseries, reference.timeseries)  # bit for bit
    assert result.summary == reference.summary
    assert view.row == tuple(reference.timeseries[-1])


def test_stepping_with_the_driver_command_is_the_same_run(setup, sim, reference):
    rollout = prepare_run(sim, setup, setup.config.simulation.seed, AttractiveKind.LINEAR).rollout
    rollout.reset()
    while not rollout.done:
        first = rollout.driver_command()
        assert rollout.driver_command() is first  # computed once per step
        rollout.step(first)
    series = rollout.finish().timeseries
    assert series.shape == reference.timeseries.shape
    assert np.allclose(series, reference.timeseries, rtol=0.0, atol=1e-9, equal_nan=True)


def test_an_overriding_command_brakes_as_the_bicycle_model_says(setup, sim):
    veh, dt = setup.config.vehicle, setup.config.simulation.step_length_s
    rollout = prepare_run(sim, setup, setup.config.simulation.seed, AttractiveKind.LINEAR).rollout
    v0 = rollout.reset().state.speed_mps
    assert v0 == setup.config.scenario.speed_mps == 5.0
    view = rollout.step(Command(0.0, -1e9))  # full braking, clipped to max_decel_mps2
    assert view.state.speed_mps == pytest.approx(max(0.0, v0 - veh.max_decel_mps2 * dt), abs=1e-12)
    assert view.row[SPEED] == view.state.speed_mps
    while not rollout.done and rollout.k < 200:
        rollout.step(Command(0.0, -1e9))
    # 5 m/s at max_decel: standing after ceil(5 / (max_decel dt)) steps, then still for stopped_end_s
    assert rollout.state.speed_mps == 0.0
    assert rollout.done and rollout.end_reason is EndReason.STOPPED
    stop_k = math.ceil(v0 / (veh.max_decel_mps2 * dt) - 1e-9)
    still = math.ceil(setup.config.scenario.stopped_end_s / dt - 1e-9)
    assert rollout.k == stop_k + still - 1
    summary = rollout.finish().summary
    assert summary.end_reason == "stopped" and not summary.reached_goal


def test_the_observation_is_a_user_controllers(setup, sim):
    rollout = prepare_run(sim, setup, setup.config.simulation.seed, AttractiveKind.LINEAR).rollout
    rollout.reset()
    ob = rollout.observation()
    assert isinstance(ob, Observation)
    lidar = setup.config.lidar
    assert len(ob.ranges_m) == len(ob.beam_angles_deg) > 0
    # the parked obstacle 20 m ahead: the beam straight ahead hits its rear, 20 - 4.79/2 m from the centre,
    # less the lidar's mount ahead of the centre
    ahead = int(np.argmin(np.abs(ob.beam_angles_deg)))
    assert ob.ranges_m[ahead] == pytest.approx(20.0 - 0.5 * setup.config.vehicle.length_m - lidar.mount_x_m,
                                               abs=0.05)
    assert ob.min_gap_m == rollout.plan.min_gap_m
    assert ob.edges is not None  # the road is known: the carriageway's edges, as a user controller gets them
