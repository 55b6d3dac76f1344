"""The recorded lateral accelerations (issue 21): every reading in its column, the configured one in
lat_acc_mps2, and the summary's peak, its time and the rollover margin following the setting."""

from __future__ import annotations

import dataclasses
import math
import pickle

import pytest

from odgpf_sumo.config import LateralAcceleration, VehicleConfig
from odgpf_sumo.core.bicycle import BicycleState, Command, slip_angle_rad, step
from odgpf_sumo.core.path import StraightPath
from odgpf_sumo.sim.metrics import (
    LAT_ACC_COLUMNS,
    SUMMARY_COLUMNS,
    TIMESERIES_COLUMNS,
    Recorder,
    RunOutcome,
    Summary,
    summarize,
    timeseries_row,
)

VEH = VehicleConfig()
PATH = StraightPath(0.0, 0.0, 0.0, 100.0)


def _ramp_rows(reading: LateralAcceleration, steps: int = 3) -> Recorder:
    """A steering ramp at 5 m/s (3 deg per step), recorded as the episode records it."""
    rec, state = Recorder(steps), BicycleState(0.0, 0.0, 0.0, 5.0)
    for k in range(steps):
        state = step(state, Command(math.radians(80.0), 0.0), VEH, 0.05)
        row, _ = timeseries_row(0.05 * (k + 1), state, PATH, 0.0, 5.0, 1, math.nan, (0.0, False, False), math.inf,
                                slip_angle_rad(state.steer_rad, VEH), reading)
        rec.append(row)
    return rec


def test_every_reading_has_its_column_and_lat_acc_repeats_the_configured_one():
    rec = _ramp_rows(LateralAcceleration.CG)
    row = dict(zip(TIMESERIES_COLUMNS, rec.array()[0]))
    # the ramp's first step (tests/core/test_bicycle.py): beta = 0.0261979 rad, beta_dot = 0.523958 rad/s
    assert row["slip_deg"] == pytest.approx(math.degrees(0.0261979), abs=1e-5)
    assert row["slip_rate_dps"] == pytest.approx(math.degrees(0.523958), abs=1e-4)
    assert row["lat_acc_yaw_mps2"] == pytest.approx(0.360613, abs=1e-6)
    assert row["lat_acc_cg_mps2"] == pytest.approx(2.980402, abs=1e-5)
    assert row["lat_acc_eq4_slip_mps2"] == pytest.approx(0.884571, abs=1e-6)
    assert row["lat_acc_eq4_yaw_mps2"] == pytest.approx(0.432735, abs=1e-6)
    assert row["lat_acc_mps2"] == row["lat_acc_cg_mps2"]
    for reading in LateralAcceleration:
        rec = _ramp_rows(reading)
        assert list(rec.column("lat_acc_mps2")) == list(rec.column(LAT_ACC_COLUMNS[reading]))


def test_summary_peak_time_and_margin_follow_the_reading():
    outcome = RunOutcome(True, False, False, 1.0, -20.0)
    yaw = summarize("linear", _ramp_rows(LateralAcceleration.YAW), outcome, 15.657)
    cg = summarize("linear", _ramp_rows(LateralAcceleration.CG), outcome, 15.657)
    # the third step (9 deg): beta_3 = atan(0.5 tan 9 deg) = 0.0790273 rad, beta_dot = 0.530469 rad/s,
    # psi_dot = 5 sin(beta_3) / 1.816 = 0.217360 rad/s: yaw 1.086799, cg 1.086799 + 5 * 0.530469 = 3.739146
    assert (yaw.max_abs_lat_acc_mps2, yaw.max_abs_lat_acc_time_s) == pytest.approx((1.086799, 0.15), abs=1e-6)
    assert (cg.max_abs_lat_acc_mps2, cg.max_abs_lat_acc_time_s) == pytest.approx((3.739146, 0.15), abs=1e-6)
    assert yaw.rollover_margin == pytest.approx(15.657 / yaw.max_abs_lat_acc_mps2)
    assert cg.rollover_margin == pytest.approx(15.657 / cg.max_abs_lat_acc_mps2)


def test_the_peak_time_is_where_the_largest_magnitude_is():
    rec = Recorder(3)
    i = TIMESERIES_COLUMNS.index("lat_acc_mps2")
    for t, a in ((0.0, 1.0), (0.05, -4.0), (0.1, 3.0)):
        row = [0.0] * len(TIMESERIES_COLUMNS)
        row[0], row[i] = t, a
        rec.append(tuple(row))
    s = summarize("linear", rec, RunOutcome(True, False, False, 1.0, -20.0), 16.0)
    assert (s.max_abs_lat_acc_mps2, s.max_abs_lat_acc_time_s, s.rollover_margin) == (4.0, 0.05, 4.0)


def test_the_summary_is_a_frozen_dataclass_whose_row_is_summary_csvs_columns():
    rec = Recorder(2)
    for t in (0.0, 0.05):
        row = [0.0] * len(TIMESERIES_COLUMNS)
        row[0] = t
        rec.append(tuple(row))
    s = summarize("linear", rec, RunOutcome(True, False, False, 0.05, -20.0), 16.0)
    assert list(s.as_row()) == list(SUMMARY_COLUMNS) and len(SUMMARY_COLUMNS) == 39
    assert s.as_row()["function"] == "linear" and s.as_row()["steps"] == 2 and s.as_row()["other_reacted"] is None
    with pytest.raises(dataclasses.FrozenInstanceError):
        s.steps = 3
    again = pickle.loads(pickle.dumps(s))  # Dask moves summaries as pickles
    assert isinstance(again, Summary) and again.as_row() == s.as_row()
