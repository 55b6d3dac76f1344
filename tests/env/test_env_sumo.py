"""The environment over real SUMO runs: Gymnasium's checker, reproducible resets, the ODG-PF policy through the
environment against run_scenario, the off-road end, one libsumo simulation per process, AsyncVectorEnv."""

from __future__ import annotations

import math
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

gymnasium = pytest.importorskip("gymnasium", reason="the [gym] extra (gymnasium) is not installed")

import odgpf_sumo  # noqa: E402
from odgpf_sumo.env import ENV_ID, AvoidanceEnv  # noqa: E402
from odgpf_sumo.errors import UserError  # noqa: E402
from odgpf_sumo.sim.metrics import TIMESERIES_COLUMNS  # noqa: E402

pytestmark = pytest.mark.sumo

MAKE_ID = f"odgpf_sumo.env:{ENV_ID}"
ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture
def env():
    made = AvoidanceEnv("square_crossroad", env={"end_off_road": False})
    yield made
    made.close()


def _episode(env, seed: int, actions) -> tuple[list, list, list]:
    obs, _ = env.reset(seed=seed)
    observations, rewards, infos = [obs], [], []
    for action in actions:
        obs, reward, terminated, truncated, info = env.step(action)
        observations.append(obs)
        rewards.append(reward)
        infos.append(info)
        if terminated or truncated:
            break
    return observations, rewards, infos


def test_gymnasium_s_env_checker_passes_without_a_warning(env):
    import warnings

    from gymnasium.utils.env_checker import check_env

    with warnings.catch_warnings(record=True) as seen:
        warnings.simplefilter("always")
        check_env(env, skip_render_check=True)
    assert [str(w.message) for w in seen if "WARN" in str(w.message)] == []


def test_two_resets_with_one_seed_give_identical_episodes_under_the_same_actions(env):
    actions = np.random.default_rng(5).uniform(-0.3, 0.3, size=(60, 2))
    first = _episode(env, 11, actions)
    second = _episode(env, 11, actions)
    assert len(first[0]) == len(second[0]) == 61
    for a, b in zip(first[0], second[0]):
        for key in a:
            np.testing.assert_array_equal(a[key], b[key])
    assert first[1] == second[1]
    assert [i["metrics"] for i in first[2]] == [i["metrics"] for i in second[2]]


def test_reset_without_a_seed_takes_the_configured_one_then_the_next(env):
    _, info = env.reset()
    assert info["seed"] == env.config.simulation.seed
    _, info = env.reset()
    assert info["seed"] == env.config.simulation.seed + 1
    _, info = env.reset(seed=40)
    assert info["seed"] == 40 and info["placement"]["lane_id"] == env.config.scenario.lane
    assert info["metrics"]["t_s"] == 0.0 and set(info["metrics"]) == set(TIMESERIES_COLUMNS)
    with pytest.raises(UserError, match="seed must be an integer"):
        env.reset(seed=-1)


@pytest.mark.parametrize("traffic", [None, 30], ids=["empty-road", "traffic-30"])
def test_the_odgpf_policy_through_the_environment_is_run_scenario_s_run(traffic):
    # run_scenario first: libsumo runs one simulation per process, and the environment opens its own
    reference = odgpf_sumo.run_scenario("square_crossroad", functions=["linear"], traffic=traffic,
                                        seed=4).runs[0].result
    made = gymnasium.make(MAKE_ID, network="square_crossroad", function="linear", traffic=traffic, seed=4,
                          env={"end_off_road": False})
    try:
        env = made.unwrapped
        obs, _ = made.reset()
        total, steps = 0.0, 0
        while True:
            obs, reward, terminated, truncated, info = made.step(env.driver_action())
            total, steps = total + reward, steps + 1
            if terminated or truncated:
                break
        series = env.result.timeseries
        assert series.shape == reference.timeseries.shape
        np.testing.assert_allclose(series, reference.timeseries, rtol=0.0, atol=1e-9, equal_nan=True)
        assert info["end_reason"] == reference.summary.end_reason == "goal" and terminated and not truncated
        assert info["summary"]["collided"] is False and info["summary"]["steps"] == len(reference.timeseries)
        # the progress term sums to the distance driven along the path (less the jerk term, small here)
        s = reference.timeseries[:, TIMESERIES_COLUMNS.index("path_s_m")]
        assert total == pytest.approx(s[-1] - s[0], abs=0.5)
        assert steps == len(reference.timeseries) - 1
    finally:
        made.close()


