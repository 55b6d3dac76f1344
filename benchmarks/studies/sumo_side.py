"""SUMO's own step in the co-simulation's conditions, one cause at a time: does our work between steps slow it?

    python benchmarks/studies/sumo_side.py [--level 200] [--seed 0]
    python benchmarks/studies/sumo_side.py --smoke     # seconds: 20 vehicles after 20 s, 50 steps

From the warmed-up traffic of one of step_overhead.py's levels (its ``Bench``),
SUMO's step alone, timed: bare; with the parked obstacle; with the obstacle and
the episode's context subscription; and bare with four lidar scans of a 20-box
scene done (untimed) between the steps. stdout: one JSON line.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))  # benchmarks/, for step_overhead

from step_overhead import LEVELS, Bench

from odgpf_sumo.core.geometry import Boxes
from odgpf_sumo.core.lidar import Lidar
from odgpf_sumo.sim.episode import CONTEXT_MARGIN_M
from odgpf_sumo.sim.obstacles import add_obstacles
from odgpf_sumo.sumo.simulation import OBSTACLE_ID


def sumo_side(bench, name: str, args: list[str], sumo_steps: int = 1143) -> dict:
    """What the co-simulation costs inside SUMO's own step, one cause at a time [us per SUMO step].

    From the same saved state: bare; with the parked obstacle; with the obstacle
    and a context subscription around it (the episode's radius); and bare with
    about the controller's amount of numpy work between the steps (not timed),
    which shows how much SUMO slows down when its data no longer sits in the cache.
    """
    scene = lidar_scene(bench)
    lidar = Lidar.from_config(bench.config.lidar)

    def run(setup, between) -> float:
        sim = bench.fresh(args)
        setup(sim)
        sumo_step = sim.raw.simulationStep
        sumo_step()
        sumo_step()
        total = 0
        for _ in range(sumo_steps):
            between()
            t = time.perf_counter_ns()
            sumo_step()
            total += time.perf_counter_ns() - t
        return total / sumo_steps / 1e3

    def obstacle(sim):
        add_obstacles(sim, bench.placement.obstacles, bench.config.vehicle)

    def subscribed(sim):
        obstacle(sim)
        sim.subscribe_surroundings(OBSTACLE_ID, bench.config.lidar.range_m + CONTEXT_MARGIN_M)

    work_ns = [0, 0]  # total, calls

    def numpy_work():
        t = time.perf_counter_ns()
        for _ in range(4):
            lidar.scan(0.0, 0.0, 0.0, scene)
        work_ns[0] += time.perf_counter_ns() - t
        work_ns[1] += 1

    def nothing(*a):
        return None
    rows = {"bare": [], "obstacle": [], "obstacle_and_subscription": [], "bare_with_numpy_between_steps": []}
    for _ in range(2):
        rows["bare"].append(run(nothing, nothing))
        rows["obstacle"].append(run(obstacle, nothing))
        rows["obstacle_and_subscription"].append(run(subscribed, nothing))
        rows["bare_with_numpy_between_steps"].append(run(nothing, numpy_work))
    out = {"kind": "sumo_side", "level": name, "sumo_steps": sumo_steps,
           "numpy_work_between_steps_us": round(work_ns[0] / max(work_ns[1], 1) / 1e3, 1)}
    out.update({f"{k}_us_per_step": round(min(v), 1) for k, v in rows.items()})
    return out


def lidar_scene(bench):
    """20 car-sized boxes 4-68 m around the origin (fixed seed), for work that only has to be realistic."""
    rng = np.random.default_rng(bench.seed)
    r, a = rng.uniform(4.0, 68.0, 20), rng.uniform(-math.pi, math.pi, 20)
    return Boxes.of(r * np.cos(a), r * np.sin(a), rng.uniform(-math.pi, math.pi, 20),
                    np.full(20, 4.79), np.full(20, 2.16))


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--level", default="200", choices=[k for k, v in LEVELS.items() if v > 0])
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--smoke", action="store_true", help="20 vehicles after a 20 s warm-up, 50 steps per run: "
                   "checks that it runs")
    args = p.parse_args(argv)
    if args.smoke:
        args.level = "20"
    with tempfile.TemporaryDirectory(prefix="odgpf-bench-") as tmp:
        bench = Bench(args.seed, Path(tmp), **({"warmup_s": 20.0} if args.smoke else {}))
        try:
            level_args, _ = bench.level_args(LEVELS[args.level])
            row = sumo_side(bench, args.level, level_args, **({"sumo_steps": 50} if args.smoke else {}))
        finally:
            bench.sim.close()
    row["loadavg_1min"] = round(os.getloadavg()[0], 2)
    print(json.dumps(row), flush=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
