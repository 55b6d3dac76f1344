"""A public city network where the parked car leaves the ego no room (issue 19): cologne8's automatic placement,
lane 186623965#15_1, whose room beside the obstacle the placement's check finds 3.9 m short. With
``--road-boundaries`` the paper's constant speed drives into the parked car (issue 19: at 3.1 s, as a new user
found at 96b6c4d); ``free_distance`` and ``follow`` stop behind it instead and end as stopped."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest

ROOT = Path(__file__).resolve().parents[2]
SPEED_MPS, LENGTH_M, STEP_S = 5.0, 4.79, 0.05
"""The built-in scenario speed, the ego's (and the parked car's) length, the step."""
GAP_AT_START_M = 20.0 - LENGTH_M
"""Bumper to bumper at the start: 20 m centre to centre (the built-in obstacle distance), less two half
lengths: 15.21 m, closed at 5 m/s in 3.04 s if the ego drove straight at it."""


def _run(law: str, out: Path) -> pd.Series:
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    proc = subprocess.run([sys.executable, str(ROOT / "run_scenario.py"), "cologne8", "--road-boundaries",
                           "--speed-law", law, "--functions", "linear", "--no-figures", "--out", str(out)],
                          cwd=ROOT, capture_output=True, text=True, timeout=300, env=env)
    assert proc.returncode == 0, proc.stderr
    assert "lane 186623965#15_1" in proc.stdout + proc.stderr
    return pd.read_csv(out / "summary.csv").iloc[0]


@pytest.mark.sumo
def test_the_constant_speed_drives_into_the_parked_car(tmp_path):
    row = _run("constant", tmp_path / "constant")
    assert row["end_reason"] == "collision" and row["collision_with_role"] == "obstacle"
    assert row["collision_initiator"] == "ego" and row["min_speed_mps"] == pytest.approx(SPEED_MPS)
    # it steers a little (11 deg at the start) and so arrives just after the straight line's 3.04 s: 3.1 s
    assert GAP_AT_START_M / SPEED_MPS <= row["steps"] * STEP_S <= GAP_AT_START_M / SPEED_MPS + 0.2


@pytest.mark.sumo
@pytest.mark.parametrize("law, stop_gap_m", [("free_distance", 1.0), ("follow", 2.0)])
def test_a_speed_law_stops_behind_it(law, stop_gap_m, tmp_path):
    """free_distance stops where the free distance along the heading is used up: at most free_margin_m (1 m)
    from the car, less what the ramp overshoots; follow where IDM's gap reaches s0 (idm_min_gap_m, 2 m), the
    outline gap a little below it, the ego being turned a few degrees."""
    row = _run(law, tmp_path / law)
    assert not bool(row["collided"]) and row["end_reason"] == "stopped"
    assert 0.3 < row["min_gap_obstacle_m"] <= stop_gap_m
    assert row["min_speed_mps"] <= 0.05 and row["stopped_s"] >= 5.0
    assert row["peak_decel_mps2"] <= 6.0 + 1e-9  # [vehicle] max_decel_mps2
