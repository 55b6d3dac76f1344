"""The parts of a run's configuration that the core reads: its sections, not the whole ``Config``.

``CoreSections.of(config)`` builds them once per run; the perception, the driver, the speed laws, the road
boundaries, the timing controller and the controller seam take them (a user controller's
``ControlContext.config`` is one, docs/api.md).
"""

from __future__ import annotations

from typing import NamedTuple

from odgpf_sumo.config import Config, ControllerConfig, FieldConfig, LidarConfig, VehicleConfig


class CoreSections(NamedTuple):
    """What the core knows of a run's configuration."""

    vehicle: VehicleConfig
    """[vehicle]: the ego's size and limits."""
    lidar: LidarConfig
    """[lidar]."""
    field: FieldConfig
    """[field]: ODG-PF's constants, the candidate headings, ``predict_s``."""
    controller: ControllerConfig
    """[controller]: the steering, its timing, the road boundaries, the speed laws."""
    speed_mps: float
    """[scenario] speed_mps: the ego's start speed and the speed it holds or aims for [m/s]."""
    step_s: float
    """[simulation] step_length_s: the step [s]."""
    goal_tolerance_m: float
    """[scenario] goal_tolerance_m: the goal line lies this far before the path's end [m]."""

    @staticmethod
    def of(config: Config) -> "CoreSections":
        """The sections of ``config``."""
        return CoreSections(config.vehicle, config.lidar, config.field, config.controller,
                            float(config.scenario.speed_mps), float(config.simulation.step_length_s),
                            float(config.scenario.goal_tolerance_m))


__all__ = ["CoreSections"]
