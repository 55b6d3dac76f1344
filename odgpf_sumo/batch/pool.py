"""Local worker processes for a batch, surviving the death of any of them.

``concurrent.futures.ProcessPoolExecutor`` breaks as a whole when one worker
dies. Here each worker is a ``SimulationChild`` with its own pipe; the parent
waits on all pipes at once, and a pipe that closes without a result means its
worker died: its task is recorded as failed, a new worker takes its place and
the batch goes on.

Scheduling: a worker that comes free takes a run whose warm-up is done if
there is one, else the next seed's warm-up; saved states do not pile up. A
worker that holds one task for longer than ``spec.task_timeout_s`` is killed and
the task recorded as failed, as if it had died.
"""

from __future__ import annotations

import time
from collections import deque
from dataclasses import dataclass, field
from multiprocessing.connection import wait
from typing import Any, Callable

from odgpf_sumo.batch.child import ChildDied, SimulationChild
from odgpf_sumo.batch.tasks import BatchSpec, WarmUp, failed_row

Row = dict[str, object]


@dataclass
class _Plan:
    """What is left to do: seeds to warm up, and runs whose warm-up is done."""

    functions: dict[int, list[str]]
    seeds: deque = field(default_factory=deque)
    ready: deque = field(default_factory=deque)

    def __post_init__(self) -> None:
        self.seeds.extend(sorted(self.functions))

    def next_task(self, spec: BatchSpec) -> tuple | None:
        if self.ready:
            return ("run", spec, *self.ready.popleft())
        if self.seeds:
            return ("warmup", spec, self.seeds.popleft())
        return None


def run_local(spec: BatchSpec, functions: dict[int, list[str]], workers: int, on_row: Callable[[Row], None]) -> None:
    """Run every (seed, function) of ``functions`` on ``workers`` processes; ``on_row`` gets each row.

    Returns when all are done. On KeyboardInterrupt the workers are ended and
    the interrupt goes on to the caller; rows already passed to ``on_row`` stand.
    """
    plan = _Plan({s: list(f) for s, f in functions.items() if f})
    n = max(1, min(workers, sum(len(f) for f in plan.functions.values())))
    pool: list[SimulationChild] = []
    held: dict[int, tuple] = {}  # worker index -> its task
    deadline: dict[int, float] = {}  # worker index -> when its task times out (time.monotonic)

    def finish(task: tuple, result: Any) -> None:  # the child's reply: a WarmUp, or a run's row
        if task[0] == "warmup":
            warm: WarmUp = result
            if warm.error:
                for function in plan.functions[warm.seed]:
                    on_row(failed_row(spec, warm.seed, function, warm.error))
            else:
                plan.ready.extend((warm.seed, f, warm) for f in plan.functions[warm.seed])
        else:
            on_row(result)

    def died(task: tuple, how: str) -> None:
        if task[0] == "warmup":
            for function in plan.functions[task[2]]:
                on_row(failed_row(spec, task[2], function, f"{how} during the warm-up"))
        else:
            on_row(failed_row(spec, task[2], task[3], how))

    interrupted = True
    try:
        pool = [SimulationChild() for _ in range(n)]
        while True:
            for i, worker in enumerate(pool):
                if i not in held:
                    task = plan.next_task(spec)
                    if task is not None:
                        held[i] = task
                        deadline[i] = time.monotonic() + spec.task_timeout_s
                        worker.send(task)
            if not held:
                break
            ready = wait([pool[i].conn for i in held], timeout=max(0.0, min(deadline[i] for i in held)
                                                                   - time.monotonic()))
            now = time.monotonic()
            for i in list(held):
                if pool[i].conn not in ready and now < deadline[i]:
                    continue
                task = held.pop(i)
                try:
                    if pool[i].conn not in ready:
                        pool[i].kill_for_timeout(spec.task_timeout_s)
                    result = pool[i].receive()
                except ChildDied as exc:
                    died(task, str(exc))
                    pool[i] = SimulationChild()
                    continue
                finish(task, result)
        interrupted = False
    finally:
        for i, worker in enumerate(pool):
            worker.stop(force=interrupted and i in held)
