"""One run in SUMO: the vehicles placed (``place_vehicles``, ``place_ego``) and the ego driven through SUMO's
world by the one step loop (``episode_rollout``, ``run_episode``: sim/rollout.py over sim/sumo_world.py)."""

from __future__ import annotations

from odgpf_sumo.config import AttractiveKind, Config
from odgpf_sumo.core.bicycle import BicycleState
from odgpf_sumo.core.boundaries import CarriagewayEdges
from odgpf_sumo.core.control import UserController, driver_for
from odgpf_sumo.core.functions import AttractiveFunction
from odgpf_sumo.core.sections import CoreSections
from odgpf_sumo.sim.obstacles import add_obstacles, set_laterals
from odgpf_sumo.sim.rollout import EpisodeResult, Rollout, course_of
from odgpf_sumo.sim.scenario import Placement
from odgpf_sumo.sim.sumo_world import SumoWorld
from odgpf_sumo.sumo.simulation import EGO_ID, LaneSpot, Simulation

CONTEXT_MARGIN_M = 20.0
"""The context subscription reaches this much beyond d_max [m]: SUMO measures it
between front bumpers, the lidar from its mount point to the nearest outline."""


def place_vehicles(sim: Simulation, placement: Placement, config: Config) -> BicycleState:
    """Add the obstacles and the ego, put the ego on its start pose; return that pose."""
    add_obstacles(sim, placement.obstacles, config.vehicle)
    return place_ego(sim, placement, config)


def place_ego(sim: Simulation, placement: Placement, config: Config) -> BicycleState:
    """Add the ego at its start pose beside an obstacle already added; return that pose.

    ``moveToXY`` before the first step inserts the ego exactly there, whatever
    traffic is near. Two SUMO steps pass: one inserts it, one shows it where
    ``moveToXY`` put it with its subscription in place.
    """
    path, veh = placement.path, config.vehicle
    state = BicycleState(path.x0_m, path.y0_m, path.heading_rad, config.scenario.speed_mps)
    sim.add_ego(placement.ego_route, LaneSpot(placement.edge_id, placement.lane_index,
                                              placement.ego_start_lane_pos_m), veh)
    sim.move(EGO_ID, state.x_m, state.y_m, state.yaw_rad, veh.length_m)
    sim.step()
    sim.check_inserted((*placement.obstacle_ids, EGO_ID))
    set_laterals(sim, placement.obstacles, placement.obstacle_ids)
    sim.subscribe_surroundings(EGO_ID, config.lidar.range_m + CONTEXT_MARGIN_M)
    sim.move(EGO_ID, state.x_m, state.y_m, state.yaw_rad, veh.length_m)
    sim.step()
    return state


def episode_rollout(sim: Simulation, placement: Placement,
                    function: AttractiveKind | AttractiveFunction | UserController, config: Config,
                    trajectories: bool = True, start: BicycleState | None = None) -> Rollout:
    """The ``Rollout`` (sim/rollout.py) of ``function`` (an ``AttractiveKind``, a user function or a
    ``core.control.UserController``) in ``sim``, in which ``place_vehicles`` (or ``place_ego``) has just run and
    returned ``start``: SUMO's world, the driver ``driver_for`` builds, the placement's course."""
    area, path = placement.road_area, placement.path
    sections = CoreSections.of(config)
    driver = driver_for(function, sections, CarriagewayEdges.for_run(area, path, sections), area, path)
    return Rollout(SumoWorld(sim, placement, config.vehicle), driver, course_of(placement), config, trajectories,
                   start)


def run_episode(sim: Simulation, placement: Placement, function: AttractiveKind | AttractiveFunction | UserController,
                config: Config, state: BicycleState, trajectories: bool = True) -> EpisodeResult:
    """Drive the ego from ``state`` under ``function`` (as ``episode_rollout``) until it reaches the goal, collides
    or runs out of time.

    ``sim`` holds a simulation in which ``place_vehicles`` (or ``place_ego``) has just run.
    ``trajectories``: also build every vehicle's trajectory (sim.trajectories).
    """
    return episode_rollout(sim, placement, function, config, trajectories, state).run()
