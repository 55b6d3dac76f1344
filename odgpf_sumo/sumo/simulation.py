"""The facade: one SUMO simulation behind one object, and nothing outside ``odgpf_sumo.sumo`` calls SUMO.

``Simulation`` starts, steps, saves and reloads the simulation, adds and moves
vehicles, and reads the ego's surroundings with one context subscription per
step. It converts SUMO's conventions (front bumper, navigation degrees) to the
controller's through ``frames`` and nowhere else. libsumo runs one simulation
per process: a ``Simulation`` starts it the first time and ``load``s it after
that, and the connection is held by the object, never by a module global.
"""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Any, Iterable, NamedTuple, Protocol

import numpy as np

from odgpf_sumo.config import VehicleConfig
from odgpf_sumo.core.geometry import Boxes
from odgpf_sumo.sumo import frames
from odgpf_sumo.sumo.clearing import Clearing
from odgpf_sumo.sumo.connection import Backend, libsumo_refusal, start
from odgpf_sumo.sumo.gui import GuiOptions, GuiView
from odgpf_sumo.sumo.launch import KEEP_ROUTE_ANY_POSITION, STOP_ON_LANE

EGO_ID = "ego"
OBSTACLE_ID = "obstacle"
EGO_TYPE = "odgpf_ego"
OBSTACLE_TYPE = "odgpf_obstacle"
EGO_COLOR = (40, 120, 220, 255)
OBSTACLE_COLOR = (200, 40, 40, 255)
PARKED_DURATION_S = 1.0e7
"""A parked obstacle's stop lasts far longer than any run [s]."""

SPEED_MODE_IGNORE_ALL = 0
"""setSpeedMode 0: SUMO's safe-speed, right-of-way and acceleration checks all off (the ego is ours)."""
LANE_CHANGE_MODE_NONE = 0
"""setLaneChangeMode 0: SUMO never changes the ego's lane by itself."""


class LaneSpot(NamedTuple):
    """Where a vehicle is inserted: its edge, lane index and the lane position of its centre [m]."""

    edge_id: str
    lane_index: int
    centre_pos_m: float


class Surroundings(NamedTuple):
    """What the ego's subscriptions returned in one step."""

    boxes: Boxes
    """Every other subscribed vehicle's box, in the controller's convention."""
    ids: tuple[str, ...]
    """Their SUMO ids, in the same order."""
    ego_pose: tuple[float, float, float] | None
    """The ego's (x_m, y_m, yaw_rad) as SUMO sees it, or None."""
    speed_mps: np.ndarray = np.zeros(0)
    """Each other vehicle's speed along its heading as SUMO reports it (``VAR_SPEED``) [m/s]."""
    lateral_speed_mps: np.ndarray = np.zeros(0)
    """Each other vehicle's lateral speed, left positive (``VAR_SPEED_LAT``: nonzero only during a
    continuous lane change or in the sublane model) [m/s]."""

    def velocities_xy(self) -> tuple[np.ndarray, np.ndarray]:
        """The others' velocity vectors (vx_mps, vy_mps) in the controller's frame, from speed, lateral
        speed and yaw."""
        c, s = np.cos(self.boxes.yaw_rad), np.sin(self.boxes.yaw_rad)
        return self.speed_mps * c - self.lateral_speed_mps * s, self.speed_mps * s + self.lateral_speed_mps * c


class Body(Protocol):
    """A vehicle's size: a ``VehicleConfig`` or an obstacle's own length and width."""

    @property
    def length_m(self) -> float: ...

    @property
    def width_m(self) -> float: ...


class Nearby(NamedTuple):
    """A vehicle near another one, as SUMO places it: its front bumper and where it is on the road."""

    vehicle_id: str
    x_m: float
    y_m: float
    edge_id: str
    lane_pos_m: float


