"""A run of the placed scenario in the pure core, without SUMO: the calibration's simulator.

The episode's loop (sim/episode.py) with SUMO's part taken out: the parked obstacles are
boxes at their placed poses (SUMO moves nothing else on an empty road), and every step
senses, plans, integrates and records exactly as the episode does: the same Perception,
controller (TimedController included), bicycle model, Recorder and road check
(``placement.road_area``, so ``left_road`` is the episode's). Its timeseries' heading and
lateral acceleration equal a SUMO run's to about 1e-9 (tests/sim/test_core_run.py); it takes
about a fifth of the time, and needs no SUMO process, so the calibration's workers are cheap.
Only scenarios whose obstacles all stand still qualify (moving ones need SUMO's lanes).
"""

from __future__ import annotations

import math

import numpy as np

from odgpf_sumo.config import AttractiveKind, Config
from odgpf_sumo.core.bicycle import BicycleState, slip_angle_rad
from odgpf_sumo.core.boundaries import CarriagewayEdges
from odgpf_sumo.core.control import driver_for
from odgpf_sumo.core.drive import Driver
from odgpf_sumo.core.encounters import Role
from odgpf_sumo.core.geometry import Boxes
from odgpf_sumo.core.road_area import RoadCheck
from odgpf_sumo.core.sections import CoreSections
from odgpf_sumo.core.ttc import ttc_kernel
from odgpf_sumo.sim.metrics import Recorder, RunOutcome, StillTimer, run_ends, summarize, timeseries_row
from odgpf_sumo.sim.scenario import Placement


def obstacle_boxes(placement: Placement, config: Config) -> Boxes:
    """The scenario's obstacles as boxes at their placed poses; ValueError for a moving one."""
    obs = placement.obstacles
    if any(ob.moving for ob in obs):
        raise ValueError("the pure-core run holds parked obstacles only; this scenario has moving ones")
    if not obs:  # the paper's parked car on its lane centre, along the path
        x, y = placement.obstacle_xy_m
        veh = config.vehicle
        return Boxes.of(float(x), float(y), placement.path.heading_rad, veh.length_m, veh.width_m)
    return Boxes(*(np.array([getattr(ob, a) for ob in obs], dtype=float)
                   for a in ("x_m", "y_m", "yaw_rad", "length_m", "width_m")))


def core_run(placement: Placement, function, config: Config) -> tuple[np.ndarray, dict[str, object]]:
    """(timeseries rows of metrics.TIMESERIES_COLUMNS, summary row) of ``function`` on ``placement``.

    ``sumo_position_error_m`` is NaN (there is no SUMO); the traffic columns are empty. ``ttc_s`` is the
    episode's, to obstacles that stand still.
    """
    veh, scen, dt = config.vehicle, config.scenario, config.simulation.step_length_s
    path, area = placement.path, placement.road_area
    sections = CoreSections.of(config)
    driver = driver_for(function, sections, CarriagewayEdges.for_run(area, path, sections), area, path)
    perception = driver.perception
    others = obstacle_boxes(placement, config)
    state = BicycleState(path.x0_m, path.y0_m, path.heading_rad, scen.speed_mps)
    max_steps = int(math.ceil(scen.max_time_s / dt)) + 1
    rec = Recorder(max_steps)
    at_goal = collided = stopped = False
    still = StillTimer(scen.stopped_end_s, dt)
    time_to_goal, initial_min, gap_obstacle = math.nan, math.nan, math.inf
    on_road = RoadCheck(0.0, False, False)
    parked = np.zeros(len(others))  # the obstacles' speeds and lateral speeds: they are parked
    half_length, half_width, horizon_s = 0.5 * veh.length_m, 0.5 * veh.width_m, config.metrics.ttc_horizon_s
    min_ttc = math.inf
    for k in range(max_steps):
        t = round(k * dt, 9)
        min_gap, n_obstacles, chosen, target = driver.plan(k, state, path, others)
        if k == 0 and isinstance(driver, Driver):  # a user controller picks no heading: NaN
            initial_min = perception.detailed(state.x_m, state.y_m, state.yaw_rad, others, target)[2].global_min_deg
        gap_obstacle = min(gap_obstacle, min_gap)
        road = area.check(state.x_m, state.y_m, state.yaw_rad, veh.length_m, veh.width_m) if area else on_road
        collided |= min_gap <= 0.0
        beta = slip_angle_rad(state.steer_rad, veh)
        ttc = ttc_kernel(state.x_m, state.y_m, state.yaw_rad, half_length, half_width, state.speed_mps * math.cos(beta),
                         state.speed_mps * math.sin(beta), others.x_m, others.y_m, others.yaw_rad, others.length_m,
                         others.width_m, parked, parked, horizon_s)[0]
        min_ttc = min(min_ttc, ttc)
        row, s = timeseries_row(t, state, path, chosen, min_gap, n_obstacles, math.nan,
                                (road.off_road_m, road.on_forbidden_lane, road.wrong_way), ttc, beta,
                                config.metrics.lateral_acceleration)
        rec.append(row)
        stopped = still.update(state.speed_mps)
        ends, at_goal = run_ends(collided, s, path.length_m - scen.goal_tolerance_m, k, max_steps, stopped)
        if ends:
            time_to_goal = t if at_goal else math.nan
            break
        state = driver.act(state, chosen)
    reached = at_goal and abs(rec.column("path_offset_m")[-1]) <= placement.lane_width_m
    outcome = RunOutcome(reached, collided, False, time_to_goal if reached else math.nan, initial_min, dt,
                         gap_obstacle, math.inf, 0, None, at_goal, stopped,
                         Role.OBSTACLE if math.isfinite(min_ttc) else None, config.metrics.ttc_threshold_s)
    name = function.value if isinstance(function, AttractiveKind) else driver.name
    return rec.array().copy(), summarize(name, rec, outcome, veh.max_lat_acc_mps2)
