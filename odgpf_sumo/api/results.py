"""What the API returns: a scenario's results and a batch's, as pandas tables, with the files the CLI writes."""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property
from pathlib import Path

import pandas as pd

from odgpf_sumo.config import Config
from odgpf_sumo.core.control import UserController
from odgpf_sumo.core.functions import AttractiveFunction
from odgpf_sumo.errors import UserError
from odgpf_sumo.report.figures import write_figures
from odgpf_sumo.report.tables import summary_frame, timeseries_frame, write_results
from odgpf_sumo.report.validity import run_warnings, traffic_warnings
from odgpf_sumo.sim.driver import FunctionRun
from odgpf_sumo.sim.scenario import Placement
from odgpf_sumo.version import provenance


@dataclass(frozen=True)
class Results:
    """One seed's run of every function (``odgpf_sumo.run_scenario``)."""

    runs: tuple[FunctionRun, ...]
    """Each function's run, in the order of ``functions``."""
    config: Config
    """The effective configuration (``config.toml``): ``load_config`` on it repeats the run."""
    functions: tuple[AttractiveFunction | UserController, ...]
    placement: Placement
    """Where the scenario went (``placement.describe()``; ``auto_chosen`` if no lane was given)."""
    net_file: Path
    header: str = ""
    """The comment at the top of config.toml."""
    in_traffic: bool = False
    command: str = ""
    """What made the run, for config.toml's ``[provenance]``: the command line, or the API call."""

    @cached_property
    def summary(self) -> pd.DataFrame:
        """summary.csv: one row per function."""
        return summary_frame([r.result for r in self.runs])

    @cached_property
    def timeseries(self) -> pd.DataFrame:
        """timeseries.csv: one row per function and step."""
        return timeseries_frame([r.result for r in self.runs])

    @property
    def warnings(self) -> list[str]:
        """Lines on runs that left their road, and on traffic that never came within lidar range."""
        found = [w for r in self.runs for w in run_warnings(r.result.summary)]
        if self.in_traffic:
            found += traffic_warnings([{**r.result.summary.as_row(), "ahead_at_start": r.ahead_at_start}
                                       for r in self.runs])
        return found

    def save(self, folder: str | Path, *, figures: bool = True) -> list[Path]:
        """Write what the command line writes into ``folder``: summary.csv, timeseries.csv, config.toml
        and (unless ``figures=False``) the figures. Returns the paths."""
        folder = Path(folder)

        paths = write_results(folder, [r.result for r in self.runs], self.config, self.header,
                              provenance(self.net_file, command=self.command))
        return paths + (self.figures(folder) if figures else [])

    def figures(self, folder: str | Path) -> list[Path]:
        """Draw the paper's Figs. 7-11 for these runs into ``folder``; returns the paths."""
        return write_figures(Path(folder), [r.result for r in self.runs], self.placement.path, self.config)


@dataclass(frozen=True)
class BatchResults:
    """A batch's results (``odgpf_sumo.run_batch``), read back from its folder."""

    out: Path
    """The batch's folder: runs.csv, comparison.csv, config.toml, the journal of finished runs."""
    config: Config
    functions: tuple[AttractiveFunction | UserController, ...]
    planned: int
    """Runs in the batch (seeds x functions)."""
    done_before: int
    """Runs the folder held already (a resumed batch)."""
    failures: int
    complete: bool
    """Whether every run is there (then comparison.csv is written)."""
    warnings: tuple[str, ...] = ()

    @cached_property
    def runs(self) -> pd.DataFrame:
        """runs.csv: one row per seed and function, failed runs included."""
        return pd.read_csv(self.out / "runs.csv")

    @cached_property
    def comparison(self) -> pd.DataFrame | None:
        """comparison.csv: one row per function, against linear; None while the batch is incomplete."""
        path = self.out / "comparison.csv"
        return pd.read_csv(path) if self.complete and path.is_file() else None


RUN_FILES = ("summary.csv", "timeseries.csv", "trajectories.csv", "config.toml", "fig*.png", "fcd-*.xml.gz",
             "animation.gif", "animation.mp4")
"""What a single run writes into its folder (glob patterns); ``--overwrite`` removes these."""
RUN_MARKERS = ("summary.csv", "timeseries.csv")
BATCH_MARKERS = ("runs.csv", "comparison.csv", "journal")


def results_in(folder: Path) -> str | None:
    """``"batch"``, ``"run"`` or None: whose results ``folder`` holds."""
    folder = Path(folder)
    if any((folder / name).exists() for name in BATCH_MARKERS):
        return "batch"
    if any((folder / name).exists() for name in RUN_MARKERS):
        return "run"
    return None


def claim_folder(folder: str | Path, *, batch: bool, overwrite: bool = False) -> list[Path]:
    """Check that ``folder`` may take a single run's (or a batch's) results, before anything runs; the
    previous run's files that ``overwrite`` lets go (remove them with ``clear``). A batch resumes in
    its own folder; runs and batches never share one; a run replaces another only with ``overwrite``."""
    folder = Path(folder)
    found = results_in(folder) if folder.is_dir() else None
    if batch:
        if overwrite:
            raise UserError("--overwrite is for single runs: a batch resumes in its folder (remove the folder to "
                            "start it again)")
        if found == "run":
            raise UserError(f"--out {folder} holds a single run's results; a batch needs a folder of its own")
        return []
    if found == "batch":
        raise UserError(f"--out {folder} holds a batch's results; a single run needs a folder of its own")
    if found == "run" and not overwrite:
        raise UserError(f"--out {folder} holds another run's results; give --overwrite to replace them, "
                        f"or another folder")
    return sorted({p for pattern in RUN_FILES for p in folder.glob(pattern)}) if found else []


def clear(paths: list[Path]) -> None:
    """Remove a previous run's files (``claim_folder``'s list)."""
    for path in paths:
        path.unlink(missing_ok=True)


__all__ = ["BatchResults", "Results", "claim_folder", "clear", "results_in"]
