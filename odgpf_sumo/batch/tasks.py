"""The two kinds of work in a batch, as run inside a worker process.

* ``warm_up_task(spec, seed)``: the seed's traffic warm-up; returns SUMO's saved
  state as bytes (a few hundred kB), so that it can travel to any worker.
* ``run_task(spec, seed, function, warm)``: one function's run from that state;
  returns its runs.csv row.

Both run in a simulation process (child.py), locally or under a Dask worker.
Neither raises for a failing run: the error becomes a failed row. libsumo runs
one simulation per process, so each process keeps one ``Simulation``, reused
from task to task (``load``, not a new start), behind a lock.
"""

from __future__ import annotations

import enum
import math
import os
import tempfile
import threading
import time
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

import numpy as np

from odgpf_sumo.batch import DEFAULT_TASK_TIMEOUT_S
from odgpf_sumo.batch.io import METRIC_COLUMNS, STATUS_FAILED, STATUS_OK, run_id
from odgpf_sumo.config import AttractiveKind
from odgpf_sumo.core.control import UserController
from odgpf_sumo.core.functions import AttractiveFunction
from odgpf_sumo.sim.driver import FunctionRun, RunSetup, run_from_state, warm_up_seed
from odgpf_sumo.sumo.simulation import Simulation

FAULT_EXIT_STATUS = 17
"""Exit status of a worker that a Fault of mode EXIT kills."""
TRAJECTORIES_KEY = "_trajectories"
"""A run's row carries its sim.trajectories.Trajectories under this key when the batch keeps them
(not a runs.csv column: orchestrate pops it before the row is journalled)."""
class FaultMode(enum.Enum):
    RAISE = "raise"
    """The run raises (a failed row with the error)."""
    EXIT = "exit"
    """The worker process ends at once (``os._exit(FAULT_EXIT_STATUS)``), as a crash of SUMO would."""
    HANG = "hang"
    """The run never returns, as a simulation stuck inside SUMO would (the task timeout ends it)."""


@dataclass(frozen=True)
class Fault:
    """Test seam: make the run of (``seed``, ``function``) fail on purpose. Only a test sets one (a
    BatchSpec's ``fault``; tests/fault_hook.py); no input of the command line or the API does."""

    seed: int
    function: str
    mode: FaultMode

    def strike(self, seed: int, function: str) -> None:
        """Fail now if this is the run chosen."""
        if (self.seed, self.function) != (seed, function):
            return
        if self.mode is FaultMode.EXIT:
            os._exit(FAULT_EXIT_STATUS)
        if self.mode is FaultMode.HANG:
            while True:
                time.sleep(3600.0)
        raise RuntimeError(f"fault injected into seed {seed}, {function}")


@dataclass(frozen=True)
class BatchSpec:
    """What every worker needs, sent once per worker (picklable)."""

    setup: RunSetup
    fault: Fault | None = None
    """A test's fault (None in every batch the command line or the API makes)."""
    task_timeout_s: float = DEFAULT_TASK_TIMEOUT_S
    """Wall time a worker may spend on one warm-up or run before it is ended [s]."""
    functions: tuple[AttractiveFunction | UserController, ...] = ()
    """The batch's user functions (and built-ins), by name; they travel by reference (core.functions)."""
    keep_trajectories: bool = False
    """Each run also builds its trajectories (sim.trajectories); they travel back beside its row, under
    TRAJECTORIES_KEY, and the parent writes them into the batch folder (--keep-trajectories)."""

    @property
    def traffic(self) -> str:
        """runs.csv's ``traffic``: the demand's label (a batch runs in traffic, so its setup has a demand)."""
        if self.setup.demand is None:
            raise ValueError("a batch's run setup has no traffic demand")
        return self.setup.demand.label

    def function(self, name: str) -> AttractiveFunction | AttractiveKind | UserController:
        """The function that runs.csv names ``name``: one of ``functions``, else the built-in of that name."""
        for f in self.functions:
            if f.name == name:
                return f
        return AttractiveKind(name)


@dataclass(frozen=True)
class WarmUp:
    """A seed's warm-up: SUMO's saved state and how long it ran [s], or why it failed."""

    seed: int
    state: bytes = b""
    error: str = ""
    warmup_s: float = math.nan


