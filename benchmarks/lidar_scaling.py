"""How the lidar scan (rays + clustering) and the field scale with boxes, resolution and obstacles.

Random scenes of car-sized boxes 4-68 m around the sensor (all within the
70 m range), timed in a hot loop: each scene ``number`` calls, best of
``repeat``, then the median over scenes. The fast code is timed against the
straightforward reference on the same scenes. Run alone:

    python benchmarks/lidar_scaling.py [--figure scaling.png]
    python benchmarks/lidar_scaling.py --smoke      # seconds: toy sizes, the figure into a temporary folder
"""

from __future__ import annotations

import argparse
import json
import math
import statistics
import sys
import tempfile
import timeit
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

from odgpf_sumo.config import AttractiveKind, FieldConfig, LidarConfig  # noqa: E402  (after the sys.path insert)
from odgpf_sumo.core.geometry import Boxes  # noqa: E402  (after the sys.path insert)
from odgpf_sumo.core.lidar import Detections, Lidar  # noqa: E402  (after the sys.path insert)
from odgpf_sumo.core.potential import candidate_headings_deg, evaluate_field  # noqa: E402  (after the sys.path insert)
from odgpf_sumo.core.reference import (  # noqa: E402  (after the sys.path insert)
    attractive_reference,
    cast_rays_reference,
    cluster_returns_reference,
    repulsive_reference,
)

CAR_LENGTH_M, CAR_WIDTH_M = 4.79, 2.16


def random_scene(rng: np.random.Generator, n_boxes: int) -> Boxes:
    """``n_boxes`` cars at 4-68 m from the origin in random directions and yaws."""
    r = rng.uniform(4.0, 68.0, n_boxes)
    a = rng.uniform(-math.pi, math.pi, n_boxes)
    return Boxes.of(r * np.cos(a), r * np.sin(a), rng.uniform(-math.pi, math.pi, n_boxes),
                    np.full(n_boxes, CAR_LENGTH_M), np.full(n_boxes, CAR_WIDTH_M))


def _best_us(fn, number: int, repeat: int) -> float:
    return min(timeit.repeat(fn, number=number, repeat=repeat)) / number * 1e6


def time_scan(lidar: Lidar, scenes: list[Boxes], number: int, repeat: int) -> dict[str, float]:
    """Median per-scan time [us] of the fast scan and of the reference (rays + clustering)."""
    full = lidar.fov_deg >= 360.0

    def reference(boxes):
        ranges = cast_rays_reference((0.0, 0.0), 0.0, lidar.angles_deg, boxes, lidar.range_m)
        return cluster_returns_reference(lidar.angles_deg, ranges, lidar.range_m, lidar.resolution_deg,
                                         lidar.cluster_gap_m, full)

    fast = [_best_us(lambda b=b: lidar.scan(0.0, 0.0, 0.0, b), number, repeat) for b in scenes]
    rays = [_best_us(lambda b=b: lidar.ranges(0.0, 0.0, 0.0, b), number, repeat) for b in scenes]
    ref = [_best_us(lambda b=b: reference(b), number, repeat) for b in scenes]
    clusters = [len(lidar.scan(0.0, 0.0, 0.0, b)) for b in scenes]
    return {"fast_scan_us": statistics.median(fast), "fast_rays_us": statistics.median(rays),
            "reference_scan_us": statistics.median(ref), "clusters_mean": float(np.mean(clusters))}


def scaling_vs_boxes(counts=(1, 2, 5, 10, 20, 50, 100), resolution_deg=0.5, scenes=12, number=30, repeat=5, seed=0):
    """One row per box count at the given resolution (360 deg field of view)."""
    rng = np.random.default_rng(seed)
    lidar = Lidar.from_config(LidarConfig(resolution_deg=resolution_deg))
    rows = []
    for n in counts:
        row = {"kind": "lidar_vs_boxes", "boxes": n, "resolution_deg": resolution_deg,
               "beams": int(lidar.angles_deg.size)}
        row.update(time_scan(lidar, [random_scene(rng, n) for _ in range(scenes)], number, repeat))
        rows.append(row)
    return rows


def scaling_vs_resolution(resolutions=(2.0, 1.0, 0.5, 0.25, 0.1), boxes=20, scenes=12, number=30, repeat=5, seed=1):
    """One row per angular resolution with ``boxes`` boxes in range."""
    rng = np.random.default_rng(seed)
    scene_list = [random_scene(rng, boxes) for _ in range(scenes)]
    rows = []
    for res in resolutions:
        lidar = Lidar.from_config(LidarConfig(resolution_deg=res))
        row = {"kind": "lidar_vs_resolution", "boxes": boxes, "resolution_deg": res,
               "beams": int(lidar.angles_deg.size)}
        row.update(time_scan(lidar, scene_list, number, repeat))
        rows.append(row)
    return rows


