"""One compiled call per step: the ego's gap to the others, the lidar scan, its obstacles and the field's choice.

The episode loop needs three numbers a step: the smallest outline gap (for the
collision check), the number of obstacles and the heading the field picks.
``Perception.step`` gets them from one kernel that runs the kernels of
``geometry``, ``lidar`` and ``potential`` one after the other, with no Python
objects in between (at this size a step's cost is Python's, not the
arithmetic's). ``Perception.detailed`` returns the full ``Obstacles`` and
``Field`` through the modules' public functions, which run the same kernels; a
test holds the two to the same numbers.

A user's attractive function (``core.functions``) runs in numpy between two
compiled calls: ``_sense`` (gap, scan, obstacles), then the function on
|theta - target|, then ``potential.field_with_attractive_kernel``.

With the road boundaries (``controller.road_boundaries``, ``core.boundaries``) a
built-in function's step is ``_sense_and_plan_bounded``, the same call with the
boundary term added to the repulsive field; without them nothing of it runs.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field as dc_field
from typing import NamedTuple

import numpy as np

from odgpf_sumo.config import AttractiveKind, Config, MinimumRule, TieSide
from odgpf_sumo.core import boundaries, geometry, lidar, minimum, potential
from odgpf_sumo.core.boundaries import BoundaryTerm, CarriagewayEdges, boundary_repulsion_into, reach_m
from odgpf_sumo.core.geometry import Boxes, min_gap_kernel, min_outline_gap
from odgpf_sumo.core.jit import composite
from odgpf_sumo.core.lidar import Lidar, Obstacles, cast_kernel, cluster_kernel
from odgpf_sumo.core.functions import AttractiveFunction, as_function
from odgpf_sumo.core.potential import (
    Field, attractive_args, candidate_headings_deg, evaluate_field, field_from_attractive, field_kernel,
    field_plus_kernel, field_with_attractive_kernel, field_with_attractive_plus_kernel, uniform_step, width_margin_m,
)


class EgoExtents(NamedTuple):
    """The ego's box for the outline gap."""

    half_length_m: float
    half_width_m: float


class SensorArgs(NamedTuple):
    """The lidar's fixed arguments: its beam table and the clustering's constants."""

    angles_deg: np.ndarray
    """Beam directions relative to the heading, ascending [deg]."""
    angles_rad: np.ndarray
    """The same in radians."""
    two_turns_rad: np.ndarray
    """The radians followed by the radians + 2 pi (``lidar.BeamTable``)."""
    range_m: float
    """d_max [m]."""
    resolution_deg: float
    """Angle between neighbouring beams [deg]."""
    gap_m: float
    """Range jump that starts a new obstacle [m]."""
    full_circle: bool
    """Whether the beams cover 360 deg (an obstacle may straddle the first and last beam)."""


class FieldArgs(NamedTuple):
    """The field's fixed arguments: the candidate headings, the attractive function's constants, Eq. 10's margin
    and the minimum rule (``potential.field_kernel`` takes them in this order, with the target after ``step``)."""

    code: int
    """Which attractive function (``potential.AttractiveArgs.code``)."""
    theta: np.ndarray
    """Candidate headings relative to the heading [deg]."""
    step: float
    """``uniform_step(theta)`` [deg]."""
    g_lin: float
    g_par: float
    ln_exp: float
    g_mod: float
    ln_mod: float
    margin_m: float
    """Eq. 10's margin [m] (``width_margin_m``)."""
    nearest_local: bool
    """MinimumRule.NEAREST_LOCAL rather than GLOBAL."""
    tie_left: bool
    """Tied minima go to the left (``minimum._prefer``; FieldConfig.tie_side not RIGHT)."""


class KernelArgs(NamedTuple):
    """``_sense_and_plan``'s arguments that stay the same for a run, in its order."""

    ego: EgoExtents
    sensor: SensorArgs
    field: FieldArgs

    def flat(self) -> tuple:
        """All of them as one plain tuple, which the per-step call splats once (numba takes positional
        arguments; one exact tuple is the cheapest splat)."""
        return tuple(self.ego) + tuple(self.sensor) + tuple(self.field)


@composite(geometry, lidar)
def _sense(x, y, yaw, bx, by, byaw, blen, bwid, ox, oy, ahx, ahy,
           angles_deg, angles_rad, two_turns_rad, range_m, resolution_deg, gap_m, full_circle):
    """The sensing part of every step, up to the field: (smallest outline gap [m], the obstacles'
    distances [m], sweeps [deg] and centres [deg]). The field kernels below, and a user's attractive
    function in numpy (``Perception.step``), take it from there."""
    min_gap = math.inf
    ranges = np.empty(angles_rad.shape[0])
    ranges[:] = range_m
    if bx.shape[0] > 0:
        min_gap = min_gap_kernel(x, y, yaw, ahx, ahy, bx, by, byaw, blen, bwid)
        cast_kernel(ox, oy, yaw, angles_rad, two_turns_rad, bx, by, byaw, blen, bwid, range_m, ranges)
    distance, sweep, centre = cluster_kernel(angles_deg, ranges, range_m, resolution_deg, gap_m, full_circle)
    return min_gap, distance, sweep, centre


