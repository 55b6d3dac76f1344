"""The calibration's pure-core simulator (sim/core_run.py) gives a SUMO run's numbers, with the default
controller and with the timing keys of ControllerConfig (field period, steering lag, PID), which act in both."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pandas as pd
import pytest

from odgpf_sumo.config import AttractiveKind, load_config
from odgpf_sumo.config.controller import ControllerConfig
from odgpf_sumo.report.tables import frame_to_csv, timeseries_frame
from odgpf_sumo.sim.core_run import core_run
from odgpf_sumo.sim.driver import RunSetup, run_functions
from odgpf_sumo.sim.metrics import TIMESERIES_COLUMNS
from odgpf_sumo.sim.scenario import place_scenario
from odgpf_sumo.sumo.network import find_network, read_road_network

pytestmark = pytest.mark.sumo

COLUMNS = ("heading_deg", "lat_acc_mps2", "x_m", "y_m", "min_gap_m", "off_road_m", "ttc_s")
SUMMARY = ("initial_min_angle_deg", "min_gap_m", "max_abs_lat_acc_mps2", "max_lateral_deviation_m", "rollover_margin",
           "min_ttc_s", "ttc_below_s")

TIMED = ControllerConfig(heading_time_constant_s=0.8, lookahead_m=25.0, field_period_steps=3, steer_lag_s=0.3,
                         heading_integral_per_s2=0.05, heading_derivative=0.1)


@pytest.fixture(scope="module")
def setup(network_dir):
    cfg = load_config(network_dir / "scenario.toml")
    net_file = find_network(network_dir)
    return net_file, place_scenario(read_road_network(net_file), cfg.scenario, cfg.vehicle), cfg


@pytest.mark.parametrize("controller", [None, TIMED], ids=["default", "timed"])
def test_core_run_gives_the_sumo_runs_series(setup, controller, tmp_path):
    net_file, placement, cfg = setup
    if controller is not None:
        cfg = replace(cfg, controller=controller, scenario=replace(cfg.scenario, speed_mps=6.0))
    # the SUMO run as run_scenario.py writes it (timeseries.csv's values, read back)
    results = [r.result for r in run_functions(RunSetup(net_file, placement, cfg), list(AttractiveKind))]
    for result, kind in zip(results, AttractiveKind):
        series, summary = core_run(placement, kind, cfg)
        assert series.shape == result.timeseries.shape
        for name in COLUMNS:
            i = TIMESERIES_COLUMNS.index(name)
            np.testing.assert_allclose(series[:, i], result.timeseries[:, i], rtol=0, atol=1e-9, err_msg=name)
        for name in SUMMARY:
            assert getattr(summary, name) == pytest.approx(getattr(result.summary, name), abs=1e-9), name
        for name in ("collided", "reached_goal", "left_road", "time_to_goal_s", "steps", "near_miss",
                     "min_ttc_with_role"):
            assert getattr(summary, name) == getattr(result.summary, name), name
    if controller is not None:  # the keys act: a different path from the default's
        default = core_run(placement, AttractiveKind.LINEAR, load_config(net_file.parent / "scenario.toml"))[0]
        assert default.shape != results[0].timeseries.shape or not np.allclose(default, results[0].timeseries)


def test_core_run_matches_the_csv_of_the_paper_run(setup, tmp_path):
    """timeseries.csv as `run_scenario.py networks/square_crossroad` writes it, against the pure core, to 1e-9."""
    net_file, placement, cfg = setup
    results = [r.result for r in run_functions(RunSetup(net_file, placement, cfg), list(AttractiveKind))]
    csv = tmp_path / "timeseries.csv"
    csv.write_text(frame_to_csv(timeseries_frame(results)))
    written = pd.read_csv(csv)
    for kind in AttractiveKind:
        g = written[written["function"] == kind.value]
        series, _ = core_run(placement, kind, cfg)
        for name in ("heading_deg", "lat_acc_mps2"):
            np.testing.assert_allclose(series[:, TIMESERIES_COLUMNS.index(name)], g[name].to_numpy(), rtol=0, atol=1e-9)
