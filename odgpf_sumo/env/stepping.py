"""The environment's adapter onto the project's one step loop (``sim.rollout.Rollout``), made steppable.

``SumoStepper`` opens each episode's run as ``run_scenario`` does (``sim.driver``: the seed's empty road, or its
traffic warmed up once and saved, then the start cleared and the ego placed) and steps the same ``Rollout``
that ``run_episode`` runs to its end. Nothing of the loop is copied here: a step is ``Rollout.step``.
"""

from __future__ import annotations

from pathlib import Path
from typing import NamedTuple

from odgpf_sumo.core.bicycle import Command
from odgpf_sumo.core.control import Observation
from odgpf_sumo.sim.driver import RunSetup, prepare_run, warm_up_seed
from odgpf_sumo.sim.metrics import EndReason
from odgpf_sumo.sim.rollout import EpisodeResult, Rollout, StepView
from odgpf_sumo.sumo.connection import Backend
from odgpf_sumo.sumo.simulation import Simulation


class EpisodeEnd(NamedTuple):
    """How an episode ended, for Gymnasium: ``reason`` (summary.csv's ``end_reason``, or ``off_road``) and whether
    it is a terminal state (``terminated``) or a cut (``truncated``)."""

    reason: str
    terminated: bool


OFF_ROAD_END = EpisodeEnd("off_road", True)
"""The environment's own end (``EnvConfig.end_off_road``): the ego's outline left the drivable area."""

_ENDS = {EndReason.GOAL: True, EndReason.GOAL_OFF_PATH: True, EndReason.COLLISION: True,
         EndReason.TIMEOUT: False, EndReason.STOPPED: False}
"""The loop's ends: the goal line (on the path or off it) and a collision are terminal; the maximum time and
standing still for ``[scenario] stopped_end_s`` cut the episode (truncated)."""


def end_of(reason: EndReason | None) -> EpisodeEnd | None:
    """The episode's end of the loop's ``reason`` (None while the run goes on)."""
    return None if reason is None else EpisodeEnd(reason.value, _ENDS[reason])


class SumoStepper:
    """One SUMO simulation (started at the first ``start``, reloaded for each) and the current run's ``Rollout``.

    ``setup``: the run's ``RunSetup`` (``api.inputs.Prepared.run_setup``); ``function``: the ODG-PF function whose
    driver the rollout holds; ``work_dir``: where each seed's warmed-up traffic state is saved (kept, so that a
    second episode of a seed does not warm it up again)."""

    def __init__(self, setup: RunSetup, function, work_dir: Path, backend: Backend = Backend.LIBSUMO) -> None:
        self.setup, self.function, self.backend = setup, function, backend
        self.work_dir = Path(work_dir)
        self.sim: Simulation | None = None
        self.rollout: Rollout | None = None
        self._warm: dict[int, tuple[Path, float]] = {}
        """Each seed's saved warm-up and how long it ran (runs in traffic)."""

    def start(self, seed: int) -> StepView:
        """Open ``seed``'s run and sense, plan and record its first step (``Rollout.reset``'s ``StepView``)."""
        self.rollout = rollout = self._open_rollout(seed)
        return rollout.reset()

    def step(self, command: Command | None) -> StepView:
        return self._live().step(command)

    def driver_command(self) -> Command:
        return self._live().driver_command()

    def observation(self) -> Observation:
        return self._live().observation()

    def finish(self) -> EpisodeResult:
        """The run's ``EpisodeResult`` (its summary row, its timeseries)."""
        return self._live().finish()

    def _live(self) -> Rollout:
        if self.rollout is None:
            raise RuntimeError("no run is open: start(seed) first")
        return self.rollout

    def _simulation(self) -> Simulation:
        """The process's simulation, started by its first run."""
        if self.sim is None:
            self.sim = Simulation(backend=self.backend)
        return self.sim

    def close(self) -> None:
        self.rollout = None
        if self.sim is not None:
            self.sim.close()
            self.sim = None

    def warm_state(self, seed: int) -> tuple[Path, float]:
        """(the file holding ``seed``'s warmed-up traffic, how long the warm-up ran [s]): ``warm_up_seed`` in
        ``self.sim`` the first time, then the saved one."""
        if seed not in self._warm:
            state_file = self.work_dir / f"warmup-{seed}.xml"
            self._warm[seed] = (state_file, warm_up_seed(self._simulation(), self.setup, seed, state_file))
        return self._warm[seed]

    def _open_rollout(self, seed: int) -> Rollout:
        """``seed``'s run, set up in ``self.sim`` as ``sim.driver.run_functions`` sets it up (``prepare_run``), not
        yet driven. In traffic the seed's warm-up runs once and is saved in ``work_dir``; its later episodes load
        it, as a batch's functions do. No trajectories.csv rows are built (the environment returns none)."""
        setup, sim = self.setup, self._simulation()
        if setup.demand is None:
            return prepare_run(sim, setup, seed, self.function, trajectories=False).rollout
        state_file, warmup_s = self.warm_state(seed)
        return prepare_run(sim, setup, seed, self.function, state_file, False, warmup_s).rollout


__all__ = ["OFF_ROAD_END", "EpisodeEnd", "SumoStepper", "end_of"]
