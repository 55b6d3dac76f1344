"""comparison.csv: one row per function, from runs.csv's rows.

For each function: how many runs and failures, the collision, goal and
SUMO-reported collision rates with Wilson intervals (over the runs that finished), and for each metric the
mean with its Student-t 95 % interval, and the paired difference to the linear
function over the seeds where both ran (and the metric is finite for both:
time_to_goal_s only exists where the goal was reached), with its interval. The rates of PAIRED_RATES also get
their paired difference to linear over the same seeds: Newcombe's hybrid score interval for paired
proportions and McNemar's test (batch.stats.paired_proportion). min_ttc_s is capped at
[metrics] ttc_horizon_s (a run with no contact in sight, min_ttc_s = inf, counts as the horizon), so its
mean is over every finished run: a mean of a measure censored at the horizon.
"""

from __future__ import annotations

import math
from typing import Any, Mapping, Sequence

import pandas as pd

from odgpf_sumo.batch.io import STATUS_FAILED, STATUS_OK
from odgpf_sumo.batch.stats import mean_interval, paired_difference, paired_proportion, wilson_interval
from odgpf_sumo.config import MetricsConfig
from odgpf_sumo.core.collisions import Initiator

BASELINE = "linear"
"""Every function is compared with this one, seed by seed."""

COMPARED_METRICS = ("min_gap_m", "max_abs_lat_acc_mps2", "max_abs_yaw_rate_dps", "max_lateral_deviation_m",
                    "time_to_goal_s", "min_gap_obstacle_m", "min_gap_traffic_m", "off_road_s", "max_off_road_m",
                    "wrong_way_s", "traffic_in_range_s", "min_ttc_s", "ttc_below_s")
"""Metrics summarised in comparison.csv: min gap (to anything, to the obstacles, to traffic), peak
lateral acceleration, peak yaw rate, deviation from the path, time to the goal, time off the road and
how far off, time on the wrong way, time with traffic within lidar range, the smallest time to collision
(capped at the horizon: CAPPED_AT_HORIZON) and the time spent below the TTC threshold."""

CAPPED_AT_HORIZON = ("min_ttc_s",)
"""Metrics that are inf when nothing came within [metrics] ttc_horizon_s: counted as the horizon."""


RATES = {"collision_rate": "collided", "goal_rate": "reached_goal",
         "sumo_reported_collision_rate": "sumo_reported_collision", "left_road_rate": "left_road",
         "traffic_in_range_rate": "traffic_in_range_s", "ego_initiated_collision_rate": "collision_initiator",
         "near_miss_rate": "near_miss", "stopped_rate": "end_reason"}
"""Rates over the finished runs and the runs.csv column each counts. collided is our exact outline
check or SUMO's report; SUMO's alone is listed too, as SUMO's lane-based check also reports
vehicles side by side in one lane as colliding (docs/batch.md). left_road_rate: runs in which the ego
left its road (README); traffic_in_range_rate: runs in which some traffic vehicle came within lidar
range (traffic_in_range_s above zero); ego_initiated_collision_rate: runs whose collision the ego initiated,
alone or with the other (collision_initiator ego or both; docs/method.md); near_miss_rate: runs whose minimum
TTC fell below [metrics] ttc_threshold_s without a collision; stopped_rate: runs that ended standing
still (end_reason stopped: a speed law or a user controller, docs/method.md "Speed laws")."""

EGO_INITIATORS = (Initiator.EGO.value, Initiator.BOTH.value)
"""collision_initiator values that count as ego-initiated."""

PAIRED_RATES = ("collision_rate", "ego_initiated_collision_rate", "near_miss_rate")
"""Rates whose paired difference to the baseline comparison.csv gives (Newcombe's interval, McNemar's test)."""


def comparison_columns() -> list[str]:
    cols = ["function", "runs", "failures", "ok_runs"]
    for rate in RATES:
        cols += [rate, f"{rate}_ci95_low", f"{rate}_ci95_high"]
    for m in COMPARED_METRICS:
        cols += [f"{m}_n", f"{m}_mean", f"{m}_ci95_low", f"{m}_ci95_high"]
    for m in COMPARED_METRICS:
        cols += [f"{m}_pairs_vs_{BASELINE}", f"{m}_diff_vs_{BASELINE}_mean",
                 f"{m}_diff_vs_{BASELINE}_ci95_low", f"{m}_diff_vs_{BASELINE}_ci95_high"]
    for rate in PAIRED_RATES:
        cols += _paired_rate_columns(rate)
    return cols


