"""The Obstacle-Dependent Gaussian Potential Field (paper, Eqs. 6-12).

All angles are degrees, counter-clockwise positive, relative to the vehicle's
heading. The attractive functions take the angle between a candidate heading
and the target direction, |Delta theta_i|, in degrees, as the paper's constants
(gamma_l = 1.8 per degree, ...) require.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Callable, NamedTuple

import numpy as np

from odgpf_sumo.config import AttractiveKind, FieldConfig, MinimumRule, TieSide, WidthMargin
from odgpf_sumo.core import minimum
from odgpf_sumo.core.jit import composite, kernel
from odgpf_sumo.core.lidar import Detections
from odgpf_sumo.core.minimum import choose_from

SQRT_E = math.exp(0.5)
"""The exp(1/2) factor of Eq. 12."""


_KIND_CODE = {AttractiveKind.LINEAR: 0, AttractiveKind.PARABOLA: 1, AttractiveKind.EXPONENTIAL: 2,
              AttractiveKind.MODIFIED: 3}
"""The kernels' integer code of each attractive function."""


ANCHOR_EVERY = 32
"""On a uniform grid the exponentials are stepped by multiplication (gamma^(x + d) = gamma^x gamma^d,
exp(s (u + d)^2) = exp(s u^2) exp(s (2 u d + d^2)), ...) and taken exactly by ``exp`` at every
ANCHOR_EVERY-th heading, so rounding cannot build up over more than that many steps (a relative
error below 1e-13; tests/test_potential_fast.py holds it to the literal equations)."""


@kernel
def uniform_step(theta_deg: np.ndarray) -> float:
    """The spacing of ``theta_deg`` if it is ascending and uniform to rounding, else 0."""
    n = theta_deg.shape[0]
    if n < 2:
        return 0.0
    step: float = theta_deg[1] - theta_deg[0]
    if not step > 0.0:
        return 0.0
    tol = 8.0 * np.finfo(np.float64).eps * max(abs(theta_deg[0]), abs(theta_deg[n - 1]), step)
    for i in range(1, n - 1):
        if abs(theta_deg[i + 1] - theta_deg[i] - step) > tol:
            return 0.0
    return step


@kernel
def _add_power(theta_deg: np.ndarray, target_deg: float, ln_gamma: float, step: float, out: np.ndarray) -> None:
    """out += gamma^|theta - target| (Eqs. 8-9), stepped by multiplication where ``step`` > 0."""
    up, down = math.exp(step * ln_gamma), math.exp(-step * ln_gamma)
    value = 0.0
    side = -1
    for i in range(theta_deg.shape[0]):
        x = theta_deg[i] - target_deg
        new_side = 1 if x >= 0.0 else 0
        if step == 0.0 or i % ANCHOR_EVERY == 0 or new_side != side:
            value = math.exp(abs(x) * ln_gamma)
        else:
            value *= up if new_side == 1 else down
        side = new_side
        out[i] += value


# The built-in attractive functions: each a small kernel (theta, target, a, b, step, out) that writes its
# values at |theta - target| into ``out``, with its two constants a, b from ``BuiltinAttractive.constants``.

@kernel
def _linear_into(theta_deg: np.ndarray, target_deg: float, g_lin: float, _b: float, _step: float,
                 out: np.ndarray) -> None:
    """Eq. 6: gamma_l |x|."""
    for i in range(theta_deg.shape[0]):
        out[i] = g_lin * abs(theta_deg[i] - target_deg)


@kernel
def _parabola_into(theta_deg: np.ndarray, target_deg: float, g_par: float, _b: float, _step: float,
                   out: np.ndarray) -> None:
    """Eq. 7: gamma_p x^2."""
    for i in range(theta_deg.shape[0]):
        a = abs(theta_deg[i] - target_deg)
        out[i] = g_par * a * a


@kernel
def _exponential_into(theta_deg: np.ndarray, target_deg: float, ln_exp: float, _b: float, step: float,
                      out: np.ndarray) -> None:
    """Eq. 8: gamma_e^|x| as exp(|x| ln gamma_e) (``_add_power``)."""
    out[:] = 0.0
    _add_power(theta_deg, target_deg, ln_exp, step, out)


