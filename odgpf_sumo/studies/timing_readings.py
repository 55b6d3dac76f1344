"""The timing search under each reading of Eq. 4 (issue 21), from the committed search logs.

    python -m odgpf_sumo.studies.timing_readings LOG... [--doc docs/paper-comparison.md] [--figures DIR]
                                                [--presets DIR]

Each LOG is one ``studies.calibrate`` search (JSON lines, gzip-compressed where the name ends .gz) whose
header names its ``lateral_acceleration``; a reading may have several (other seeds). Prints (or writes
into ``--doc``'s generated block) the searches side by side, the Section V findings' shares, the two
peak times' joint miss and, per reading, the Pareto front of its best search (the lowest score);
``--figures`` writes that front's figure (paper_timing_pareto_<reading>.png), ``--presets`` a
paper-timing-<reading>.toml for a reading where some setting meets every feature.
"""

from __future__ import annotations

import argparse
import math
import statistics
import sys
from pathlib import Path
from typing import NamedTuple

from odgpf_sumo.config import config_to_toml
from odgpf_sumo.config.choices import LateralAcceleration
from odgpf_sumo.report.paper_comparison import READING_LABELS, write_block
from odgpf_sumo.studies.calibrate import base_config, log_seconds, read_log, with_params
from odgpf_sumo.studies.calibration_report import GROUPS, conflicts, figure, group_misses, markdown, pareto_front
from odgpf_sumo.studies.timing_objective import MET, meets

BEGIN = "<!-- BEGIN GENERATED: python -m odgpf_sumo.studies.timing_readings -->"
END = "<!-- END GENERATED TIMING -->"
FINDINGS = (("exp_highest_lat_acc", "exponential has the highest peak \\|a_c\\|"),
            ("linear_smallest_gap", "linear keeps the smallest gap"),
            ("exp_most_deviation_modified_less", "exponential deviates most, modified less"),
            ("no_rollover", "no rollover (margin > 1)"))
"""The Section V findings among the search's hard constraints, as the tables name them."""
BASE = ("table_i", "no_collision", "reached_goal", "on_road")
"""The constraints a setting must keep for its findings to count (Table I, and a run that is the experiment)."""
TIMES = ("exp_peak_heading_time", "exp_peak_lat_acc_time")
"""The two peak times the conflict argument is about (3.25 s and 3.20 s)."""


class Search(NamedTuple):
    reading: LateralAcceleration
    header: dict
    records: list[dict]
    seconds: float | None
    """The search's wall time [s] (its log's footer)."""
    log: Path


def load(paths: list[Path]) -> list[Search]:
    """The searches of ``paths``, in the readings' order; error (SystemExit) for a log without a header."""
    out = []
    for path in paths:
        header, records = read_log(path)
        if header is None or not records:
            raise SystemExit(f"error: {path} is not a calibration log (no header or no evaluations)")
        out.append(Search(LateralAcceleration(header.get("lateral_acceleration", "yaw")), header, records,
                          log_seconds(path), path))
    order = list(LateralAcceleration)
    return sorted(out, key=lambda s: (order.index(s.reading), s.header["seed"]))


def _share(records: list[dict], key: str) -> str:
    base = [r for r in records if all(r["constraints"][k] for k in BASE)]
    if not base:
        return "–"
    return f"{sum(r['constraints'][key] for r in base) / len(base):.2f}"


def _time_joint(records: list[dict]) -> tuple[int, float]:
    """(feasible settings meeting both peak times, the smallest max of the two |terms| over feasible ones)."""
    feasible = [r for r in records if r["feasible"]]
    joint = [max(abs(r["terms"][t]) for t in TIMES) for r in feasible]
    return sum(j <= MET for j in joint), min(joint, default=float("nan"))


def best_searches(searches: list[Search]) -> list[Search]:
    """Each reading's search with the lowest score, in the readings' order."""
    out: dict[LateralAcceleration, Search] = {}
    for s in searches:
        top = min(r["score"] for r in s.records)
        if s.reading not in out or top < min(r["score"] for r in out[s.reading].records):
            out[s.reading] = s
    return list(out.values())


def _closest_peaks(records: list[dict]) -> str:
    """The smallest |a_c peak time - heading peak time| [s] of the feasible settings whose exponential run has
    a counter-turn (its avoidance ended before the run did: a heading peak at the last row is no peak) and
    how many of them have it."""
    gaps = [round(abs(r["values"]["exp_peak_lat_acc_time"] - r["values"]["exp_peak_heading_time"]), 9)
            for r in records if r["feasible"] and math.isfinite(r["values"]["exp_counter_from"])]
    if not gaps:
        return "–"
    low = min(gaps)
    return f"{low:.2f} s ({gaps.count(low)} of {len(gaps)})"


