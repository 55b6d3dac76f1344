"""The one driver: run a set of attractive functions in one seed's conditions, with or without traffic.

Without traffic, each function runs in a freshly loaded, identically seeded
simulation. With traffic, the seed's traffic is warmed up once, saved, and every
function's run starts from that state (``sim.traffic``).
"""

from __future__ import annotations

import math
import tempfile
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Sequence

from odgpf_sumo.config import AttractiveKind, Config, lane_change_duration_in
from odgpf_sumo.core.control import UserController
from odgpf_sumo.core.functions import AttractiveFunction
from odgpf_sumo.sim.context import RunContext
from odgpf_sumo.sim.episode import EpisodeResult, episode_rollout, place_ego, place_vehicles
from odgpf_sumo.sim.obstacles import start_moving
from odgpf_sumo.sim.rollout import Rollout
from odgpf_sumo.sim.scenario import Placement
from odgpf_sumo.sim.traffic import DEMAND_MARGIN_S, warmup_begin_s
from odgpf_sumo.sumo.launch import fcd_args, sumo_args
from odgpf_sumo.sumo.simulation import Simulation
from odgpf_sumo.sumo.traffic import Demand

SCENARIO_VEHICLES = 2
"""The ego and the obstacle: in the network during a run, but not traffic."""


@dataclass(frozen=True)
class RunSetup:
    """Everything a process needs to run one seed's functions (picklable): the network, the placed
    scenario, the configuration and, for runs in traffic, the demand; SUMO additional files
    (vTypes, detectors, ...) load into every run."""

    net_file: Path
    placement: Placement
    config: Config
    demand: Demand | None = None
    additional_files: tuple[Path, ...] = ()
    fcd_dir: Path | None = None
    """With a folder, SUMO's --fcd-output of each function's run (not the warm-up) goes there, gzipped,
    as fcd-<function>.xml.gz."""

    def run_args(self, seed: int, function: str, state_file: Path | None = None, short: bool = False) -> list[str]:
        """SUMO's options for one function's run (after the warm-up, if any): ``sumo_args`` and the fcd output."""
        args = self.sumo_args(seed, self.config.simulation.step_length_s, state_file, short)
        if self.fcd_dir is not None:
            args += fcd_args(Path(self.fcd_dir) / f"fcd-{function}.xml.gz")
        return args

    def sumo_args(self, seed: int, step_length_s: float, state_file: Path | None = None,
                  short: bool = False) -> list[str]:
        """SUMO's options; ``short``: the demand's short trips (``short_demand``)."""
        lateral = self.config.simulation.lateral_resolution_m
        duration = lane_change_duration_in(self.config.simulation, traffic=self.demand is not None)
        if self.demand is None:
            return sumo_args(self.net_file, step_length_s, seed, additional_files=self.additional_files,
                             lateral_resolution_m=lateral, lane_change_duration_s=duration)
        return sumo_args(self.net_file, step_length_s, seed, route_files=self.demand.files_of_seed(seed, short),
                         additional_files=self.additional_files, begin_s=self.begin_s, state_file=state_file,
                         lateral_resolution_m=lateral, lane_change_duration_s=duration)

    @property
    def context(self) -> RunContext:
        """The placement with the configuration's sections its runs read (sim.context.RunContext)."""
        return RunContext.of(self.placement, self.config)

    @property
    def begin_s(self) -> float:
        """The warm-up's begin: the demand's, aligned down to the warm-up step (sim.traffic.warmup_begin_s)."""
        assert self.demand is not None, "a warm-up runs in traffic"
        return warmup_begin_s(self.demand.begin_s, self.config.traffic.warmup_step_s)

    def short_demand(self, warmup_s: float) -> bool:
        """Whether a warm-up of ``warmup_s`` and the runs after it go on the random demand's short trips
        (Demand.short_end_s): whether its runs end ``DEMAND_MARGIN_S`` before them. They then run as on the whole
        demand (the same first trips; SUMO's simulation up to a time depends only on the trips that depart
        before it), for a tenth of the trips to make and load. NaN (not known): no."""
        d = self.demand
        if d is None or not d.short_end_s:
            return False
        return self.begin_s + warmup_s + self.config.scenario.max_time_s + DEMAND_MARGIN_S <= d.short_end_s + 1e-6

    @property
    def warmup_end_s(self) -> float:
        """The end of the warm-up's fixed part (``traffic.warmup_s``); waiting for traffic may add to it."""
        return self.begin_s + self.config.traffic.warmup_s


