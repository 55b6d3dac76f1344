"""Clustering across the scan's seam (±180°) when every beam returns (issue 13, item 6)."""

import numpy as np
import pytest

from odgpf_sumo.core.lidar import beam_angles_deg, cluster_returns
from odgpf_sumo.core.reference import cluster_returns_reference

ANGLES = beam_angles_deg(360.0, 0.5)


def _both(ranges):
    return (cluster_returns(ANGLES, ranges, 70.0, 0.5, 1.0, True),
            cluster_returns_reference(ANGLES, ranges, 70.0, 0.5, 1.0, True))


def test_an_obstacle_across_the_seam_is_one_when_every_beam_returns():
    ranges = np.full(ANGLES.size, 10.0)
    ranges[100:200] = 30.0  # a far obstacle from -130 to -80.5 deg; the near one runs round through 180
    for obstacles in _both(ranges):
        assert obstacles.distance_m.tolist() == [30.0, 10.0]
        assert obstacles.sweep_deg.tolist() == [50.0, 310.0]
        assert obstacles.centre_deg[1] == pytest.approx(74.75)


def test_the_kernel_and_the_reference_agree_on_random_full_scans():
    rng = np.random.default_rng(13)
    for trial in range(300):
        levels = [5.0, 5.5, 20.0, 80.0] if trial % 2 else [5.0, 5.5, 20.0]  # 80 m: no return
        ranges = np.roll(np.repeat(rng.choice(levels, size=ANGLES.size // 40 + 1), 40)[:ANGLES.size],
                         rng.integers(ANGLES.size))
        fast, ref = _both(ranges)
        for name in ("distance_m", "sweep_deg", "centre_deg"):
            np.testing.assert_allclose(getattr(fast, name), getattr(ref, name), atol=1e-12)
