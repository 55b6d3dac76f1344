"""Our results beside the paper's reported numbers (paper_reference.toml beside this module, package data).

    python -m odgpf_sumo.report.paper_comparison RESULTS_DIR [--doc docs/paper-comparison.md]

Reads a scenario run's summary.csv and timeseries.csv, derives the quantities the
paper reports (peaks and their times, ratios to linear, the avoidance window),
and prints Markdown tables; with --doc it replaces the generated block of that file.
"""

from __future__ import annotations

import argparse
import sys
import tomllib
from importlib import resources
from importlib.resources.abc import Traversable
from pathlib import Path

import numpy as np
import pandas as pd

from odgpf_sumo.atomic import atomic_write_text
from odgpf_sumo.config import load_config
from odgpf_sumo.sim.metrics import LAT_ACC_COLUMNS

REFERENCE = resources.files("odgpf_sumo.report") / "paper_reference.toml"
"""The paper's reported numbers, shipped in the package (a Path or a package resource: both have read_text)."""
BEGIN, END = "<!-- BEGIN GENERATED: python -m odgpf_sumo.report.paper_comparison -->", "<!-- END GENERATED -->"
HEADING_THRESHOLD_DEG = 1.0
"""The avoidance window is where the heading is turned more than this towards the avoidance side;
the counter-turn window is where the heading back towards the path exceeds half its peak [deg]."""


def _window(t: np.ndarray, mask: np.ndarray) -> tuple[float, float]:
    if not mask.any():
        return float("nan"), float("nan")
    idx = np.flatnonzero(mask)
    return float(t[idx[0]]), float(t[idx[-1]])


def derive(series: pd.DataFrame, lat_acc_column: str = "lat_acc_mps2") -> pd.DataFrame:
    """Per function: peak |heading| and |a_c| (``lat_acc_column``: the configured reading, or one of
    metrics.LAT_ACC_COLUMNS) with their times, and the avoidance windows."""
    rows = []
    for name, g in series.groupby("function", sort=False):
        t, h, a = g["t_s"].to_numpy(), g["heading_deg"].to_numpy(), g[lat_acc_column].to_numpy()
        ih, ia = int(np.argmax(np.abs(h))), int(np.argmax(np.abs(a)))
        side = np.sign(h[ih])  # the avoidance side is where the heading peaks
        away = _window(t, side * h > HEADING_THRESHOLD_DEG)
        back_h = np.where(t > away[0], -side * h, 0.0)
        back = _window(t, back_h > 0.5 * back_h.max()) if back_h.max() > HEADING_THRESHOLD_DEG else (np.nan, np.nan)
        rows.append({
            "function": name, "peak_heading_deg": h[ih], "peak_heading_time_s": t[ih],
            "peak_lat_acc_mps2": abs(a[ia]), "peak_lat_acc_time_s": t[ia],
            "avoid_from_s": away[0], "avoid_to_s": away[1], "counter_peak_deg": float(side * -back_h.max()),
            "counter_from_s": back[0], "counter_to_s": back[1],
        })
    out = pd.DataFrame(rows)
    lin = out.loc[out["function"] == "linear", "peak_lat_acc_mps2"]
    out["lat_acc_percent_of_linear"] = 100.0 * out["peak_lat_acc_mps2"] / (lin.iloc[0] if len(lin) else np.nan)
    return out


READING_LABELS = {"yaw": "v·ψ̇ (`yaw`)", "cg": "v·(ψ̇+β̇) (`cg`)", "eq4_slip": "v·ψ̇ + β̇ (`eq4_slip`)",
                  "eq4_yaw": "v·ψ̇ + ψ̇ (`eq4_yaw`)"}
"""Each reading of Eq. 4 (choices.LateralAcceleration's values) as the tables name it."""


def by_reading(series: pd.DataFrame) -> dict[str, pd.DataFrame]:
    """``derive`` under each reading of Eq. 4 whose column the timeseries has (older runs have none), by
    reading value; the windows and heading columns are the same in each."""
    return {r.value: derive(series, col).set_index("function") for r, col in LAT_ACC_COLUMNS.items()
            if col in series.columns}


