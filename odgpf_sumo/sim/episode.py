"""One run in SUMO: sense -> plan -> integrate -> move -> step -> record."""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from odgpf_sumo.config import AttractiveKind, Config
from odgpf_sumo.core.bicycle import BicycleState, slip_angle_rad
from odgpf_sumo.core.boundaries import CarriagewayEdges
from odgpf_sumo.core.control import driver_for
from odgpf_sumo.core.drive import Driver
from odgpf_sumo.core.encounters import ROLE_OBSTACLE, Role, contact_side, encounter_kernel, role_codes
from odgpf_sumo.core.geometry import Boxes
from odgpf_sumo.core.lidar import Obstacles
from odgpf_sumo.core.potential import Field
from odgpf_sumo.core.road_area import road_check
from odgpf_sumo.core.sections import CoreSections
from odgpf_sumo.core.ttc import ttc_kernel
from odgpf_sumo.sim.collision import classify_run
from odgpf_sumo.sim.metrics import (
    TIMESERIES_COLUMNS,
    Contact,
    Recorder,
    RunOutcome,
    StillTimer,
    run_ends,
    summarize,
    timeseries_row,
)
from odgpf_sumo.sim.obstacles import CutIns, add_obstacles, set_laterals
from odgpf_sumo.sim.scenario import Placement
from odgpf_sumo.sim.trajectories import Trajectories, TrajectoryLog
from odgpf_sumo.sumo.simulation import EGO_ID, OBSTACLE_ID, LaneSpot, Simulation

CONTEXT_MARGIN_M = 20.0
"""The context subscription reaches this much beyond d_max [m]: SUMO measures it
between front bumpers, the lidar from its mount point to the nearest outline."""


@dataclass(frozen=True)
class EpisodeResult:
    """Everything one run produced."""

    function: str
    summary: dict[str, object]
    timeseries: np.ndarray
    """Rows of metrics.TIMESERIES_COLUMNS."""
    initial_field: Field | None
    """The total field at t = 0; None for a user controller (core.control: it has no field)."""
    initial_obstacles: Obstacles
    obstacle_boxes: Boxes
    """Every other vehicle's box at t = 0."""
    mean_vehicles_in_network: float = math.nan
    """Vehicles in SUMO's network, ego and obstacle included, averaged over the run's steps [-]."""
    trajectories: Trajectories | None = None
    """Every vehicle's trajectory (trajectories.csv), or None when not asked for."""


def obstacle_spot(placement: Placement) -> LaneSpot:
    return LaneSpot(placement.edge_id, placement.lane_index, placement.obstacle_lane_pos_m)


def place_vehicles(sim: Simulation, placement: Placement, config: Config) -> BicycleState:
    """Add the obstacles and the ego, put the ego on its start pose; return that pose."""
    if placement.obstacles:
        add_obstacles(sim, placement.obstacles, config.vehicle)
    else:
        sim.add_parked(OBSTACLE_ID, obstacle_spot(placement), config.vehicle)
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


