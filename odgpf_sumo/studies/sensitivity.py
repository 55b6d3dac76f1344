"""Sweep the parameters the paper leaves open and see how Table I and Section V move.

    python -m odgpf_sumo.studies.sensitivity [NETWORK_DIR] [--csv docs/sensitivity.csv] [--doc docs/paper-comparison.md]
    python -m odgpf_sumo.studies.sensitivity [NETWORK_DIR] --from-csv docs/sensitivity.csv [--doc ...]

``--from-csv`` writes the table from a sweep's per-run rows without running SUMO (``points_of``: the same
points as the sweep gives).

One parameter at a time is varied around the committed scenario's configuration
(d_max, lidar resolution, speed, the minimum-selection rule, steering rate and the
heading time constant); every point runs all four functions in SUMO, made as a user's run
is: ``odgpf_sumo.run_scenario`` on the network with the point as an override of its
scenario.toml (so the tie side, the placement's fit and the checks are the API's).
"""

from __future__ import annotations

import argparse
import sys
import tomllib
from pathlib import Path
from typing import Any

import pandas as pd

from odgpf_sumo.api.run import run_scenario
from odgpf_sumo.atomic import atomic_write_text
from odgpf_sumo.config import AttractiveKind, Config, MinimumRule, load_config
from odgpf_sumo.report.paper_comparison import REFERENCE, write_block
from odgpf_sumo.report.tables import frame_to_csv

BEGIN, END = "<!-- BEGIN GENERATED: python -m odgpf_sumo.studies.sensitivity -->", "<!-- END GENERATED SENSITIVITY -->"

SWEEPS: dict[str, tuple[str, str, list]] = {
    "d_max [m]": ("lidar", "range_m", [50.0, 60.0, 68.0, 70.0, 80.0, 100.0]),
    "lidar resolution [deg]": ("lidar", "resolution_deg", [0.1, 0.25, 0.5, 1.0, 2.0]),
    "speed [m/s]": ("scenario", "speed_mps", [3.0, 5.0, 8.0, 10.0, 14.0]),
    "minimum rule": ("field", "minimum_rule", [r.value for r in MinimumRule]),  # FieldConfig takes the values
    "steering rate limit [deg/s]": ("vehicle", "max_steer_rate_dps", [20.0, 30.0, 60.0, 120.0]),
    "heading time constant [s]": ("controller", "heading_time_constant_s", [0.25, 0.5, 1.0]),
}


def findings(rows: pd.DataFrame) -> dict[str, Any]:
    by = rows.set_index("function")
    lat, gap, dev = by["max_abs_lat_acc_mps2"], by["min_gap_m"], by["max_lateral_deviation_m"]
    ok = ~by["collided"]
    return {
        "table_i_max_error_deg": float(rows["table_i_error_deg"].abs().max()),
        "all_same_side": bool((by["initial_min_angle_deg"] < 0).all() or (by["initial_min_angle_deg"] > 0).all()),
        "collisions": int(by["collided"].sum()),
        "exp_highest_lat_acc": bool(lat.idxmax() == "exponential"),
        "linear_smallest_gap": bool(gap.idxmin() == "linear" and ok.all()),
        "exp_most_deviation_modified_less": bool(dev.idxmax() == "exponential"
                                                 and dev["modified"] < dev["exponential"]),
        "no_rollover": bool((by["rollover_margin"] > 1.0).all()),
    }


