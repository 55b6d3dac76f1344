"""A batch: seeds S..S+K-1 x the chosen functions, in identical traffic per seed (a paired design).

``run_batch`` checks that the output folder can take the batch, runs what the
journal does not hold yet (on local worker processes or a Dask cluster), keeps
runs.csv current as runs finish (with ``keep_trajectories``, each run's
trajectories as trajectories/<run_id>.csv beside it), and, once every run is
there, writes comparison.csv and the figures.
"""

from __future__ import annotations

import hashlib
import re
import shutil
import signal
import tempfile
import threading
import time
from contextlib import contextmanager
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Callable, cast

from tqdm import tqdm

from odgpf_sumo.atomic import atomic_write_text
from odgpf_sumo.batch.compare import comparison_frame
from odgpf_sumo.batch.io import STATUS_FAILED, Journal, RunsTable
from odgpf_sumo.batch.pool import run_local
from odgpf_sumo.batch.tasks import TRAJECTORIES_KEY, BatchSpec
from odgpf_sumo.config import Config, config_to_dict, config_to_toml, lane_change_duration_in
from odgpf_sumo.config.tomlio import dict_to_toml
from odgpf_sumo.errors import UserError
from odgpf_sumo.report.tables import frame_to_csv
from odgpf_sumo.report.validity import collision_warnings, traffic_warnings
from odgpf_sumo.sim.traffic import START_CLEARANCE_M, START_HORIZON_S
from odgpf_sumo.sim.trajectories import Trajectories
from odgpf_sumo.sumo.network import check_sumo_starts
from odgpf_sumo.sumo.traffic import GENERATOR_VERSION
from odgpf_sumo.version import code_version, provenance, with_provenance

RUNS_CSV = "runs.csv"
COMPARISON_CSV = "comparison.csv"
CONFIG_TOML = "config.toml"
TRAJECTORIES_DIR = "trajectories"
"""With keep_trajectories, each run's trajectories.csv goes here as <run_id>.csv (trajectory_file)."""

REWRITE_INTERVAL_S = 1.0
"""runs.csv is rewritten at most this often while runs finish (and always at the end);
the journal holds every finished run at once."""


@dataclass(frozen=True)
class BatchRequest:
    """One batch as the command line asked for it."""

    spec: BatchSpec
    functions: tuple[str, ...]
    first_seed: int
    count: int
    out_dir: Path
    workers: int = 1
    scheduler: str | None = None
    dask_security: str | None = None
    retry_failed: bool = False
    progress: bool = True
    figures: bool = True
    header: str = ""
    command: str = ""
    """What started the batch, for ``[provenance]`` (the command line, or the API call; '' this process's)."""

    @property
    def seeds(self) -> range:
        return range(self.first_seed, self.first_seed + self.count)

    @property
    def config(self) -> Config:
        return self.spec.setup.config


@dataclass(frozen=True)
class BatchOutcome:
    planned: int
    done_before: int
    ran: int
    failures: int
    complete: bool
    warnings: tuple[str, ...] = ()
    """Why the batch may not be the experiment it claims to be (e.g. traffic never in lidar range)."""


def trajectory_file(out_dir: Path, run_id: str) -> Path:
    """Where a batch keeps one run's trajectories: trajectories/<run_id>.csv (s<seed>-<function>; a
    character a file name should not hold, such as module:attr's colon, becomes "_")."""
    return out_dir / TRAJECTORIES_DIR / (re.sub(r"[^A-Za-z0-9_.-]", "_", run_id) + ".csv")


def _write_trajectories(out_dir: Path, row: dict[str, object]) -> None:
    """The run's trajectories (popped from ``row``) as trajectories.csv's columns, atomically."""
    trajectories = cast("Trajectories | None", row.pop(TRAJECTORIES_KEY, None))  # what the task put there
    if trajectories is None:
        return
    import pandas as pd  # noqa: PLC0415  (pandas: heavy, only for trajectories)

    frame = pd.DataFrame(trajectories.columns())
    frame.insert(0, "function", str(row["function"]))
    atomic_write_text(trajectory_file(out_dir, str(row["run_id"])), frame_to_csv(frame))


_NEUTRAL_DEFAULTS = {"metrics": config_to_dict(Config())["metrics"]}
"""Sections that were not configuration when older batch folders were written, at their defaults."""

_NEUTRAL_KEYS = {section: {k: v for k, v in config_to_dict(Config())[section].items() if k in keys}
                 for section, keys in (("scenario", ("stopped_end_s",)), ("field", ("predict_s",)),
                                       ("controller", ("speed_law", "brake_decel_mps2", "free_margin_m",
                                                       "max_jerk_mps3", "idm_time_gap_s", "idm_min_gap_m",
                                                       "idm_max_accel_mps2", "idm_comfort_decel_mps2",
                                                       "idm_exponent")))}
"""Keys added to existing sections since older batch folders were written, at their defaults (popped)."""


