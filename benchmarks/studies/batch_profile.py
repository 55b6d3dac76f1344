#!/usr/bin/env python3
"""Where a batch's CPU time goes, by stage: each source tree's own command line under cProfile.

    python benchmarks/studies/batch_profile.py --tree A=DIR --tree B=DIR [--seeds 8] [--traffic 100]
        [--tree-network NAME=FOLDER] [--record FILE]

Runs ``TREE/run_scenario.py TREE/networks/square_crossroad --traffic N --batch K --workers 1
--no-figures`` with PYTHONPATH=TREE plus a folder holding a ``sitecustomize.py`` that profiles every
Python process of the batch (the parent and its worker) with ``cProfile`` timed by
``time.process_time`` (CPU time), and prints one JSON line per tree: the CPU seconds of each stage (the
cumulative time of the function that does it, in the parent or the worker; a stage a tree does not
have is absent). The profiler inflates Python-heavy stages more than SUMO's own C++ (it times each
Python call), so compare the trees stage by stage, not with batch_throughput.py's totals. SUMO and
duarouter binaries that run as subprocesses (the first-start check, the calibration) are not profiled.
Used for docs/performance.md, "Batch CPU per run (issue 22)".
"""

from __future__ import annotations

import argparse
import glob
import json
import os
import pstats
import subprocess
import sys
import tempfile
from pathlib import Path

SITECUSTOMIZE = '''
import os, sys
d = os.environ.get("ODGPF_PROFILE_DIR")
if d:
    import atexit, cProfile, time
    _p = cProfile.Profile(time.process_time)
    _p.enable()
    def _dump():
        _p.disable()
        role = "worker" if any("batch.child" in a for a in sys.orig_argv) else "parent"
        _p.dump_stats(os.path.join(d, f"{role}-{os.getpid()}.prof"))
    atexit.register(_dump)
'''

STAGES = {  # stage -> (process, (file suffix, function name) alternatives: the trees' names for it)
    "worker_total": ("worker", ()),
    "parent_total": ("parent", ()),
    "imports": ("worker", (("_bootstrap>", "_find_and_load"),)),
    "numba_cache_loads": ("worker", (("numba/core/caching.py", "load_overload"),)),
    "warm_ups": ("worker", (("batch/tasks.py", "warm_up_task"),)),
    "runs": ("worker", (("batch/tasks.py", "run_task"),)),
    "trip_files": ("worker", (("sumo/traffic.py", "random_trips"),)),
    "trip_files_rewrite": ("worker", (("xml/etree/ElementTree.py", "tostring"),)),
    "sumo_step": ("worker", (("~", "<built-in method libsumo._libsumo.simulation_step>"),)),
    "sumo_load": ("worker", (("~", "<built-in method libsumo._libsumo.simulation_load>"),)),
    "sumo_save_state": ("worker", (("~", "<built-in method libsumo._libsumo.simulation_saveState>"),)),
    "episodes": ("worker", (("episode.py", "run_episode"),)),
    "clear_start": ("worker", (("traffic.py", "clear_start"), ("in_traffic.py", "clear_start"),
                               ("sim/context.py", "clear_start"))),
    "parent_imports": ("parent", (("_bootstrap>", "_find_and_load"),)),
    "parent_placement": ("parent", (("sim/scenario.py", "place_for"), ("sumo/network.py", "place_scenario"))),
    "parent_calibration": ("parent", (("sumo/traffic.py", "free_flow_trip_time_s"),)),
    "parent_first_start_check": ("parent", (("batch/orchestrate.py", "check_first_start"),)),
    "parent_run_batch": ("parent", (("batch/orchestrate.py", "run_batch"),)),
}


def _stage_s(stats: dict[str, pstats.Stats], process: str, names: tuple) -> float | None:
    found = None
    for st in stats.get(process, []):
        for (filename, _, function), (_, _, _, cumulative, _) in st.stats.items():
            if any(filename.endswith(suffix) and function == name for suffix, name in names):
                found = (found or 0.0) + cumulative
    return found


def profile(name: str, tree: Path, network: Path, args: argparse.Namespace) -> dict[str, object]:
    with tempfile.TemporaryDirectory(prefix="odgpf-profile-") as tmp:
        hook, prof, out = Path(tmp, "hook"), Path(tmp, "prof"), Path(tmp, "out")
        hook.mkdir()
        prof.mkdir()
        (hook / "sitecustomize.py").write_text(SITECUSTOMIZE)
        env = dict(os.environ, PYTHONPATH=f"{tree}{os.pathsep}{hook}", ODGPF_PROFILE_DIR=str(prof))
        command = [sys.executable, str(tree / "run_scenario.py"), str(network), "--traffic", str(args.traffic),
                   "--batch", str(args.seeds), "--workers", "1", "--no-figures", "--out", str(out)]
        done = subprocess.run(command, env=env, cwd=tree, capture_output=True, text=True)
        if done.returncode != 0:
            raise SystemExit(f"error: {name}'s batch failed: {done.stderr.strip()[-400:]}")
        stats: dict[str, list[pstats.Stats]] = {}
        for f in glob.glob(str(prof / "*.prof")):
            stats.setdefault(Path(f).name.split("-")[0], []).append(pstats.Stats(f))
        runs = len((out / "runs.csv").read_text().splitlines()) - 1
    row: dict[str, object] = {"tree": name, "path": str(tree), "network": str(network), "runs": runs,
                              "seeds": args.seeds, "traffic": args.traffic}
    for stage, (process, names) in STAGES.items():
        value = (sum(st.total_tt for st in stats.get(process, [])) if not names
                 else _stage_s(stats, process, names))
        if value is not None:
            row[f"{stage}_s"] = round(value, 3)
    return row


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--tree", action="append", default=[], metavar="NAME=DIR", required=True)
    p.add_argument("--tree-network", action="append", default=[], metavar="NAME=FOLDER")
    p.add_argument("--seeds", type=int, default=8)
    p.add_argument("--traffic", type=int, default=100)
    p.add_argument("--record", type=Path)
    p.add_argument("--smoke", action="store_true", help="this checkout only, 1 seed at 5 vehicles, no record")
    if "--smoke" in sys.argv[1:]:
        sys.argv[1:] = ["--tree", f"this={Path(__file__).resolve().parents[2]}", "--seeds", "1", "--traffic", "5"]
    args = p.parse_args()
    networks = dict(t.split("=", 1) for t in args.tree_network)
    for text in args.tree:
        name, _, path = text.partition("=")
        tree = Path(path).resolve()
        network = Path(networks.get(name, tree / "networks" / "square_crossroad")).resolve()
        line = json.dumps(profile(name, tree, network, args))
        print(line, flush=True)
        if args.record:
            with open(args.record, "a", encoding="utf-8") as f:
                f.write(line + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
