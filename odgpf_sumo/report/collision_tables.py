"""A traffic batch's collisions, written up from its results files (issue 18): who caused them, of what type,
how the other vehicle behaved, and the near misses, so that docs/batch.md's and docs/scenarios.md's
numbers are computed, not typed in.

    python -m odgpf_sumo.report.collision_tables BATCH_DIR [--doc docs/batch.md --block NAME]

BATCH_DIR holds the batch's ``runs.csv`` and ``comparison.csv`` (e.g. docs/results/<batch>/). With
``--doc``, the tables replace what stands between ``<!-- BEGIN NAME -->`` and ``<!-- END NAME -->``
(``report.paper_comparison.write_block``), as report.scenario_tables does.

Three tables:

* per function, from comparison.csv: the collision rate and the ego-initiated collision rate (runs whose
  ``collision_initiator`` is ego or both) with their 95 % Wilson intervals, each one's paired difference to
  linear (percentage points, Newcombe's interval) and McNemar's z and exact p; where the batch has the TTC
  columns, the near-miss rate (its paired difference if comparison.csv has one) and the mean minimum TTC
  (capped at the TTC horizon) with its paired difference. A batch without them gets no TTC columns;
* from runs.csv's finished runs, the collisions by ``collision_type`` and ``collision_initiator``, per
  function;
* from runs.csv, the collisions with a vehicle (any type but the parked obstacle): how often the
  other changed lane or braked or steered in the last second before contact, and the near misses.
"""

from __future__ import annotations

import math
from pathlib import Path

import pandas as pd

from odgpf_sumo.core.collisions import CollisionType, Initiator
from odgpf_sumo.report.paper_comparison import block_main

DASH = "–"
BASELINE = "linear"
PAIRED = (("collision_rate", "collision rate"), ("ego_initiated_collision_rate", "ego-initiated rate"))
"""The rates of the first table that always exist, with their headings."""
NEAR_MISS = "near_miss_rate"
MIN_TTC = "min_ttc_s"
INITIATORS = tuple(i.value for i in Initiator)


def _flags(values: pd.Series) -> pd.Series:
    """True where a runs.csv cell is a true flag (True, true, 1); False for false and empty cells."""
    return values.astype(str).str.strip().str.lower().isin(("true", "1", "1.0"))


def _finite(value) -> bool:
    return value is not None and not (isinstance(value, float) and math.isnan(value))


def _rate(r, name: str) -> str:
    """A rate in percent with its interval, one decimal."""
    if not _finite(r.get(name)):
        return DASH
    return f"{100 * r[name]:.1f} % [{100 * r[name + '_ci95_low']:.1f}, {100 * r[name + '_ci95_high']:.1f}]"


def _rate_diff(r, name: str) -> str:
    """A rate's paired difference to linear in percentage points, Newcombe's interval."""
    key = f"{name}_diff_vs_{BASELINE}"
    if r["function"] == BASELINE or not _finite(r.get(key)):
        return DASH
    return f"{100 * r[key]:+.1f} [{100 * r[key + '_ci95_low']:+.1f}, {100 * r[key + '_ci95_high']:+.1f}]"


def _p(p: float) -> str:
    return "p < 0.001" if p < 0.001 else f"p = {p:.3f}"


def _mcnemar(r, name: str) -> str:
    key = f"{name}_diff_vs_{BASELINE}"
    if r["function"] == BASELINE or not _finite(r.get(key + "_mcnemar_p")):
        return DASH
    z, p = r[key + "_mcnemar_z"], _p(r[key + "_mcnemar_p"])
    return f"{z:+.2f} ({p})" if _finite(z) else f"no discordant seed ({p})"


def _mean(r, name: str, digits: int = 2) -> str:
    if not _finite(r.get(f"{name}_mean")):
        return DASH
    return (f"{r[name + '_mean']:.{digits}f} [{r[name + '_ci95_low']:.{digits}f}, "
            f"{r[name + '_ci95_high']:.{digits}f}]")


