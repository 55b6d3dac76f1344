"""The run's TTC measures (min_ttc_s, min_ttc_with_role, ttc_below_s, near_miss) from a recorded series."""

import math

import numpy as np
import pytest

from odgpf_sumo.config import Config, ConfigError, MetricsConfig, config_from_dict
from odgpf_sumo.core.encounters import Role
from odgpf_sumo.sim.metrics import TIMESERIES_COLUMNS, Recorder, RunOutcome, summarize


def _summary(ttcs, collided=False, role="traffic", threshold=1.5):
    rec = Recorder(len(ttcs))
    i = TIMESERIES_COLUMNS.index("ttc_s")
    for t in ttcs:
        row = np.zeros(len(TIMESERIES_COLUMNS))
        row[i] = t
        rec.append(tuple(row))
    outcome = RunOutcome(False, collided, False, math.nan, 0.0, 0.05, min_ttc_role=Role(role) if role else None,
                         ttc_threshold_s=threshold)
    return summarize("linear", rec, outcome, 5.0)


def test_a_near_miss_and_the_time_below_the_threshold():
    s = _summary([math.inf, 3.0, 1.4, 0.9, 1.2, 2.0, math.inf])
    assert s.min_ttc_s == 0.9 and s.min_ttc_with_role == "traffic"
    assert s.ttc_below_s == pytest.approx(3 * 0.05)
    assert s.near_miss is True


def test_a_collision_is_not_a_near_miss_and_nothing_in_sight_has_no_role():
    s = _summary([2.0, 0.4, 0.0], collided=True, role="obstacle")
    assert s.min_ttc_s == 0.0 and s.min_ttc_with_role == "obstacle" and s.near_miss is False
    s = _summary([math.inf, math.inf], role="")
    assert s.min_ttc_s == math.inf and s.min_ttc_with_role == "" and s.ttc_below_s == 0.0
    assert s.near_miss is False


def test_the_threshold_decides():
    assert _summary([1.2], threshold=1.0).near_miss is False
    assert _summary([1.2], threshold=1.5).near_miss is True


def test_metrics_keys_are_checked():
    assert MetricsConfig().ttc_horizon_s == 10.0
    assert config_from_dict({"metrics": {"ttc_horizon_s": 6.0}}).metrics.ttc_horizon_s == 6.0
    for bad in ({"ttc_horizon_s": 1.0}, {"ttc_horizon_s": -1.0}, {"ttc_threshold_s": 0.0}):
        with pytest.raises(ConfigError):
            config_from_dict({"metrics": bad}, Config())
