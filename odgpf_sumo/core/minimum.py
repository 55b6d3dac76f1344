"""The heading picked from the total field over the candidate headings (docs/method.md, step 4).

The global minimum is the lowest value of the grid; ``nearest_local`` walks downhill from the current
heading instead. Values within the tie tolerance of each other (``TIE_RTOL``) are a tie, broken by
``_prefer``: the heading closer to the target, then the one on the ``tie_left`` side (the left where True,
the overtaking side of right-hand traffic; the right where False, that of left-hand traffic). Either way the
grid's heading is then refined below the grid by a parabola through it and its neighbours (``_refine``).
``core.reference``'s ``choose_reference`` is the same rule written out in numpy.
"""

from __future__ import annotations

import numpy as np

from odgpf_sumo.core.jit import kernel


@kernel
def _refine(theta: np.ndarray, total: np.ndarray, i: int) -> float:
    """Sub-grid position of the minimum at index i by a parabola through its neighbours."""
    if i <= 0 or i >= total.shape[0] - 1:
        return float(theta[i])
    f0, f1, f2 = total[i - 1], total[i], total[i + 1]
    denom = f0 - 2.0 * f1 + f2
    if denom <= 0:
        return float(theta[i])
    step = theta[1] - theta[0]
    return float(theta[i] + 0.5 * step * (f0 - f2) / denom)


TIE_RTOL = 1e-9
"""A value of the total field within TIE_RTOL x max(1, |lowest value|) of the lowest ties with it: far above
the stepped exponentials' relative error (below 1e-13 of the terms, which for the built-in functions are
non-negative, so at most the lowest value there) and the left-out terms (NEGLIGIBLE_REPULSION each), so
rounding never decides between two minima; ties are broken by ``_prefer`` (docs/method.md, step 4)."""

TIE_HEADING_DEG = 1e-9
"""Two headings whose distances to the target differ by no more than this [deg] are equally close."""


@kernel
def _tie_tolerance(lowest_value: float) -> float:
    """The tie tolerance of a field whose lowest value is ``lowest_value``: TIE_RTOL x max(1, |lowest_value|)."""
    return TIE_RTOL * max(1.0, abs(lowest_value))


@kernel
def _prefer(theta: np.ndarray, i: int, j: int, target_deg: float, tie_left: bool) -> bool:
    """Of two tied headings, i rather than j: the one closer to the target, then the left one (larger theta)
    where ``tie_left``, else the right one."""
    di, dj = abs(theta[i] - target_deg), abs(theta[j] - target_deg)
    if abs(di - dj) > TIE_HEADING_DEG:
        return bool(di < dj)
    return bool(theta[i] > theta[j]) if tie_left else bool(theta[i] < theta[j])


@kernel
def _walk(total: np.ndarray, start: int, direction: int, tol: float) -> int:
    """Index reached by walking downhill from ``start`` in ``direction`` (+1 or -1); a step that lowers the
    field by no more than ``tol`` (a tie) stops the walk."""
    n = total.shape[0]
    i = start
    while 0 <= i + direction < n and total[i + direction] < total[i] - tol:
        i += direction
    return i


@kernel
def _nearest_local_index(theta: np.ndarray, total: np.ndarray, start: int, target_deg: float, tol: float,
                         tie_left: bool) -> int:
    """Index of the local minimum reached by walking downhill from ``start`` towards its lower neighbour;
    where both neighbours are lower and tie, both ways are walked and the lower end taken (a tie by
    ``_prefer``)."""
    n = total.shape[0]
    here = total[start]
    left_down = start > 0 and total[start - 1] < here - tol
    right_down = start < n - 1 and total[start + 1] < here - tol
    if left_down and right_down and abs(total[start - 1] - total[start + 1]) <= tol:
        lo, hi = _walk(total, start, -1, tol), _walk(total, start, 1, tol)
        if total[lo] < total[hi] - tol:
            return lo
        if total[hi] < total[lo] - tol:
            return hi
        return hi if _prefer(theta, hi, lo, target_deg, tie_left) else lo
    if right_down and (not left_down or total[start + 1] < total[start - 1]):
        return _walk(total, start, 1, tol)
    if left_down:
        return _walk(total, start, -1, tol)
    return start


@kernel
def choose(theta: np.ndarray, total: np.ndarray, target_deg: float, nearest_local: bool,
           tie_left: bool) -> tuple[float, float]:
    """(the heading the rule picks, the global minimum) [deg] of the field ``total`` over ``theta``.

    The global minimum is the grid's lowest heading, where several tie (within ``_tie_tolerance``) the one
    closer to ``target_deg``, then the one on the ``tie_left`` side (``_prefer``); ``nearest_local`` walks
    downhill from the heading nearest 0 (``_nearest_local_index``). Both are refined below the grid
    (``_refine``)."""
    lowest = 0
    for i in range(total.shape[0]):
        if total[i] < total[lowest]:
            lowest = i
    return choose_from(theta, total, lowest, target_deg, nearest_local, tie_left)


@kernel
def choose_from(theta: np.ndarray, total: np.ndarray, lowest: int, target_deg: float, nearest_local: bool,
                tie_left: bool) -> tuple[float, float]:
    """``choose`` with the index of the lowest value worked out by the caller."""
    n = theta.shape[0]
    tol = _tie_tolerance(float(total[lowest]))
    limit = total[lowest] + tol
    tied = 0
    for i in range(n):  # a counting loop (numba vectorises it): without a tie the choice below is skipped
        tied += total[i] <= limit
    best = lowest
    if tied > 1:
        for i in range(n):
            if total[i] <= limit and i != best and _prefer(theta, i, best, target_deg, tie_left):
                best = i
    global_min = _refine(theta, total, best)
    if not nearest_local:
        return global_min, global_min
    start = 0
    for i in range(n):
        if abs(theta[i]) < abs(theta[start]):
            start = i
    return _refine(theta, total, _nearest_local_index(theta, total, start, target_deg, tol, tie_left)), global_min
