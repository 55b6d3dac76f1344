"""Statistics of a batch: means with Student-t intervals, paired differences, Wilson intervals, paired
proportions (Newcombe's interval, McNemar's test).

Pure Python and numpy; no SciPy. The t quantile inverts the exact Student-t
distribution function for integer degrees of freedom (Abramowitz & Stegun 26.7.3-4).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from statistics import NormalDist
from typing import NamedTuple, Sequence

import numpy as np

CONFIDENCE = 0.95


def student_t_cdf(t: float, df: int) -> float:
    """P(T <= t) for Student's t with ``df`` (a positive integer) degrees of freedom."""
    if df < 1:
        raise ValueError("df must be at least 1")
    theta = math.atan2(t, math.sqrt(df))
    s, c = math.sin(theta), math.cos(theta)
    if df % 2 == 1:
        total, term = 0.0, s * c
        if df > 1:
            total = term
            for k in range(3, df, 2):
                term *= (k - 1) / k * c * c
                total += term
        a = (2.0 / math.pi) * (theta + total) if df > 1 else (2.0 / math.pi) * theta
    else:
        total, term = 1.0, 1.0
        for k in range(2, df, 2):
            term *= (k - 1) / k * c * c
            total += term
        a = s * total
    return 0.5 + 0.5 * a


EXACT_DF_LIMIT = 200
"""Above this many degrees of freedom the quantile uses the Cornish-Fisher expansion."""


def student_t_quantile(p: float, df: int) -> float:
    """The t with P(T <= t) = p: bisection on student_t_cdf (to 1e-12) up to
    EXACT_DF_LIMIT degrees of freedom, the Cornish-Fisher expansion in 1/df
    (A&S 26.7.5, error below 1e-9 there) above."""
    if not 0.0 < p < 1.0:
        raise ValueError("p must lie strictly between 0 and 1")
    if p < 0.5:
        return -student_t_quantile(1.0 - p, df)
    if df > EXACT_DF_LIMIT:
        z = NormalDist().inv_cdf(p)
        g1 = (z**3 + z) / 4
        g2 = (5 * z**5 + 16 * z**3 + 3 * z) / 96
        g3 = (3 * z**7 + 19 * z**5 + 17 * z**3 - 15 * z) / 384
        g4 = (79 * z**9 + 776 * z**7 + 1482 * z**5 - 1920 * z**3 - 945 * z) / 92160
        return z + g1 / df + g2 / df**2 + g3 / df**3 + g4 / df**4
    lo, hi = 0.0, 1.0
    while student_t_cdf(hi, df) < p:
        hi *= 2.0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if student_t_cdf(mid, df) < p:
            lo = mid
        else:
            hi = mid
        if hi - lo < 1e-12:
            break
    return 0.5 * (lo + hi)


@dataclass(frozen=True)
class Interval:
    """A sample mean and its two-sided confidence interval; NaN where n is too small."""

    n: int
    mean: float
    low: float
    high: float


def mean_interval(values: Sequence[float], confidence: float = CONFIDENCE) -> Interval:
    """Mean of the finite ``values`` and its Student-t interval (NaN bounds for n < 2)."""
    x = np.asarray(values, dtype=float)
    x = x[np.isfinite(x)]
    n = int(x.size)
    if n == 0:
        return Interval(0, math.nan, math.nan, math.nan)
    mean = float(x.mean())
    if n < 2:
        return Interval(n, mean, math.nan, math.nan)
    half = student_t_quantile(0.5 + 0.5 * confidence, n - 1) * float(x.std(ddof=1)) / math.sqrt(n)
    return Interval(n, mean, mean - half, mean + half)


def paired_difference(values: Sequence[float], baseline: Sequence[float], confidence: float = CONFIDENCE) -> Interval:
    """Mean of ``values - baseline`` over the pairs where both are finite, with its t interval."""
    a, b = np.asarray(values, dtype=float), np.asarray(baseline, dtype=float)
    both = np.isfinite(a) & np.isfinite(b)
    return mean_interval(a[both] - b[both], confidence)


