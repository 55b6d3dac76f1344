"""The readings of ``[field] predict_s`` on a small case in the pure core (docs/method.md, "Predicted positions").

The ego (the paper's, 5 m/s) drives along +x in its lane towards a car parked 25 m ahead; a car in the lane to its
left (3.2 m over) passes at SPEED_MPS from X0 m behind the ego, for X0 on a grid. For each function, each start
and each reading (none: the paper's field; swept; shifted) at predict_s = T, the episode is stepped in the pure
core (``core.control.driver_for``, the bicycle model, the passing car moved kinematically) until the ego passes
the parked car by 10 m, collides, or 15 s pass. One JSON line per reading and function: the collisions with the
passing car and with the parked one, and the mean of the smallest gap to the passing car.

    python benchmarks/studies/predict_readings.py [--predict-s 1.0] [--speed 12]
    python benchmarks/studies/predict_readings.py --smoke      # one function, three starts
"""

from __future__ import annotations

import argparse
import json
import math
from dataclasses import replace

import numpy as np

from odgpf_sumo.config import AttractiveKind, Config
from odgpf_sumo.core.bicycle import BicycleState
from odgpf_sumo.core.drive import Driver
from odgpf_sumo.core.geometry import Boxes, min_outline_gap
from odgpf_sumo.core.path import StraightPath
from odgpf_sumo.core.perception import Perception
from odgpf_sumo.core.prediction import PredictionTerm, Reading
from odgpf_sumo.core.sections import CoreSections

LANE_M = 3.2
"""square_crossroad's lane width [m]."""
PARKED_M = 25.0
"""The parked car's centre ahead of the ego's start [m]."""


def driver(kind: AttractiveKind, config: Config, reading: Reading | None, predict_s: float) -> Driver:
    perception = Perception.of(kind, CoreSections.of(config))
    if reading is not None:
        perception = replace(perception, prediction=PredictionTerm.of(perception.sensor, perception.field_args,
                                                                      predict_s, reading))
    return Driver(perception, CoreSections.of(config))


def episode(kind, config, reading, predict_s, x0_m, speed_mps) -> tuple[bool, bool, float]:
    """(collided with the passing car, with the parked one, the smallest gap to the passing car [m])."""
    veh, dt = config.vehicle, config.simulation.step_length_s
    path = StraightPath(0.0, 0.0, 0.0, 100.0)
    drive = driver(kind, config, reading, predict_s)
    state = BicycleState(0.0, 0.0, 0.0, config.scenario.speed_mps)
    vx, vy = np.array([0.0, speed_mps]), np.zeros(2)
    smallest = math.inf
    for k in range(int(15.0 / dt)):
        passing_x = x0_m + speed_mps * k * dt
        others = Boxes.of(np.array([PARKED_M, passing_x]), np.array([0.0, LANE_M]), 0.0, veh.length_m, veh.width_m)
        plan = drive.plan(k, state, path, others, lambda: (vx, vy))
        gap_passing = min_outline_gap(state.x_m, state.y_m, state.yaw_rad, veh.length_m, veh.width_m,
                                      others.select(np.array([False, True])))
        smallest = min(smallest, gap_passing)
        if plan.min_gap_m <= 0.0:
            return gap_passing <= 0.0, gap_passing > 0.0, smallest
        if state.x_m > PARKED_M + 10.0:
            break
        state = drive.act(state, plan.chosen_deg)
    return False, False, smallest


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--predict-s", type=float, default=1.0, help="T [s] (default 1)")
    p.add_argument("--speed", type=float, default=12.0, help="the passing car's speed [m/s] (default 12)")
    p.add_argument("--smoke", action="store_true", help="one function, three starts")
    args = p.parse_args()
    config = Config()
    kinds = [AttractiveKind.LINEAR] if args.smoke else list(AttractiveKind)
    starts = [-30.0, -15.0, 0.0] if args.smoke else [float(x) for x in np.arange(-40.0, 2.5, 2.5)]
    for reading in (None, Reading.SWEPT, Reading.SHIFTED):
        for kind in kinds:
            runs = [episode(kind, config, reading, args.predict_s, x0, args.speed) for x0 in starts]
            print(json.dumps({"reading": "none" if reading is None else reading.value, "function": kind.value,
                              "predict_s": args.predict_s if reading else 0.0, "passing_mps": args.speed,
                              "starts": len(starts), "hit_passing": sum(r[0] for r in runs),
                              "hit_parked": sum(r[1] for r in runs),
                              "mean_min_gap_passing_m": round(float(np.mean([r[2] for r in runs])), 3)}))


if __name__ == "__main__":
    main()
