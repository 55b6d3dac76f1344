"""docs/scenarios.md's tables, from a results folder: a single run's ``summary.csv`` or a batch's
``comparison.csv`` and ``runs.csv`` (so the page's numbers are computed, not typed in).

    python -m odgpf_sumo.report.scenario_tables RESULTS_DIR [--doc docs/scenarios.md --block NAME]

With ``--doc``, the table replaces what stands between ``<!-- BEGIN NAME -->`` and ``<!-- END NAME -->``.
"""

from __future__ import annotations

import math
from pathlib import Path

import pandas as pd

from odgpf_sumo.report.paper_comparison import block_main

DASH = "–"


def _num(value, digits: int = 2, signed: bool = False) -> str:
    if value is None or (isinstance(value, float) and not math.isfinite(value)):
        return DASH  # nan: not reached; inf: nothing to measure (no traffic)
    return f"{value:+.{digits}f}" if signed else f"{value:.{digits}f}"


def _yes(value) -> str:
    return "yes" if str(value).strip().lower() in ("true", "1") else "no"


def single_run_table(summary: pd.DataFrame) -> str:
    """One row per function of a single run's summary.csv."""
    lines = ["| function | reached goal | collided | left road (off road s / wrong way s) | min gap obstacles [m] "
             "| min gap traffic [m] | peak \\|a_c\\| [m/s²] | time to goal [s] |",
             "|---|---|---|---|---|---|---|---|"]
    for _, r in summary.iterrows():
        collided = _yes(r["collided"])
        if collided == "yes":
            collided += f" ({r['collision_with_role']}, {r['collision_kind']})"
        left = f"{_yes(r['left_road'])} ({r['off_road_s']:.2f} / {r['wrong_way_s']:.2f})"
        lines.append(f"| {r['function']} | {_yes(r['reached_goal'])} | {collided} | {left} | "
                     f"{_num(r['min_gap_obstacle_m'])} | {_num(r['min_gap_traffic_m'])} | "
                     f"{_num(r['max_abs_lat_acc_mps2'])} | {_num(r['time_to_goal_s'])} |")
    return "\n".join(lines) + "\n"


def _rate(r, name: str) -> str:
    return (f"{100 * r[name]:.0f} % [{100 * r[name + '_ci95_low']:.0f}, {100 * r[name + '_ci95_high']:.0f}]"
            if not math.isnan(r[name]) else DASH)


def _diff(r, name: str) -> str:
    mean = r.get(f"{name}_diff_vs_linear_mean", math.nan)
    if r["function"] == "linear" or math.isnan(mean):
        return DASH
    return (f"{mean:+.2f} [{r[f'{name}_diff_vs_linear_ci95_low']:+.2f}, "
            f"{r[f'{name}_diff_vs_linear_ci95_high']:+.2f}]")


def batch_table(comparison: pd.DataFrame) -> str:
    """One row per function of a batch's comparison.csv: rates with 95 % intervals, means, paired differences."""
    lines = ["| function | ok runs | collision rate | left_road rate | goal rate | min gap [m] mean "
             "| Δ min gap vs linear [m] | peak \\|a_c\\| mean [m/s²] | Δ peak \\|a_c\\| vs linear [m/s²] "
             "| Δ min gap to obstacles [m] |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    for _, r in comparison.iterrows():
        lines.append(f"| {r['function']} | {int(r['ok_runs'])}/{int(r['runs'])} | {_rate(r, 'collision_rate')} | "
                     f"{_rate(r, 'left_road_rate')} | {_rate(r, 'goal_rate')} | {_num(r['min_gap_m_mean'])} | "
                     f"{_diff(r, 'min_gap_m')} | {_num(r['max_abs_lat_acc_mps2_mean'])} | "
                     f"{_diff(r, 'max_abs_lat_acc_mps2')} | {_diff(r, 'min_gap_obstacle_m')} |")
    return "\n".join(lines) + "\n"


def _details_of(r: pd.DataFrame, near_m: float) -> tuple[str, str, str, str, str]:
    """``batch_details``' five cells for one function's ok runs ``r``, in its rows' order."""
    role = r["collision_with_role"].astype(object).where(r["collision_with_role"].notna(), "")
    gap = r["min_gap_obstacle_m"].astype(float)
    angle = r["initial_min_angle_deg"].astype(float)
    left_road = r["left_road"].astype(str).str.lower() == "true"
    return (f"{(role == 'obstacle').sum()} / {(role == 'traffic').sum()}",
            f"{gap.mean():.2f} ({gap.min():.2f}); {(gap < near_m).sum()} of {len(r)}",
            f"{(angle > 0).sum()} / {(angle < 0).sum()}",
            " / ".join(f"{left_road[side].sum()} of {side.sum()}" for side in (angle > 0, angle < 0)),
            f"{r['off_road_s'].astype(float).mean():.2f}; {r['wrong_way_s'].astype(float).mean():.2f}")


def batch_details(runs: pd.DataFrame, near_m: float = 1.0) -> str:
    """Per function, from runs.csv's ok runs: collisions by role, the gap to the scenario's obstacles
    (mean, smallest, seeds below ``near_m``), the side of the first swerve, how often the ego left the road after
    either, and how long it was off the road and on the wrong way."""
    ok = runs[runs["status"] == "ok"]
    functions = list(dict.fromkeys(ok["function"]))
    columns = [_details_of(ok[ok["function"] == f], near_m) for f in functions]
    names = ("collisions with obstacle / traffic",
             f"gap to the obstacles, mean (smallest) [m]; seeds below {near_m:g} m",
             "first swerve left / right (initial minimum's sign)", "left_road after a swerve left / right",
             "off road [s], mean; wrong way [s], mean")
    rows = {name: [column[i] for column in columns] for i, name in enumerate(names)}
    lines = ["| | " + " | ".join(functions) + " |", "|---|" + "---|" * len(functions)]
    lines += [f"| {name} | " + " | ".join(values) + " |" for name, values in rows.items()]
    return "\n".join(lines) + "\n"


def tables(results: Path) -> str:
    """The Markdown of ``results``: a batch's two tables, or a single run's one."""
    if (results / "comparison.csv").is_file():
        return (batch_table(pd.read_csv(results / "comparison.csv")) + "\n"
                + batch_details(pd.read_csv(results / "runs.csv")))
    return single_run_table(pd.read_csv(results / "summary.csv"))


def main(argv: list[str] | None = None) -> int:
    return block_main(argv, "python -m odgpf_sumo.report.scenario_tables", __doc__.splitlines()[0],
                      "a run's or a batch's results folder", ('summary.csv', 'comparison.csv'), True, tables)


if __name__ == "__main__":
    raise SystemExit(main())
