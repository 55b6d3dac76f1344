"""Ours against scipy's: the timing search's best score for the same evaluation budget (issue 22, item 5).

    python benchmarks/calibrate_optimiser.py [--budget 300] [--seeds 1 2] [--reading yaw]
                                            [--record benchmarks/results/studies-optimiser.jsonl]

For each seed, odgpf_sumo.studies.calibrate.search runs once with each optimiser (de_compass: our
differential evolution and compass polish; scipy: scipy.optimize.differential_evolution with its L-BFGS-B
polish), alternating which goes first, on one worker so that CPU time is this process's. Prints (and with
--record appends) one JSON line per search: the optimiser, seed, evaluations, the best score and at which
evaluation it was first reached, whether the best meets every feature, and the CPU seconds. Lower score
is better; the score is the objective of studies/timing_objective.py on the given reading of Eq. 4.
"""

from __future__ import annotations

import argparse
import json
import tempfile
import time
from pathlib import Path

from odgpf_sumo.config.choices import LateralAcceleration
from odgpf_sumo.studies.calibrate import Optimiser, best, search
from odgpf_sumo.studies.timing_objective import meets

NETWORK = Path(__file__).resolve().parents[1] / "networks" / "square_crossroad"


def one(optimiser: Optimiser, budget: int, seed: int, reading: LateralAcceleration, folder: Path) -> dict:
    start = time.process_time()
    records, seconds = search(NETWORK, budget, seed, folder / f"{optimiser.value}-{seed}.jsonl", workers=1,
                              quiet=True, reading=reading, optimiser=optimiser)
    cpu = time.process_time() - start
    b = best(records)
    return {"optimiser": optimiser.value, "seed": seed, "budget": budget, "reading": reading.value,
            "evaluations": len(records), "best_score": b["score"], "best_at": b["i"], "best_meets": meets(b),
            "cpu_s": round(cpu, 1), "wall_s": round(seconds, 1)}


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--budget", type=int, default=300)
    p.add_argument("--seeds", type=int, nargs="+", default=[1, 2])
    p.add_argument("--reading", choices=[r.value for r in LateralAcceleration], default="yaw")
    p.add_argument("--record", type=Path)
    p.add_argument("--smoke", action="store_true", help="a budget of 8, seed 1, no record: checks that it runs")
    args = p.parse_args()
    if args.smoke:
        args.budget, args.seeds, args.record = 8, [1], None
    order = [Optimiser.DE_COMPASS, Optimiser.SCIPY]
    with tempfile.TemporaryDirectory(prefix="optimiser-") as tmp:
        for k, seed in enumerate(args.seeds):
            for optimiser in order if k % 2 == 0 else order[::-1]:
                line = json.dumps(one(optimiser, args.budget, seed, LateralAcceleration(args.reading), Path(tmp)))
                print(line, flush=True)
                if args.record:
                    with args.record.open("a") as f:
                        f.write(line + "\n")


if __name__ == "__main__":
    main()
