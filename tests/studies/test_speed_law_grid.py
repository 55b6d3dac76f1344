"""studies.speed_law_grid on hand-made batch folders: outcomes by initiator and the paired differences, worked
by hand."""

from __future__ import annotations

from pathlib import Path

import pandas as pd
import pytest

from odgpf_sumo.studies import speed_law_grid as slt

COLUMNS = ("seed", "function", "status", "collided", "collision_initiator", "collision_with_role", "reached_goal",
           "end_reason", "time_to_goal_s", "peak_decel_mps2", "left_road", "max_lateral_deviation_m")


def batch(root: Path, name: str, law: str, predict_s: float, rows: list[tuple]) -> None:
    folder = root / name
    folder.mkdir(parents=True)
    pd.DataFrame(rows, columns=list(COLUMNS)).to_csv(folder / "runs.csv", index=False)
    field = f"\n[field]\npredict_s = {predict_s}\n" if predict_s else ""
    (folder / "config.toml").write_text(f'[controller]\nspeed_law = "{law}"\n{field}')


NAN = float("nan")
CONSTANT = [(0, "linear", "ok", True, "ego", "obstacle", False, "collision", NAN, 0.0, False, 1.0),
            (1, "linear", "ok", True, "other", "traffic", False, "collision", NAN, 0.0, False, 1.0),
            (2, "linear", "ok", False, "", "", True, "goal", 14.0, 0.0, False, 1.0),
            (3, "linear", "ok", False, "", "", True, "goal", 15.0, 0.5, False, 1.0)]
FOLLOW = [(0, "linear", "ok", False, "", "", False, "stopped", NAN, 0.0, False, 1.0),
          (1, "linear", "ok", False, "", "", False, "stopped", NAN, 0.0, False, 1.0),
          (2, "linear", "ok", False, "", "", True, "goal", 15.0, 0.5, False, 1.0),
          (3, "linear", "ok", False, "", "", True, "goal", 17.0, 1.5, False, 1.0),
          (4, "linear", "failed", False, "", "", False, "", NAN, 0.0, False, 1.0)]  # a failed run counts nowhere
FOLLOW_PREDICT = [(0, "linear", "ok", True, "both", "traffic", False, "collision", NAN, 0.0, False, 1.0),
                  (1, "linear", "ok", False, "", "", True, "goal", 16.0, 1.0, True, 3.0),
                  (2, "linear", "ok", False, "", "", True, "goal", 15.0, 0.5, False, 1.0),
                  (3, "linear", "ok", False, "", "", True, "goal", 17.0, 1.5, False, 1.0)]


@pytest.fixture
def grid(tmp_path) -> Path:
    batch(tmp_path, "paper-constant", "constant", 0.0, CONSTANT)
    batch(tmp_path, "paper-follow", "follow", 0.0, FOLLOW)
    batch(tmp_path, "paper-follow-predict", "follow", 1.0, FOLLOW_PREDICT)
    (tmp_path / "notes").mkdir()  # not a batch: left out
    return tmp_path


def rows_of(table: str) -> list[list[str]]:
    return [[c.strip() for c in line.strip("|").split("|")] for line in table.splitlines()[2:]]


def test_outcomes_by_initiator_goal_stopped_and_time(grid):
    outcomes = rows_of(slt.tables(grid, "paper").split("\n\n")[0])
    assert [r[:4] for r in outcomes] == [["constant", "off", "linear", "4"], ["follow", "off", "linear", "4"],
                                         ["follow", "1 s", "linear", "4"]]
    assert outcomes[0][4:6] == ["2 (1 / 1 / 0)", "1 / 1"] and outcomes[0][6].startswith("50 % [")
    assert outcomes[0][7:] == ["50 %", "0 %", "14.50 (2)"]
    assert outcomes[1][4:6] == ["0 (0 / 0 / 0)", "0 / 0"] and outcomes[1][7:] == ["50 %", "50 %", "16.00 (2)"]
    assert outcomes[2][4:6] == ["1 (0 / 0 / 1)", "0 / 1"] and outcomes[2][9] == "16.00 (3)"


def test_paired_differences_against_constant_and_against_no_prediction(grid):
    paired = rows_of(slt.tables(grid, "paper").split("\n\n")[1])
    assert paired[0][3:] == ["–"] * 6  # constant without prediction: the baseline of both
    follow = paired[1]
    # collisions 0 of 4 against 2 of 4, both discordant seeds constant's: -50 pp, exact p = 2 x (1/2)^2 = 0.5
    assert follow[3].startswith("-50 [") and follow[3].endswith("(p = 0.50)")
    assert follow[4].startswith("+0 [") and follow[4].endswith("(p = 1.00)")
    # seeds 2 and 3 reach the goal in both: differences 1 and 2 s, mean 1.5, t(0.975, 1) = 12.706, se = 0.5
    assert follow[5] == "+1.50 [-4.85, +7.85] (2)"
    assert follow[6:] == ["–"] * 3
    predicted = paired[2]
    assert predicted[3:6] == ["–"] * 3  # no constant batch with prediction to pair with
    # against follow without prediction: collisions 1 vs 0 (+25 pp), goals 3 vs 2 (seed 1: +25 pp)
    assert predicted[6].startswith("+25 [") and predicted[7].startswith("+25 [")
    assert predicted[8] == "+0.00 [+0.00, +0.00] (2)"


def test_headline_sums_the_functions(grid):
    rows = rows_of(slt.headline(grid))
    assert rows[0] == ["paper", "constant", "off", "4", "2 (1 / 1 / 0)", "1 / 1", "2", "0", "0", "0", "1.00",
                       "14.50 (2)"]
    assert rows[2] == ["paper", "follow", "1 s", "4", "1 (0 / 0 / 1)", "0 / 1", "3", "0", "2", "1", "1.50",
                       "16.00 (3)"]


def test_a_folder_whose_config_is_not_its_name_is_one_error_line(tmp_path, capsys):
    batch(tmp_path, "paper-follow", "free_distance", 0.0, FOLLOW)
    assert slt.main([str(tmp_path), "paper"]) == 2
    err = capsys.readouterr().err
    assert err.startswith("error: ") and "speed_law is 'free_distance'" in err and len(err.splitlines()) == 1
    assert slt.main([str(tmp_path / "none"), "paper"]) == 2
    assert slt.main([str(tmp_path)]) == 2  # neither a scenario nor --headline


def test_transitions_count_each_paired_runs_change_of_outcome(grid):
    table = slt.headline(grid).split("\n\n")[1]
    head, rows = table.splitlines()[0], rows_of(table)
    columns = [c.strip() for c in head.strip("|").split("|")]
    # only follow without prediction has a baseline here (no constant batch with prediction)
    assert len(rows) == 1
    row = dict(zip(columns, rows[0]))
    assert row["against"] == "constant, predict_s off" and row["pairs"] == "4" and row["unchanged"] == "2"
    assert row["collision → stopped"] == "2" and row["goal → collision"] == "0" and row["to or from other"] == "0"
