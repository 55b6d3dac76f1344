"""Every script in benchmarks/ runs with ``--smoke`` (issue 21): a refactor that breaks a benchmark fails here.

Each script runs in its own process, as a reader would start it (``python benchmarks/X.py --smoke``), at toy
sizes (seconds each); its output must be what the script prints for real (a JSON line with the keys the
docs' tables read, or its table), and nothing may be written into ``benchmarks/results/``.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
BENCHMARKS = ROOT / "benchmarks"

EXPECTED: dict[str, tuple[str, ...]] = {
    "batch_throughput.py": ("runs_per_hour", "parallel_efficiency", "cpu_share"),
    "compare_results.py": (),
    "episode_cpu.py": ("code", "us_per_step"),
    "env_step.py": ("kind", "loop_best_us", "env_best_us", "overhead_us_per_step"),
    "lidar_scaling.py": ("kind", "fast_scan_us"),
    "memory_checks.py": ("kind", "traced_peak_kib"),
    "stage_timing.py": ("kind", "us_per_step"),
    "step_overhead.py": ("kind", "level"),
    "tables.py": (),
    "studies/profile_episode.py": (),
    "studies/sublane_cost.py": (),
    "studies/sumo_side.py": ("kind", "bare_us_per_step"),
    "ab_table.py": (),
    "calibrate_optimiser.py": ("optimiser", "evaluations", "best_score", "cpu_s"),
    "cpu_clock.py": ("kind", "vehicles", "us_per_call"),
    "kernel_args.py": ("kind", "name", "ns_per_call"),
    "perception_step.py": ("code", "us_per_step"),
    "ttc_cost.py": ("kind", "vehicles", "us_per_call"),
    "studies/batch_profile.py": ("tree", "runs", "worker_total_s", "parent_total_s"),
    "studies/lateral_steps.py": ("traffic_steps", "max_across_road_m", "steps_across_1m", "collided_in_first_2_s"),
    "studies/lateral_tables.py": (),
    "studies/loop_ab.py": ("kind", "old_us_per_step", "new_us_per_step", "median_ratio_new_over_old"),
    "studies/speed_laws.py": (),
    "studies/predict_readings.py": ("reading", "function", "hit_passing"),
}
"""Each benchmark script, and the keys of the first JSON line it prints to stdout (none: not a JSON printer)."""


def test_every_benchmark_script_is_listed():
    found = {str(p.relative_to(BENCHMARKS)) for p in BENCHMARKS.rglob("*.py")}
    assert found == set(EXPECTED), "add the new benchmark to EXPECTED (and give it a --smoke mode)"


def _results_listing() -> dict[str, float]:
    return {str(p): p.stat().st_mtime for p in (BENCHMARKS / "results").rglob("*")}


@pytest.mark.sumo
@pytest.mark.parametrize("script", sorted(EXPECTED))
def test_benchmark_smoke(script, tmp_path):
    before = _results_listing()
    env = {**os.environ, "PYTHONPATH": str(ROOT) + os.pathsep + os.environ.get("PYTHONPATH", "")}
    done = subprocess.run([sys.executable, str(BENCHMARKS / script), "--smoke"], cwd=tmp_path, env=env,
                          capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, f"{script} --smoke failed:\n{done.stderr[-3000:]}"
    assert done.stdout.strip(), f"{script} --smoke printed nothing"
    keys = EXPECTED[script]
    if keys:
        first = json.loads(next(line for line in done.stdout.splitlines() if line.startswith("{")))
        assert set(keys) <= set(first), f"{script}: {sorted(set(keys) - set(first))} missing from {first}"
    assert _results_listing() == before, f"{script} --smoke wrote into benchmarks/results/"
    assert not any(tmp_path.iterdir()), f"{script} --smoke wrote into its working folder"


def test_stage_timing_names_resolve():
    """Every stage the per-stage timers wrap exists in the package, where the loop calls it (the names moved to
    core/drive.py, then the bicycle step to the one step loop, sim/rollout.py)."""
    sys.path.insert(0, str(BENCHMARKS))
    try:
        from stage_timing import STAGES, _resolve
    finally:
        sys.path.remove(str(BENCHMARKS))
    for _, module, attr in STAGES:
        owner, leaf = _resolve(module, attr)
        assert callable(getattr(owner, leaf))
    drive = {n: _resolve(m, a)[0].__name__ for n, m, a in STAGES if n in ("target_bearing", "steering_command",
                                                                          "bicycle_step")}
    assert drive == {"target_bearing": "odgpf_sumo.core.drive", "steering_command": "odgpf_sumo.core.drive",
                     "bicycle_step": "odgpf_sumo.sim.rollout"}