@composite(geometry, lidar, minimum, potential)
def _sense_and_plan(x, y, yaw, bx, by, byaw, blen, bwid, ox, oy, target_deg,
                    ahx, ahy,
                    angles_deg, angles_rad, two_turns_rad, range_m, resolution_deg, gap_m, full_circle,
                    code, theta, step, g_lin, g_par, ln_exp, g_mod, ln_mod, margin_m, nearest_local, tie_left):
    """(smallest outline gap [m], obstacles [-], chosen heading [deg]) for one step.

    Arguments: the ego's pose, the others' boxes, the lidar's origin and the
    target direction (per step), then ``KernelArgs.flat()``: ``EgoExtents``,
    ``SensorArgs`` and ``FieldArgs``."""
    min_gap, distance, sweep, centre = _sense(x, y, yaw, bx, by, byaw, blen, bwid, ox, oy, ahx, ahy, angles_deg,
                                              angles_rad, two_turns_rad, range_m, resolution_deg, gap_m, full_circle)
    chosen = field_kernel(code, theta, step, target_deg, g_lin, g_par, ln_exp, g_mod, ln_mod,
                          distance, sweep, centre, range_m, margin_m, nearest_local, tie_left)[3]
    return min_gap, distance.shape[0], chosen


@composite(geometry, lidar, minimum, potential, boundaries)
def _sense_and_plan_bounded(x, y, yaw, bx, by, byaw, blen, bwid, ox, oy, target_deg, s0, e0, alpha0,
                            ahx, ahy,
                            angles_deg, angles_rad, two_turns_rad, range_m, resolution_deg, gap_m, full_circle,
                            code, theta, step, g_lin, g_par, ln_exp, g_mod, ln_mod, margin_m, nearest_local,
                            tie_left, cos_theta, sin_theta, b_half_length, b_half_width, left, right, reach, height):
    """``_sense_and_plan`` with the road boundaries' term (``boundaries.boundary_repulsion_into``) added to the
    repulsive field: the ego's pose in the path's frame (s0, e0, alpha0) after the target, the edges, D_b and
    the term's fixed arguments (``BoundaryTerm``: the grid's cosines and sines, ...) after ``KernelArgs.flat()``."""
    min_gap, distance, sweep, centre = _sense(x, y, yaw, bx, by, byaw, blen, bwid, ox, oy, ahx, ahy, angles_deg,
                                              angles_rad, two_turns_rad, range_m, resolution_deg, gap_m, full_circle)
    extra = np.zeros(theta.shape[0])
    boundary_repulsion_into(cos_theta, sin_theta, s0, e0, alpha0, b_half_length, b_half_width, left, right, reach,
                            height, extra)
    chosen = field_plus_kernel(code, theta, step, target_deg, g_lin, g_par, ln_exp, g_mod, ln_mod,
                               distance, sweep, centre, range_m, margin_m, nearest_local, tie_left, extra)[3]
    return min_gap, distance.shape[0], chosen


