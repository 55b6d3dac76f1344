"""A scenario's path figure from a finished run: the ego's path and the obstacles' own paths.

fig10_path.png draws the obstacles where they stood at t = 0, which says little when they move
(slow_lead, cut_in, oncoming). Here, from the run's trajectories.csv and timeseries.csv, each
function gets a panel in the reference path's frame (s along it, lateral offset left +, equal
scales): the ego's path in the function's colour, every scenario obstacle's path in dark red, both
vehicles' outlines every ``every_s`` seconds labelled with their time (so that one sees where the
obstacle was when the ego passed it), and the two outlines at the ego's smallest gap to an obstacle,
filled.

    python -m odgpf_sumo.report.scenario_figures RESULTS_DIR OUT.png [--every S] [--title TEXT]
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path
from typing import cast

import numpy as np
import pandas as pd

from odgpf_sumo.config import load_config
from odgpf_sumo.core.encounters import Role
from odgpf_sumo.core.geometry import Boxes, box_corners, pair_gap
from odgpf_sumo.report.figures import label, palette
from odgpf_sumo.report.plotting import pyplot, save
from odgpf_sumo.report.trajectories import Track, tracks

OBSTACLE_COLOR = "darkred"


def _to_path_frame(track: Track, frame: pd.DataFrame) -> tuple[np.ndarray, np.ndarray]:
    p = track.path
    c, s = math.cos(p.heading_rad), math.sin(p.heading_rad)
    dx, dy = frame["x_m"].to_numpy() - p.x0_m, frame["y_m"].to_numpy() - p.y0_m
    return c * dx + s * dy, -s * dx + c * dy


def _outline(ax, s: float, e: float, heading_deg: float, length: float, width: float, color: str,
             fill: bool = False, lw: float = 0.8) -> None:
    poly = box_corners(Boxes.of(s, e, math.radians(heading_deg), length, width))[0]
    closed = np.vstack([poly, poly[:1]])
    if fill:
        ax.fill(closed[:, 0], closed[:, 1], color=color, alpha=0.35, lw=0)
    ax.plot(closed[:, 0], closed[:, 1], color=color, lw=lw)


def _nearest_obstacle_step(rows: pd.DataFrame) -> tuple[float, str, float] | None:
    """(time, obstacle id, gap [m]) where the ego's outline came nearest an obstacle's, from ``rows`` in
    the path frame (columns s, e, heading_deg: a rigid motion of SUMO's frame, so the same gaps)."""
    ego = rows[rows["role"] == Role.EGO.value].set_index("t_s")
    best, found = math.inf, None
    for t, group in rows[rows["role"] == Role.OBSTACLE.value].groupby("t_s"):
        me = cast(pd.Series, ego.loc[t])  # the ego has one row per time
        for _, r in group.iterrows():
            gap = pair_gap(float(me["s"]), float(me["e"]), math.radians(float(me["heading_deg"])),
                           0.5 * float(me["length_m"]), 0.5 * float(me["width_m"]), float(r["s"]), float(r["e"]),
                           math.radians(float(r["heading_deg"])), 0.5 * float(r["length_m"]),
                           0.5 * float(r["width_m"]))
            if gap < best:
                best, found = gap, (cast(float, t), str(r["vehicle_id"]), gap)
    return found


def scenario_path_figure(results_dir: Path, out: Path, every_s: float = 5.0, title: str | None = None) -> Path:
    """One panel per function of the run in ``results_dir``: the ego's and the obstacles' paths (module doc)."""
    results_dir = Path(results_dir)
    config = load_config(results_dir / "config.toml")
    goal = config.scenario.goal_distance_m
    found = tracks(results_dir, goal)
    plt = pyplot()
    colors = palette(t.function for t in found)
    fig, axes = plt.subplots(len(found), 1, figsize=(11, 1.9 * len(found) + 0.8), sharex=True, squeeze=False)
    for ax, track in zip(axes[:, 0], found):
        rows = pd.concat(track.rows)
        rows = rows[rows["role"] != Role.TRAFFIC.value].copy()
        rows["s"], rows["e"] = _to_path_frame(track, rows)
        color = colors[track.function]
        ax.axhline(0.0, color="black", lw=0.6, ls="--")
        marks = set(np.round(np.arange(0.0, track.times_s[-1] + 1e-9, every_s), 9))
        for vid, veh in rows.groupby("vehicle_id", sort=False):
            role = veh["role"].iloc[0]
            c = color if role == Role.EGO.value else OBSTACLE_COLOR
            ax.plot(veh["s"], veh["e"], color=c, lw=1.6 if role == Role.EGO.value else 1.2,
                    ls="-" if role == Role.EGO.value else (0, (4, 2)))
            parked = role == Role.OBSTACLE.value and np.ptp(veh["s"]) < 0.01 and np.ptp(veh["e"]) < 0.01
            at_marks = veh.iloc[:1] if parked else veh[veh["t_s"].round(9).isin(marks)]
            for _, r in at_marks.iterrows():
                if parked:  # one outline, no times
                    _outline(ax, r["s"], r["e"], r["heading_deg"], r["length_m"], r["width_m"], c, lw=0.6)
                    continue
                _outline(ax, r["s"], r["e"], r["heading_deg"], r["length_m"], r["width_m"], c, lw=0.6)
                ax.annotate(f"{r['t_s']:g}", (r["s"], r["e"]), textcoords="offset points",
                            xytext=(0, 7 if role == Role.EGO.value else -11), ha="center", fontsize=6.5, color=c)
        near = _nearest_obstacle_step(rows)
        if near is not None:
            t, vid, gap = near
            at = rows[np.isclose(rows["t_s"], t)]
            for _, r in at[(at["role"] == Role.EGO.value) | (at["vehicle_id"] == vid)].iterrows():
                c = color if r["role"] == Role.EGO.value else OBSTACLE_COLOR
                _outline(ax, r["s"], r["e"], r["heading_deg"], r["length_m"], r["width_m"], c, fill=True)
            ax.text(0.995, 0.95, f"smallest gap to an obstacle {max(gap, 0.0):.2f} m, at {t:g} s (filled)",
                    transform=ax.transAxes, ha="right", va="top", fontsize=7.5, color=color,
                    bbox=dict(facecolor="white", edgecolor="none", alpha=0.8, pad=1.5))
        ax.set_ylabel(f"{label(track.function)}\noffset, left + [m]", fontsize=8)
        ax.set_aspect("equal", adjustable="box")
        ax.grid(alpha=0.3)
    e_each = []
    for track in found:
        own = pd.concat(track.rows)
        own = own[own["role"] != Role.TRAFFIC.value]
        e_each.append(_to_path_frame(track, own)[1])
    e_all = np.concatenate(e_each)
    lim = max(6.0, float(np.nanmax(np.abs(e_all))) + 3.0)
    for ax in axes[:, 0]:
        ax.set_ylim(-lim, lim)
        ax.set_xlim(-5.0, goal + 5.0)
    axes[-1, 0].set_xlabel("distance along the reference path s [m]")
    fig.suptitle(title or f"Paths of the ego (colour) and the obstacles (dark red, dashed); outlines every "
                 f"{every_s:g} s, labelled with the time [s]", fontsize=9)
    fig.tight_layout()
    return save(fig, Path(out))


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m odgpf_sumo.report.scenario_figures", description=__doc__.split("\n")[0])
    p.add_argument("results_dir", type=Path, help="a finished single run's folder (trajectories.csv, timeseries.csv, "
                                                  "config.toml)")
    p.add_argument("out", type=Path, help="the PNG to write")
    p.add_argument("--every", type=float, default=5.0, metavar="S", help="outlines every S seconds (default: 5)")
    p.add_argument("--title", help="the figure's title (default: what it shows)")
    args = p.parse_args(argv)
    print(scenario_path_figure(args.results_dir, args.out, args.every, args.title))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