def field_vs_obstacles(counts=(0, 1, 2, 5, 10, 20), scenes=12, number=30, repeat=5, seed=2):
    """Time of evaluate_field (modified function, 1201 candidate headings) against the literal sum."""
    rng = np.random.default_rng(seed)
    cfg = FieldConfig()
    theta = candidate_headings_deg(cfg)
    kind = AttractiveKind.MODIFIED
    rows = []
    for k in counts:
        fast, ref = [], []
        for _ in range(scenes):
            obs = Detections(rng.uniform(3.0, 68.0, k), rng.uniform(2.0, 30.0, k), rng.uniform(-180.0, 180.0, k))

            def reference(obs=obs):
                total = attractive_reference(kind, theta - 3.0, cfg) + repulsive_reference(
                    theta, obs, 70.0, 2.027, cfg.width_margin)
                return int(np.argmin(total))

            fast.append(_best_us(lambda obs=obs: evaluate_field(kind, obs, 3.0, cfg, 70.0, 2.027, theta),
                                 number, repeat))
            ref.append(_best_us(reference, number, repeat))
        rows.append({"kind": "field_vs_obstacles", "obstacles": k, "headings": int(theta.size),
                     "fast_field_us": statistics.median(fast), "reference_field_us": statistics.median(ref)})
    return rows


def write_figure(rows: list[dict], path: Path) -> Path:
    """Two panels: scan time against boxes, and against beams."""
    import matplotlib  # noqa: PLC0415  (matplotlib: loaded for --figure only)

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt  # noqa: PLC0415  (after choosing the Agg backend)
    import matplotlib.ticker  # noqa: PLC0415  (used as matplotlib.ticker)

    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    for ax, kind, x, label in ((axes[0], "lidar_vs_boxes", "boxes", "boxes in range"),
                               (axes[1], "lidar_vs_resolution", "beams", "beams per scan (360 deg)")):
        sel = [r for r in rows if r["kind"] == kind]
        xs = [r[x] for r in sel]
        ax.plot(xs, [r["fast_scan_us"] for r in sel], "o-", label="fast scan (rays + clustering)")
        ax.plot(xs, [r["fast_rays_us"] for r in sel], "s--", label="fast rays only")
        ax.plot(xs, [r["reference_scan_us"] for r in sel], "^-", label="reference (every beam x every box)")
        ax.axhline(100.0, color="0.5", lw=0.8, ls=":", label="target 100 us")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xticks(xs)
        ax.set_xticklabels([str(v) for v in xs])
        ax.xaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
        ax.set_xlabel(label)
        ax.set_ylabel("time per scan [us]")
        ax.grid(alpha=0.3, which="both")
    axes[0].set_title("0.5 deg resolution (720 beams)")
    axes[1].set_title("20 boxes in range")
    axes[0].legend(fontsize=8)
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


SMOKE = {"scenes": 2, "number": 2, "repeat": 1}
"""``--smoke``'s sizes: each table's rows at two scenes, two calls, one repeat."""


def all_rows(passes: int = 2, smoke: bool = False) -> list[dict]:
    """Every table, measured ``passes`` times; each time is the smallest over the passes (``smoke``: toy
    sizes, to check that the code runs).

    A second pass costs little and keeps one disturbed moment of a shared
    machine out of the tables (the scenes are the same in every pass).
    """
    best: list[dict] = []
    for _ in range(passes):
        sizes = SMOKE if smoke else {}
        rows = (scaling_vs_boxes(counts=(1, 5), **sizes) if smoke else scaling_vs_boxes()) + \
            (scaling_vs_resolution(resolutions=(2.0, 0.5), **sizes) if smoke else scaling_vs_resolution()) + \
            (field_vs_obstacles(counts=(0, 2), **sizes) if smoke else field_vs_obstacles())
        if not best:
            best = rows
            continue
        for kept, row in zip(best, rows):
            for key, value in row.items():
                if key.endswith("_us"):
                    kept[key] = min(kept[key], value)
    for row in best:
        row["passes"] = passes
    return best


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--figure", type=Path, help="write the scaling figure (PNG) here")
    p.add_argument("--smoke", action="store_true", help="toy sizes, one pass, the figure into a temporary folder")
    args = p.parse_args(argv)
    rows = all_rows(passes=1, smoke=True) if args.smoke else all_rows()
    for row in rows:
        print(json.dumps(row))
    if args.smoke:
        with tempfile.TemporaryDirectory(prefix="odgpf-smoke-") as tmp:
            print(f"figure: {write_figure(rows, Path(tmp) / 'scaling.png')} (smoke, removed)", file=sys.stderr)
    elif args.figure:
        print(f"figure: {write_figure(rows, args.figure)}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