@dataclass(frozen=True)
class FunctionRun:
    """One function's run in one seed's conditions."""

    result: EpisodeResult
    removed_at_start: int = 0
    """Traffic vehicles removed from the ego's start zone, or within START_CLEARANCE_M of its box, when it
    appeared or in its first START_HORIZON_S (``sim.context.RunContext.clear_start``) [-]."""
    warmup_s: float = math.nan
    """How long its seed's traffic warmed up [s] (NaN: no traffic, or not known here)."""
    ahead_at_start: int = 0
    """Traffic vehicles standing in the ego's lane between it and the scenario's first obstacle of its direction
    as it appeared (``sim.context.RunContext.traffic_ahead_at_start``) [-]."""

    @property
    def mean_vehicles(self) -> float:
        """Traffic vehicles in the network, averaged over the run's steps [-]."""
        return self.result.mean_vehicles_in_network - SCENARIO_VEHICLES

    @property
    def function(self) -> str:
        return self.result.function


RunFunction = AttractiveKind | AttractiveFunction | UserController
"""What a run drives with: a built-in attractive function, a user's (``core.functions``) or a user controller
(``core.control``)."""


def _label(function: RunFunction) -> str:
    """The run's name: a built-in's, a user function's or a user controller's (core.control)."""
    return function.value if isinstance(function, AttractiveKind) else function.name


def warm_up_seed(sim: Simulation, setup: RunSetup, seed: int, state_file: Path) -> float:
    """``seed``'s traffic warm-up, saved to ``state_file``; how long it ran [s]. A warm-up that ends with its fixed
    part runs on the demand's short trips (``RunSetup.short_demand``); one that waits on for traffic is run
    again from its start on the whole demand, which gives it the state it always had."""
    step, fixed_s = setup.config.traffic.warmup_step_s, setup.config.traffic.warmup_s
    if setup.short_demand(fixed_s):
        warmup_s = setup.context.warm_up(sim, setup.sumo_args(seed, step, short=True), setup.begin_s, state_file,
                                         fixed_only=True)
        if warmup_s is not None and setup.short_demand(warmup_s):
            return warmup_s
    return setup.context.warm_up(sim, setup.sumo_args(seed, step), setup.begin_s, state_file)


@dataclass(frozen=True)
class PreparedRun:
    """One function's run set up in SUMO and not yet driven (``prepare_run``): step it, or ``run()`` it."""

    rollout: Rollout
    """The run's ``sim.rollout.Rollout`` (SUMO's world, the function's driver, the placement's course, the ego's
    start): ``reset()``, ``step(command=None)`` ... ``finish()``."""
    removed_at_start: int = 0
    """Traffic vehicles removed for the ego's start and for the moving obstacles inserted (``FunctionRun``) [-]."""
    ahead_at_start: int = 0
    """Traffic vehicles between the ego and the first obstacle of its direction as it appeared [-]."""

    def run(self) -> FunctionRun:
        """The run driven by its own driver to its end, as ``run_functions`` does."""
        return FunctionRun(self.rollout.run(), self.removed_at_start, ahead_at_start=self.ahead_at_start)