class Simulation(Clearing):
    """One libsumo simulation per process, started once and reloaded for every run.

    ``conn`` may be given (a stand-in in tests); otherwise the first ``reset``
    starts SUMO through ``backend`` (``connection.Backend``: libsumo by default,
    or the ``sumo`` / ``sumo-gui`` binary over TraCI) and every method uses the
    connection it got. With the GUI backend, ``view`` is the ``gui.GuiView`` the
    episode draws on (None otherwise) and ``gui`` (``gui.GuiOptions``) is added
    to every start and load.
    """

    def __init__(self, conn: Any = None, backend: Backend = Backend.LIBSUMO, gui: GuiOptions | None = None) -> None:
        self._conn: Any = conn
        """The libsumo module or a TraCI connection (neither has type information); None before ``reset``."""
        self.backend = Backend(backend)
        self._gui = gui
        if self.backend is Backend.GUI and gui is None:
            self._gui = GuiOptions()
        self.view: GuiView | None = None
        """The GUI's ``GuiView`` once sumo-gui runs, else None."""

    # --- lifecycle ---------------------------------------------------------------------------
    @property
    def raw(self) -> Any:
        """The underlying connection (the libsumo module or a TraCI connection), for tests and benchmarks."""
        return self._conn

    @property
    def running(self) -> bool:
        return self._conn is not None

    def reset(self, args: list[str]) -> "Simulation":
        """A fresh simulation with ``args``: start the first time, ``load`` afterwards."""
        if self._gui is not None and self.backend is Backend.GUI:
            args = [*args, *self._gui.args()]
        if self._conn is None:
            self._conn = start(self.backend, args)
            if self.backend is Backend.GUI:
                assert self._gui is not None  # set in __init__ for the GUI backend
                self.view = GuiView(self._conn, self._gui, EGO_ID)
        elif self.backend is Backend.LIBSUMO:
            with libsumo_refusal("load"):
                self._conn.load(args)
        else:
            self._conn.load(args)
        return self

    def close(self) -> None:
        if self._conn is None:
            return
        try:
            self._conn.close()
        except Exception:  # closing a dead simulation is not an error
            print("warning: SUMO did not close cleanly", file=sys.stderr)
        self._conn = None
        self.view = None

    def step(self, until_s: float | None = None) -> None:
        """One step, or steps until simulation time ``until_s`` [s]."""
        if until_s is None:
            self._conn.simulationStep()
        else:
            self._conn.simulationStep(until_s)

    @property
    def time_s(self) -> float:
        out: float = self._conn.simulation.getTime()
        return out

    def save_state(self, path: Path) -> None:
        self._conn.simulation.saveState(str(path))

    # --- vehicles ----------------------------------------------------------------------------
    def vehicle_ids(self) -> list[str]:
        return list(self._conn.vehicle.getIDList())

    def vehicle_count(self) -> int:
        out: int = self._conn.vehicle.getIDCount()
        return out

    def _add_type(self, type_id: str, body: Body, color: tuple[int, int, int, int]) -> None:
        """A passenger-car type with the body's size and no minimum gap."""
        vt = self._conn.vehicletype
        vt.copy("DEFAULT_VEHTYPE", type_id)
        vt.setLength(type_id, body.length_m)
        vt.setWidth(type_id, body.width_m)
        vt.setMinGap(type_id, 0.0)
        vt.setColor(type_id, color)

    def add_parked(self, vehicle_id: str, spot: LaneSpot, body: Body,
                   type_id: str = OBSTACLE_TYPE, color: tuple[int, int, int, int] = OBSTACLE_COLOR) -> None:
        """Park a vehicle on its lane with a plain lane stop, its centre at ``spot.centre_pos_m``."""
        self._add_type(type_id, body, color)
        route_id = f"{vehicle_id}_route"
        self._conn.route.add(route_id, [spot.edge_id])
        front = spot.centre_pos_m + 0.5 * body.length_m
        self._conn.vehicle.add(vehicle_id, route_id, type_id, depart="now", departLane=str(spot.lane_index),
                               departPos=repr(front), departSpeed="0")
        self._conn.vehicle.setStop(vehicle_id, spot.edge_id, pos=front, laneIndex=spot.lane_index,
                                   duration=PARKED_DURATION_S, flags=STOP_ON_LANE)

    def add_ego(self, route_edges: list[str], spot: LaneSpot, body: VehicleConfig) -> None:
        """Insert the ego on its lane with its route; SUMO's own driver model is switched off for it."""
        self._add_type(EGO_TYPE, body, EGO_COLOR)
        route_id = f"{EGO_ID}_route"
        self._conn.route.add(route_id, list(route_edges))
        front = spot.centre_pos_m + 0.5 * body.length_m
        # departSpeed 0: SUMO would refuse a fast insertion close behind the parked obstacle; moveToXY
        # sets the ego's pose from the first step on, and SUMO derives its speed from the displacement
        self._conn.vehicle.add(EGO_ID, route_id, EGO_TYPE, depart="now", departLane=str(spot.lane_index),
                               departPos=repr(front), departSpeed="0")
        self._conn.vehicle.setSpeedMode(EGO_ID, SPEED_MODE_IGNORE_ALL)
        self._conn.vehicle.setLaneChangeMode(EGO_ID, LANE_CHANGE_MODE_NONE)

    def add_moving(self, vehicle_id: str, route_edges: list[str], spot: LaneSpot, body: Body, speed_mps: float,
                   lane_change: bool = False, type_id: str = OBSTACLE_TYPE,
                   color: tuple[int, int, int, int] = OBSTACLE_COLOR) -> None:
        """Insert a vehicle (``body``: length_m, width_m) at ``spot`` driving ``speed_mps`` along ``route_edges``;
        SUMO keeps that speed (setSpeed; its safe-speed and right-of-way rules stay on) and, unless
        ``lane_change``, its lane."""
        if type_id not in self._conn.vehicletype.getIDList():  # a warm-up's stand-in made it already
            self._add_type(type_id, body, color)
        # not add_parked's "<id>_route": a warm-up's parked stand-in left that one in the saved state
        route_id = f"{vehicle_id}_drive_route"
        self._conn.route.add(route_id, list(route_edges))
        front = spot.centre_pos_m + 0.5 * body.length_m
        self._conn.vehicle.add(vehicle_id, route_id, type_id, depart="now", departLane=str(spot.lane_index),
                               departPos=repr(front), departSpeed=repr(float(speed_mps)))
        self._conn.vehicle.setSpeed(vehicle_id, float(speed_mps))
        if not lane_change:
            self._conn.vehicle.setLaneChangeMode(vehicle_id, LANE_CHANGE_MODE_NONE)

    def resume_parked(self, vehicle_id: str, route_edges: list[str], speed_mps: float,
                      lane_change: bool = False) -> None:
        """Let a vehicle parked by ``add_parked`` drive on, where it stands, as ``add_moving`` would have
        inserted it there: its stop ends, it takes ``route_edges`` (from its edge on), drives ``speed_mps``
        from the next step on (its previous speed set to it, so it does not accelerate from standstill;
        SUMO's safe-speed and right-of-way rules stay on) and, unless ``lane_change``, keeps its lane.
        Nothing is inserted, so the traffic around it cannot make SUMO refuse it. It moves in the next step
        already (an inserted vehicle stands in its insertion step): one step farther along than ``add_moving``'s."""
        v = self._conn.vehicle
        v.resume(vehicle_id)
        v.setRoute(vehicle_id, list(route_edges))
        v.setSpeed(vehicle_id, float(speed_mps))
        v.setPreviousSpeed(vehicle_id, float(speed_mps))
        if not lane_change:
            v.setLaneChangeMode(vehicle_id, LANE_CHANGE_MODE_NONE)

    def set_lateral(self, vehicle_id: str, lateral_m: float, lane_index: int | None = None) -> None:
        """Put an inserted vehicle ``lateral_m`` left of its lane's centre (SUMO's lane-based model keeps it,
        driving or parked); with ``lane_index``, on that lane of its edge from the next step on."""
        if lane_index is not None:
            self._conn.vehicle.changeLane(vehicle_id, int(lane_index), 1.0e7)
        self._conn.vehicle.setLateralLanePosition(vehicle_id, float(lateral_m))

    def drive_blind(self, vehicle_id: str, speed_mps: float) -> None:
        """Keep an inserted vehicle at ``speed_mps`` with SUMO's safe-speed, right-of-way and acceleration
        checks off (speed mode 0): a car that does not see what is ahead of it (tests of collisions)."""
        self._conn.vehicle.setSpeedMode(vehicle_id, SPEED_MODE_IGNORE_ALL)
        self._conn.vehicle.setSpeed(vehicle_id, float(speed_mps))

    def remove(self, vehicle_id: str) -> None:
        """Take a vehicle out of the network at once."""
        self._conn.vehicle.remove(vehicle_id, self._conn.constants.REMOVE_VAPORIZED)

    def lane_index(self, vehicle_id: str) -> int:
        out: int = self._conn.vehicle.getLaneIndex(vehicle_id)
        return out

    def poses(self, vehicle_ids: Iterable[str]) -> list[tuple[float, float, float, float] | None]:
        """(centre x, centre y, yaw [rad], speed [m/s]) of each of ``vehicle_ids``, None for one not in the
        network (plain getters: for the few moving obstacles of a scenario)."""
        v, present = self._conn.vehicle, set(self._conn.vehicle.getIDList())
        out: list[tuple[float, float, float, float] | None] = []
        for i in vehicle_ids:
            if i not in present:
                out.append(None)
                continue
            fx, fy = v.getPosition(i)
            x, y, yaw = frames.sumo_to_pose(fx, fy, v.getAngle(i), v.getLength(i))
            out.append((float(x), float(y), float(yaw), float(v.getSpeed(i))))
        return out

    def move(self, vehicle_id: str, x_m: float, y_m: float, yaw_rad: float, length_m: float) -> None:
        """Place a vehicle's centre at (x, y) heading ``yaw_rad`` exactly; SUMO shows it there after the next step."""
        x, y, angle = frames.pose_to_sumo_scalar(x_m, y_m, yaw_rad, length_m)
        self._conn.vehicle.moveToXY(vehicle_id, "", -1, x, y, angle, KEEP_ROUTE_ANY_POSITION)

    # --- the ego's surroundings -----------------------------------------------------------------
    def subscribe_surroundings(self, ego_id: str, radius_m: float) -> None:
        """Subscribe to position, angle, length, width, speed and lateral speed of every vehicle within
        ``radius_m`` of the ego.

        SUMO measures the radius from the ego's front bumper to the others' front
        bumpers, so callers pass the lidar range plus a margin of vehicle lengths.
        """
        tc = self._conn.constants
        self._conn.vehicle.subscribeContext(ego_id, tc.CMD_GET_VEHICLE_VARIABLE, float(radius_m),
                                            [tc.VAR_POSITION, tc.VAR_ANGLE, tc.VAR_LENGTH, tc.VAR_WIDTH,
                                             tc.VAR_SPEED, tc.VAR_SPEED_LAT])
        # the ego's own pose, separately: SUMO leaves an ego that is off every lane out of its context results
        self._conn.vehicle.subscribe(ego_id, [tc.VAR_POSITION, tc.VAR_ANGLE, tc.VAR_LENGTH])

    def read_surroundings(self, ego_id: str) -> tuple[Boxes, tuple[float, float, float] | None]:
        """``surroundings`` without the ids: (boxes, the ego's pose or None)."""
        found = self.surroundings(ego_id)
        return found.boxes, found.ego_pose

    def surroundings(self, ego_id: str) -> "Surroundings":
        """Boxes, ids, speeds and lateral speeds of every subscribed vehicle but the ego, and the ego's own
        pose as SUMO sees it.

        Poses are in the controller's convention (box centre, yaw in radians); the
        ego's pose is (x_m, y_m, yaw_rad), or None if SUMO does not report it.
        The others keep the subscription's order. All rows, the ego's last, are
        converted in one compiled call (``frames.sumo_rows_to_boxes``).
        """
        tc = self._conn.constants
        pos, ang, length, width = tc.VAR_POSITION, tc.VAR_ANGLE, tc.VAR_LENGTH, tc.VAR_WIDTH
        result = self._conn.vehicle.getContextSubscriptionResults(ego_id)
        items = [(vid, v) for vid, v in result.items() if vid != ego_id]
        ids = [vid for vid, _ in items]
        speed, lat = tc.VAR_SPEED, tc.VAR_SPEED_LAT
        rows = [(*v[pos], v[ang], v[length], v[width], v[speed], v[lat]) for _, v in items]
        n = len(rows)
        ego = self._conn.vehicle.getSubscriptionResults(ego_id)
        if ego:
            rows.append((*ego[pos], ego[ang], ego[length], 0.0, 0.0, 0.0))
        if not rows:
            return Surroundings(Boxes.empty(), (), None)
        table = np.array(rows, dtype=float)
        data = frames.sumo_rows_to_boxes(table)  # reads the first five columns
        boxes = Boxes(data[0, :n], data[1, :n], data[2, :n], data[3, :n], data[4, :n])
        ego_pose = (float(data[0, n]), float(data[1, n]), float(data[2, n])) if ego else None
        return Surroundings(boxes, tuple(ids), ego_pose, np.ascontiguousarray(table[:n, 5]),
                            np.ascontiguousarray(table[:n, 6]))

    # --- vehicles near a parked one (the warm-up's check) --------------------------------------
    def subscribe_nearby(self, vehicle_id: str, radius_m: float) -> None:
        """Subscribe to the position, edge and lane position of every vehicle within ``radius_m`` of
        ``vehicle_id`` (SUMO measures between front bumpers); read with ``nearby`` after each step."""
        tc = self._conn.constants
        self._conn.vehicle.subscribeContext(vehicle_id, tc.CMD_GET_VEHICLE_VARIABLE, float(radius_m),
                                            [tc.VAR_POSITION, tc.VAR_ROAD_ID, tc.VAR_LANEPOSITION])

    def nearby(self, vehicle_id: str) -> tuple[Nearby, ...]:
        """The vehicles of ``vehicle_id``'s ``subscribe_nearby`` subscription, itself left out, sorted by id."""
        tc = self._conn.constants
        found = self._conn.vehicle.getContextSubscriptionResults(vehicle_id)
        out = []
        for i in sorted(found):
            if i != vehicle_id:
                x, y = found[i][tc.VAR_POSITION]
                out.append(Nearby(i, float(x), float(y), found[i][tc.VAR_ROAD_ID],
                                  float(found[i][tc.VAR_LANEPOSITION])))
        return tuple(out)

    def unsubscribe_nearby(self, vehicle_id: str, radius_m: float) -> None:
        """End ``subscribe_nearby``'s subscription."""
        self._conn.vehicle.unsubscribeContext(vehicle_id, self._conn.constants.CMD_GET_VEHICLE_VARIABLE,
                                              float(radius_m))

    def in_collision(self, vehicle_id: str) -> bool:
        """Whether SUMO reported a collision involving ``vehicle_id`` in the last step."""
        return any(vehicle_id in (c.collider, c.victim) for c in self._conn.simulation.getCollisions())