@kernel
def _modified_into(theta_deg: np.ndarray, target_deg: float, gamma_modified_linear: float,
                   ln_gamma_modified_exponential: float, step: float, out: np.ndarray) -> None:
    """Eq. 9: gamma_modified_linear |x| + gamma_modified_exponential^|x| (the paper's gamma_cl, gamma_ce)."""
    for i in range(theta_deg.shape[0]):
        out[i] = gamma_modified_linear * abs(theta_deg[i] - target_deg)
    _add_power(theta_deg, target_deg, ln_gamma_modified_exponential, step, out)


class BuiltinAttractive(NamedTuple):
    """A built-in attractive function: its kernel and how its two constants come from the FieldConfig."""

    kernel: Callable[[np.ndarray, float, float, float, float, np.ndarray], None]
    """(theta [deg], target [deg], a, b, uniform_step(theta), out): the values at |theta - target| into out."""
    constants: Callable[[FieldConfig], tuple[float, float]]
    """(a, b) of ``kernel`` for a configuration."""


BUILTIN_ATTRACTIVE: dict[AttractiveKind, BuiltinAttractive] = {
    AttractiveKind.LINEAR: BuiltinAttractive(_linear_into, lambda cfg: (cfg.gamma_linear, 0.0)),
    AttractiveKind.PARABOLA: BuiltinAttractive(_parabola_into, lambda cfg: (cfg.gamma_parabola, 0.0)),
    AttractiveKind.EXPONENTIAL: BuiltinAttractive(_exponential_into,
                                                  lambda cfg: (math.log(cfg.gamma_exponential), 0.0)),
    AttractiveKind.MODIFIED: BuiltinAttractive(_modified_into, lambda cfg: (cfg.gamma_modified_linear,
                                                                            math.log(cfg.gamma_modified_exponential))),
}
"""Each built-in function's kernel and constants: a new built-in is one kernel and one entry here (and its
AttractiveKind, constants and oracle, docs/architecture.md "Where to add what")."""


def builtin(kind: AttractiveKind) -> BuiltinAttractive:
    """The built-in ``kind``'s kernel and constants; ValueError for anything else."""
    if kind not in BUILTIN_ATTRACTIVE:
        raise ValueError(f"unknown attractive function {kind!r}")
    return BUILTIN_ATTRACTIVE[kind]


def builtin_attractive(kind: AttractiveKind, cfg: FieldConfig, theta_deg: np.ndarray, target_deg: float) -> np.ndarray:
    """The built-in ``kind`` at |theta - target| for candidate headings ``theta_deg`` [deg] (its kernel, the values
    the step uses)."""
    theta = np.ascontiguousarray(theta_deg, dtype=float)
    entry = builtin(kind)
    out = np.empty_like(theta)
    entry.kernel(theta, float(target_deg), *entry.constants(cfg), uniform_step(theta), out)
    return out


def attractive(kind: AttractiveKind, delta_deg: np.ndarray, cfg: FieldConfig) -> np.ndarray:
    """Attractive potential of Eqs. 6-9 at angles ``delta_deg`` from the target [deg]."""
    delta = np.ascontiguousarray(delta_deg, dtype=float)
    return builtin_attractive(kind, cfg, delta.reshape(-1), 0.0).reshape(delta.shape)


NEGLIGIBLE_REPULSION = 1e-12
"""A Gaussian term below this at a candidate heading is left out of the sum (it is never computed)."""


def width_margin_m(track_width_m: float, width_margin: WidthMargin) -> float:
    """The margin of Eq. 10 [m]: the track width T (FULL_TRACK) or T/2 (HALF_TRACK).

    sigma_k = atan((d_k tan(phi_k / 2) + margin) / d_k): the paper's text garbles
    Eq. 10; FULL_TRACK reproduces Table I, HALF_TRACK is Fig. 3's words
    (``reference.half_width_deg`` writes it out).
    """
    return track_width_m if WidthMargin(width_margin) is WidthMargin.FULL_TRACK else 0.5 * track_width_m