def fingerprint(request: BatchRequest) -> str:
    """What must match for runs to belong to one batch: network, configuration but the seed and the
    functions, demand, additional files, and each user function's module:attr and module source."""
    setup = request.spec.setup
    config = replace(setup.config, simulation=replace(setup.config.simulation, seed=0))
    # the functions run are per row (the journal's keys); [run] and the additional files' paths are left
    # out, so that a batch folder from before they were configuration keys still resumes
    sections = {k: v for k, v in config_to_dict(config).items() if k != "run"}
    if not sections["simulation"].get("additional_files"):
        sections["simulation"].pop("additional_files", None)
    if sections["field"].get("tie_side") == "left":  # the rule before tie_side was a key: such folders resume
        sections["field"].pop("tie_side")
    # a batch's runs are in traffic: the lane change they use (lane_change_duration_in's), and the start clearance
    # over the first START_HORIZON_S, make them differ from those of the folders from before: these do not resume
    sections["simulation"]["lane_change_duration_s"] = lane_change_duration_in(config.simulation, traffic=True)
    sections["start_clearance"] = {"clearance_m": START_CLEARANCE_M, "horizon_s": START_HORIZON_S}
    # a section (or key) added since leaves the fingerprint alone at its defaults: an unfinished batch resumes
    for name, default in _NEUTRAL_DEFAULTS.items():
        if sections.get(name) == default:
            sections.pop(name)
    for name, keys in _NEUTRAL_KEYS.items():
        for key, value in keys.items():
            if sections.get(name, {}).get(key) == value:
                sections[name].pop(key)
    # route_files was route_file, one string, the files comma-joined: written so, an unfinished batch resumes
    sections["traffic"] = {("route_file" if k == "route_files" else k): ",".join(v) if k == "route_files" else v
                           for k, v in sections["traffic"].items()}
    h = hashlib.sha256()
    h.update(dict_to_toml(sections).encode())
    for f in request.spec.functions:
        if f.builtin is None:
            kind = ("controller",) if getattr(f, "is_controller", False) else ()  # a user controller (core.control)
            h.update(repr((f.name, f.reference, f.source_sha256) + kind).encode())
    h.update(setup.net_file.read_bytes())
    d = setup.demand
    if d is None:  # as BatchSpec.traffic: check_batch_options asks for traffic
        raise ValueError("a batch's run setup has no traffic demand")
    h.update(repr((d.label, d.vehicles, d.period_s, d.begin_s, d.end_s, d.min_distance_m, GENERATOR_VERSION)).encode())
    for route_file in d.route_files:
        h.update(route_file.read_bytes())
    if d.allow_fringe:
        h.update(b"allow-fringe")
    for additional in setup.additional_files:
        h.update(additional.read_bytes())
    return h.hexdigest()


class _Unwritable(Exception):
    """A results file of the batch could not be written (``_recording``): the batch stops."""

    def __init__(self, folder: Path, exc: OSError) -> None:
        super().__init__(f"cannot write in {folder} ({exc.strerror or exc})")


@contextmanager
def _recording(folder: Path):
    """An OSError while the batch writes into ``folder`` becomes ``_Unwritable`` naming that folder."""
    try:
        yield
    except OSError as exc:
        raise _Unwritable(folder, exc) from exc


def _stopped(error: _Unwritable, recorded: int, planned: int) -> UserError:
    """The one error line of a batch stopped by an unwritable folder."""
    return UserError(f"{error}: the batch stopped; {recorded} of {planned} runs are recorded and kept; "
                     f"run the same command again, once the folder can be written, to complete it")


