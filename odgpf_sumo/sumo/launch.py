"""The one place that builds SUMO's command line and finds SUMO's binaries.

libsumo runs one simulation per process: a second ``start`` silently replaces the
first. ``simulation.Simulation`` therefore starts once and then calls ``load``
with the same kind of arguments.
"""

from __future__ import annotations

import shutil
from pathlib import Path
from typing import Sequence

import sumo  # the eclipse-sumo wheel: SUMO's binaries and tools/

KEEP_ROUTE_ANY_POSITION = 2
"""moveToXY's keepRoute=2: place the vehicle exactly, on or off the road."""

STOP_ON_LANE = 0
"""setStop flags 0: a plain stop on the lane (STOP_PARKING would move the car off the road)."""


def sumo_binary(name: str = "sumo") -> str:
    """Path of a SUMO binary (sumo, netconvert, duarouter, ...) from the eclipse-sumo wheel, else PATH."""
    candidate = sumo_home() / "bin" / name
    if candidate.exists():
        return str(candidate)
    return shutil.which(name) or name


def sumo_home() -> Path:
    """SUMO_HOME of the installed eclipse-sumo wheel (holds ``tools/``)."""
    return Path(sumo.SUMO_HOME)


def sumo_args(
    net_file: Path,
    step_length_s: float,
    seed: int,
    route_files: Sequence[Path] = (),
    additional_files: Sequence[Path] = (),
    begin_s: float = 0.0,
    state_file: Path | None = None,
    lateral_resolution_m: float = 0.0,
    lane_change_duration_s: float = 0.0,
) -> list[str]:
    """SUMO's options for one run, without the binary.

    Collisions are reported but do not remove anything (action warn, min-gap
    factor 0, junctions checked) and jammed vehicles are never teleported.
    With ``route_files`` (surrounding traffic), a trip that cannot be routed is
    dropped instead of ending the simulation, and a saved state carries the
    random number generators and values to 1e-6 (SUMO's default: 0.01), so
    that every run loaded from it is the same and starts where the warm-up ended.
    A ``lateral_resolution_m`` above 0 switches on SUMO's sublane model
    (``--lateral-resolution``); at 0 the option is left out (the lane-based model). A
    ``lane_change_duration_s`` above 0 makes the lane-based model's lane changes continuous, each taking
    that long (``--lanechange.duration``); at 0 the option is left out (a lane change in one step). The two
    exclude each other (config.SimulationConfig).
    """
    args = [
        "-n", str(net_file),
        "--step-length", repr(float(step_length_s)),
        "--seed", str(int(seed)),
        "--begin", repr(float(begin_s)),
        "--collision.action", "warn",
        "--collision.mingap-factor", "0",
        "--collision.check-junctions", "true",
        "--time-to-teleport", "-1",
        "--no-step-log", "true",
        "--no-warnings", "true",
        "--duration-log.disable", "true",
    ]
    if route_files:
        args += ["-r", ",".join(str(p) for p in route_files),
                 "--ignore-route-errors", "true", "--save-state.rng", "true", "--save-state.precision", "6"]
    if additional_files:
        args += ["-a", ",".join(str(p) for p in additional_files)]
    if state_file is not None:
        args += ["--load-state", str(state_file)]
    if lateral_resolution_m > 0:
        args += ["--lateral-resolution", repr(float(lateral_resolution_m))]
    if lane_change_duration_s > 0:
        args += ["--lanechange.duration", repr(float(lane_change_duration_s))]
    return args


def fcd_args(path: Path) -> list[str]:
    """SUMO's floating car data of every vehicle at every step into ``path`` (gzipped if it ends in .gz)."""
    return ["--fcd-output", str(path)]
