#!/usr/bin/env python3
"""Regenerate every committed figure, CSV file and generated table of docs/ from the current code (issue 21).

    python tools/regenerate_docs.py              # the fast part: single runs, their figures, every table
    python tools/regenerate_docs.py --all        # and the 50-seed batches and the sensitivity sweep (slow)
    python tools/regenerate_docs.py --only blocks   # only the tables, from the committed results files
    python tools/regenerate_docs.py --list       # what is made, by which command, from which files
    python tools/regenerate_docs.py --all --scratch /tmp/regen   # an interrupted run resumes its batches

Run times on the project's 2 shared cores (load 8-14): the fast part 157 s; each 50-seed batch 3-11 min,
the sweep about 5 min, so ``--all`` takes one to two hours there.

Every run writes into a scratch folder (or, for the paper run, straight into docs/figures, with
``--overwrite``); the files the docs read are copied into the repository: the paper run into docs/figures,
the other runs' results files into docs/data/ (summary.csv for a single run, runs.csv and
comparison.csv for a batch, with their config.toml, whose [provenance] names the commit and
``tree_clean``). Then every generated block of docs/*.md is written from those committed files, so that
tests/test_docs_drift.py can check the blocks against them without running anything. docs/regenerated.toml
records, per output file, the step and command that made it, the commit, whether the tree was clean, and
the file's SHA-256.

A dirty tree (tracked changes outside docs/ and benchmarks/results/) is refused: the outputs must come from
a commit. ``--allow-dirty`` runs anyway and records ``tree_clean = false``.

The timing searches' table and their four figures (docs/figures/paper_timing_pareto_<reading>.png) are made
from the searches' committed logs (docs/timing/*.jsonl.gz) by ``odgpf_sumo.studies.timing_readings``; the
searches themselves (``studies.calibrate``, about 5 min each) are not rerun. The tables of docs/batch.md's
lateral models and docs/method.md's speed laws are written from committed benchmark records
(benchmarks/results/), which the benchmarks append to; they are not rerun either.

Not made here: docs/figures/lidar_scaling.png is a timing figure of ``benchmarks/step_overhead.py --figure``
(a measurement of the machine, not an output of the code).
"""

from __future__ import annotations

import argparse
import hashlib
import importlib.util
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
import tomllib
from pathlib import Path
from typing import Callable, NamedTuple

import pandas as pd

ROOT = Path(__file__).resolve().parents[1]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

# the package from this checkout: after the sys.path insert above (hence E402)
from odgpf_sumo.config import load_config  # noqa: E402  (after the sys.path insert)
from odgpf_sumo.report import collision_tables, paper_comparison, scenario_tables  # noqa: E402  (sys.path)
from odgpf_sumo.studies import road_boundaries, sensitivity, speed_law_grid, timing_readings  # noqa: E402  (sys.path)
from odgpf_sumo.version import git_commit, tree_clean  # noqa: E402  (after the sys.path insert)

MANIFEST = ROOT / "docs" / "regenerated.toml"
RESULTS = Path("docs/data")
SQUARE, TWO_LANE = "networks/square_crossroad", "networks/two_lane_road"
BLOCK = "networks/square_crossroad/two_lane_block.toml"
BATCH = ("--batch", "50", "--no-figures")
SINGLE_FILES = ("summary.csv", "config.toml")
BATCH_FILES = ("runs.csv", "comparison.csv", "config.toml")


class Run(NamedTuple):
    """One ``run_scenario.py`` invocation; ``keep`` is where its results files go in the repository."""
    step: str
    args: tuple[str, ...]
    keep: str
    figure: str = ""
    """A scenario figure (report/scenario_figures.py) drawn from the run, or ''."""

    @property
    def batch(self) -> bool:
        return "--batch" in self.args

    @property
    def files(self) -> tuple[str, ...]:
        return BATCH_FILES if self.batch else SINGLE_FILES


