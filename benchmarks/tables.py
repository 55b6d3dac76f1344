"""Markdown tables from the JSON lines of step_overhead.py (for docs/performance.md).

    python benchmarks/step_overhead.py > bench.jsonl
    python benchmarks/tables.py bench.jsonl [baseline.jsonl]   (baseline: step_overhead and stages lines of older code)
    python benchmarks/tables.py --smoke    # the tables of the committed benchmarks/results/performance-*.jsonl
"""

from __future__ import annotations

import json
import sys
from pathlib import Path


def load(path: str) -> list[dict]:
    with open(path) as f:
        return [json.loads(line) for line in f if line.startswith("{")]


def table(header: list[str], rows: list[list]) -> str:
    out = ["| " + " | ".join(header) + " |",
           "|" + "|".join(":---" if i == 0 else "---:" for i in range(len(header))) + "|"]
    out += ["| " + " | ".join(str(c) for c in row) + " |" for row in rows]
    return "\n".join(out)


def main(argv: list[str]) -> int:
    if argv[:1] == ["--smoke"]:
        results = Path(__file__).resolve().parent / "results"
        argv = [str(results / "performance-bench.jsonl"), str(results / "performance-before.jsonl")]
    if not argv:
        print("error: give bench.jsonl [baseline.jsonl] (or --smoke)", file=sys.stderr)
        return 2
    rows = load(argv[0])
    baseline = load(argv[1]) if len(argv) > 1 else []
    base = {r["level"]: r for r in baseline if r["kind"] == "step_overhead"}
    base_stages = {r["level"]: r for r in baseline if r["kind"] == "stages"}
    over = [r for r in rows if r["kind"] == "step_overhead"]
    print(table(["level", "vehicles", "bare us/step", "replay us/step", "cosim us/step", "ratio", "replay ratio",
                 "controller us/step", "own us/step", "python us/step", "SUMO in cosim us/step", "controller min-max",
                 "clusters/step"],
                [[r["level"], r["vehicles"], r["bare_us_per_step"], r.get("replay_us_per_step", "-"),
                  r["cosim_us_per_step"], r["ratio"], r.get("replay_ratio", "-"), r["controller_us_per_step"],
                  r.get("own_controller_us_per_step", "-"), r["python_us_per_step"], r["sumo_in_cosim_us_per_step"],
                  f"{r['controller_min_max_us'][0]}-{r['controller_min_max_us'][1]}", r["clusters_per_step_mean"]]
                 for r in over]))
    if base:
        print()
        print(table(["level", "controller before us/step", "controller after us/step", "speed-up",
                     "ratio before", "ratio after"],
                    [[r["level"], base[r["level"]]["controller_us_per_step"], r["controller_us_per_step"],
                      f"{base[r['level']]['controller_us_per_step'] / r['controller_us_per_step']:.2f}x",
                      base[r["level"]]["ratio"], r["ratio"]] for r in over if r["level"] in base]))
    stages = [r for r in rows if r["kind"] == "stages"]
    if stages:
        print()
        names = list(stages[0]["us_per_step"])
        body = [[n] + [r["us_per_step"][n] for r in stages] for n in names]
        body.append(["(total with timers)"] + [r["total_us_per_step"] for r in stages])
        for key in ("subscribed_vehicles_mean", "boxes_in_lidar_range_mean", "boxes_seen_by_lidar_mean"):
            body.append([key] + [r[key] for r in stages])
        print(table(["stage (us per SUMO step)"] + [r["level"] for r in stages], body))
    if base_stages and stages:  # the stages of both, by name; "-" where one of them has no such stage
        print()
        levels = [r["level"] for r in stages if r["level"] in base_stages]
        after = {r["level"]: r for r in stages}
        names = list(base_stages[levels[0]]["us_per_step"]) if levels else []
        names += [n for n in stages[0]["us_per_step"] if n not in names]
        body = [[n] + [f"{base_stages[lv]['us_per_step'].get(n, '-')} → {after[lv]['us_per_step'].get(n, '-')}"
                       for lv in levels] for n in names]
        print(table(["stage, before → after (us per SUMO step)"] + levels, body))
    for kind, cols in (("lidar_vs_boxes", ["boxes", "beams", "fast_rays_us", "fast_scan_us", "reference_scan_us",
                                           "clusters_mean"]),
                       ("lidar_vs_resolution", ["resolution_deg", "beams", "boxes", "fast_rays_us", "fast_scan_us",
                                                "reference_scan_us"]),
                       ("field_vs_obstacles", ["obstacles", "headings", "fast_field_us", "reference_field_us"])):
        sel = [r for r in rows if r["kind"] == kind]
        if sel:
            print()
            print(table(cols, [[round(r[c], 1) if isinstance(r[c], float) else r[c] for c in cols] for r in sel]))
    for kind in ("memory_peak", "memory_growth", "sumo_side"):
        for r in rows:
            if r["kind"] == kind:
                print()
                print("`" + json.dumps(r) + "`")
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
