"""A small process pool that survives the death of a worker.

``concurrent.futures.ProcessPoolExecutor`` breaks as a whole when one worker
dies. Here each worker has its own pipe; the parent waits on the pipes and on
the processes' sentinels together, so a worker that dies is noticed at once:
its task is recorded as failed, a new worker takes its place and the batch
goes on. Workers are started with ``spawn`` (no inherited threads or SUMO
state), ignore Ctrl-C (the parent handles it) and leave when the parent's end
of their pipe closes, so a killed parent leaves no workers behind.

Scheduling: a worker that comes free takes a run whose warm-up is done if
there is one, else the next seed's warm-up; states therefore do not pile up.
"""

from __future__ import annotations

import multiprocessing as mp
import signal
from collections import deque
from dataclasses import dataclass, field
from multiprocessing.connection import wait
from typing import Callable

from .tasks import BatchSpec, WarmUp, close_process_simulation, failed_row, run_task, warm_up_task

Row = dict[str, object]

WORKER_DIED = "worker process died"


def _worker_main(conn, spec: BatchSpec) -> None:
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        while True:
            try:
                task = conn.recv()
            except EOFError:  # the parent is gone
                break
            if task is None:
                break
            if task[0] == "warmup":
                conn.send(warm_up_task(spec, task[1]))
            else:
                _, seed, function, warm = task
                conn.send(run_task(spec, seed, function, warm))
    finally:
        close_process_simulation()


@dataclass
class _Worker:
    process: mp.Process
    conn: object
    task: tuple | None = None


@dataclass
class _Plan:
    """What is left to do: seeds to warm up, and runs whose warm-up is done."""

    functions: dict[int, list[str]]
    seeds: deque = field(default_factory=deque)
    ready: deque = field(default_factory=deque)

    def __post_init__(self) -> None:
        self.seeds.extend(sorted(self.functions))

    def next_task(self) -> tuple | None:
        if self.ready:
            return ("run", *self.ready.popleft())
        if self.seeds:
            return ("warmup", self.seeds.popleft())
        return None


def run_local(spec: BatchSpec, functions: dict[int, list[str]], workers: int, on_row: Callable[[Row], None]) -> None:
    """Run every (seed, function) of ``functions`` on ``workers`` processes; ``on_row`` gets each row.

    Returns when all are done. On KeyboardInterrupt the workers are stopped and
    the interrupt goes on to the caller; rows already passed to ``on_row`` stand.
    """
    ctx = mp.get_context("spawn")
    plan = _Plan({s: list(f) for s, f in functions.items() if f})
    pool: list[_Worker] = []

    def spawn() -> _Worker:
        parent, child = ctx.Pipe()
        process = ctx.Process(target=_worker_main, args=(child, spec), daemon=True)
        process.start()
        child.close()
        return _Worker(process, parent)

    def finish(worker: _Worker, result: object) -> None:
        task, worker.task = worker.task, None
        if task[0] == "warmup":
            warm: WarmUp = result
            if warm.error:
                for function in plan.functions[warm.seed]:
                    on_row(failed_row(spec, warm.seed, function, warm.error))
            else:
                plan.ready.extend((warm.seed, f, warm) for f in plan.functions[warm.seed])
        else:
            on_row(result)

    def died(worker: _Worker) -> None:
        task = worker.task
        code = worker.process.exitcode
        how = f"signal {-code}" if code is not None and code < 0 else f"exit status {code}"
        worker.conn.close()
        if task[0] == "warmup":
            for function in plan.functions[task[1]]:
                on_row(failed_row(spec, task[1], function, f"{WORKER_DIED} during the warm-up ({how})"))
        else:
            on_row(failed_row(spec, task[1], task[2], f"{WORKER_DIED} ({how})"))

    try:
        n = max(1, min(workers, sum(len(f) for f in plan.functions.values())))
        pool = [spawn() for _ in range(n)]
        while True:
            for worker in pool:
                if worker.task is None:
                    worker.task = plan.next_task()
                    if worker.task is not None:
                        worker.conn.send(worker.task)
            busy = [w for w in pool if w.task is not None]
            if not busy:
                break
            ready = wait([w.conn for w in busy] + [w.process.sentinel for w in busy])
            for i, worker in enumerate(pool):
                if worker.task is None:
                    continue
                if worker.conn in ready or worker.process.sentinel in ready:
                    try:
                        if worker.conn.poll():
                            finish(worker, worker.conn.recv())
                            continue
                    except (EOFError, OSError):
                        pass
                    if not worker.process.is_alive():
                        worker.process.join()
                        died(worker)
                        pool[i] = spawn()
    finally:
        _stop(pool)


def _stop(pool: list[_Worker]) -> None:
    """Idle workers are asked to leave; busy ones (after an interrupt) are terminated."""
    for worker in pool:
        if worker.task is None:
            try:
                worker.conn.send(None)
            except (OSError, ValueError):
                worker.process.terminate()
        else:
            worker.process.terminate()
    for worker in pool:
        worker.process.join(timeout=10)
        if worker.process.is_alive():
            worker.process.kill()
            worker.process.join()
        try:
            worker.conn.close()
        except OSError:
            pass
