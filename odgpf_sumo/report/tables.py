"""Writing results: CSV tables and the effective configuration, each file atomically."""

from __future__ import annotations

import io
from pathlib import Path
from typing import Iterable, Sequence

import numpy as np
import pandas as pd

from odgpf_sumo.atomic import atomic_write_text
from odgpf_sumo.config import Config, config_to_toml
from odgpf_sumo.sim.episode import EpisodeResult
from odgpf_sumo.sim.metrics import FLAG_COLUMNS, SUMMARY_COLUMNS, TIMESERIES_COLUMNS
from odgpf_sumo.sim.trajectories import COLUMNS as TRAJECTORY_COLUMNS
from odgpf_sumo.version import with_provenance


def frame_to_csv(frame: pd.DataFrame) -> str:
    buf = io.StringIO()
    frame.to_csv(buf, index=False, lineterminator="\n")
    return buf.getvalue()


def summary_frame(results: Sequence[EpisodeResult]) -> pd.DataFrame:
    return pd.DataFrame([r.summary.as_row() for r in results], columns=list(SUMMARY_COLUMNS))


def timeseries_frame(results: Iterable[EpisodeResult]) -> pd.DataFrame:
    """Tidy per-step table: one row per function and step."""
    parts = []
    for r in results:
        part = pd.DataFrame(r.timeseries, columns=list(TIMESERIES_COLUMNS))
        part.insert(0, "function", r.function)
        for column in FLAG_COLUMNS:
            part[column] = part[column].astype(np.int64)
        parts.append(part)
    return pd.concat(parts, ignore_index=True)


def trajectories_frame(results: Iterable[EpisodeResult]) -> pd.DataFrame:
    """Tidy trajectories: one row per function, step and vehicle (sim.trajectories.COLUMNS)."""
    parts = []
    for r in results:
        if r.trajectories is not None:
            part = pd.DataFrame(r.trajectories.columns())
            part.insert(0, "function", r.function)
            parts.append(part)
    return pd.concat(parts, ignore_index=True) if parts else pd.DataFrame(columns=list(TRAJECTORY_COLUMNS))


def write_results(out_dir: Path, results: Sequence[EpisodeResult], config: Config, header: str,
                  provenance: dict | None = None) -> list[Path]:
    """summary.csv, timeseries.csv, trajectories.csv (where the runs kept them) and config.toml (with
    ``provenance`` as its [provenance] table) into ``out_dir``; returns the paths."""
    paths = [out_dir / "summary.csv", out_dir / "timeseries.csv", out_dir / "config.toml"]
    atomic_write_text(paths[0], frame_to_csv(summary_frame(results)))
    atomic_write_text(paths[1], frame_to_csv(timeseries_frame(results)))
    atomic_write_text(paths[2], with_provenance(config_to_toml(config, header), provenance))
    if any(r.trajectories is not None for r in results):
        paths.insert(2, out_dir / "trajectories.csv")
        atomic_write_text(paths[2], frame_to_csv(trajectories_frame(results)))
    return paths
