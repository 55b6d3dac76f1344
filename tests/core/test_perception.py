"""The one-call step against the public functions it composes: the same numbers, exactly."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

from odgpf_sumo.config import AttractiveKind, Config, FieldConfig, LidarConfig, MinimumRule, WidthMargin
from odgpf_sumo.core.geometry import Boxes
from odgpf_sumo.core.perception import Perception
from odgpf_sumo.core.sections import CoreSections


def random_scene(rng, n):
    return Boxes.of(rng.uniform(-60, 60, n), rng.uniform(-12, 12, n), rng.uniform(-math.pi, math.pi, n),
                    rng.uniform(3.0, 12.0, n), rng.uniform(1.5, 2.6, n))


@pytest.mark.parametrize("kind", list(AttractiveKind))
@pytest.mark.parametrize("lidar,field", [
    (LidarConfig(), FieldConfig()),
    (LidarConfig(fov_deg=180.0, resolution_deg=1.0),
     FieldConfig(minimum_rule=MinimumRule.NEAREST_LOCAL, width_margin=WidthMargin.HALF_TRACK)),
])
def test_step_equals_the_detailed_public_path(kind, lidar, field):
    config = replace(Config(), lidar=lidar, field=field)
    perception = Perception.of(kind, CoreSections.of(config))
    rng = np.random.default_rng(21)
    seen = 0
    for i in range(60):
        others = random_scene(rng, int(rng.integers(0, 12))) if i else Boxes.empty()
        x, y, yaw = rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-0.5, 0.5)
        target = float(rng.uniform(-40, 40))
        gap, n, chosen = perception.step(x, y, yaw, others, target)
        gap_ref, obstacles, field_ref = perception.detailed(x, y, yaw, others, target)
        assert gap == gap_ref and n == len(obstacles) and chosen == field_ref.chosen_deg
        seen += n
    assert seen > 0


def test_empty_road_steers_to_the_target():
    perception = Perception.of(AttractiveKind.LINEAR, CoreSections.of(Config()))
    gap, n, chosen = perception.step(0.0, 0.0, 0.0, Boxes.empty(), 12.5)
    assert gap == math.inf and n == 0 and chosen == pytest.approx(12.5)


def test_kernel_args_are_named_and_built_once():
    config = replace(Config(), field=FieldConfig(minimum_rule=MinimumRule.NEAREST_LOCAL,
                                                 width_margin=WidthMargin.HALF_TRACK))
    perception = Perception.of(AttractiveKind.EXPONENTIAL, CoreSections.of(config))
    sensor, field = perception.sensor.args, perception.field_args
    assert sensor.half_length_m == 0.5 * config.vehicle.length_m and sensor.mount_x_m == config.lidar.mount_x_m
    assert sensor.range_m == config.lidar.range_m and sensor.full_circle
    assert field.nearest_local and field.tie_left and field.range_m == config.lidar.range_m
    assert field.margin_m == 0.5 * config.vehicle.track_width_m
    assert field.theta.shape == (1201,) and field.step == pytest.approx(0.1)
    assert perception.boundary is None and perception.kind is AttractiveKind.EXPONENTIAL


def test_a_second_sensor_is_a_class_with_sense_scan_and_range():
    """Any object with ``sense``, ``scan`` and ``range_m`` drives the same field kernel (here a lidar that sees
    only the boxes ahead of the ego, wrapped around the real one)."""
    from odgpf_sumo.core.lidar import LidarSensor

    class AheadOnly:
        def __init__(self, inner: LidarSensor):
            self.inner, self.range_m, self.detections = inner, inner.range_m, inner.detections

        def _ahead(self, x, yaw, others):
            return others.select((others.x_m - x) * math.cos(yaw) > 0.0)

        def sense(self, x, y, yaw, others):
            return self.inner.sense(x, y, yaw, self._ahead(x, yaw, others))

        def scan(self, x, y, yaw, others):
            return self.inner.scan(x, y, yaw, self._ahead(x, yaw, others))

    config = Config()
    plain = Perception.of(AttractiveKind.LINEAR, CoreSections.of(config))
    mine = replace(plain, sensor=AheadOnly(plain.sensor))
    behind, ahead = Boxes.of(-6.0, 0.0, 0.0, 4.5, 1.8), Boxes.of([-6.0, 15.0], [0.0, 0.4], 0.0, 4.5, 1.8)
    # only the box behind: the plain lidar sees it, the other sensor sees nothing and steers to the target
    assert plain.step(0.0, 0.0, 0.0, behind, 5.0)[1] == 1
    gap, n, chosen = mine.step(0.0, 0.0, 0.0, behind, 5.0)
    assert gap == math.inf and n == 0 and chosen == pytest.approx(5.0)
    assert mine.step(0.0, 0.0, 0.0, ahead, 5.0)[1] == 1
    gap, obstacles, field = mine.detailed(0.0, 0.0, 0.0, ahead, 5.0)
    assert mine.step(0.0, 0.0, 0.0, ahead, 5.0) == (gap, len(obstacles), field.chosen_deg)


@pytest.mark.parametrize("function", ["modified", "user"])
def test_step_with_road_edges_matches_the_reference_field(function):
    """The step's three calls (sensor, attractive values, plan) against the literal field: the reference lidar's
    obstacles, Eq. 12 summed, the boundary term as the extra piece and ``choose_reference``."""
    from odgpf_sumo.core.boundaries import CarriagewayEdges
    from odgpf_sumo.core.functions import resolve_functions
    from odgpf_sumo.core.path import StraightPath
    from odgpf_sumo.core.reference import attractive_reference, cluster_returns_reference, field_reference

    def steep(delta_deg):
        return 0.3 * delta_deg ** 1.5

    config = Config()
    path = StraightPath(0.0, 0.0, 0.0, 100.0)
    edges = CarriagewayEdges(path, np.array([[-10.0, 2.0, 90.0, 2.0]]), np.array([[-10.0, -5.0, 90.0, -5.0]]))
    fn = AttractiveKind.MODIFIED if function == "modified" else resolve_functions([steep])[0]
    perception = Perception.of(fn, CoreSections.of(config), edges)
    rng = np.random.default_rng(8)
    for _ in range(20):
        others = random_scene(rng, int(rng.integers(1, 8)))
        x, y, yaw, target = rng.uniform(-2, 2), rng.uniform(-3.0, 1.0), rng.uniform(-0.3, 0.3), rng.uniform(-20, 20)
        gap, n, chosen = perception.step(x, y, yaw, others, target)
        lidar, theta = perception.lidar, perception.theta_deg
        obstacles = cluster_returns_reference(lidar.angles_deg, lidar.ranges(x, y, yaw, others), lidar.range_m,
                                              lidar.resolution_deg, lidar.cluster_gap_m, True)
        att = (attractive_reference(AttractiveKind.MODIFIED, theta - target, config.field) if function == "modified"
               else steep(np.abs(theta - target)))
        _, chosen_ref, _ = field_reference(att, obstacles, theta, target, config.field, lidar.range_m,
                                           config.vehicle.track_width_m, perception.boundary.repulsion(x, y, yaw, 5.0))
        assert n == len(obstacles) and chosen == pytest.approx(chosen_ref, abs=1e-6)
    assert perception.boundary.repulsion(0.0, 1.5, 0.4, 5.0).max() > 0.0  # the edges are near enough to count
