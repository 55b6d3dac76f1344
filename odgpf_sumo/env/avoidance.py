"""``AvoidanceEnv``: the co-simulation as a Gymnasium environment (docs/gym.md).

One episode is one run of the scenario, as ``run_scenario`` makes it: the same preparation (``api.inputs.prepare``:
network, configuration, overrides, traffic, seed, placement), the same SUMO run set-up for the seed (empty road,
or the seed's warmed-up traffic) and the same step loop (``sim.rollout.Rollout``), stepped from outside. The
action replaces the ODG-PF driver's command; ``driver_action()`` is what that driver would command, so the
paper's controller is one more policy of the environment.
"""

from __future__ import annotations

import copy
import math
import tempfile
import weakref
from pathlib import Path
from typing import Any

import gymnasium
import numpy as np

from odgpf_sumo.api.inputs import prepare
from odgpf_sumo.api.watch import backend_of
from odgpf_sumo.config import MAX_SEED
from odgpf_sumo.env.reward import Motion, step_reward
from odgpf_sumo.env.settings import EnvConfig
from odgpf_sumo.env.spaces import ActionLimits, action_space, observation_space, observe, to_action, to_command
from odgpf_sumo.env.stepping import OFF_ROAD_END, EpisodeEnd, SumoStepper, end_of
from odgpf_sumo.errors import UserError
from odgpf_sumo.sim.metrics import TIMESERIES_COLUMNS
from odgpf_sumo.sim.rollout import EpisodeResult
from odgpf_sumo.sumo.connection import Backend

ENV_ID = "odgpf_sumo/Avoidance-v0"
"""The registered id (``gymnasium.make("odgpf_sumo.env:odgpf_sumo/Avoidance-v0")`` imports this package first)."""

AGENT = "agent"
"""The summary row's ``function`` of an episode: the agent's actions drove it (whatever they were)."""

_LIBSUMO_HOLDER: weakref.ref | None = None
"""The environment of this process that holds its libsumo simulation (libsumo: one simulation per process)."""


def placement_info(prepared) -> dict[str, Any]:
    """How the environment placed the scenario (``info["placement"]`` at every reset, and docs/gym.md)."""
    p, path = prepared.placement, prepared.placement.path
    return {
        "method": f"the dry run of {prepared.functions[0].name} (api.inputs.prepare, as run_scenario with "
                  f"functions=[{prepared.functions[0].name!r}])",
        "lane_id": p.lane_id, "ego_start_lane_pos_m": p.ego_start_lane_pos_m, "auto_chosen": p.auto_chosen,
        "path_x0_m": path.x0_m, "path_y0_m": path.y0_m, "path_heading_deg": math.degrees(path.heading_rad),
        "path_length_m": path.length_m, "obstacle_ids": list(p.obstacle_ids),
        "described": p.describe(),
    }


