"""runs.csv lines, their order, and the journal."""

import json
import math

import pytest

from odgpf_sumo.batch.io import METRIC_COLUMNS, RUN_COLUMNS, Journal, RunsTable, csv_line
from odgpf_sumo.errors import UserError


def _row(seed, function, **values):
    row = {c: None for c in RUN_COLUMNS}
    row.update(run_id=f"s{seed}-{function}", seed=seed, function=function, traffic="100", status="ok", error="")
    row.update(values)
    return row


def test_columns_start_as_the_issue_lists_them():
    assert RUN_COLUMNS[:7] == ("run_id", "seed", "function", "traffic", "mean_vehicles", "status", "error")
    assert RUN_COLUMNS[7:7 + len(METRIC_COLUMNS)] == METRIC_COLUMNS
    assert "function" not in METRIC_COLUMNS and "min_gap_m" in METRIC_COLUMNS
    assert RUN_COLUMNS[7 + len(METRIC_COLUMNS):] == ("removed_at_start", "ahead_at_start", "warmup_s",
                                                            "code_version")


def test_csv_line_writes_floats_in_full_nan_empty_and_quotes_errors():
    line = csv_line(_row(3, "linear", mean_vehicles=0.1 + 0.2, min_gap_m=math.inf, time_to_goal_s=math.nan,
                         collided=False, steps=12, error='SumoError: a, "b"', status="failed"))
    cells = line.rstrip("\n")
    assert cells.startswith('s3-linear,3,linear,100,0.30000000000000004,failed,"SumoError: a, ""b""",')
    assert ",False," in cells and ",inf," in cells and ",12," in cells
    assert line.endswith("\n") and line.count("\n") == 1


def test_runs_table_sorts_by_seed_number_then_function_order():
    table = RunsTable(["linear", "parabola", "exponential"])
    for seed, function in [(10, "linear"), (2, "exponential"), (2, "linear"), (10, "parabola"), (2, "parabola")]:
        table.add(_row(seed, function))
    ids = [line.split(",")[0] for line in table.text().splitlines()[1:]]
    assert ids == ["s2-linear", "s2-parabola", "s2-exponential", "s10-linear", "s10-parabola"]
    assert table.text().splitlines()[0] == ",".join(RUN_COLUMNS)


def test_journal_round_trip_keeps_every_float(tmp_path):
    journal = Journal(tmp_path, "abc")
    journal.open()
    journal.write(_row(1, "linear", mean_vehicles=1 / 3, min_gap_m=math.inf, time_to_goal_s=math.nan))
    rows = Journal(tmp_path, "abc").load()
    row = rows[(1, "linear")]
    assert row["mean_vehicles"] == 1 / 3 and row["min_gap_m"] == math.inf and math.isnan(row["time_to_goal_s"])
    assert json.loads((tmp_path / "journal" / "batch.json").read_text()) == {"fingerprint": "abc"}


def test_journal_of_another_configuration_is_refused_without_writing(tmp_path):
    Journal(tmp_path, "abc").open()
    before = sorted(p.name for p in (tmp_path / "journal").iterdir())
    with pytest.raises(UserError, match="different configuration"):
        Journal(tmp_path, "xyz").check()
    assert sorted(p.name for p in (tmp_path / "journal").iterdir()) == before



def test_the_manifest_keeps_each_session_s_provenance(tmp_path):
    """A batch keeps what made its runs: every session that ran it adds its record, the fingerprint stays."""
    import json

    from odgpf_sumo.batch.io import MANIFEST

    journal = Journal(tmp_path, "abc")
    journal.open({"package": "0.1.0", "command": "first"})
    journal.open({"package": "0.1.0", "command": "resumed"})
    journal.check()  # still the same batch
    data = json.loads((journal.folder / MANIFEST).read_text())
    assert data["fingerprint"] == "abc"
    assert [s["command"] for s in data["sessions"]] == ["first", "resumed"]
