"""Batch statistics against values worked out by hand or from printed tables."""

import math

import pytest

from odgpf_sumo.batch import stats
from odgpf_sumo.batch.stats import mean_interval, paired_difference, student_t_cdf, student_t_quantile, wilson_interval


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


def _pairs(both, only_a, only_b, neither):
    """Flag sequences (a, b) of a paired 2x2 table."""
    a = [True] * (both + only_a) + [False] * (only_b + neither)
    b = [True] * both + [False] * only_a + [True] * only_b + [False] * neither
    return a, b


@pytest.mark.parametrize("table, low, high", [
    # Newcombe (1998, Stat Med 17:2635) Table II examples, method 10, as reproduced by other implementations
    ((36, 12, 2, 0), 0.0569, 0.3404),
    ((20, 12, 2, 16), 0.0562, 0.3292),
    ((30, 0, 0, 24), -0.0358, 0.0358),
    # Fagerland, Lydersen & Laake's paired example (Cavo et al. 2012), R contingencytables' test: -0.0621
    ((59, 6, 16, 80), -0.1186, -0.0046),
])
def test_newcombe_paired_interval_matches_published_values(table, low, high):
    got = stats.paired_proportion(*_pairs(*table))
    assert got.difference == pytest.approx((table[1] - table[2]) / sum(table))
    assert (round(got.low, 4), round(got.high, 4)) == (low, high)


def test_mcnemar_z_and_exact_p_by_hand():
    got = stats.paired_proportion(*_pairs(36, 12, 2, 0))
    assert (got.n, got.only_a, got.only_b) == (50, 12, 2)
    assert got.mcnemar_z == pytest.approx(10 / math.sqrt(14))
    # P(X <= 2) for X ~ Bin(14, 1/2): (1 + 14 + 91) / 2^14, doubled
    assert got.mcnemar_p == pytest.approx(2 * 106 / 2**14)
    none = stats.paired_proportion(*_pairs(3, 0, 0, 2))
    assert math.isnan(none.mcnemar_z) and none.mcnemar_p == 1.0 and none.difference == 0.0


def test_paired_proportion_edges():
    empty = stats.paired_proportion([], [])
    assert empty.n == 0 and math.isnan(empty.difference)
    with pytest.raises(ValueError):
        stats.paired_proportion([True], [True, False])
    # all pairs true in a only: the difference 1 stays within [-1, 1]
    got = stats.paired_proportion(*_pairs(0, 10, 0, 0))
    assert got.difference == 1.0 and got.high == 1.0 and 0.0 < got.low < 1.0