@dataclass(frozen=True)
class Perception:
    """The ego's sensing and planning for one attractive function, set up once per run."""

    lidar: Lidar
    kind: AttractiveKind | None
    """The built-in function, or None for a user's (``function``)."""
    config: Config
    theta_deg: np.ndarray
    """Candidate headings relative to the heading [deg]."""
    kernel_args: KernelArgs
    """``_sense_and_plan``'s arguments that stay the same for the run."""
    function: AttractiveFunction | None = None
    """The attractive function; None means the built-in ``kind``."""
    boundary: BoundaryTerm | None = None
    """The road boundaries' term (``core.boundaries``); None: the paper's field."""
    _flat_args: tuple = dc_field(init=False, repr=False, compare=False)
    """``kernel_args.flat()``, derived at construction (with the boundary term's fixed arguments after it)."""

    def __post_init__(self) -> None:
        flat = self.kernel_args.flat()
        if self.boundary is not None:
            b = self.boundary
            flat += (b.cos_theta, b.sin_theta) + b.fixed_args()
        object.__setattr__(self, "_flat_args", flat)

    @property
    def name(self) -> str:
        """The function's name in the CSV files."""
        return self.function.name if self.function is not None else self.kind.value

    @staticmethod
    def of(function: AttractiveKind | AttractiveFunction, config: Config,
           edges: CarriagewayEdges | None = None) -> "Perception":
        """The perception of ``function``; with ``edges``, the carriageway's edges repel (``core.boundaries``)."""
        function = as_function(function)
        kind = function.builtin
        lidar = Lidar.from_config(config.lidar)
        theta = candidate_headings_deg(config.field)
        # a user function has no compiled code: -1, and the kernels never see it (``_sense``)
        att = attractive_args(kind, config.field) if kind is not None else attractive_args(
            AttractiveKind.LINEAR, config.field)._replace(code=-1)
        veh, beams = config.vehicle, lidar.beams
        ego = EgoExtents(0.5 * veh.length_m, 0.5 * veh.width_m)
        sensor = SensorArgs(beams.angles_deg, beams.angles_rad, beams.two_turns_rad, float(lidar.range_m),
                            float(lidar.resolution_deg), float(lidar.cluster_gap_m), lidar.fov_deg >= 360.0)
        field = FieldArgs(att.code, theta, uniform_step(theta), att.g_lin, att.g_par, att.ln_exp, att.g_mod,
                          att.ln_mod, width_margin_m(veh.track_width_m, config.field.width_margin),
                          config.field.minimum_rule is not MinimumRule.GLOBAL, config.field.tie_side is not TieSide.RIGHT)
        boundary = None if edges is None else BoundaryTerm.of(edges, veh.length_m, veh.width_m,
                                                               reach_m(config), lidar.range_m, theta)
        return Perception(lidar, kind, config, theta, KernelArgs(ego, sensor, field), function, boundary)

    def step(self, x_m: float, y_m: float, yaw_rad: float, others: Boxes, target_deg: float) -> tuple[float, int, float]:
        """(smallest outline gap [m], number of obstacles, chosen heading [deg, relative]) for the ego at (x, y, yaw).

        ``target_deg`` is the attractive field's target direction relative to the heading.
        """
        ox, oy = self.lidar.origin(x_m, y_m, yaw_rad)
        if self.kind is None:
            return self._user_step(x_m, y_m, yaw_rad, others, ox, oy, target_deg)
        if self.boundary is not None:
            s0, e0, alpha0 = self.boundary.edges.pose_in_path_frame(x_m, y_m, yaw_rad)
            gap, n, chosen = _sense_and_plan_bounded(
                x_m, y_m, yaw_rad, others.x_m, others.y_m, others.yaw_rad, others.length_m, others.width_m, ox, oy,
                target_deg, s0, e0, alpha0, *self._flat_args)
            return float(gap), int(n), float(chosen)
        gap, n, chosen = _sense_and_plan(x_m, y_m, yaw_rad, others.x_m, others.y_m, others.yaw_rad, others.length_m,
                                         others.width_m, ox, oy, target_deg, *self._flat_args)
        return float(gap), int(n), float(chosen)

    def _user_step(self, x_m, y_m, yaw_rad, others: Boxes, ox, oy, target_deg) -> tuple[float, int, float]:
        """``step`` with a user's attractive function: compiled sensing, the function in numpy, the compiled field."""
        ego, sensor, field = self.kernel_args
        gap, distance, sweep, centre = _sense(x_m, y_m, yaw_rad, others.x_m, others.y_m, others.yaw_rad,
                                              others.length_m, others.width_m, ox, oy, *ego, *sensor)
        att = self.function.evaluate(np.abs(field.theta - target_deg))
        if self.boundary is not None:
            chosen = field_with_attractive_plus_kernel(att, field.theta, field.step, target_deg, distance, sweep,
                                                       centre, sensor.range_m, field.margin_m, field.nearest_local,
                                                       field.tie_left,
                                                       self.boundary.repulsion(x_m, y_m, yaw_rad))[2]
            return float(gap), int(distance.shape[0]), float(chosen)
        chosen = field_with_attractive_kernel(att, field.theta, field.step, target_deg, distance, sweep, centre,
                                              sensor.range_m, field.margin_m, field.nearest_local, field.tie_left)[2]
        return float(gap), int(distance.shape[0]), float(chosen)

    def detailed(self, x_m: float, y_m: float, yaw_rad: float, others: Boxes,
                 target_deg: float) -> tuple[float, Obstacles, Field]:
        """``step``'s numbers in full: (smallest gap [m], the obstacles, the field), from the public functions."""
        veh = self.config.vehicle
        gap = min_outline_gap(x_m, y_m, yaw_rad, veh.length_m, veh.width_m, others)
        obstacles = self.lidar.scan(x_m, y_m, yaw_rad, others)
        extra = None if self.boundary is None else self.boundary.repulsion(x_m, y_m, yaw_rad)
        if self.kind is None:
            att = self.function.evaluate(np.abs(self.theta_deg - target_deg))
            field = field_from_attractive(att, obstacles, self.config.field, self.lidar.range_m, veh.track_width_m,
                                          self.theta_deg, target_deg, extra)
        else:
            field = evaluate_field(self.kind, obstacles, target_deg, self.config.field, self.lidar.range_m,
                                   veh.track_width_m, self.theta_deg, extra)
        return gap, obstacles, field