def run_episode(sim: Simulation, placement: Placement, kind: AttractiveKind, config: Config,
                state: BicycleState, trajectories: bool = True) -> EpisodeResult:
    """Drive the ego from ``state`` until it reaches the goal, collides or runs out of time.

    ``sim`` holds a simulation in which ``place_vehicles`` (or ``place_ego``) has just run.
    ``trajectories``: also build every vehicle's trajectory (sim.trajectories).
    """
    veh, scen, dt = config.vehicle, config.scenario, config.simulation.step_length_s
    reading = config.metrics.lateral_acceleration
    sections = CoreSections.of(config)
    driver = driver_for(kind, sections, CarriagewayEdges.for_run(placement.road_area, placement.path, sections),
                        placement.road_area, placement.path)
    perception = driver.perception
    path, area = placement.path, placement.road_area
    max_steps = int(math.ceil(scen.max_time_s / dt)) + 1
    rec = Recorder(max_steps)
    at_goal, collided, sumo_collided, stopped = False, False, False, False
    still = StillTimer(scen.stopped_end_s, dt)
    time_to_goal = math.nan
    initial_field = initial_obstacles = initial_boxes = None
    vehicle_count = in_range_steps = 0
    gap_obstacle = gap_traffic = math.inf
    contact = None
    min_ttc, min_ttc_role, horizon_s = math.inf, None, config.metrics.ttc_horizon_s
    on_road = (0.0, False, False)  # (off_road_m, on_forbidden_lane, wrong_way) where no road is known
    half_length, half_width, range_m = 0.5 * veh.length_m, 0.5 * veh.width_m, float(config.lidar.range_m)
    road_arrays = (area.segments, area.joints, area.junction_xy, area.junction_start) if area else None
    last_ids, roles = None, np.zeros(0, dtype=np.int64)
    obstacle_ids = frozenset(placement.obstacle_ids)
    log, cut_ins = TrajectoryLog(placement), CutIns(placement.obstacles)
    moving = log.moving_ids
    view = sim.view  # sumo-gui's view (sumo.gui.GuiView), None with libsumo and headless TraCI
    if view is not None:
        view.begin(driver.name)
    for k in range(max_steps):
        t = round(k * dt, 9)  # no 3.5500000000000003 in the CSV
        vehicle_count += sim.vehicle_count()
        seen = sim.surroundings(EGO_ID)
        others, ids, ego_pose = seen.boxes, seen.ids, seen.ego_pose
        log.add(others, ids, sim.poses(moving) if moving else None, seen.speed_mps, seen.lateral_speed_mps)
        min_gap, n_obstacles, chosen, target = driver.plan(k, state, path, others, seen.velocities_xy)
        if k == 0:
            _, initial_obstacles, initial_field = perception.detailed(state.x_m, state.y_m, state.yaw_rad, others,
                                                                      target, seen.velocities_xy)
            initial_boxes = others
        if view is not None:
            view.show(perception.lidar.origin(state.x_m, state.y_m, state.yaw_rad), state.yaw_rad + math.radians(chosen),
                      perception.lidar.returns_xy(state.x_m, state.y_m, state.yaw_rad, others))
        if ids != last_ids:  # the same vehicles as the step before (the usual case): the same roles
            roles = role_codes(ids, obstacle_ids)
            last_ids = ids
        nearest, ttc = -1, math.inf
        beta = slip_angle_rad(state.steer_rad, veh)  # Eq. 2: the TTC's ego velocity and the recorded slip
        if ids:  # core.encounters.encounters, without its wrapper (one compiled call per step)
            ox, oy = perception.lidar.origin(state.x_m, state.y_m, state.yaw_rad)
            g_obs, g_tr, nearest, in_range = encounter_kernel(
                state.x_m, state.y_m, state.yaw_rad, half_length, half_width, others.x_m, others.y_m,
                others.yaw_rad, others.length_m, others.width_m, roles, ox, oy, range_m)
            gap_obstacle, gap_traffic = min(gap_obstacle, g_obs), min(gap_traffic, g_tr)
            in_range_steps += bool(in_range)
            # every vehicle of the context subscription, each holding its velocity and heading (core.ttc);
            # the ego's velocity is its centre's: the speed along the heading plus the slip angle
            ttc, holder = ttc_kernel(
                state.x_m, state.y_m, state.yaw_rad, half_length, half_width, state.speed_mps * math.cos(beta),
                state.speed_mps * math.sin(beta), others.x_m, others.y_m, others.yaw_rad, others.length_m,
                others.width_m, seen.speed_mps, seen.lateral_speed_mps, horizon_s)
            if ttc < min_ttc:
                min_ttc, min_ttc_role = ttc, Role.OBSTACLE if roles[holder] == ROLE_OBSTACLE else Role.TRAFFIC
        # core.road_area.RoadArea.check, without its wrapper
        off_road, forbidden, wrong_way = (road_check(*road_arrays, state.x_m, state.y_m, state.yaw_rad, half_length,
                                                     half_width) if road_arrays else on_road)
        sumo_collided |= sim.in_collision(EGO_ID)
        # our exact outline check decides; SUMO's lane-based check ignores lateral position and reports
        # rear-end "collisions" between side-by-side cars (kept as sumo_reported_collision)
        collided |= min_gap <= 0.0
        sumo_error = math.hypot(ego_pose[0] - state.x_m, ego_pose[1] - state.y_m) if ego_pose else math.nan
        row, s = timeseries_row(t, state, path, chosen, min_gap, n_obstacles, sumo_error,
                                (off_road, forbidden, wrong_way), ttc, beta, reading)
        rec.append(row)
        stopped = still.update(state.speed_mps)
        ends, at_goal = run_ends(collided, s, path.length_m - scen.goal_tolerance_m, k, max_steps, stopped)
        if ends:
            contact = _contact(state, veh, others, ids, roles, nearest) if collided else None
            if contact is not None:
                contact = replace(contact, collision=classify_run(
                    log.frames, rec.array(), TIMESERIES_COLUMNS, contact.vehicle_id, contact.role, path, veh,
                    area, placement.lane_width_m, dt))
            time_to_goal = t if at_goal else math.nan
            break
        state = driver.act(state, chosen)
        if cut_ins:
            cut_ins.step(sim, round((k + 1) * dt, 9))
        sim.move(EGO_ID, state.x_m, state.y_m, state.yaw_rad, veh.length_m)
        sim.step()
    if view is not None:
        view.end()
    # the run ends at the goal line, but it reached the goal only near the path (within one lane width)
    reached = at_goal and abs(rec.column("path_offset_m")[-1]) <= placement.lane_width_m
    if not isinstance(driver, Driver):  # a user controller: no field, no minimum
        initial_field = None
    initial_min = initial_field.global_min_deg if initial_field is not None else math.nan
    outcome = RunOutcome(reached, collided, sumo_collided, time_to_goal if reached else math.nan,
                         initial_min, dt, gap_obstacle, gap_traffic, in_range_steps, contact, at_goal, stopped,
                         min_ttc_role, config.metrics.ttc_threshold_s)
    summary = summarize(driver.name, rec, outcome, veh.max_lat_acc_mps2)
    series = rec.array().copy()
    paths = log.build(series, TIMESERIES_COLUMNS, path, veh, config.lidar) if trajectories else None
    return EpisodeResult(driver.name, summary, series, initial_field, initial_obstacles, initial_boxes,
                         vehicle_count / len(rec), paths)


def _contact(state: BicycleState, veh, others: Boxes, ids, roles, nearest: int) -> Contact | None:
    """Who the ego touched (the box with the smallest gap) and with which part of its outline."""
    if nearest < 0:
        return None
    ego = Boxes.of(state.x_m, state.y_m, state.yaw_rad, veh.length_m, veh.width_m)
    role = Role.OBSTACLE if roles[nearest] == ROLE_OBSTACLE else Role.TRAFFIC
    side = contact_side(ego, others.select(np.arange(len(others)) == nearest))
    return Contact(ids[nearest], role, side)
