"""Issue 19's measured grid, written up from its batches' results files: for each scenario, each speed law
(constant, free_distance, follow) without and with ``[field] predict_s``, each function, the outcomes and
their paired differences, so that docs/method.md's numbers are computed, not typed in.

    python -m odgpf_sumo.studies.speed_law_grid RESULTS_DIR SCENARIO [--doc docs/method.md --block NAME]
    python -m odgpf_sumo.studies.speed_law_grid RESULTS_DIR --headline [--doc ... --block NAME]

RESULTS_DIR holds one folder per batch, named ``SCENARIO-LAW`` or ``SCENARIO-LAW-predict`` (e.g.
docs/data/speed-laws/cut_in-follow-predict/), each with the batch's ``runs.csv`` and ``config.toml``; the law
and predict_s are read from the config.toml ([controller] speed_law, [field] predict_s; a batch made before
predict_s existed has none, which is 0). Every batch of one scenario runs the same seeds, so a seed's
traffic is the same in all of them: a run pairs with the run of the same seed and function in another
batch.

Per scenario, two tables:

* **outcomes**, one row per law, predict_s and function, from runs.csv's finished runs: the collisions by
  initiator (ego / other / both; ``collision_initiator``) and by what was hit (``collision_with_role``: the
  scenario's obstacles or traffic), the collision rate with its 95 % Wilson interval,
  the goal rate (``reached_goal``), the stopped rate (``end_reason`` stopped) and the time to goal's mean over
  the runs that reached it (n);
* **paired differences**, the same rows: the collision and goal rates' differences (percentage points,
  Newcombe's interval, McNemar's exact p: ``batch.stats.paired_proportion``) and the time to goal's mean
  difference (t interval over the seeds where both reached the goal: ``batch.stats.paired_difference``),
  first against the constant law (same function and predict_s: does braking help?), then against the same
  law without prediction (does prediction help?).

``--headline``: one row per scenario, law and predict_s, the four functions' runs summed, with the runs that
braked (a peak deceleration of at least BRAKED_MPS2), that left the road (``left_road``) and the mean of the
ego's largest deviation from its path (``max_lateral_deviation_m``); then, run by run against the baseline
(constant at the same predict_s; constant with prediction against constant without), how many paired runs
moved from one outcome (goal, collision, stopped, other) to another.
"""

from __future__ import annotations

import argparse
import math
import sys
import tomllib
from pathlib import Path
from typing import NamedTuple

import numpy as np
import pandas as pd

from odgpf_sumo.batch.stats import paired_difference, paired_proportion, wilson_interval
from odgpf_sumo.core.collisions import Initiator
from odgpf_sumo.report.paper_comparison import write_block

DASH = "–"
LAWS = ("constant", "free_distance", "follow")
"""The speed laws in table order (choices.SpeedLaw's values); the first is the baseline of the paired columns."""
SCENARIOS = ("paper", "slow_lead", "cut_in")
INITIATORS = tuple(i.value for i in Initiator)
BRAKED_MPS2 = 1.0
"""The headline's "braked": a run whose peak deceleration (``peak_decel_mps2``) reached this [m/s²]."""


class Batch(NamedTuple):
    """One batch folder of the grid."""
    scenario: str
    law: str
    predict_s: float
    runs: pd.DataFrame
    """runs.csv's finished runs (status ok)."""


def _flags(values: pd.Series) -> pd.Series:
    return values.astype(str).str.strip().str.lower().isin(("true", "1", "1.0"))


def _text(values: pd.Series) -> pd.Series:
    return values.astype(object).where(values.notna(), "").astype(str).str.strip()


def load(results: Path) -> list[Batch]:
    """Every batch folder of ``results`` (named SCENARIO-LAW[-predict], with runs.csv and config.toml), in
    SCENARIOS x LAWS x (without, with prediction) order; folders of other names are left out."""
    found = []
    for folder in sorted(p for p in results.iterdir() if (p / "runs.csv").is_file() and (p / "config.toml").is_file()):
        name = folder.name.removesuffix("-predict")
        scenario = next((s for s in SCENARIOS if name.startswith(s + "-")), None)
        if scenario is None:
            continue
        config = tomllib.loads((folder / "config.toml").read_text())
        law = config.get("controller", {}).get("speed_law", "constant")
        if name != f"{scenario}-{law}":
            raise ValueError(f"{folder}: its config.toml's speed_law is {law!r}, not its name's")
        predict_s = float(config.get("field", {}).get("predict_s", 0.0))
        if (predict_s > 0) != folder.name.endswith("-predict"):
            raise ValueError(f"{folder}: its config.toml's predict_s is {predict_s}, not what its name says")
        runs = pd.read_csv(folder / "runs.csv")
        found.append(Batch(scenario, law, predict_s, runs[runs["status"] == "ok"]))
    order = {(s, law): i for i, (s, law) in enumerate((s, law) for s in SCENARIOS for law in LAWS)}
    return sorted(found, key=lambda b: (order.get((b.scenario, b.law), len(order)), b.predict_s))


