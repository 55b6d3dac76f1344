"""Figures in the manner of the paper's Figs. 7-11, written as PNG files."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Sequence

import numpy as np

from odgpf_sumo.config import Config, LateralAcceleration
from odgpf_sumo.core.geometry import Boxes, box_corners
from odgpf_sumo.core.path import StraightPath
from odgpf_sumo.report.plotting import pyplot, save
from odgpf_sumo.sim.episode import EpisodeResult
from odgpf_sumo.sim.metrics import TIMESERIES_COLUMNS

COLORS = {"linear": "tab:blue", "parabola": "tab:orange", "exponential": "tab:green", "modified": "tab:red"}
LABELS = {"linear": "linear", "parabola": "parabola", "exponential": "exponential", "modified": "linear + exponential"}

USER_COLORS = ("tab:purple", "tab:brown", "tab:pink", "tab:olive", "tab:cyan", "tab:gray")
"""Colours of user functions, a fixed cycle in the order they come (the built-ins keep theirs)."""


def palette(names) -> dict[str, str]:
    """Each function's colour in one figure: a built-in's own (COLORS), the others' from USER_COLORS."""
    names = list(dict.fromkeys(names))
    others = [n for n in names if n not in COLORS]
    return {n: COLORS[n] if n in COLORS else USER_COLORS[others.index(n) % len(USER_COLORS)] for n in names}


def label(name: str) -> str:
    """A function's name in a legend: a built-in's description (LABELS), else its name."""
    return LABELS.get(name, name)


def _col(result: EpisodeResult, name: str) -> np.ndarray:
    return result.timeseries[:, TIMESERIES_COLUMNS.index(name)]


def field_figure(results: Sequence[EpisodeResult], path: Path) -> Path:
    """Fig. 7: attractive, repulsive and total field at the initial position, one panel per function (a user
    controller has no field: no panel)."""
    plt = pyplot()
    shown = [(r, r.initial_field) for r in results if r.initial_field is not None]
    n = len(shown)
    cols = 2 if n > 1 else 1
    rows = math.ceil(n / cols)
    fig, axes = plt.subplots(rows, cols, figsize=(6 * cols, 3.6 * rows), squeeze=False)
    for ax, (r, f) in zip(axes.flat, shown):
        ax.plot(f.theta_deg, f.attractive, color="tab:blue", lw=1.2, label="attractive")
        ax.plot(f.theta_deg, f.repulsive, color="tab:orange", lw=1.2, label="repulsive")
        ax.plot(f.theta_deg, f.total, color="black", lw=1.8, label="total")
        i = int(np.argmin(np.abs(f.theta_deg - f.global_min_deg)))
        ax.plot([f.global_min_deg], [f.total[i]], "o", color="gold", mec="black", ms=8,
                label=f"minimum {f.global_min_deg:.2f}°")
        ax.set_title(f"{label(r.function)} attractive function")
        ax.set_xlabel("heading relative to the vehicle θ [deg] (counter-clockwise +)")
        ax.set_ylabel("potential [-]")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    for ax in list(axes.flat)[n:]:
        ax.set_visible(False)
    fig.suptitle("Total potential field at the initial position (cf. paper Fig. 7)")
    fig.tight_layout()
    return save(fig, path)


def _series_figure(results, column: str, ylabel: str, title: str, path: Path, limit: float | None = None) -> Path:
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(7.5, 4.2))
    colors = palette(r.function for r in results)
    for r in results:
        ax.plot(_col(r, "t_s"), _col(r, column), color=colors[r.function], label=label(r.function), lw=1.5)
    if limit is not None:
        for sign in (1, -1):
            ax.axhline(sign * limit, color="black", ls="--", lw=1,
                       label=f"rollover limit ±{limit:.3f} m/s² (Eq. 5)" if sign > 0 else None)
    ax.set_xlabel("time t [s]")
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, loc="center right" if limit is not None else "best")
    fig.tight_layout()
    return save(fig, path)


