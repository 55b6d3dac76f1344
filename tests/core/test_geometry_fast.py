"""The compiled outline gaps (``pair_gap`` per box, and the minimum) against the corner-edge reference.

Tolerance: every gap within GAP_TOL_M of ``outline_gaps_reference``, and exactly
zero where the reference reports an overlap.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from odgpf_sumo.core.geometry import Boxes, min_outline_gap, pair_gap
from odgpf_sumo.core.reference import outline_gaps, outline_gaps_reference

GAP_TOL_M = 1e-9


def random_boxes(rng, n, spread_m):
    return Boxes.of(rng.uniform(-spread_m, spread_m, n), rng.uniform(-spread_m, spread_m, n),
                    rng.uniform(-math.pi, math.pi, n), rng.uniform(0.5, 12.0, n), rng.uniform(0.5, 3.0, n))


def test_outline_gaps_match_reference_on_random_scenes():
    rng = np.random.default_rng(7)
    for _ in range(300):
        others = random_boxes(rng, int(rng.integers(1, 30)), float(rng.choice([3.0, 10.0, 60.0])))
        x, y, yaw = rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-math.pi, math.pi)
        one = Boxes.of(float(x), float(y), float(yaw), 4.79, 2.16)
        ref = outline_gaps_reference(one, others)
        fast = outline_gaps(one, others)
        np.testing.assert_allclose(fast, ref, rtol=0, atol=GAP_TOL_M)
        assert np.array_equal(fast == 0.0, ref == 0.0)
        assert min_outline_gap(float(x), float(y), float(yaw), 4.79, 2.16, others) == pytest.approx(
            ref.min(), abs=GAP_TOL_M)
        for i in range(min(len(others), 3)):
            g = pair_gap(float(x), float(y), float(yaw), 2.395, 1.08, float(others.x_m[i]), float(others.y_m[i]),
                         float(others.yaw_rad[i]), 0.5 * float(others.length_m[i]), 0.5 * float(others.width_m[i]))
            assert g == pytest.approx(ref[i], abs=GAP_TOL_M)


def test_min_outline_gap_with_many_candidates_and_with_one_nearest():
    one = Boxes.of(0.0, 0.0, 0.0, 4.79, 2.16)
    # a ring of cars 8 m around the ego: every bounding-circle bound is below the nearest gap,
    # so all eight are measured exactly
    a = np.linspace(0.0, 2.0 * math.pi, 9)[:-1]
    ring = Boxes.of(8.0 * np.cos(a), 8.0 * np.sin(a), a, np.full(8, 4.79), np.full(8, 2.16))
    assert min_outline_gap(0.0, 0.0, 0.0, 4.79, 2.16, ring) == pytest.approx(outline_gaps_reference(one, ring).min(),
                                                                             abs=GAP_TOL_M)
    # a row of cars alongside, 3.2 m to the left: the gap is 3.2 - 2.16 (side to side)
    n = 7
    row = Boxes.of(np.arange(n) * 5.5 - 15.0, np.full(n, 3.2), np.zeros(n), np.full(n, 4.79), np.full(n, 2.16))
    assert min_outline_gap(0.0, 0.0, 0.0, 4.79, 2.16, row) == pytest.approx(1.04)


def test_gaps_worked_by_hand():
    one = Boxes.of(0.0, 0.0, 0.0, 4.0, 2.0)
    others = Boxes.of([10.0, 0.0, 7.0, 4.0, 0.0], [0.0, 5.0, 4.0, 0.0, 0.0], [0.0, math.pi / 2, 0.0, 0.0, math.pi / 2],
                      [4.0, 4.0, 4.0, 4.0, 8.0], [2.0, 2.0, 2.0, 2.0, 0.5])
    gaps = outline_gaps(one, others)
    assert gaps[0] == pytest.approx(6.0)  # end to end along x: 10 - 2 - 2
    assert gaps[1] == pytest.approx(2.0)  # a box turned 90 deg, 5 m to the left: 5 - 2 - 1
    assert gaps[2] == pytest.approx(math.hypot(3.0, 2.0))  # corner to corner: (7-2-2, 4-1-1)
    assert gaps[3] == 0.0  # touching end to end
    assert gaps[4] == 0.0  # a cross: overlapping with no corner inside the other
    assert min_outline_gap(0.0, 0.0, 0.0, 4.0, 2.0, Boxes.empty()) == math.inf


def test_boxes_of_one_box_from_floats_equals_broadcast_form():
    a = Boxes.of(1.0, 2.0, 0.5, 4.79, 2.16)
    b = Boxes.of(np.array([1.0]), 2.0, 0.5, [4.79], 2.16)
    for name in ("x_m", "y_m", "yaw_rad", "length_m", "width_m"):
        assert np.array_equal(getattr(a, name), getattr(b, name))
        assert getattr(a, name).shape == (1,)
