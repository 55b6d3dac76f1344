"""The command line's traffic and batch paths: building the demand and running a batch."""

from __future__ import annotations

import argparse
import os
from pathlib import Path

from .config import AttractiveKind, Config
from .errors import UserError
from .in_traffic import TrafficSetup
from .scenario import Placement
from .sumo.traffic import Demand, file_demand, random_demand

CACHE_DIR = "cache"
DEMAND_MARGIN_S = 30.0
"""Random trips keep departing this long after a run's longest possible end [s]."""

FAULT_ENV = "ODGPF_SUMO_FAULT"
"""Test hook, read when a batch starts: 'MODE:SEED:FUNCTION' (MODE raise, exit or hang) makes that run fail."""


def build_demand(net_file: Path, net, config: Config, cache_dir: Path) -> Demand:
    """The traffic that config.traffic asks for (random trips are generated per seed, on first use)."""
    tr = config.traffic
    if tr.route_file:
        return file_demand(net_file, Path(tr.route_file), tr.begin_s)
    begin = max(0.0, tr.begin_s)
    end = begin + tr.warmup_s + config.scenario.max_time_s + DEMAND_MARGIN_S
    return random_demand(net_file, net, tr.vehicles, begin, end, cache_dir)


def traffic_setup(net_file: Path, net, placement: Placement, config: Config, out_dir: Path) -> TrafficSetup:
    return TrafficSetup(net_file.resolve(), placement, config, build_demand(net_file.resolve(), net, config,
                                                                           out_dir.resolve() / CACHE_DIR))


def fault_from_env():
    """The Fault that ODGPF_SUMO_FAULT asks for, or None."""
    from .batch.tasks import Fault

    text = os.environ.get(FAULT_ENV, "")
    if not text:
        return None
    try:
        mode, seed, function = text.split(":")
        return Fault(int(seed), function, mode)
    except ValueError:
        raise UserError(f"{FAULT_ENV} must be MODE:SEED:FUNCTION with MODE raise, exit or hang, got {text!r}") from None


def _command(args: argparse.Namespace, kinds: list[AttractiveKind], config: Config) -> str:
    tr = config.traffic
    traffic = f"--traffic {tr.vehicles}" if tr.vehicles else f"--traffic-file {tr.route_file}"
    return (f"run_scenario.py {args.network} {traffic} --batch {args.batch} --seed {config.simulation.seed} "
            f"--functions {','.join(k.value for k in kinds)}")


def run_batch_command(args: argparse.Namespace, net_file: Path, net, placement: Placement, config: Config,
                      kinds: list[AttractiveKind], out_dir: Path) -> int:
    from .batch import DEFAULT_TASK_TIMEOUT_S
    from .batch.orchestrate import BatchRequest, run_batch
    from .batch.tasks import BatchSpec

    fault = fault_from_env()
    setup = traffic_setup(net_file, net, placement, config, out_dir)
    first, count = config.simulation.seed, args.batch
    header = (f"Effective configuration of a batch: {_command(args, kinds, config)}\n"
              f"network: {net_file}\nseeds {first} to {first + count - 1} (traffic and SUMO), "
              f"the first one below; functions: {', '.join(k.value for k in kinds)}\n"
              f"Repeat with: python run_scenario.py {args.network} --config <this file> --batch {count} "
              f"--seed {first} --functions {','.join(k.value for k in kinds)}")
    request = BatchRequest(
        spec=BatchSpec(setup, fault, args.task_timeout or DEFAULT_TASK_TIMEOUT_S), functions=tuple(k.value for k in kinds), first_seed=first, count=count,
        out_dir=out_dir, workers=args.workers or os.cpu_count() or 1, scheduler=args.scheduler,
        retry_failed=args.retry_failed, figures=not args.no_figures, header=header,
    )
    where = f"the Dask cluster at {args.scheduler}" if args.scheduler else f"{request.workers} worker process(es)"
    print(f"batch: seeds {first}..{first + count - 1} x {len(kinds)} function(s), traffic {setup.demand.label}, "
          f"on {where}")
    try:
        outcome = run_batch(request)
    except KeyboardInterrupt:
        print(f"interrupted: finished runs are in {out_dir / 'runs.csv'}; the same command again runs the rest")
        raise
    if outcome.done_before:
        print(f"resumed: {outcome.done_before} of {outcome.planned} runs were already done")
    print(f"{outcome.planned} runs, {outcome.failures} failed; results: {out_dir}")
    return 0
