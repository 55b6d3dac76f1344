"""A run of the placed scenario in the pure core, without SUMO: the calibration's simulator.

The episode's loop (sim/rollout.py) through the kinematic world (core.world.KinematicWorld) instead of SUMO's:
the parked obstacles are boxes at their placed poses (SUMO moves nothing else on an empty road), and every
step senses, plans, integrates and records exactly as the episode does: the same Perception, controller
(TimedController included), bicycle model, Recorder, end rule and road check (``placement.road_area``, so
``left_road`` is the episode's). Its timeseries' heading and lateral acceleration equal a SUMO run's to about
1e-9 (tests/sim/test_core_run.py); it takes about a fifth of the time, and needs no SUMO process, so the
calibration's workers are cheap. Only scenarios whose obstacles all stand still qualify (moving ones need
SUMO's lanes).
"""

from __future__ import annotations

import numpy as np

from odgpf_sumo.config import Config
from odgpf_sumo.core.boundaries import CarriagewayEdges
from odgpf_sumo.core.control import driver_for
from odgpf_sumo.core.sections import CoreSections
from odgpf_sumo.core.world import KinematicObstacle, KinematicWorld
from odgpf_sumo.sim.metrics import Summary
from odgpf_sumo.sim.rollout import Rollout, course_of
from odgpf_sumo.sim.scenario import Placement


def parked_world(placement: Placement) -> KinematicWorld:
    """The scenario's obstacles parked at their placed poses; ValueError for a moving one."""
    obs = placement.obstacles
    if any(ob.moving for ob in obs):
        raise ValueError("the pure-core run holds parked obstacles only; this scenario has moving ones")
    return KinematicWorld([KinematicObstacle(ob.vehicle_id, ob.x_m, ob.y_m, ob.yaw_rad, ob.length_m, ob.width_m)
                           for ob in obs])


def core_rollout(placement: Placement, function, config: Config) -> Rollout:
    """The ``Rollout`` of ``function`` on ``placement`` in the pure core (``parked_world``)."""
    area, path = placement.road_area, placement.path
    sections = CoreSections.of(config)
    driver = driver_for(function, sections, CarriagewayEdges.for_run(area, path, sections), area, path)
    return Rollout(parked_world(placement), driver, course_of(placement), config, trajectories=False)


def core_run(placement: Placement, function, config: Config) -> tuple[np.ndarray, Summary]:
    """(timeseries rows of metrics.TIMESERIES_COLUMNS, summary row) of ``function`` on ``placement``.

    ``sumo_position_error_m`` is NaN (there is no SUMO); the traffic columns are empty. ``ttc_s`` is the
    episode's, to obstacles that stand still. A collision names its obstacle and the ego's side that touched
    (``collision_with_id``, ``_role``, ``collision_kind``, as the episode's); its type is not classified (the
    kinematic world logs no trajectories).
    """
    result = core_rollout(placement, function, config).run()
    return result.timeseries, result.summary
