"""CPU time per SUMO step of the paper scenario's whole episode (SUMO's step, moveToXY, the read-out and
the controller), for comparing two code trees on a busy machine.

    python benchmarks/episode_cpu.py                       # this tree
    PYTHONPATH=/path/to/other/checkout python benchmarks/episode_cpu.py   # another commit
    python benchmarks/episode_cpu.py --smoke               # seconds: one function, one timed pass

Runs the four functions once untimed (kernels compiled or loaded), then five times, and prints one JSON
line with the code's location and the five CPU times per step (``time.process_time``: this process,
libsumo included), sorted. Process time, not wall time: on the project's shared 2-core machines other
processes move wall times by a factor of two, this process's CPU time much less. Alternate the two
trees (A, B, A, B, ...) and compare the best values. Uses only the API that the layered package has had
since 8e255f0, so older commits run it too.

    python benchmarks/episode_cpu.py free_distance         # with [controller] speed_law (this tree only)
"""

from __future__ import annotations

import argparse
import json
import time
from dataclasses import replace
from pathlib import Path

import odgpf_sumo
from odgpf_sumo.config import AttractiveKind, load_config
from odgpf_sumo.sim.driver import RunSetup, run_functions
from odgpf_sumo.sim.scenario import place_scenario
from odgpf_sumo.sumo.network import read_road_network
from odgpf_sumo.sumo.simulation import Simulation

HERE = Path(__file__).resolve().parents[1] / "networks" / "square_crossroad"
"""This checkout's network and scenario, used for both trees (the same network for both)."""


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--smoke", action="store_true", help="one function, one timed pass: checks that it runs")
    p.add_argument("speed_law", nargs="?", help="a speed law (issue 19) by its name; default: the config's")
    args = p.parse_args()
    net = HERE / "square_crossroad.net.xml"
    config = load_config(HERE / "scenario.toml")
    if args.speed_law:  # a speed law (issue 19), by its name
        config = replace(config, controller=replace(config.controller, speed_law=args.speed_law))
    placement = place_scenario(read_road_network(net), config.scenario, config.vehicle)
    setup = RunSetup(net, placement, config)
    kinds = [AttractiveKind.LINEAR] if args.smoke else list(AttractiveKind)
    sim = Simulation()
    run_functions(setup, kinds, sim=sim)
    per_step = []
    for _ in range(1 if args.smoke else 5):
        t0 = time.process_time()
        runs = run_functions(setup, kinds, sim=sim)
        per_step.append((time.process_time() - t0) / sum(len(r.result.timeseries) for r in runs) * 1e6)
    sim.close()
    record = {"code": str(Path(odgpf_sumo.__file__).resolve().parents[1]), "us_per_step": sorted(per_step)}
    if args.speed_law:
        record["speed_law"] = args.speed_law
    print(json.dumps(record))


if __name__ == "__main__":
    main()
