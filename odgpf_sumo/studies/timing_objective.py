"""The calibration's objective: how far a run's time profile is from the paper's quoted features (issue 14).

One term per quoted feature of Section V (Figs. 8 and 11), each the signed miss divided by its
tolerance, so that a feature is met where its term lies within [-1, 1]; the features come from
``paper_comparison.derive`` (the peaks, their times and the avoidance/counter-turn windows, as
the comparison defines them). Table I (within 0.5 deg), the four Section V findings
(``sensitivity.findings``), no collision, every function at the goal and on the road are hard
constraints: a setting that breaks one scores above every setting that keeps them all.
"""

from __future__ import annotations

import math
import tomllib
from dataclasses import dataclass

import numpy as np
import pandas as pd

from odgpf_sumo.report.paper_comparison import REFERENCE, derive
from odgpf_sumo.studies.sensitivity import findings

TABLE_I_TOLERANCE_DEG = 0.5
MISSING_TERM = 10.0
"""The term of a feature the run does not have (e.g. no counter-turn): ten tolerances off."""
MET = 1.0 + 1e-9
"""A feature is met where |term| <= MET: one tolerance, and the boundary in (the times are on a 0.05 s grid
and their tolerance is 7 steps, so a miss of exactly one tolerance is common; in floating point it came out
as 1 +- 1e-15 and was met on one side of the paper's time and missed on the other)."""
INFEASIBLE = 1000.0
"""Added to the score of a setting that breaks a hard constraint (plus 100 per broken one)."""


@dataclass(frozen=True)
class Feature:
    name: str
    function: str
    column: str
    """paper_comparison.derive's column."""
    reference: str
    """paper_reference.toml's [section_v] key."""
    tolerance: float
    unit: str
    group: str
    """Which of the four quoted shapes it belongs to (the Pareto front's axes)."""


FEATURES = (
    Feature("exp_peak_heading", "exponential", "abs_peak_heading_deg", "exponential_peak_heading_deg", 3.5, "deg",
            "heading peak"),
    Feature("exp_peak_heading_time", "exponential", "peak_heading_time_s", "exponential_peak_heading_time_s", 0.35,
            "s", "heading peak"),
    Feature("exp_peak_lat_acc", "exponential", "peak_lat_acc_mps2", "exponential_peak_lat_acc_mps2", 0.37, "m/s²",
            "a_c peak"),
    Feature("exp_peak_lat_acc_time", "exponential", "peak_lat_acc_time_s", "exponential_peak_lat_acc_time_s", 0.35,
            "s", "a_c peak"),
    Feature("exp_lat_acc_percent", "exponential", "lat_acc_percent_of_linear", "exponential_lat_acc_percent_of_linear",
            13.0, "%", "a_c ratios"),
    Feature("parabola_lat_acc_percent", "parabola", "lat_acc_percent_of_linear", "parabola_lat_acc_percent_of_linear",
            9.0, "%", "a_c ratios"),
    Feature("exp_avoid_from", "exponential", "avoid_from_s", "avoidance_start_s", 0.5, "s", "windows"),
    Feature("exp_avoid_to", "exponential", "avoid_to_s", "avoidance_end_s", 0.5, "s", "windows"),
    Feature("exp_counter_from", "exponential", "counter_from_s", "counter_turn_start_s", 0.5, "s", "windows"),
    Feature("exp_counter_to", "exponential", "counter_to_s", "counter_turn_end_s", 0.5, "s", "windows"),
)
GROUPS = tuple(dict.fromkeys(f.group for f in FEATURES))
CONSTRAINTS = ("table_i", "exp_highest_lat_acc", "linear_smallest_gap", "exp_most_deviation_modified_less",
               "no_rollover", "no_collision", "reached_goal", "on_road")


def reference() -> tuple[dict[str, float], dict[str, float]]:
    """(Table I [deg] by function, [section_v]) of paper_reference.toml."""
    ref = tomllib.loads(REFERENCE.read_text())
    return ref["table_i_deg"], ref["section_v"]


@dataclass(frozen=True)
class Evaluation:
    values: dict[str, float]
    """Each feature's value in our run."""
    terms: dict[str, float]
    """(value - paper) / tolerance for each feature."""
    constraints: dict[str, bool]

    @property
    def feasible(self) -> bool:
        return all(self.constraints.values())

    @property
    def meets(self) -> bool:
        """Every feature within its tolerance and every hard constraint kept."""
        return self.feasible and all(abs(z) <= MET for z in self.terms.values())

    @property
    def score(self) -> float:
        """Sum of the squared terms, plus INFEASIBLE and 100 per broken constraint."""
        s = float(sum(min(z * z, MISSING_TERM ** 2) for z in self.terms.values()))
        broken = sum(not ok for ok in self.constraints.values())
        return s + (INFEASIBLE + 100.0 * broken if broken else 0.0)

    def group_misses(self) -> dict[str, float]:
        """Per feature group, the largest |term| (<= 1: the group is met)."""
        return {g: max(abs(self.terms[f.name]) for f in FEATURES if f.group == g) for g in GROUPS}


def meets(record: dict) -> bool:
    """``Evaluation.meets`` of a logged evaluation, from its terms and constraints (logs from before MET have a
    ``meets`` flag that missed the boundary on one side)."""
    return bool(record["feasible"]) and all(abs(z) <= MET for z in record["terms"].values())


def feature_values(series: pd.DataFrame) -> dict[str, float]:
    """The features of FEATURES from a timeseries (timeseries.csv's columns, with ``function``)."""
    d = derive(series).set_index("function")
    d["abs_peak_heading_deg"] = d["peak_heading_deg"].abs()
    out = {}
    for f in FEATURES:
        # the feature columns are numbers (pandas' stubs cannot know a column's type)
        out[f.name] = float(d.loc[f.function, f.column]) if f.function in d.index else math.nan  # type: ignore[arg-type]
    return out


def terms(values: dict[str, float], section_v: dict[str, float]) -> dict[str, float]:
    """(value - paper) / tolerance per feature; MISSING_TERM where the value is missing."""
    out = {}
    for f in FEATURES:
        v = values[f.name]
        out[f.name] = MISSING_TERM if not np.isfinite(v) else (v - section_v[f.reference]) / f.tolerance
    return out


def constraints(summary: pd.DataFrame, table_i: dict[str, float]) -> dict[str, bool]:
    """The hard constraints from the four functions' summary rows (summary.csv's columns)."""
    rows = summary.copy()
    rows["table_i_error_deg"] = rows["initial_min_angle_deg"] - rows["function"].map(table_i)
    found = findings(rows)
    return {
        "table_i": bool(found["table_i_max_error_deg"] <= TABLE_I_TOLERANCE_DEG),
        "exp_highest_lat_acc": found["exp_highest_lat_acc"],
        "linear_smallest_gap": found["linear_smallest_gap"],
        "exp_most_deviation_modified_less": found["exp_most_deviation_modified_less"],
        "no_rollover": found["no_rollover"],
        "no_collision": found["collisions"] == 0,
        "reached_goal": bool(rows["reached_goal"].astype(bool).all()),
        "on_road": not bool(rows["left_road"].astype(bool).any()),
    }


def evaluate(series: pd.DataFrame, summary: pd.DataFrame) -> Evaluation:
    """The objective of one setting's four runs."""
    table_i, section_v = reference()
    values = feature_values(series)
    return Evaluation(values, terms(values, section_v), constraints(summary, table_i))