def _scenario_runs() -> list[Run]:
    runs = []
    for s in ("slow_lead", "slalom", "cut_in", "oncoming"):
        net = TWO_LANE if s == "oncoming" else SQUARE
        runs.append(Run("scenarios", (net, "--scenario", s, "--no-figures"), f"{RESULTS}/scenarios/{s}",
                        f"docs/figures/scenarios/{s}.png"))
    batches = {"slow_lead": (SQUARE, "--scenario", "slow_lead", "--traffic", "100"),
               "slow_lead_rb": (SQUARE, "--scenario", "slow_lead", "--traffic", "100", "--road-boundaries"),
               "slalom": (SQUARE, "--scenario", "slalom", "--traffic", "100"),
               "cut_in": (SQUARE, "--scenario", "cut_in", "--traffic", "100"),
               "oncoming": (TWO_LANE, "--scenario", "oncoming", "--traffic-file",
                            f"{TWO_LANE}/oncoming_traffic.rou.xml"),
               "oncoming_random": (TWO_LANE, "--scenario", "oncoming", "--traffic", "20")}
    runs += [Run("scenario-batches", (*args, *BATCH), f"{RESULTS}/scenarios/batch-{name}")
             for name, args in batches.items()]
    return runs


ROAD_BOUNDARY_RUNS = {
    "paper": (SQUARE, "--no-figures"), "block": (SQUARE, "--config", BLOCK, "--no-figures"),
    "traffic": (SQUARE, "--traffic", "100", *BATCH), "block-traffic": (SQUARE, "--config", BLOCK, "--traffic", "100",
                                                                       *BATCH)}
"""docs/paper-comparison.md's road-boundaries runs, each also with ``--road-boundaries`` (``NAME-rb``)."""


def _road_boundary_runs() -> list[Run]:
    runs = []
    for name, args in ROAD_BOUNDARY_RUNS.items():
        step = "road-boundaries-batches" if "--batch" in args else "road-boundaries"
        runs.append(Run(step, args, f"{RESULTS}/road-boundaries/{name}"))
        runs.append(Run(step, (*args, "--road-boundaries"), f"{RESULTS}/road-boundaries/{name}-rb"))
    return runs


TRAFFIC_BATCHES = {
    "traffic100": (SQUARE, "--traffic", "100", "--batch", "2500", "--seed", "0", "--workers", "2", "--no-figures"),
    "traffic300": (SQUARE, "--traffic", "300", "--batch", "50", "--seed", "0", "--workers", "2", "--no-figures"),
    "slow_lead-traffic100": (SQUARE, "--scenario", "slow_lead", "--traffic", "100", "--batch", "50", "--seed", "0",
                             "--workers", "2", "--no-figures"),
    "cut_in-traffic100": (SQUARE, "--scenario", "cut_in", "--traffic", "100", "--batch", "50", "--seed", "0",
                          "--workers", "2", "--no-figures")}
"""Issue 18's batches (docs/batch.md's headline, 2,500 paired seeds, about an hour on an idle 2-core machine;
docs/scenarios.md's slow_lead and cut_in in traffic): collision types, initiators, paired rates, TTC."""


def _traffic_batch_runs() -> list[Run]:
    return [Run("traffic-batches", args, f"{RESULTS}/batches/{name}") for name, args in TRAFFIC_BATCHES.items()]


SPEED_LAW_SCENARIOS = ("paper", "slow_lead", "cut_in")
SPEED_LAW_NAMES = ("constant", "free_distance", "follow")
PREDICT_S = "1"
"""The grid's predict_s [s] (docs/method.md, "Speed laws and prediction in traffic: measured", says why 1 s)."""
SPEED_LAW_GRID = {f"{sc}-{law}{'-predict' if predict else ''}": (
    SQUARE, "--scenario", sc, "--traffic", "100", "--batch", "50", "--seed", "0", "--workers", "2", "--no-figures",
    "--speed-law", law, *(("--predict-s", PREDICT_S) if predict else ()))
    for sc in SPEED_LAW_SCENARIOS for law in SPEED_LAW_NAMES for predict in (False, True)}
"""Issue 19's grid (docs/method.md): each scenario x speed law, without and with predict_s, 50 paired seeds at
100 vehicles; studies.speed_law_grid writes its tables from docs/data/speed-laws/."""
GRID_RESULTS = f"{RESULTS}/speed-laws"


