"""Evaluate policies through the Gymnasium environment, and run one as a user controller in a paired batch.

    python examples/gym_evaluate.py                       # a random and the ODG-PF policy, 3 episodes each
    python examples/gym_evaluate.py --vector              # the same on AsyncVectorEnv, 2 spawned processes
    python examples/gym_evaluate.py --batch 4             # "trained" beside ODG-PF: a paired 4-seed batch

Needs ``pip install ".[gym]"`` and no training framework. ``trained_policy`` stands in for a policy you trained
through the environment and saved as a Python callable (observation dict -> action in [-1, 1]^2); here it is a
hand-set linear law over the observation's entries. ``Trained = policy_controller(trained_policy)`` makes it a
user controller, so ``--controller gym_evaluate:Trained`` (run from this folder), or ``controllers=`` of
``run_scenario`` / ``run_batch``, runs it in SUMO beside the ODG-PF functions, paired with linear seed by seed
(docs/gym.md, "A trained policy in a paired batch").
"""

from __future__ import annotations

import argparse
import collections
import sys
import tempfile
from pathlib import Path

import gymnasium
import numpy as np

import odgpf_sumo
from odgpf_sumo.env import ENV_ID
from odgpf_sumo.env.controller import policy_controller

MAKE_ID = f"odgpf_sumo.env:{ENV_ID}"
"""``module:id``: gymnasium imports odgpf_sumo.env first (in every vector env subprocess too)."""

WEIGHTS = {"heading_error_rad": -0.6, "lateral_offset_m": -0.05, "cone_beams": 90, "swerve_within_m": 15.0,
           "swerve": -0.6, "brake_within_m": 6.0}
"""The "trained" policy's parameters (what a training run would have saved)."""


def trained_policy(observation: dict) -> np.ndarray:
    """Steer back to the path (heading error and lateral offset); while a return lies within ``swerve_within_m``
    in the cone of ``cone_beams`` beams either side of straight ahead (45 degrees at 0.5 degrees a beam), steer
    ``swerve`` (negative: to the right) instead, and brake within ``brake_within_m``; otherwise hold the speed."""
    ranges = observation["ranges_m"]
    n = len(ranges)
    cone = WEIGHTS["cone_beams"]
    ahead = ranges[n // 2 - cone:n // 2 + cone + 1].min()  # a full-circle lidar: beam n/2 points straight ahead
    steer = (WEIGHTS["heading_error_rad"] * observation["heading_error_rad"][0]
             + WEIGHTS["lateral_offset_m"] * observation["lateral_offset_m"][0])
    if ahead < WEIGHTS["swerve_within_m"]:
        steer = WEIGHTS["swerve"]
    accel = -1.0 if ahead < WEIGHTS["brake_within_m"] else 0.0
    return np.clip(np.array([steer, accel]), -1.0, 1.0)


Trained = policy_controller(trained_policy, name="trained")
"""The policy as a user controller: ``--controller gym_evaluate:Trained``."""


def evaluate(policy: str, episodes: int, network: str, traffic: int | None) -> list[tuple[float, int, str]]:
    """(return, steps, end reason) of ``episodes`` episodes on seeds 0, 1, ... under ``policy``: random,
    odgpf (the environment's own driver, ``driver_action``) or trained."""
    env = gymnasium.make(MAKE_ID, network=network, traffic=traffic)
    env.action_space.seed(0)
    found = []
    try:
        for seed in range(episodes):
            obs, _ = env.reset(seed=seed)
            total, steps = 0.0, 0
            while True:
                action = {"random": env.action_space.sample, "odgpf": env.unwrapped.driver_action,
                          "trained": lambda: trained_policy(obs)}[policy]()
                obs, reward, terminated, truncated, info = env.step(action)
                total, steps = total + reward, steps + 1
                if terminated or truncated:
                    break
            found.append((total, steps, info["end_reason"]))
    finally:
        env.close()
    return found


def evaluate_vector(policy: str, episodes: int, network: str, traffic: int | None) -> list[tuple[float, int, str]]:
    """As ``evaluate``, on two environments in two spawned processes (libsumo: one simulation per process; the
    parent starts none), until ``episodes`` episodes have ended."""
    vec = gymnasium.vector.AsyncVectorEnv(
        [lambda: gymnasium.make(MAKE_ID, network=network, traffic=traffic) for _ in range(2)], context="spawn")
    vec.action_space.seed(0)
    found, totals, steps = [], np.zeros(2), np.zeros(2, dtype=int)
    try:
        obs, _ = vec.reset(seed=[0, 1])
        while len(found) < episodes:
            if policy == "random":
                actions = vec.action_space.sample()
            elif policy == "odgpf":
                actions = np.stack(vec.call("driver_action"))
            else:
                actions = np.stack([trained_policy({k: v[i] for k, v in obs.items()}) for i in range(2)])
            obs, rewards, terminated, truncated, infos = vec.step(actions)
            totals, steps = totals + rewards, steps + 1
            for i in np.flatnonzero(terminated | truncated):
                found.append((float(totals[i]), int(steps[i]), str(infos["end_reason"][i])))
                totals[i], steps[i] = 0.0, -1  # the next step is the autoreset's (no reward, not counted)
    finally:
        vec.close()
    return found[:episodes]


def paired_batch(seeds: int, network: str, traffic: int, out: Path):
    """``Trained`` beside linear in a paired batch of ``seeds`` seeds (each seed's traffic the same for both)."""
    return odgpf_sumo.run_batch(network, seeds=seeds, traffic=traffic, functions=["linear"],
                                controllers=["gym_evaluate:Trained"], out=out, workers=2, figures=False)


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--episodes", type=int, default=3, help="episodes per policy (seeds 0, 1, ...)")
    p.add_argument("--network", default="square_crossroad")
    p.add_argument("--traffic", type=int, default=None, help="about that many SUMO vehicles around the ego")
    p.add_argument("--vector", action="store_true", help="on AsyncVectorEnv, 2 spawned processes")
    p.add_argument("--batch", type=int, default=0, metavar="SEEDS",
                   help="then run Trained beside linear in a paired batch of SEEDS seeds (in --traffic, default 20)")
    p.add_argument("--out", type=Path, default=None, help="the batch's folder (default: a temporary one)")
    args = p.parse_args(argv)
    run = evaluate_vector if args.vector else evaluate
    print(f"{'policy':<8} {'episodes':>8} {'mean return':>12} {'mean steps':>10}  end reasons")
    for policy in ("random", "odgpf", "trained"):
        found = run(policy, args.episodes, args.network, args.traffic)
        reasons = collections.Counter(r for *_, r in found)
        print(f"{policy:<8} {len(found):>8} {np.mean([f[0] for f in found]):>12.2f} "
              f"{np.mean([f[1] for f in found]):>10.1f}  {dict(sorted(reasons.items()))}")
    if args.batch:
        sys.path.insert(0, str(Path(__file__).resolve().parent))  # gym_evaluate:Trained, by reference
        with tempfile.TemporaryDirectory(prefix="gym-batch-") as tmp:
            batch = paired_batch(args.batch, args.network, args.traffic or 20, args.out or Path(tmp) / "batch")
            print(batch.runs.groupby("function")[["reached_goal", "collided"]].mean().to_string())
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