def readings_table(series: pd.DataFrame, summary: pd.DataFrame, ref: dict, max_lat_acc_mps2: float) -> list[str]:
    """The lateral acceleration under each reading beside the paper's Fig. 11 figures (issue 21)."""
    per = by_reading(series)
    if not per:
        return []
    v, names = ref["section_v"], list(per)
    lines = ["", "### Lateral acceleration under each reading of Eq. 4 (paper Fig. 11)", "",
             "Peak \\|a_c\\| [m/s²] at [s], and % of linear's peak; the configured reading "
             "(`[metrics] lateral_acceleration`) is the other tables' a_c.", "",
             "| function | paper | " + " | ".join(READING_LABELS[n] for n in names) + " |",
             "|---|---|" + "---|" * len(names)]
    paper = {"exponential": f"{v['exponential_peak_lat_acc_mps2']:.2f} at {v['exponential_peak_lat_acc_time_s']:.2f}, "
                            f"{v['exponential_lat_acc_percent_of_linear']:.2f} %",
             "parabola": f"{v['parabola_lat_acc_percent_of_linear']:.2f} %", "linear": "100 %"}
    for fn in per[names[0]].index:
        cells = [f"{_f(d.loc[fn].peak_lat_acc_mps2)} at {_f(d.loc[fn].peak_lat_acc_time_s)}, "
                 f"{_f(d.loc[fn].lat_acc_percent_of_linear, 1)} %" for d in per.values()]
        lines.append(f"| {fn} | {paper.get(fn, '–')} | " + " | ".join(cells) + " |")
    highest = [str(d["peak_lat_acc_mps2"].idxmax()) for d in per.values()]  # index: the function names
    margins = [max_lat_acc_mps2 / d["peak_lat_acc_mps2"].max() for d in per.values()]
    lines += ["| highest peak | exponential | " + " | ".join(highest) + " |",
              "| smallest rollover margin a_c,max / peak | > 1 | " + " | ".join(f"{m:.2f}" for m in margins) + " |"]
    if "exponential" in per[names[0]].index and "slip_rate_dps" in series.columns:
        g = series[series["function"] == "exponential"]
        i = int(np.argmax(np.abs(g["heading_deg"].to_numpy())))
        rate = np.radians(g["slip_rate_dps"].to_numpy())
        lines += ["", f"At the exponential's heading peak ({g['t_s'].iloc[i]:.2f} s) ψ̇ = "
                  f"{np.radians(g['yaw_rate_dps'].iloc[i]):.3f} rad/s and β̇ = {rate[i]:.3f} rad/s; the largest "
                  f"\\|β̇\\| of the run is {np.abs(rate).max():.3f} rad/s (β̇: the backward difference of Eq. 2's β "
                  "over the last step, as the yaw rate)."]
    return lines


def _f(x: float, digits: int = 2) -> str:
    return "–" if x is None or (isinstance(x, float) and np.isnan(x)) else f"{x:.{digits}f}"


def tables(results_dir: Path, reference: Path | Traversable = REFERENCE) -> str:
    ref = tomllib.loads(reference.read_text())
    summary = pd.read_csv(results_dir / "summary.csv")
    series = pd.read_csv(results_dir / "timeseries.csv")
    config = load_config(results_dir / "config.toml")
    d = derive(series).set_index("function")
    s = summary.set_index("function")
    v = ref["section_v"]
    lines = ["### Table I: minimum total-potential angle at the initial position", "",
             "| function | paper [deg] | ours [deg] | difference [deg] |", "|---|---|---|---|"]
    for name, paper in ref["table_i_deg"].items():
        if name in s.index:
            ours = s.loc[name, "initial_min_angle_deg"]
            lines.append(f"| {name} | {paper:.2f} | {ours:.2f} | {ours - paper:+.2f} |")
    lines += ["", "### Peaks, gaps and deviation (paper Figs. 8–11)", "",
              "| function | peak heading [deg] at [s] | peak \\|a_c\\| [m/s²] at [s] | \\|a_c\\| % of linear | "
              "min gap [m] | max deviation [m] | avoidance [s] | "
              "counter-turn peak [deg], above half of it [s] | time to goal [s] |",
              "|---|---|---|---|---|---|---|---|---|"]
    for name in d.index:
        r = d.loc[name]
        lines.append(
            f"| {name} | {_f(r.peak_heading_deg, 1)} at {_f(r.peak_heading_time_s)} | "
            f"{_f(r.peak_lat_acc_mps2)} at {_f(r.peak_lat_acc_time_s)} | {_f(r.lat_acc_percent_of_linear, 1)} | "
            f"{_f(s.loc[name, 'min_gap_m'])} | {_f(s.loc[name, 'max_lateral_deviation_m'])} | "
            f"{_f(r.avoid_from_s)}–{_f(r.avoid_to_s)} | "
            f"{_f(r.counter_peak_deg, 1)}, {_f(r.counter_from_s)}–{_f(r.counter_to_s)} | "
            f"{_f(s.loc[name, 'time_to_goal_s'])} |")
    gap_order = " < ".join(s["min_gap_m"].sort_values().index)
    lines += ["", "### The paper's statements beside ours", "",
              "| quantity | paper | ours |", "|---|---|---|"]
    if "exponential" in d.index:
        e = d.loc["exponential"]
        lines += [
            f"| exponential peak heading | ~{v['exponential_peak_heading_deg']:.0f}° at "
            f"{v['exponential_peak_heading_time_s']:.2f} s | "
            f"{abs(e.peak_heading_deg):.1f}° at {e.peak_heading_time_s:.2f} s |",
            f"| exponential peak lateral acceleration | {v['exponential_peak_lat_acc_mps2']:.2f} m/s² at "
            f"{v['exponential_peak_lat_acc_time_s']:.2f} s | "
            f"{e.peak_lat_acc_mps2:.2f} m/s² at {e.peak_lat_acc_time_s:.2f} s |",
            f"| exponential \\|a_c\\| vs linear | {v['exponential_lat_acc_percent_of_linear']:.2f} % | "
            f"{e.lat_acc_percent_of_linear:.1f} % |",
        ]
    if "parabola" in d.index:
        lines.append(f"| parabola \\|a_c\\| vs linear | {v['parabola_lat_acc_percent_of_linear']:.2f} % | "
                     f"{d.loc['parabola'].lat_acc_percent_of_linear:.1f} % |")
    lines += [
        f"| avoidance window | {v['avoidance_start_s']}–{v['avoidance_end_s']} s | "
        + ", ".join(f"{n} {_f(d.loc[n].avoid_from_s)}–{_f(d.loc[n].avoid_to_s)} s" for n in d.index) + " |",
        f"| counter-turn back to the path | {v['counter_turn_start_s']}–{v['counter_turn_end_s']} s | "
        + ", ".join(f"{n} {_f(d.loc[n].counter_from_s)}–{_f(d.loc[n].counter_to_s)} s" for n in d.index) + " |",
        f"| gap ordering | linear closest, exponential widest | {gap_order} |",
        f"| rollover limit a_c,max (Eq. 5) | {v['rollover_limit_mps2']} m/s² | "
        f"{config.vehicle.max_lat_acc_mps2:.3f} m/s² with H = {config.vehicle.cog_height_m} m, "
        f"T = {config.vehicle.track_width_m} m |",
        f"| smallest rollover margin a_c,max / peak \\|a_c\\| | > 1 (no rollover) | {s['rollover_margin'].min():.2f} |",
    ]
    lines += readings_table(series, summary, ref, config.vehicle.max_lat_acc_mps2)
    return "\n".join(lines) + "\n"


