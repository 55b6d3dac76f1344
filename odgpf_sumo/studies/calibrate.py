"""Search the parameters the paper leaves open, jointly, against its quoted time features (issue 14).

    python -m odgpf_sumo.studies.calibrate [NETWORK_DIR] --budget N --seed S [--log FILE] [--resume]
                                          [--workers W] [--out DIR] [--lateral-acceleration READING]
                                          [--optimiser scipy|de_compass]

Each evaluation runs the four functions of the paper scenario, prepared and placed as a user's run
is (``prepare_base``: the API's preparation), in the pure core
(sim/core_run.py: the same series as SUMO to 1e-9) and scores them with
studies/timing_objective.py. The search is scipy's differential evolution (best1bin, dithered F,
Latin-hypercube start; its generations evaluated in ``--workers`` processes through ``workers=``)
and its L-BFGS-B polish of the best point (``--optimiser scipy``, the [studies] extra), or ours
(``de_compass``: DE/rand/1/bin, then a compass search around the best point; it made the committed
logs). ``--budget`` counts objective evaluations; the same
budget and seed give the same evaluations and result. Every evaluation is appended to a JSON-lines
log as one line; ``--resume`` replays the logged ones (the search is deterministic, so it asks
for them again in the same order) and computes only the rest. ``--lateral-acceleration`` sets the
base configuration's ``[metrics] lateral_acceleration``: the reading of Eq. 4 that the a_c features
and the "exponential has the highest |a_c|" constraint are scored on (issue 21).
"""

from __future__ import annotations

import argparse
import gzip
import importlib.util
import json
import math
import multiprocessing
import os
import sys
import time
from dataclasses import dataclass, replace
from enum import Enum
from pathlib import Path

import numpy as np
import pandas as pd
from tqdm import tqdm

from odgpf_sumo.api.inputs import prepare
from odgpf_sumo.atomic import atomic_write_text
from odgpf_sumo.config import AttractiveKind, Config, LateralAcceleration, load_config
from odgpf_sumo.sim.core_run import core_run
from odgpf_sumo.sim.metrics import TIMESERIES_COLUMNS
from odgpf_sumo.studies.timing_objective import evaluate, meets


@dataclass(frozen=True)
class Parameter:
    section: str
    key: str
    low: float
    high: float
    integer: bool = False


SPACE = (
    Parameter("scenario", "speed_mps", 3.0, 10.0),
    Parameter("controller", "heading_time_constant_s", 0.2, 2.0),
    Parameter("vehicle", "max_steer_deg", 15.0, 40.0),
    Parameter("vehicle", "max_steer_rate_dps", 10.0, 120.0),
    Parameter("controller", "lookahead_m", 8.0, 40.0),
    Parameter("controller", "field_period_steps", 1, 10, integer=True),
    Parameter("controller", "steer_lag_s", 0.0, 1.0),
    Parameter("controller", "heading_integral_per_s2", 0.0, 0.5),
    Parameter("controller", "heading_derivative", 0.0, 0.5),
)
"""The open parameters and their ranges (docs/paper-comparison.md, "Searching the timing")."""
POLISH_SHARE = 0.2
"""The share of the budget left to the local polish around the best point."""


class Optimiser(Enum):
    """The search: scipy's differential_evolution with its L-BFGS-B polish (the [studies] extra; the default:
    a better best score for the same budget, benchmarks/results/studies-optimiser.jsonl), or ours
    (differential_evolution, then compass), which made the committed logs in docs/timing/."""

    DE_COMPASS = "de_compass"
    SCIPY = "scipy"


def decode(x: np.ndarray) -> dict[str, float]:
    """A point of the unit cube as {"section.key": value}."""
    out = {}
    for p, u in zip(SPACE, np.clip(x, 0.0, 1.0)):
        v = p.low + float(u) * (p.high - p.low)
        out[f"{p.section}.{p.key}"] = int(round(v)) if p.integer else round(v, 6)
    return out


def with_params(config: Config, params: dict[str, float]) -> Config:
    """``config`` with the given {"section.key": value} set."""
    sections: dict[str, dict] = {}
    for name, value in params.items():
        section, key = name.split(".")
        sections.setdefault(section, {})[key] = value
    return replace(config, **{s: replace(getattr(config, s), **kv) for s, kv in sections.items()})


# -- one evaluation, in a worker ------------------------------------------------------------

_CONTEXT: tuple | None = None


def base_config(network_dir: Path, config_path: Path | None, reading: LateralAcceleration | None) -> Config:
    """The search's base configuration: ``config_path`` (or the network's scenario.toml) with ``reading`` as
    ``[metrics] lateral_acceleration`` where given."""
    config = load_config(config_path or network_dir / "scenario.toml")
    if reading is not None:
        config = replace(config, metrics=replace(config.metrics, lateral_acceleration=reading))
    return config