def _paired_rate_columns(rate: str) -> list[str]:
    key = f"{rate}_diff_vs_{BASELINE}"
    return [f"{rate}_pairs_vs_{BASELINE}", key, f"{key}_ci95_low", f"{key}_ci95_high", f"{key}_mcnemar_z",
            f"{key}_mcnemar_p"]


def _truthy(value: Any) -> bool:
    """A flag or a duration counts when it is true or above zero."""
    return bool(value) if isinstance(value, bool) else (value is not None and float(value) > 0)


def _counts(row: Mapping[str, Any], column: str) -> bool:
    """Whether a run counts toward the rate of ``column`` (RATES)."""
    if column == "collision_initiator":
        return row.get(column) in EGO_INITIATORS
    if column == "end_reason":
        return row.get(column) == "stopped"
    return _truthy(row.get(column))


def _metric(rows: Sequence[Mapping[str, Any]], name: str, cap: float = math.inf) -> list[float]:
    """The metric of each row (NaN where the row lacks it, e.g. from a batch older than the column), at most
    ``cap``."""
    return [float("nan") if r.get(name) is None else min(float(r[name]), cap) for r in rows]


def comparison_frame(rows: Sequence[Mapping[str, Any]], functions: Sequence[str],
                     ttc_horizon_s: float = MetricsConfig.ttc_horizon_s) -> pd.DataFrame:
    """The comparison table of ``rows`` (runs.csv rows), one line per function in ``functions``' order;
    ``ttc_horizon_s``: the batch's [metrics] ttc_horizon_s (CAPPED_AT_HORIZON)."""
    caps = {m: ttc_horizon_s if m in CAPPED_AT_HORIZON else math.inf for m in COMPARED_METRICS}
    by_function = {f: [r for r in rows if r["function"] == f] for f in functions}
    ok = {f: {int(r["seed"]): r for r in rs if r["status"] == STATUS_OK} for f, rs in by_function.items()}
    baseline = ok.get(BASELINE)
    records = []
    for f in functions:
        runs, good = by_function[f], ok[f]
        rec: dict[str, object] = {"function": f, "runs": len(runs),
                                  "failures": sum(r["status"] == STATUS_FAILED for r in runs), "ok_runs": len(good)}
        good_rows = [good[s] for s in sorted(good)]
        for rate, column in RATES.items():
            iv = wilson_interval(sum(_counts(r, column) for r in good_rows), len(good_rows))
            rec.update({rate: iv.mean, f"{rate}_ci95_low": iv.low, f"{rate}_ci95_high": iv.high})
        for m in COMPARED_METRICS:
            iv = mean_interval(_metric(good_rows, m, caps[m]))
            rec.update({f"{m}_n": iv.n, f"{m}_mean": iv.mean, f"{m}_ci95_low": iv.low, f"{m}_ci95_high": iv.high})
        for m in COMPARED_METRICS:
            key = f"{m}_diff_vs_{BASELINE}"
            if baseline is None or f == BASELINE:
                rec.update({f"{m}_pairs_vs_{BASELINE}": 0 if baseline is None else None,
                            f"{key}_mean": math.nan, f"{key}_ci95_low": math.nan, f"{key}_ci95_high": math.nan})
                continue
            seeds = sorted(set(good) & set(baseline))
            iv = paired_difference(_metric([good[s] for s in seeds], m, caps[m]),
                                   _metric([baseline[s] for s in seeds], m, caps[m]))
            rec.update({f"{m}_pairs_vs_{BASELINE}": iv.n, f"{key}_mean": iv.mean,
                        f"{key}_ci95_low": iv.low, f"{key}_ci95_high": iv.high})
        for rate in PAIRED_RATES:
            names = _paired_rate_columns(rate)
            if baseline is None or f == BASELINE:
                rec.update(dict(zip(names, [0 if baseline is None else None, *[math.nan] * 5])))
                continue
            seeds = sorted(set(good) & set(baseline))
            column = RATES[rate]
            pp = paired_proportion([_counts(good[s], column) for s in seeds],
                                   [_counts(baseline[s], column) for s in seeds])
            rec.update(dict(zip(names, [pp.n, pp.difference, pp.low, pp.high, pp.mcnemar_z, pp.mcnemar_p])))
        records.append(rec)
    frame = pd.DataFrame(records, columns=comparison_columns())
    count_columns = ["runs", "failures", "ok_runs", *(f"{m}_n" for m in COMPARED_METRICS),
                     *(f"{m}_pairs_vs_{BASELINE}" for m in COMPARED_METRICS),
                     *(f"{rate}_pairs_vs_{BASELINE}" for rate in PAIRED_RATES)]
    for c in count_columns:
        frame[c] = frame[c].astype("Int64")
    return frame