def sweep(network_dir: Path) -> tuple[pd.DataFrame, pd.DataFrame]:
    """(per-run rows, per-point findings) for every sweep point, each point ``run_scenario`` on ``network_dir``
    with ``{section: {key: value}}`` over its scenario.toml; a point's warnings (the placement's fit, runs that left
    the road) are printed as the command line prints them, naming the point."""
    table_i = tomllib.loads(REFERENCE.read_text())["table_i_deg"]
    functions = [kind.value for kind in AttractiveKind]
    frames = []
    for label, (section, key, values) in SWEEPS.items():
        for value in values:
            results = run_scenario(network_dir, functions=functions, overrides={section: {key: value}})
            fit = [results.placement.fit_warning] if results.placement.fit_warning else []
            for line in fit + results.warnings:  # as the command line prints them, naming the point
                print(f"warning: {label} = {value}: {line}", file=sys.stderr)
            summaries = [r.result.summary.as_row() for r in results.runs]
            rows = pd.DataFrame(summaries)
            rows.insert(0, "value", value)
            rows.insert(0, "parameter", label)
            rows["table_i_error_deg"] = rows["initial_min_angle_deg"] - rows["function"].map(table_i)
            frames.append(rows)
    runs = pd.concat(frames, ignore_index=True)
    return runs, points_of(runs)


def points_of(runs: pd.DataFrame) -> pd.DataFrame:
    """Per sweep point (``parameter``, ``value``, in the rows' order): the Section V findings and each
    function's initial minimum, from the per-run rows (the sweep's, or its CSV file's)."""
    points = []
    for (label, value), rows in runs.groupby(["parameter", "value"], sort=False):
        points.append({"parameter": label, "value": value, **findings(rows),
                       **{f"{f}_deg": a for f, a in zip(rows["function"], rows["initial_min_angle_deg"])}})
    return pd.DataFrame(points)


def markdown(points: pd.DataFrame, base: Config) -> str:
    yes = {True: "yes", False: "**no**"}
    lines = [
        "| parameter | value | linear [deg] | parabola [deg] | exponential [deg] | modified [deg] "
        "| max Table I error [deg] "
        "| collisions | exp. highest \\|a_c\\| | linear smallest gap "
        "| exp. deviates most, modified less | no rollover |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for p in points.itertuples(index=False):
        lines.append(
            f"| {p.parameter} | {p.value} | {p.linear_deg:.2f} | {p.parabola_deg:.2f} | {p.exponential_deg:.2f} | "
            f"{p.modified_deg:.2f} | {p.table_i_max_error_deg:.2f} | {p.collisions} | "
            f"{yes[bool(p.exp_highest_lat_acc)]} | {yes[bool(p.linear_smallest_gap)]} | "
            f"{yes[bool(p.exp_most_deviation_modified_less)]} | {yes[bool(p.no_rollover)]} |")
    lines.append("")
    lines.append(f"Base point: d_max {base.lidar.range_m} m, resolution {base.lidar.resolution_deg}°, speed "
                 f"{base.scenario.speed_mps} m/s, rule {base.field.minimum_rule.value}, steering rate "
                 f"{base.vehicle.max_steer_rate_dps}°/s, "
                 f"heading time constant {base.controller.heading_time_constant_s} s.")
    return "\n".join(lines) + "\n"


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m odgpf_sumo.studies.sensitivity", description=__doc__.splitlines()[0])
    p.add_argument("network", type=Path, nargs="?", default=Path("networks/square_crossroad"))
    p.add_argument("--csv", type=Path, help="write every run's summary row here")
    p.add_argument("--doc", type=Path, help="replace the generated sensitivity block of this Markdown file")
    p.add_argument("--from-csv", type=Path, metavar="CSV", help="the table from this file's rows (a sweep's --csv), "
                   "without running SUMO")
    args = p.parse_args(argv)
    if args.from_csv is not None:
        if args.csv:
            print("error: --from-csv reads the rows that --csv would write: give one of them", file=sys.stderr)
            return 2
        if not args.from_csv.is_file():
            print(f"error: no file {args.from_csv}", file=sys.stderr)
            return 2
        runs = pd.read_csv(args.from_csv, keep_default_na=False, na_values=[""])
        write_block(markdown(points_of(runs), load_config(args.network / "scenario.toml")), args.doc, BEGIN, END)
        return 0
    runs, points = sweep(args.network)
    block = markdown(points, load_config(args.network / "scenario.toml"))
    if args.csv:
        atomic_write_text(args.csv, frame_to_csv(runs))
    write_block(block, args.doc, BEGIN, END)
    return 0


if __name__ == "__main__":
    sys.exit(main())
