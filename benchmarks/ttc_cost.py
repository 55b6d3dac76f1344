"""CPU time of one ``core.ttc.ttc_kernel`` call (the per-step time to collision) by number of vehicles.

    python benchmarks/ttc_cost.py

The others are random boxes within 90 m of the ego (the context subscription's radius at the default
lidar range) at 0-15 m/s; the best of seven repeats of 20,000 calls each, ``time.process_time``.
One JSON line per size.
"""

from __future__ import annotations

import argparse
import json
import math
import time

import numpy as np

from odgpf_sumo.core.ttc import ttc_kernel

SIZES = (1, 3, 15, 50, 200)
CALLS = 20_000


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--smoke", action="store_true", help="two sizes, 200 calls, one repeat: checks that it runs")
    smoke = p.parse_args().smoke
    calls, repeats = (200, 1) if smoke else (CALLS, 7)
    rng = np.random.default_rng(0)
    for n in SIZES[:2] if smoke else SIZES:
        r, a = 90.0 * np.sqrt(rng.uniform(0, 1, n)), rng.uniform(-math.pi, math.pi, n)
        args = (np.ascontiguousarray(r * np.cos(a)), np.ascontiguousarray(r * np.sin(a)),
                rng.uniform(-math.pi, math.pi, n), np.full(n, 4.79), np.full(n, 2.16), rng.uniform(0, 15, n),
                np.zeros(n))
        ttc_kernel(0.0, 0.0, 0.0, 2.395, 1.08, 5.0, 0.0, *args, 10.0)  # compiled or loaded
        best = math.inf
        for _ in range(repeats):
            t0 = time.process_time()
            for _ in range(calls):
                ttc_kernel(0.0, 0.0, 0.0, 2.395, 1.08, 5.0, 0.0, *args, 10.0)
            best = min(best, (time.process_time() - t0) / calls * 1e6)
        print(json.dumps({"kind": "ttc_kernel", "vehicles": n, "us_per_call": round(best, 3)}), flush=True)


if __name__ == "__main__":
    main()
