"""CPU time of one ``Perception.step`` (the sensor, the attractive values, the field and the choice) per
attractive function, for comparing two code trees (alternate them: A, B, A, B).

    PYTHONPATH=$PWD python benchmarks/perception_step.py
    PYTHONPATH=/path/to/other/checkout python benchmarks/perception_step.py

A paper-like scene: three boxes around the ego (one ahead, one beside, one behind), 720 beams, 1201 candidate
headings, the default configuration; the four built-ins and a user function (0.3 |x|^1.5, docs/api.md's
``steep``). Best of seven repeats of 20,000 steps each, ``time.process_time``; one JSON line. Uses only
``Perception.of``, ``Perception.step`` and ``resolve_functions``, which 1be209d has too.
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path

import numpy as np

import odgpf_sumo
from odgpf_sumo.config import AttractiveKind, Config
from odgpf_sumo.core.functions import resolve_functions
from odgpf_sumo.core.geometry import Boxes
from odgpf_sumo.core.perception import Perception

try:  # the core takes its sections since 421bef4; older trees take the whole Config
    from odgpf_sumo.core.sections import CoreSections

    def _sections(config: Config):
        return CoreSections.of(config)
except ImportError:
    def _sections(config: Config):
        return config


def steep(delta_deg: np.ndarray) -> np.ndarray:
    return 0.3 * delta_deg ** 1.5


def best_us(f, calls: int = 20_000, repeats: int = 7) -> float:
    f()
    best = float("inf")
    for _ in range(repeats):
        t0 = time.process_time()
        for _ in range(calls):
            f()
        best = min(best, (time.process_time() - t0) / calls * 1e6)
    return round(best, 2)


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--smoke", action="store_true", help="linear and the user function, 50 steps, one repeat")
    smoke = p.parse_args().smoke
    others = Boxes.of(np.array([20.0, 35.0, -10.0]), np.array([0.5, 3.5, -3.2]), np.array([0.0, 0.1, 0.0]),
                      np.array([4.79, 4.5, 4.5]), np.array([2.16, 1.8, 1.8]))
    out = {}
    kinds = [AttractiveKind.LINEAR] if smoke else list(AttractiveKind)
    for function in kinds + list(resolve_functions([steep])):
        p = Perception.of(function, _sections(Config()))
        name = function.value if isinstance(function, AttractiveKind) else function.name
        out[name] = best_us(lambda: p.step(0.1, 0.2, 0.01, others, 3.0), *((50, 1) if smoke else ()))
    print(json.dumps({"code": str(Path(odgpf_sumo.__file__).resolve().parents[1]), "us_per_step": out}))


if __name__ == "__main__":
    main()
