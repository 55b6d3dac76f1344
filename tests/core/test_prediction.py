"""[field] predict_s (core/prediction.py): hand-worked predicted outlines and Eq. 12 heights, a passing car that moves
the chosen heading as the literal implementations (core/reference.py) say, and predict_s = 0 as the paper's field."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

from odgpf_sumo.config import AttractiveKind, Config, FieldConfig
from odgpf_sumo.core.geometry import Boxes
from odgpf_sumo.core.lidar import Detections
from odgpf_sumo.core.perception import Perception
from odgpf_sumo.core.potential import candidate_headings_deg, width_margin_m
from odgpf_sumo.core.prediction import PredictionTerm, Reading, predicted_boxes
from odgpf_sumo.core.reference import (
    attractive_reference,
    cast_rays_reference,
    cluster_returns_reference,
    field_reference,
    repulsive_reference,
)
from odgpf_sumo.core.sections import CoreSections
from odgpf_sumo.errors import ConfigError

CONFIG = Config()
VEH = CONFIG.vehicle
L, W = VEH.length_m, VEH.width_m


def config_with(predict_s: float) -> Config:
    return replace(CONFIG, field=replace(CONFIG.field, predict_s=predict_s))


def test_predicted_outlines_by_hand():
    # a car heading +x at 12 m/s, one heading +y at 5 m/s with 1 m/s lateral (to its left, -x), one standing
    others = Boxes.of(np.array([10.0, 0.0, 30.0]), np.array([3.5, -20.0, 0.0]), np.array([0.0, math.pi / 2, 0.0]),
                      L, W)
    vx, vy = np.array([12.0, -1.0, 0.0]), np.array([0.0, 5.0, 0.0])
    swept = predicted_boxes(others, vx, vy, 2.0, Reading.SWEPT)
    assert len(swept) == 2  # the standing car has no prediction
    # over 2 s the first sweeps 24 m along its axis: centre 12 m on, 24 m longer, as wide
    assert swept.x_m[0] == pytest.approx(22.0) and swept.y_m[0] == pytest.approx(3.5)
    assert swept.length_m[0] == pytest.approx(L + 24.0) and swept.width_m[0] == pytest.approx(W)
    # the second moves (-2, +10): 10 m along its axis (+y), 2 m across it: centre (-1, -15)
    assert swept.x_m[1] == pytest.approx(-1.0) and swept.y_m[1] == pytest.approx(-15.0)
    assert swept.length_m[1] == pytest.approx(L + 10.0) and swept.width_m[1] == pytest.approx(W + 2.0)
    shifted = predicted_boxes(others, vx, vy, 2.0, Reading.SHIFTED)
    assert shifted.x_m[0] == pytest.approx(34.0) and shifted.length_m[0] == L
    assert shifted.x_m[1] == pytest.approx(-2.0) and shifted.y_m[1] == pytest.approx(-10.0)


def test_predicted_lead_height_by_hand():
    # a car 20 m ahead in the ego's lane at 10 m/s, T = 1 s, shifted: its rear at 30 - L/2 = 27.605 m dead ahead;
    # Eq. 12 at theta = 0 (the Gaussian's centre, the beams symmetric about it) is (d_max - d) e^(1/2)
    perception = Perception.of(AttractiveKind.LINEAR, CoreSections.of(config_with(1.0)))
    term = PredictionTerm.of(perception.sensor, perception.field_args, 1.0, Reading.SHIFTED)
    others = Boxes.of(20.0, 0.0, 0.0, L, W)
    values, found = term.repulsion(0.0, 0.0, 0.0, others, np.array([10.0]), np.array([0.0]))
    d = 30.0 - 0.5 * L
    assert len(found) == 1 and found.distance_m[0] == pytest.approx(d, abs=1e-9)
    # beams every 0.5 deg within atan(1.08 / 27.605) = 2.24 deg: -2.0 .. 2.0, nine beams, phi = 4.5 deg
    assert found.sweep_deg[0] == pytest.approx(4.5) and found.centre_deg[0] == pytest.approx(0.0, abs=1e-12)
    zero = int(np.argmin(np.abs(perception.theta_deg)))
    assert values[zero] == pytest.approx((70.0 - d) * math.exp(0.5), rel=1e-12)
    # sigma = atan(tan(2.25 deg) + T / d) [deg]: the value one sigma off the centre is e^(-1/2) of the peak
    sigma = math.degrees(math.atan(math.tan(math.radians(2.25)) + VEH.track_width_m / d))
    theta = perception.theta_deg
    at_sigma = np.interp(sigma, theta, values)
    assert at_sigma == pytest.approx((70.0 - d) * math.exp(0.5) * math.exp(-0.5), rel=1e-3)


def reference_choice(kind, others, vx, vy, predict_s, target_deg):
    """The chosen heading from the literal implementations: the lidar's clusters of the boxes there now and of the
    predicted outlines (cast alone), each Eq. 12, summed, plus the attractive values (``field_reference``)."""
    cfg = CONFIG.field
    lid = CONFIG.lidar
    angles = -180.0 + lid.resolution_deg * np.arange(int(round(360.0 / lid.resolution_deg)))
    theta = candidate_headings_deg(cfg)

    def detections(boxes):
        ranges = cast_rays_reference((0.0, 0.0), 0.0, angles, boxes, lid.range_m)
        return cluster_returns_reference(angles, ranges, lid.range_m, lid.resolution_deg, lid.cluster_gap_m, True)

    extra = None
    if predict_s > 0:
        moved = predicted_boxes(others, vx, vy, predict_s)
        extra = repulsive_reference(theta, detections(moved), lid.range_m, VEH.track_width_m, cfg.width_margin)
    att = attractive_reference(kind, theta - target_deg, cfg)
    _, chosen, _ = field_reference(att, detections(others), theta, target_deg, cfg, lid.range_m, VEH.track_width_m,
                                   extra)
    return chosen


@pytest.mark.parametrize("kind", list(AttractiveKind))
def test_a_passing_car_moves_the_chosen_heading(kind):
    # the ego at the origin heading +x; a parked car 25 m ahead in its lane; a car in the lane to its left, 15 m
    # behind, passing at 14 m/s. Where it is now (behind) the left way round the parked car looks free: the paper's
    # field turns left, into the passing car's path. Its outline swept over the next second runs from 17.4 m behind
    # to 1.4 m ahead of the ego's centre (-15 -+ L/2, + 14), beside it: the left headings are repelled, it turns right.
    others = Boxes.of(np.array([25.0, -15.0]), np.array([0.0, 3.5]), 0.0, L, W)
    vx, vy = np.array([0.0, 14.0]), np.array([0.0, 0.0])
    chosen = {}
    for predict_s in (0.0, 1.0):
        perception = Perception.of(kind, CoreSections.of(config_with(predict_s)))
        gap, k, step_choice = perception.step(0.0, 0.0, 0.0, others, 0.0, lambda: (vx, vy))
        _, _, field = perception.detailed(0.0, 0.0, 0.0, others, 0.0, lambda: (vx, vy))
        assert step_choice == field.chosen_deg
        assert step_choice == pytest.approx(reference_choice(kind, others, vx, vy, predict_s, 0.0), abs=1e-6)
        chosen[predict_s] = step_choice
    assert chosen[0.0] > 10.0  # left, into the passing car's lane
    assert chosen[1.0] < -10.0  # right, away from it


def test_zero_horizon_and_standing_vehicles_give_the_papers_field():
    others = Boxes.of(np.array([25.0, -15.0, 8.0]), np.array([0.0, 3.5, -3.5]), np.array([0.0, 0.0, 0.3]), L, W)
    vx, vy = np.array([0.0, 14.0, 3.0]), np.array([0.0, 0.0, 1.0])
    paper = Perception.of(AttractiveKind.MODIFIED, CoreSections.of(CONFIG))
    assert paper.prediction is None  # predict_s = 0 (the default): no piece at all
    assert Perception.of(AttractiveKind.MODIFIED, CoreSections.of(config_with(0.0))).prediction is None
    predicting = Perception.of(AttractiveKind.MODIFIED, CoreSections.of(config_with(2.0)))
    for target in (-7.0, 0.0, 12.5):
        base = paper.step(0.3, -0.2, 0.05, others, target, lambda: (vx, vy))  # velocities are not read
        assert base == paper.step(0.3, -0.2, 0.05, others, target)
        _, _, field = paper.detailed(0.3, -0.2, 0.05, others, target)
        # standing vehicles (no velocities, or all zero) add nothing: the same numbers, bit for bit
        assert predicting.step(0.3, -0.2, 0.05, others, target) == base
        zeros = np.zeros(3)
        assert predicting.step(0.3, -0.2, 0.05, others, target, lambda: (zeros, zeros)) == base
        _, _, still = predicting.detailed(0.3, -0.2, 0.05, others, target, lambda: (zeros, zeros))
        assert np.array_equal(still.total, field.total)


def test_predict_s_is_checked():
    with pytest.raises(ConfigError, match="field.predict_s"):
        FieldConfig(predict_s=-1.0)
    with pytest.raises(ConfigError, match="field.predict_s"):
        FieldConfig(predict_s=61.0)
    assert FieldConfig().predict_s == 0.0


def test_margin_is_the_fields():
    # the predicted clusters take Eq. 10's margin from the field (the obstacles' own)
    perception = Perception.of(AttractiveKind.LINEAR, CoreSections.of(config_with(1.0)))
    assert perception.prediction.args.margin_m == width_margin_m(VEH.track_width_m, CONFIG.field.width_margin)
    assert isinstance(Detections.empty(), Detections)
