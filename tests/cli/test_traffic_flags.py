"""--warmup auto|S, --lateral-resolution M and --lane-change-duration S: what they set, what they refuse,
what a run prints and repeats."""

import subprocess
import sys
from pathlib import Path

import pytest

from odgpf_sumo.cli.main import effective_config, flag_overrides
from odgpf_sumo.cli.parser import build_parser
from odgpf_sumo.config import load_config
from odgpf_sumo.errors import UserError
from odgpf_sumo.sumo.network import resolve_network

ROOT = Path(__file__).resolve().parents[2]


def _config(network_dir, *flags):
    args = build_parser("run_scenario.py").parse_args([str(network_dir), "--traffic", "100", *flags])
    return flag_overrides(args), effective_config(args, resolve_network(str(network_dir)))[0]


def test_warmup_auto_waits_for_traffic_and_seconds_fix_it(network_dir):
    overrides, config = _config(network_dir)
    assert "traffic" not in overrides and config.traffic.warmup_until_traffic and config.traffic.warmup_s == 300.0
    overrides, config = _config(network_dir, "--warmup", "auto")
    assert overrides["traffic"] == {"warmup_until_traffic": True} and config.traffic.warmup_until_traffic
    _, config = _config(network_dir, "--warmup", "1500")
    assert (config.traffic.warmup_s, config.traffic.warmup_until_traffic) == (1500.0, False)
    _, config = _config(network_dir, "--warmup", "5000")  # beyond warmup_max_s: a fixed warm-up does not wait
    assert config.traffic.warmup_s == 5000.0


@pytest.mark.parametrize("value", ["soon", "-5", "nan"])
def test_a_bad_warmup_is_refused(network_dir, value):
    with pytest.raises(UserError, match="--warmup: must be auto or a non-negative number of seconds"):
        _config(network_dir, "--warmup", value)


def test_lateral_resolution_sets_the_sublane_model(network_dir):
    overrides, config = _config(network_dir, "--lateral-resolution", "0.8", "--seed", "4")
    assert overrides["simulation"] == {"seed": 4, "lateral_resolution_m": 0.8}
    assert config.simulation.lateral_resolution_m == 0.8 and config.simulation.seed == 4
    assert _config(network_dir)[1].simulation.lateral_resolution_m == 0.0
    with pytest.raises(UserError, match="--lateral-resolution: must be a non-negative number"):
        _config(network_dir, "--lateral-resolution", "-1")


def test_lane_change_duration_sets_the_continuous_lane_change_and_excludes_the_sublane_model(network_dir):
    from odgpf_sumo.config import lane_change_duration_in

    default = _config(network_dir)[1].simulation
    assert default.lane_change_duration_s == -1.0 and lane_change_duration_in(default, traffic=True) == 2.0
    overrides, config = _config(network_dir, "--lane-change-duration", "3")
    assert overrides["simulation"] == {"lane_change_duration_s": 3.0}
    assert lane_change_duration_in(config.simulation, traffic=True) == 3.0
    _, config = _config(network_dir, "--lane-change-duration", "0")  # the old instantaneous lane change
    assert lane_change_duration_in(config.simulation, traffic=True) == 0.0
    _, config = _config(network_dir, "--lateral-resolution", "0.8")  # the sublane model alone
    assert lane_change_duration_in(config.simulation, traffic=True) == 0.0
    with pytest.raises(UserError, match="--lane-change-duration: must be a non-negative number"):
        _config(network_dir, "--lane-change-duration", "-2")


def test_asking_for_both_lateral_models_is_one_error_line_and_writes_nothing(network_dir, tmp_path):
    out = tmp_path / "both"
    proc = _run(network_dir, "--traffic", "100", "--lateral-resolution", "0.8", "--lane-change-duration", "2",
                "--out", out)
    assert proc.returncode == 2 and proc.stdout == ""
    assert proc.stderr.count("\n") == 1 and proc.stderr.startswith("error: simulation.lane_change_duration_s")
    assert "exclude each other" in proc.stderr
    assert not out.exists()
    import odgpf_sumo
    from odgpf_sumo.errors import ConfigError

    with pytest.raises(ConfigError, match="exclude each other"):
        odgpf_sumo.run_scenario(network_dir, traffic=100, out=out, overrides={
            "simulation": {"lateral_resolution_m": 0.8, "lane_change_duration_s": 2.0}})
    assert not out.exists()


def _run(*args):
    return subprocess.run([sys.executable, str(ROOT / "run_scenario.py"), *map(str, args)], cwd=ROOT,
                          capture_output=True, text=True, timeout=300)


@pytest.mark.sumo
def test_a_run_in_sparse_traffic_waits_prints_its_warm_up_and_repeats_identically(network_dir, tmp_path):
    """5 vehicles, seed 3: no traffic near the ego at 300 s, the warm-up goes on to 511 s."""
    outs = [tmp_path / "a", tmp_path / "b"]
    for out in outs:
        proc = _run(network_dir, "--traffic", "5", "--seed", "3", "--functions", "linear", "--no-figures",
                    "--out", out)
        assert proc.returncode == 0, proc.stderr
        assert "removed at the start, warm-up 511 s" in proc.stdout
    for name in ("summary.csv", "timeseries.csv"):
        assert (outs[0] / name).read_bytes() == (outs[1] / name).read_bytes(), name
    configs = [(out / "config.toml").read_text().split("\n[provenance]\n")[0] for out in outs]  # less its command
    assert configs[0] == configs[1]
    fixed = tmp_path / "fixed"
    proc = _run(network_dir, "--traffic", "5", "--seed", "3", "--functions", "linear", "--no-figures",
                "--warmup", "300", "--lateral-resolution", "0.8", "--out", fixed)
    assert proc.returncode == 0, proc.stderr
    assert "warm-up 300 s" in proc.stdout
    config = load_config(fixed / "config.toml")
    assert (config.traffic.warmup_s, config.traffic.warmup_until_traffic) == (300.0, False)
    assert config.simulation.lateral_resolution_m == 0.8