@kernel
def repulsive_into(theta_deg: np.ndarray, distance_m: np.ndarray, sweep_deg: np.ndarray, centre_deg: np.ndarray,
                   range_m: float, margin_m: float, step: float, out: np.ndarray) -> None:
    """Eq. 12 into ``out``, leaving out terms below NEGLIGIBLE_REPULSION (never computed); each
    Gaussian stepped by multiplication from its exact value at every ANCHOR_EVERY-th heading
    where ``step`` > 0 (``theta_deg`` ascending and uniform; see ``uniform_step``)."""
    out[:] = 0.0
    g = np.empty(theta_deg.shape[0] // ANCHOR_EVERY + 1)  # per block: the Gaussian, g(u + step) / g(u)
    ratio = np.empty_like(g)
    for k in range(distance_m.shape[0]):
        d = distance_m[k]
        height = max(range_m - d, 0.0) * SQRT_E
        if not height >= NEGLIGIBLE_REPULSION:
            continue
        sigma = math.degrees(math.atan(math.tan(math.radians(0.5 * sweep_deg[k])) + margin_m / max(d, 1e-3)))
        scale = -0.5 / (sigma * sigma)
        # height * exp(scale u^2) >= NEGLIGIBLE_REPULSION only for |u| <= reach
        reach = math.sqrt(math.log(NEGLIGIBLE_REPULSION / height) / scale)
        c = centre_deg[k]
        if step == 0.0:  # any grid: every heading, exactly
            for i in range(theta_deg.shape[0]):
                u = theta_deg[i] - c
                if abs(u) <= reach:
                    out[i] += height * math.exp(scale * u * u)
            continue
        lo = np.searchsorted(theta_deg, c - reach, side="left")
        hi = np.searchsorted(theta_deg, c + reach, side="right")
        if hi <= lo:
            continue
        growth = math.exp(2.0 * scale * step * step)  # how the ratio g(u + step) / g(u) changes per step
        # each ANCHOR_EVERY-long block's own product chain, from its exact anchor; the blocks are independent,
        # so the chains are advanced side by side (the same multiplications per heading, in the same order,
        # without one chain's latency between two headings)
        blocks = (hi - lo + ANCHOR_EVERY - 1) // ANCHOR_EVERY
        for j in range(blocks):
            u = theta_deg[lo + j * ANCHOR_EVERY] - c
            g[j] = math.exp(scale * u * u)
            ratio[j] = math.exp(scale * (2.0 * u * step + step * step))  # g(u + step) / g(u)
        full = (hi - lo) // ANCHOR_EVERY
        for t in range(ANCHOR_EVERY):
            for j in range(full):
                i = lo + j * ANCHOR_EVERY + t
                out[i] += height * g[j]
                g[j] *= ratio[j]
                ratio[j] *= growth
        j = full
        for i in range(lo + full * ANCHOR_EVERY, hi):  # the last, shorter block
            out[i] += height * g[j]
            g[j] *= ratio[j]
            ratio[j] *= growth


def repulsive(
    theta_deg: np.ndarray, obstacles: Detections, range_m: float, track_width_m: float, width_margin: WidthMargin
) -> np.ndarray:
    """Repulsive potential of Eq. 12 at candidate headings ``theta_deg``.

    Each obstacle adds a Gaussian of height (d_max - d_k) exp(1/2) (Eq. 11) centred
    on theta_k with standard deviation sigma_k (Eq. 10, ``width_margin_m``). A term that
    would be below NEGLIGIBLE_REPULSION at a heading (far from the obstacle's
    centre, e.g. an obstacle behind) is left out, so each heading's sum differs
    from the full one by less than that per obstacle.
    """
    theta = np.ascontiguousarray(theta_deg, dtype=float)
    out = np.empty_like(theta)
    repulsive_into(theta, obstacles.distance_m, obstacles.sweep_deg, obstacles.centre_deg, float(range_m),
                    width_margin_m(track_width_m, width_margin), uniform_step(theta), out)
    return out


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


class FieldArgs(NamedTuple):
    """The field kernel's arguments that stay the same for a run."""

    theta: np.ndarray
    """Candidate headings relative to the heading, ascending [deg]."""
    step: float
    """``uniform_step(theta)`` [deg]."""
    range_m: float
    """d_max of Eq. 11 [m]."""
    margin_m: float
    """Eq. 10's margin [m] (``width_margin_m``)."""
    nearest_local: bool
    """MinimumRule.NEAREST_LOCAL rather than GLOBAL."""
    tie_left: bool
    """Tied minima go to the left (``minimum._prefer``; FieldConfig.tie_side not RIGHT)."""

    @staticmethod
    def of(cfg: FieldConfig, range_m: float, track_width_m: float, theta_deg: np.ndarray | None = None) -> "FieldArgs":
        theta = candidate_headings_deg(cfg) if theta_deg is None else np.ascontiguousarray(theta_deg, dtype=float)
        return FieldArgs(theta, float(uniform_step(theta)), float(range_m),
                         width_margin_m(track_width_m, cfg.width_margin), cfg.minimum_rule is not MinimumRule.GLOBAL,
                         cfg.tie_side is not TieSide.RIGHT)


@composite(minimum)
def field_kernel(att: np.ndarray, target_deg: float, distance_m: np.ndarray, sweep_deg: np.ndarray,
                 centre_deg: np.ndarray, extra: np.ndarray, args: FieldArgs, rep: np.ndarray,
                 total: np.ndarray) -> tuple[float, float]:
    """The one field kernel: (the heading the rule picks, the global minimum) [deg], with the repulsive field
    (the obstacles' Eq. 12, then ``extra``: the other repulsive pieces summed per heading, zeros if none)
    into ``rep`` and att + rep into ``total``.

    ``att``: the attractive values at the candidate headings ``args.theta`` (a built-in's kernel or a user's
    function, the same path for both); ``target_deg`` breaks ties (``minimum._prefer``)."""
    theta = args.theta
    repulsive_into(theta, distance_m, sweep_deg, centre_deg, args.range_m, args.margin_m, args.step, rep)
    n = theta.shape[0]
    lowest = 0
    for i in range(n):
        rep[i] += extra[i]
        total[i] = att[i] + rep[i]
        if total[i] < total[lowest]:
            lowest = i
    return choose_from(theta, total, lowest, target_deg, args.nearest_local, args.tie_left)


def field_from_attractive(
    attractive_values: np.ndarray,
    obstacles: Detections,
    cfg: FieldConfig,
    range_m: float,
    track_width_m: float,
    theta_deg: np.ndarray,
    target_deg: float,
    extra: np.ndarray | None = None,
) -> Field:
    """Total field (the attractive values given at each of ``theta_deg`` + repulsive) and the heading the
    selection rule picks (``field_kernel``); ``extra``: one repulsive value more per heading (None: none)."""
    args = FieldArgs.of(cfg, range_m, track_width_m, theta_deg)
    att = np.ascontiguousarray(attractive_values, dtype=float)
    n = args.theta.shape[0]
    rep, total = np.empty(n), np.empty(n)
    extra = np.zeros(n) if extra is None else np.ascontiguousarray(extra, dtype=float)
    chosen, global_min = field_kernel(att, float(target_deg), obstacles.distance_m, obstacles.sweep_deg,
                                      obstacles.centre_deg, extra, args, rep, total)
    return Field(args.theta, att, rep, total, float(chosen), float(global_min))


def evaluate_field(
    kind: AttractiveKind,
    obstacles: Detections,
    target_deg: float,
    cfg: FieldConfig,
    range_m: float,
    track_width_m: float,
    theta_deg: np.ndarray | None = None,
    extra: np.ndarray | None = None,
) -> Field:
    """``field_from_attractive`` with the built-in ``kind``'s values (``builtin_attractive``).

    ``target_deg`` is the direction the attractive field pulls towards, relative
    to the current heading [deg].
    """
    theta = candidate_headings_deg(cfg) if theta_deg is None else np.ascontiguousarray(theta_deg, dtype=float)
    return field_from_attractive(builtin_attractive(kind, cfg, theta, target_deg), obstacles, cfg, range_m,
                                 track_width_m, theta, target_deg, extra)
