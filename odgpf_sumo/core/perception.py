"""Each step's sensing and planning: the sensor's detections, the attractive values and the one field kernel.

The episode loop needs three numbers a step: the smallest outline gap (for the
collision check), the number of obstacles and the heading the field picks.
``Perception.step`` gets them from three calls, each with no Python objects
inside (at this size a step's cost is Python's, not the arithmetic's):

1. ``sensor.sense``: the sensor's one compiled call (``lidar.LidarSensor``: the
   outline gap, the scan and its clustering into obstacles);
2. the attractive values over the candidate headings: a built-in's small kernel
   (``potential.BUILTIN_ATTRACTIVE``) or a user's function in numpy
   (``core.functions``), the only place the two differ;
3. ``_plan``: the repulsive pieces (the road boundaries' term,
   ``boundaries.boundary_into``, compiled away without them; a new piece adds into
   the same ``extra`` array) and ``potential.field_kernel`` (the obstacles'
   term, the total and the choice).

A built-in's attractive kernel and the plan, whose argument types are fixed for
the run, skip numba's type dispatch (``jit.fixed_types``); the kernels take their
run's constants as named tuples (``lidar.LidarArgs``, ``potential.FieldArgs``, ``boundaries.BoundaryArgs``).
``Perception.detailed`` returns the full ``Detections`` and ``Field`` through the
modules' public functions, which run the same kernels; a test holds the two to
the same numbers.
"""

from __future__ import annotations

from dataclasses import dataclass, field as dc_field
from typing import Any, Callable, Protocol

import numpy as np

from odgpf_sumo.config import AttractiveKind
from odgpf_sumo.core import boundaries, minimum, potential, prediction
from odgpf_sumo.core.boundaries import BoundaryArgs, BoundaryTerm, CarriagewayEdges, boundary_into
from odgpf_sumo.core.functions import AttractiveFunction, as_function
from odgpf_sumo.core.geometry import Boxes
from odgpf_sumo.core.jit import composite, fixed_types
from odgpf_sumo.core.lidar import Detections, Lidar, LidarSensor
from odgpf_sumo.core.potential import (
    Field,
    FieldArgs,
    builtin,
    candidate_headings_deg,
    field_from_attractive,
    field_kernel,
)
from odgpf_sumo.core.prediction import PredictionTerm
from odgpf_sumo.core.sections import CoreSections
from odgpf_sumo.core.speed_law import Velocities


class Sensor(Protocol):
    """What the perception needs of a sensor (``lidar.LidarSensor`` is one)."""

    @property
    def range_m(self) -> float:
        """d_max [m] of Eq. 11: every detection's distance is below it."""

    @property
    def detections(self) -> np.ndarray:
        """(3, capacity) rows of distances d_k [m], sweeps phi_k [deg], centres theta_k [deg], relative to the
        heading: a C-contiguous float64 array whose rows' first k places ``sense`` fills each step; the sensor's
        own, fixed for the run."""

    @property
    def ranges(self) -> np.ndarray:
        """Every beam's range [m] of the last ``sense`` (the speed laws' free distance reads it)."""

    @property
    def lidar(self) -> Lidar:
        """The beams (their angles and origin: the speed laws, the drawings and the time series read them)."""

    def sense(self, x_m: float, y_m: float, yaw_rad: float, others: Boxes) -> tuple[float, int]:
        """(smallest outline gap [m], number of detections k), one compiled call, the detections into the first k
        places of the rows of ``detections``."""

    def scan(self, x_m: float, y_m: float, yaw_rad: float, others: Boxes) -> tuple[float, Detections]:
        """``sense``'s numbers through the public functions."""


Sense = Callable[[float, float, float, Boxes], tuple[float, int]]
"""A sensor's ``sense``."""

Step = Callable[..., tuple[float, int, float]]
"""``Perception.step``'s body: (x, y, yaw, others, target_deg[, velocities[, speed_mps]]) to (smallest gap [m],
number of obstacles, chosen heading [deg])."""


@composite(boundaries, minimum, potential, prediction)
def _plan(x: float, y: float, yaw: float, speed: float, target_deg: float, att: np.ndarray, k: int,
          detections: np.ndarray, field: FieldArgs, bound: BoundaryArgs | None, predicted: np.ndarray | None,
          work: np.ndarray) -> float:
    """The heading the field picks [deg] for the ego at (x, y, yaw) and ``speed`` [m/s] with the attractive values
    ``att`` and the first ``k`` detections (rows of ``detections``): the repulsive pieces beyond the obstacles
    into ``extra`` (zeroed first; the road boundaries', ``bound``: ``BoundaryArgs`` or None for none, D_b at
    ``speed``; the predicted positions', ``predicted``: ``PredictionTerm.values``, filled this step, or None),
    then ``potential.field_kernel``. ``work``: the perception's (3, n) buffer, rows ``extra``, the repulsive and
    the total field."""
    extra, rep, total = work[0], work[1], work[2]
    # each piece compiled away where its argument is None: without any, ``extra`` stays the zeros it was made
    if bound is not None:
        extra[:] = 0.0
        boundary_into(bound, x, y, yaw, speed, extra)
        if predicted is not None:
            extra += predicted
    elif predicted is not None:
        extra[:] = predicted
    return field_kernel(att, target_deg, detections[0, :k], detections[1, :k], detections[2, :k], extra, field,
                        rep, total)[0]