def prepare_run(sim: Simulation, setup: RunSetup, seed: int, function, state_file: Path | None = None,
                trajectories: bool = True, warmup_s: float = math.nan) -> PreparedRun:
    """One run of ``function`` in ``seed``'s conditions set up exactly as ``run_functions`` sets it up, up to the
    first step: SUMO (re)loaded in ``sim`` (started on first use), the obstacles and the ego placed. ``setup``
    as ``run_scenario`` makes it: ``api.inputs.prepare(...).run_setup(cache_dir)``; ``function``: an
    ``AttractiveKind``, a user function or a ``core.control.UserController``.

    Without traffic (``setup.demand`` None): a fresh simulation and ``place_vehicles``. With traffic:
    ``state_file`` holds the seed's warm-up (``warm_up_seed(sim, setup, seed, state_file)``, which returns
    ``warmup_s``; once per seed, any number of runs load it): the state is loaded, the start cleared
    (``RunContext.clear_start``), the moving obstacles set driving, the traffic ahead counted and the ego placed.
    ``trajectories``: ``finish`` builds every vehicle's trajectory (a batch's runs do only with
    --keep-trajectories)."""
    config, placement = setup.config, setup.placement
    if setup.demand is None:
        sim.reset(setup.run_args(seed, _label(function)))
        state = place_vehicles(sim, placement, config)
        return PreparedRun(episode_rollout(sim, placement, function, config, trajectories, state))
    if state_file is None:
        raise ValueError("a run in traffic starts from its seed's warm-up: give the state_file of warm_up_seed")
    sim.reset(setup.run_args(seed, _label(function), state_file, short=setup.short_demand(warmup_s)))
    context = setup.context
    removed = context.clear_start(sim)
    removed += start_moving(sim, placement.obstacles, config.vehicle)
    ahead = context.traffic_ahead_at_start(sim)
    state = place_ego(sim, placement, config)
    return PreparedRun(episode_rollout(sim, placement, function, config, trajectories, state), len(removed), ahead)


def run_from_state(sim: Simulation, setup: RunSetup, seed: int, function: RunFunction, state_file: Path,
                   trajectories: bool = True, warmup_s: float = math.nan) -> FunctionRun:
    """One run of ``function`` from the warm-up saved in ``state_file``: the traffic vehicles in the ego's start
    zone, then those within START_CLEARANCE_M of its box now or in its first START_HORIZON_S, are removed before
    it appears. ``trajectories``: also build every vehicle's trajectory (a batch's runs do only with
    --keep-trajectories). ``warmup_s``: how long the state's warm-up ran (``warm_up_seed``), so that the run goes
    on the same trips (NaN: the whole demand)."""
    return prepare_run(sim, setup, seed, function, state_file, trajectories, warmup_s).run()


def run_on_empty_road(sim: Simulation, setup: RunSetup, seed: int, function: RunFunction) -> FunctionRun:
    """One run of ``function`` with no traffic."""
    return prepare_run(sim, setup, seed, function).run()


def run_functions(setup: RunSetup, functions: Sequence[RunFunction], seed: int | None = None,
                  sim: Simulation | None = None) -> list[FunctionRun]:
    """Every function of ``functions`` in ``seed``'s conditions (default: the configuration's seed)."""
    seed = setup.config.simulation.seed if seed is None else seed
    own = sim is None
    sim = sim or Simulation()
    try:
        if setup.demand is None:
            return [run_on_empty_road(sim, setup, seed, function) for function in functions]
        with tempfile.TemporaryDirectory(prefix="odgpf-state-") as tmp:
            state_file = Path(tmp) / "warmup.xml"
            warmup_s = warm_up_seed(sim, setup, seed, state_file)
            return [replace(run_from_state(sim, setup, seed, function, state_file, warmup_s=warmup_s),
                            warmup_s=warmup_s) for function in functions]
    finally:
        if own:
            sim.close()


__all__ = ["FunctionRun", "PreparedRun", "RunSetup", "prepare_run", "run_functions", "warm_up_seed"]
