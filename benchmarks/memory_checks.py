"""Memory of the co-simulation: tracemalloc peak per episode, process RSS, and growth with run length.

Used by step_overhead.py; ``bench`` is its ``Bench``.
"""

from __future__ import annotations

import json
import math
import sys
import tempfile
import tracemalloc
from dataclasses import replace
from pathlib import Path

import numpy as np

from odgpf_sumo.config import AttractiveKind
from odgpf_sumo.sim.metrics import TIMESERIES_COLUMNS


def _rss_kib() -> dict[str, int]:
    out = {}
    with open("/proc/self/status") as f:
        for line in f:
            if line.startswith(("VmRSS:", "VmHWM:")):
                key, value = line.split(":")
                out[key] = int(value.split()[0])
    return out


def memory_peak(bench, name: str, args: list[str]) -> dict:
    """tracemalloc peak of one episode (linear function), and the process RSS around it."""
    before = _rss_kib()
    tracemalloc.start()
    base = tracemalloc.get_traced_memory()[0]
    tracemalloc.reset_peak()
    _, _, steps, result = bench.cosim(args, AttractiveKind.LINEAR)
    current, peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    del result
    after = _rss_kib()
    return {"kind": "memory_peak", "level": name, "steps": steps, "traced_peak_kib": round((peak - base) / 1024, 1),
            "traced_held_after_kib": round((current - base) / 1024, 1),
            "rss_before_kib": before.get("VmRSS"), "rss_after_kib": after.get("VmRSS"),
            "rss_peak_kib": after.get("VmHWM")}


def memory_growth(bench, args: list[str], run_lengths_s: tuple[float, float] = (30.0, 120.0)) -> dict:
    """Traced memory sampled every 100 steps in long episodes (ego at 0.5 m/s, until max_time).

    Two run lengths: the recorder holds max_steps rows from the start, so traced
    memory should stay flat while running, and the peaks should differ by the
    recorded rows only (the preallocated block and the copy handed back).
    """
    out = {"kind": "memory_growth"}
    peaks = {}
    for max_time in run_lengths_s:
        cfg = replace(bench.config, scenario=replace(bench.config.scenario, speed_mps=0.5, max_time_s=max_time))
        samples = np.zeros((int(max_time / bench.dt) // 100 + 2, 2))  # allocated before tracing starts
        filled = [0]
        tracemalloc.start()
        base = tracemalloc.get_traced_memory()[0]
        tracemalloc.reset_peak()

        def on_step(k, samples=samples, filled=filled):
            if k % 100 == 0 and filled[0] < samples.shape[0]:
                samples[filled[0]] = (k, tracemalloc.get_traced_memory()[0] - base)
                filled[0] += 1

        _, _, steps, result = bench.cosim(args, AttractiveKind.LINEAR, cfg, on_step)
        peaks[max_time] = (steps, tracemalloc.get_traced_memory()[1] - base)
        tracemalloc.stop()
        ks, vs = samples[1:filled[0], 0], samples[1:filled[0], 1]  # skip the first sample: warm-up allocations
        slope = float(np.polyfit(ks, vs, 1)[0]) if ks.size >= 2 else math.nan
        out[f"steps_{int(max_time)}s"] = steps
        out[f"traced_bytes_per_step_{int(max_time)}s"] = round(slope, 2)
        first_last = [round(vs[0] / 1024, 1), round(vs[-1] / 1024, 1)] if vs.size else []
        out[f"traced_kib_first_last_{int(max_time)}s"] = first_last
        del result
    (s_short, p_short), (s_long, p_long) = peaks[run_lengths_s[0]], peaks[run_lengths_s[1]]
    row_bytes = len(TIMESERIES_COLUMNS) * 8
    out["peak_difference_kib"] = round((p_long - p_short) / 1024, 1)
    out["recorded_rows_difference_kib"] = round(2 * (s_long - s_short) * row_bytes / 1024, 1)
    out["note"] = "recorded rows = 2 x (steps difference) x columns x 8 B: the preallocated block and the copy returned"
    return out


def _smoke() -> int:
    """``--smoke``: one tracemalloc pass and two short run-length passes, at the paper level (no traffic), in
    seconds."""
    sys.path.insert(0, str(Path(__file__).resolve().parent))
    from step_overhead import LEVELS, Bench, memory_growth, memory_peak  # noqa: PLC0415  (import cycle)

    with tempfile.TemporaryDirectory(prefix="odgpf-smoke-") as tmp:
        bench = Bench(0, Path(tmp))
        try:
            args, _ = bench.level_args(LEVELS["paper"])
            print(json.dumps(memory_peak(bench, "paper", args)))
            print(json.dumps(memory_growth(bench, args, run_lengths_s=(3.0, 6.0))))
        finally:
            bench.sim.close()
    return 0


if __name__ == "__main__":
    import argparse

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0] + " (a module of step_overhead.py)")
    parser.add_argument("--smoke", action="store_true", required=True,
                        help="run its functions once at toy sizes (CI: tests/test_benchmarks_smoke.py)")
    parser.parse_args()
    raise SystemExit(_smoke())
