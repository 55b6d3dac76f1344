"""Runs in surrounding traffic: the demand, one warm-up per seed, saved, and every function's run loaded from it.

A warm-up loads the network with the seed's demand, parks the obstacle at the
begin and lets traffic run ``warmup_s`` around it, at SUMO's default step of
1 s (``warmup_step_s``: twenty times fewer steps than the runs' 0.05 s). With
``warmup_until_traffic`` (``--warmup auto``) it then goes on step by step until
a traffic vehicle is on the ego's stretch (its edge, from its start to its goal)
or within lidar range of its start (``traffic_near``), at most until
``warmup_max_s``; the vehicles around the obstacle are read from one context
subscription, ended before the state is saved. SUMO then saves its state
(random number generators included) and the runs load it into a simulation
with the fine step. Each run reloads that state into the process's simulation,
removes the traffic vehicles in the ego's start zone and those within
``START_CLEARANCE_M`` of its box, at once or in its first ``START_HORIZON_S``,
inserts the ego and drives. Traffic's lane changes take
``config.lane_change_duration_in`` (2 s by default). A reload from a
state file gives the same run whatever the process ran before, so runs can go
to any worker in any order.

SUMO's clock runs from its begin in whole steps, and a vehicle added "now" at a
time off the grid of its step never enters (SUMO could not insert the
obstacle): the warm-up therefore begins at the demand's begin aligned down to
a multiple of ``warmup_step_s`` (``warmup_begin_s``), e.g. 57600 s for a
demand whose earliest departure is 57600.2 s with 1 s steps.
"""

from __future__ import annotations

import math
from dataclasses import replace
from pathlib import Path

from odgpf_sumo.config import Config
from odgpf_sumo.config.obstacles import Direction
from odgpf_sumo.core.geometry import Boxes
from odgpf_sumo.sim.scenario import Placement
from odgpf_sumo.sumo.simulation import OBSTACLE_ID, Nearby, Simulation
from odgpf_sumo.sumo.traffic import Demand, file_demand, random_demand

DEMAND_MARGIN_S = 30.0
"""Random trips keep departing this long after a run's longest possible end [s]."""

CACHE_DIR = "cache"
"""Random trips are cached in this folder of the results folder."""


MS = 1000
"""SUMO's clock counts milliseconds."""

START_CLEARANCE_M = 2.0
"""A traffic vehicle whose outline is this close to the ego's at its start is removed then [m], so that
the gaps measure the drive, not the placement."""

START_HORIZON_S = 1.0
"""The start clearance holds for the run's first second: a traffic vehicle that would pass within
START_CLEARANCE_M of the ego in it (both holding heading and speed) is removed at the start too, e.g. a car
overtaking from just behind in the next lane, which closed the ego's passing side (docs/batch.md) [s]."""

NEARBY_MARGIN_M = 20.0
"""The warm-up's subscription around the obstacle reaches this much beyond the ego's start and goal [m]:
SUMO measures it between front bumpers."""


def warmup_begin_s(begin_s: float, warmup_step_s: float) -> float:
    """``begin_s`` aligned down to a multiple of ``warmup_step_s`` (on SUMO's millisecond clock) [s]."""
    step_ms = max(1, round(warmup_step_s * MS))
    return (math.floor(round(begin_s * MS, 3) / step_ms) * step_ms) / MS


def build_demand(net_file: Path, config: Config, cache_dir: Path) -> Demand:
    """The traffic that config.traffic asks for (random trips are generated per seed, on first use).
    ``traffic.route_files`` may name several files (SUMO's ``-r`` loads them together)."""
    tr = config.traffic
    if tr.route_files:
        return file_demand(net_file, [Path(p) for p in tr.route_files], tr.begin_s)
    begin = max(0.0, tr.begin_s)
    longest = tr.warmup_max_s if tr.warmup_until_traffic else tr.warmup_s
    end = begin + longest + config.scenario.max_time_s + DEMAND_MARGIN_S
    demand = random_demand(net_file, tr.vehicles, begin, end, cache_dir)
    short = begin + tr.warmup_s + config.scenario.max_time_s + DEMAND_MARGIN_S  # a warm-up of its fixed part
    return replace(demand, short_end_s=short) if short < end else demand


def start_zone(placement: Placement, config: Config) -> Boxes:
    """The ego's start box, lengthened by traffic.clear_behind_m and clear_ahead_m along the path."""
    path, veh, tr = placement.path, config.vehicle, config.traffic
    shift = 0.5 * (tr.clear_ahead_m - tr.clear_behind_m)
    return Boxes.of(path.x0_m + shift * math.cos(path.heading_rad), path.y0_m + shift * math.sin(path.heading_rad),
                    path.heading_rad, veh.length_m + tr.clear_ahead_m + tr.clear_behind_m, veh.width_m)


def start_box(placement: Placement, config: Config) -> Boxes:
    """The ego's box at its start."""
    path, veh = placement.path, config.vehicle
    return Boxes.of(path.x0_m, path.y0_m, path.heading_rad, veh.length_m, veh.width_m)


def clear_start(sim: Simulation, placement: Placement, config: Config) -> tuple[str, ...]:
    """Remove the traffic vehicles whose box overlaps the ego's start zone, then those whose outline is within
    START_CLEARANCE_M of its start box, then those that would come within START_CLEARANCE_M of it in its first
    START_HORIZON_S, the ego driving straight on at its speed and each of them holding its heading and speed
    (each in sorted id order); their ids."""
    keep = placement.obstacle_ids
    removed = sim.remove_overlapping(start_zone(placement, config), keep)
    box = start_box(placement, config)
    removed += sim.remove_near(box, START_CLEARANCE_M, (*keep, *removed))
    return removed + sim.remove_passing(box, config.scenario.speed_mps, START_HORIZON_S,
                                        config.simulation.step_length_s, START_CLEARANCE_M, (*keep, *removed))


