"""The public API: run_scenario with built-in and user functions, overrides, Results.save, bad functions."""

from __future__ import annotations

import sys
import textwrap
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

import odgpf_sumo
from odgpf_sumo.cli.main import main
from odgpf_sumo.errors import ConfigError, UserError
from odgpf_sumo.sim.metrics import SUMMARY_COLUMNS, TIMESERIES_COLUMNS

ROOT = Path(__file__).resolve().parents[1]
SHORT = {"scenario": {"goal_distance_m": 30.0}}
"""A short run: the goal 10 m beyond the obstacle."""

USER_MODULE = """
import numpy as np

def steep(delta_deg):
    return 3.6 * np.asarray(delta_deg)

def wrong_shape(delta_deg):
    return delta_deg[:10]

def gives_nan(delta_deg):
    return np.full_like(delta_deg, np.nan)

not_callable = "linear"
"""


@pytest.fixture()
def user_module(tmp_path, monkeypatch):
    """A module written into tmp_path, on sys.path, and its name."""
    name = f"api_user_{tmp_path.name.replace('-', '_')}"
    (tmp_path / f"{name}.py").write_text(textwrap.dedent(USER_MODULE))
    (tmp_path / f"{name}_broken.py").write_text("def f(:\n")
    monkeypatch.syspath_prepend(str(tmp_path))
    yield name
    for key in (name, f"{name}_broken"):
        sys.modules.pop(key, None)


def gentle(delta_deg: np.ndarray) -> np.ndarray:
    """An attractive function of this test module (importable by reference)."""
    return 0.9 * delta_deg


def test_the_public_names_are_declared():
    assert set(odgpf_sumo.__all__) >= {"run_scenario", "run_batch", "load_config", "Config", "ScenarioConfig",
                                       "FieldConfig", "TrafficConfig", "RunConfig", "BUILTIN_FUNCTIONS",
                                       "Results", "BatchResults"}
    assert odgpf_sumo.BUILTIN_FUNCTIONS == ("linear", "parabola", "exponential", "modified")
    for name in odgpf_sumo.__all__:
        assert getattr(odgpf_sumo, name) is not None


@pytest.mark.sumo
def test_run_scenario_with_a_callable_and_a_reference(user_module, tmp_path):
    results = odgpf_sumo.run_scenario("square_crossroad", functions=["linear", gentle, f"{user_module}:steep"],
                                      overrides=SHORT)
    assert list(results.summary.columns) == list(SUMMARY_COLUMNS)
    assert list(results.summary["function"]) == ["linear", "gentle", "steep"]
    assert list(results.timeseries.columns) == ["function", *TIMESERIES_COLUMNS]
    assert list(results.timeseries["function"].unique()) == ["linear", "gentle", "steep"]
    assert results.config.scenario.goal_distance_m == 30.0
    assert results.config.run.functions == ("linear", f"{__name__}:gentle", f"{user_module}:steep")
    # a weaker pull turns further away from the obstacle at the start
    minimum = dict(zip(results.summary["function"], results.summary["initial_min_angle_deg"]))
    assert minimum["gentle"] < minimum["linear"] < minimum["steep"] < 0
    assert not list(tmp_path.glob("*.csv"))  # no out: nothing written


@pytest.mark.sumo
def test_results_save_writes_what_the_cli_writes(user_module, tmp_path, monkeypatch):
    results = odgpf_sumo.run_scenario("square_crossroad", functions=f"linear,{user_module}:steep", overrides=SHORT,
                                      seed=3)
    api = tmp_path / "api"
    paths = results.save(api, figures=False)
    assert {"summary.csv", "timeseries.csv", "config.toml"} <= {p.name for p in paths}
    cli = tmp_path / "cli"
    assert main(["square_crossroad", "--functions", f"linear,{user_module}:steep", "--goal-distance", "30",
                 "--seed", "3", "--no-figures", "--out", str(cli)]) == 0
    assert sorted(p.name for p in api.iterdir()) == sorted(p.name for p in cli.iterdir())
    for path in api.glob("*.csv"):
        assert path.read_bytes() == (cli / path.name).read_bytes(), path.name
    # either config.toml repeats the run, the functions included
    again = odgpf_sumo.run_scenario("square_crossroad", config=api / "config.toml")
    pd.testing.assert_frame_equal(again.summary, results.summary)
    figures = results.figures(tmp_path / "figs")
    assert [p.name for p in figures] == ["fig07_total_field.png", "fig08_heading.png", "fig09_yaw_rate.png",
                                         "fig10_path.png", "fig11_lat_acc.png"]
    assert all(p.stat().st_size > 10_000 for p in figures)


