"""In-process A/B of the step loop alone: an older tree's ``run_episode`` (its sim/episode.py, executed against
this tree's modules) against this tree's (the one step loop, sim/rollout.py), on one libsumo, alternated.

    python benchmarks/studies/loop_ab.py --old-tree /tmp/base --rounds 20   # e.g. a worktree of 37f5319
    python benchmarks/studies/loop_ab.py --smoke                            # this tree against itself, once

Each round runs the paper scenario's four functions once with each loop (their order alternating round by
round), every run from a freshly loaded simulation with the vehicles placed untimed, and times only the loop's
call (``time.process_time``: CPU of this process, libsumo's included). One process, one SUMO: the machine's
load moves both loops alike, which separate invocations (benchmarks/episode_cpu.py) cannot promise on a busy
machine. Both loops must give the same timeseries, bit for bit. Prints one JSON line.
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time
import types
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

from odgpf_sumo.config import AttractiveKind, load_config  # noqa: E402
from odgpf_sumo.sim.driver import RunSetup  # noqa: E402
from odgpf_sumo.sim.episode import place_vehicles, run_episode  # noqa: E402
from odgpf_sumo.sim.scenario import place_scenario  # noqa: E402
from odgpf_sumo.sumo.network import read_road_network  # noqa: E402
from odgpf_sumo.sumo.simulation import Simulation  # noqa: E402

NETWORK = ROOT / "networks" / "square_crossroad"


def old_loop(tree: Path):
    """``run_episode`` of ``tree``'s sim/episode.py, its names resolved in this tree's package."""
    source = (tree / "odgpf_sumo" / "sim" / "episode.py").read_text()
    module = types.ModuleType("old_episode")
    module.__file__ = str(tree / "odgpf_sumo" / "sim" / "episode.py")
    sys.modules["old_episode"] = module  # dataclasses look their module up
    exec(compile(source, module.__file__, "exec"), module.__dict__)
    return module.run_episode


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--old-tree", type=Path, help="a checkout whose run_episode is the A side (default: this one)")
    p.add_argument("--rounds", type=int, default=10)
    p.add_argument("--smoke", action="store_true", help="this tree against itself, one round, one function")
    args = p.parse_args()
    old = old_loop(args.old_tree) if args.old_tree else run_episode
    kinds = [AttractiveKind.LINEAR] if args.smoke else list(AttractiveKind)
    rounds = 1 if args.smoke else args.rounds
    config = load_config(NETWORK / "scenario.toml")
    net = NETWORK / "square_crossroad.net.xml"
    placement = place_scenario(read_road_network(net), config.scenario, config.vehicle)
    setup = RunSetup(net, placement, config)
    sim = Simulation()

    def one(loop) -> tuple[float, list[np.ndarray]]:
        total, steps, series = 0.0, 0, []
        for kind in kinds:
            sim.reset(setup.run_args(config.simulation.seed, kind.value))
            state = place_vehicles(sim, placement, config)
            t0 = time.process_time()
            result = loop(sim, placement, kind, config, state)
            total += time.process_time() - t0
            steps += len(result.timeseries)
            series.append(result.timeseries)
        return total / steps * 1e6, series

    try:
        _, a = one(old)  # kernels compiled or loaded, untimed
        _, b = one(run_episode)
        if not all(np.array_equal(x, y, equal_nan=True) for x, y in zip(a, b)):
            print("error: the two loops give different timeseries", file=sys.stderr)
            return 1
        times: dict[str, list[float]] = {"old": [], "new": []}
        for k in range(rounds):
            order = (("old", old), ("new", run_episode)) if k % 2 == 0 else (("new", run_episode), ("old", old))
            for name, loop in order:
                times[name].append(one(loop)[0])
    finally:
        sim.close()
    ratios = [n / o for n, o in zip(times["new"], times["old"])]
    print(json.dumps({"kind": "loop_ab", "old_tree": str(args.old_tree or ROOT), "new_tree": str(ROOT),
                      "rounds": rounds, "old_us_per_step": times["old"], "new_us_per_step": times["new"],
                      "median_ratio_new_over_old": statistics.median(ratios),
                      "best_ratio_new_over_old": min(times["new"]) / min(times["old"])}))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