class AvoidanceEnv(gymnasium.Env):
    """The ego among the scenario's obstacles (and SUMO traffic), steered and accelerated by the agent.

    Arguments as ``run_scenario``'s (``network``, ``scenario``: a catalogue scenario, ``traffic``,
    ``traffic_file``, ``seed``, ``config``, ``overrides``, ``sumo``), with ``function``: the ODG-PF attractive
    function whose dry run places the ego and whose driver ``driver_action`` asks; ``env``: an ``EnvConfig`` (or
    a mapping of its keys: reward weights, the off-road end); ``cache_dir``: where the random trips are cached
    (default: a temporary folder of this environment). Nothing starts SUMO before the first ``reset``."""

    metadata = {"render_modes": []}

    def __init__(self, network: str | Path = "square_crossroad", *, scenario: str | None = None,
                 traffic: int | None = None, traffic_file=None, seed: int | None = None, function: str = "linear",
                 config=None, overrides=None, env=None, sumo: Backend | str = Backend.LIBSUMO,
                 cache_dir: str | Path | None = None, render_mode: str | None = None) -> None:
        if render_mode is not None:
            raise UserError(f"render_mode {render_mode!r}: the environment renders nothing (watch a run with "
                            f"run_scenario(..., sumo='gui') instead)")
        self.settings = EnvConfig.of(env)
        self.backend = backend_of(sumo)
        if self.backend is Backend.GUI:
            raise UserError("sumo='gui' is not for the environment (it renders nothing); use libsumo or traci")
        if not isinstance(function, str):
            raise UserError(f"function must be one attractive function's name or module:attr, got {function!r}")
        self.prepared = prepare(network, functions=[function], traffic=traffic, traffic_file=traffic_file,
                                seed=seed, config=config, overrides=overrides, controllers=(), scenario=scenario)
        self.config = cfg = self.prepared.config
        self.observation_space = observation_space(cfg)
        self.action_space = action_space()
        self.limits = ActionLimits.of(cfg.vehicle)
        self.goal_line_m = self.prepared.placement.path.length_m - cfg.scenario.goal_tolerance_m
        self.dt_s = cfg.simulation.step_length_s
        self.placement = placement_info(self.prepared)
        self._own_cache: tempfile.TemporaryDirectory | None = None
        if cache_dir is None:
            self._own_cache = tempfile.TemporaryDirectory(prefix="odgpf-env-")
            cache_dir = self._own_cache.name
        cache = Path(cache_dir)
        self.stepper = SumoStepper(self.prepared.run_setup(cache), self.prepared.functions[0], cache, self.backend)
        self._next_seed = cfg.simulation.seed
        self._running = False
        self._motion = Motion(0.0, 0.0)
        self.run_seed: int | None = None
        """The SUMO and traffic seed of the current (or last) episode."""
        self.result: EpisodeResult | None = None
        """The last finished episode's ``EpisodeResult`` (its summary row and timeseries), None before one ends."""

    # -- Gymnasium -------------------------------------------------------------------------------------------
    def reset(self, *, seed: int | None = None,
              options: dict[str, Any] | None = None) -> tuple[dict[str, np.ndarray], dict[str, Any]]:
        """Start an episode on SUMO seed ``seed`` (the traffic's and SUMO's; default: the configuration's seed
        for the first episode, then the seed after the last one, as a batch's consecutive seeds)."""
        if seed is not None and not (isinstance(seed, int) and 0 <= seed <= MAX_SEED):
            raise UserError(f"seed must be an integer from 0 to {MAX_SEED}, got {seed!r}")
        super().reset(seed=seed)
        run_seed = self._next_seed if seed is None else seed
        self._hold_libsumo()
        self._running = False
        view = self.stepper.start(run_seed)
        self.run_seed, self._next_seed = run_seed, min(run_seed + 1, MAX_SEED)
        self._running, self.result = True, None
        row = dict(zip(TIMESERIES_COLUMNS, view.row))
        self._motion = Motion(row["path_s_m"], row["speed_mps"])
        info = {"seed": run_seed, "metrics": row, "placement": copy.deepcopy(self.placement),
                "env": self.settings.as_dict()}
        end = end_of(view.end_reason)
        if end is not None:  # it cannot move: collided (or at the goal) where it appeared
            self._running = False
            info.update(self._finish(end))
        return self._observe(), info

    def step(self, action: np.ndarray) -> tuple[dict[str, np.ndarray], float, bool, bool, dict[str, Any]]:
        if not self._running:
            raise RuntimeError("the episode has ended (or not begun): call reset()")
        view = self.stepper.step(to_command(action, self.limits))
        row = dict(zip(TIMESERIES_COLUMNS, view.row))
        off_road = row["off_road_m"]
        leaves = self.settings.end_off_road and off_road > self.settings.off_road_tolerance_m
        end = end_of(view.end_reason) or (OFF_ROAD_END if leaves else None)
        collided = end is not None and end.reason == "collision"
        terms, self._motion = step_reward(self.settings.reward, self._motion, row["path_s_m"], row["speed_mps"],
                                          off_road, collided, leaves, self.dt_s)
        info: dict[str, Any] = {"metrics": row, "reward_terms": terms._asdict()}
        terminated = truncated = False
        if end is not None:
            self._running = False
            terminated, truncated = end.terminated, not end.terminated
            info.update(self._finish(end))
        return self._observe(), float(terms.total), terminated, truncated, info

    def close(self) -> None:
        self._running = False
        self.stepper.close()
        global _LIBSUMO_HOLDER
        if _LIBSUMO_HOLDER is not None and _LIBSUMO_HOLDER() is self:
            _LIBSUMO_HOLDER = None
        if self._own_cache is not None:
            self._own_cache.cleanup()
            self._own_cache = None
        super().close()

    # -- beyond Gymnasium ------------------------------------------------------------------------------------
    def driver_action(self) -> np.ndarray:
        """The action of the run's own ODG-PF driver now (``Rollout.driver_command`` mapped into the action Box):
        stepping with it drives the ego as ``run_scenario`` does. Zeros once the episode has ended (so that
        ``AsyncVectorEnv.call("driver_action")`` works while a sub-environment waits for its autoreset)."""
        if not self._running:  # ended: a vector env's next step resets it and ignores the action
            return np.zeros(2)
        return to_action(self.stepper.driver_command(), self.limits)

    def _observe(self) -> dict[str, np.ndarray]:
        return observe(self.stepper.observation(), self.goal_line_m)

    def _finish(self, end: EpisodeEnd) -> dict[str, Any]:
        self.result = result = self.stepper.finish()
        summary = dict(result.summary.as_row())
        summary["end_reason"] = end.reason  # "off_road" where the environment ended it (run_scenario never does)
        summary["function"] = AGENT  # the agent drove, not the function (its name: info["placement"]["method"])
        return {"end_reason": end.reason, "summary": summary}

    def _hold_libsumo(self) -> None:
        """libsumo runs one simulation per process: a second environment in it is refused (one line), so that
        two episodes never share one simulation unnoticed. Vectorised use runs in subprocesses (docs/gym.md)."""
        global _LIBSUMO_HOLDER
        if self.backend is not Backend.LIBSUMO:
            return
        holder = _LIBSUMO_HOLDER() if _LIBSUMO_HOLDER is not None else None
        if holder is not None and holder is not self:
            raise UserError("libsumo runs one simulation per process and another AvoidanceEnv holds it: close() "
                            "it, or run each environment in its own process (gymnasium.vector.AsyncVectorEnv)")
        _LIBSUMO_HOLDER = weakref.ref(self)


__all__ = ["AGENT", "ENV_ID", "AvoidanceEnv", "placement_info"]
