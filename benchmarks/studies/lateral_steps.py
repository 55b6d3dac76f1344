"""How far traffic moves sideways in one step, and which runs collide early, in batches kept with
--keep-trajectories (one batch folder per lateral model).

For every traffic vehicle in a run's trajectories file (those within lidar range of the ego), each pair of
consecutive steps gives a displacement; reported is its largest component across the vehicle's heading
(the mean of the two steps' headings: a sideways slip of the body) and across the road (the vehicle's
heading rounded to the nearest axis, for vehicles within 5 deg of an axis: the bundled grid networks' roads
are axis-aligned), over the whole batch, and how many steps reach 1 m. Each collided run is listed with
its partner, role and steps (a collided run ends at contact), and collisions in the first ``--early``
seconds are counted. One JSON line per
folder goes to ``--out``, the summary to stdout.

    python benchmarks/studies/lateral_steps.py continuous=/tmp/b30-continuous sublane=/tmp/b30-sublane
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import pandas as pd

ROOT = Path(__file__).resolve().parents[2]

AXIS_TOLERANCE_DEG = 5.0
JUMP_M = 1.0


def sideways_steps(traj: pd.DataFrame, step_s: float) -> tuple[np.ndarray, np.ndarray]:
    """(slip across the heading, displacement across the road) of every traffic vehicle's consecutive
    steps [m] (the second NaN where the vehicle is not within AXIS_TOLERANCE_DEG of an axis)."""
    t = traj[traj.role == "traffic"].sort_values(["vehicle_id", "t_s"])
    same = (t.vehicle_id.values[1:] == t.vehicle_id.values[:-1]) & (
        np.abs(np.diff(t.t_s.values) - step_s) < 1e-6)
    dx, dy = np.diff(t.x_m.values)[same], np.diff(t.y_m.values)[same]
    h = np.radians(t.heading_deg.values)
    mean = np.arctan2(np.sin(h[1:]) + np.sin(h[:-1]), np.cos(h[1:]) + np.cos(h[:-1]))[same]
    slip = np.abs(-dx * np.sin(mean) + dy * np.cos(mean))
    axis = np.round(mean / (math.pi / 2)) * (math.pi / 2)
    near = np.abs(np.degrees(mean - axis)) <= AXIS_TOLERANCE_DEG
    across = np.where(near, np.abs(-dx * np.sin(axis) + dy * np.cos(axis)), np.nan)
    return slip, across


def study(name: str, folder: Path, early_s: float, step_s: float) -> dict:
    runs = pd.read_csv(folder / "runs.csv")
    slips, acrosses, worst = [], [], (0.0, "")
    for path in sorted((folder / "trajectories").glob("*.csv")):
        slip, across = sideways_steps(pd.read_csv(path), step_s)
        slips.append(slip)
        acrosses.append(across)
        if len(across) and np.nanmax(np.r_[across, 0.0]) > worst[0]:
            worst = (float(np.nanmax(across)), path.stem)
    slip, across = np.concatenate(slips), np.concatenate(acrosses)
    collided = runs[runs.collided.astype(bool)]
    listing = [
        {k: (None if isinstance(v, float) and math.isnan(v) else v) for k, v in row.items()}
        for row in collided[["seed", "function", "collision_with_id", "collision_with_role", "collision_kind",
                             "steps"]].to_dict("records")]
    early = [r for r in listing if r["steps"] * step_s <= early_s]
    return {
        "study": "lateral_steps", "time": time.strftime("%Y-%m-%dT%H:%M:%S"), "model": name, "folder": str(folder),
        "runs": len(runs), "failed": int(runs.get("status", pd.Series(dtype=str)).ne("ok").sum())
        if "status" in runs else None,
        "trajectory_files": len(slips), "traffic_steps": int(len(slip)),
        "max_slip_m": float(slip.max()) if len(slip) else math.nan,
        "max_across_road_m": float(np.nanmax(across)) if np.isfinite(across).any() else math.nan,
        "worst_run": worst[1],
        "steps_across_1m": int(np.nansum(across >= JUMP_M)), "steps_slip_1m": int(np.sum(slip >= JUMP_M)),
        "removed_at_start": int(runs.removed_at_start.sum()), "reached_goal": int(runs.reached_goal.sum()),
        "left_road": int(runs.left_road.sum()),
        "collided": len(collided), "collided_traffic": int((collided.collision_with_role == "traffic").sum()),
        "collided_obstacle": int((collided.collision_with_role == "obstacle").sum()),
        f"collided_in_first_{early_s:g}_s": len(early), "collisions": listing,
    }


def smoke() -> int:
    """The study of a hand-built batch folder: a traffic car heading along x (0 deg) 1 m per 0.05 s step that
    moves 1.5 m across in its third step, and one run that collided with it at step 30 (1.5 s: early)."""
    with tempfile.TemporaryDirectory(prefix="lateral-steps-") as tmp:
        folder = Path(tmp)
        (folder / "trajectories").mkdir()
        y = [0.0, 0.0, 0.0, 1.5, 1.5]
        pd.DataFrame({"t_s": [0.05 * k for k in range(5)], "vehicle_id": "t0", "role": "traffic",
                      "x_m": [float(k) for k in range(5)], "y_m": y, "heading_deg": 0.0}).to_csv(
            folder / "trajectories" / "s0-linear.csv", index=False)
        pd.DataFrame({"seed": [0, 1], "function": "linear", "collision_with_id": ["t0", ""],
                      "collision_with_role": ["traffic", ""], "collision_kind": ["side", ""], "steps": [30, 400],
                      "collided": [True, False], "removed_at_start": 0, "reached_goal": [False, True],
                      "left_road": False, "status": "ok"}).to_csv(folder / "runs.csv", index=False)
        r = study("smoke", folder, 2.0, 0.05)
    want = {"traffic_steps": 4, "max_across_road_m": 1.5, "steps_across_1m": 1, "collided": 1,
            "collided_traffic": 1, "collided_in_first_2_s": 1, "reached_goal": 1}
    wrong = {k: r[k] for k, v in want.items() if not math.isclose(r[k], v)}
    if wrong:
        print(f"error: smoke study gave {wrong}, not {want}", file=sys.stderr)
        return 1
    print(json.dumps({k: r[k] for k in want}))
    return 0


def main() -> int:
    if sys.argv[1:] == ["--smoke"]:
        return smoke()
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("folders", nargs="+", help="NAME=BATCH_FOLDER")
    p.add_argument("--early", type=float, default=2.0, help="a collision this soon after the start counts as early [s]")
    p.add_argument("--step", type=float, default=0.05)
    p.add_argument("--out", type=Path, default=ROOT / "benchmarks" / "results" / "lateral-steps.jsonl")
    args = p.parse_args()
    records = []
    for spec in args.folders:
        name, folder = spec.split("=", 1)
        record = study(name, Path(folder), args.early, args.step)
        records.append(record)
        for key, value in record.items():
            if key != "collisions":
                print(f"{key:>28}: {value:.4g}" if isinstance(value, float) else f"{key:>28}: {value}")
        for c in record["collisions"]:
            print("   ", c)
    with open(args.out, "a") as f:
        for record in records:
            f.write(json.dumps(record) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