def corridor_to_obstacle(placement: Placement, config: Config) -> Boxes | None:
    """The ego's lane of travel from the front of its start box to the rear of the first obstacle of its
    direction ahead, one ego width wide, along the path (None: no such obstacle, or nothing in between)."""
    path, veh = placement.path, config.vehicle
    ahead = [ob for ob in placement.obstacles if ob.config.direction is Direction.SAME
             and ob.config.cut_in_at_s is None]
    if not ahead:
        return None
    first = min(ahead, key=lambda ob: ob.config.distance_m)
    start, end = 0.5 * veh.length_m, first.config.distance_m - 0.5 * first.length_m
    if end - start <= 0.0:
        return None
    mid = 0.5 * (start + end)
    c, s = math.cos(path.heading_rad), math.sin(path.heading_rad)
    return Boxes.of(path.x0_m + mid * c, path.y0_m + mid * s, path.heading_rad, end - start, veh.width_m)


def traffic_ahead_at_start(sim: Simulation, placement: Placement, config: Config) -> int:
    """How many traffic vehicles stand in ``corridor_to_obstacle`` as the ego appears: each is met before the
    scenario's obstacle, so the run is not quite the scenario (e.g. a queue behind a parked car on a road where
    SUMO's drivers cannot pass it) [-]."""
    corridor = corridor_to_obstacle(placement, config)
    return 0 if corridor is None else len(sim.overlapping(corridor, placement.obstacle_ids))


def nearby_radius_m(placement: Placement, config: Config) -> float:
    """The warm-up's subscription radius around the obstacle OBSTACLE_ID (the scenario's first, where it
    waits during the warm-up): it holds the ego's stretch and lidar range around its start [m]."""
    path = placement.path
    x, y = (placement.obstacles[0].x_m, placement.obstacles[0].y_m) if placement.obstacles else placement.obstacle_xy_m
    return math.hypot(x - path.x0_m, y - path.y0_m) + max(config.lidar.range_m, path.length_m) + NEARBY_MARGIN_M


def traffic_near(placement: Placement, config: Config, vehicles: tuple[Nearby, ...]) -> bool:
    """Whether a traffic vehicle (not the obstacle) is on the ego's stretch, its front on the ego's edge
    between the rear of the ego's start box and the goal, or within lidar range of the ego's start
    (SUMO's position, the front bumper)."""
    path, start = placement.path, placement.ego_start_lane_pos_m
    first, last = start - 0.5 * config.vehicle.length_m, start + path.length_m
    range_m = config.lidar.range_m
    return any(v.vehicle_id not in placement.obstacle_ids and (
        (v.edge_id == placement.edge_id and first <= v.lane_pos_m <= last)
        or math.hypot(v.x_m - path.x0_m, v.y_m - path.y0_m) <= range_m) for v in vehicles)


def warm_up(sim: Simulation, args: list[str], placement: Placement, config: Config, begin_s: float,
            state_file: Path, fixed_only: bool = False) -> float | None:
    """Start SUMO with ``args`` (beginning at ``begin_s``), park the obstacle, run the warm-up and save SUMO's
    state to ``state_file``; the warm-up's length [s]. ``fixed_only``: a warm-up that would go on after its
    fixed part (no traffic near yet) stops there and returns None, saving nothing (``args`` hold the
    demand's short trips, Demand.short_end_s: the caller warms up again on the whole demand).

    Traffic runs ``warmup_s``; with ``warmup_until_traffic`` it then goes on one step at a time while no
    traffic is near the ego (``traffic_near``), until ``warmup_max_s``. A warm-up whose traffic is near at
    ``warmup_s`` saves the same state as one of a fixed ``warmup_s``.
    """
    from odgpf_sumo.sim.episode import obstacle_spot
    from odgpf_sumo.sim.obstacles import add_obstacles, clear_late_edges, make_room

    tr = config.traffic
    sim.reset(args)
    if placement.obstacles:  # parked where they start (a moving one starts with the run; an oncoming one is
        # inserted then: sim.obstacles.waits_in_warm_up)
        added = add_obstacles(sim, placement.obstacles, config.vehicle, warm_up=True)
    else:
        sim.add_parked(OBSTACLE_ID, obstacle_spot(placement), config.vehicle)
        added = (OBSTACLE_ID,)
    sim.step()
    if placement.obstacles and make_room(sim, placement.obstacles, added):
        sim.step()  # the traffic that stood where an obstacle goes is gone: it goes in now
    sim.check_inserted(added)
    if sim.time_s < begin_s + tr.warmup_s:
        sim.step(begin_s + tr.warmup_s)
    if tr.warmup_until_traffic:
        radius, last_s = nearby_radius_m(placement, config), begin_s + tr.warmup_max_s
        sim.subscribe_nearby(OBSTACLE_ID, radius)
        while sim.time_s < last_s - 0.5 / MS and not traffic_near(placement, config, sim.nearby(OBSTACLE_ID)):
            if fixed_only:
                sim.unsubscribe_nearby(OBSTACLE_ID, radius)
                return None
            sim.step()
        sim.unsubscribe_nearby(OBSTACLE_ID, radius)
    clear_late_edges(sim, placement.obstacles)
    sim.save_state(state_file)
    return round(sim.time_s - begin_s, 3)