def test_overrides_are_checked_like_a_toml_file(tmp_path):
    with pytest.raises(ConfigError, match="unknown key scenario.speed"):
        odgpf_sumo.run_scenario("square_crossroad", overrides={"scenario": {"speed": 8}}, out=tmp_path / "o")
    with pytest.raises(ConfigError, match="unknown section"):
        odgpf_sumo.run_scenario("square_crossroad", overrides={"scenery": {}}, out=tmp_path / "o")
    with pytest.raises(ConfigError, match="scenario.speed_mps must be a positive number"):
        odgpf_sumo.run_scenario("square_crossroad", overrides={"scenario": {"speed_mps": -1}}, out=tmp_path / "o")
    with pytest.raises(ConfigError, match="field.resolution_deg must be a number"):
        odgpf_sumo.run_scenario("square_crossroad", overrides={"field": {"resolution_deg": "fine"}},
                                out=tmp_path / "o")
    assert not (tmp_path / "o").exists()


BAD_FUNCTIONS = {
    "a module that does not import": ("{m}_broken:f", "cannot import module"),
    "a module that does not exist": ("no_such_module_here:f", "cannot import module no_such_module_here"),
    "an attribute that is not there": ("{m}:missing", "has no attribute missing"),
    "an attribute that is not callable": ("{m}:not_callable", "not_callable is not callable"),
    "the wrong shape": ("{m}:wrong_shape", "returned shape (10,)"),
    "NaN": ("{m}:gives_nan", "not a finite number"),
    "a built-in's name": ("linear={m}:steep", "is a built-in's"),
    "an unknown name": ("cubic", "unknown function 'cubic'"),
}


@pytest.mark.parametrize("case", list(BAD_FUNCTIONS))
def test_a_bad_function_is_one_error_before_anything_is_written(case, user_module, tmp_path, capsys):
    entry, fragment = BAD_FUNCTIONS[case]
    entry = entry.format(m=user_module)
    out = tmp_path / "out"
    with pytest.raises(UserError, match=fragment.replace("(", r"\(").replace(")", r"\)")):
        odgpf_sumo.run_scenario("square_crossroad", functions=["linear", entry], out=out)
    with pytest.raises(UserError):
        odgpf_sumo.run_batch("square_crossroad", seeds=2, traffic=10, functions=[entry], out=out)
    assert main(["square_crossroad", "--functions", f"linear,{entry}", "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert err.startswith("error: ") and err.count("\n") == 1 and fragment in err
    assert not out.exists()


def test_a_batch_refuses_a_callable_its_workers_cannot_import(tmp_path):
    def local(delta_deg):
        return delta_deg

    out = tmp_path / "out"
    with pytest.raises(UserError, match="workers import it by reference"):
        odgpf_sumo.run_batch("square_crossroad", seeds=2, traffic=10, functions=["linear", local], out=out)
    with pytest.raises(UserError, match="not a Python identifier"):
        odgpf_sumo.run_batch("square_crossroad", seeds=2, traffic=10, functions=[lambda d: d], out=out)
    with pytest.raises(UserError, match="two functions are named 'gentle'"):
        odgpf_sumo.run_scenario("square_crossroad", functions=[gentle, gentle], out=out)
    assert not out.exists()


def test_a_batch_needs_its_folder_and_traffic(tmp_path):
    with pytest.raises(UserError, match="needs out"):
        odgpf_sumo.run_batch("square_crossroad", seeds=2, traffic=10, out=None)
    with pytest.raises(UserError, match="needs surrounding traffic"):
        odgpf_sumo.run_batch("square_crossroad", seeds=2, out=tmp_path / "b")
    with pytest.raises(UserError, match="consecutive"):
        odgpf_sumo.run_batch("square_crossroad", seeds=[1, 3], traffic=10, out=tmp_path / "b")
    assert not (tmp_path / "b").exists()


def test_the_worked_example_in_docs_api_md_is_the_one_that_runs():
    text = (ROOT / "docs" / "api.md").read_text()
    assert "odgpf_sumo.run_scenario(" in text and "odgpf_sumo.run_batch(" in text
    assert "mymodule:steep" in text

