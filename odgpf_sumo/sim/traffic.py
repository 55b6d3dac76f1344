"""Runs in surrounding traffic: the demand, one warm-up per seed, saved, and every function's run loaded from it.

A warm-up loads the network with the seed's demand, parks the obstacle at the
begin and lets traffic run ``warmup_s`` around it, at SUMO's default step of
1 s (``warmup_step_s``: twenty times fewer steps than the runs' 0.05 s). With
``warmup_until_traffic`` (``--warmup auto``) it then goes on step by step until
a traffic vehicle is on the ego's stretch (its edge, from its start to its goal)
or within lidar range of its start (``sim.context.RunContext.traffic_near``), at most until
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

The warm-up, the start clearance and the count of traffic ahead are methods of a placed scenario's run,
``sim.context.RunContext``; this module holds the demand and the constants.
"""

from __future__ import annotations

import math
from dataclasses import replace
from pathlib import Path

from odgpf_sumo.config import Config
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
