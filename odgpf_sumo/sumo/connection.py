"""Which SUMO a ``Simulation`` talks to: libsumo in this process, or a ``sumo`` / ``sumo-gui`` process over TraCI.

libsumo and a TraCI connection have the same surface (``conn.vehicle``,
``conn.simulation``, ``conn.simulationStep``, ``conn.load``, ``conn.close``), so
``Simulation`` holds one connection object and never branches on which one it
got. ``start`` returns that object. The TraCI connection carries the constants
module as ``conn.constants``, as the libsumo module does.

TraCI's own connection messages ("Retrying in 1 seconds") are not shown; SUMO's
standard output goes nowhere and its error output is kept for the error message
if the process ends before it accepts the connection.
"""

from __future__ import annotations

import contextlib
import io
import os
import subprocess
import sys
import tempfile
from enum import Enum
from typing import Any, Iterator, Sequence

from odgpf_sumo.errors import UserError
from odgpf_sumo.sumo.launch import sumo_binary

CONNECT_RETRIES = 200
CONNECT_WAIT_S = 0.05
"""TraCI retries every 50 ms for up to 10 s while SUMO loads the network."""


class Backend(str, Enum):
    """How a run talks to SUMO."""

    LIBSUMO = "libsumo"
    """SUMO inside this process (the default, fastest)."""
    TRACI = "traci"
    """The headless ``sumo`` binary over TraCI (same results as libsumo)."""
    GUI = "gui"
    """``sumo-gui`` over TraCI: the run in a window."""

    @property
    def binary(self) -> str:
        return "sumo-gui" if self is Backend.GUI else "sumo"


class SumoStartError(UserError):
    """SUMO (or sumo-gui) could not be started or connected to."""


def has_display() -> bool:
    """Whether a graphical display is configured (X11 or Wayland)."""
    return bool(os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY"))


def check_backend(backend: Backend) -> None:
    """Raise SumoStartError (one line) if ``backend`` cannot run here, before anything runs."""
    if backend is Backend.GUI and not has_display():
        raise SumoStartError("--gui needs a display: none is set (DISPLAY); run under xvfb-run or use --traci")


def start(backend: Backend, args: Sequence[str]) -> Any:
    """Start SUMO with ``args`` and return the connection object (the libsumo module, or a TraCI connection)."""
    if backend is Backend.LIBSUMO:
        import libsumo  # noqa: PLC0415  (the chosen backend only: libsumo costs ~0.26 s CPU to import)

        with libsumo_refusal("start"):
            libsumo.start([sumo_binary(), *args])
        return libsumo
    check_backend(backend)
    return _start_traci(sumo_binary(backend.binary), list(args))


@contextlib.contextmanager
def libsumo_refusal(what: str) -> Iterator[None]:
    """Around libsumo's start or load: SUMO's own stderr (its ``Error: ...`` lines, printed before libsumo
    raises) is held in a file; a refusal becomes SumoStartError with SUMO's reason, and what SUMO said
    otherwise (warnings) goes on to stderr. Once per start or load, never per step."""
    try:
        sys.stderr.flush()
        saved = os.dup(2)
    except (OSError, ValueError):  # no file descriptor 2: nothing to hold
        yield
        return
    held = tempfile.TemporaryFile()
    os.dup2(held.fileno(), 2)
    failed = None
    try:
        yield
    except Exception as exc:  # libsumo raises TraCIException (or FatalTraCIError)
        failed = exc
    finally:
        os.dup2(saved, 2)
        os.close(saved)
        held.seek(0)
        text = held.read().decode(errors="replace")
        held.close()
    if failed is None:
        if text.strip():
            sys.stderr.write(text)
        return
    lines = [ln.strip() for ln in text.splitlines() if ln.strip()]
    start = next((i for i, ln in enumerate(lines) if ln.startswith("Error")), None)
    if start is None:
        reason = str(failed) or type(failed).__name__
    else:
        rest = [ln for ln in lines[start + 1:] if not ln.startswith(("Warning", "Error", "Quitting"))]
        reason = " ".join([lines[start], *rest])
    raise SumoStartError(f"SUMO refused to {what}: {reason}") from None


def _start_traci(binary: str, args: list[str]) -> Any:
    # the chosen backend only: a libsumo run does not pay traci's import (~0.17 s CPU)
    import traci  # noqa: PLC0415  (the chosen backend only)
    import traci.constants  # noqa: PLC0415  (the chosen backend only)
    from sumolib.miscutils import getFreeSocketPort  # noqa: PLC0415  (with traci, the chosen backend only)

    errors = tempfile.TemporaryFile(mode="w+b")
    port = getFreeSocketPort()
    try:
        process = subprocess.Popen([binary, *args, "--remote-port", str(port)], stdout=subprocess.DEVNULL,
                                   stderr=errors)
    except OSError as exc:
        errors.close()
        raise SumoStartError(f"cannot start {binary}: {exc}") from None
    try:
        with contextlib.redirect_stdout(io.StringIO()):
            conn = traci.connect(port, numRetries=CONNECT_RETRIES, proc=process, waitBetweenRetries=CONNECT_WAIT_S)
    except Exception:  # traci raises TraCIException or FatalTraCIError
        if process.poll() is None:
            process.kill()
        process.wait()
        errors.seek(0)
        lines = [ln.strip() for ln in errors.read().decode(errors="replace").splitlines() if ln.strip()]
        errors.close()
        reason = lines[-1] if lines else f"exit status {process.returncode}"
        raise SumoStartError(f"{os.path.basename(binary)} did not start: {reason}") from None
    errors.close()
    conn.constants = traci.constants
    return conn


__all__ = ["Backend", "SumoStartError", "check_backend", "has_display", "libsumo_refusal", "start"]
