"""Predicted positions (beyond the paper, ``[field] predict_s``): a moving vehicle also repels from where it is going.

A repulsive piece of the one field kernel (``perception._plan`` adds it into ``extra``, as it does the road
boundaries'). Each step, every other vehicle moving faster than MOVING_MPS gets a predicted outline from its
velocity v over the horizon T = ``predict_s`` (docs/method.md, "Predicted positions (beyond the paper)"):

* ``SWEPT`` (the one ``[field] predict_s`` uses): the box its outline sweeps over [0, T], in the vehicle's own
  frame: centre + v T / 2, length + |v_along| T, width + |v_lateral| T (exactly the swept area for a velocity
  along the vehicle's axis, which is what SUMO's lane-based model gives outside a lane change; the smallest box
  in the vehicle's frame that holds it otherwise);
* ``SHIFTED``: the box moved by v T (only where the vehicle will be at T, not the way there).

The lidar's beams are cast from the ego's sensor against the predicted outlines alone (a prediction neither
hides nor is hidden by the vehicles that are there now), the returns are clustered as the lidar's are
(``lidar.cluster_into``) and each cluster adds Eq. 12's Gaussian (``potential.repulsive_into``, the obstacles'
own term, with the same d_max and Eq. 10 margin). The vehicles where they are now repel as in the paper,
unchanged; with ``predict_s`` = 0 (the default) there is no piece at all and the field is the paper's.

The velocities are SUMO's (each vehicle's speed and lateral speed in the ego's context subscription,
``sumo.simulation.Surroundings.velocities_xy``): exact here, what a tracked object list or V2X would give a
real car, and free of the cluster-tracking errors a scan-to-scan tracker of the lidar's clusters makes when
clusters split, merge or show another face.
"""

from __future__ import annotations

import enum
import math
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from odgpf_sumo.core import lidar, potential
from odgpf_sumo.core.geometry import Boxes
from odgpf_sumo.core.jit import composite
from odgpf_sumo.core.lidar import Detections, LidarSensor, cast_kernel, cluster_into
from odgpf_sumo.core.potential import FieldArgs, repulsive_into

MOVING_MPS = 0.05
"""A vehicle slower than this is standing (``speed_law.STOPPED_SPEED_MPS``): no predicted outline [m/s]."""


class Reading(enum.Enum):
    """Which outline a moving vehicle's prediction is (module docstring)."""

    SWEPT = "swept"
    SHIFTED = "shifted"


@composite(lidar, potential)
def predicted_boxes_kernel(bx: np.ndarray, by: np.ndarray, byaw: np.ndarray, blen: np.ndarray, bwid: np.ndarray,
                           vx: np.ndarray, vy: np.ndarray, horizon_s: float, swept: bool, out: np.ndarray) -> int:
    """The predicted outlines of the moving boxes into the first m columns of ``out`` (5, n): x, y, yaw, length,
    width; returns m."""
    m = 0
    for i in range(bx.shape[0]):
        if not vx[i] * vx[i] + vy[i] * vy[i] > MOVING_MPS * MOVING_MPS:
            continue
        dx, dy = vx[i] * horizon_s, vy[i] * horizon_s
        out[2, m] = byaw[i]
        if swept:
            c, s = math.cos(byaw[i]), math.sin(byaw[i])
            out[0, m], out[1, m] = bx[i] + 0.5 * dx, by[i] + 0.5 * dy
            out[3, m] = blen[i] + abs(c * dx + s * dy)
            out[4, m] = bwid[i] + abs(-s * dx + c * dy)
        else:
            out[0, m], out[1, m] = bx[i] + dx, by[i] + dy
            out[3, m], out[4, m] = blen[i], bwid[i]
        m += 1
    return m


@composite(lidar, potential)
def prediction_kernel(x: float, y: float, yaw: float, bx: np.ndarray, by: np.ndarray, byaw: np.ndarray,
                      blen: np.ndarray, bwid: np.ndarray, vx: np.ndarray, vy: np.ndarray, horizon_s: float,
                      swept: bool, mount_x: float, mount_y: float, angles_deg: np.ndarray, angles_rad: np.ndarray,
                      two_turns_rad: np.ndarray, range_m: float, resolution_deg: float, gap_m: float,
                      full_circle: bool, theta: np.ndarray, step: float, margin_m: float, detections: np.ndarray,
                      out: np.ndarray) -> int:
    """The predicted outlines' Eq. 12 into ``out`` (zeroed first) for the ego at (x, y, yaw): returns the number of
    predicted detections, written into the first places of the rows of ``detections`` (3, beams)."""
    n = bx.shape[0]
    moved = np.empty((5, n))
    m = predicted_boxes_kernel(bx, by, byaw, blen, bwid, vx, vy, horizon_s, swept, moved)
    if m == 0:
        out[:] = 0.0
        return 0
    c, s = math.cos(yaw), math.sin(yaw)
    ox, oy = x + c * mount_x - s * mount_y, y + s * mount_x + c * mount_y  # ``Lidar.origin``
    ranges = np.empty(angles_rad.shape[0])
    ranges[:] = range_m
    cast_kernel(ox, oy, yaw, angles_rad, two_turns_rad, moved[0, :m], moved[1, :m], moved[2, :m], moved[3, :m],
                moved[4, :m], range_m, ranges)
    k = cluster_into(angles_deg, ranges, range_m, resolution_deg, gap_m, full_circle, detections)
    repulsive_into(theta, detections[0, :k], detections[1, :k], detections[2, :k], range_m, margin_m, step, out)
    return k


