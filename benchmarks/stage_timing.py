"""Timing helpers for the benchmarks: a connection that times SUMO's steps, and per-stage timers.

``TimedConnection`` wraps the libsumo module that ``run_episode`` receives: it
forwards ``vehicle``, ``simulation`` and ``constants`` and times every
``simulationStep``. ``stage_timers`` temporarily wraps the functions the episode
loop calls, so the loop itself runs unchanged while each stage's time is summed.
The wrappers add about half a microsecond per call; the totals of the headline
measurement are taken without them.
"""

from __future__ import annotations

import contextlib
import time
from collections import Counter
from typing import Callable, Iterator


class TimedConnection:
    """The libsumo module, with ``simulationStep`` timed (ns) and counted; optional hook per step."""

    def __init__(self, conn, on_step: Callable[[int], None] | None = None) -> None:
        self._conn = conn
        self.vehicle = conn.vehicle
        self.simulation = conn.simulation
        self.constants = conn.constants
        self.step_ns = 0
        self.steps = 0
        self._on_step = on_step

    def simulationStep(self, *args) -> None:  # noqa: N802 - libsumo's name
        t = time.perf_counter_ns()
        self._conn.simulationStep(*args)
        self.step_ns += time.perf_counter_ns() - t
        self.steps += 1
        if self._on_step is not None:
            self._on_step(self.steps)


STAGES = (
    ("read_surroundings", "odgpf_sumo.sumo.world", "read_surroundings"),
    ("target_bearing", "odgpf_sumo.episode", "target_bearing_deg"),
    # one compiled call: outline gap, lidar rays, clustering, field and minimum
    ("sense_and_plan", "odgpf_sumo.perception", "Perception.step"),
    ("sumo_collisions", "odgpf_sumo.sumo.world", "ego_in_sumo_collision"),
    ("steering_command", "odgpf_sumo.episode", "command_for"),
    ("bicycle_step", "odgpf_sumo.episode", "step"),
    ("move_ego", "odgpf_sumo.sumo.vehicles", "move_ego"),
    ("record_row", "odgpf_sumo.metrics", "Recorder.append"),
)
"""(stage name, module, attribute) of every function the episode loop calls per step;
``a|b`` names alternatives, the first that exists is timed."""


def _resolve(module_name: str, attrs: str):
    import importlib

    for attr in attrs.split("|"):
        owner = importlib.import_module(module_name)
        parts = attr.split(".")
        for part in parts[:-1]:
            owner = getattr(owner, part)
        if hasattr(owner, parts[-1]):
            return owner, parts[-1]
    raise RuntimeError(f"{module_name}.{attrs} is gone: update benchmarks/stage_timing.py STAGES")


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