def _box_in_path_frame(boxes: Boxes, path: StraightPath) -> np.ndarray:
    corners = box_corners(boxes)
    c, s = math.cos(path.heading_rad), math.sin(path.heading_rad)
    dx, dy = corners[..., 0] - path.x0_m, corners[..., 1] - path.y0_m
    return np.stack([c * dx + s * dy, -s * dx + c * dy], axis=-1)


def path_figure(results: Sequence[EpisodeResult], path: StraightPath, config: Config, out: Path) -> Path:
    """Fig. 10: the ego's path in the path frame, the obstacle's outline and each run's smallest gap."""
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(9, 4.5))
    veh = config.vehicle
    if results and len(results[0].obstacle_boxes):
        outlines = _box_in_path_frame(results[0].obstacle_boxes, path)
        near = (outlines[..., 0].max(axis=1) > -10) & (outlines[..., 0].min(axis=1) < path.length_m + 10)
        for k, poly in enumerate(outlines[near]):
            closed = np.vstack([poly, poly[:1]])
            ax.fill(closed[:, 0], closed[:, 1], color="0.6", alpha=0.6, label="obstacle at t = 0" if k == 0 else None)
    colors = palette(r.function for r in results)
    for r in results:
        s, e = _col(r, "path_s_m"), _col(r, "path_offset_m")
        ax.plot(s, e, color=colors[r.function], label=label(r.function), lw=1.5)
        gaps = _col(r, "min_gap_m")
        if np.isfinite(gaps).any():
            i = int(np.nanargmin(np.where(np.isfinite(gaps), gaps, np.nan)))
            heading = math.radians(_col(r, "heading_deg")[i])
            ego = Boxes.of(s[i], e[i], heading, veh.length_m, veh.width_m)
            poly = box_corners(ego)[0]
            closed = np.vstack([poly, poly[:1]])
            ax.plot(closed[:, 0], closed[:, 1], color=colors[r.function], lw=0.8, ls=":")
            ax.annotate(f"gap {gaps[i]:.2f} m", (s[i], e[i]), textcoords="offset points", xytext=(4, -12),
                        fontsize=7, color=colors[r.function])
    ax.axhline(0.0, color="black", lw=0.8, ls="--", label="reference path")
    ax.set_xlabel("distance along the path s [m]")
    ax.set_ylabel("lateral offset, left + [m]")
    ax.set_title("Moving path of the testing vehicle (cf. paper Fig. 10); dotted: ego at its smallest gap")
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, loc="best")
    fig.tight_layout()
    return save(fig, out)


LAT_ACC_FORMULA = {LateralAcceleration.YAW: "v·ψ̇", LateralAcceleration.CG: "v·(ψ̇+β̇)",
                   LateralAcceleration.EQ4_SLIP: "v·ψ̇ + β̇", LateralAcceleration.EQ4_YAW: "v·ψ̇ + ψ̇"}
"""Fig. 11's axis label per reading of Eq. 4 ([metrics] lateral_acceleration)."""


def write_figures(out_dir: Path, results: Sequence[EpisodeResult], path: StraightPath, config: Config) -> list[Path]:
    """The figure set of one scenario run (paper Figs. 7-11)."""
    limit, reading = config.vehicle.max_lat_acc_mps2, config.metrics.lateral_acceleration
    return [
        field_figure(results, out_dir / "fig07_total_field.png"),
        _series_figure(results, "heading_deg", "heading angle relative to the path [deg]",
                       "Heading angle of the testing vehicle (cf. paper Fig. 8)", out_dir / "fig08_heading.png"),
        _series_figure(results, "yaw_rate_dps", "yaw rate [deg/s]",
                       "Yaw rate of the testing vehicle (cf. paper Fig. 9)", out_dir / "fig09_yaw_rate.png"),
        path_figure(results, path, config, out_dir / "fig10_path.png"),
        _series_figure(results, "lat_acc_mps2", f"lateral acceleration a_c = {LAT_ACC_FORMULA[reading]} [m/s²]",
                       "Lateral acceleration of the testing vehicle (cf. paper Fig. 11)", out_dir / "fig11_lat_acc.png",
                       limit=limit),
    ]
