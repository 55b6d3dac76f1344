"""runs.csv and its journal: one small file per finished run, merged into runs.csv.

Every finished run is written at once as its own JSON file in ``journal/``
(atomically: a reader sees all of it or none). ``runs.csv`` is rebuilt from the
finished rows, sorted by seed and then function, and replaced atomically, so it
is never half-written and never holds wall-clock values: an interrupted batch
that is run again ends with the same bytes as one that ran straight through.
"""

from __future__ import annotations

import csv
import io
import json
import math
from pathlib import Path
from typing import Any, Iterable, Mapping

from odgpf_sumo.atomic import atomic_write_text
from odgpf_sumo.errors import UserError
from odgpf_sumo.sim.metrics import SUMMARY_COLUMNS

STATUS_OK = "ok"
STATUS_FAILED = "failed"

METRIC_COLUMNS = tuple(c for c in SUMMARY_COLUMNS if c != "function")
"""summary.csv's metrics, in summary.csv's order."""

RUN_COLUMNS = ("run_id", "seed", "function", "traffic", "mean_vehicles", "status", "error",
               *METRIC_COLUMNS, "removed_at_start", "ahead_at_start", "warmup_s", "code_version")
"""runs.csv: the run, its measured traffic, how it ended, every summary metric, the traffic
vehicles removed at the ego's start and those left standing between it and the obstacle,
how long its seed's traffic warmed up [s], and the code that
recorded it (version.code_version: the package version and its commit; empty in older journals)."""

JOURNAL_DIR = "journal"
MANIFEST = "batch.json"


def run_id(seed: int, function: str) -> str:
    return f"s{seed}-{function}"


def _cell(value: object) -> object:
    """One value as runs.csv writes it: floats in full (repr), NaN empty, like pandas."""
    if isinstance(value, bool) or value is None:
        return "" if value is None else str(value)
    if isinstance(value, float):
        return "" if math.isnan(value) else repr(value)
    return value


def csv_line(row: Mapping[str, Any]) -> str:
    """One runs.csv line (with its newline) for a row dict holding RUN_COLUMNS."""
    buf = io.StringIO()
    csv.writer(buf, lineterminator="\n").writerow([_cell(row.get(c)) for c in RUN_COLUMNS])
    return buf.getvalue()


class RunsTable:
    """The finished rows of a batch, each formatted once; ``text`` is runs.csv sorted by seed, then function."""

    def __init__(self, function_order: Iterable[str]) -> None:
        self._rank = {f: i for i, f in enumerate(function_order)}
        self._lines: dict[tuple[int, int, str], str] = {}
        self.rows: dict[tuple[int, str], Mapping[str, Any]] = {}

    def add(self, row: Mapping[str, Any]) -> None:
        seed, function = int(row["seed"]), str(row["function"])
        self.rows[(seed, function)] = row
        self._lines[(seed, self._rank.get(function, len(self._rank)), function)] = csv_line(row)

    def __len__(self) -> int:
        return len(self.rows)

    def text(self) -> str:
        return ",".join(RUN_COLUMNS) + "\n" + "".join(self._lines[k] for k in sorted(self._lines))

    def ordered_rows(self) -> list[Mapping[str, Any]]:
        return [self.rows[(k[0], k[2])] for k in sorted(self._lines)]


class Journal:
    """The folder of finished runs of one batch configuration (``fingerprint``)."""

    def __init__(self, out_dir: Path, fingerprint: str) -> None:
        self.folder = out_dir / JOURNAL_DIR
        self.fingerprint = fingerprint

    def check(self) -> None:
        """Raise UserError if the folder holds runs of a different configuration (writes nothing)."""
        manifest = self.folder / MANIFEST
        if not manifest.is_file():
            return
        try:
            found = json.loads(manifest.read_text())["fingerprint"]
        except (ValueError, KeyError):
            raise UserError(f"{manifest} is damaged; use another --out folder") from None
        if found != self.fingerprint:
            raise UserError(f"{self.folder.parent} holds a batch with a different configuration "
                            f"(network, scenario, traffic or a user function's source); use another --out folder")

    def open(self, provenance: Mapping[str, Any] | None = None) -> None:
        """Create the folder and its manifest; each session that runs the batch adds its ``provenance``
        (what made the runs: versions, commit, command) to the manifest's ``sessions`` list."""
        self.check()
        manifest = self.folder / MANIFEST
        data: dict[str, Any] = (json.loads(manifest.read_text()) if manifest.is_file()
                                else {"fingerprint": self.fingerprint})
        if provenance is not None:
            data.setdefault("sessions", []).append(dict(provenance))
        if provenance is not None or not manifest.is_file():
            atomic_write_text(manifest, json.dumps(data) + "\n")

    def _path(self, seed: int, function: str) -> Path:
        return self.folder / f"{run_id(seed, function)}.json"

    def write(self, row: Mapping[str, Any]) -> None:
        atomic_write_text(self._path(int(row["seed"]), str(row["function"])), json.dumps(dict(row)) + "\n")

    def load(self) -> dict[tuple[int, str], dict[str, object]]:
        """Every finished row, by (seed, function). Unreadable files (none are expected) are skipped."""
        rows: dict[tuple[int, str], dict[str, object]] = {}
        if not self.folder.is_dir():
            return rows
        for path in sorted(self.folder.glob("s*.json")):
            try:
                row = json.loads(path.read_text())
            except ValueError:
                continue
            if set(RUN_COLUMNS) - {"code_version"} <= set(row):  # journals from before code_version resume
                rows[(int(row["seed"]), str(row["function"]))] = row
        return rows
