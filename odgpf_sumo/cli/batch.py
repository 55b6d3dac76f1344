"""The command line's batch path."""

from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

from odgpf_sumo.config import AttractiveKind, Config
from odgpf_sumo.errors import UserError
from odgpf_sumo.sim.driver import RunSetup


def _command(args: argparse.Namespace, kinds: list[AttractiveKind], config: Config) -> str:
    tr = config.traffic
    traffic = f"--traffic {tr.vehicles}" if tr.vehicles else f"--traffic-file {tr.route_file}"
    return (f"run_scenario.py {args.network} {traffic} --batch {args.batch} --seed {config.simulation.seed} "
            f"--functions {','.join(k.value for k in kinds)}")


def run_batch_command(args: argparse.Namespace, setup: RunSetup, kinds: list[AttractiveKind], out_dir: Path,
                      net_file: Path) -> int:
    from odgpf_sumo.batch import DEFAULT_TASK_TIMEOUT_S
    from odgpf_sumo.batch.orchestrate import BatchRequest, run_batch
    from odgpf_sumo.batch.tasks import BatchSpec, fault_from_env

    fault = fault_from_env()
    config = setup.config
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
    for line in outcome.warnings:
        print(f"warning: {line}", file=sys.stderr)
    print(f"{outcome.planned} runs, {outcome.failures} failed; results: {out_dir}")
    return 0