@dataclass(frozen=True)
class Perception:
    """The ego's sensing and planning for one attractive function, set up once per run."""

    sensor: Sensor
    function: AttractiveFunction
    """The attractive function (a built-in or a user's)."""
    sections: CoreSections
    """The run's vehicle, lidar, field, controller, speed (``core.sections``)."""
    field_args: FieldArgs
    """The field kernel's constants (the candidate headings, ...)."""
    boundary: BoundaryTerm | None = None
    """The road boundaries' term (``core.boundaries``); None: the paper's field."""
    prediction: PredictionTerm | None = None
    """The predicted positions' term (``core.prediction``, ``[field] predict_s``); None: the paper's field."""
    _attractive: tuple[Callable[..., None] | None, np.ndarray, tuple[Any, ...], np.ndarray] = dc_field(
        init=False, repr=False, compare=False)
    """(the built-in's kernel or None for a user's, the headings, its arguments after the target, its buffer)."""
    _plan: Callable[..., float] = dc_field(init=False, repr=False, compare=False)
    _buffers: tuple[Any, ...] = dc_field(init=False, repr=False, compare=False)
    _step: Step = dc_field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        theta = self.field_args.theta
        n = theta.shape[0]
        att, work = np.zeros(n), np.zeros((3, n))
        kind = self.function.builtin
        into: Callable[..., None] | None
        args: tuple[Any, ...]
        if kind is None:
            into, args = None, ()
        else:  # the built-in's kernel, writing into ``att``
            entry = builtin(kind)
            args = (theta, 0.0, *entry.constants(self.sections.field), self.field_args.step, att)
            into = fixed_types(entry.kernel, *args)
            args = args[2:]
        object.__setattr__(self, "_attractive", (into, theta, args, att))
        bound = None if self.boundary is None else self.boundary.args  # None: no boundary piece (compiled without)
        predicted = None if self.prediction is None else self.prediction.values
        buffers = (self.sensor.detections, self.field_args, bound, predicted, work)
        plan = fixed_types(_plan, 0.0, 0.0, 0.0, 0.0, 0.0, att, 0, *buffers)
        object.__setattr__(self, "_plan", plan)
        object.__setattr__(self, "_buffers", buffers)
        object.__setattr__(self, "_step", self._specialised_step(self.sensor.sense, into, theta, args, att, plan,
                                                                  buffers))

    def _specialised_step(self, sense: Sense, into: Callable[..., None] | None, theta: np.ndarray,
                          args: tuple[Any, ...], att: np.ndarray, plan: Callable[..., float],
                          buffers: tuple[Any, ...]) -> Step:
        """``step``'s body with everything it looks up each call bound once (at this size the attribute look-ups
        and calls of Python are the step's overhead): built by ``__post_init__``."""
        speed = self.sections.speed_mps  # the ego's speed where the caller gives none
        if self.prediction is not None:
            return self._predicting_step(sense, theta, att, plan, buffers, speed)
        if into is None:
            evaluate = self.function.evaluate

            def user_step(x_m: float, y_m: float, yaw_rad: float, others: Boxes, target_deg: float,
                          velocities: Velocities = None, speed_mps: float = speed) -> tuple[float, int, float]:
                gap, k = sense(x_m, y_m, yaw_rad, others)
                return gap, k, plan(x_m, y_m, yaw_rad, speed_mps, target_deg, evaluate(np.abs(theta - target_deg)), k,
                                    *buffers)

            return user_step

        built_in = into

        def builtin_step(x_m: float, y_m: float, yaw_rad: float, others: Boxes, target_deg: float,
                         velocities: Velocities = None, speed_mps: float = speed) -> tuple[float, int, float]:
            gap, k = sense(x_m, y_m, yaw_rad, others)
            built_in(theta, target_deg, *args)
            return gap, k, plan(x_m, y_m, yaw_rad, speed_mps, target_deg, att, k, *buffers)

        return builtin_step

    def _predicting_step(self, sense: Sense, theta: np.ndarray, att: np.ndarray, plan: Callable[..., float],
                         buffers: tuple[Any, ...], speed: float) -> Step:
        """``step`` with the predicted positions' piece: its kernel into ``prediction.values`` before the plan."""
        assert self.prediction is not None  # the caller's test
        predict, attractive = self.prediction.into, self._attractive_at

        def predicting_step(x_m: float, y_m: float, yaw_rad: float, others: Boxes, target_deg: float,
                            velocities: Velocities = None, speed_mps: float = speed) -> tuple[float, int, float]:
            gap, k = sense(x_m, y_m, yaw_rad, others)
            values = attractive(target_deg)
            vx, vy = _velocities(others, velocities)
            predict(x_m, y_m, yaw_rad, others, vx, vy)
            return gap, k, plan(x_m, y_m, yaw_rad, speed_mps, target_deg, values, k, *buffers)

        return predicting_step

    @property
    def kind(self) -> AttractiveKind | None:
        """The built-in function, or None for a user's."""
        return self.function.builtin

    @property
    def name(self) -> str:
        """The function's name in the CSV files."""
        return self.function.name

    @property
    def lidar(self) -> Lidar:
        """The sensor's lidar (``lidar.Lidar``: its origin and returns, for drawing and the time series)."""
        return self.sensor.lidar

    @property
    def theta_deg(self) -> np.ndarray:
        """Candidate headings relative to the heading [deg]."""
        return self.field_args.theta

    @staticmethod
    def of(function: AttractiveKind | AttractiveFunction, sections: CoreSections,
           edges: CarriagewayEdges | None = None) -> "Perception":
        """The perception of ``function``; with ``edges``, the carriageway's edges repel (``core.boundaries``)."""
        veh = sections.vehicle
        sensor = LidarSensor.of(sections.lidar, veh.length_m, veh.width_m)
        theta = candidate_headings_deg(sections.field)
        field_args = FieldArgs.of(sections.field, sensor.range_m, veh.track_width_m, theta)
        boundary = None if edges is None else BoundaryTerm.of(edges, veh.length_m, veh.width_m,
                                                               sections.controller.boundary_time_s, sensor.range_m,
                                                               theta)
        horizon = sections.field.predict_s
        predicted = PredictionTerm.of(sensor, field_args, horizon) if horizon > 0.0 else None
        return Perception(sensor, as_function(function), sections, field_args, boundary, predicted)

    def _attractive_at(self, target_deg: float) -> np.ndarray:
        """The attractive values at |theta_i - target| over the candidate headings: a built-in's kernel into the
        perception's buffer, or the user's function (checked) in numpy."""
        into, theta, args, att = self._attractive
        if into is None:
            return self.function.evaluate(np.abs(theta - target_deg))
        into(theta, target_deg, *args)
        return att

    def attractive_values(self, target_deg: float) -> np.ndarray:
        """The attractive function at |theta_i - target| over the candidate headings (a fresh array)."""
        return np.array(self._attractive_at(float(target_deg)))

    def step(self, x_m: float, y_m: float, yaw_rad: float, others: Boxes, target_deg: float,
             velocities: Velocities = None, speed_mps: float | None = None) -> tuple[float, int, float]:
        """(smallest outline gap [m], number of obstacles, chosen heading [deg, relative]) for the ego at (x, y, yaw).

        ``target_deg`` is the attractive field's target direction relative to the heading; ``velocities``: the
        others' (vx, vy) [m/s] when called, read only with ``[field] predict_s`` (None: they stand still);
        ``speed_mps``: the ego's, for the road boundaries' D_b (None: the scenario's).
        """
        if speed_mps is None:
            return self._step(x_m, y_m, yaw_rad, others, target_deg, velocities)
        return self._step(x_m, y_m, yaw_rad, others, target_deg, velocities, speed_mps)

    def detailed(self, x_m: float, y_m: float, yaw_rad: float, others: Boxes, target_deg: float,
                 velocities: Velocities = None, speed_mps: float | None = None) -> tuple[float, Detections, Field]:
        """``step``'s numbers in full: (smallest gap [m], the obstacles, the field), from the public functions."""
        gap, obstacles = self.sensor.scan(x_m, y_m, yaw_rad, others)
        speed = self.sections.speed_mps if speed_mps is None else speed_mps
        extra = None if self.boundary is None else self.boundary.repulsion(x_m, y_m, yaw_rad, speed)
        if self.prediction is not None:
            predicted, _ = self.prediction.repulsion(x_m, y_m, yaw_rad, others, *_velocities(others, velocities))
            extra = predicted if extra is None else extra + predicted
        field = field_from_attractive(self.attractive_values(target_deg), obstacles, self.sections.field,
                                      self.sensor.range_m, self.sections.vehicle.track_width_m, self.theta_deg,
                                      target_deg, extra)
        return gap, obstacles, field


def _velocities(others: Boxes, velocities: Velocities) -> tuple[np.ndarray, np.ndarray]:
    """The others' (vx, vy) [m/s] as C-contiguous float arrays; zeros where ``velocities`` is None."""
    if velocities is None:
        z = np.zeros(len(others))
        return z, z
    vx, vy = velocities()
    return np.ascontiguousarray(vx, dtype=float), np.ascontiguousarray(vy, dtype=float)


__all__ = ["Perception", "Sensor"]
