"""One compiled call per step: the ego's gap to the others, the lidar scan, its obstacles and the field's choice.

The episode loop needs three numbers a step: the smallest outline gap (for the
collision check), the number of obstacles and the heading the field picks.
``Perception.step`` gets them from one kernel that runs the kernels of
``geometry``, ``lidar`` and ``potential`` one after the other, with no Python
objects in between (at this size a step's cost is Python's, not the
arithmetic's). ``Perception.detailed`` returns the full ``Obstacles`` and
``Field`` through the modules' public functions, which run the same kernels; a
test holds the two to the same numbers.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from odgpf_sumo.core import geometry, lidar, potential
from odgpf_sumo.config import AttractiveKind, Config, MinimumRule
from odgpf_sumo.core.geometry import Boxes, min_gap_kernel, min_outline_gap
from odgpf_sumo.core.jit import composite
from odgpf_sumo.core.lidar import Lidar, Obstacles, cast_kernel, cluster_kernel
from odgpf_sumo.core.potential import Field, attractive_args, candidate_headings_deg, evaluate_field, field_kernel, uniform_step
from odgpf_sumo.core.potential import width_margin_m


@composite(geometry, lidar, potential)
def _sense_and_plan(x, y, yaw, ahx, ahy, bx, by, byaw, blen, bwid,
                    ox, oy, angles_deg, angles_rad, two_turns_rad, range_m, resolution_deg, gap_m, full_circle,
                    code, theta, step, target_deg, g_lin, g_par, ln_exp, g_mod, ln_mod, margin_m, nearest_local):
    """(smallest outline gap [m], obstacles [-], chosen heading [deg]) for one step."""
    min_gap = math.inf
    ranges = np.empty(angles_rad.shape[0])
    ranges[:] = range_m
    if bx.shape[0] > 0:
        min_gap = min_gap_kernel(x, y, yaw, ahx, ahy, bx, by, byaw, blen, bwid)
        cast_kernel(ox, oy, yaw, angles_rad, two_turns_rad, bx, by, byaw, blen, bwid, range_m, ranges)
    distance, sweep, centre = cluster_kernel(angles_deg, ranges, range_m, resolution_deg, gap_m, full_circle)
    chosen = field_kernel(code, theta, step, target_deg, g_lin, g_par, ln_exp, g_mod, ln_mod,
                          distance, sweep, centre, range_m, margin_m, nearest_local)[3]
    return min_gap, distance.shape[0], chosen


@dataclass(frozen=True)
class Perception:
    """The ego's sensing and planning for one attractive function, set up once per run."""

    lidar: Lidar
    kind: AttractiveKind
    config: Config
    theta_deg: np.ndarray
    """Candidate headings relative to the heading [deg]."""
    kernel_args: tuple
    """``_sense_and_plan``'s arguments that stay the same for the run: (ego half extents, lidar, field)."""

    @staticmethod
    def of(kind: AttractiveKind, config: Config) -> "Perception":
        lidar = Lidar.from_config(config.lidar)
        theta = candidate_headings_deg(config.field)
        code, g_lin, g_par, ln_exp, g_mod, ln_mod = attractive_args(kind, config.field)
        veh, beams = config.vehicle, lidar.beams
        ego = (0.5 * veh.length_m, 0.5 * veh.width_m)
        sensor = (beams.angles_deg, beams.angles_rad, beams.two_turns_rad, float(lidar.range_m),
                  float(lidar.resolution_deg), float(lidar.cluster_gap_m), lidar.fov_deg >= 360.0,
                  code, theta, uniform_step(theta))
        field = (g_lin, g_par, ln_exp, g_mod, ln_mod, width_margin_m(veh.track_width_m, config.field.width_margin),
                 config.field.minimum_rule != MinimumRule.GLOBAL.value)
        return Perception(lidar, kind, config, theta, (ego, sensor, field))

    def step(self, x_m: float, y_m: float, yaw_rad: float, others: Boxes, target_deg: float) -> tuple[float, int, float]:
        """(smallest outline gap [m], number of obstacles, chosen heading [deg, relative]) for the ego at (x, y, yaw).

        ``target_deg`` is the attractive field's target direction relative to the heading.
        """
        ego, sensor, field = self.kernel_args
        ox, oy = self.lidar.origin(x_m, y_m, yaw_rad)
        gap, n, chosen = _sense_and_plan(
            x_m, y_m, yaw_rad, *ego, others.x_m, others.y_m, others.yaw_rad, others.length_m, others.width_m,
            ox, oy, *sensor, target_deg, *field)
        return float(gap), int(n), float(chosen)

    def detailed(self, x_m: float, y_m: float, yaw_rad: float, others: Boxes,
                 target_deg: float) -> tuple[float, Obstacles, Field]:
        """``step``'s numbers in full: (smallest gap [m], the obstacles, the field), from the public functions."""
        veh = self.config.vehicle
        gap = min_outline_gap(x_m, y_m, yaw_rad, veh.length_m, veh.width_m, others)
        obstacles = self.lidar.scan(x_m, y_m, yaw_rad, others)
        field = evaluate_field(self.kind, obstacles, target_deg, self.config.field, self.lidar.range_m,
                               veh.track_width_m, self.theta_deg)
        return gap, obstacles, field