def wilson_interval(successes: int, n: int, confidence: float = CONFIDENCE) -> Interval:
    """A proportion and its Wilson score interval (NaN for n = 0)."""
    if n == 0:
        return Interval(0, math.nan, math.nan, math.nan)
    z = NormalDist().inv_cdf(0.5 + 0.5 * confidence)
    p = successes / n
    denom = 1.0 + z * z / n
    centre = (p + z * z / (2 * n)) / denom
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / denom
    low = 0.0 if successes == 0 else max(0.0, centre - half)
    high = 1.0 if successes == n else min(1.0, centre + half)
    return Interval(n, p, low, high)


class PairedProportion(NamedTuple):
    """Two proportions on the same units (``a`` and ``b`` of each pair), their difference a - b with Newcombe's
    hybrid score interval for paired data (Newcombe 1998, method 10) and McNemar's test of a = b."""

    n: int
    """Pairs."""
    p_a: float
    p_b: float
    difference: float
    """p_a - p_b [-]."""
    low: float
    high: float
    only_a: int
    """Discordant pairs true in ``a`` only."""
    only_b: int
    """Discordant pairs true in ``b`` only."""
    mcnemar_z: float
    """(only_a - only_b) / sqrt(only_a + only_b), uncorrected; NaN without discordant pairs."""
    mcnemar_p: float
    """Two-sided exact p: the binomial(only_a + only_b, 1/2) tail, doubled (1 without discordant pairs)."""


def paired_proportion(a: Sequence[bool], b: Sequence[bool], confidence: float = CONFIDENCE) -> PairedProportion:
    """The ``PairedProportion`` of two equal-length flag sequences, pair i being (a[i], b[i]).

    The interval combines the Wilson score intervals (l1, u1) of p_a and (l2, u2) of p_b with the
    correlation phi of the 2x2 table (cells both = e, only a = f, only b = g, neither = h):
    low = d - sqrt((p_a - l1)^2 - 2 phi (p_a - l1)(u2 - p_b) + (u2 - p_b)^2), high likewise with the roles
    swapped; phi = C / sqrt((e+f)(g+h)(e+g)(f+h)), C = eh - fg less n/2 if above n/2, 0 between 0 and
    n/2, eh - fg if negative, and phi = 0 if a margin is empty (Newcombe 1998, method 10)."""
    x, y = np.asarray(a, dtype=bool), np.asarray(b, dtype=bool)
    if x.shape != y.shape:
        raise ValueError("paired flags need equal lengths")
    n = int(x.size)
    if n == 0:
        return PairedProportion(0, math.nan, math.nan, math.nan, math.nan, math.nan, 0, 0, math.nan, math.nan)
    e, f = int(np.count_nonzero(x & y)), int(np.count_nonzero(x & ~y))
    g, h = int(np.count_nonzero(~x & y)), int(np.count_nonzero(~x & ~y))
    wa, wb = wilson_interval(e + f, n, confidence), wilson_interval(e + g, n, confidence)
    p_a, p_b = wa.mean, wb.mean
    margins = (e + f) * (g + h) * (e + g) * (f + h)
    phi = 0.0
    if margins > 0:
        c: float = e * h - f * g
        c = c - n / 2 if c > n / 2 else (0.0 if c >= 0 else c)
        phi = c / math.sqrt(margins)
    d = p_a - p_b
    da, ua, db, ub = p_a - wa.low, wa.high - p_a, p_b - wb.low, wb.high - p_b
    low = d - math.sqrt(max(da * da - 2.0 * phi * da * ub + ub * ub, 0.0))
    high = d + math.sqrt(max(db * db - 2.0 * phi * db * ua + ua * ua, 0.0))
    return PairedProportion(n, p_a, p_b, d, max(-1.0, low), min(1.0, high), f, g, *_mcnemar(f, g))


def _mcnemar(only_a: int, only_b: int) -> tuple[float, float]:
    """(z, two-sided exact p) of McNemar's test on the discordant counts."""
    m = only_a + only_b
    if m == 0:
        return math.nan, 1.0
    z = (only_a - only_b) / math.sqrt(m)
    k = min(only_a, only_b)
    tail = sum(math.comb(m, i) for i in range(k + 1)) / 2.0**m
    return z, min(1.0, 2.0 * tail)
