"""What SUMO's lateral models cost per step of a run in traffic: lane-based with instantaneous lane changes
("instant"), lane-based with continuous lane changes (``--lanechange.duration``, "continuous") and the
sublane model (``--lateral-resolution``, "sublane").

For each traffic level and seed, the seed's traffic is warmed up once in each model, and from each state
two things are timed, the models alternating (A B C C B A ...) so that a busy machine weighs on all alike:

- bare: SUMO alone, ``--bare-steps`` steps of the fine step from the loaded state, no ego;
- co-simulated: one function's run from the state (ego placed, moved with moveToXY every step), the whole
  run per step (controller, lidar and SUMO) and SUMO's ``simulationStep`` alone.

Times are the process's CPU time (``time.process_time``: libsumo runs in this process), per step. One JSON
line per invocation goes to ``--out``, the summary to stdout.

    python benchmarks/studies/sublane_cost.py --traffic 100,200 --seeds 6 --repeats 2
    python benchmarks/studies/sublane_cost.py --smoke  # seconds: 1 seed, 2 repeats, 10 vehicles, --out in a temp folder
"""

from __future__ import annotations

import argparse
import json
import platform
import statistics
import sys
import tempfile
import time
from dataclasses import replace
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))

from odgpf_sumo.config import AttractiveKind, load_config  # noqa: E402  (after the sys.path insert)
from odgpf_sumo.sim.driver import RunSetup, run_from_state, warm_up_seed  # noqa: E402  (after the sys.path insert)
from odgpf_sumo.sim.scenario import place_scenario  # noqa: E402  (after the sys.path insert)
from odgpf_sumo.sim.traffic import build_demand  # noqa: E402  (after the sys.path insert)
from odgpf_sumo.sumo.network import read_road_network  # noqa: E402  (after the sys.path insert)
from odgpf_sumo.sumo.simulation import Simulation  # noqa: E402  (after the sys.path insert)

NETWORK = ROOT / "networks" / "square_crossroad"


class TimedSimulation(Simulation):
    """A Simulation that adds up the CPU time of its steps."""

    step_s = 0.0
    steps = 0

    def step(self, until_s=None):
        t = time.process_time()
        super().step(until_s)
        self.step_s += time.process_time() - t
        self.steps += 1


def model_simulation(base, lateral_m: float, duration_s: float):
    """``base.simulation`` with one lateral model (the other off)."""
    sim = base.simulation
    fields = {"lateral_resolution_m": lateral_m}
    if hasattr(sim, "lane_change_duration_s"):
        fields["lane_change_duration_s"] = duration_s
    elif duration_s > 0:
        raise SystemExit("this checkout has no simulation.lane_change_duration_s")
    return replace(base, simulation=replace(sim, **fields))


