"""Watching a run: which SUMO it talks to (libsumo, ``sumo`` or ``sumo-gui`` over TraCI) and how the GUI shows it."""

from __future__ import annotations

from odgpf_sumo.errors import UserError
from odgpf_sumo.sumo.connection import Backend, check_backend
from odgpf_sumo.sumo.gui import GuiOptions
from odgpf_sumo.sumo.simulation import Simulation

BACKENDS = tuple(b.value for b in Backend)


def backend_of(sumo: str | Backend) -> Backend:
    try:
        return Backend(sumo)
    except ValueError:
        raise UserError(f"sumo must be one of {', '.join(BACKENDS)}, got {sumo!r}") from None


def open_simulation(sumo: str | Backend = Backend.LIBSUMO, gui: GuiOptions | None = None) -> Simulation | None:
    """A not yet started ``Simulation`` for ``sumo``'s backend, or None for libsumo (the driver's own).

    The GUI's display is checked here, before anything runs or is written (UserError, one line)."""
    backend = backend_of(sumo)
    if gui is not None and backend is not Backend.GUI:
        raise UserError("gui options need sumo='gui'")
    check_backend(backend)
    if backend is Backend.LIBSUMO:
        return None
    return Simulation(backend=backend, gui=gui)


__all__ = ["BACKENDS", "GuiOptions", "backend_of", "open_simulation"]
