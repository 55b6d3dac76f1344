"""The command line's batch path: ``--batch K`` over the API's batch request."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from odgpf_sumo.api.inputs import Prepared
from odgpf_sumo.api.run import batch_request, run_request
from odgpf_sumo.cli.parser import invocation


def _command(args: argparse.Namespace, prog: str, prepared: Prepared) -> str:
    tr, config = prepared.config.traffic, prepared.config
    traffic = f"--traffic {tr.vehicles}" if tr.vehicles else f"--traffic-file {','.join(tr.route_files)}"
    return (f"{prog} {args.network} {traffic} --batch {args.batch} --seed {config.simulation.seed} "
            f"--functions {','.join(config.run.functions)}")


def run_batch_command(args: argparse.Namespace, prog: str, prepared: Prepared, out_dir: Path,
                      notices=None) -> int:
    """The batch; ``notices`` (cli.main.Notices) hold what is said before it proceeds, until its first start
    is checked."""
    config = prepared.config
    first, count = config.simulation.seed, args.batch
    names = ", ".join(f.name for f in prepared.functions)
    header = (f"Effective configuration of a batch: {_command(args, prog, prepared)}\n"
              f"network: {prepared.network.net_file}\nseeds {first} to {first + count - 1} (traffic and SUMO), "
              f"the first one below; functions: {names}\n"
              f"Repeat with: {invocation(prog)} {args.network} --config <this file> --batch {count} --seed {first}")
    request = batch_request(prepared, range(first, first + count), out_dir, workers=args.workers,
                            scheduler=args.scheduler, dask_security=args.dask_security,
                            retry_failed=args.retry_failed, figures=not args.no_figures,
                            task_timeout_s=args.task_timeout, header=header, command=args.command_line,
                            keep_trajectories=args.keep_trajectories)
    where = f"the Dask cluster at {args.scheduler}" if args.scheduler else f"{request.workers} worker process(es)"
    line = (f"batch: seeds {first}..{first + count - 1} x {len(prepared.functions)} function(s), "
            f"traffic {request.spec.setup.demand.label}, on {where}")
    if notices is None:
        print(line)
    else:
        notices.say(line)
    try:
        outcome = run_request(request, prepared, on_ready=None if notices is None else notices.release)
    except KeyboardInterrupt:
        print(f"interrupted: finished runs are in {out_dir / 'runs.csv'}; the same command again runs the rest")
        raise
    if outcome.done_before:
        print(f"resumed: {outcome.done_before} of {outcome.planned} runs were already done")
    for line in outcome.warnings:
        print(f"warning: {line}", file=sys.stderr)
    print(f"{outcome.planned} runs, {outcome.failures} failed; results: {out_dir}")
    return 0
