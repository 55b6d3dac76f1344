#!/usr/bin/env python3
"""Batch throughput: paired runs in random traffic on 2 workers, against 1 worker in the same invocation.

    python benchmarks/batch_throughput.py [--seeds K] [--traffic N] [--workers W]
    python benchmarks/batch_throughput.py --smoke     # seconds: 1 seed x linear, 10 vehicles (checks that it runs)

Runs K seeds x the four functions (each seed: one warm-up, four runs) with
about N surrounding vehicles on square_crossroad, first on W worker processes
and then on one, each batch into a fresh folder, and prints one JSON line:
runs_per_hour (on W workers), workers, traffic, parallel_efficiency (the W-worker
rate over W times the 1-worker rate), and the measured details: cpu_share is
the CPU time of the batch's processes over wall time x workers, near 1 when
the batch had its cores to itself, lower when other work took them. The wall time
is the whole of run_batch: starting the workers, generating each seed's trips,
the warm-ups, the runs, writing the journal, runs.csv and comparison.csv
(figures are left out). The demand calibration before it is timed apart.
cpu_s_per_run is the CPU seconds of this process and its workers over the runs.

A/B between source trees (CPU time, alternated, for a busy machine):

    python benchmarks/batch_throughput.py --tree A=/path/to/old --tree B=/path/to/new [--rounds 4]
        [--seeds K] [--traffic N] [--workers W] [--record FILE]

A tree may appear twice under two names, one of them on another network
(``--tree old-net=DIR --tree-network old-net=NETWORK_FOLDER``).
Each round runs, for every tree in turn (the order alternates round by round),
that tree's own command line, ``python TREE/run_scenario.py TREE/networks/square_crossroad
--traffic N --batch K --workers W --no-figures --out TMP``, with PYTHONPATH=TREE, and prints
one JSON line per batch: cpu_s_per_run is the CPU time (user + system) of that
command and all its descendants that were waited for (resource.getrusage(RUSAGE_CHILDREN)
before and after; the batch's worker processes are joined, so they count) over the
rows of its runs.csv. It includes the process start, the imports, the demand's
calibration, the first-start check, the workers' start and every warm-up and run:
everything a user's batch costs. --record appends the lines to FILE.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import resource
import subprocess
import sys
import tempfile
import time
from dataclasses import replace
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from odgpf_sumo.batch.orchestrate import BatchRequest, run_batch  # noqa: E402  (after the sys.path insert)
from odgpf_sumo.batch.tasks import BatchSpec  # noqa: E402  (after the sys.path insert)
from odgpf_sumo.config import AttractiveKind, load_config  # noqa: E402  (after the sys.path insert)
from odgpf_sumo.sim.driver import RunSetup  # noqa: E402  (after the sys.path insert)
from odgpf_sumo.sim.scenario import place_scenario  # noqa: E402  (after the sys.path insert)
from odgpf_sumo.sim.traffic import CACHE_DIR, build_demand  # noqa: E402  (after the sys.path insert)
from odgpf_sumo.sumo.network import find_network, read_road_network  # noqa: E402  (after the sys.path insert)

NETWORK = ROOT / "networks" / "square_crossroad"


def _cpu_s() -> float:
    """CPU time of this process and of its finished children (the workers) [s]."""
    own, children = resource.getrusage(resource.RUSAGE_SELF), resource.getrusage(resource.RUSAGE_CHILDREN)
    return own.ru_utime + own.ru_stime + children.ru_utime + children.ru_stime


def _batch(setup, seeds: int, workers: int, out: Path,
           functions: tuple[str, ...] = tuple(k.value for k in AttractiveKind)) -> tuple[float, int, int, float, float]:
    """Wall time [s], runs, failures, the CPU share (CPU seconds over wall seconds x workers;
    well below 1 when something else on the machine took the cores) and the CPU seconds."""
    request = BatchRequest(BatchSpec(setup), functions, 0, seeds, out, workers=workers, progress=False,
                           figures=False)
    cpu0, t0 = _cpu_s(), time.perf_counter()
    outcome = run_batch(request)
    wall = time.perf_counter() - t0
    cpu = _cpu_s() - cpu0
    return wall, outcome.ran, outcome.failures, cpu / (wall * workers), cpu


def _children_cpu_s() -> float:
    """CPU time of this process's finished (waited-for) descendants [s]."""
    children = resource.getrusage(resource.RUSAGE_CHILDREN)
    return children.ru_utime + children.ru_stime


def _tree_batch(name: str, tree: Path, args: argparse.Namespace, out: Path, network: Path | None = None
                ) -> dict[str, object]:
    """One batch by ``tree``'s own command line (on ``network``, default the tree's square_crossroad);
    its CPU time per run."""
    network = network or tree / "networks" / "square_crossroad"
    command = [sys.executable, str(tree / "run_scenario.py"), str(network),
               "--traffic", str(args.traffic), "--batch", str(args.seeds), "--workers", str(args.workers),
               "--no-figures", "--out", str(out)]
    env = dict(os.environ, PYTHONPATH=str(tree))
    load_before = os.getloadavg()[0]
    cpu0, t0 = _children_cpu_s(), time.perf_counter()
    done = subprocess.run(command, env=env, cwd=tree, capture_output=True, text=True)
    wall, cpu = time.perf_counter() - t0, _children_cpu_s() - cpu0
    if done.returncode != 0:
        raise SystemExit(f"error: {name}'s batch failed ({done.returncode}): {done.stderr.strip()[-500:]}")
    lines = (out / "runs.csv").read_text().splitlines()
    runs = len(lines) - 1
    failed = sum(",failed," in line for line in lines[1:])
    commit = subprocess.run(["git", "-C", str(tree), "rev-parse", "--short", "HEAD"], capture_output=True,
                            text=True).stdout.strip()
    return {"tree": name, "path": str(tree), "commit": commit, "network": str(network),
            "cpu_s_per_run": round(cpu / runs, 4),
            "cpu_s": round(cpu, 2), "wall_s": round(wall, 2), "runs": runs, "failed": failed,
            "runs_per_hour": round(runs / wall * 3600.0), "workers": args.workers, "traffic": args.traffic,
            "seeds": args.seeds, "cpus": os.cpu_count(), "load_average_before": round(load_before, 2),
            "python": platform.python_version()}


