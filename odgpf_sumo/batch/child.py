"""A simulation process: a child Python process that runs batch tasks one at a time.

The parent starts it with ``subprocess`` (so that a daemonic process, such as
a Dask worker, may have one too) and talks to it over two pipes with
``multiprocessing.connection`` (pickled messages). The child keeps its libsumo
simulation between tasks. When it dies, its end of the pipes closes: the
parent's ``receive`` raises ``ChildDied`` with the exit status, and the next
task goes to a new child. The child ignores Ctrl-C (its parent decides) and
leaves when the parent's end of the pipe closes, so it never outlives it.

Messages: ("warmup", spec, seed) -> tasks.WarmUp; ("run", spec, seed,
function, warm) -> a runs.csv row; None -> the child leaves.
"""

from __future__ import annotations

import os
import signal
import subprocess
import sys
from multiprocessing.connection import Connection
from pathlib import Path
from typing import Any

import odgpf_sumo
from odgpf_sumo.batch.tasks import close_process_simulation, run_task, warm_up_task

WORKER_DIED = "worker process died"
WORKER_TIMED_OUT = "worker process ended: no result within"


class ChildDied(Exception):
    """The simulation process ended while it held a task; the message says how (for runs.csv)."""


def _how(returncode: int | None) -> str:
    if returncode is None:
        return "unknown exit status"
    return f"signal {-returncode}" if returncode < 0 else f"exit status {returncode}"


class SimulationChild:
    """The parent's handle on one simulation process."""

    def __init__(self) -> None:
        to_child_r, to_child_w = os.pipe()
        from_child_r, from_child_w = os.pipe()
        env = dict(os.environ)
        root = str(Path(odgpf_sumo.__file__).resolve().parents[1])  # this very package, whatever sys.path holds
        env["PYTHONPATH"] = os.pathsep.join(p for p in (root, env.get("PYTHONPATH", "")) if p)
        self.process = subprocess.Popen(
            [sys.executable, "-m", "odgpf_sumo.batch.child", str(to_child_r), str(from_child_w)],
            pass_fds=(to_child_r, from_child_w), env=env, stdin=subprocess.DEVNULL,
        )
        os.close(to_child_r)
        os.close(from_child_w)
        self._send = Connection(to_child_w, readable=False)
        self.conn = Connection(from_child_r, writable=False)
        """Readable when a result is there or the child has died (for multiprocessing.connection.wait)."""

    def send(self, task: tuple | None) -> None:
        try:
            self._send.send(task)
        except (BrokenPipeError, OSError):
            pass  # the child is gone: receive() reports it

    def receive(self, timeout_s: float | None = None) -> Any:
        """The result of the task sent last; raises ChildDied if the child ended instead, or if no
        result came within ``timeout_s`` (the child is then killed)."""
        if timeout_s is not None and not self.conn.poll(timeout_s):
            self.kill_for_timeout(timeout_s)
        try:
            return self.conn.recv()
        except (EOFError, OSError):
            code = self.process.wait()
            self.close()
            raise ChildDied(f"{WORKER_DIED} ({_how(code)})") from None

    def call(self, task: tuple, timeout_s: float | None = None) -> Any:
        self.send(task)
        return self.receive(timeout_s)

    def kill_for_timeout(self, timeout_s: float) -> None:
        """End a child that is stuck in its task; raises ChildDied saying so."""
        self.process.kill()
        self.process.wait()
        self.close()
        raise ChildDied(f"{WORKER_TIMED_OUT} {timeout_s:g} s")

    def alive(self) -> bool:
        return self.process.poll() is None

    def stop(self, force: bool = False) -> None:
        """Ask the child to leave (or end it at once with ``force``) and wait for it."""
        if force:
            self.process.kill()
        else:
            self.send(None)
        try:
            self.process.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self.process.kill()
            self.process.wait()
        self.close()

    def close(self) -> None:
        for c in (self._send, self.conn):
            try:
                c.close()
            except OSError:
                pass


def serve(read_fd: int, write_fd: int) -> None:
    """The child's loop: run each task it receives, send back the result."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    inbox, outbox = Connection(read_fd, writable=False), Connection(write_fd, readable=False)
    try:
        while True:
            try:
                task = inbox.recv()
            except EOFError:  # the parent is gone
                break
            if task is None:
                break
            if task[0] == "warmup":
                outbox.send(warm_up_task(task[1], task[2]))
            else:
                outbox.send(run_task(*task[1:]))
    finally:
        close_process_simulation()


if __name__ == "__main__":
    serve(int(sys.argv[1]), int(sys.argv[2]))