def _speed_law_grid_runs() -> list[Run]:
    return [Run("speed-law-batches", args, f"{GRID_RESULTS}/{name}") for name, args in SPEED_LAW_GRID.items()]


RUNS: list[Run] = ([Run("paper", (SQUARE, "--overwrite"), "docs/figures")] + _scenario_runs() + _road_boundary_runs()
                   + _traffic_batch_runs() + _speed_law_grid_runs())
PAPER_FILES = ("summary.csv", "timeseries.csv", "trajectories.csv", "config.toml", "fig07_total_field.png",
               "fig08_heading.png", "fig09_yaw_rate.png", "fig10_path.png", "fig11_lat_acc.png")
"""What the paper run (``--out docs/figures``) commits; its animation is docs/figures/paper-run.gif."""
GIF = "docs/figures/paper-run.gif"
SENSITIVITY_CSV = "docs/sensitivity.csv"
STEPS = {"paper": False, "timing": False, "scenarios": False, "road-boundaries": False, "sensitivity": True,
         "road-boundaries-batches": True, "scenario-batches": True, "traffic-batches": True,
         "speed-law-batches": True}
"""Every step and whether it is slow (only with --all)."""
NOT_MADE = {"docs/figures/lidar_scaling.png": "benchmarks/step_overhead.py --figure (a timing measurement)"}
"""Committed outputs this script does not make, and what does."""


class Block(NamedTuple):
    """A generated block of a Markdown page: its markers, the committed files it is written from, its text."""
    doc: str
    begin: str
    end: str
    sources: tuple[str, ...]
    render: Callable[[], str]

    @property
    def name(self) -> str:
        """The block's short name: its generator's module (``-m odgpf_sumo.report.X`` or ``-m odgpf_sumo.studies.X``)
        or its marker's name."""
        marker = self.begin.removeprefix("<!-- BEGIN").removesuffix("-->").strip()
        return marker.rsplit(".", 1)[-1] if "python -m" in marker else marker


def _road_boundaries_block() -> str:
    rb = road_boundaries
    d = {name: ROOT / RESULTS / "road-boundaries" / name for name in ROAD_BOUNDARY_RUNS}
    rbd = {name: ROOT / RESULTS / "road-boundaries" / f"{name}-rb" for name in ROAD_BOUNDARY_RUNS}
    return "\n".join([rb.single("Paper scenario (four-lane block)", d["paper"], rbd["paper"]),
                      rb.single("Two-lane block", d["block"], rbd["block"]),
                      rb.batch("Paper scenario in traffic (100 vehicles, seeds 0-49)", d["traffic"], rbd["traffic"]),
                      rb.batch("Two-lane block in traffic (100 vehicles, seeds 0-49)", d["block-traffic"],
                               rbd["block-traffic"])])


def _sensitivity_block() -> str:
    runs = pd.read_csv(ROOT / SENSITIVITY_CSV, keep_default_na=False, na_values=[""])
    return sensitivity.markdown(sensitivity.points_of(runs), load_config(ROOT / SQUARE / "scenario.toml"))