def prepare_base(network_dir: Path, config_path: Path | None, reading: LateralAcceleration | None):
    """The search's scenario prepared as a user's run of the four functions is (``api.inputs.prepare``: the network
    checked, the tie side resolved on it, the scenario placed where the manoeuvre fits), from ``base_config``'s
    file and reading: (the placement, the effective configuration the searched parameters go on top of).
    The placement is the base point's: the configured lane and start do not move with the parameters."""
    overrides = None if reading is None else {"metrics": {"lateral_acceleration": reading.value}}
    prepared = prepare(network_dir, functions=[kind.value for kind in AttractiveKind], config=config_path,
                       overrides=overrides)
    return prepared.placement, prepared.config


def _init(network_dir: str, config_path: str | None, reading: str | None = None) -> None:
    global _CONTEXT
    _CONTEXT = prepare_base(Path(network_dir), Path(config_path) if config_path else None,
                            LateralAcceleration(reading) if reading else None)


def run_setting(placement, config: Config) -> tuple[pd.DataFrame, pd.DataFrame]:
    """(timeseries, summary) of the four functions in the pure core."""
    series, rows = [], []
    for kind in AttractiveKind:
        ts, summary = core_run(placement, kind, config)
        series.append(pd.DataFrame(ts, columns=TIMESERIES_COLUMNS).assign(function=kind.value))
        rows.append(summary.as_row())
    return pd.concat(series, ignore_index=True), pd.DataFrame(rows)


def _evaluate(params: dict[str, float]) -> dict:
    if _CONTEXT is None:
        raise RuntimeError("_evaluate runs in a worker that _init set up")
    placement, base = _CONTEXT
    start = time.perf_counter()
    ev = evaluate(*run_setting(placement, with_params(base, params)))
    return {"params": params, "score": ev.score, "meets": ev.meets, "feasible": ev.feasible,
            "terms": ev.terms, "values": ev.values, "constraints": ev.constraints,
            "seconds": round(time.perf_counter() - start, 3)}


# -- the log and the evaluator --------------------------------------------------------------

def append_line(path: Path, record: dict) -> None:
    """Append one JSON line in a single write (O_APPEND), flushed to disk."""
    data = (json.dumps(record, sort_keys=True, allow_nan=True) + "\n").encode()
    fd = os.open(path, os.O_WRONLY | os.O_APPEND | os.O_CREAT, 0o644)
    try:
        os.write(fd, data)
        os.fsync(fd)
    finally:
        os.close(fd)


def read_log(path: Path) -> tuple[dict | None, list[dict]]:
    """(header, evaluations) of a log (gzip-compressed where its name ends .gz, as the committed ones in
    docs/timing/); a torn last line (an interrupted write) is dropped."""
    if not path.is_file():
        return None, []
    header, records = None, []
    text = gzip.decompress(path.read_bytes()).decode() if path.suffix == ".gz" else path.read_text()
    for line in text.splitlines():
        try:
            rec = json.loads(line)
        except json.JSONDecodeError:
            continue
        if "header" in rec:
            header = rec
        elif "footer" not in rec:
            records.append(rec)
    return header, records


def log_seconds(path: Path) -> float | None:
    """The search's wall time [s] from the log's footer line (written when a search ends), None without one."""
    text = gzip.decompress(path.read_bytes()).decode() if path.suffix == ".gz" else path.read_text()
    seconds = None
    for line in text.splitlines():
        if '"footer"' in line:
            seconds = float(json.loads(line)["seconds"])
    return seconds


class Evaluator:
    """Evaluates batches of points in the workers, within the budget, logging each; replays a log."""

    def __init__(self, pool, budget: int, log: Path, replay: list[dict], progress) -> None:
        self.pool, self.budget, self.log, self.progress = pool, budget, log, progress
        self.replay = {r["i"]: r for r in replay}
        self.records: list[dict] = []

    @property
    def left(self) -> int:
        return self.budget - len(self.records)

    def __call__(self, xs: list[np.ndarray]) -> list[float]:
        xs = xs[: max(0, self.left)]
        params = [decode(x) for x in xs]
        first = len(self.records)
        todo = [(k, p) for k, p in enumerate(params) if not self._replayed(first + k, p)]
        done = {k: self.replay[first + k] for k in range(len(params)) if (first + k) in self.replay
                and self._replayed(first + k, params[k])}
        self.progress.update(len(done))
        results = self.pool.imap(_evaluate, [p for _, p in todo]) if self.pool else map(_evaluate, [p for _, p in todo])
        for (k, _), rec in zip(todo, results):
            rec = {"i": first + k, **rec}
            append_line(self.log, rec)
            done[k] = rec
            self.progress.update(1)
        ordered = [done[k] for k in range(len(params))]
        self.records += ordered
        return [r["score"] for r in ordered]

    def _replayed(self, i: int, params: dict) -> bool:
        rec = self.replay.get(i)
        return rec is not None and rec["params"] == params