def test_leaving_the_road_ends_the_episode_by_default():
    # full left lock from the leftmost lane of square_crossroad (1.6 m of room to its left)
    env = AvoidanceEnv("square_crossroad")
    try:
        env.reset(seed=1)
        for _ in range(200):
            obs, reward, terminated, truncated, info = env.step([1.0, 0.0])
            if terminated or truncated:
                break
        assert terminated and not truncated and info["end_reason"] == "off_road"
        assert info["metrics"]["off_road_m"] > 0.0 and info["reward_terms"]["leave_road"] == -100.0
        assert info["summary"]["end_reason"] == "off_road" and info["summary"]["left_road"] is True
        with pytest.raises(RuntimeError, match="call reset"):
            env.step([0.0, 0.0])
    finally:
        env.close()


def test_a_second_environment_in_one_process_is_refused_while_the_first_holds_libsumo(env):
    env.reset(seed=1)
    other = AvoidanceEnv("square_crossroad")
    try:
        with pytest.raises(UserError, match="one simulation per process"):
            other.reset(seed=1)
        env.close()
        other.reset(seed=1)  # once the first is closed
    finally:
        other.close()


def test_bad_arguments_are_one_line_user_errors():
    with pytest.raises(UserError, match="renders nothing"):
        AvoidanceEnv("square_crossroad", render_mode="human")
    with pytest.raises(UserError, match="unknown env key"):
        AvoidanceEnv("square_crossroad", env={"reward_scale": 2})
    with pytest.raises(UserError):
        AvoidanceEnv("no_such_network_anywhere")


def test_async_vector_env_runs_two_environments_in_spawned_processes():
    # nothing in this process starts SUMO: the parent's env (gymnasium's dummy, for the spaces) never resets
    vec = gymnasium.vector.AsyncVectorEnv(
        [lambda: gymnasium.make(MAKE_ID, network="square_crossroad", traffic=0) for _ in range(2)],
        context="spawn")
    try:
        obs, infos = vec.reset(seed=[3, 4])
        assert obs["ranges_m"].shape == (2, 720) and list(infos["seed"]) == [3, 4]
        for _ in range(5):
            obs, rewards, terminated, truncated, infos = vec.step(np.zeros((2, 2)))
        assert rewards.shape == (2,) and np.all(rewards > 0) and not terminated.any()
        # both drive straight on at 5 m/s (acceleration 0 holds the speed): the same progress per step
        assert rewards[0] == pytest.approx(rewards[1]) and rewards[0] == pytest.approx(5.0 * 0.05, rel=1e-6)
    finally:
        vec.close()


def test_the_reward_s_progress_is_metres_along_the_path(env):
    env.reset(seed=2)
    _, reward, *_ , info = env.step([0.0, 0.0])
    assert reward == pytest.approx(info["reward_terms"]["progress"] + info["reward_terms"]["jerk"])
    assert info["reward_terms"]["progress"] == pytest.approx(5.0 * 0.05, rel=1e-9)
    assert math.isfinite(reward)


