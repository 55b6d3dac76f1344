"""The controller seam: any controller drives the ego through ``Controller.step(Observation) -> Command``.

ODG-PF with an attractive function (``core.drive.Driver``) is the paper's controller and the default; it keeps
its own compiled step and builds no ``Observation`` (so the paper's runs cost what they did). Another
controller, a user's ``module:attr`` (docs/api.md), gets an ``Observation`` every step: plain data with no
SUMO types, the same in the SUMO episode, the placement's dry run and the pure-core run, which all build
their driver with ``driver_for``.

A user controller is a class (or a factory) called with no arguments once per run; the object it returns has
``reset(context: ControlContext)``, called once before the run's first step, and ``step(observation) ->
core.bicycle.Command``. Its label in the CSV files is the ``name`` it declares (a class attribute), else its
reference; ``name=module:attr`` names it too. Like a user attractive function (``core.functions``) it is
imported by reference, checked once (one probe step) before anything is written, and a batch's workers
import it from the folder it came from and check its source's SHA-256.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field
from functools import cached_property
from typing import Any, Callable, Iterable, Protocol, runtime_checkable

import numpy as np

from odgpf_sumo.config import AttractiveKind
from odgpf_sumo.core.bicycle import BicycleState, Command, step
from odgpf_sumo.core.boundaries import CarriagewayEdges
from odgpf_sumo.core.controller import target_bearing_deg
from odgpf_sumo.core.drive import Driver, Plan
from odgpf_sumo.core.functions import (
    BUILTIN_FUNCTIONS,
    AttractiveFunction,
    FunctionError,
    checked_import,
    import_reference,
    search_root,
    source_digest,
)
from odgpf_sumo.core.geometry import Boxes, min_outline_gap
from odgpf_sumo.core.lidar import Detections
from odgpf_sumo.core.path import StraightPath
from odgpf_sumo.core.perception import Perception
from odgpf_sumo.core.road_area import RoadArea
from odgpf_sumo.core.sections import CoreSections
from odgpf_sumo.errors import UserError

ODGPF = "odgpf"
"""``[run] controllers`` / ``--controller``: the ODG-PF runs of ``[run] functions`` (always run)."""

_LABEL = re.compile(r"^[A-Za-z_][A-Za-z0-9_.:\-]*$")
_REFERENCE = re.compile(r"^(?:(?P<name>[A-Za-z_][A-Za-z0-9_]*)=)?"
                        r"(?P<ref>[A-Za-z_][A-Za-z0-9_.]*:[A-Za-z_][A-Za-z0-9_.]*)$")


class ControllerError(UserError):
    """A user controller cannot be used: it does not import, does not build, or its step fails."""


@dataclass(frozen=True)
class ControlContext:
    """What a controller knows for the whole run (``Controller.reset``)."""

    config: CoreSections
    """The run's sections (``core.sections.CoreSections``): ``vehicle`` (size, limits), ``lidar``, ``field``,
    ``controller``, ``speed_mps`` (the scenario's), ``step_s``, ``goal_tolerance_m``."""
    path: StraightPath
    """The reference path from the start to the goal."""
    goal_line_m: float
    """The run reaches the goal where the ego's centre passes this far along ``path`` [m]."""
    dt_s: float
    """The step [s]."""
    edges: CarriagewayEdges | None
    """The carriageway's edges along the path wherever the road model is known (``driver_for``), else None."""


@dataclass(frozen=True)
class Observation:
    """One step's plain data for a controller (no SUMO types). The velocities are computed when first read."""

    k: int
    """The step [-]."""
    t_s: float
    state: BicycleState
    """The ego: centre, yaw (counter-clockwise from +x), speed, steering, yaw rate."""
    path: StraightPath
    target_deg: float
    """The tracking point on the path ``[controller] lookahead_m`` ahead, relative to the heading [deg]."""
    others: Boxes
    """The other vehicles' outlines (centre, yaw, length, width) within the lidar's reach and a margin."""
    ranges_m: np.ndarray
    """The lidar's range of every beam [m] (d_max where it hit nothing)."""
    beam_angles_deg: np.ndarray
    """The beams' directions relative to the heading [deg], ascending."""
    obstacles: Detections
    """The lidar's clusters (distance, sweep, centre)."""
    min_gap_m: float
    """The ego's smallest outline gap to the others [m]."""
    edges: CarriagewayEdges | None = None
    _velocities: Callable[[], tuple[np.ndarray, np.ndarray]] | None = field(default=None, repr=False, compare=False)

    @cached_property
    def velocities_xy(self) -> tuple[np.ndarray, np.ndarray]:
        """The others' velocities (vx, vy) [m/s], in ``others``' order (zeros where nothing moves)."""
        if self._velocities is None:
            z = np.zeros(len(self.others))
            return z, z.copy()
        return self._velocities()

    @property
    def goal_xy(self) -> tuple[float, float]:
        return self.path.goal_xy


@runtime_checkable
class Controller(Protocol):
    """Any controller of the ego."""

    def reset(self, context: ControlContext) -> None: ...

    def step(self, observation: Observation) -> Command: ...


@dataclass(frozen=True)
class UserController:
    """One user controller of a run, by reference (pickled without the object: the receiver imports it)."""

    name: str
    """Its label in every CSV file: its declared ``name``, the ``name=`` prefix, or its reference."""
    reference: str
    """``module:attr``."""
    source_sha256: str = ""
    search_path: str = ""
    factory: Callable[[], Any] | None = field(default=None, compare=False, repr=False)
    declared: bool = False
    """Whether ``name`` is the one the class declares (so ``entry`` needs no ``name=`` prefix)."""
    builtin = None  # not a built-in attractive function (the batch layer asks)
    is_controller = True

    @property
    def entry(self) -> str:
        """How ``[run] controllers`` names it, so that a configuration repeats it."""
        return self.reference if self.declared or self.name == self.reference else f"{self.name}={self.reference}"

    def make(self) -> Controller:
        """A fresh controller for one run."""
        factory = self.factory
        if factory is None:
            try:
                factory = checked_import(self)
            except FunctionError as exc:
                raise ControllerError(str(exc).replace("function ", "controller ", 1)) from None
        try:
            made = factory()
        except Exception as exc:  # the user's code: one line
            raise ControllerError(f"controller {self.name}: {self.reference}() raised {type(exc).__name__}: "
                                  f"{str(exc).strip().splitlines()[0] if str(exc).strip() else ''}") from None
        if not (callable(getattr(made, "reset", None)) and callable(getattr(made, "step", None))):
            raise ControllerError(f"controller {self.name}: {self.reference}() must return an object with "
                                  f"reset(context) and step(observation), got {type(made).__name__}")
        controller: Controller = made
        return controller

    def __getstate__(self) -> dict[str, Any]:
        state = dict(self.__dict__)
        state["factory"] = None  # a worker imports it by reference
        return state


def _declared(factory: object) -> str | None:
    name = getattr(factory, "name", None)
    return name if isinstance(name, str) else None


def resolve_controllers(entries: Iterable[str], sections: CoreSections) -> tuple[UserController, ...]:
    """The user controllers that ``entries`` name (``odgpf`` names none: the ODG-PF runs always run),
    imported and each checked with one probe step; ControllerError with one line otherwise."""
    found: list[UserController] = []
    for entry in entries:
        text = entry.strip()
        if text.lower() == ODGPF:
            continue
        match = _REFERENCE.match(text)
        if match is None:
            raise ControllerError(f"unknown controller {text!r} (give {ODGPF}, or your own as module:attr)")
        reference = match["ref"]
        try:
            module, factory = import_reference(reference)
        except FunctionError as exc:
            raise ControllerError(str(exc).replace("function ", "controller ", 1)) from None
        name = match["name"] or _declared(factory) or reference
        if not _LABEL.match(name) or name in BUILTIN_FUNCTIONS or name.lower() in ("all", ODGPF):
            raise ControllerError(f"controller name {name!r} ({reference}) must be a label of letters, digits, "
                                  f"_ . : - and not a built-in function's")
        if any(c.name == name for c in found):
            raise ControllerError(f"two controllers are named {name!r}; names must be unique in a run")
        declared = match["name"] is None and _declared(factory) is not None
        spec = UserController(name, reference, source_digest(module), search_root(module), factory, declared)
        probe(spec, sections)
        found.append(spec)
    return tuple(found)


PROBE_PATH_M = 70.0
"""The probe's straight road [m] (the paper's goal distance)."""


def probe(spec: UserController, sections: CoreSections) -> None:
    """One step of ``spec`` with ``sections`` on a straight road with a parked car 20 m ahead: it must build,
    reset and return a finite Command."""
    veh = sections.vehicle
    path = StraightPath(0.0, 0.0, 0.0, PROBE_PATH_M)
    driver = ControllerDriver(spec, sections)
    state = BicycleState(0.0, 0.0, 0.0, sections.speed_mps)
    driver.plan(0, state, path, Boxes.of(20.0, 0.0, 0.0, veh.length_m, veh.width_m))
    driver.act(state, math.nan)


class ControllerDriver:
    """A user controller as the ego's driver: ``plan`` senses and builds the ``Observation``, asks the
    controller for its ``Command``; ``act`` integrates it (``core.bicycle.step``). Same interface as
    ``core.drive.Driver``; its ``perception`` (linear's, sensing only) serves the episode's lidar origin, view
    and t = 0 scan."""

    def __init__(self, spec: UserController, sections: CoreSections, edges: CarriagewayEdges | None = None) -> None:
        self.spec, self.sections, self.edges = spec, sections, edges
        self.perception = Perception.of(AttractiveKind.LINEAR, sections)
        self.controller = spec.make()
        self.name = spec.name
        self._dt_s = sections.step_s
        self._started = False
        self._command = Command(0.0, 0.0)

    def plan(self, k: int, state: BicycleState, path: StraightPath, others: Boxes,
             velocities: Callable[[], tuple[np.ndarray, np.ndarray]] | None = None) -> Plan:
        config, lidar = self.sections, self.perception.lidar
        if not self._started:
            goal_line = path.length_m - config.goal_tolerance_m
            self._call("reset", ControlContext(config, path, goal_line, self._dt_s, self.edges))
            self._started = True
        target = target_bearing_deg(state, path, config.controller.lookahead_m)
        ranges = lidar.ranges(state.x_m, state.y_m, state.yaw_rad, others)
        obstacles = lidar.obstacles(ranges)
        gap = min_outline_gap(state.x_m, state.y_m, state.yaw_rad, config.vehicle.length_m, config.vehicle.width_m,
                              others)
        observation = Observation(k, round(k * self._dt_s, 9), state, path, target, others, ranges,
                                  lidar.angles_deg, obstacles, gap, self.edges, velocities)
        command = self._call("step", observation)
        if not isinstance(command, Command) or not (math.isfinite(command.steer_rad)
                                                    and math.isfinite(command.accel_mps2)):
            raise ControllerError(f"controller {self.name}: step must return a core.bicycle.Command with finite "
                                  f"steer_rad and accel_mps2, got {command!r}")
        self._command = command
        return Plan(gap, len(obstacles), math.nan, target)

    def command(self, state: BicycleState, chosen_deg: float) -> Command:
        """The last ``plan``'s command (the controller's ``step``; ``chosen_deg`` is NaN: no heading picked)."""
        return self._command

    def act(self, state: BicycleState, chosen_deg: float) -> BicycleState:
        """The ego one step on under the last ``plan``'s command (``chosen_deg`` is NaN: no heading picked)."""
        return step(state, self._command, self.sections.vehicle, self._dt_s)

    def _call(self, method: str, argument: object) -> Any:
        try:
            return getattr(self.controller, method)(argument)
        except UserError:
            raise
        except Exception as exc:  # the user's code: one line
            text = str(exc).strip().splitlines()
            raise ControllerError(f"controller {self.name}: {method} raised {type(exc).__name__}"
                                  + (f": {text[0]}" if text else "")) from None


def driver_for(function: AttractiveKind | AttractiveFunction | UserController, sections: CoreSections,
               edges: CarriagewayEdges | None = None, area: RoadArea | None = None,
               path: StraightPath | None = None) -> Driver | ControllerDriver:
    """The ego's driver for one run of ``function``: an attractive function's ODG-PF (``core.drive.Driver``,
    the road boundaries' term with ``edges``), or a ``UserController``'s, whose observations hold the
    carriageway's edges wherever the road is known (``area``, a ``core.road_area.RoadArea``, along ``path``),
    with ``--road-boundaries`` or not."""
    if isinstance(function, UserController):
        if edges is None and area is not None and path is not None:
            reach = sections.vehicle.length_m + sections.controller.lookahead_m
            edges = CarriagewayEdges.along(area, path, reach, reach)
        return ControllerDriver(function, sections, edges)
    return Driver(Perception.of(function, sections, edges), sections)


__all__ = ["ODGPF", "ControlContext", "Controller", "ControllerDriver", "ControllerError", "Observation",
           "UserController", "driver_for", "resolve_controllers"]
