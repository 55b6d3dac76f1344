"""Runs with and without the road boundaries (controller.road_boundaries), side by side, as Markdown.

    python -m odgpf_sumo.studies.road_boundaries --single "paper scenario" OFF_DIR ON_DIR \\
        [--single ...] [--batch "traffic batch" OFF_DIR ON_DIR] [--doc docs/paper-comparison.md]

A single run's folder holds summary.csv (``run_scenario.py``); a batch's holds runs.csv and
comparison.csv (``--batch N``). Per setting: Table I (the initial minimum; in a batch its mean over
the seeds), the Section V findings (``sensitivity.findings``; in a batch the share of seeds in which
each holds), the collision and left_road rates and the gap, deviation and lateral acceleration.
"""

from __future__ import annotations

import argparse
import sys
import tomllib
from pathlib import Path
from typing import cast

import pandas as pd

from odgpf_sumo.report.paper_comparison import REFERENCE, write_block
from odgpf_sumo.studies.sensitivity import findings

BEGIN = "<!-- BEGIN GENERATED: python -m odgpf_sumo.studies.road_boundaries -->"
END = "<!-- END GENERATED ROAD BOUNDARIES -->"

FINDINGS = (("exp_highest_lat_acc", "exponential has the highest peak \\|a_c\\|"),
            ("linear_smallest_gap", "linear keeps the smallest gap (and no function collides)"),
            ("exp_most_deviation_modified_less", "exponential deviates most, modified less"),
            ("no_rollover", "no rollover (margin > 1)"))
"""The Section V findings, as ``sensitivity.findings`` names them."""


def _with_table_i(rows: pd.DataFrame) -> pd.DataFrame:
    table_i = tomllib.loads(REFERENCE.read_text())["table_i_deg"]
    rows = rows.copy()
    rows["table_i_error_deg"] = rows["initial_min_angle_deg"] - rows["function"].map(table_i)
    return rows


def _yes(flag: bool) -> str:
    return "yes" if flag else "**no**"


def single(title: str, off_dir: Path, on_dir: Path) -> str:
    """The tables for one single run (four functions) without and with the road boundaries."""
    table_i = tomllib.loads(REFERENCE.read_text())["table_i_deg"]
    off, on = (_with_table_i(pd.read_csv(d / "summary.csv")) for d in (off_dir, on_dir))
    by_off, by_on = off.set_index("function"), on.set_index("function")
    lines = [f"#### {title}", "",
             "| function | Table I paper [deg] | without [deg] | with [deg] | collided | left_road | max off road [m] "
             "| min gap [m] | max deviation [m] | peak \\|a_c\\| [m/s²] |", "|---|---|---|---|---|---|---|---|---|---|"]
    for f in off["function"]:
        a, b = by_off.loc[f], by_on.loc[f]
        lines.append(
            f"| {f} | {table_i.get(f, float('nan')):.2f} | {a.initial_min_angle_deg:.2f} "
            f"| {b.initial_min_angle_deg:.2f} "
            f"| {a.collided} → {b.collided} | {a.left_road} → {b.left_road} "
            f"| {a.max_off_road_m:.2f} → {b.max_off_road_m:.2f} | {a.min_gap_m:.2f} → {b.min_gap_m:.2f} "
            f"| {a.max_lateral_deviation_m:.2f} → {b.max_lateral_deviation_m:.2f} "
            f"| {a.max_abs_lat_acc_mps2:.2f} → {b.max_abs_lat_acc_mps2:.2f} |")
    f_off, f_on = findings(off), findings(on)
    lines += ["", "| Section V finding | without | with |", "|---|---|---|"]
    lines += [f"| {label} | {_yes(f_off[key])} | {_yes(f_on[key])} |" for key, label in FINDINGS]
    lines.append(f"| collisions | {f_off['collisions']} | {f_on['collisions']} |")
    return "\n".join(lines) + "\n"


def seed_findings(runs: pd.DataFrame) -> pd.DataFrame:
    """``sensitivity.findings`` for every seed whose four functions all ran (one row per seed)."""
    ok = _with_table_i(runs[runs["status"] == "ok"])
    rows = [{"seed": seed, **findings(group)} for seed, group in ok.groupby("seed")
            if set(group["function"]) >= set(FUNCTIONS)]
    return pd.DataFrame(rows)


FUNCTIONS = ("linear", "parabola", "exponential", "modified")


def _rate(row: pd.Series, name: str) -> str:
    return (f"{row[f'{name}_rate']:.3f} [{row[f'{name}_rate_ci95_low']:.3f}, "
            f"{row[f'{name}_rate_ci95_high']:.3f}]")


