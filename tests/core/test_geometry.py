import math

import numpy as np
import pytest

from odgpf_sumo.core.geometry import Boxes, box_corners, boxes_overlap
from odgpf_sumo.core.reference import outline_gaps


def test_corners_of_a_rotated_box():
    corners = box_corners(Boxes.of(1.0, 2.0, math.pi / 2, 4.0, 2.0))[0]
    # heading north: the front corners are 2 m north of the centre, 1 m either side
    assert np.allclose(sorted(map(tuple, corners.round(9))), sorted([(0.0, 4.0), (2.0, 4.0), (0.0, 0.0), (2.0, 0.0)]))


def test_gap_between_parallel_boxes_side_by_side():
    ego = Boxes.of(0.0, 0.0, 0.0, 4.0, 2.0)
    other = Boxes.of([0.0, 10.0], [3.5, 0.0], [0.0, 0.0], [4.0, 4.0], [2.0, 2.0])
    # 3.5 m between centres minus two half widths of 1 m = 1.5 m; nose to tail 10 - 4 = 6 m
    assert outline_gaps(ego, other) == pytest.approx([1.5, 6.0])


def test_corner_to_corner_gap():
    ego = Boxes.of(0.0, 0.0, 0.0, 2.0, 2.0)
    other = Boxes.of(5.0, 5.0, 0.0, 2.0, 2.0)
    assert outline_gaps(ego, other)[0] == pytest.approx(math.hypot(3.0, 3.0))


def test_overlap_needs_the_separating_axis_of_the_rotated_box():
    # axis-aligned bounding boxes would overlap, but the rotated box's own axis separates them
    ego = Boxes.of(0.0, 0.0, 0.0, 2.0, 2.0)
    diamond = Boxes.of(2.3, 2.3, math.pi / 4, 2.0, 2.0)
    assert not boxes_overlap(ego, diamond)[0]
    assert outline_gaps(ego, diamond)[0] > 0
    touching = Boxes.of(2.0, 0.0, 0.0, 2.0, 2.0)
    assert boxes_overlap(ego, touching)[0]
    assert outline_gaps(ego, Boxes.of(1.0, 0.5, 0.3, 2.0, 2.0))[0] == 0.0


def test_empty_others():
    ego = Boxes.of(0.0, 0.0, 0.0, 2.0, 2.0)
    assert outline_gaps(ego, Boxes.empty()).shape == (0,)