def _pct(x: float) -> str:
    return DASH if not math.isfinite(x) else f"{100 * x:.0f} %"


def _interval(p, low, high) -> str:
    return DASH if not math.isfinite(p) else f"{100 * p:.0f} % [{100 * low:.0f}, {100 * high:.0f}]"


def _predict(b: Batch) -> str:
    return f"{b.predict_s:g} s" if b.predict_s > 0 else "off"


def _collisions(rows: pd.DataFrame) -> str:
    hit = rows[_flags(rows["collided"])]
    initiator = _text(hit["collision_initiator"])
    counts = " / ".join(str(int((initiator == i).sum())) for i in INITIATORS)
    unknown = len(hit) - int(initiator.isin(INITIATORS).sum())
    return f"{len(hit)} ({counts}" + (f"; {unknown} none" if unknown else "") + ")"


def _roles(rows: pd.DataFrame) -> str:
    """'obstacle / traffic': the collisions with the parked (or scenario) obstacles and with traffic."""
    role = _text(rows[_flags(rows["collided"])]["collision_with_role"])
    return f"{int((role == 'obstacle').sum())} / {int((role == 'traffic').sum())}"


def _goal_time(rows: pd.DataFrame) -> str:
    t = rows["time_to_goal_s"].astype(float)
    t = t[np.isfinite(t)]
    return f"{t.mean():.2f} ({len(t)})" if len(t) else f"{DASH} (0)"