def _example():
    import importlib.util

    spec = importlib.util.spec_from_file_location("gym_evaluate", ROOT / "examples" / "gym_evaluate.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_a_policy_as_a_user_controller_drives_as_it_does_through_the_environment(tmp_path, monkeypatch):
    # the example's "trained" policy, by reference (module:attr) as a batch names it, in run_scenario; then the
    # same policy through the environment: the same trajectory (every column but desired_heading_deg, which is
    # ODG-PF's choice in the environment and empty for a controller)
    monkeypatch.syspath_prepend(str(ROOT / "examples"))
    reference = odgpf_sumo.run_scenario("square_crossroad", functions=["linear"],
                                        controllers=["gym_evaluate:Trained"]).runs
    by_name = {r.function: r.result for r in reference}
    assert set(by_name) == {"linear", "trained"}
    policy = _example().trained_policy
    env = AvoidanceEnv("square_crossroad", env={"end_off_road": False})
    try:
        obs, _ = env.reset()
        while True:
            obs, _, terminated, truncated, info = env.step(policy(obs))
            if terminated or truncated:
                break
        keep = [i for i, c in enumerate(TIMESERIES_COLUMNS) if c != "desired_heading_deg"]
        np.testing.assert_allclose(env.result.timeseries[:, keep], by_name["trained"].timeseries[:, keep],
                                   rtol=0.0, atol=1e-9)
        assert info["end_reason"] == by_name["trained"].summary.end_reason
    finally:
        env.close()


@pytest.mark.slow
def test_the_example_evaluates_three_policies_on_async_vector_env():
    out = subprocess.run([sys.executable, str(ROOT / "examples" / "gym_evaluate.py"), "--episodes", "1", "--vector"],
                         capture_output=True, text=True, timeout=300, cwd=ROOT,
                         env={**os.environ, "PYTHONPATH": str(ROOT)})
    assert out.returncode == 0, out.stderr
    lines = out.stdout.splitlines()
    assert lines[0].split()[:2] == ["policy", "episodes"]
    rows = {line.split()[0]: line.split() for line in lines[1:]}
    assert set(rows) == {"random", "odgpf", "trained"}
    assert rows["odgpf"][1] == "1" and "'goal': 1" in " ".join(rows["odgpf"])


def test_over_traci_two_environments_share_one_process():
    # each its own sumo process over a socket: steered to opposite sides, they mirror each other
    a = AvoidanceEnv("square_crossroad", sumo="traci", env={"end_off_road": False})
    b = AvoidanceEnv("square_crossroad", sumo="traci", env={"end_off_road": False})
    try:
        a.reset(seed=1)
        b.reset(seed=2)
        for _ in range(20):
            obs_a, *_ = a.step([0.2, 0.0])
            obs_b, *_ = b.step([-0.2, 0.0])
        assert obs_a["lateral_offset_m"][0] > 0.5
        assert obs_b["lateral_offset_m"][0] == pytest.approx(-obs_a["lateral_offset_m"][0], abs=1e-9)
    finally:
        a.close()
        b.close()


def test_a_catalogue_scenario_with_a_cut_in_runs_as_run_scenario_prepares_it():
    # scenario= as --scenario (api.inputs.prepare): cut_in's car moves across in SUMO through the environment too
    from odgpf_sumo.api.inputs import prepare
    from odgpf_sumo.api.run import run_prepared

    prepared = prepare("square_crossroad", functions=["linear"], scenario="cut_in")
    reference = run_prepared(prepared, None, "").runs[0].result
    env = AvoidanceEnv("square_crossroad", scenario="cut_in", env={"end_off_road": False})
    try:
        assert env.config.scenario == prepared.config.scenario
        assert [o.config.cut_in_at_s for o in env.prepared.placement.obstacles] == [2.0]
        env.reset()
        while True:
            _, _, terminated, truncated, info = env.step(env.driver_action())
            if terminated or truncated:
                break
        np.testing.assert_allclose(env.result.timeseries, reference.timeseries, rtol=0.0, atol=1e-9, equal_nan=True)
        assert info["end_reason"] == reference.summary.end_reason
    finally:
        env.close()


@pytest.mark.slow
def test_make_vec_by_module_and_id_on_forkserver():
    vec = gymnasium.make_vec(MAKE_ID, num_envs=2, vectorization_mode="async",
                             vector_kwargs={"context": "forkserver"}, network="square_crossroad")
    try:
        vec.reset(seed=0)
        _, rewards, terminated, truncated, _ = vec.step(np.zeros((2, 2)))
        assert type(vec).__name__ == "AsyncVectorEnv"
        assert rewards.tolist() == pytest.approx([0.25, 0.25], rel=1e-9)  # 5 m/s for 0.05 s along the path
    finally:
        vec.close()
