"""The command line, run as a user runs it."""

import shutil
import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest

from odgpf_sumo.sim.metrics import SUMMARY_COLUMNS

ROOT = Path(__file__).resolve().parents[2]


def run_cli(*args, cwd=ROOT):
    return subprocess.run([sys.executable, str(ROOT / "run_scenario.py"), *map(str, args)], cwd=cwd,
                          capture_output=True, text=True, timeout=300)


@pytest.fixture()
def broken_net(tmp_path):
    folder = tmp_path / "broken"
    folder.mkdir()
    (folder / "broken.net.xml").write_text("<net><edge id='x'")
    return folder


SUMO_REJECTS = """<net version="1.20">
  <location netOffset="0.00,0.00" convBoundary="0,0,100,0" origBoundary="0,0,100,0" projParameter="!"/>
  <edge id="a" from="j0" to="j1" priority="1">
    <lane id="a_0" index="0" speed="13.9" length="100" shape="0,0 100,0"/>
  </edge>
  <junction id="j0" type="dead_end" x="0" y="0" incLanes="" intLanes="" shape=""/>
</net>
"""


@pytest.fixture()
def rejected_net(tmp_path):
    # well-formed XML that sumolib reads, but SUMO refuses: edge a ends at a junction that does not exist
    folder = tmp_path / "rejected"
    folder.mkdir()
    (folder / "rejected.net.xml").write_text(SUMO_REJECTS)
    return folder


@pytest.fixture()
def unknown_key(tmp_path, network_dir):
    folder = tmp_path / "net"
    folder.mkdir()
    shutil.copy(network_dir / "square_crossroad.net.xml", folder)
    (folder / "scenario.toml").write_text("[scenario]\nspeeed_mps = 3.0\n")
    return folder


CASES = {
    "missing folder": (lambda tmp, net, broken, unknown: [tmp / "nope"], "no such file, folder or bundled network"),
    "no net.xml": (lambda tmp, net, broken, unknown: [tmp], "no .net.xml"),
    "broken net.xml": (lambda tmp, net, broken, unknown: [broken], "cannot read"),
    "unknown key": (lambda tmp, net, broken, unknown: [unknown], "unknown key scenario.speeed_mps"),
    "SUMO rejects the network": (lambda tmp, net, broken, unknown: [tmp / "rejected"], "Unknown to-node 'j1'"),
    "unknown function": (lambda tmp, net, broken, unknown: [net, "--functions", "linear,cubic"],
                         "unknown function 'cubic'"),
    "negative speed": (lambda tmp, net, broken, unknown: [net, "--speed", "-3"], "--speed must be a positive number"),
    "not a number": (lambda tmp, net, broken, unknown: [net, "--speed", "fast"], "invalid float value"),
    "bad seed": (lambda tmp, net, broken, unknown: [net, "--seed", "-1"], "must not be negative"),
    "does not fit": (lambda tmp, net, broken, unknown: [net, "--goal-distance", "400", "--obstacle-distance", "300"],
                     "does not fit"),
}


@pytest.mark.parametrize("case", list(CASES))
def test_bad_input_is_one_error_line_and_writes_nothing(case, tmp_path, network_dir, broken_net, unknown_key,
                                                        rejected_net):
    make_args, fragment = CASES[case]
    out = tmp_path / "out"
    empty = tmp_path / "empty"
    empty.mkdir()
    args = make_args(empty if case == "no net.xml" else tmp_path, network_dir, broken_net, unknown_key)
    proc = run_cli(*args, "--out", out)
    assert proc.returncode == 2, proc.stderr
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("error: "), proc.stderr
    assert fragment in lines[0]
    assert "Traceback" not in proc.stderr
    assert not out.exists()


@pytest.mark.sumo
def test_run_writes_results_and_repeats_identically(tmp_path, network_dir):
    first, second = tmp_path / "a", tmp_path / "b"
    for out in (first, second):
        proc = run_cli(network_dir, "--functions", "linear,modified", "--no-figures", "--out", out)
        assert proc.returncode == 0, proc.stderr
        assert f"results: {out}" in proc.stdout
    for name in ("summary.csv", "timeseries.csv"):
        assert (first / name).read_bytes() == (second / name).read_bytes(), name
    # config.toml too, but for its [provenance] table, which names the command line (--out differs)
    configs = [(out / "config.toml").read_text().split("\n[provenance]\n") for out in (first, second)]
    assert configs[0][0] == configs[1][0] and "network_sha256" in configs[0][1]
    summary = pd.read_csv(first / "summary.csv")
    assert list(summary.columns) == list(SUMMARY_COLUMNS)
    assert list(summary["function"]) == ["linear", "modified"]
    series = pd.read_csv(first / "timeseries.csv")
    assert set(series["function"]) == {"linear", "modified"}
    assert series.groupby("function")["t_s"].min().tolist() == [0.0, 0.0]
    # the written configuration repeats the run
    again = tmp_path / "c"
    proc = run_cli(network_dir, "--config", first / "config.toml", "--functions", "linear,modified",
                   "--no-figures", "--out", again)
    assert proc.returncode == 0, proc.stderr
    assert (again / "summary.csv").read_bytes() == (first / "summary.csv").read_bytes()


@pytest.mark.sumo
def test_figures_and_overrides(tmp_path, network_dir):
    out = tmp_path / "figs"
    proc = run_cli(network_dir, "--functions", "exponential", "--obstacle-offset", "-0.5", "--speed", "6", "--out", out)
    assert proc.returncode == 0, proc.stderr
    for name in ("fig07_total_field.png", "fig08_heading.png", "fig09_yaw_rate.png", "fig10_path.png",
                 "fig11_lat_acc.png"):
        assert (out / name).stat().st_size > 10_000, name
    summary = pd.read_csv(out / "summary.csv")
    # the obstacle now sits to the right: the field's minimum moves to the left (positive)
    assert summary["initial_min_angle_deg"][0] > 20.0
    assert "speed_mps = 6.0" in (out / "config.toml").read_text()


@pytest.mark.sumo
def test_a_network_without_scenario_toml_gets_an_automatic_placement(tmp_path, network_dir):
    folder = tmp_path / "bare"
    folder.mkdir()
    shutil.copy(network_dir / "square_crossroad.net.xml", folder)
    proc = run_cli(folder, "--functions", "modified", "--no-figures", "--out", tmp_path / "o")
    assert proc.returncode == 0, proc.stderr
    assert "best straight stretch" in proc.stdout
    assert pd.read_csv(tmp_path / "o" / "summary.csv")["reached_goal"][0]
