"""cProfile of the paper's scenario (four episodes, no traffic): where a controller step spends its time.

    python benchmarks/studies/profile_episode.py [--top 15]

Prints the functions with the largest cumulative time, in microseconds per
step. cProfile inflates every call, so the numbers rank the stages; the
timings themselves come from step_overhead.py.
"""

from __future__ import annotations

import argparse
import cProfile
import pstats
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

from odgpf_sumo.config import AttractiveKind, load_config  # noqa: E402  (after the sys.path insert)
from odgpf_sumo.sim.episode import place_vehicles, run_episode  # noqa: E402  (after the sys.path insert)
from odgpf_sumo.sim.scenario import place_scenario  # noqa: E402  (after the sys.path insert)
from odgpf_sumo.sumo.launch import sumo_args  # noqa: E402  (after the sys.path insert)
from odgpf_sumo.sumo.network import find_network, read_road_network  # noqa: E402  (after the sys.path insert)
from odgpf_sumo.sumo.simulation import Simulation  # noqa: E402  (after the sys.path insert)

NETWORK_DIR = ROOT / "networks" / "square_crossroad"


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--top", type=int, default=15)
    p.add_argument("--smoke", action="store_true", help="one function, checks that it runs (seconds)")
    args = p.parse_args(argv)
    kinds = [AttractiveKind.LINEAR] if args.smoke else list(AttractiveKind)
    net_file = find_network(NETWORK_DIR)
    config = load_config(NETWORK_DIR / "scenario.toml")
    placement = place_scenario(read_road_network(net_file), config.scenario, config.vehicle)
    sim = Simulation()
    profile = cProfile.Profile()
    steps = 0
    try:
        for warm_up in (True, False):  # the first, unprofiled pass loads (or compiles) the numba kernels
            for kind in kinds:
                sim.reset(sumo_args(net_file, config.simulation.step_length_s, config.simulation.seed))
                state = place_vehicles(sim, placement, config)
                if warm_up:
                    run_episode(sim, placement, kind, config, state)
                    continue
                profile.enable()
                result = run_episode(sim, placement, kind, config, state)
                profile.disable()
                steps += int(result.summary.steps)
    finally:
        sim.close()
    stats = pstats.Stats(profile)
    rows = sorted(stats.stats.items(), key=lambda kv: kv[1][3], reverse=True)  # by cumulative time
    print(f"{steps} steps; cumulative and own time per step [us] (cProfile-inflated)")
    print(f"{'cumulative':>10} {'own':>8} {'calls/step':>10}  function")
    for (filename, line, name), (_, ncalls, tottime, cumtime, _) in rows[: args.top]:
        where = f"{Path(filename).name}:{line}" if line else filename
        print(f"{cumtime / steps * 1e6:10.1f} {tottime / steps * 1e6:8.1f} {ncalls / steps:10.2f}  {name} ({where})")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