# -- the search -----------------------------------------------------------------------------

def differential_evolution(f, dim: int, budget: int, rng: np.random.Generator) -> tuple[np.ndarray, float]:
    """Minimise ``f`` (a batch of points -> their scores) over the unit cube with at most ``budget`` points."""
    size = max(4, min(3 * dim, budget // 4))  # 27 for nine parameters; smaller for short budgets
    pop = (rng.permuted(np.tile(np.arange(size), (dim, 1)), axis=1).T + rng.random((size, dim))) / size
    scores = np.array(f(list(pop)) + [math.inf] * size)[:size]  # inf where the budget ran out
    spent = size
    while spent + size <= budget:
        F = rng.uniform(0.5, 1.0)
        trials = []
        for i in range(size):
            a, b, c = rng.choice([j for j in range(size) if j != i], 3, replace=False)
            mutant = np.clip(pop[a] + F * (pop[b] - pop[c]), 0.0, 1.0)
            cross = rng.random(dim) < 0.9
            cross[rng.integers(dim)] = True
            trials.append(np.where(cross, mutant, pop[i]))
        new = np.array(f(trials))
        spent += size
        better = new <= scores
        pop[better], scores[better] = np.array(trials)[better], new[better]
    best = int(np.argmin(scores))
    return pop[best], float(scores[best])


def compass(f, x: np.ndarray, fx: float, budget: int, step: float = 0.1) -> tuple[np.ndarray, float]:
    """Polish: try +-step along each axis (one batch), move to the best improvement, else halve the step."""
    spent, dim = 0, len(x)
    while spent + 2 * dim <= budget and step > 1e-3:
        trials = [np.clip(x + s * step * np.eye(dim)[d], 0.0, 1.0) for d in range(dim) for s in (1, -1)]
        scores = f(trials)
        spent += len(trials)
        k = int(np.argmin(scores))
        if scores[k] < fx:
            x, fx = trials[k], scores[k]
        else:
            step /= 2
    return x, fx


def scipy_evolution(f, dim: int, budget: int, seed: int, size: int = 3) -> None:
    """scipy's differential_evolution over the unit cube, its generations of ``size * dim`` points (Latin-hypercube
    start, dithered F, best1bin) handed to ``f`` as batches (``workers=``, so the pool and the log are the
    Evaluator's) for about ``budget`` points; then its L-BFGS-B polish of the best, one point at a time, with
    what is left of ``f``'s own budget (inf once it is spent)."""
    from scipy.optimize import differential_evolution as scipy_de  # noqa: PLC0415  (the optional [studies] extra)

    def batch(_, xs) -> list[float]:
        xs = [np.asarray(x) for x in xs]
        scores = f(xs)
        return scores + [math.inf] * (len(xs) - len(scores))

    def one(x) -> float:
        return batch(None, [x])[0]

    generations = max(0, budget // (size * dim) - 1)
    with np.errstate(invalid="ignore"):  # the polish's differences of inf, once the budget is spent
        # bounds as (min, max) pairs, as scipy documents them (its stubs take only Bounds or a pair of arrays)
        bounds = [(0.0, 1.0)] * dim
        scipy_de(one, bounds, popsize=size, maxiter=generations, tol=0.0, rng=seed,  # type: ignore[arg-type]
                 polish=True, workers=batch, updating="deferred")


def search(network_dir: Path, budget: int, seed: int, log: Path, *, resume: bool = False, workers: int = 2,
           config_path: Path | None = None, quiet: bool = False,
           reading: LateralAcceleration | None = None,
           optimiser: Optimiser = Optimiser.SCIPY) -> tuple[list[dict], float]:
    """Run the search; (every evaluation's record in order, seconds). The log is started afresh unless ``resume``.
    ``reading``: the base configuration's ``[metrics] lateral_acceleration`` (None: as the configuration says)."""
    effective = base_config(network_dir, config_path, reading).metrics.lateral_acceleration
    header = {"header": True, "budget": budget, "seed": seed, "space": [p.__dict__ for p in SPACE],
              "network": str(network_dir), "config": str(config_path or ""), "lateral_acceleration": effective.value,
              "optimiser": optimiser.value}
    old_header, replay = read_log(log) if resume else (None, [])
    before = {"lateral_acceleration": "yaw", "optimiser": Optimiser.DE_COMPASS.value}  # keys older logs lack
    keys = ("budget", "seed", "space", "lateral_acceleration", "optimiser")
    if resume and old_header is not None and {k: old_header.get(k, before.get(k)) for k in keys} != {
            k: header[k] for k in keys}:
        raise SystemExit(f"error: {log} is a search with another budget, seed, space, lateral acceleration or "
                         "optimiser; "
                         "start it without --resume")
    if not resume or old_header is None:
        log.parent.mkdir(parents=True, exist_ok=True)
        log.write_text("")
        append_line(log, header)
    else:  # keep the whole lines only: a torn last line would run into the next record
        atomic_write_text(log, "".join(json.dumps(r, sort_keys=True) + "\n" for r in [old_header, *replay]))
    start = time.perf_counter()
    args = (str(network_dir), str(config_path) if config_path else None, effective.value)
    pool = None
    if workers > 1:
        pool = multiprocessing.get_context("spawn").Pool(workers, initializer=_init, initargs=args)
    else:
        _init(*args)
    try:
        with tqdm(total=budget, desc="calibrate", unit="eval", disable=quiet) as bar:
            ev = Evaluator(pool, budget, log, replay, bar)
            polish = int(budget * POLISH_SHARE) if budget >= 40 else 0
            if optimiser is Optimiser.SCIPY:
                scipy_evolution(ev, len(SPACE), budget - polish, seed)
            else:
                x, fx = differential_evolution(ev, len(SPACE), budget - polish, np.random.default_rng(seed))
                compass(ev, x, fx, ev.left)
    finally:
        if pool is not None:
            pool.close()
            pool.join()
    seconds = time.perf_counter() - start
    append_line(log, {"footer": True, "evaluations": len(ev.records), "seconds": round(seconds, 1)})
    return ev.records, seconds


def best(records: list[dict]) -> dict:
    return min(records, key=lambda r: (r["score"], r["i"]))


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m odgpf_sumo.studies.calibrate", description=__doc__.splitlines()[0])
    p.add_argument("network", type=Path, nargs="?", default=Path("networks/square_crossroad"))
    p.add_argument("--config", type=Path, help="the base configuration (default: the network's scenario.toml)")
    p.add_argument("--budget", type=int, default=400, help="objective evaluations (default 400)")
    p.add_argument("--seed", type=int, default=0, help="the search's seed (default 0)")
    p.add_argument("--workers", type=int, default=2, help="worker processes (default 2)")
    p.add_argument("--log", type=Path, default=Path("results/calibration/log.jsonl"),
                   help="the JSON-lines log (default results/calibration/log.jsonl)")
    p.add_argument("--resume", action="store_true", help="replay the log's evaluations, compute only the rest")
    p.add_argument("--optimiser", choices=[o.value for o in Optimiser], default=Optimiser.SCIPY.value,
                   help="scipy (default: differential_evolution and L-BFGS-B, the [studies] extra) or de_compass "
                        "(ours, which made the committed logs in docs/timing/)")
    p.add_argument("--out", type=Path, help="write the Pareto table, figure and the best setting's TOML here")
    p.add_argument("--lateral-acceleration", choices=[r.value for r in LateralAcceleration],
                   help="the reading of Eq. 4 the a_c features are scored on (default: the configuration's, "
                        "[metrics] lateral_acceleration)")
    args = p.parse_args(argv)
    if args.budget < 1:
        print("error: --budget must be at least 1", file=sys.stderr)
        return 2
    if args.optimiser == Optimiser.SCIPY.value and importlib.util.find_spec("scipy") is None:
        print("error: --optimiser scipy needs scipy: pip install \".[studies]\" (or --optimiser de_compass)",
              file=sys.stderr)
        return 2
    reading = LateralAcceleration(args.lateral_acceleration) if args.lateral_acceleration else None
    records, seconds = search(args.network, args.budget, args.seed, args.log, resume=args.resume,
                              workers=args.workers, config_path=args.config, reading=reading,
                              optimiser=Optimiser(args.optimiser))
    b = best(records)
    print(f"{len(records)} evaluations in {seconds:.1f} s; best score {b['score']:.3f} "
          f"({'meets every feature' if meets(b) else 'does not meet every feature'}): {b['params']}")
    if args.out:
        # import cycle: calibration_report imports this module at its top
        from odgpf_sumo.studies.calibration_report import write_report  # noqa: PLC0415  (import cycle)

        for path in write_report(records, args.out, args.network, args.config, seconds, args.budget, args.seed,
                                 reading):
            print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
