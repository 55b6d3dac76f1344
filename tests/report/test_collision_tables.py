"""A traffic batch's collision tables from hand-made runs.csv and comparison.csv rows: hand-worked cells."""

from __future__ import annotations

import math

import pandas as pd

from odgpf_sumo.report.collision_tables import main, other_table, rates_table, type_table


def _run(function, seed, collided=False, kind="", initiator="", lane_change="", reacted="", status="ok", **kw):
    return dict(run_id=f"s{seed}-{function}", seed=seed, function=function, status=status, collided=collided,
                collision_type=kind, collision_initiator=initiator, other_lane_change=lane_change,
                other_reacted=reacted, max_lateral_deviation_m=kw.pop("deviation", 2.0), **kw)


RUNS = [
    _run("linear", 0, True, "parked_obstacle", "ego", "False", "False"),  # as the batch writes them
    _run("linear", 1),
    _run("linear", 2, True, "struck_from_behind", "other", "False", "True"),
    _run("linear", 3, status="failed"),
    _run("modified", 0, True, "sideswipe_same_direction", "ego", "False", "False", deviation=5.0),
    _run("modified", 1, True, "sideswipe_same_direction", "both", "True", "False", deviation=4.0),
    _run("modified", 2, True, "struck_from_behind", "other", "False", "False"),
    # a failed run's leftover fields do not count
    _run("modified", 3, True, "head_on", "ego", "False", "False", status="failed"),
]


def _frame(rows):
    """The rows as pandas reads them back from a CSV file (empty cells NaN, flags bool or text)."""
    return pd.DataFrame(rows).replace("", math.nan)


def test_type_table_counts_each_type_by_initiator_over_ok_runs():
    lines = type_table(_frame(RUNS)).splitlines()
    assert lines[0] == "| collision type: collisions (ego / other / both) | linear | modified |"
    # CollisionType's order: struck_from_behind, ..., sideswipe_same_direction, ..., parked_obstacle; head_on only
    # in a failed run, so left out
    assert lines[2:] == ["| struck_from_behind | 1 (0 / 1 / 0) | 1 (0 / 1 / 0) |",
                         "| sideswipe_same_direction | 0 (0 / 0 / 0) | 2 (1 / 0 / 1) |",
                         "| parked_obstacle | 1 (1 / 0 / 0) | 0 (0 / 0 / 0) |",
                         "| **all** | 2 (1 / 1 / 0) | 3 (1 / 1 / 1) |"]


def test_other_table_counts_lane_changes_and_reactions_of_vehicles_hit():
    lines = other_table(_frame(RUNS)).splitlines()
    assert lines[2] == "| collisions with a vehicle (of all collisions) | 1 of 2 | 3 of 3 |"
    assert lines[3] == "| the other changed lane in its last second | 0 of 1 | 1 of 3 |"
    assert lines[4] == "| the other braked or steered in its last second | 1 of 1 | 0 of 3 |"
    # linear's one vehicle collision is other-initiated; modified's ego and both ones, no reaction
    assert lines[5] == "| ego-initiated, the other did not react | 0 of 0 | 2 of 2 |"
    # modified: (5 + 4 + 2) / 3 over its three ok runs, all three collisions with a vehicle
    assert lines[6] == ("| the ego's largest deviation from its path [m], mean: all ok runs "
                        "/ collisions with a vehicle "
                        "| 2.00 / 2.00 | 3.67 / 3.67 |")
    assert len(lines) == 7  # no near_miss column: no near-miss row


def test_other_table_counts_near_misses_where_the_batch_has_them():
    rows = [{**r, "near_miss": n} for r, n in zip(RUNS, [False, True, False, False, False, False, False, True])]
    lines = other_table(_frame(rows)).splitlines()
    assert lines[7] == "| near misses (min TTC below the threshold, no collision), of ok runs | 1 of 3 | 0 of 3 |"
    # linear: seed 0 collided, seed 1 a near miss, seed 2 collided; modified: all three collided
    assert lines[8] == "| near misses or collisions, of ok runs | 3 of 3 | 3 of 3 |"
    # seed 1: modified collided, linear a near miss; seeds 0 and 2 both collided; seed 3 failed in both
    assert lines[9] == "| seeds it collided in and linear did not (of them, linear's near misses) | – | 1 (1) |"
    assert lines[10] == "| seeds linear collided in and it did not (of them, its near misses) | – | 0 (0) |"


def _comparison(function, **kw):
    base = {"function": function, "runs": 400, "ok_runs": 398,
                "collision_rate": 0.1, "collision_rate_ci95_low": 0.07456, "collision_rate_ci95_high": 0.13294,
                "ego_initiated_collision_rate": 0.0625, "ego_initiated_collision_rate_ci95_low": 0.04249,
                "ego_initiated_collision_rate_ci95_high": 0.09105}
    return {**base, **kw}


def _paired(rate, d, low, high, z, p):
    key = f"{rate}_diff_vs_linear"
    return {key: d, f"{key}_ci95_low": low, f"{key}_ci95_high": high, f"{key}_mcnemar_z": z,
            f"{key}_mcnemar_p": p}


