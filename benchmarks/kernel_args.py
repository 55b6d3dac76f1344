"""What a compiled call costs by how its arguments are passed, and the step's pieces (issue 22, "One field kernel").

    PYTHONPATH=$PWD python benchmarks/kernel_args.py [--calls 100000]

1. numba's per-call cost for the same trivial kernel taking the step's arguments (31 of them: the pose,
   five box arrays, the target, the lidar's and the field's constants) passed
   * flat (31 positional arguments, as ``_sense_and_plan`` took them at 1be209d);
   * as four NamedTuples (boxes, ego, sensor, field) and three floats;
   * as the same four tuples, plain;
   * NamedTuples through ``jit.fixed_types`` (the compiled entry point, no type dispatch).
2. The step's calls on a paper-like scene (three boxes around the ego, 720 beams, 1201 headings):
   ``Perception.step``, the sensor's call, a built-in's attractive kernel, the plan (no road boundaries: its
   argument is None and the piece is compiled away), and the plan with the boundary piece given no edges,
   zeroing its array and adding it every step.

CPU time (``time.process_time``) per call, best of seven repeats; one JSON line per measurement on stdout.
"""

from __future__ import annotations

import argparse
import json
import time
from typing import NamedTuple

import numba
import numpy as np

from odgpf_sumo.config import AttractiveKind, Config
from odgpf_sumo.core import jit
from odgpf_sumo.core.boundaries import BoundaryArgs, boundary_into
from odgpf_sumo.core.geometry import Boxes
from odgpf_sumo.core.perception import Perception
from odgpf_sumo.core.potential import field_kernel
from odgpf_sumo.core.sections import CoreSections

_njit = numba.njit(cache=False, **jit._OPTIONS)


class _Boxes(NamedTuple):
    x: np.ndarray
    y: np.ndarray
    yaw: np.ndarray
    length: np.ndarray
    width: np.ndarray


class _Ego(NamedTuple):
    half_length: float
    half_width: float


class _Sensor(NamedTuple):
    angles_deg: np.ndarray
    angles_rad: np.ndarray
    two_turns: np.ndarray
    range_m: float
    resolution: float
    gap: float
    full_circle: bool


class _Field(NamedTuple):
    code: int
    theta: np.ndarray
    step: float
    g1: float
    g2: float
    g3: float
    g4: float
    g5: float
    margin: float
    nearest_local: bool
    tie_left: bool


@_njit
def _flat(x, y, yaw, bx, by, byaw, blen, bwid, ox, oy, target, hl, hw, a1, a2, a3, r, res, gap, fc,
          code, theta, step, g1, g2, g3, g4, g5, margin, nl, tl):
    return bx[0] + theta[0]


@_njit
def _grouped(x, y, yaw, boxes, target, ego, sensor, field):
    return boxes[0][0] + field[1][0]


def _best_ns(f, calls: int) -> float:
    f()
    best = float("inf")
    for _ in range(7):
        t0 = time.process_time()
        for _ in range(calls):
            f()
        best = min(best, (time.process_time() - t0) / calls * 1e9)
    return best


def _emit(kind: str, name: str, ns: float) -> None:
    print(json.dumps({"kind": kind, "name": name, "ns_per_call": round(ns, 1)}), flush=True)


def argument_forms(calls: int) -> None:
    z, theta, beams = np.zeros(5), np.zeros(1201), np.zeros(720)
    boxes, ego = _Boxes(z, z, z, z, z), _Ego(1.0, 1.0)
    sensor = _Sensor(beams, beams, beams, 70.0, 0.5, 1.0, True)
    field = _Field(0, theta, 0.1, 1, 1, 1, 1, 1, 1, True, True)
    flat = tuple(ego) + tuple(sensor) + tuple(field)
    plain = tuple(boxes), tuple(ego), tuple(sensor), tuple(field)
    entry = jit.fixed_types(_grouped, 0.0, 0.0, 0.0, boxes, 0.0, ego, sensor, field)
    _emit("arguments", "flat_31", _best_ns(lambda: _flat(0.0, 0.0, 0.0, z, z, z, z, z, 0.0, 0.0, 0.0, *flat), calls))
    _emit("arguments", "named_tuples_4", _best_ns(lambda: _grouped(0.0, 0.0, 0.0, boxes, 0.0, ego, sensor, field),
                                                  calls))
    _emit("arguments", "plain_tuples_4", _best_ns(lambda: _grouped(0.0, 0.0, 0.0, plain[0], 0.0, *plain[1:]), calls))
    _emit("arguments", "named_tuples_4_fixed_types", _best_ns(
        lambda: entry(0.0, 0.0, 0.0, boxes, 0.0, ego, sensor, field), calls))


@_njit
def _plan_always_zeroed(x, y, yaw, speed, target_deg, att, k, detections, field, bound, predicted, work):
    """``perception._plan`` with the boundary piece always there: the extra array zeroed and the piece called
    every step (with no edges it adds nothing)."""
    extra, rep, total = work[0], work[1], work[2]
    extra[:] = 0.0
    boundary_into(bound, x, y, yaw, speed, extra)
    return field_kernel(att, target_deg, detections[0, :k], detections[1, :k], detections[2, :k], extra, field,
                        rep, total)[0]


def step_pieces(calls: int) -> None:
    others = Boxes.of(np.array([20.0, 35.0, -10.0]), np.array([0.5, 3.5, -3.2]), np.array([0.0, 0.1, 0.0]),
                      np.array([4.79, 4.5, 4.5]), np.array([2.16, 1.8, 1.8]))
    for kind in AttractiveKind:
        p = Perception.of(kind, CoreSections.of(Config()))
        _emit("step", f"Perception.step_{kind.value}", _best_ns(lambda: p.step(0.1, 0.2, 0.01, others, 3.0), calls))
    p = Perception.of(AttractiveKind.LINEAR, CoreSections.of(Config()))
    gap, k = p.sensor.sense(0.1, 0.2, 0.01, others)
    into, theta, args, att = p._attractive
    _emit("step", "sensor.sense", _best_ns(lambda: p.sensor.sense(0.1, 0.2, 0.01, others), calls))
    _emit("step", "attractive_linear", _best_ns(lambda: into(theta, 3.0, *args), calls))
    _emit("step", "plan_no_boundary_none", _best_ns(lambda: p._plan(0.1, 0.2, 0.01, 5.0, 3.0, att, k, *p._buffers),
                                                      calls))
    detections, field, _, predicted, work = p._buffers
    empty = (detections, field, BoundaryArgs.none(), predicted, work)  # no edges: the piece runs and adds nothing
    zeroed = jit.fixed_types(_plan_always_zeroed, 0.1, 0.2, 0.01, 5.0, 3.0, att, k, *empty)
    _emit("step", "plan_always_zeroed", _best_ns(lambda: zeroed(0.1, 0.2, 0.01, 5.0, 3.0, att, k, *empty), calls))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--calls", type=int, default=100_000)
    parser.add_argument("--smoke", action="store_true", help="100 calls each: checks that it runs")
    args = parser.parse_args()
    if args.smoke:
        args.calls = 100
    argument_forms(args.calls)
    step_pieces(max(1, args.calls // 5))


if __name__ == "__main__":
    main()