@contextmanager
def _terminate_as_interrupt():
    """SIGTERM ends the batch like Ctrl-C: finished rows are written out first."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return

    def handler(signum, frame):  # the signal API
        raise KeyboardInterrupt

    previous = signal.signal(signal.SIGTERM, handler)
    try:
        yield
    finally:
        signal.signal(signal.SIGTERM, previous)


def _progress(request: BatchRequest, total: int, initial: int):
    return tqdm(total=total, initial=initial, unit="run", desc="batch", disable=not request.progress or None,
                dynamic_ncols=True)


def check_first_start(request: BatchRequest) -> None:
    """SUMO started once, in a subprocess, as the first seed's warm-up and runs start it (that seed's demand, the
    additional files, the warm-up's and the runs' options), so that an input every run would fail on (a route
    or additional file naming an unknown route, edge or vType, a step SUMO refuses) ends the batch with one
    error line before its first run and before anything is written. A random demand's trips of that seed
    are made in a temporary folder and then cached where the workers look for them."""
    setup, seed = request.spec.setup, request.first_seed
    if setup.demand is None:
        return
    with tempfile.TemporaryDirectory(prefix="odgpf-first-start-") as tmp:
        probe = setup if setup.demand.route_files else replace(setup, demand=replace(setup.demand, cache_dir=Path(tmp)))
        demand = [p.name for p in setup.demand.route_files] or [f"seed {seed}'s random trips"]
        names = [*demand, *(p.name for p in setup.additional_files)]
        what = f"{setup.net_file} with {', '.join(names)}"
        short = setup.short_demand(setup.config.traffic.warmup_s)  # the trips the first warm-up starts on
        check_sumo_starts(probe.sumo_args(seed, setup.config.traffic.warmup_step_s, short=short),
                          f"{what} (the warm-up)")
        check_sumo_starts(probe.run_args(seed, "check", short=short), what)
        if probe is not setup and setup.demand.cache_dir is not None:
            for made in Path(tmp).rglob("*.trips.xml"):
                target = setup.demand.cache_dir / made.relative_to(tmp)
                if not target.is_file():
                    target.parent.mkdir(parents=True, exist_ok=True)
                    shutil.copyfile(made, target)


def run_batch(request: BatchRequest, on_ready: Callable[[], None] | None = None) -> BatchOutcome:
    """Run what is missing of ``request``; write runs.csv (and, when complete, the comparison).
    ``on_ready`` is called once the inputs are checked (``check_first_start``) and the folder taken."""
    out = request.out_dir
    journal = Journal(out, fingerprint(request))
    journal.check()
    executor = None
    if request.scheduler is not None:
        from odgpf_sumo.batch.dask_executor import DaskExecutor  # noqa: PLC0415  (dask: the [distributed] extra)

        # a bad address fails before anything is written
        executor = DaskExecutor(request.scheduler, request.dask_security).open()
    try:
        check_first_start(request)  # after the scheduler's check: it caches the first seed's trips in the folder
        try:
            with _recording(journal.folder):
                journal.open(provenance(request.spec.setup.net_file, command=request.command))
            with _recording(out):
                atomic_write_text(out / CONFIG_TOML, with_provenance(config_to_toml(request.config, request.header),
                                                                     provenance(request.spec.setup.net_file,
                                                                                command=request.command)))
        except _Unwritable as exc:
            raise UserError(str(exc)) from None
        if on_ready is not None:
            on_ready()
        table = RunsTable(request.functions)
        recorded_by = code_version()
        planned = {(s, f) for s in request.seeds for f in request.functions}
        for key, row in journal.load().items():
            if key in planned and not (request.retry_failed and row["status"] == STATUS_FAILED):
                table.add(row)
        done_before = len(table)
        missing = {s: [f for f in request.functions if (s, f) not in table.rows] for s in request.seeds}
        missing = {s: fs for s, fs in missing.items() if fs}
        ran, last_write = 0, 0.0
        bar = _progress(request, len(planned), done_before)
        bar.set_postfix(failed=sum(r["status"] == STATUS_FAILED for r in table.rows.values()))

        def on_row(row: dict[str, object]) -> None:
            nonlocal ran, last_write
            row = {**row, "code_version": row.get("code_version") or recorded_by}
            with _recording(out / TRAJECTORIES_DIR):
                _write_trajectories(out, row)  # before the journal: a run it holds has its file
            with _recording(journal.folder):
                journal.write(row)
            table.add(row)
            ran += 1
            bar.update(1)
            bar.set_postfix(failed=sum(r["status"] == STATUS_FAILED for r in table.rows.values()), refresh=False)
            now = time.monotonic()
            if now - last_write >= REWRITE_INTERVAL_S:
                with _recording(out):
                    atomic_write_text(out / RUNS_CSV, table.text())
                last_write = now

        stopped: _Unwritable | None = None
        try:
            with _terminate_as_interrupt():
                if missing and executor is not None:
                    executor.run(request.spec, missing, on_row)
                elif missing:
                    run_local(request.spec, missing, request.workers, on_row)
        except _Unwritable as exc:  # the executors have ended their workers; the rows recorded stand
            stopped = exc
        finally:
            bar.close()
            try:
                with _recording(out):
                    atomic_write_text(out / RUNS_CSV, table.text())
            except _Unwritable as exc:
                stopped = stopped or exc  # the journal holds the rows; a rerun writes runs.csv from it
        if stopped is not None:
            raise _stopped(stopped, len(table), len(planned)) from None
    finally:
        if executor is not None:
            executor.close()
    complete = len(table) == len(planned)
    warnings: tuple[str, ...] = ()
    if complete:
        rows = table.ordered_rows()
        warnings = tuple(traffic_warnings(rows)) + tuple(collision_warnings(rows))
        comparison = comparison_frame(rows, request.functions, request.spec.setup.config.metrics.ttc_horizon_s)
        atomic_write_text(out / COMPARISON_CSV, frame_to_csv(comparison))
        if request.figures:
            from odgpf_sumo.batch.figures import write_batch_figures  # noqa: PLC0415  (matplotlib, only with figures)

            write_batch_figures(out, rows, request.functions, comparison)
    failures = sum(r["status"] == STATUS_FAILED for r in table.rows.values())
    return BatchOutcome(len(planned), done_before, ran, failures, complete, warnings)


__all__ = ["BatchOutcome", "BatchRequest", "run_batch", "trajectory_file"]
