"""A placed scenario's run with the configuration sections it reads: the ``RunContext`` whose methods clear the
ego's start, count the traffic ahead of it and warm up a seed's traffic (sim/traffic.py holds the demand and the
constants; its docstring and docs/batch.md describe the warm-up)."""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import Literal, overload

from odgpf_sumo.config import Config, LidarConfig, ScenarioConfig, SimulationConfig, TrafficConfig, VehicleConfig
from odgpf_sumo.config.obstacles import Direction
from odgpf_sumo.core.geometry import Boxes
from odgpf_sumo.sim.obstacles import add_obstacles, clear_late_edges, make_room
from odgpf_sumo.sim.rollout import Course, course_of
from odgpf_sumo.sim.scenario import Placement
from odgpf_sumo.sim.traffic import MS, NEARBY_MARGIN_M, START_CLEARANCE_M, START_HORIZON_S
from odgpf_sumo.sumo.simulation import OBSTACLE_ID, Nearby, Simulation


@dataclass(frozen=True)
class RunContext:
    """The placement and the sections of the configuration that its runs read."""

    placement: Placement
    vehicle: VehicleConfig
    scenario: ScenarioConfig
    lidar: LidarConfig
    traffic: TrafficConfig
    simulation: SimulationConfig

    @classmethod
    def of(cls, placement: Placement, config: Config) -> RunContext:
        return cls(placement, config.vehicle, config.scenario, config.lidar, config.traffic, config.simulation)

    @property
    def course(self) -> Course:
        """Where its runs drive (sim.rollout.Course)."""
        return course_of(self.placement)

    def start_zone(self) -> Boxes:
        """The ego's start box, lengthened by traffic.clear_behind_m and clear_ahead_m along the path."""
        path, veh, tr = self.placement.path, self.vehicle, self.traffic
        shift = 0.5 * (tr.clear_ahead_m - tr.clear_behind_m)
        return Boxes.of(path.x0_m + shift * math.cos(path.heading_rad), path.y0_m + shift * math.sin(path.heading_rad),
                        path.heading_rad, veh.length_m + tr.clear_ahead_m + tr.clear_behind_m, veh.width_m)

    def start_box(self) -> Boxes:
        """The ego's box at its start."""
        path, veh = self.placement.path, self.vehicle
        return Boxes.of(path.x0_m, path.y0_m, path.heading_rad, veh.length_m, veh.width_m)

    def clear_start(self, sim: Simulation) -> tuple[str, ...]:
        """Remove the traffic vehicles whose box overlaps the ego's start zone, then those whose outline is within
        START_CLEARANCE_M of its start box, then those that would come within START_CLEARANCE_M of it in its first
        START_HORIZON_S, the ego driving straight on at its speed and each of them holding its heading and speed
        (each in sorted id order); their ids."""
        keep = self.placement.obstacle_ids
        removed = sim.remove_overlapping(self.start_zone(), keep)
        box = self.start_box()
        removed += sim.remove_near(box, START_CLEARANCE_M, (*keep, *removed))
        return removed + sim.remove_passing(box, self.scenario.speed_mps, START_HORIZON_S,
                                            self.simulation.step_length_s, START_CLEARANCE_M, (*keep, *removed))

    def corridor_to_obstacle(self) -> Boxes | None:
        """The ego's lane of travel from the front of its start box to the rear of the first obstacle of its
        direction ahead, one ego width wide, along the path (None: no such obstacle, or nothing in between)."""
        path, veh = self.placement.path, self.vehicle
        ahead = [ob for ob in self.placement.obstacles if ob.config.direction is Direction.SAME
                 and ob.config.cut_in_at_s is None]
        if not ahead:
            return None
        first = min(ahead, key=lambda ob: ob.config.distance_m)
        start, end = 0.5 * veh.length_m, first.config.distance_m - 0.5 * first.length_m
        if end - start <= 0.0:
            return None
        mid = 0.5 * (start + end)
        c, s = math.cos(path.heading_rad), math.sin(path.heading_rad)
        return Boxes.of(path.x0_m + mid * c, path.y0_m + mid * s, path.heading_rad, end - start, veh.width_m)

    def traffic_ahead_at_start(self, sim: Simulation) -> int:
        """How many traffic vehicles stand in ``corridor_to_obstacle`` as the ego appears: each is met before the
        scenario's obstacle, so the run is not quite the scenario (e.g. a queue behind a parked car on a road where
        SUMO's drivers cannot pass it) [-]."""
        corridor = self.corridor_to_obstacle()
        return 0 if corridor is None else len(sim.overlapping(corridor, self.placement.obstacle_ids))

    def nearby_radius_m(self) -> float:
        """The warm-up's subscription radius around the obstacle OBSTACLE_ID (the scenario's first, where it
        waits during the warm-up): it holds the ego's stretch and lidar range around its start [m]."""
        path = self.placement.path
        x, y = self.placement.obstacles[0].x_m, self.placement.obstacles[0].y_m
        return math.hypot(x - path.x0_m, y - path.y0_m) + max(self.lidar.range_m, path.length_m) + NEARBY_MARGIN_M

    def traffic_near(self, vehicles: tuple[Nearby, ...]) -> bool:
        """Whether a traffic vehicle (not the obstacle) is on the ego's stretch, its front on the ego's edge
        between the rear of the ego's start box and the goal, or within lidar range of the ego's start
        (SUMO's position, the front bumper)."""
        path, start = self.placement.path, self.placement.ego_start_lane_pos_m
        first, last = start - 0.5 * self.vehicle.length_m, start + path.length_m
        range_m = self.lidar.range_m
        return any(v.vehicle_id not in self.placement.obstacle_ids and (
            (v.edge_id == self.placement.edge_id and first <= v.lane_pos_m <= last)
            or math.hypot(v.x_m - path.x0_m, v.y_m - path.y0_m) <= range_m) for v in vehicles)

    @overload
    def warm_up(self, sim: Simulation, args: list[str], begin_s: float, state_file: Path,
                fixed_only: Literal[False] = False) -> float: ...

    @overload
    def warm_up(self, sim: Simulation, args: list[str], begin_s: float, state_file: Path,
                fixed_only: bool) -> float | None: ...

    def warm_up(self, sim: Simulation, args: list[str], begin_s: float, state_file: Path,
                fixed_only: bool = False) -> float | None:
        """Start SUMO with ``args`` (beginning at ``begin_s``), park the obstacle, run the warm-up and save SUMO's
        state to ``state_file``; the warm-up's length [s]. ``fixed_only``: a warm-up that would go on after its
        fixed part (no traffic near yet) stops there and returns None, saving nothing (``args`` hold the
        demand's short trips, Demand.short_end_s: the caller warms up again on the whole demand).

        Traffic runs ``warmup_s``; with ``warmup_until_traffic`` it then goes on one step at a time while no
        traffic is near the ego (``traffic_near``), until ``warmup_max_s``. A warm-up whose traffic is near at
        ``warmup_s`` saves the same state as one of a fixed ``warmup_s``.
        """
        tr = self.traffic
        sim.reset(args)
        # parked where they start (a moving one starts with the run; an oncoming one is inserted then:
        # sim.obstacles.waits_in_warm_up)
        added = add_obstacles(sim, self.placement.obstacles, self.vehicle, warm_up=True)
        sim.step()
        if make_room(sim, self.placement.obstacles, added):
            sim.step()  # the traffic that stood where an obstacle goes is gone: it goes in now
        sim.check_inserted(added)
        if sim.time_s < begin_s + tr.warmup_s:
            sim.step(begin_s + tr.warmup_s)
        if tr.warmup_until_traffic:
            radius, last_s = self.nearby_radius_m(), begin_s + tr.warmup_max_s
            sim.subscribe_nearby(OBSTACLE_ID, radius)
            while sim.time_s < last_s - 0.5 / MS and not self.traffic_near(sim.nearby(OBSTACLE_ID)):
                if fixed_only:
                    sim.unsubscribe_nearby(OBSTACLE_ID, radius)
                    return None
                sim.step()
            sim.unsubscribe_nearby(OBSTACLE_ID, radius)
        clear_late_edges(sim, self.placement.obstacles)
        sim.save_state(state_file)
        return round(sim.time_s - begin_s, 3)
