"""Run the scenario for a set of attractive functions in one SUMO process."""

from __future__ import annotations

from pathlib import Path
from typing import Sequence

from .config import AttractiveKind, Config
from .episode import EpisodeResult, place_vehicles, run_episode
from .scenario import Placement
from .sumo.launch import SumoSession, sumo_args


def run_functions(
    net_file: Path,
    placement: Placement,
    config: Config,
    kinds: Sequence[AttractiveKind],
    session: SumoSession | None = None,
) -> list[EpisodeResult]:
    """One episode per function, each in a freshly loaded, identically seeded simulation."""
    own = session is None
    session = session or SumoSession()
    args = sumo_args(net_file, config.simulation.step_length_s, config.simulation.seed)
    results = []
    try:
        for kind in kinds:
            conn = session.reset(args)
            state = place_vehicles(conn, placement, config)
            results.append(run_episode(conn, placement, kind, config, state))
    finally:
        if own:
            session.close()
    return results
