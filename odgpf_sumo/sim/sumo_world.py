"""SUMO's world for the step loop (sim/rollout.py): the others are what SUMO moves, read from the ego's context
subscription; the ego is moved to the loop's pose with ``moveToXY`` and SUMO steps.

Each ``observe`` reads the subscription (``Simulation.surroundings``) and logs the step for trajectories.csv
and the collision classifier (``TrajectoryLog``); each ``advance`` moves the cut-ins (``CutIns``) to the next
step's time, puts the ego where the loop integrated it and steps SUMO. ``view`` is sumo-gui's view (None with
libsumo and headless TraCI); ``ego_collided`` is SUMO's own (lane-based) collision report.
"""

from __future__ import annotations

from odgpf_sumo.core.bicycle import BicycleState
from odgpf_sumo.sim.obstacles import CutIns
from odgpf_sumo.sim.trajectories import TrajectoryLog
from odgpf_sumo.sumo.simulation import EGO_ID, Simulation, Surroundings


class SumoWorld:
    """The placement's run in ``sim`` (after ``sim.episode.place_vehicles`` or ``place_ego``)."""

    def __init__(self, sim: Simulation, placement, vehicle) -> None:
        self.sim = sim
        self.log = TrajectoryLog(placement)
        self.frames = self.log.frames
        self._moving = self.log.moving_ids
        self._cut_ins = CutIns(placement.obstacles)
        self._length_m = vehicle.length_m
        self.view = sim.view

    def observe(self) -> Surroundings:
        sim = self.sim
        seen = sim.surroundings(EGO_ID)
        moving = self._moving
        self.log.add(seen.boxes, seen.ids, sim.poses(moving) if moving else None, seen.speed_mps,
                     seen.lateral_speed_mps)
        return seen

    def advance(self, ego: BicycleState, t_next_s: float) -> None:
        sim = self.sim
        if self._cut_ins:
            self._cut_ins.step(sim, t_next_s)
        sim.move(EGO_ID, ego.x_m, ego.y_m, ego.yaw_rad, self._length_m)
        sim.step()

    def vehicle_count(self) -> int:
        return self.sim.vehicle_count()

    def ego_collided(self) -> bool:
        return self.sim.in_collision(EGO_ID)
