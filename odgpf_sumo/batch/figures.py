"""Figures of a batch: each metric's distribution per function, and the outcome rates."""

from __future__ import annotations

from pathlib import Path
from typing import Any, Mapping, Sequence

import numpy as np
import pandas as pd

from odgpf_sumo.batch.compare import COMPARED_METRICS
from odgpf_sumo.batch.io import STATUS_OK
from odgpf_sumo.batch.stats import mean_interval
from odgpf_sumo.report.figures import label, palette
from odgpf_sumo.report.plotting import pyplot, save

METRIC_LABELS = {
    "min_gap_m": "smallest gap to any vehicle [m]",
    "max_abs_lat_acc_mps2": "peak |lateral acceleration| [m/s²]",
    "max_abs_yaw_rate_dps": "peak |yaw rate| [deg/s]",
    "max_lateral_deviation_m": "largest deviation from the path [m]",
    "time_to_goal_s": "time to the goal [s] (runs that reached it)",
    "min_ttc_s": "smallest time to collision [s] (runs with one within the horizon)",
    "ttc_below_s": "time below the TTC threshold [s]",
}

JITTER_SEED = 0
"""The points' horizontal jitter is drawn from this seed, so the figures are the same every time."""


def metric_figure(rows: Sequence[Mapping[str, Any]], functions: Sequence[str], metric: str, path: Path) -> Path:
    """Box plot of ``metric`` over the finished runs, one box per function, with every run as a point
    and the mean with its 95 % Student-t interval beside it."""
    plt = pyplot()
    rng = np.random.default_rng(JITTER_SEED)
    fig, ax = plt.subplots(figsize=(7.5, 4.2))
    data = []
    for f in functions:
        values = np.array([float(r[metric]) for r in rows if r["function"] == f and r["status"] == STATUS_OK
                           and r.get(metric) is not None], dtype=float)
        data.append(values[np.isfinite(values)])
    positions = np.arange(1, len(functions) + 1)
    colors = palette(functions)
    ax.boxplot([d if d.size else [np.nan] for d in data], positions=positions, widths=0.5, showfliers=False)
    for pos, f, d in zip(positions, functions, data):
        if d.size:
            ax.scatter(pos + rng.uniform(-0.15, 0.15, d.size), d, s=10, alpha=0.5, color=colors[f])
            iv = mean_interval(d)
            err = None if iv.n < 2 else [[iv.mean - iv.low], [iv.high - iv.mean]]
            ax.errorbar([pos + 0.32], [iv.mean], yerr=err, fmt="D", color="black", ms=4, capsize=3,
                        label="mean, 95 % interval" if pos == positions[0] else None)
    if any(d.size for d in data):
        ax.legend(fontsize=8, loc="best")
    ax.set_xticks(positions, [label(f) for f in functions])
    ax.set_ylabel(METRIC_LABELS.get(metric, metric))
    ax.set_title(f"{METRIC_LABELS.get(metric, metric)}: distribution over seeds")
    ax.grid(alpha=0.3, axis="y")
    fig.tight_layout()
    return save(fig, path)


def rates_figure(comparison: pd.DataFrame, path: Path) -> Path:
    """Collision and goal rates per function with their 95 % Wilson intervals."""
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(7.5, 4.2))
    x = np.arange(len(comparison))
    for offset, rate, colour in ((-0.18, "collision_rate", "tab:red"), (0.18, "goal_rate", "tab:green")):
        mean = comparison[rate].to_numpy(dtype=float)
        low = mean - comparison[f"{rate}_ci95_low"].to_numpy(dtype=float)
        high = comparison[f"{rate}_ci95_high"].to_numpy(dtype=float) - mean
        ax.bar(x + offset, mean, width=0.36, color=colour, alpha=0.7, label=rate.replace("_", " "),
               yerr=np.vstack([low, high]), capsize=3)
    ax.set_xticks(x, [label(f) for f in comparison["function"]])
    ax.set_ylim(0, 1.2)
    ax.set_ylabel("share of finished runs")
    ax.set_title("Collision and goal rates (95 % Wilson intervals)")
    ax.grid(alpha=0.3, axis="y")
    ax.legend(fontsize=8, loc="upper center", ncol=2)
    fig.tight_layout()
    return save(fig, path)


def write_batch_figures(out_dir: Path, rows: Sequence[Mapping[str, Any]], functions: Sequence[str],
                        comparison: pd.DataFrame) -> list[Path]:
    paths = [metric_figure(rows, functions, m, out_dir / f"dist_{m}.png") for m in COMPARED_METRICS]
    paths.append(rates_figure(comparison, out_dir / "rates.png"))
    return paths
