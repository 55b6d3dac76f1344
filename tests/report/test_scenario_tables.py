"""docs/scenarios.md's tables from results files: hand-made CSV rows give the expected Markdown."""

from __future__ import annotations

import math

import pandas as pd

from odgpf_sumo.report.scenario_tables import batch_details, batch_table, main, single_run_table


def test_single_run_row():
    summary = pd.DataFrame([dict(function="linear", reached_goal=False, collided=True, collision_with_role="obstacle",
                                 collision_kind="ego_side", left_road=True, off_road_s=0.0, wrong_way_s=10.15,
                                 min_gap_obstacle_m=0.0, min_gap_traffic_m=math.inf, max_abs_lat_acc_mps2=1.834,
                                 time_to_goal_s=math.nan)])
    row = single_run_table(summary).splitlines()[2]
    assert row == "| linear | no | yes (obstacle, ego_side) | yes (0.00 / 10.15) | 0.00 | – | 1.83 | – |"


def _comparison(function, **kw):
    base = dict(function=function, runs=50, ok_runs=49, collision_rate=0.1, collision_rate_ci95_low=0.04,
                collision_rate_ci95_high=0.214, left_road_rate=0.0, left_road_rate_ci95_low=0.0,
                left_road_rate_ci95_high=0.0727, goal_rate=1.0, goal_rate_ci95_low=0.927, goal_rate_ci95_high=1.0,
                min_gap_m_mean=2.0, max_abs_lat_acc_mps2_mean=3.0)
    return {**base, **kw}


def test_batch_rows_round_rates_to_percent_and_show_paired_differences():
    comparison = pd.DataFrame([_comparison("linear"), _comparison(
        "modified", min_gap_m_diff_vs_linear_mean=0.62, min_gap_m_diff_vs_linear_ci95_low=0.47,
        min_gap_m_diff_vs_linear_ci95_high=0.77, max_abs_lat_acc_mps2_diff_vs_linear_mean=-0.5,
        max_abs_lat_acc_mps2_diff_vs_linear_ci95_low=-0.8, max_abs_lat_acc_mps2_diff_vs_linear_ci95_high=-0.2,
        min_gap_obstacle_m_diff_vs_linear_mean=math.nan)])
    linear, modified = batch_table(comparison).splitlines()[2:]
    assert linear == ("| linear | 49/50 | 10 % [4, 21] | 0 % [0, 7] | 100 % [93, 100] | 2.00 | – | 3.00 | – | – |")
    assert modified.endswith("| 2.00 | +0.62 [+0.47, +0.77] | 3.00 | -0.50 [-0.80, -0.20] | – |")


def test_batch_details_count_roles_gaps_and_sides_over_ok_runs():
    runs = pd.DataFrame([
        dict(function="linear", status="ok", collision_with_role="obstacle", min_gap_obstacle_m=0.0,
             initial_min_angle_deg=20.0, left_road=False, off_road_s=1.0, wrong_way_s=0.0),
        dict(function="linear", status="ok", collision_with_role=None, min_gap_obstacle_m=3.0,
             initial_min_angle_deg=-20.0, left_road=True, off_road_s=3.0, wrong_way_s=1.0),
        dict(function="linear", status="failed", collision_with_role="traffic", min_gap_obstacle_m=math.nan,
             initial_min_angle_deg=math.nan, left_road=None, off_road_s=math.nan, wrong_way_s=math.nan),
    ])
    lines = batch_details(runs).splitlines()
    assert lines[2] == "| collisions with obstacle / traffic | 1 / 0 |"
    assert lines[3].endswith("| 1.50 (0.00); 1 of 2 |")
    assert lines[4].endswith("| 1 / 1 |") and lines[5].endswith("| 0 of 1 / 1 of 1 |")
    assert lines[6].endswith("| 2.00; 0.50 |")


def test_cli_replaces_the_named_block_and_refuses_an_empty_folder(tmp_path, capsys):
    pd.DataFrame([_comparison("linear")]).to_csv(tmp_path / "comparison.csv", index=False)
    pd.DataFrame([dict(function="linear", status="ok", collision_with_role=None, min_gap_obstacle_m=2.0,
                       initial_min_angle_deg=1.0, left_road=False, off_road_s=0.0,
                       wrong_way_s=0.0)]).to_csv(tmp_path / "runs.csv",
                                                                                               index=False)
    doc = tmp_path / "doc.md"
    doc.write_text("a\n<!-- BEGIN x -->\nold\n<!-- END x -->\nb\n")
    assert main([str(tmp_path), "--doc", str(doc), "--block", "x"]) == 0
    text = doc.read_text()
    assert "old" not in text and "| linear | 50/50 |" not in text and "| linear | 49/50 |" in text
    assert text.startswith("a\n<!-- BEGIN x -->\n|") and text.endswith("<!-- END x -->\nb\n")
    assert main([str(tmp_path / "nothing")]) == 2
    assert capsys.readouterr().err.startswith("error: no summary.csv")