def _mean_diff(r, name: str, digits: int = 2) -> str:
    key = f"{name}_diff_vs_{BASELINE}"
    if r["function"] == BASELINE or not _finite(r.get(key + "_mean")):
        return DASH
    return f"{r[key + '_mean']:+.{digits}f} [{r[key + '_ci95_low']:+.{digits}f}, {r[key + '_ci95_high']:+.{digits}f}]"


def has_ttc(comparison: pd.DataFrame) -> bool:
    """Whether the batch has the TTC columns (from the ttc change on)."""
    return NEAR_MISS in comparison.columns and f"{MIN_TTC}_mean" in comparison.columns


def rates_table(comparison: pd.DataFrame) -> str:
    """One row per function of comparison.csv: the paired rates, and the TTC measures where there are any."""
    ttc = has_ttc(comparison)
    near_paired = ttc and f"{NEAR_MISS}_diff_vs_{BASELINE}" in comparison.columns
    head = ["function", "ok runs"]
    for _, label in PAIRED:
        head += [label, f"Δ {label} vs linear [pp]", "McNemar z (p)"]
    if ttc:
        head += ["near-miss rate"] + (["Δ near-miss rate vs linear [pp]", "McNemar z (p)"] if near_paired else [])
        head += ["mean min TTC [s]", "Δ mean min TTC vs linear [s]"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for _, r in comparison.iterrows():
        cells = [r["function"], f"{int(r['ok_runs'])}/{int(r['runs'])}"]
        for name, _ in PAIRED:
            cells += [_rate(r, name), _rate_diff(r, name), _mcnemar(r, name)]
        if ttc:
            cells.append(_rate(r, NEAR_MISS))
            if near_paired:
                cells += [_rate_diff(r, NEAR_MISS), _mcnemar(r, NEAR_MISS)]
            cells += [_mean(r, MIN_TTC), _mean_diff(r, MIN_TTC)]
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def _ok(runs: pd.DataFrame) -> tuple[pd.DataFrame, list[str]]:
    ok = runs[runs["status"] == "ok"]
    return ok, list(dict.fromkeys(runs["function"]))


def _text(values: pd.Series) -> pd.Series:
    return values.astype(object).where(values.notna(), "").astype(str).str.strip()


def type_table(runs: pd.DataFrame) -> str:
    """Collisions of runs.csv's finished runs by type (rows, CollisionType's order, then any other value) and
    function (columns): each cell 'n (ego / other / both)' by collision_initiator; a type no function had is
    left out."""
    ok, functions = _ok(runs)
    hit = ok[_flags(ok["collided"])]
    kinds = _text(hit["collision_type"]).replace("", "(none)")
    initiator = _text(hit["collision_initiator"])
    known = [t.value for t in CollisionType]
    present = [t for t in known if (kinds == t).any()] + sorted(set(kinds) - set(known))
    lines = ["| collision type: collisions (ego / other / both) | " + " | ".join(functions) + " |",
             "|---|" + "---|" * len(functions)]
    for kind in present + ["all"]:
        cells = []
        for f in functions:
            mask = (hit["function"] == f) & ((kinds == kind) if kind != "all" else True)
            counts = [int((mask & (initiator == i)).sum()) for i in INITIATORS]
            cells.append(f"{int(mask.sum())} ({' / '.join(map(str, counts))})")
        label = "**all**" if kind == "all" else kind
        lines.append(f"| {label} | " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


NEAR = "near misses (min TTC below the threshold, no collision), of ok runs"
CONFLICT = "near misses or collisions, of ok runs"
DEVIATION = "the ego's largest deviation from its path [m], mean: all ok runs / collisions with a vehicle"


def _deviation(rows: pd.DataFrame) -> str:
    values = rows["max_lateral_deviation_m"].astype(float)
    return f"{values.mean():.2f}" if len(values) else DASH


def other_table(runs: pd.DataFrame) -> str:
    """Per function, from runs.csv's finished runs: the collisions with a vehicle (any collision_type but
    parked_obstacle, whose other_lane_change and other_reacted are False), of them those where the other
    changed lane or reacted (braked or steered) in its last second, the ego's mean largest deviation from its
    path (max_lateral_deviation_m) over all finished runs and over those collisions, and where the batch has
    them the near misses, the runs that were either (a conflict that came within the TTC threshold), and the
    discordant seeds against linear: where one of the two collided and the other did not, how often the
    other had a near miss (the same conflict, ending on the other side of contact)."""
    ok, functions = _ok(runs)
    hit = ok[_flags(ok["collided"])]
    with_vehicle = hit[_text(hit["collision_type"]) != CollisionType.PARKED_OBSTACLE.value]
    rows: dict[str, list[str]] = {"collisions with a vehicle (of all collisions)": [],
                                  "the other changed lane in its last second": [],
                                  "the other braked or steered in its last second": [],
                                  "ego-initiated, the other did not react": [], DEVIATION: []}
    if "near_miss" in ok.columns:
        rows[NEAR] = []
        rows[CONFLICT] = []
    for f in functions:
        v = with_vehicle[with_vehicle["function"] == f]
        n = len(v)
        reacted = _flags(v["other_reacted"])
        ego = _text(v["collision_initiator"]).isin(("ego", "both"))
        rows["collisions with a vehicle (of all collisions)"].append(f"{n} of {int((hit['function'] == f).sum())}")
        rows["the other changed lane in its last second"].append(f"{int(_flags(v['other_lane_change']).sum())} of {n}")
        rows["the other braked or steered in its last second"].append(f"{int(reacted.sum())} of {n}")
        rows["ego-initiated, the other did not react"].append(f"{int((ego & ~reacted).sum())} of {int(ego.sum())}")
        rows[DEVIATION].append(f"{_deviation(ok[ok['function'] == f])} / {_deviation(v)}")
        if "near_miss" in ok.columns:
            mine = ok[ok["function"] == f]
            near = _flags(mine["near_miss"])
            rows[NEAR].append(f"{int(near.sum())} of {len(mine)}")
            rows[CONFLICT].append(f"{int((near | _flags(mine['collided'])).sum())} of {len(mine)}")
    if "near_miss" in ok.columns and BASELINE in functions:
        rows[ONLY_THIS] = [_discordant(ok, f, BASELINE) for f in functions]
        rows[ONLY_LINEAR] = [_discordant(ok, BASELINE, f) for f in functions]
    lines = ["| | " + " | ".join(functions) + " |", "|---|" + "---|" * len(functions)]
    lines += [f"| {name} | " + " | ".join(values) + " |" for name, values in rows.items()]
    return "\n".join(lines) + "\n"


ONLY_THIS = "seeds it collided in and linear did not (of them, linear's near misses)"
ONLY_LINEAR = "seeds linear collided in and it did not (of them, its near misses)"


def _discordant(ok: pd.DataFrame, hit: str, other: str) -> str:
    """'n (k)': the seeds where ``hit`` collided and ``other`` ran without a collision, and of them those
    where ``other`` had a near miss; both runs finished."""
    if hit == other:
        return DASH
    a, b = (ok[ok["function"] == f].set_index("seed") for f in (hit, other))
    seeds = a.index.intersection(b.index)
    a, b = a.loc[seeds], b.loc[seeds]
    only = _flags(a["collided"]) & ~_flags(b["collided"])
    return f"{int(only.sum())} ({int((only & _flags(b['near_miss'])).sum())})"


def tables(results: Path) -> str:
    """The Markdown of a batch folder: the three tables, a blank line between them."""
    comparison, runs = pd.read_csv(results / "comparison.csv"), pd.read_csv(results / "runs.csv")
    return rates_table(comparison) + "\n" + type_table(runs) + "\n" + other_table(runs)


def main(argv: list[str] | None = None) -> int:
    return block_main(argv, "python -m odgpf_sumo.report.collision_tables", __doc__.splitlines()[0],
                      "a batch's results folder (runs.csv, comparison.csv)", ('runs.csv', 'comparison.csv'),
                      False, tables)


if __name__ == "__main__":
    raise SystemExit(main())
