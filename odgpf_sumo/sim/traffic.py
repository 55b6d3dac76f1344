"""Runs in surrounding traffic: the demand, one warm-up per seed, saved, and every function's run loaded from it.

A warm-up loads the network with the seed's demand, parks the obstacle at the
begin and lets traffic run ``warmup_s`` around it, at SUMO's default step of
1 s (``warmup_step_s``: twenty times fewer steps than the runs' 0.05 s); SUMO
then saves its state (random number generators included) and the runs load it
into a simulation with the fine step. Each run reloads that state into the
process's simulation, removes the traffic vehicles in the ego's start zone,
inserts the ego and drives. A reload from a state file gives the same run
whatever the process ran before, so runs can go to any worker in any order.

SUMO's clock runs from its begin in whole steps, and a vehicle added "now" at a
time off the grid of its step never enters (SUMO could not insert the
obstacle): the warm-up therefore begins at the demand's begin aligned down to
a multiple of ``warmup_step_s`` (``warmup_begin_s``), e.g. 57600 s for a
demand whose earliest departure is 57600.2 s with 1 s steps.
"""

from __future__ import annotations

import math
from pathlib import Path

from odgpf_sumo.config import Config
from odgpf_sumo.core.geometry import Boxes
from odgpf_sumo.sim.scenario import Placement
from odgpf_sumo.sumo.simulation import OBSTACLE_ID, Simulation
from odgpf_sumo.sumo.traffic import Demand, file_demand, random_demand

DEMAND_MARGIN_S = 30.0
"""Random trips keep departing this long after a run's longest possible end [s]."""

CACHE_DIR = "cache"
"""Random trips are cached in this folder of the results folder."""


MS = 1000
"""SUMO's clock counts milliseconds."""


def warmup_begin_s(begin_s: float, warmup_step_s: float) -> float:
    """``begin_s`` aligned down to a multiple of ``warmup_step_s`` (on SUMO's millisecond clock) [s]."""
    step_ms = max(1, round(warmup_step_s * MS))
    return (math.floor(round(begin_s * MS, 3) / step_ms) * step_ms) / MS


def build_demand(net_file: Path, config: Config, cache_dir: Path) -> Demand:
    """The traffic that config.traffic asks for (random trips are generated per seed, on first use).
    ``traffic.route_file`` may name several files, separated by commas as in SUMO's ``-r``."""
    tr = config.traffic
    if tr.route_file:
        return file_demand(net_file, [Path(p.strip()) for p in tr.route_file.split(",") if p.strip()], tr.begin_s)
    begin = max(0.0, tr.begin_s)
    end = begin + tr.warmup_s + config.scenario.max_time_s + DEMAND_MARGIN_S
    return random_demand(net_file, tr.vehicles, begin, end, cache_dir)


def start_zone(placement: Placement, config: Config) -> Boxes:
    """The ego's start box, lengthened by traffic.clear_behind_m and clear_ahead_m along the path."""
    path, veh, tr = placement.path, config.vehicle, config.traffic
    shift = 0.5 * (tr.clear_ahead_m - tr.clear_behind_m)
    return Boxes.of(path.x0_m + shift * math.cos(path.heading_rad), path.y0_m + shift * math.sin(path.heading_rad),
                    path.heading_rad, veh.length_m + tr.clear_ahead_m + tr.clear_behind_m, veh.width_m)


def warm_up(sim: Simulation, args: list[str], placement: Placement, config: Config, end_s: float,
            state_file: Path) -> None:
    """Start SUMO with ``args``, park the obstacle, run until ``end_s`` and save SUMO's state to ``state_file``."""
    from odgpf_sumo.sim.episode import obstacle_spot

    sim.reset(args)
    sim.add_parked(OBSTACLE_ID, obstacle_spot(placement), config.vehicle)
    sim.step()
    sim.check_inserted((OBSTACLE_ID,))
    if sim.time_s < end_s:
        sim.step(end_s)
    sim.save_state(state_file)
