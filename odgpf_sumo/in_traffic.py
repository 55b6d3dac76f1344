"""Runs in surrounding traffic: one warm-up per seed, saved, and every function's run loaded from it.

A warm-up loads the network with the seed's demand, parks the obstacle at the
begin and lets traffic run ``warmup_s`` around it, at SUMO's default step of
1 s (``warmup_step_s``: twenty times fewer steps than the runs' 0.05 s); SUMO
then saves its state (random number generators included) and the runs load it
into a simulation with the fine step. Each run reloads that state into the
process's simulation, removes the traffic vehicles in the ego's start zone,
inserts the ego and drives. A reload from a state file gives the same run
whatever the process ran before, so runs can go to any worker in any order.
"""

from __future__ import annotations

import math
import tempfile
from dataclasses import dataclass
from pathlib import Path
from typing import Sequence

from .config import AttractiveKind, Config
from .episode import EpisodeResult, place_ego, run_episode
from .geometry import Boxes
from .scenario import Placement
from .sumo import vehicles
from .sumo.launch import SumoSession, sumo_args
from .sumo.traffic import Demand

SCENARIO_VEHICLES = 2
"""The ego and the obstacle: in the network during a run, but not traffic."""


@dataclass(frozen=True)
class TrafficSetup:
    """Everything a process needs to warm up and run one seed's traffic (picklable)."""

    net_file: Path
    placement: Placement
    config: Config
    demand: Demand

    def sumo_args(self, seed: int, step_length_s: float, state_file: Path | None = None) -> list[str]:
        return sumo_args(self.net_file, step_length_s, seed, route_files=self.demand.route_files(seed),
                         begin_s=self.demand.begin_s, state_file=state_file)


@dataclass(frozen=True)
class TrafficRun:
    """One function's run in one seed's traffic."""

    result: EpisodeResult
    removed_at_start: int
    """Traffic vehicles removed from the ego's start zone when it appeared [-]."""

    @property
    def mean_vehicles(self) -> float:
        """Traffic vehicles in the network, averaged over the run's steps [-]."""
        return self.result.mean_vehicles_in_network - SCENARIO_VEHICLES


def start_zone(placement: Placement, config: Config) -> Boxes:
    """The ego's start box, lengthened by traffic.clear_behind_m and clear_ahead_m along the path."""
    path, veh, tr = placement.path, config.vehicle, config.traffic
    shift = 0.5 * (tr.clear_ahead_m - tr.clear_behind_m)
    return Boxes.of(path.x0_m + shift * math.cos(path.heading_rad), path.y0_m + shift * math.sin(path.heading_rad),
                    path.heading_rad, veh.length_m + tr.clear_ahead_m + tr.clear_behind_m, veh.width_m)


def warm_up(session: SumoSession, setup: TrafficSetup, seed: int, state_file: Path) -> None:
    """Load ``seed``'s traffic, park the obstacle, run the warm-up and save SUMO's state to ``state_file``."""
    conn = session.reset(setup.sumo_args(seed, setup.config.traffic.warmup_step_s))
    vehicles.add_obstacle(conn, setup.placement, setup.config.vehicle)
    conn.simulationStep()
    vehicles.check_inserted(conn, (vehicles.OBSTACLE_ID,))
    end = setup.demand.begin_s + setup.config.traffic.warmup_s
    if conn.simulation.getTime() < end:
        conn.simulationStep(end)
    conn.simulation.saveState(str(state_file))


def run_from_state(session: SumoSession, setup: TrafficSetup, seed: int, kind: AttractiveKind,
                   state_file: Path) -> TrafficRun:
    """One run of ``kind`` from the warm-up saved in ``state_file``."""
    conn = session.reset(setup.sumo_args(seed, setup.config.simulation.step_length_s, state_file))
    removed = vehicles.remove_overlapping(conn, start_zone(setup.placement, setup.config), (vehicles.OBSTACLE_ID,))
    state = place_ego(conn, setup.placement, setup.config)
    return TrafficRun(run_episode(conn, setup.placement, kind, setup.config, state), len(removed))


def run_functions_in_traffic(setup: TrafficSetup, kinds: Sequence[AttractiveKind], seed: int,
                             session: SumoSession | None = None) -> list[TrafficRun]:
    """Every function in ``seed``'s traffic, all from one warm-up."""
    own = session is None
    session = session or SumoSession()
    try:
        with tempfile.TemporaryDirectory(prefix="odgpf-state-") as tmp:
            state_file = Path(tmp) / "warmup.xml"
            warm_up(session, setup, seed, state_file)
            return [run_from_state(session, setup, seed, kind, state_file) for kind in kinds]
    finally:
        if own:
            session.close()
