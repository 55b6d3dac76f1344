"""The three ways to start the command line: run_scenario.py, python -m odgpf_sumo, odgpf-sumo (installed)."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest

import odgpf_sumo
from odgpf_sumo.cli.parser import build_parser, program_name

ROOT = Path(__file__).resolve().parents[2]

ENTRY_POINTS = {
    "run_scenario.py": [sys.executable, str(ROOT / "run_scenario.py")],
    "python -m odgpf_sumo": [sys.executable, "-m", "odgpf_sumo"],
}


def call(command, *args, cwd=ROOT, **kwargs):
    return subprocess.run([*command, *map(str, args)], cwd=cwd, capture_output=True, text=True, timeout=300,
                          **kwargs)


@pytest.mark.parametrize("prog", list(ENTRY_POINTS))
def test_help_names_the_program_shows_defaults_and_ends_with_three_examples(prog):
    proc = call(ENTRY_POINTS[prog], "--help")
    assert proc.returncode == 0, proc.stderr
    text = proc.stdout
    assert text.startswith(f"usage: {prog} ")
    words = " ".join(text.split())
    assert "--speed MPS ego speed [m/s] (default: the configuration's, 5.0 built in)" in words
    assert "(default: 900)" in words and "(default: one per core)" in words
    examples = text.rstrip().split("examples:\n")[1].splitlines()
    commands = [line.strip() for line in examples if not line.startswith("      ")]
    typed = f"python {prog}" if prog.endswith(".py") else prog
    assert len(commands) == 3 and all(c.startswith(f"{typed} square_crossroad") for c in commands)


def test_every_option_says_its_default():
    parser = build_parser("odgpf-sumo")
    for action in parser._actions:
        if action.option_strings and action.dest not in ("help", "version") and not action.dest.startswith("list_"):
            assert "default" in (action.help or ""), action.option_strings


@pytest.mark.parametrize("argv0, prog", [("/x/run_scenario.py", "run_scenario.py"),
                                         ("/usr/bin/odgpf-sumo", "odgpf-sumo"),
                                         ("/site/odgpf_sumo/__main__.py", "python -m odgpf_sumo")])
def test_the_program_is_named_as_it_was_called(argv0, prog):
    assert program_name(argv0) == prog


@pytest.mark.parametrize("prog", list(ENTRY_POINTS))
def test_version_and_bundled_networks(prog):
    proc = call(ENTRY_POINTS[prog], "--version")
    assert proc.returncode == 0 and proc.stdout.strip() == f"{prog} {odgpf_sumo.__version__}"
    proc = call(ENTRY_POINTS[prog], "--list-networks")
    assert proc.returncode == 0, proc.stderr
    names = [line.split()[0] for line in proc.stdout.splitlines()]
    assert names == sorted(odgpf_sumo.bundled_networks()) and "square_crossroad" in names


def test_no_network_is_one_error_line():
    proc = call(ENTRY_POINTS["python -m odgpf_sumo"])
    assert proc.returncode == 2 and proc.stderr.startswith("error: give a network") and proc.stderr.count("\n") == 1


@pytest.mark.sumo
def test_python_dash_m_runs_like_the_script(tmp_path):
    outs = {}
    for prog, command in ENTRY_POINTS.items():
        out = tmp_path / prog.replace(" ", "_")
        proc = call(command, "square_crossroad", "--functions", "linear", "--goal-distance", "30", "--no-figures",
                    "--out", out, cwd=tmp_path)
        assert proc.returncode == 0, proc.stderr
        outs[prog] = out
    a, b = outs.values()
    for name in ("summary.csv", "timeseries.csv"):
        assert (a / name).read_bytes() == (b / name).read_bytes()


@pytest.mark.slow
@pytest.mark.sumo
def test_the_installed_console_script_runs_a_bundled_network(installed_package, tmp_path):
    """``odgpf-sumo square_crossroad`` from the installed wheel, in a folder outside the checkout."""
    work = tmp_path / "work"
    work.mkdir()
    script = installed_package.bin / "odgpf-sumo"
    proc = call([str(script)], "square_crossroad", "--functions", "linear", "--goal-distance", "30", "--no-figures",
                "--out", tmp_path / "out", cwd=work, env=installed_package.env)
    assert proc.returncode == 0, proc.stderr
    summary = pd.read_csv(tmp_path / "out" / "summary.csv")
    assert list(summary["function"]) == ["linear"] and bool(summary["reached_goal"][0])
    config = (tmp_path / "out" / "config.toml").read_text()
    assert str(installed_package.purelib / "odgpf_sumo" / "networks" / "square_crossroad") in config
    assert "Repeat with: odgpf-sumo square_crossroad" in config
    help_text = call([str(script)], "--help", env=installed_package.env).stdout
    assert help_text.startswith("usage: odgpf-sumo ")
    assert not list(work.iterdir())  # nothing written into the working folder
