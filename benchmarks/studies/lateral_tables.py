"""docs/batch.md's tables of the lateral models (#the-sublane-model), from the records of sublane_cost.py
(benchmarks/results/sublane-cost.jsonl, the newest ``lateral_model_cost`` record of each traffic level) and
lateral_steps.py (benchmarks/results/lateral-steps.jsonl, the newest record of each model name).

    python benchmarks/studies/lateral_tables.py --doc docs/batch.md   # or without --doc: print them
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))

from odgpf_sumo.report.paper_comparison import write_block  # noqa: E402  (after the sys.path insert)

RESULTS = ROOT / "benchmarks" / "results"
MODELS = ("instant", "continuous", "sublane")
HEADS = {"instant": "instantaneous (before)", "continuous": "continuous, 2 s (default)", "sublane": "sublane, 0.8 m"}
STEP_ROWS = {  # lateral_steps model name -> the label of its row in the collision table
    "instant": "instantaneous, no horizon (the old default)",
    "continuous": "continuous, no horizon",
    "continuous-start-horizon": "continuous, first-second clearance (**the default**)",
    "sublane": "sublane 0.8 m, no horizon",
    "sublane-start-horizon": "sublane 0.8 m, first-second clearance",
}


def newest(path: Path, key: str, study: str) -> dict:
    out = {}
    for line in path.read_text().splitlines():
        record = json.loads(line)
        if record.get("study") == study:
            out[record[key]] = record
    return out


def cost_table(cost: dict, steps: dict) -> str:
    levels = sorted(cost)
    lines = ["| | " + " | ".join(HEADS[m] for m in MODELS) + " |", "|---|" + "---|" * len(MODELS)]
    for what, label in (("run", "CPU per step of a run"), ("sumo", "SUMO's step in a run"),
                        ("bare", "SUMO alone (bare, no ego)")):
        cells = []
        for m in MODELS:
            values = " / ".join(f"{cost[n][f'{m}_{what}_cpu_us_per_step_median']:.0f}" for n in levels)
            if m != "instant":
                values += " (× " + " / ".join(f"{cost[n][f'{m}_{what}_ratio']:.2f}" for n in levels) + ")"
            cells.append(values)
        lines.append(f"| {label}, {' / '.join(str(n) for n in levels)} vehicles [µs] | " + " | ".join(cells) + " |")
    cells = []
    for m in MODELS:
        r = steps[m]
        cells.append(f"{r['max_across_road_m']:.2f} m ({r['steps_across_1m']} steps of 1 m or more)")
    first = steps[MODELS[0]]
    lines.append(f"| largest sideways move of a traffic car in one step, {first['runs']} runs at 100 vehicles | "
                 + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def collision_table(steps: dict) -> str:
    lines = ["| lateral model | collided (with traffic / the parked car) | in the first 2 s | removed at the start "
             "| reached the goal | left the road | failed |", "|---|---|---|---|---|---|---|"]
    for name, label in STEP_ROWS.items():
        r = steps[name]
        lines.append(f"| {label} | {r['collided']} ({r['collided_traffic']} / {r['collided_obstacle']}) | "
                     f"{r['collided_in_first_2_s']} | {r['removed_at_start']} | {r['reached_goal']} | "
                     f"{r['left_road']} | {r['failed']} |")
    return "\n".join(lines) + "\n"


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--doc", type=Path, help="replace the generated blocks of this Markdown file")
    p.add_argument("--smoke", action="store_true", help="print the tables (as without --doc)")
    args = p.parse_args()
    if args.smoke:
        args.doc = None
    cost = newest(RESULTS / "sublane-cost.jsonl", "traffic", "lateral_model_cost")
    steps = newest(RESULTS / "lateral-steps.jsonl", "model", "lateral_steps")
    for name, block in (("cost", cost_table(cost, steps)), ("collisions", collision_table(steps))):
        marker = f"python benchmarks/studies/lateral_tables.py {name}"
        write_block(block, args.doc, f"<!-- BEGIN GENERATED: {marker} -->", "<!-- END GENERATED -->")
    return 0


if __name__ == "__main__":
    sys.exit(main())