def overview(searches: list[Search]) -> list[str]:
    several = {r for r in LateralAcceleration if sum(s.reading is r for s in searches) > 1}
    labels = [READING_LABELS[s.reading.value] + (f", seed {s.header['seed']}" if s.reading in several else "")
              for s in searches]
    head = "| | " + " | ".join(labels) + " |"
    rule = "|---|" + "---|" * len(searches)
    rows = [head, rule]

    def row(name: str, cells) -> None:
        rows.append(f"| {name} | " + " | ".join(cells) + " |")

    row("budget, seed, wall time", (f"{s.header['budget']}, {s.header['seed']}, "
                                    + (f"{s.seconds:.0f} s" if s.seconds is not None else "–") for s in searches))
    row("one evaluation (four runs), median in a worker", (
        f"{statistics.median(r['seconds'] for r in s.records):.2f} s" for s in searches))
    row("evaluated", (str(len(s.records)) for s in searches))
    row("keep every hard constraint", (str(sum(r["feasible"] for r in s.records)) for s in searches))
    row("meet every feature", (str(sum(meets(r) for r in s.records)) for s in searches))
    row("best score", (f"{min(r['score'] for r in s.records):.1f}" for s in searches))
    for g in GROUPS:
        row(f"{g}: best max \\|miss\\|/tol. alone", (
            f"{min((group_misses(r)[g] for r in s.records if r['feasible']), default=float('nan')):.2f}"
            for s in searches))
    row("both peak times (3.25 s, 3.20 s) met: settings; best joint", (
        "{}; {:.2f}".format(*_time_joint(s.records)) for s in searches))
    row("closest a_c peak to the heading peak, settings with a counter-turn (paper: 0.05 s before)",
        (_closest_peaks(s.records) for s in searches))
    row("conflicting groups (best joint)", ("; ".join(f"{a} / {b} ({j:.2f})" for a, b, j in conflicts(s.records))
                                            or "none" for s in searches))
    rows += ["", "Share of the evaluated settings (those keeping Table I, no collision, the goal and the road) in "
             "which each Section V finding holds:", "", head, rule]
    for key, name in FINDINGS:
        row(name, (_share(s.records, key) for s in searches))
    return rows


def block(searches: list[Search], figures: str | None = "figures") -> str:
    """The generated Markdown: the overview, then each search's front; ``figures``: the figures' folder as the
    doc links it (None: no figure links)."""
    lines = overview(searches)
    for s in best_searches(searches):
        feasible = [r for r in s.records if r["feasible"]]
        front = pareto_front(s.records)
        lines += ["", f"#### Under {READING_LABELS[s.reading.value]}", "",
                  f"Log `{s.log.as_posix()}`: {len(s.records)} evaluated, {len(feasible)} keep every hard "
                  f"constraint, {sum(meets(r) for r in s.records)} meet every feature; the Pareto front "
                  f"({len(front)} settings), its extremes and best compromises:",
                  "", markdown(front, s.records).rstrip()]
        if figures is not None:
            lines += ["", f"![Pareto front under {s.reading.value}]({figures}/{figure_name(s.reading)})"]
    return "\n".join(lines) + "\n"


def figure_name(reading: LateralAcceleration) -> str:
    return f"paper_timing_pareto_{reading.value}.png"


def write_presets(searches: list[Search], out: Path) -> list[Path]:
    """paper-timing-<reading>.toml for each reading where a setting meets every feature (its best such one)."""
    written = []
    for reading in LateralAcceleration:
        meeting = [(r["score"], str(s.log), r["i"], r, s) for s in searches if s.reading is reading
                   for r in s.records if meets(r)]
        if not meeting:
            continue
        *_, b, s = min(meeting, key=lambda m: m[:3])
        network = Path(s.header["network"])
        config = with_params(base_config(network, Path(s.header["config"]) if s.header["config"] else None,
                                         s.reading), b["params"])
        path = out / f"paper-timing-{s.reading.value}.toml"
        note = (f"# Meets all ten of the paper's time features under [metrics] lateral_acceleration = "
                f"\"{s.reading.value}\": evaluation {b['i']} of {s.log.as_posix()} (score {b['score']:.2f}).\n")
        path.write_text(config_to_toml(config, note))
        written.append(path)
    return written


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m odgpf_sumo.studies.timing_readings",
                                description=__doc__.splitlines()[0])
    p.add_argument("logs", type=Path, nargs="+",
                   help="calibration logs (studies.calibrate --log): per reading, one or more (seeds)")
    p.add_argument("--doc", type=Path, help="replace this Markdown file's generated timing block")
    p.add_argument("--figures", type=Path, help="write each search's Pareto figure here")
    p.add_argument("--presets", type=Path, help="write paper-timing-<reading>.toml here where a setting meets all")
    args = p.parse_args(argv)
    missing = [str(x) for x in args.logs if not x.is_file()]
    if missing:
        print(f"error: no such log: {missing[0]}", file=sys.stderr)
        return 2
    searches = load(args.logs)
    if len({(s.reading, s.header["seed"]) for s in searches}) != len(searches):
        print("error: two logs are searches with the same lateral acceleration and seed", file=sys.stderr)
        return 2
    if args.figures:
        for s in best_searches(searches):
            figure(pareto_front(s.records), s.records, args.figures / figure_name(s.reading),
                   f"Timing search under {s.reading.value} (seed {s.header['seed']}): the four feature groups pairwise "
                   "(green: tolerance; met below and left)")
    if args.presets:
        for path in write_presets(searches, args.presets):
            print(f"wrote {path}")
    write_block(block(searches), args.doc, BEGIN, END)  # the links name the figures --figures writes
    return 0


if __name__ == "__main__":
    sys.exit(main())