def _script(path: str):
    """A benchmarks/ script as a module (benchmarks/ is no package), for the tables it writes."""
    spec = importlib.util.spec_from_file_location(Path(path).stem, ROOT / path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


ENV_STEP_RESULTS = "benchmarks/results/env-step.jsonl"
"""The Gymnasium environment's cost per step against run_scenario's loop (benchmarks/env_step.py), docs/gym.md."""

LATERAL_TABLES = "benchmarks/studies/lateral_tables.py"
LATERAL_SOURCES = ("benchmarks/results/sublane-cost.jsonl", "benchmarks/results/lateral-steps.jsonl")


def _lateral_block(name: str) -> Callable[[], str]:
    def render() -> str:
        lt = _script(LATERAL_TABLES)
        cost = lt.newest(ROOT / LATERAL_SOURCES[0], "traffic", "lateral_model_cost")
        steps = lt.newest(ROOT / LATERAL_SOURCES[1], "model", "lateral_steps")
        return lt.cost_table(cost, steps) if name == "cost" else lt.collision_table(steps)
    return render


SPEED_LAWS = ("constant", "follow", "free_distance")
SPEED_LAW_RESULTS = "benchmarks/results/speed-laws-slow-lead"
"""docs/method.md's speed-law table: 10-seed slow_lead batches, one per law (their runs.csv are committed)."""


def _speed_laws_block() -> str:
    return _script("benchmarks/studies/speed_laws.py").table(
        [(law, ROOT / SPEED_LAW_RESULTS / law) for law in SPEED_LAWS])


TIMING_LOGS = tuple(f"docs/timing/{r}-seed{s}.jsonl.gz" for r in ("yaw", "cg", "eq4_slip", "eq4_yaw") for s in (1, 2))
TIMING_FIGURES = tuple(f"docs/figures/paper_timing_pareto_{r}.png" for r in ("yaw", "cg", "eq4_slip", "eq4_yaw"))
TIMING_COMMAND = ("-m", "odgpf_sumo.studies.timing_readings", *TIMING_LOGS, "--doc", "docs/paper-comparison.md",
                  "--figures", "docs/figures", "--presets", "docs")
"""The timing searches' table, figures and presets, from their committed logs (docs/timing/)."""


def _timing_block() -> str:
    tr = timing_readings
    searches = tr.load([ROOT / p for p in TIMING_LOGS])
    return tr.block([s._replace(log=s.log.relative_to(ROOT)) for s in searches])  # the paths the doc names


def _collision_block(keep: str) -> Callable[[], str]:
    def render() -> str:
        return collision_tables.tables(ROOT / keep)
    return render


def _speed_law_grid_block(scenario: str | None) -> Callable[[], str]:
    def render() -> str:
        results = ROOT / GRID_RESULTS
        return speed_law_grid.headline(results) if scenario is None else speed_law_grid.tables(results, scenario)
    return render


def _scenario_block(keep: str) -> Callable[[], str]:
    def render() -> str:
        return scenario_tables.tables(ROOT / keep)
    return render


def blocks() -> list[Block]:
    """Every generated block of docs/*.md, with what it is written from."""
    out = [Block("docs/paper-comparison.md", paper_comparison.BEGIN, paper_comparison.END,
                 ("docs/figures/summary.csv", "docs/figures/timeseries.csv", "docs/figures/config.toml"),
                 lambda: paper_comparison.tables(ROOT / "docs" / "figures")),
           Block("docs/paper-comparison.md", sensitivity.BEGIN, sensitivity.END, (SENSITIVITY_CSV,),
                 _sensitivity_block),
           Block("docs/paper-comparison.md", road_boundaries.BEGIN, road_boundaries.END,
                 tuple(f"{r.keep}/{f}" for r in RUNS if r.step.startswith("road-boundaries") for f in r.files
                       if f != "config.toml"), _road_boundaries_block)]
    out += [Block("docs/batch.md", f"<!-- BEGIN GENERATED: python {LATERAL_TABLES} {name} -->",
                  "<!-- END GENERATED -->", LATERAL_SOURCES, _lateral_block(name)) for name in ("cost", "collisions")]
    out.append(Block("docs/method.md", "<!-- BEGIN speed_laws -->", "<!-- END speed_laws -->",
                     tuple(f"{SPEED_LAW_RESULTS}/{law}/runs.csv" for law in SPEED_LAWS), _speed_laws_block))
    out.append(Block("docs/paper-comparison.md", timing_readings.BEGIN, timing_readings.END, TIMING_LOGS,
                     _timing_block))
    out.append(Block("docs/gym.md", "<!-- BEGIN env_step -->", "<!-- END env_step -->", (ENV_STEP_RESULTS,),
                     lambda: _script("benchmarks/env_step.py").table(ROOT / ENV_STEP_RESULTS)))
    for r in RUNS:
        if r.step.startswith("scenario"):
            name = Path(r.keep).name
            block = name.replace("batch-", "batch:") if name.startswith("batch-") else f"single:{name}"
            out.append(Block("docs/scenarios.md", f"<!-- BEGIN {block} -->", f"<!-- END {block} -->",
                             tuple(f"{r.keep}/{f}" for f in r.files if f != "config.toml"), _scenario_block(r.keep)))
        if r.step == "traffic-batches":
            name = Path(r.keep).name
            sources = tuple(f"{r.keep}/{f}" for f in r.files if f != "config.toml")
            if name.startswith("traffic"):  # docs/batch.md: the scenario tables and the collision tables
                out.append(Block("docs/batch.md", f"<!-- BEGIN batch:{name} -->", f"<!-- END batch:{name} -->", sources,
                                 _scenario_block(r.keep)))
                out.append(Block("docs/batch.md", f"<!-- BEGIN collisions:{name} -->",
                                 f"<!-- END collisions:{name} -->",
                                 sources, _collision_block(r.keep)))
            else:  # docs/scenarios.md: a catalogue scenario in traffic, its collision tables
                scenario = name.removesuffix("-traffic100")
                out.append(Block("docs/scenarios.md", f"<!-- BEGIN collisions:{scenario} -->",
                                 f"<!-- END collisions:{scenario} -->", sources, _collision_block(r.keep)))
    # the grid's blocks are written from its committed batches (studies.speed_law_grid reads every folder of
    # docs/data/speed-laws/): those the session's deadline left unrun are not sources until --all makes them
    grid = [r for r in RUNS if r.step == "speed-law-batches" and (ROOT / r.keep / "runs.csv").is_file()]
    for scenario in (None, *SPEED_LAW_SCENARIOS):
        name = scenario or "headline"
        sources = tuple(f"{r.keep}/{f}" for r in grid for f in ("runs.csv", "config.toml")
                        if scenario is None or Path(r.keep).name.startswith(scenario + "-"))
        out.append(Block("docs/method.md", f"<!-- BEGIN speed_law_grid:{name} -->",
                         f"<!-- END speed_law_grid:{name} -->", sources, _speed_law_grid_block(scenario)))
    return out


def block_text(doc_text: str, block: Block) -> str | None:
    """What stands between the block's markers in ``doc_text`` (as ``write_block`` writes it), or None."""
    if block.begin not in doc_text or block.end not in doc_text:
        return None
    return doc_text.split(block.begin, 1)[1].split(block.end, 1)[0].removeprefix("\n")


def command_of(run: Run) -> str:
    out = run.keep if run.step == "paper" else f"SCRATCH/{Path(run.keep).name}"
    return " ".join(["python", "run_scenario.py", *run.args, "--out", out])


def _sha256(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def _call(argv: list[str], log: list[str]) -> None:
    env = {**os.environ, "PYTHONPATH": str(ROOT) + os.pathsep + os.environ.get("PYTHONPATH", "")}
    t = time.monotonic()
    print("$ " + " ".join(argv[1:] if argv[0] == sys.executable else argv), file=sys.stderr, flush=True)
    done = subprocess.run(argv, cwd=ROOT, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    warnings = [line for line in done.stderr.splitlines() if line.startswith(("warning:", "error:"))]
    for line in warnings:
        print("  " + line, file=sys.stderr)
    if done.returncode != 0:
        sys.stderr.write(done.stderr[-4000:])
        raise SystemExit(f"error: {' '.join(argv)} failed (exit status {done.returncode})")
    log.append(f"{time.monotonic() - t:7.1f} s  {' '.join(argv[1:])}")


CODE_PATHS = ("odgpf_sumo", "networks", "run_scenario.py")
"""What a run's results depend on: a batch resumes from runs of another commit only where these are the same."""


def _same_code(batch: Path) -> bool:
    """Whether every run in ``batch``'s journal was recorded by code identical to this checkout's (its commit's
    CODE_PATHS equal HEAD's, and the tree clean): only then may the batch resume from them."""
    commits = set()
    for record in (batch / "journal").glob("s*.json"):
        m = re.search(r"\+g([0-9a-f]{7,40})(\.dirty)?$", json.loads(record.read_text()).get("code_version") or "")
        if not m or m.group(2):
            return False
        commits.add(m.group(1))
    return bool(tree_clean()) and all(
        subprocess.run(["git", "diff", "--quiet", c, "HEAD", "--", *CODE_PATHS], cwd=ROOT).returncode == 0
        for c in commits)


def run_step(step: str, scratch: Path, made: dict[str, dict], log: list[str], record: Callable[[], None]) -> None:
    py = sys.executable
    for run in (r for r in RUNS if r.step == step):
        out = Path(run.keep) if step == "paper" else scratch / Path(run.keep).name  # the paper run: relative to ROOT
        if out.exists() and step != "paper" and not (run.batch and _same_code(out)):
            shutil.rmtree(out)  # a batch resumes in its folder, but never from another code's runs
        _call([py, "run_scenario.py", *run.args, "--out", str(out)], log)
        command = command_of(run)
        keep = ROOT / run.keep
        keep.mkdir(parents=True, exist_ok=True)
        for name in (PAPER_FILES if step == "paper" else run.files):
            if step != "paper":
                shutil.copyfile(out / name, keep / name)
            made[f"{run.keep}/{name}"] = {"step": step, "command": command}
        if run.figure:
            _call([py, "-m", "odgpf_sumo.report.scenario_figures", str(out), str(ROOT / run.figure)], log)
            made[run.figure] = {"step": step, "command": f"python -m odgpf_sumo.report.scenario_figures "
                                                         f"SCRATCH/{Path(run.keep).name} {run.figure}"}
        record()  # after every run: an interrupted regeneration keeps the record of what it made
    if step == "paper":
        _call([py, "-m", "odgpf_sumo", "animate", "docs/figures", "--fps", "10", "--out", GIF], log)
        made[GIF] = {"step": step, "command": f"python -m odgpf_sumo animate docs/figures --fps 10 --out {GIF}"}
    if step == "timing":
        _call([py, *TIMING_COMMAND], log)
        for path in TIMING_FIGURES:
            made[path] = {"step": step, "command": " ".join(("python", *TIMING_COMMAND))}
    if step == "sensitivity":
        _call([py, "-m", "odgpf_sumo.studies.sensitivity", SQUARE, "--csv", SENSITIVITY_CSV], log)
        made[SENSITIVITY_CSV] = {"step": step, "command": f"python -m odgpf_sumo.studies.sensitivity {SQUARE} "
                                                          f"--csv {SENSITIVITY_CSV}"}
    record()


def write_blocks() -> list[str]:
    """Every block whose sources are all in the repository, written; the skipped ones, named."""
    skipped = []
    for b in blocks():
        missing = [s for s in b.sources if not (ROOT / s).is_file()]
        if missing:
            skipped.append(f"{b.doc} {b.begin}: {len(missing)} results files missing (e.g. {missing[0]}): "
                           f"run with --all")
            continue
        paper_comparison.replace_block(ROOT / b.doc, b.render(), b.begin, b.end)
    return skipped


def _toml_str(value) -> str:
    return ("true" if value else "false") if isinstance(value, bool) else json.dumps(value, ensure_ascii=False)


def write_manifest(made: dict[str, dict], commit: str, clean: bool) -> None:
    entries = tomllib.loads(MANIFEST.read_text()) if MANIFEST.is_file() else {}
    entries = {k: v for k, v in entries.items() if (ROOT / k).is_file()}
    for path, entry in made.items():
        entries[path] = {**entry, "git_commit": commit, "tree_clean": clean}
    for path, entry in entries.items():
        entry["sha256"] = _sha256(ROOT / path) if path in made else entry["sha256"]
    lines = ["# Written by tools/regenerate_docs.py: per committed output file, what made it (tests/test_docs_drift.py",
             "# checks each file's SHA-256 against the file, so an output edited by hand or left stale fails).", ""]
    for path in sorted(entries):
        lines.append(f"[{_toml_str(path)}]")
        lines += [f"{k} = {_toml_str(entries[path][k])}" for k in ("step", "command", "git_commit", "tree_clean",
                                                                     "sha256")]
        lines.append("")
    MANIFEST.write_text("\n".join(lines))


def made_at(keep: str) -> str:
    """The commit (7 digits) that made the committed results in ``keep`` (its config.toml's [provenance]), or ''."""
    config = ROOT / keep / "config.toml"
    if not config.is_file():
        return ""
    return str(tomllib.loads(config.read_text()).get("provenance", {}).get("git_commit", ""))[:7]


OLD_TRAFFIC_MODEL = "5d5b98a"
"""The commit at which the committed 50-seed batches were made: before the 2 s continuous lane change of
traffic (``[simulation] lane_change_duration_s``) became the default and before the collision, TTC and
speed columns; their pages say so above each table. ``--all`` remakes them."""


def inventory() -> str:
    lines = ["step (slow: --all only) | command | committed files"]
    for r in RUNS:
        files = PAPER_FILES if r.step == "paper" else r.files
        at = made_at(r.keep) if r.batch else ""
        note = (f" (committed results made at {at}, before the 2 s continuous lane change; rerun with --all)"
                if at == OLD_TRAFFIC_MODEL else "")
        lines.append(f"{r.step}{' (slow)' if STEPS[r.step] else ''} | {command_of(r)} | "
                     + ", ".join(f"{r.keep}/{f}" for f in files) + (f", {r.figure}" if r.figure else "") + note)
    lines.append(f"paper | python -m odgpf_sumo animate docs/figures --fps 10 --out {GIF} | {GIF}")
    lines.append(f"timing | python {' '.join(TIMING_COMMAND)} | {', '.join(TIMING_FIGURES)}")
    lines.append(f"sensitivity (slow) | python -m odgpf_sumo.studies.sensitivity {SQUARE} --csv {SENSITIVITY_CSV} "
                 f"| {SENSITIVITY_CSV}")
    lines += ["", "generated block | written from"]
    lines += [f"{b.doc} {b.begin} | {', '.join(b.sources)}" for b in blocks()]
    lines += ["", "not made here | made by"] + [f"{k} | {v}" for k, v in NOT_MADE.items()]
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python tools/regenerate_docs.py", description=__doc__.splitlines()[0])
    which = p.add_mutually_exclusive_group()
    which.add_argument("--all", action="store_true", help="also the slow steps: the 50-seed batches, the sweep")
    which.add_argument("--only", metavar="STEPS", help="comma list of: fast, blocks, " + ", ".join(STEPS))
    p.add_argument("--allow-dirty", action="store_true", help="run on a tree with uncommitted changes (recorded)")
    p.add_argument("--list", action="store_true", help="print what is made from what, and exit")
    p.add_argument("--scratch", type=Path, metavar="DIR", help="keep the runs here (default: a temporary folder, "
                   "removed); an interrupted batch resumes in it when its runs come from the same code")
    args = p.parse_args(argv)
    if args.list:
        print(inventory())
        return 0
    names = [n.strip() for n in (args.only or "fast").split(",") if n.strip()]
    unknown = [n for n in names if n not in (*STEPS, "fast", "blocks")]
    if unknown:
        print(f"error: unknown step {unknown[0]!r} (fast, blocks, {', '.join(STEPS)})", file=sys.stderr)
        return 2
    steps = [s for s, slow in STEPS.items() if args.all or (not slow and "fast" in names) or s in names]
    clean = bool(tree_clean())
    if steps and not clean and not args.allow_dirty:
        print("error: the tree has uncommitted changes outside docs/ (git status): commit them, or give "
              "--allow-dirty", file=sys.stderr)
        return 2
    t0, log, made = time.monotonic(), [], {}
    commit = git_commit()

    def record() -> None:
        write_manifest(made, commit, clean)

    with tempfile.TemporaryDirectory(prefix="odgpf-regenerate-") as tmp:
        scratch = args.scratch.resolve() if args.scratch else Path(tmp)
        scratch.mkdir(parents=True, exist_ok=True)
        for step in steps:
            run_step(step, scratch, made, log, record)
    skipped = write_blocks()
    record()
    for line in log:
        print(line, file=sys.stderr)
    for line in skipped:
        print(f"warning: block not written: {line}", file=sys.stderr)
    print(f"regenerated {len(made)} files and {len(blocks()) - len(skipped)} blocks in "
          f"{time.monotonic() - t0:.0f} s (steps: {', '.join(steps) or 'none'})", file=sys.stderr)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
