"""The one step loop: the ego driven through a ``core.world.World`` (SUMO's or the kinematic one), step by step.

Every run goes through ``Rollout``: the SUMO episode (sim/episode.py ``run_episode``), the placement's dry run
(sim/manoeuvre.py) and the pure-core run (sim/core_run.py). Each step ``k`` it senses (``World.observe``),
plans (the driver's ``plan``), records a row of metrics.TIMESERIES_COLUMNS, decides whether the run ends
(metrics.run_ends: a collision, the goal line, standing still, the last step), and then, if it goes on,
integrates the ego under a command (``core.bicycle.step``) and advances the world to ``t = (k + 1) dt``.

It can be stepped from outside (a Gymnasium environment, issue 20)::

    rollout = Rollout(world, driver, course, config)   # or sim.driver.prepare_run(...).rollout
    view = rollout.reset()                # step 0 sensed, planned and recorded; no command yet
    while not rollout.done:
        view = rollout.step()             # None: the run's own driver decides, exactly as run_scenario does
        # rollout.step(Command(steer_rad, accel_mps2)) overrides the driver for this step
    result = rollout.finish()             # EpisodeResult (here; sim.episode re-exports it), as run_episode returns

``rollout.run()`` does all of that. Stepping with ``step(rollout.driver_command())`` gives the trajectory of
``step()``: the driver's command is computed at most once per step and kept (its timing and speed law hold
state). ``observation()`` builds the step's ``core.control.Observation`` only when asked, so an ODG-PF run
builds none.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import Any, Generator, NamedTuple

import numpy as np

from odgpf_sumo.config import Config
from odgpf_sumo.core.bicycle import BicycleState, Command, slip_angle_rad, step
from odgpf_sumo.core.boundaries import CarriagewayEdges
from odgpf_sumo.core.control import ControllerDriver, Observation
from odgpf_sumo.core.drive import Driver, Plan
from odgpf_sumo.core.encounters import ROLE_OBSTACLE, Role, contact_side, encounter_kernel, role_codes
from odgpf_sumo.core.geometry import Boxes
from odgpf_sumo.core.lidar import Detections
from odgpf_sumo.core.path import StraightPath
from odgpf_sumo.core.potential import Field
from odgpf_sumo.core.road_area import RoadArea, road_check
from odgpf_sumo.core.ttc import ttc_kernel
from odgpf_sumo.core.world import World
from odgpf_sumo.sim.collision import classify_run
from odgpf_sumo.sim.metrics import (
    TIMESERIES_COLUMNS,
    Contact,
    EndReason,
    Recorder,
    RunOutcome,
    StillTimer,
    Summary,
    run_ends,
    summarize,
    timeseries_row,
)
from odgpf_sumo.sim.trajectories import Trajectories


@dataclass(frozen=True)
class EpisodeResult:
    """Everything one run produced."""

    function: str
    summary: Summary
    timeseries: np.ndarray
    """Rows of metrics.TIMESERIES_COLUMNS."""
    initial_field: Field | None
    """The total field at t = 0; None for a user controller (core.control: it has no field)."""
    initial_obstacles: Detections
    obstacle_boxes: Boxes
    """Every other vehicle's box at t = 0."""
    mean_vehicles_in_network: float = math.nan
    """Vehicles in SUMO's network, ego and obstacle included, averaged over the run's steps [-]."""
    trajectories: Trajectories | None = None
    """Every vehicle's trajectory (trajectories.csv), or None when not asked for."""


class Course(NamedTuple):
    """Where a run drives: its path, its road and who the scenario's obstacles are."""

    path: StraightPath
    road_area: RoadArea | None = None
    """The road for the per-step road checks (None: not checked, the columns read 0)."""
    lane_width_m: float = math.inf
    """The goal counts as reached only within this of the path [m]."""
    obstacle_ids: frozenset[str] = frozenset()
    """The scenario's obstacles' ids: every other vehicle is traffic."""


