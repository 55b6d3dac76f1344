"""Batch statistics against values worked out by hand or from printed tables."""

import math

import pytest

from odgpf_sumo.batch import stats
from odgpf_sumo.batch.stats import (mean_interval, paired_difference, student_t_cdf, student_t_quantile,
                                    wilson_interval)


@pytest.mark.parametrize("t, df, expected", [
    (1.0, 1, 0.75),                            # Cauchy: 1/2 + atan(1)/pi
    (1.0, 2, 0.5 + 1 / (2 * math.sqrt(3))),    # df 2: 1/2 + t / (2 sqrt(2 + t^2))
    (math.sqrt(3), 3, 0.5 + (math.pi / 4 + 0.5) / math.pi),  # theta = pi/4: A = (2/pi)(theta + sin cos)
    (0.0, 7, 0.5),
])
def test_t_cdf_matches_closed_forms(t, df, expected):
    assert student_t_cdf(t, df) == pytest.approx(expected, abs=1e-12)
    assert student_t_cdf(-t, df) == pytest.approx(1 - expected, abs=1e-12)


@pytest.mark.parametrize("df, table", [(1, 12.706), (2, 4.303), (3, 3.182), (4, 2.776), (5, 2.571),
                                       (10, 2.228), (30, 2.042), (120, 1.980)])
def test_t_quantile_matches_the_printed_table(df, table):
    assert student_t_quantile(0.975, df) == pytest.approx(table, abs=5e-4)


def test_t_quantile_expansion_joins_the_exact_inversion(monkeypatch):
    expanded = student_t_quantile(0.975, 500)
    monkeypatch.setattr(stats, "EXACT_DF_LIMIT", 10**6)
    assert student_t_quantile(0.975, 500) == pytest.approx(expanded, abs=1e-9)
    assert student_t_quantile(0.025, 500) == pytest.approx(-expanded, abs=1e-9)


def test_mean_interval_by_hand():
    # mean 2, s = 1, n = 3: half width t(0.975, 2) / sqrt(3) = 4.302653 / 1.732051 = 2.484138
    iv = mean_interval([1.0, 2.0, 3.0])
    assert (iv.n, iv.mean) == (3, 2.0)
    assert iv.low == pytest.approx(2.0 - 2.484138, abs=1e-6)
    assert iv.high == pytest.approx(2.0 + 2.484138, abs=1e-6)


def test_mean_interval_drops_non_finite_and_needs_two_values():
    iv = mean_interval([5.0, math.nan, math.inf])
    assert iv.n == 1 and iv.mean == 5.0 and math.isnan(iv.low) and math.isnan(iv.high)
    assert mean_interval([]).n == 0 and math.isnan(mean_interval([]).mean)


def test_paired_difference_uses_only_complete_pairs():
    # pairs (3, 1) and (5, 2): differences 2 and 3, mean 2.5, s = 0.707107, n = 2
    # half width = 12.706205 * 0.707107 / 1.414214 = 6.353102
    iv = paired_difference([3.0, 5.0, math.nan, 7.0], [1.0, 2.0, 3.0, math.nan])
    assert (iv.n, iv.mean) == (2, 2.5)
    assert iv.low == pytest.approx(2.5 - 6.353102, abs=1e-5)
    assert iv.high == pytest.approx(2.5 + 6.353102, abs=1e-5)


def test_wilson_interval_by_hand():
    # p = 0.5, n = 10, z = 1.959964: centre 0.5, half = z sqrt(0.025 + z^2/400) / (1 + z^2/10) = 0.263407
    iv = wilson_interval(5, 10)
    assert iv.mean == 0.5
    assert iv.low == pytest.approx(0.236593, abs=1e-6)
    assert iv.high == pytest.approx(0.763407, abs=1e-6)
    none = wilson_interval(0, 4)
    assert none.low == 0.0 and 0 < none.high < 1
    assert wilson_interval(4, 4).high == 1.0
    assert math.isnan(wilson_interval(0, 0).mean)
