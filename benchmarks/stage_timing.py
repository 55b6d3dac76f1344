"""Timing helpers for the benchmarks: a simulation that times SUMO's steps, and per-stage timers.

``TimedSimulation`` is the ``Simulation`` that ``run_episode`` receives, on the
same libsumo connection, with every ``step`` timed. ``stage_timers`` temporarily wraps the functions the episode
loop calls, so the loop itself runs unchanged while each stage's time is summed.
The wrappers add about half a microsecond per call; the totals of the headline
measurement are taken without them.
"""

from __future__ import annotations

import contextlib
import importlib
import json
import sys
import tempfile
import time
from collections import Counter
from pathlib import Path
from typing import Callable, Iterator

from odgpf_sumo.sumo.simulation import Simulation


class TimedSimulation(Simulation):
    """A ``Simulation`` on the same libsumo connection, with ``step`` timed (ns) and counted; optional hook
    per step. Every other method is the facade's own (no wrapper between the loop and SUMO)."""

    def __init__(self, sim: Simulation, on_step: Callable[[int], None] | None = None) -> None:
        super().__init__(sim.raw)
        self.step_ns = 0
        self.steps = 0
        self._on_step = on_step

    def step(self, until_s: float | None = None) -> None:
        t = time.perf_counter_ns()
        super().step(until_s)
        self.step_ns += time.perf_counter_ns() - t
        self.steps += 1
        if self._on_step is not None:
            self._on_step(self.steps)


STAGES = (
    ("read_surroundings", "odgpf_sumo.sumo.simulation", "Simulation.surroundings|Simulation.read_surroundings"),
    ("target_bearing", "odgpf_sumo.core.drive|odgpf_sumo.sim.episode", "target_bearing_deg"),
    # the sensor's call (outline gap, lidar rays, clustering), the attractive values, the field and minimum
    ("sense_and_plan", "odgpf_sumo.core.perception", "Perception.step"),
    ("sumo_collisions", "odgpf_sumo.sumo.simulation", "Simulation.in_collision"),
    ("steering_command", "odgpf_sumo.core.drive|odgpf_sumo.sim.episode", "command_for"),
    ("bicycle_step", "odgpf_sumo.sim.rollout|odgpf_sumo.core.drive|odgpf_sumo.sim.episode", "step"),
    ("move_ego", "odgpf_sumo.sumo.simulation", "Simulation.move"),
    ("record_row", "odgpf_sumo.sim.metrics", "Recorder.append"),
)
"""(stage name, module, attribute) of every function the episode loop calls per step; in both, ``a|b`` names
alternatives, and the first module that has the first attribute found is timed. Since baf45f0 the episode
reaches the target bearing, the steering command and the bicycle step through the core's driver
(``odgpf_sumo.core.drive``), which binds them at import: the timers wrap them there (the names in
``odgpf_sumo.sim.episode`` are for the trees before it). Since the one step loop (issue 22, item 2) the bicycle
step is the loop's own call, in ``odgpf_sumo.sim.rollout``."""


def _resolve(module_names: str, attrs: str):
    for module_name in module_names.split("|"):
        try:
            module = importlib.import_module(module_name)
        except ModuleNotFoundError:
            continue
        for attr in attrs.split("|"):
            owner = module
            parts = attr.split(".")
            for part in parts[:-1]:
                owner = getattr(owner, part, None)
            if owner is not None and hasattr(owner, parts[-1]):
                return owner, parts[-1]
    raise RuntimeError(f"{module_names}: {attrs} is gone: update benchmarks/stage_timing.py STAGES")


@contextlib.contextmanager
def stage_timers(observe: dict[str, Callable] | None = None) -> Iterator[Counter]:
    """Wrap every STAGES function with a timer for the duration of the block; yields ns per stage.

    ``observe`` maps a stage name to a callback(args, result) called after the
    timed call, outside the timed interval (used to count boxes).
    """
    totals: Counter = Counter()
    observe = observe or {}
    saved = []
    try:
        for name, module_name, attr in STAGES:
            owner, leaf = _resolve(module_name, attr)
            original = getattr(owner, leaf)
            saved.append((owner, leaf, original))
            callback = observe.get(name)

            def timed(*args, _f=original, _name=name, _cb=callback, **kwargs):
                t = time.perf_counter_ns()
                result = _f(*args, **kwargs)
                totals[_name] += time.perf_counter_ns() - t
                if _cb is not None:
                    _cb(args, result)
                return result

            setattr(owner, leaf, timed)
        yield totals
    finally:
        for owner, leaf, original in reversed(saved):
            setattr(owner, leaf, original)


def _smoke() -> int:
    """``--smoke``: one pass of the per-stage timers (every STAGES name must resolve), at the paper level (no
    traffic), in seconds."""
    sys.path.insert(0, str(Path(__file__).resolve().parent))
    from step_overhead import LEVELS, Bench, stage_breakdown  # noqa: PLC0415  (import cycle)

    with tempfile.TemporaryDirectory(prefix="odgpf-smoke-") as tmp:
        bench = Bench(0, Path(tmp))
        try:
            args, _ = bench.level_args(LEVELS["paper"])
            print(json.dumps(stage_breakdown(bench, "paper", args, passes=1)))
        finally:
            bench.sim.close()
    return 0


if __name__ == "__main__":
    import argparse

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0] + " (a module of step_overhead.py)")
    parser.add_argument("--smoke", action="store_true", required=True,
                        help="run its functions once at toy sizes (CI: tests/test_benchmarks_smoke.py)")
    parser.parse_args()
    raise SystemExit(_smoke())