def course_of(placement) -> Course:
    """Where a placed scenario's run drives (``sim.scenario.Placement``'s path, road, lane width and obstacles)."""
    return Course(placement.path, placement.road_area, placement.lane_width_m, frozenset(placement.obstacle_ids))


class StepView(NamedTuple):
    """One step of a rollout, after sensing, planning and recording (before its command)."""

    k: int
    t_s: float
    state: BicycleState
    """The ego at ``t_s``."""
    plan: Plan
    """The driver's plan (gap, clusters, chosen heading, target) for this state."""
    row: tuple
    """This step's row of metrics.TIMESERIES_COLUMNS."""
    done: bool
    """Whether the run ended at this step (no further ``step``)."""
    end_reason: EndReason | None
    """Why it ended (None while it goes on)."""


class Rollout:
    """One run of ``driver`` (``core.control.driver_for``'s) through ``world`` on ``course``.

    ``reset()`` senses, plans and records step 0 and returns its ``StepView``; each ``step(command=None)``
    moves the ego one step (under ``command``, a ``core.bicycle.Command``, or the driver's own when None) and
    the world to the next step's time, then senses, plans and records that step. ``done`` / ``end_reason``
    say whether and why it ended; ``finish()`` gives the ``EpisodeResult``. ``trajectories``: build every
    vehicle's trajectory in ``finish`` (where the world logs them).

    After ``reset`` and each ``step`` these hold the current step: ``k``, ``t_s``, ``state`` (the ego,
    ``core.bicycle.BicycleState``), ``plan`` (``core.drive.Plan``), ``seen`` (what ``World.observe`` returned:
    the others' boxes, ids, speeds; plain numpy, no SUMO objects), ``row`` (its TIMESERIES_COLUMNS row),
    ``rec`` (the ``metrics.Recorder`` of every row so far), ``done``, ``end_reason``."""

    k: int
    t_s: float
    state: BicycleState
    plan: Plan
    seen: Any
    row: tuple[Any, ...]
    rec: Recorder
    done: bool
    end_reason: EndReason | None
    _command: Command | None
    _steps: Generator[None, Command, None]
    _tally: tuple[int, float, float, int, Role | None, bool, bool, bool, bool]
    _initial_obstacles: Detections
    _initial_field: Field
    _initial_boxes: Boxes
    _observed_edges: CarriagewayEdges | None

    def __init__(self, world: World, driver: Driver | ControllerDriver, course: Course, config: Config,
                 trajectories: bool = True, start: BicycleState | None = None) -> None:
        self.world, self.driver, self.course, self.config = world, driver, course, config
        self.start = start
        """The ego's start (None: the path's start at the scenario's speed)."""
        self._trajectories = trajectories
        veh, scen, dt = config.vehicle, config.scenario, config.simulation.step_length_s
        self._veh, self._dt = veh, dt
        self.max_steps = int(math.ceil(scen.max_time_s / dt)) + 1
        self._goal_line_m = course.path.length_m - scen.goal_tolerance_m
        self._started = False
        self.done, self.end_reason = False, None
        self._contact: Contact | None = None

    # -- the steppable API ---------------------------------------------------------------------------------
    def reset(self, state: BicycleState | None = None) -> StepView:
        """Start the run with the ego at ``state`` (default: ``start``, else the path's start at the scenario's
        speed): step 0 sensed, planned and recorded, no command yet. Once per rollout (a new run: a new one)."""
        if self._started:
            raise RuntimeError("a Rollout runs once; make a new one")
        self._started = True
        path = self.course.path
        state = state or self.start
        state = state or BicycleState(path.x0_m, path.y0_m, path.heading_rad, self.config.scenario.speed_mps)
        self.rec = Recorder(self.max_steps)
        if self.world.view is not None:
            self.world.view.begin(self.driver.name)
        self._steps = self._loop(state)
        self._advance(None)
        return self._view()

    def step(self, command: Command | None = None) -> StepView:
        """Move the ego one step under ``command`` (None: the driver's, as ``driver_command``) through
        ``core.bicycle.step`` (the vehicle's steering-rate, steering and acceleration limits; speed never
        negative), the world to the next step's time ``round((k + 1) dt, 9)``; sense, plan and record that step.

        With an overriding ``command`` the driver's own is not computed unless ``driver_command`` was called
        for this step, so its stateful parts (the timing's integral and steering lag, the speed law's last command)
        advance only on the steps where it commands or is asked. RuntimeError before ``reset`` or once done."""
        if self.done or not self._started:
            raise RuntimeError("step() before reset() or after the run ended")
        self._advance(self.driver_command() if command is None else command)
        return self._view()

    def driver_command(self) -> Command:
        """What the run's own driver commands now (the ODG-PF policy, or the user controller's): computed once
        per step and kept, so asking again, or stepping with it, does not advance its state twice."""
        if self._command is None:
            self._command = self.driver.command(self.state, self.plan.chosen_deg)
        return self._command

    def observation(self) -> Observation:
        """This step's ``core.control.Observation`` (plain data; the lidar is scanned again for its ranges)."""
        state, seen, path = self.state, self.seen, self.course.path
        lidar = self.driver.perception.lidar
        ranges = lidar.ranges(state.x_m, state.y_m, state.yaw_rad, seen.boxes)
        return Observation(self.k, self.t_s, state, path, self.plan.target_deg, seen.boxes, ranges, lidar.angles_deg,
                           lidar.obstacles(ranges), self.plan.min_gap_m, self._edges(), seen.velocities_xy)

    def run(self, state: BicycleState | None = None) -> EpisodeResult:
        """The whole run under the driver (``reset``, ``step()`` until done, ``finish``)."""
        self.reset(state)
        advance, driver = self._advance, self.driver
        while not self.done:  # step() without its checks and its StepView: the same calls
            advance(driver.command(self.state, self.plan.chosen_deg))
        return self.finish()

    def finish(self) -> EpisodeResult:
        """The run's result (``reset`` and the steps done, normally to the end); the view (GUI) ends."""
        if self.world.view is not None:
            self.world.view.end()
        rec, cfg, driver = self.rec, self.config, self.driver
        (vehicle_count, gap_obstacle, gap_traffic, in_range_steps, min_ttc_role, collided, sumo_collided, at_goal,
         stopped) = self._tally
        # the run ends at the goal line, but it reached the goal only near the path (within one lane width)
        reached = at_goal and abs(rec.column("path_offset_m")[-1]) <= self.course.lane_width_m
        initial_field = self._initial_field if isinstance(driver, Driver) else None  # a user controller: none
        initial_min = initial_field.global_min_deg if initial_field is not None else math.nan
        time_to_goal = self.t_s if reached else math.nan
        outcome = RunOutcome(reached, collided, sumo_collided, time_to_goal, initial_min, self._dt, gap_obstacle,
                             gap_traffic, in_range_steps, self._contact, at_goal, stopped, min_ttc_role,
                             cfg.metrics.ttc_threshold_s)
        summary = summarize(driver.name, rec, outcome, self._veh.max_lat_acc_mps2)
        series = rec.array().copy()
        log = getattr(self.world, "log", None)
        paths = (log.build(series, TIMESERIES_COLUMNS, self.course.path, self._veh, cfg.lidar)
                 if self._trajectories and log is not None else None)
        return EpisodeResult(driver.name, summary, series, initial_field, self._initial_obstacles,
                             self._initial_boxes, vehicle_count / len(rec), paths)

    # -- the loop ------------------------------------------------------------------------------------------
    def _advance(self, command: Command | None) -> None:
        """The loop on to its next step under ``command`` (None: the first step). The generator returns when the
        run ends, and is dropped then: its frame holds the rollout, a cycle that would keep every step's
        frames and boxes alive until the garbage collector came by."""
        try:
            if command is None:
                next(self._steps)  # a generator starts at next(), as at send(None)
            else:
                self._steps.send(command)
        except StopIteration:
            del self._steps

    def _view(self) -> StepView:
        return StepView(self.k, self.t_s, self.state, self.plan, self.row, self.done, self.end_reason)

    def _loop(self, state: BicycleState) -> Generator[None, Command, None]:
        """The steps, from ``state``: each senses, plans, records and decides the end, then (unless it ended)
        yields for the step's command, integrates the ego and advances the world. A generator, so that its
        tallies stay locals (the cost of a step is the loop's, not an object's attributes)."""
        world, driver, course, cfg, rec = self.world, self.driver, self.course, self.config, self.rec
        path, obstacle_ids, veh, dt, max_steps = course.path, course.obstacle_ids, self._veh, self._dt, self.max_steps
        perception = driver.perception
        lidar = perception.lidar
        half_length, half_width = 0.5 * veh.length_m, 0.5 * veh.width_m
        range_m, horizon_s = float(cfg.lidar.range_m), cfg.metrics.ttc_horizon_s
        reading = cfg.metrics.lateral_acceleration
        area = course.road_area
        road_arrays = (area.segments, area.joints, area.junction_xy, area.junction_start) if area else None
        on_road = (0.0, False, False)  # (off_road_m, on_forbidden_lane, wrong_way) where no road is known
        goal_line_m = self._goal_line_m
        still = StillTimer(cfg.scenario.stopped_end_s, dt)
        collided = sumo_collided = at_goal = stopped = False
        vehicle_count = in_range_steps = 0
        gap_obstacle = gap_traffic = min_ttc = math.inf
        min_ttc_role = None
        last_ids, roles = None, np.zeros(0, dtype=np.int64)
        view = world.view
        for k in range(max_steps):
            t = round(k * dt, 9)  # no 3.5500000000000003 in the CSV
            vehicle_count += world.vehicle_count()
            seen = world.observe()
            others, ids, ego_pose = seen.boxes, seen.ids, seen.ego_pose
            plan = driver.plan(k, state, path, others, seen.velocities_xy)
            min_gap, n_obstacles, chosen, target = plan
            if k == 0:
                _, self._initial_obstacles, self._initial_field = perception.detailed(
                    state.x_m, state.y_m, state.yaw_rad, others, target, seen.velocities_xy)
                self._initial_boxes = others
            if view is not None:
                view.show(lidar.origin(state.x_m, state.y_m, state.yaw_rad), state.yaw_rad + math.radians(chosen),
                          lidar.returns_xy(state.x_m, state.y_m, state.yaw_rad, others))
            if ids != last_ids:  # the same vehicles as the step before (the usual case): the same roles
                roles = role_codes(ids, obstacle_ids)
                last_ids = ids
            nearest, ttc = -1, math.inf
            beta = slip_angle_rad(state.steer_rad, veh)  # Eq. 2: the TTC's ego velocity and the recorded slip
            if ids:  # core.encounters.encounters, without its wrapper (one compiled call per step)
                ox, oy = lidar.origin(state.x_m, state.y_m, state.yaw_rad)
                g_obs, g_tr, nearest, in_range = encounter_kernel(
                    state.x_m, state.y_m, state.yaw_rad, half_length, half_width, others.x_m, others.y_m,
                    others.yaw_rad, others.length_m, others.width_m, roles, ox, oy, range_m)
                gap_obstacle, gap_traffic = min(gap_obstacle, g_obs), min(gap_traffic, g_tr)
                in_range_steps += bool(in_range)
                # every other vehicle, each holding its velocity and heading (core.ttc); the ego's velocity is
                # its centre's: the speed along the heading plus the slip angle
                ttc, holder = ttc_kernel(
                    state.x_m, state.y_m, state.yaw_rad, half_length, half_width, state.speed_mps * math.cos(beta),
                    state.speed_mps * math.sin(beta), others.x_m, others.y_m, others.yaw_rad, others.length_m,
                    others.width_m, seen.speed_mps, seen.lateral_speed_mps, horizon_s)
                if ttc < min_ttc:
                    min_ttc, min_ttc_role = ttc, Role.OBSTACLE if roles[holder] == ROLE_OBSTACLE else Role.TRAFFIC
            # core.road_area.RoadArea.check, without its wrapper
            road = (road_check(*road_arrays, state.x_m, state.y_m, state.yaw_rad, half_length, half_width)
                    if road_arrays else on_road)
            sumo_collided |= world.ego_collided()
            # our exact outline check decides; SUMO's lane-based check ignores lateral position and reports
            # rear-end "collisions" between side-by-side cars (kept as sumo_reported_collision)
            collided |= min_gap <= 0.0
            sumo_error = math.hypot(ego_pose[0] - state.x_m, ego_pose[1] - state.y_m) if ego_pose else math.nan
            row, s = timeseries_row(t, state, path, chosen, min_gap, n_obstacles, sumo_error, road, ttc, beta, reading)
            rec.append(row)
            stopped = still.update(state.speed_mps)
            ends, at_goal = run_ends(collided, s, goal_line_m, k, max_steps, stopped)
            self.k, self.t_s, self.state, self.seen, self.plan, self.row, self._command = (
                k, t, state, seen, plan, row, None)
            self._tally = (vehicle_count, gap_obstacle, gap_traffic, in_range_steps, min_ttc_role, collided,
                           sumo_collided, at_goal, stopped)
            if ends:
                if collided:
                    self._contact = self._touch(others, ids, roles, nearest)
                self.done, self.end_reason = True, self._reason()
                return
            command = yield
            state = step(state, command, veh, dt)
            world.advance(state, round((k + 1) * dt, 9))

    def _reason(self) -> EndReason:
        _, _, _, _, _, collided, _, at_goal, stopped = self._tally
        reached = at_goal and abs(self.rec.column("path_offset_m")[-1]) <= self.course.lane_width_m
        return RunOutcome(reached, collided, False, math.nan, math.nan, crossed_goal=at_goal,
                          stopped=stopped).end_reason

    def _touch(self, others: Boxes, ids, roles, nearest: int) -> Contact | None:
        """Who the ego touched (the box with the smallest gap), with which part of its outline and, where the
        world logs the others' last second, what kind of collision it was."""
        if nearest < 0:
            return None
        state = self.state
        ego = Boxes.of(state.x_m, state.y_m, state.yaw_rad, self._veh.length_m, self._veh.width_m)
        role = Role.OBSTACLE if roles[nearest] == ROLE_OBSTACLE else Role.TRAFFIC
        contact = Contact(ids[nearest], role, contact_side(ego, others.select(np.arange(len(others)) == nearest)))
        frames = self.world.frames
        if frames is None:
            return contact
        return replace(contact, collision=classify_run(
            frames, self.rec.array(), TIMESERIES_COLUMNS, contact.vehicle_id, contact.role, self.course.path,
            self._veh, self.course.road_area, self.course.lane_width_m, self._dt))

    def _edges(self) -> CarriagewayEdges | None:
        """The carriageway's edges for an Observation, as a user controller gets them (``driver_for``)."""
        if isinstance(self.driver, ControllerDriver):
            return self.driver.edges
        if not hasattr(self, "_observed_edges"):
            area, path, cfg = self.course.road_area, self.course.path, self.config
            reach = cfg.vehicle.length_m + cfg.controller.lookahead_m
            self._observed_edges = CarriagewayEdges.along(area, path, reach, reach) if area is not None else None
        return self._observed_edges