def outcomes_table(batches: list[Batch]) -> str:
    head = ["speed law", "predict_s", "function", "ok runs", "collisions (ego / other / both)",
            "with obstacle / traffic", "collision rate [95 % CI]", "goal rate", "stopped rate",
            "time to goal [s], mean (n)"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for b in batches:
        for function, rows in b.runs.groupby("function", sort=False):
            n = len(rows)
            hit = wilson_interval(int(_flags(rows["collided"]).sum()), n)
            goal = _flags(rows["reached_goal"]).mean()
            stopped = (_text(rows["end_reason"]) == "stopped").mean()
            lines.append(f"| {b.law} | {_predict(b)} | {function} | {n} | {_collisions(rows)} | {_roles(rows)} | "
                         f"{_interval(hit.mean, hit.low, hit.high)} | {_pct(goal)} | {_pct(stopped)} | "
                         f"{_goal_time(rows)} |")
    return "\n".join(lines) + "\n"


def _pairs(a: pd.DataFrame, b: pd.DataFrame) -> tuple[pd.DataFrame, pd.DataFrame]:
    """The rows of ``a`` and ``b`` (one function's finished runs) of the seeds both have, in seed order."""
    a, b = a.set_index("seed"), b.set_index("seed")
    seeds = a.index.intersection(b.index).sort_values()
    return a.loc[seeds], b.loc[seeds]


def _p(p: float) -> str:
    return "p < 0.001" if p < 0.001 else f"p = {p:.2f}"


def _rate_diff(a: pd.Series, b: pd.Series) -> str:
    d = paired_proportion([bool(x) for x in a], [bool(x) for x in b])
    if d.n == 0:
        return DASH
    return f"{100 * d.difference:+.0f} [{100 * d.low:+.0f}, {100 * d.high:+.0f}] ({_p(d.mcnemar_p)})"


def _time_diff(a: pd.DataFrame, b: pd.DataFrame) -> str:
    d = paired_difference([float(x) for x in a["time_to_goal_s"]], [float(x) for x in b["time_to_goal_s"]])
    if d.n == 0:
        return DASH
    if d.n < 2:
        return f"{d.mean:+.2f} (1)"
    return f"{d.mean:+.2f} [{d.low:+.2f}, {d.high:+.2f}] ({d.n})"


def _against(rows: pd.DataFrame, base: Batch | None, function: str) -> list[str]:
    """Δ collision rate, Δ goal rate, Δ time to goal of ``rows`` against ``base``'s runs of ``function``."""
    if base is None:
        return [DASH] * 3
    a, b = _pairs(rows, base.runs[base.runs["function"] == function])
    if not len(a):
        return [DASH] * 3
    return [_rate_diff(_flags(a["collided"]), _flags(b["collided"])),
            _rate_diff(_flags(a["reached_goal"]), _flags(b["reached_goal"])), _time_diff(a, b)]


def paired_table(batches: list[Batch]) -> str:
    head = ["speed law", "predict_s", "function", "Δ collision rate vs constant [pp]", "Δ goal rate vs constant [pp]",
            "Δ time to goal vs constant [s] (pairs)", "Δ collision rate vs no prediction [pp]",
            "Δ goal rate vs no prediction [pp]", "Δ time to goal vs no prediction [s] (pairs)"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for b in batches:
        constant = next((c for c in batches if c.scenario == b.scenario and c.law == LAWS[0]
                         and c.predict_s == b.predict_s and b.law != LAWS[0]), None)
        unpredicted = next((c for c in batches if c.scenario == b.scenario and c.law == b.law and c.predict_s == 0
                            and b.predict_s > 0), None)
        for key, rows in b.runs.groupby("function", sort=False):
            function = str(key)
            cells = [b.law, _predict(b), function, *_against(rows, constant, function),
                     *_against(rows, unpredicted, function)]
            lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def headline_table(batches: list[Batch]) -> str:
    head = ["scenario", "speed law", "predict_s", "ok runs", "collisions (ego / other / both)",
            "with obstacle / traffic", "goals", "stopped", f"braked (peak decel. ≥ {BRAKED_MPS2:g} m/s²)",
            "left road", "largest deviation from the path [m], mean", "time to goal [s], mean (n)"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for b in batches:
        r = b.runs
        lines.append(f"| {b.scenario} | {b.law} | {_predict(b)} | {len(r)} | {_collisions(r)} | {_roles(r)} | "
                     f"{int(_flags(r['reached_goal']).sum())} | {int((_text(r['end_reason']) == 'stopped').sum())} | "
                     f"{int((r['peak_decel_mps2'].astype(float) >= BRAKED_MPS2).sum())} | "
                     f"{int(_flags(r['left_road']).sum())} | {r['max_lateral_deviation_m'].astype(float).mean():.2f} | "
                     f"{_goal_time(r)} |")
    return "\n".join(lines) + "\n"


OUTCOMES = ("goal", "collision", "stopped")
"""The outcomes of the transitions table; any other end (timeout, goal_off_path, ...) is "other"."""


def _outcome(rows: pd.DataFrame) -> pd.Series:
    """Each run's outcome: collision where it collided, else its end_reason among OUTCOMES, else other."""
    reason = _text(rows["end_reason"]).where(~_flags(rows["collided"]), "collision")
    return reason.where(reason.isin(OUTCOMES), "other")


def transitions_table(batches: list[Batch]) -> str:
    """Run by run, how a batch's outcomes differ from its baseline's (constant with the same predict_s; for
    constant with prediction, constant without): of the paired runs (same seed and function), how many went
    from each outcome to another; only the changes are counted, the rest is "unchanged"."""
    moves = [(a, b) for a in (*OUTCOMES, "other") for b in (*OUTCOMES, "other") if a != b]
    head = ["scenario", "speed law", "predict_s", "against", "pairs", "unchanged"] + [f"{a} → {b}" for a, b in moves
                                                                                       if a != "other" and b != "other"]
    head.append("to or from other")
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for b in batches:
        base = next((c for c in batches if c.scenario == b.scenario and c is not b and (
            (b.law != LAWS[0] and c.law == LAWS[0] and c.predict_s == b.predict_s)
            or (b.law == LAWS[0] and c.law == LAWS[0] and b.predict_s > 0 and c.predict_s == 0))), None)
        if base is None:
            continue
        mine = b.runs.assign(outcome=_outcome(b.runs)).set_index(["seed", "function"])["outcome"]
        theirs = base.runs.assign(outcome=_outcome(base.runs)).set_index(["seed", "function"])["outcome"]
        both = mine.index.intersection(theirs.index)
        now, before = mine.loc[both], theirs.loc[both]
        counts = {m: int(((before == m[0]) & (now == m[1])).sum()) for m in moves}
        against = f"{base.law}, predict_s {_predict(base)}"
        cells = [b.scenario, b.law, _predict(b), against, str(len(both)), str(int((now == before).sum()))]
        cells += [str(counts[m]) for m in moves if "other" not in m]
        cells.append(str(sum(v for m, v in counts.items() if "other" in m)))
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def tables(results: Path, scenario: str) -> str:
    """One scenario's two tables, a blank line between them."""
    batches = [b for b in load(results) if b.scenario == scenario]
    if not batches:
        raise ValueError(f"no batch of scenario {scenario!r} in {results}")
    return outcomes_table(batches) + "\n" + paired_table(batches)


def headline(results: Path) -> str:
    """The summed table and the transitions table, a blank line between them."""
    batches = load(results)
    return headline_table(batches) + "\n" + transitions_table(batches)


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m odgpf_sumo.studies.speed_law_grid",
                                description=__doc__.splitlines()[0])
    p.add_argument("results", type=Path, help="the folder of the grid's batch folders (SCENARIO-LAW[-predict])")
    p.add_argument("scenario", nargs="?", choices=SCENARIOS, help="one scenario's tables")
    p.add_argument("--headline", action="store_true", help="the summed table of every batch instead")
    p.add_argument("--doc", type=Path, help="replace a generated block of this Markdown file")
    p.add_argument("--block", help="the block's name (<!-- BEGIN NAME --> ... <!-- END NAME -->)")
    args = p.parse_args(argv)
    if bool(args.doc) != bool(args.block):
        print("error: --doc and --block go together", file=sys.stderr)
        return 2
    if bool(args.scenario) == args.headline:
        print("error: give a SCENARIO or --headline", file=sys.stderr)
        return 2
    if not args.results.is_dir():
        print(f"error: no folder {args.results}", file=sys.stderr)
        return 2
    try:
        text = headline(args.results) if args.headline else tables(args.results, args.scenario)
    except ValueError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    write_block(text, args.doc, f"<!-- BEGIN {args.block} -->", f"<!-- END {args.block} -->")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
