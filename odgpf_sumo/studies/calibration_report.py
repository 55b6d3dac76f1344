"""What a calibration search found (studies/calibrate.py): the Pareto front, its figure, the conflicts.

The front is taken over the settings that keep every hard constraint, on the four feature groups
of timing_objective.GROUPS (each group's largest |term|: at most 1 means met). Two groups conflict
when each can be met alone but no evaluated setting meets both.
"""

from __future__ import annotations

from itertools import combinations
from pathlib import Path

import numpy as np

from odgpf_sumo.atomic import atomic_write_text
from odgpf_sumo.config import config_to_toml
from odgpf_sumo.report.plotting import pyplot, save
from odgpf_sumo.studies.calibrate import SPACE, base_config, best, with_params
from odgpf_sumo.studies.timing_objective import FEATURES, GROUPS, MET, meets, reference


def group_misses(record: dict) -> dict[str, float]:
    return {g: max(abs(record["terms"][f.name]) for f in FEATURES if f.group == g) for g in GROUPS}


def pareto_front(records: list[dict]) -> list[dict]:
    """The feasible records no other feasible record beats on every group (ties: the first kept), by score."""
    feasible = [r for r in records if r["feasible"]]
    points = np.array([[group_misses(r)[g] for g in GROUPS] for r in feasible]).reshape(-1, len(GROUPS))
    front, seen = [], set()
    for i, p in enumerate(points):
        dominated = np.any(np.all(points <= p, axis=1) & np.any(points < p, axis=1))
        key = tuple(np.round(p, 9))
        if not dominated and key not in seen:
            seen.add(key)
            front.append(feasible[i])
    return sorted(front, key=lambda r: r["score"])


def conflicts(records: list[dict]) -> list[tuple[str, str, float]]:
    """(group, group, the smallest max of the two's misses) for pairs met alone but not together."""
    feasible = [group_misses(r) for r in records if r["feasible"]]
    if not feasible:
        return []
    alone = {g: min(m[g] for m in feasible) for g in GROUPS}
    out = []
    for a, b in combinations(GROUPS, 2):
        joint = min(max(m[a], m[b]) for m in feasible)
        if alone[a] <= MET and alone[b] <= MET and joint > MET:
            out.append((a, b, joint))
    return out


def misses(record: dict) -> str:
    """The features a setting misses and by how much (in the feature's unit, beyond its tolerance)."""
    _, section_v = reference()
    parts = []
    for f in FEATURES:
        z = record["terms"][f.name]
        if abs(z) > MET:
            value = record["values"][f.name]
            if value != value:  # NaN
                parts.append(f"{f.name} missing")
            else:
                parts.append(f"{f.name} {value:.2f} vs {section_v[f.reference]:.2f} {f.unit} ({z:+.1f} tol.)")
    return "; ".join(parts) or "none"


SHORT = {"scenario.speed_mps": "v [m/s]", "controller.heading_time_constant_s": "τ [s]",
         "vehicle.max_steer_deg": "δmax [°]", "vehicle.max_steer_rate_dps": "δ̇max [°/s]",
         "controller.lookahead_m": "lookahead [m]", "controller.field_period_steps": "field period [steps]",
         "controller.steer_lag_s": "lag [s]", "controller.heading_integral_per_s2": "Ki [1/s²]",
         "controller.heading_derivative": "Kd"}


def chosen_rows(front: list[dict], rows: int = 8, best: dict | None = None) -> list[tuple[str, dict]]:
    """(why, record): the best score, the front's best in each group, then the front by score, each setting once."""
    picked: list[tuple[str, dict]] = [("best score", best)] if best is not None else []
    for g in GROUPS:
        if front:
            picked.append((f"best {g}", min(front, key=lambda r: (group_misses(r)[g], r["score"]))))
    for r in front:
        picked.append(("front", r))
    out: list[tuple[str, dict]] = []
    seen: set[int] = set()
    for why, r in picked:  # the group bests first, then the best scores
        if r["i"] not in seen and len(out) < rows:
            seen.add(r["i"])
            out.append((why, r))
    return sorted(out, key=lambda p: p[1]["score"])


