"""The Obstacle-Dependent Gaussian Potential Field (paper, Eqs. 6-12).

All angles are degrees, counter-clockwise positive, relative to the vehicle's
heading. The attractive functions take the angle between a candidate heading
and the target direction, |Delta theta_i|, in degrees, as the paper's constants
(gamma_l = 1.8 per degree, ...) require.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .config import AttractiveKind, FieldConfig, MinimumRule
from .lidar import Obstacles

SQRT_E = math.exp(0.5)
"""The exp(1/2) factor of Eq. 12."""


def _exp_power(base: float, exponent: np.ndarray) -> np.ndarray:
    """base^exponent as exp(exponent ln base): agrees with ``np.power`` to a few units in the last
    place and is several times faster."""
    return np.exp(exponent * math.log(base))


def _attractive(kind: AttractiveKind, delta_deg: np.ndarray, cfg: FieldConfig, power) -> np.ndarray:
    a = np.abs(delta_deg)
    if kind is AttractiveKind.LINEAR:
        return cfg.gamma_linear * a
    if kind is AttractiveKind.PARABOLA:
        return cfg.gamma_parabola * a * a
    if kind is AttractiveKind.EXPONENTIAL:
        return power(cfg.gamma_exponential, a)
    if kind is AttractiveKind.MODIFIED:
        return cfg.gamma_modified_linear * a + power(cfg.gamma_modified_exponential, a)
    raise ValueError(f"unknown attractive function {kind!r}")


def attractive(kind: AttractiveKind, delta_deg: np.ndarray, cfg: FieldConfig) -> np.ndarray:
    """Attractive potential of Eqs. 6-9 at angles ``delta_deg`` from the target [deg]."""
    return _attractive(kind, delta_deg, cfg, _exp_power)


def attractive_reference(kind: AttractiveKind, delta_deg: np.ndarray, cfg: FieldConfig) -> np.ndarray:
    """Eqs. 6-9 with ``np.power`` as written; the fast version is compared with it."""
    return _attractive(kind, delta_deg, cfg, np.power)


def half_width_deg(obstacles: Obstacles, track_width_m: float, width_margin: str) -> np.ndarray:
    """sigma_k of Eq. 10 [deg]: the obstacle's angular half-width widened by the vehicle.

    The paper's text garbles Eq. 10; we read it as
    sigma_k = atan((d_k tan(phi_k / 2) + margin) / d_k), with margin = T
    ('full_track', which reproduces Table I) or T/2 ('half_track', Fig. 3's words).
    """
    margin = track_width_m if width_margin == "full_track" else 0.5 * track_width_m
    d = np.maximum(obstacles.distance_m, 1e-3)
    # (d tan(phi/2) + margin) / d, with the d cancelled
    return np.rad2deg(np.arctan(np.tan(np.deg2rad(0.5 * obstacles.sweep_deg)) + margin / d))


NEGLIGIBLE_REPULSION = 1e-12
"""An obstacle whose Gaussian stays below this on every candidate heading is left out of the sum."""


def repulsive(
    theta_deg: np.ndarray, obstacles: Obstacles, range_m: float, track_width_m: float, width_margin: str
) -> np.ndarray:
    """Repulsive potential of Eq. 12 at candidate headings ``theta_deg`` (ascending).

    Each obstacle adds a Gaussian of height (d_max - d_k) exp(1/2) (Eq. 11) centred
    on theta_k with standard deviation sigma_k. Obstacles whose Gaussian stays below
    NEGLIGIBLE_REPULSION over the whole span of ``theta_deg`` (typically those
    behind the vehicle) are skipped, so the sum differs from the full one by less
    than that per skipped obstacle.
    """
    theta_deg = np.asarray(theta_deg, dtype=float)
    k = len(obstacles)
    if k == 0:
        return np.zeros_like(theta_deg)
    if k == 1:  # the common case, in plain floats: a handful of numpy calls fewer
        distance = float(obstacles.distance_m[0])
        margin = track_width_m if width_margin == "full_track" else 0.5 * track_width_m
        sigma = math.degrees(math.atan(math.tan(math.radians(0.5 * float(obstacles.sweep_deg[0])))
                                       + margin / max(distance, 1e-3)))
        g = theta_deg - float(obstacles.centre_deg[0])
        g *= g
        g *= -0.5 / (sigma * sigma)
        np.exp(g, out=g)
        g *= max(range_m - distance, 0.0) * SQRT_E
        return g
    sigma = half_width_deg(obstacles, track_width_m, width_margin)
    height = np.maximum(range_m - obstacles.distance_m, 0.0)
    height *= SQRT_E
    centre = obstacles.centre_deg
    scale = -0.5 / (sigma * sigma)
    # the Gaussian's largest value on the candidate headings, at the one nearest its centre
    outside = np.maximum(np.maximum(theta_deg.min() - centre, centre - theta_deg.max()), 0.0)
    keep = height * np.exp(outside * outside * scale) >= NEGLIGIBLE_REPULSION
    if not keep.all():
        if not keep.any():
            return np.zeros_like(theta_deg)
        centre, height, scale = centre[keep], height[keep], scale[keep]
    diff = centre[:, None] - theta_deg
    diff *= diff
    diff *= scale[:, None]
    return np.dot(height, np.exp(diff, out=diff))


def repulsive_reference(
    theta_deg: np.ndarray, obstacles: Obstacles, range_m: float, track_width_m: float, width_margin: str
) -> np.ndarray:
    """Eq. 12 summed over every obstacle, written out literally; the fast version is compared with it."""
    theta_deg = np.asarray(theta_deg, dtype=float)
    if len(obstacles) == 0:
        return np.zeros_like(theta_deg)
    sigma = half_width_deg(obstacles, track_width_m, width_margin)[:, None]
    height = (np.maximum(range_m - obstacles.distance_m, 0.0) * SQRT_E)[:, None]
    diff = obstacles.centre_deg[:, None] - theta_deg[None, :]
    return (height * np.exp(-(diff * diff) / (2.0 * sigma * sigma))).sum(axis=0)


def candidate_headings_deg(cfg: FieldConfig) -> np.ndarray:
    """Candidate headings -window..+window, including 0, relative to the heading [deg]."""
    n = int(round(cfg.window_deg / cfg.resolution_deg))
    return cfg.resolution_deg * np.arange(-n, n + 1)


@dataclass(frozen=True)
class Field:
    """The field over the candidate headings and the heading it picks."""

    theta_deg: np.ndarray
    attractive: np.ndarray
    repulsive: np.ndarray
    total: np.ndarray
    chosen_deg: float
    global_min_deg: float


def _refine(theta: np.ndarray, total: np.ndarray, i: int) -> float:
    """Sub-grid position of the minimum at index i by a parabola through its neighbours."""
    if i <= 0 or i >= len(total) - 1:
        return float(theta[i])
    f0, f1, f2 = total[i - 1], total[i], total[i + 1]
    denom = f0 - 2.0 * f1 + f2
    if denom <= 0:
        return float(theta[i])
    step = theta[1] - theta[0]
    return float(theta[i] + 0.5 * step * (f0 - f2) / denom)


def _nearest_local_index(total: np.ndarray, start: int) -> int:
    """Index reached by walking downhill from ``start`` (ties stop the walk)."""
    left = total[start - 1] if start > 0 else np.inf
    right = total[start + 1] if start < len(total) - 1 else np.inf
    if left >= total[start] and right >= total[start]:
        return start
    if right < left:
        rises = np.diff(total[start:]) >= 0
        return start + (int(np.argmax(rises)) if rises.any() else len(total) - 1 - start)
    rises = np.diff(total[: start + 1][::-1]) >= 0
    return start - (int(np.argmax(rises)) if rises.any() else start)


def evaluate_field(
    kind: AttractiveKind,
    obstacles: Obstacles,
    target_deg: float,
    cfg: FieldConfig,
    range_m: float,
    track_width_m: float,
    theta_deg: np.ndarray | None = None,
) -> Field:
    """Total field (attractive + repulsive) and the heading the selection rule picks.

    ``target_deg`` is the direction the attractive field pulls towards, relative
    to the current heading [deg].
    """
    theta = candidate_headings_deg(cfg) if theta_deg is None else theta_deg
    att = attractive(kind, theta - target_deg, cfg)
    rep = repulsive(theta, obstacles, range_m, track_width_m, cfg.width_margin)
    total = att + rep
    i_global = int(total.argmin())
    global_min = _refine(theta, total, i_global)
    if cfg.minimum_rule == MinimumRule.GLOBAL.value:
        chosen = global_min
    else:
        start = int(np.argmin(np.abs(theta)))
        chosen = _refine(theta, total, _nearest_local_index(total, start))
    return Field(theta, att, rep, total, chosen, global_min)