def alternate(trees: list[tuple[str, Path]], args: argparse.Namespace) -> int:
    networks = dict(args.tree_network)
    """``args.rounds`` rounds; in each every tree runs one batch, the order reversed every other round."""
    rows = []
    with tempfile.TemporaryDirectory(prefix="odgpf-bench-ab-") as tmp:
        for round_ in range(1, args.rounds + 1):
            order = trees if round_ % 2 else trees[::-1]
            for name, tree in order:
                row = {"round": round_, **_tree_batch(name, tree, args, Path(tmp) / f"{name}-{round_}",
                                                      networks.get(name))}
                rows.append(row)
                line = json.dumps(row)
                print(line, flush=True)
                if args.record:
                    with open(args.record, "a", encoding="utf-8") as f:
                        f.write(line + "\n")
    for name, _ in trees:
        mine = sorted(r["cpu_s_per_run"] for r in rows if r["tree"] == name)
        print(f"{name}: CPU s per run best {mine[0]:.3f}, median {mine[len(mine) // 2]:.3f} "
              f"({', '.join(f'{v:.3f}' for v in mine)})")
    return 0


def _tree(text: str) -> tuple[str, Path]:
    name, sep, path = text.partition("=")
    if not sep or not name or not Path(path, "run_scenario.py").is_file():
        raise argparse.ArgumentTypeError(f"--tree takes NAME=FOLDER, a source tree with run_scenario.py; got {text!r}")
    return name, Path(path).resolve()


def _network(text: str) -> tuple[str, Path]:
    name, sep, path = text.partition("=")
    if not sep or not name or not Path(path).is_dir():
        raise argparse.ArgumentTypeError(f"--tree-network takes NAME=FOLDER, a network folder; got {text!r}")
    return name, Path(path).resolve()


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--seeds", type=int, default=16, help="traffic seeds per batch (x 4 functions)")
    p.add_argument("--traffic", type=int, default=100, help="surrounding vehicles")
    p.add_argument("--workers", type=int, default=2, help="workers of the parallel batch")
    p.add_argument("--tree", type=_tree, action="append", default=[], metavar="NAME=FOLDER",
                   help="A/B: a source tree to run by its own run_scenario.py (give two or more)")
    p.add_argument("--tree-network", type=_network, action="append", default=[], metavar="NAME=FOLDER",
                   help="A/B: run tree NAME on this network folder instead of its own square_crossroad "
                        "(e.g. old code on the new network, to tell the network's cost from the code's)")
    p.add_argument("--rounds", type=int, default=4, help="A/B rounds (each tree once per round)")
    p.add_argument("--record", type=Path, help="A/B: append each JSON line to this file")
    p.add_argument("--smoke", action="store_true",
                   help="1 seed, the linear function, 10 vehicles, the two batches in a "
                   "temporary folder: checks that it runs, measures nothing worth keeping")
    args = p.parse_args()
    if args.smoke:
        args.seeds, args.traffic = 1, 10
    if args.tree:
        return alternate(args.tree, args)
    config = load_config(NETWORK / "scenario.toml")
    config = replace(config, traffic=replace(config.traffic, vehicles=args.traffic))
    net_file = find_network(NETWORK).resolve()
    placement = place_scenario(read_road_network(net_file), config.scenario, config.vehicle)
    load_before = os.getloadavg()[0]  # other work on the machine lowers both rates
    with tempfile.TemporaryDirectory(prefix="odgpf-bench-") as tmp:
        t0 = time.perf_counter()
        setup = RunSetup(net_file, placement, config, build_demand(net_file, config, Path(tmp).resolve() / CACHE_DIR))
        calibration_s = time.perf_counter() - t0
        functions = ("linear",) if args.smoke else tuple(k.value for k in AttractiveKind)
        wall_w, runs_w, failed_w, share_w, cpu_w = _batch(setup, args.seeds, args.workers,
                                                          Path(tmp) / f"w{args.workers}", functions)
        wall_1, runs_1, failed_1, share_1, cpu_1 = _batch(setup, args.seeds, 1, Path(tmp) / "w1", functions)
    rate_w = runs_w / wall_w * 3600.0
    rate_1 = runs_1 / wall_1 * 3600.0
    print(json.dumps({
        "runs_per_hour": round(rate_w),
        "workers": args.workers,
        "traffic": args.traffic,
        "parallel_efficiency": round(rate_w / (args.workers * rate_1), 3),
        "runs": runs_w,
        "cpu_s_per_run": round(cpu_w / runs_w, 4),
        "cpu_s_per_run_1_worker": round(cpu_1 / runs_1, 4),
        "failed": failed_w + failed_1,
        "wall_s": round(wall_w, 2),
        "cpu_share": round(share_w, 3),
        "runs_per_hour_1_worker": round(rate_1),
        "wall_s_1_worker": round(wall_1, 2),
        "cpu_share_1_worker": round(share_1, 3),
        "calibration_s": round(calibration_s, 2),
        "cpus": os.cpu_count(),
        "load_average_before": round(load_before, 2),
        "python": platform.python_version(),
    }))
    return 0


if __name__ == "__main__":
    sys.exit(main())