def markdown(front: list[dict], records: list[dict], rows: int = 8) -> str:
    names = [f"{p.section}.{p.key}" for p in SPACE]
    lines = ["| # | " + " | ".join(SHORT.get(n, n) for n in names) + " | " + " | ".join(GROUPS)
             + " | score | misses (value vs paper) |",
             "|---" * (len(names) + len(GROUPS) + 3) + "|"]
    feasible = [r for r in records if r["feasible"]]
    top = min(feasible, key=lambda r: (r["score"], r["i"])) if feasible else None
    for k, (why, r) in enumerate(chosen_rows(front, rows, top), 1):
        g = group_misses(r)
        lines.append(f"| {k} ({why}) | " + " | ".join(f"{r['params'][n]:.3g}" for n in names) + " | "
                     + " | ".join(f"{g[x]:.2f}" for x in GROUPS) + f" | {r['score']:.1f} | {misses(r)} |")
    found = conflicts(records)
    lines += ["", "Group columns: the largest |miss| / tolerance of the group's features (≤ 1: met)."]
    if found:
        lines.append("Conflicting groups (each met by some setting, never both): "
                     + "; ".join(f"{a} and {b} (best joint {j:.2f})" for a, b, j in found) + ".")
    return "\n".join(lines) + "\n"


def figure(front: list[dict], records: list[dict], path: Path, title: str = "") -> None:
    from matplotlib.ticker import NullFormatter, ScalarFormatter  # noqa: PLC0415  (matplotlib: loaded when drawing)

    plt = pyplot()
    feasible = [group_misses(r) for r in records if r["feasible"]]
    fr = [group_misses(r) for r in front]
    pairs = list(combinations(GROUPS, 2))
    fig, axes = plt.subplots(2, 3, figsize=(12, 7.5))
    for ax, (a, b) in zip(axes.flat, pairs):
        ax.scatter([m[a] for m in feasible], [m[b] for m in feasible], s=6, c="0.75", label="feasible settings")
        ax.scatter([m[a] for m in fr], [m[b] for m in fr], s=18, c="tab:red", label="Pareto front")
        ax.axvline(1.0, c="tab:green", lw=0.8)
        ax.axhline(1.0, c="tab:green", lw=0.8)
        ax.set_xscale("log")
        ax.set_yscale("log")
        for axis in (ax.xaxis, ax.yaxis):
            axis.set_major_formatter(ScalarFormatter())
            axis.set_minor_formatter(NullFormatter())
        ax.set_xlabel(f"{a}: max |miss| / tolerance")
        ax.set_ylabel(f"{b}: max |miss| / tolerance")
    axes.flat[0].legend(fontsize=8, loc="upper right")
    fig.suptitle(title or "Timing calibration: the four feature groups pairwise (green: tolerance; met below and left)")
    fig.tight_layout()
    save(fig, path, dpi=110)


def write_report(records: list[dict], out: Path, network: Path, config_path: Path | None, seconds: float,
                 budget: int, seed: int, reading=None) -> list[Path]:
    """pareto.md, pareto.png, best.toml (and paper-timing.toml when a setting meets every feature) in ``out``;
    ``reading``: the search's lateral acceleration (choices.LateralAcceleration; None: the configuration's)."""
    out.mkdir(parents=True, exist_ok=True)
    front = pareto_front(records)
    b = best(records)
    header = (f"budget {budget} evaluations, seed {seed}, {seconds:.0f} s; {len(records)} evaluated, "
              f"{sum(r['feasible'] for r in records)} keep every hard constraint, "
              f"{sum(meets(r) for r in records)} meet every feature\n\n")
    written = [out / "pareto.md", out / "pareto.png", out / "best.toml"]
    atomic_write_text(written[0], header + markdown(front, records))
    figure(front, records, written[1])
    base = base_config(network, config_path, reading)
    flag = f" --lateral-acceleration {reading.value}" if reading is not None else ""
    note = f"# The best setting of `python -m odgpf_sumo.studies.calibrate --budget {budget} --seed {seed}{flag}`.\n"
    atomic_write_text(written[2], config_to_toml(with_params(base, b["params"]), note))
    if meets(b):
        written.append(out / "paper-timing.toml")
        atomic_write_text(written[-1], config_to_toml(with_params(base, b["params"]), note))
    return written