class _ProcessSimulation:
    """This process's one libsumo simulation, its lock and a folder for state files."""

    def __init__(self) -> None:
        self.lock = threading.Lock()
        self.sim = Simulation()
        self._folder: tempfile.TemporaryDirectory | None = None

    def state_file(self, name: str) -> Path:
        if self._folder is None:
            self._folder = tempfile.TemporaryDirectory(prefix="odgpf-batch-")
        return Path(self._folder.name) / name


_PROCESS = _ProcessSimulation()
"""libsumo allows one simulation per process, so it lives at module level (nothing starts on import)."""


def describe_error(exc: BaseException) -> str:
    """One line for runs.csv's error column: the exception's type and first message line."""
    text = str(exc).strip().splitlines()
    return f"{type(exc).__name__}: {text[0]}" if text else type(exc).__name__


def _plain(value: Any) -> object:
    """numpy scalars -> Python bool, int, float or str (for JSON and CSV); None (an empty cell) stays None."""
    if value is None or isinstance(value, str):
        return value
    if isinstance(value, (bool, np.bool_)):
        return bool(value)
    if isinstance(value, (int, np.integer)):
        return int(value)
    return float(value)


def ok_row(spec: BatchSpec, seed: int, run: FunctionRun) -> dict[str, object]:
    row: dict[str, object] = {
        "run_id": run_id(seed, run.result.function), "seed": seed, "function": run.result.function,
        "traffic": spec.traffic, "mean_vehicles": float(run.mean_vehicles),
        "status": STATUS_OK, "error": "",
    }
    metrics = run.result.summary.as_row()
    row.update({column: _plain(metrics[column]) for column in METRIC_COLUMNS})
    row["removed_at_start"] = run.removed_at_start
    row["ahead_at_start"] = run.ahead_at_start
    row["warmup_s"] = None if math.isnan(run.warmup_s) else float(run.warmup_s)
    return row


def failed_row(spec: BatchSpec, seed: int, function: str, error: str) -> dict[str, object]:
    row: dict[str, object] = {
        "run_id": run_id(seed, function), "seed": seed, "function": function, "traffic": spec.traffic,
        "mean_vehicles": None, "status": STATUS_FAILED, "error": error,
    }
    row.update({column: None for column in METRIC_COLUMNS})
    row["removed_at_start"] = None
    row["ahead_at_start"] = None
    row["warmup_s"] = None
    return row


def warm_up_task(spec: BatchSpec, seed: int) -> WarmUp:
    """Warm up ``seed``'s traffic in this process's simulation; never raises for a SUMO failure."""
    with _PROCESS.lock:
        path = _PROCESS.state_file(f"warmup-{seed}.xml")
        try:
            warmup_s = warm_up_seed(_PROCESS.sim, spec.setup, seed, path)
            return WarmUp(seed, state=path.read_bytes(), warmup_s=warmup_s)
        except Exception as exc:  # recorded as the seed's failure
            _PROCESS.sim.close()  # start afresh: the simulation may be broken
            return WarmUp(seed, error=f"warm-up failed: {describe_error(exc)}")
        finally:
            path.unlink(missing_ok=True)


def run_task(spec: BatchSpec, seed: int, function: str, warm: WarmUp) -> dict[str, object]:
    """The runs.csv row of ``function`` in ``seed``'s traffic; a failure gives a failed row."""
    if warm.error:
        return failed_row(spec, seed, function, warm.error)
    with _PROCESS.lock:
        path = _PROCESS.state_file(f"state-{seed}.xml")
        try:
            path.write_bytes(warm.state)
            if spec.fault is not None:  # a test's
                spec.fault.strike(seed, function)
            run = run_from_state(_PROCESS.sim, spec.setup, seed, spec.function(function), path,
                                 trajectories=spec.keep_trajectories, warmup_s=warm.warmup_s)
            row = ok_row(spec, seed, replace(run, warmup_s=warm.warmup_s))
            if run.result.trajectories is not None:
                row[TRAJECTORIES_KEY] = run.result.trajectories
            return row
        except Exception as exc:  # a failing run is recorded, the batch goes on
            _PROCESS.sim.close()
            return failed_row(spec, seed, function, describe_error(exc))
        finally:
            path.unlink(missing_ok=True)


def close_process_simulation() -> None:
    """Close this process's simulation (workers call it before they exit)."""
    with _PROCESS.lock:
        _PROCESS.sim.close()
