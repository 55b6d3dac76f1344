"""Issue 11: obstacles as a list, moving obstacles, the catalogue, trajectories.csv."""

from __future__ import annotations

import pandas as pd
import pytest

from odgpf_sumo.cli.main import main
from odgpf_sumo.config import config_from_dict
from odgpf_sumo.errors import ConfigError
from odgpf_sumo.sim.catalogue import scenario_names

pytestmark = pytest.mark.sumo


def _run(tmp_path, name, *args):
    out = tmp_path / name
    assert main(["networks/square_crossroad", "--out", str(out), "--no-figures", *args]) == 0
    return out


def test_shorthand_and_list_give_identical_results(tmp_path):
    short = tmp_path / "short.toml"
    short.write_text('[scenario]\nlane = "n1_2_to_n2_2_3"\nego_start_m = 50.0\nobstacle_distance_m = 20.0\n'
                     'obstacle_offset_m = 0.5\n')
    listed = tmp_path / "list.toml"
    listed.write_text('[scenario]\nlane = "n1_2_to_n2_2_3"\nego_start_m = 50.0\n\n[[obstacles]]\n'
                      'distance_m = 20.0\noffset_m = 0.5\n')
    a = _run(tmp_path, "a", "--config", str(short), "--functions", "linear,modified")
    b = _run(tmp_path, "b", "--config", str(listed), "--functions", "linear,modified")
    for f in ("summary.csv", "timeseries.csv", "trajectories.csv"):
        assert (a / f).read_bytes() == (b / f).read_bytes()
    assert "[[obstacles]]" in (a / "config.toml").read_text()
    assert "obstacle_distance_m" not in (a / "config.toml").read_text()


def test_both_forms_in_one_file_is_an_error():
    with pytest.raises(ConfigError, match="not both"):
        config_from_dict({"scenario": {"obstacle_offset_m": 0.5}, "obstacles": [{"distance_m": 20.0}]})