def _near(ok: pd.DataFrame, paper_deg: float) -> str:
    """How many of the runs' initial minima lie within 0.5 deg of the paper's (traffic in view moves it)."""
    return f"{int(((ok['initial_min_angle_deg'] - paper_deg).abs() <= 0.5).sum())}/{len(ok)}"


def batch(title: str, off_dir: Path, on_dir: Path) -> str:
    """The tables for one batch (seeds x four functions) without and with the road boundaries."""
    table_i = tomllib.loads(REFERENCE.read_text())["table_i_deg"]
    runs = {k: pd.read_csv(d / "runs.csv") for k, d in (("off", off_dir), ("on", on_dir))}
    comp = {k: pd.read_csv(d / "comparison.csv").set_index("function") for k, d in (("off", off_dir), ("on", on_dir))}
    n = {k: int((r["status"] == "ok").sum()) for k, r in runs.items()}
    lines = [f"#### {title}", "", f"ok runs: {n['off']} without, {n['on']} with; rates with 95 % intervals.", "",
             "| function | Table I paper [deg] | median initial minimum [deg] | seeds within 0.5° of Table I "
             "| collision rate without | with | left_road rate without | with | mean min gap [m] "
             "| mean max deviation [m] | mean peak \\|a_c\\| [m/s²] |", "|---|---|---|---|---|---|---|---|---|---|---|"]
    for f in FUNCTIONS:
        ok = {k: r[(r["status"] == "ok") & (r["function"] == f)] for k, r in runs.items()}
        a, b = cast(pd.Series, comp["off"].loc[f]), cast(pd.Series, comp["on"].loc[f])  # one row per function
        lines.append(
            f"| {f} | {table_i[f]:.2f} | {ok['off'].initial_min_angle_deg.median():.2f} → "
            f"{ok['on'].initial_min_angle_deg.median():.2f} | "
            f"{_near(ok['off'], table_i[f])} → {_near(ok['on'], table_i[f])} "
            f"| {_rate(a, 'collision')} | {_rate(b, 'collision')} "
            f"| {_rate(a, 'left_road')} | {_rate(b, 'left_road')} "
            f"| {a.min_gap_m_mean:.2f} → {b.min_gap_m_mean:.2f} "
            f"| {a.max_lateral_deviation_m_mean:.2f} → {b.max_lateral_deviation_m_mean:.2f} "
            f"| {a.max_abs_lat_acc_mps2_mean:.2f} → {b.max_abs_lat_acc_mps2_mean:.2f} |")
    found = {k: seed_findings(r) for k, r in runs.items()}
    lines += ["", "| Section V finding: share of seeds in which it holds | without | with |", "|---|---|---|"]
    for key, label in FINDINGS:
        lines.append(f"| {label} | {found['off'][key].mean():.2f} ({len(found['off'])} seeds) "
                     f"| {found['on'][key].mean():.2f} ({len(found['on'])} seeds) |")
    same = _identical_runs(runs["off"], runs["on"])
    lines += ["", f"Runs whose summary is identical with and without (same seed and function): {same}.", ""]
    return "\n".join(lines)


def _identical_runs(off: pd.DataFrame, on: pd.DataFrame) -> str:
    cols = ["min_gap_m", "max_abs_lat_acc_mps2", "max_lateral_deviation_m", "steps"]
    m = off.merge(on, on=["seed", "function"], suffixes=("_off", "_on"))
    m = m[(m["status_off"] == "ok") & (m["status_on"] == "ok")]
    same = (m[[f"{c}_off" for c in cols]].to_numpy() == m[[f"{c}_on" for c in cols]].to_numpy()).all(axis=1)
    return f"{int(same.sum())} of {len(m)}"


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m odgpf_sumo.studies.road_boundaries",
                                description=__doc__.splitlines()[0])
    p.add_argument("--single", nargs=3, action="append", default=[], metavar=("TITLE", "OFF_DIR", "ON_DIR"))
    p.add_argument("--batch", nargs=3, action="append", default=[], metavar=("TITLE", "OFF_DIR", "ON_DIR"))
    p.add_argument("--doc", type=Path, help="replace the generated road-boundaries block of this Markdown file")
    args = p.parse_args(argv)
    parts = [single(t, Path(a), Path(b)) for t, a, b in args.single]
    parts += [batch(t, Path(a), Path(b)) for t, a, b in args.batch]
    write_block("\n".join(parts), args.doc, BEGIN, END)
    return 0


if __name__ == "__main__":
    sys.exit(main())
