"""What the one step loop (sim/rollout.py) drives the ego through: a ``World`` holds the other vehicles,
shows them to the ego (``observe``) and moves them one step (``advance``).

Two worlds implement it: SUMO's (sim/sumo_world.py: a ``sumo.simulation.Simulation`` with its cut-ins,
trajectory log, view and collision check) and ``KinematicWorld`` here, in pure numpy: parked, moving and
cutting-in obstacles on their own, with no SUMO process (the placement's dry run and the pure-core run).
Both move a cut-in across by one law, ``cut_in_progress``.
"""

from __future__ import annotations

import math
from typing import Any, Callable, NamedTuple, Protocol, Sequence

import numpy as np

from odgpf_sumo.core.bicycle import BicycleState
from odgpf_sumo.core.geometry import Boxes


def cut_in_progress(t_s: float, at_s: float, duration_s: float) -> float:
    """How far a cut-in has come across at ``t_s`` [-]: 0 until ``at_s``, then a cosine-shaped (smooth) rise to 1
    over ``duration_s``, 1 after. The lateral move is this fraction of the cut-in's shift (SUMO's ``CutIns`` and
    ``KinematicWorld`` both use it)."""
    f = min(1.0, max(0.0, (t_s - at_s) / duration_s))
    return 0.5 * (1.0 - math.cos(math.pi * f))


class Seen(NamedTuple):
    """What the ego sees of the others in one step (the fields of ``sumo.simulation.Surroundings``)."""

    boxes: Boxes
    """Every other vehicle's box (centre, yaw counter-clockwise from +x, length, width)."""
    ids: tuple[str, ...]
    """Their ids, in the same order."""
    ego_pose: tuple[float, float, float] | None
    """The ego's (x_m, y_m, yaw_rad) as the world reports it (SUMO's), or None (the world holds the ego's own)."""
    speed_mps: np.ndarray
    """Each other's speed along its heading [m/s]."""
    lateral_speed_mps: np.ndarray
    """Each other's lateral speed, left positive [m/s]."""
    velocities_xy: Callable[[], tuple[np.ndarray, np.ndarray]] | None
    """The others' (vx, vy) [m/s], computed when called (a speed law asks); None: they all stand still."""


class World(Protocol):
    """The other vehicles of a run, as the step loop needs them (sim/rollout.py).

    Per step ``k`` the loop calls ``vehicle_count()``, ``observe()``, ``ego_collided()``, then, unless the run
    ends, ``advance(ego, t_next_s)``. ``observe`` returns ``Seen`` (or ``sumo.simulation.Surroundings``, which
    has the same fields). ``view`` is the GUI's view (``sumo.gui.GuiView``) or None; ``frames`` the trajectory
    log's per-step frames that a collision's classification reads back (``sim.collision.classify_run``), or
    None where nothing is logged."""

    view: Any

    @property
    def frames(self) -> list[Any] | None: ...

    def observe(self) -> Any: ...

    def advance(self, ego: BicycleState, t_next_s: float) -> None: ...

    def vehicle_count(self) -> int: ...

    def ego_collided(self) -> bool: ...


class KinematicObstacle(NamedTuple):
    """One obstacle of a ``KinematicWorld``: where it is at t = 0 and how it moves."""

    vehicle_id: str
    x_m: float
    y_m: float
    """Its centre at t = 0; for a cut-in, where it ends up (its target lane's spot) less ``cut_from``."""
    yaw_rad: float
    length_m: float
    width_m: float
    vx_mps: float = 0.0
    vy_mps: float = 0.0
    """Its constant velocity [m/s] (0, 0: parked)."""
    cut_in_at_s: float | None = None
    """When a cut-in starts (None: it keeps its line) [s]."""
    cut_in_duration_s: float = 1.0
    cut_from_xy_m: tuple[float, float] = (0.0, 0.0)
    """A cut-in starts this far from its line (x, y) [m] and moves onto it by ``cut_in_progress``."""


class KinematicWorld:
    """Obstacles that move on their own in pure numpy: each at ``(x, y) + v t`` plus, for a cut-in, its start
    offset times ``1 - cut_in_progress(t)``. Nothing reacts to the ego; nothing is logged. A world whose
    obstacles all stand still returns the same boxes every step (nothing is rebuilt)."""

    view = None
    frames = None

    def __init__(self, obstacles: Sequence[KinematicObstacle]) -> None:
        if not obstacles:
            raise ValueError("a scenario has at least one obstacle")

        def a(name: str) -> np.ndarray:
            return np.array([getattr(ob, name) for ob in obstacles], dtype=float)

        self.ids = tuple(ob.vehicle_id for ob in obstacles)
        self._x0, self._y0, self._yaw = a("x_m"), a("y_m"), a("yaw_rad")
        self._length, self._width = a("length_m"), a("width_m")
        self._vx, self._vy = a("vx_mps"), a("vy_mps")
        self._cuts = [(i, ob, ob.cut_in_at_s) for i, ob in enumerate(obstacles) if ob.cut_in_at_s is not None]
        self.moving = bool(np.any(self._vx != 0.0) or np.any(self._vy != 0.0)) or bool(self._cuts)
        c, s = np.cos(self._yaw), np.sin(self._yaw)
        self._speed = self._vx * c + self._vy * s
        self._lateral = -self._vx * s + self._vy * c  # a cut-in's lateral motion left out
        velocities = (self._vx, self._vy)
        self._velocities = (lambda: velocities) if self.moving else None
        self._boxes = self.boxes_at(0.0)

    def boxes_at(self, t_s: float) -> Boxes:
        """Every obstacle's box at ``t_s``."""
        if not self.moving:
            return Boxes(self._x0, self._y0, self._yaw, self._length, self._width)
        x, y = self._x0 + self._vx * t_s, self._y0 + self._vy * t_s
        for i, ob, cut_in_at_s in self._cuts:
            rest = 1.0 - cut_in_progress(t_s, cut_in_at_s, ob.cut_in_duration_s)
            x[i] += ob.cut_from_xy_m[0] * rest
            y[i] += ob.cut_from_xy_m[1] * rest
        return Boxes(x, y, self._yaw, self._length, self._width)

    def observe(self) -> Seen:
        return Seen(self._boxes, self.ids, None, self._speed, self._lateral, self._velocities)

    def advance(self, ego: BicycleState, t_next_s: float) -> None:
        if self.moving:
            self._boxes = self.boxes_at(t_next_s)

    def vehicle_count(self) -> int:
        """The ego and the obstacles [-]."""
        return len(self.ids) + 1

    def ego_collided(self) -> bool:
        return False  # no simulator's check: the loop's outline check decides