@pytest.mark.parametrize("entry", ["length_m = -1.0", "colour = 3", "distance_m = 200.0"])
def test_bad_obstacles_get_one_error_line(tmp_path, capsys, entry):
    cfg = tmp_path / "bad.toml"
    cfg.write_text(f"[[obstacles]]\n{entry}\n")
    out = tmp_path / "out"
    assert main(["networks/square_crossroad", "--config", str(cfg), "--out", str(out)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("error:")
    assert not out.exists()


def test_overlapping_obstacles_are_refused(tmp_path, capsys):
    cfg = tmp_path / "overlap.toml"
    cfg.write_text("[[obstacles]]\ndistance_m = 20.0\n\n[[obstacles]]\ndistance_m = 22.0\n")
    assert main(["networks/square_crossroad", "--config", str(cfg), "--out", str(tmp_path / "o")]) == 2
    assert "overlap" in capsys.readouterr().err


def test_a_moving_obstacle_keeps_its_speed_and_all_obstacles_are_seen(tmp_path):
    out = _run(tmp_path, "lead", "--scenario", "slow_lead", "--functions", "modified")
    tr = pd.read_csv(out / "trajectories.csv")
    lead = tr[tr.role == "obstacle"]
    assert (lead.speed_mps.sub(2.0).abs() <= 0.02).all()
    out = _run(tmp_path, "slalom", "--scenario", "slalom", "--functions", "linear")
    tr = pd.read_csv(out / "trajectories.csv")
    assert sorted(tr[tr.role == "obstacle"].vehicle_id.unique()) == ["obstacle", "obstacle1", "obstacle2"]
    ts = pd.read_csv(out / "timeseries.csv")
    assert ts.n_obstacles.max() >= 3  # lidar clusters: the three cars (a car may give two)


def test_slalom_mirrored_is_mirrored(tmp_path):
    mirrored = tmp_path / "mirror.toml"
    mirrored.write_text("[scenario]\ngoal_distance_m = 100.0\n" + "".join(
        f"\n[[obstacles]]\ndistance_m = {d}\noffset_m = {o}\n" for d, o in ((20.0, -0.5), (45.0, 0.5), (70.0, -0.5))))
    a = pd.read_csv(_run(tmp_path, "a", "--scenario", "slalom", "--functions", "linear") / "timeseries.csv")
    b = pd.read_csv(_run(tmp_path, "b", "--scenario", "slalom", "--config", str(mirrored), "--functions",
                         "linear") / "timeseries.csv")
    n = min(len(a), len(b))
    assert a.path_offset_m[:n].to_numpy() == pytest.approx(-b.path_offset_m[:n].to_numpy(), abs=1e-6)


@pytest.mark.parametrize("name", scenario_names())
def test_every_catalogue_scenario_runs(tmp_path, name):
    net = "networks/two_lane_road" if name == "oncoming" else "networks/square_crossroad"
    out = tmp_path / name
    assert main([net, "--scenario", name, "--out", str(out), "--no-figures"]) == 0
    summary = pd.read_csv(out / "summary.csv")
    assert list(summary.function) == ["linear", "parabola", "exponential", "modified"]


def test_a_moving_obstacle_in_traffic_starts_from_the_warm_up_and_drives(tmp_path):
    # the warm-up's parked stand-in leaves its route in SUMO's saved state; the moving obstacle must
    # not need that route's id again (every run in traffic failed with "Could not add route")
    # (modified: since ties break to the left, linear passes the lead dead ahead on the left here, into the
    # oncoming carriageway, and meets its traffic)
    out = _run(tmp_path, "lead", "--scenario", "slow_lead", "--traffic", "100", "--seed", "3",
               "--functions", "modified")
    tr = pd.read_csv(out / "trajectories.csv")
    lead = tr[tr.role == "obstacle"]
    assert lead.x_m.iloc[-1] != lead.x_m.iloc[0] and (lead.speed_mps > 0.0).all()
    assert pd.read_csv(out / "summary.csv").reached_goal.all()


def test_a_catalogue_scenario_runs_in_a_batch_and_the_plot_draws_it(tmp_path):
    out = tmp_path / "batch"
    assert main(["networks/square_crossroad", "--scenario", "cut_in", "--traffic", "100", "--batch", "1",
                 "--functions", "linear", "--workers", "1", "--no-figures", "--out", str(out)]) == 0
    assert set(pd.read_csv(out / "runs.csv").status) == {"ok"}
    assert not (out / "trajectories").exists()
    from odgpf_sumo.report.scenario_figures import scenario_path_figure

    single = _run(tmp_path, "single", "--scenario", "cut_in", "--functions", "linear,modified")
    png = scenario_path_figure(single, tmp_path / "paths.png")
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


@pytest.mark.parametrize("seed", [8, 16, 18])
def test_a_cut_in_in_busy_traffic_starts_where_its_stand_in_waited(tmp_path, seed):
    # these seeds failed with "SUMO could not insert obstacle": the stand-in was removed and a new car
    # inserted at 3 m/s in the busy right lane; now the stand-in itself drives on (Simulation.resume_parked)
    out = _run(tmp_path, "cut", "--scenario", "cut_in", "--traffic", "100", "--seed", str(seed),
               "--functions", "linear")
    tr = pd.read_csv(out / "trajectories.csv")
    car = tr[tr.role == "obstacle"]
    assert (car.speed_mps.sub(3.0).abs() <= 0.03).all() and car.x_m.iloc[-1] != car.x_m.iloc[0]


def test_oncoming_in_traffic_meets_the_stream_not_a_platoon_and_its_seeds_differ(tmp_path):
    # the oncoming car used to wait as a parked stand-in in its lane through the warm-up, so the route file's
    # stream queued behind it (about 39 vehicles on the road instead of about 9); and a fixed flow made the seeds
    # nearly the same. Now it is inserted at the run's start and the flow's departures are random (probability)
    from odgpf_sumo.api.inputs import prepare
    from odgpf_sumo.config import AttractiveKind
    from odgpf_sumo.sim.catalogue import scenario_file
    from odgpf_sumo.sim.driver import run_from_state, warm_up_seed
    from odgpf_sumo.sumo.simulation import Simulation

    prepared = prepare("networks/two_lane_road", config=scenario_file("oncoming"), functions=["linear"],
                       traffic_file="networks/two_lane_road/oncoming_traffic.rou.xml")
    setup = prepared.run_setup(tmp_path / "cache")
    sim, warmed = Simulation(), []
    try:
        for seed in (0, 1):
            state = tmp_path / f"warmup-{seed}.xml"
            warm_up_seed(sim, setup, seed, state)
            ids = set(sim.vehicle_ids())
            assert "obstacle" in ids and "obstacle1" not in ids  # the parked car waits, the oncoming one not
            warmed.append(ids)
            run = run_from_state(sim, setup, seed, AttractiveKind.LINEAR, state, trajectories=False)
            assert run.result.timeseries.shape[0] > 0 and run.mean_vehicles < 20.0
    finally:
        sim.close()
    assert warmed[0] != warmed[1]
