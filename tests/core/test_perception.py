"""The one-call step against the public functions it composes: the same numbers, exactly."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

from odgpf_sumo.config import AttractiveKind, Config, FieldConfig, LidarConfig, MinimumRule, WidthMargin
from odgpf_sumo.core.geometry import Boxes
from odgpf_sumo.core.perception import Perception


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
    perception = Perception.of(kind, config)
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
    perception = Perception.of(AttractiveKind.LINEAR, Config())
    gap, n, chosen = perception.step(0.0, 0.0, 0.0, Boxes.empty(), 12.5)
    assert gap == math.inf and n == 0 and chosen == pytest.approx(12.5)


def test_kernel_args_are_named_and_built_once():
    config = replace(Config(), field=FieldConfig(minimum_rule=MinimumRule.NEAREST_LOCAL,
                                                 width_margin=WidthMargin.HALF_TRACK))
    args = Perception.of(AttractiveKind.EXPONENTIAL, config).kernel_args
    assert args.ego.half_length_m == 0.5 * config.vehicle.length_m
    assert args.sensor.range_m == config.lidar.range_m and args.sensor.full_circle
    assert args.field.code == 2 and args.field.nearest_local
    assert args.field.margin_m == 0.5 * config.vehicle.track_width_m
    assert args.field.theta.shape == (1201,) and args.field.step == pytest.approx(0.1)
    flat = args.flat()
    assert type(flat) is tuple and len(flat) == len(args.ego) + len(args.sensor) + len(args.field)
