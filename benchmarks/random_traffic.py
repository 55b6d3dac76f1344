"""Seeded surrounding traffic for the benchmarks, made with SUMO's own randomTrips.py.

Each of ``n_vehicles`` vehicles departs within the first ``depart_window_s``
seconds on a long route (``intermediate`` random way points), so that after the
window the network holds about ``n_vehicles`` vehicles for the rest of the run.
Sources, destinations and way points are weighted towards ``centre_xy`` (a
Gaussian of ``scale_m`` over a floor), which puts many vehicles within lidar
range of an ego driving there. Everything is written into ``out_dir``.

This lives in benchmarks/ on purpose: the package's own traffic support is a
separate piece of work.
"""

from __future__ import annotations

import math
import os
import subprocess
import sys
from pathlib import Path

WEIGHT_FLOOR = 0.05
"""Relative weight of an edge far from the centre (1.0 at the centre)."""


def sumo_tools_dir() -> Path:
    """``tools/`` of the installed eclipse-sumo wheel (holds randomTrips.py)."""
    import sumo

    return Path(sumo.SUMO_HOME) / "tools"


def edge_weights(net_file: Path, centre_xy: tuple[float, float], scale_m: float) -> dict[str, float]:
    """Weight of every drivable edge: floor + exp(-(d / scale)^2), d from the edge's midpoint to the centre [m]."""
    import sumolib

    net = sumolib.net.readNet(str(net_file))
    weights = {}
    for edge in net.getEdges():
        if edge.getFunction() == "internal" or not edge.allows("passenger"):
            continue
        shape = edge.getShape()
        mx = 0.5 * (shape[0][0] + shape[-1][0])
        my = 0.5 * (shape[0][1] + shape[-1][1])
        d = math.hypot(mx - centre_xy[0], my - centre_xy[1])
        weights[edge.getID()] = WEIGHT_FLOOR + math.exp(-((d / scale_m) ** 2))
    return weights


def write_weight_files(prefix: Path, weights: dict[str, float], end_s: float) -> None:
    """randomTrips' --weights-prefix files (.src/.dst/.via.xml, edgedata format), one weight for all three."""
    lines = ["<edgedata>", f'    <interval id="weights" begin="0" end="{end_s:.1f}">']
    lines += [f'        <edge id="{edge}" value="{100.0 * w:.4f}"/>' for edge, w in sorted(weights.items())]
    lines += ["    </interval>", "</edgedata>", ""]
    text = "\n".join(lines)
    for suffix in (".src.xml", ".dst.xml", ".via.xml"):
        Path(f"{prefix}{suffix}").write_text(text)


def generate_trips(
    net_file: Path,
    out_dir: Path,
    n_vehicles: int,
    seed: int,
    centre_xy: tuple[float, float],
    depart_window_s: float = 100.0,
    intermediate: int = 12,
    scale_m: float = 250.0,
) -> Path:
    """Write ``n_vehicles`` seeded trips with randomTrips.py into ``out_dir``; return the trips file.

    SUMO routes the trips (and their way points) itself when they depart, so no
    duarouter run is needed. The same arguments give the same file.
    """
    if n_vehicles < 1:
        raise ValueError("n_vehicles must be at least 1")
    out_dir.mkdir(parents=True, exist_ok=True)
    prefix = out_dir / f"weights_{n_vehicles}"
    write_weight_files(prefix, edge_weights(net_file, centre_xy, scale_m), depart_window_s)
    trips = out_dir / f"traffic_{n_vehicles}_seed{seed}.trips.xml"
    period = depart_window_s / n_vehicles
    cmd = [
        sys.executable, str(sumo_tools_dir() / "randomTrips.py"),
        "-n", str(net_file), "-o", str(trips),
        "--seed", str(seed), "--begin", "0", "--end", repr(depart_window_s), "--period", repr(period),
        "--weights-prefix", str(prefix), "--intermediate", str(intermediate),
        "--random-departpos", "--min-distance", "200", "--prefix", "bg",
    ]
    env = dict(os.environ)
    import sumo

    env["SUMO_HOME"] = str(sumo.SUMO_HOME)
    done = subprocess.run(cmd, capture_output=True, text=True, env=env, cwd=out_dir)
    if done.returncode != 0 or not trips.exists():
        raise RuntimeError(f"randomTrips.py failed: {done.stderr.strip()[-500:]}")
    return trips
