"""CPU time per step of the Gymnasium environment against run_scenario's loop, alternated in one process.

    python benchmarks/env_step.py                  # 6 rounds, the paper's scenario (linear), empty road
    python benchmarks/env_step.py --traffic 100    # in about 100 vehicles (seed 7)
    python benchmarks/env_step.py --smoke          # seconds: one round (CI: tests/test_benchmarks_smoke.py)

Each round runs, in turn (A, B, A, B, ...), in one and the same SUMO simulation (libsumo: one per process):

* loop: ``sim.driver.prepare_run(...).run()``, the run that ``run_scenario`` makes (the ODG-PF driver stepping
  the one loop, ``sim.rollout.Rollout``, to its end);
* env: ``AvoidanceEnv`` (``odgpf_sumo.env``) on the same network, seed and function, ``reset`` then ``step``
  with ``driver_action()`` until the episode ends (the same trajectory, to 1e-9: tests/env): on top of the
  loop, each step builds the ``core.control.Observation`` (a second lidar scan for its ranges), the
  observation dict, the action's mapping both ways, the reward and ``info``.

``time.process_time`` per recorded step (this process, libsumo included), best of the rounds and median;
``overhead_us_per_step`` = env - loop (best against best). One JSON line on stdout.

    python benchmarks/env_step.py --table benchmarks/results/env-step.jsonl   # docs/gym.md's table of a record
"""

from __future__ import annotations

import argparse
import json
import statistics
import time
from pathlib import Path

import odgpf_sumo
from odgpf_sumo.sim.driver import prepare_run
from odgpf_sumo.version import git_commit, tree_clean

RESULTS = "benchmarks/results/env-step.jsonl"
"""The committed record docs/gym.md's table is written from (tools/regenerate_docs.py)."""


def loop_run(env, seed: int, state: tuple[Path, float] | None) -> int:
    """run_scenario's run of the env's function on ``seed`` in the env's simulation; its steps."""
    stepper = env.stepper
    if state is None:
        run = prepare_run(stepper.sim, stepper.setup, seed, stepper.function, trajectories=False)
    else:
        run = prepare_run(stepper.sim, stepper.setup, seed, stepper.function, state[0], False, state[1])
    return len(run.run().result.timeseries)


def env_run(env, seed: int) -> int:
    """One episode of the env under its own ODG-PF driver; its recorded steps."""
    env.reset(seed=seed)
    while True:
        _, _, terminated, truncated, _ = env.step(env.driver_action())
        if terminated or truncated:
            return len(env.result.timeseries)


def table(path: Path) -> str:
    """docs/gym.md's table of the records in ``path`` (one JSON line each)."""
    rows = [json.loads(line) for line in Path(path).read_text().splitlines() if line.strip()]
    out = ["| commit | traffic [vehicles] | rounds | steps | loop, best [us/step] | env, best [us/step] | "
           "loop, median | env, median | env - loop, best [us/step] | env / loop |", "|---" * 10 + "|"]
    for r in rows:
        commit = r.get("commit", "") + ("" if r.get("clean", True) else " (modified)")
        out.append(f"| {commit} | {r['traffic']} | {r['rounds']} | {r['steps']} | {r['loop_best_us']:.1f} | "
                   f"{r['env_best_us']:.1f} | {r['loop_median_us']:.1f} | {r['env_median_us']:.1f} | "
                   f"{r['overhead_us_per_step']:.1f} | {r['ratio']:.2f} |")
    return "\n".join(out) + "\n"


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--rounds", type=int, default=6)
    p.add_argument("--traffic", type=int, default=None)
    p.add_argument("--seed", type=int, default=7)
    p.add_argument("--smoke", action="store_true", help="one round: checks that it runs")
    p.add_argument("--table", type=Path, help="print the Markdown table of a record instead")
    args = p.parse_args()
    if args.table:
        print(table(args.table), end="")
        return
    from odgpf_sumo.env import AvoidanceEnv  # noqa: PLC0415 - gymnasium (the [gym] extra): table() needs none

    rounds = 1 if args.smoke else args.rounds
    env = AvoidanceEnv("square_crossroad", traffic=args.traffic, seed=args.seed, env={"end_off_road": False})
    try:
        env_run(env, args.seed)  # compiled kernels loaded, SUMO started, the seed's traffic warmed up
        state = env.stepper.warm_state(args.seed) if args.traffic else None  # the env's own warm-up
        loop_run(env, args.seed, state)
        times: dict[str, list[float]] = {"loop": [], "env": []}
        for _ in range(rounds):
            for name in ("loop", "env"):
                t0 = time.process_time()
                steps = loop_run(env, args.seed, state) if name == "loop" else env_run(env, args.seed)
                times[name].append((time.process_time() - t0) / steps * 1e6)
    finally:
        env.close()
    best = {k: min(v) for k, v in times.items()}
    record = {"kind": "env_step", "code": str(Path(odgpf_sumo.__file__).resolve().parents[1]),
              "commit": git_commit()[:7], "clean": tree_clean(),
              "traffic": args.traffic or 0, "seed": args.seed, "rounds": rounds, "steps": steps,
              "loop_us_per_step": sorted(round(t, 1) for t in times["loop"]),
              "env_us_per_step": sorted(round(t, 1) for t in times["env"]),
              "loop_best_us": round(best["loop"], 1), "env_best_us": round(best["env"], 1),
              "loop_median_us": round(statistics.median(times["loop"]), 1),
              "env_median_us": round(statistics.median(times["env"]), 1),
              "overhead_us_per_step": round(best["env"] - best["loop"], 1),
              "ratio": round(best["env"] / best["loop"], 3)}
    print(json.dumps(record))


if __name__ == "__main__":
    main()