def bare_cpu_per_step(sim: Simulation, setup: RunSetup, seed: int, state_file: Path, steps: int) -> float:
    """SUMO alone from the saved state: CPU time per fine step, no ego [s]."""
    sim.reset(setup.run_args(seed, "bare", state_file))
    t = time.process_time()
    for _ in range(steps):
        Simulation.step(sim)
    return (time.process_time() - t) / steps


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--seeds", type=int, default=6)
    p.add_argument("--first-seed", type=int, default=0)
    p.add_argument("--repeats", type=int, default=2, help="timed runs per seed and model")
    p.add_argument("--traffic", default="100,200", help="traffic levels, comma-separated")
    p.add_argument("--lateral", type=float, default=0.8, help="the sublane model's stripe width [m]")
    p.add_argument("--duration", type=float, default=2.0, help="the continuous lane change's duration [s]")
    p.add_argument("--bare-steps", type=int, default=400)
    p.add_argument("--function", default="exponential")
    p.add_argument("--out", type=Path, default=ROOT / "benchmarks" / "results" / "sublane-cost.jsonl")
    p.add_argument("--smoke", action="store_true", help="1 seed, 2 repeats (the first is not timed), 10 vehicles, "
                   "20 bare steps, the record "
                   "into a temporary folder (not benchmarks/results/): checks that it runs")
    args = p.parse_args()
    if args.smoke:
        args.seeds, args.repeats, args.traffic, args.bare_steps = 1, 2, "10", 20
        args.out = Path(tempfile.mkdtemp(prefix="odgpf-smoke-")) / "sublane-cost.jsonl"

    models = {"instant": (0.0, 0.0), "continuous": (0.0, args.duration), "sublane": (args.lateral, 0.0)}
    names = list(models)
    kind = AttractiveKind(args.function)
    sim = TimedSimulation()
    tmp = Path(tempfile.mkdtemp(prefix="sublane-"))
    loaded = load_config(NETWORK / "scenario.toml")
    net_file = (NETWORK / "square_crossroad.net.xml").resolve()
    placement = place_scenario(read_road_network(net_file), loaded.scenario, loaded.vehicle)
    records = []
    for level in [int(x) for x in args.traffic.split(",")]:
        base = replace(loaded, traffic=replace(loaded.traffic, vehicles=level))
        demand = build_demand(net_file, base, tmp / f"cache-{level}")
        setups = {name: RunSetup(net_file, placement, model_simulation(base, *m), demand) for name, m in models.items()}
        run_cpu = {n: [] for n in names}
        sumo_cpu = {n: [] for n in names}
        bare_cpu = {n: [] for n in names}
        warmup_cpu = {n: [] for n in names}
        for seed in range(args.first_seed, args.first_seed + args.seeds):
            demand.files_of_seed(seed)  # the seed's trip file, generated before anything is timed
            states = {}
            for name, setup in setups.items():
                t = time.process_time()
                states[name] = tmp / f"{name}-{level}-{seed}.xml"
                warm_up_seed(sim, setup, seed, states[name])
                warmup_cpu[name].append(time.process_time() - t)
            order = names[seed % 3:] + names[:seed % 3]
            for r in range(args.repeats):
                for name in (order if r % 2 == 0 else order[::-1]):
                    sim.step_s, sim.steps = 0.0, 0
                    t = time.process_time()
                    run = run_from_state(sim, setups[name], seed, kind, states[name], trajectories=False)
                    cpu = time.process_time() - t
                    bare = bare_cpu_per_step(sim, setups[name], seed, states[name], args.bare_steps)
                    if seed == args.first_seed and r == 0:
                        continue  # the very first runs load numba's kernels and warm the caches
                    run_cpu[name].append(cpu / run.result.summary.steps)
                    sumo_cpu[name].append(sim.step_s / sim.steps)
                    bare_cpu[name].append(bare)
        record = {
            "study": "lateral_model_cost", "time": time.strftime("%Y-%m-%dT%H:%M:%S"),
            "python": platform.python_version(), "clock": "process_time", "traffic": level, "seeds": args.seeds,
            "repeats": args.repeats, "lateral_m": args.lateral, "duration_s": args.duration,
            "bare_steps": args.bare_steps, "function": args.function,
        }
        for name in names:
            record[f"{name}_run_cpu_us_per_step_median"] = 1e6 * statistics.median(run_cpu[name])
            record[f"{name}_sumo_cpu_us_per_step_median"] = 1e6 * statistics.median(sumo_cpu[name])
            record[f"{name}_bare_cpu_us_per_step_median"] = 1e6 * statistics.median(bare_cpu[name])
            record[f"{name}_warmup_cpu_s_median"] = statistics.median(warmup_cpu[name])
        for name in ("continuous", "sublane"):
            for what in ("run", "sumo", "bare"):
                record[f"{name}_{what}_ratio"] = (record[f"{name}_{what}_cpu_us_per_step_median"]
                                                  / record[f"instant_{what}_cpu_us_per_step_median"])
        records.append(record)
        for key, value in record.items():
            print(f"{key:>40}: {value:.4g}" if isinstance(value, float) else f"{key:>40}: {value}", flush=True)
    sim.close()
    args.out.parent.mkdir(parents=True, exist_ok=True)
    with open(args.out, "a") as f:
        for record in records:
            f.write(json.dumps(record) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