class PredictionArgs(NamedTuple):
    """``prediction_kernel``'s arguments that stay the same for a run, in its order after the velocities."""

    horizon_s: float
    """T = ``[field] predict_s`` [s]."""
    swept: bool
    """Reading.SWEPT rather than SHIFTED."""
    mount_x_m: float
    mount_y_m: float
    angles_deg: np.ndarray
    angles_rad: np.ndarray
    two_turns_rad: np.ndarray
    range_m: float
    resolution_deg: float
    gap_m: float
    full_circle: bool
    """The lidar's (``lidar.LidarArgs``)."""
    theta: np.ndarray
    step: float
    margin_m: float
    """The field's candidate headings, their spacing and Eq. 10's margin (``potential.FieldArgs``)."""


@dataclass(frozen=True)
class PredictionTerm:
    """The prediction piece for one run: its constants, its row of the field (``values``) and its detections."""

    args: PredictionArgs
    values: np.ndarray
    """The piece's repulsion at every candidate heading, written by ``into``."""
    detections: np.ndarray
    """(3, beams): the predicted outlines' clusters (d_k, phi_k, theta_k) in their first places."""

    @staticmethod
    def of(sensor: LidarSensor, field: FieldArgs, predict_s: float,
           reading: Reading = Reading.SWEPT) -> "PredictionTerm":
        a = sensor.args
        args = PredictionArgs(float(predict_s), Reading(reading) is Reading.SWEPT, a.mount_x_m, a.mount_y_m,
                              a.angles_deg, a.angles_rad, a.two_turns_rad, a.range_m, a.resolution_deg, a.gap_m,
                              a.full_circle, field.theta, field.step, field.margin_m)
        return PredictionTerm(args, np.zeros(field.theta.shape[0]), np.zeros((3, a.angles_deg.shape[0])))

    def into(self, x_m: float, y_m: float, yaw_rad: float, others: Boxes, vx_mps: np.ndarray,
             vy_mps: np.ndarray) -> int:
        """The piece for the ego at (x, y, yaw) among ``others`` moving at (vx, vy) [m/s] into ``values``; returns
        the number of predicted detections."""
        return prediction_kernel(x_m, y_m, yaw_rad, others.x_m, others.y_m, others.yaw_rad, others.length_m,
                                 others.width_m, vx_mps, vy_mps, *self.args, self.detections, self.values)

    def repulsion(self, x_m: float, y_m: float, yaw_rad: float, others: Boxes, vx_mps: np.ndarray,
                  vy_mps: np.ndarray) -> tuple[np.ndarray, Detections]:
        """(the piece at every candidate heading, the predicted detections), fresh arrays."""
        k = self.into(float(x_m), float(y_m), float(yaw_rad), others, np.ascontiguousarray(vx_mps, dtype=float),
                      np.ascontiguousarray(vy_mps, dtype=float))
        d = self.detections
        return self.values.copy(), Detections(d[0, :k].copy(), d[1, :k].copy(), d[2, :k].copy())


def predicted_boxes(others: Boxes, vx_mps: np.ndarray, vy_mps: np.ndarray, horizon_s: float,
                    reading: Reading = Reading.SWEPT) -> Boxes:
    """The moving boxes' predicted outlines (module docstring), in ``others``' order, the standing ones left out."""
    out = np.empty((5, len(others)))
    m = predicted_boxes_kernel(others.x_m, others.y_m, others.yaw_rad, others.length_m, others.width_m,
                               np.ascontiguousarray(vx_mps, dtype=float), np.ascontiguousarray(vy_mps, dtype=float),
                               float(horizon_s), Reading(reading) is Reading.SWEPT, out)
    return Boxes(*(out[j, :m].copy() for j in range(5)))


__all__ = ["MOVING_MPS", "PredictionArgs", "PredictionTerm", "Reading", "predicted_boxes", "prediction_kernel"]