def replace_block(doc: Path, block: str, begin: str = BEGIN, end: str = END) -> None:
    """Replace what stands between the markers ``begin`` and ``end`` of the Markdown file ``doc``."""
    text = doc.read_text()
    if begin not in text or end not in text:
        raise SystemExit(f"error: {doc} has no generated block ({begin} ... {end})")
    head, rest = text.split(begin, 1)
    _, tail = rest.split(end, 1)
    atomic_write_text(doc, f"{head}{begin}\n{block}{end}{tail}")


def write_block(block: str, doc: Path | None, begin: str = BEGIN, end: str = END) -> None:
    """A report's generated block: into ``doc`` between ``begin`` and ``end`` (``replace_block``), or printed
    where there is no ``doc``."""
    if doc:
        replace_block(doc, block, begin, end)
    else:
        print(block, end="")


def block_main(argv: list[str] | None, prog: str, description: str, results_help: str,
               names: tuple[str, ...], any_of: bool, tables) -> int:
    """The command line of a report that writes a named generated block from a results folder
    (``RESULTS [--doc DOC --block NAME]``): RESULTS must hold every file of ``names`` (or one, ``any_of``), else
    one ``error:`` line naming what is missing and exit status 2; ``tables(results) -> str`` makes the block."""
    p = argparse.ArgumentParser(prog=prog, description=description)
    p.add_argument("results", type=Path, help=results_help)
    p.add_argument("--doc", type=Path, help="replace a generated block of this Markdown file")
    p.add_argument("--block", help="the block's name (<!-- BEGIN NAME --> ... <!-- END NAME -->)")
    args = p.parse_args(argv)
    present = [(args.results / n).is_file() for n in names]
    if not (any(present) if any_of else all(present)):
        missing = names if any_of else [n for n, here in zip(names, present) if not here]
        print(f"error: no {' or '.join(missing)} in {args.results}", file=sys.stderr)
        return 2
    if bool(args.doc) != bool(args.block):
        print("error: --doc and --block go together", file=sys.stderr)
        return 2
    write_block(tables(args.results), args.doc, f"<!-- BEGIN {args.block} -->", f"<!-- END {args.block} -->")
    return 0


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m odgpf_sumo.report.paper_comparison",
                                description=__doc__.splitlines()[0])
    p.add_argument("results", type=Path, help="a run_scenario.py results folder")
    p.add_argument("--doc", type=Path, help="replace the generated block of this Markdown file")
    args = p.parse_args(argv)
    if not (args.results / "summary.csv").is_file():
        print(f"error: no summary.csv in {args.results}", file=sys.stderr)
        return 2
    write_block(tables(args.results), args.doc)
    return 0


if __name__ == "__main__":
    sys.exit(main())