def _modified(**kw):
    return _comparison("modified", collision_rate=0.14, collision_rate_ci95_low=0.1087, collision_rate_ci95_high=0.1786,
                       **_paired("collision_rate", 0.04, 0.0131, 0.0668, 2.828, 0.00766),
                       **_paired("ego_initiated_collision_rate", 0.0, -0.02, 0.02, math.nan, 1.0), **kw)


def test_rates_table_without_ttc_columns():
    linear = _comparison("linear", **_paired("collision_rate", *[math.nan] * 5),
                         **_paired("ego_initiated_collision_rate", *[math.nan] * 5))
    lines = rates_table(pd.DataFrame([linear, _modified()])).splitlines()
    assert lines[0] == ("| function | ok runs | collision rate | Δ collision rate vs linear [pp] | McNemar z (p) "
                        "| ego-initiated rate | Δ ego-initiated rate vs linear [pp] | McNemar z (p) |")
    assert lines[2] == "| linear | 398/400 | 10.0 % [7.5, 13.3] | – | – | 6.2 % [4.2, 9.1] | – | – |"
    assert lines[3] == ("| modified | 398/400 | 14.0 % [10.9, 17.9] | +4.0 [+1.3, +6.7] | +2.83 (p = 0.008) "
                        "| 6.2 % [4.2, 9.1] | +0.0 [-2.0, +2.0] | no discordant seed (p = 1.000) |")


def test_rates_table_with_ttc_columns_and_a_paired_near_miss_rate():
    ttc = {"near_miss_rate": 0.25, "near_miss_rate_ci95_low": 0.21, "near_miss_rate_ci95_high": 0.2946,
               "min_ttc_s_mean": 3.456, "min_ttc_s_ci95_low": 3.2, "min_ttc_s_ci95_high": 3.7}
    modified = _modified(**ttc, **_paired("near_miss_rate", 0.05, 0.02, 0.08, 3.5, 0.0004),
                         min_ttc_s_diff_vs_linear_mean=-0.5, min_ttc_s_diff_vs_linear_ci95_low=-0.75,
                         min_ttc_s_diff_vs_linear_ci95_high=-0.25)
    lines = rates_table(pd.DataFrame([_comparison("linear", **ttc), modified])).splitlines()
    assert lines[0].endswith("| near-miss rate | Δ near-miss rate vs linear [pp] | McNemar z (p) | mean min TTC [s] "
                             "| Δ mean min TTC vs linear [s] |")
    assert lines[2].endswith("| 25.0 % [21.0, 29.5] | – | – | 3.46 [3.20, 3.70] | – |")
    assert lines[3].endswith("| 25.0 % [21.0, 29.5] | +5.0 [+2.0, +8.0] | +3.50 (p < 0.001) | 3.46 [3.20, 3.70] "
                             "| -0.50 [-0.75, -0.25] |")


def test_rates_table_with_ttc_but_no_paired_near_miss_rate():
    ttc = {"near_miss_rate": 0.25, "near_miss_rate_ci95_low": 0.21, "near_miss_rate_ci95_high": 0.2946,
               "min_ttc_s_mean": 3.456, "min_ttc_s_ci95_low": 3.2, "min_ttc_s_ci95_high": 3.7}
    lines = rates_table(pd.DataFrame([_comparison("linear", **ttc)])).splitlines()
    assert lines[0].endswith("| McNemar z (p) | near-miss rate | mean min TTC [s] | Δ mean min TTC vs linear [s] |")
    assert lines[2].endswith("| 25.0 % [21.0, 29.5] | 3.46 [3.20, 3.70] | – |")


def test_cli_writes_the_named_block_from_csv_files(tmp_path, capsys):
    assert main([str(tmp_path)]) == 2
    assert capsys.readouterr().err.startswith("error: no runs.csv or comparison.csv in ")
    pd.DataFrame(RUNS).to_csv(tmp_path / "runs.csv", index=False)
    linear = _comparison("linear", **_paired("collision_rate", *[math.nan] * 5),
                         **_paired("ego_initiated_collision_rate", *[math.nan] * 5))
    pd.DataFrame([linear, _modified()]).to_csv(tmp_path / "comparison.csv", index=False)
    doc = tmp_path / "doc.md"
    doc.write_text("before\n<!-- BEGIN collisions:x -->\nold\n<!-- END collisions:x -->\nafter\n")
    assert main([str(tmp_path), "--doc", str(doc), "--block", "collisions:x"]) == 0
    text = doc.read_text()
    assert "old" not in text and text.startswith("before\n<!-- BEGIN collisions:x -->\n| function | ok runs |")
    assert "| **all** | 2 (1 / 1 / 0) | 3 (1 / 1 / 1) |\n" in text
    assert text.endswith("| 2.00 / 2.00 | 3.67 / 3.67 |\n"
                         "<!-- END collisions:x -->\nafter\n")
    assert main([str(tmp_path), "--doc", str(doc)]) == 2
