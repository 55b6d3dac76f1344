"""Command line: ``python run_scenario.py NETWORK_DIR [options]``.

A user error prints one line, ``error: ...``, on stderr and exits with status 2,
before anything is written.
"""

from __future__ import annotations

import argparse
import datetime as _dt
import math
import sys
from dataclasses import replace
from pathlib import Path
from typing import Sequence

from odgpf_sumo.batch import DEFAULT_TASK_TIMEOUT_S
from odgpf_sumo.config import MAX_SEED, AttractiveKind, Config, MinimumRule, TrafficConfig, load_config
from odgpf_sumo.errors import ConfigError, UserError

SCENARIO_FILE = "scenario.toml"
EXIT_USER_ERROR = 2


class _Parser(argparse.ArgumentParser):
    """argparse, but a usage error is one ``error:`` line (no usage dump)."""

    def error(self, message: str):  # noqa: D102 - argparse API
        raise UserError(message)


def _non_negative_int(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not an integer: {text!r}") from None
    if value < 0:
        raise argparse.ArgumentTypeError(f"must not be negative: {text}")
    return value


def _positive_int(text: str) -> int:
    value = _non_negative_int(text)
    if value == 0:
        raise argparse.ArgumentTypeError("must be at least 1")
    return value


def build_parser() -> argparse.ArgumentParser:
    p = _Parser(
        prog="run_scenario.py",
        description="Run the paper's ODG-PF obstacle-avoidance scenario in SUMO for the chosen attractive functions.",
    )
    p.add_argument("network", type=Path, help="folder holding a .net.xml (and optionally scenario.toml)")
    p.add_argument("--out", type=Path, help="results folder (default: results/<network>-<time>)")
    p.add_argument("--config", type=Path, help=f"a TOML configuration to use instead of the folder's {SCENARIO_FILE}")
    p.add_argument("--functions", default="all",
                   help="comma list of " + ", ".join(k.value for k in AttractiveKind) + ", or all (default)")
    p.add_argument("--obstacle-distance", type=float, metavar="M", help="obstacle centre ahead of the ego [m]")
    p.add_argument("--obstacle-offset", type=float, metavar="M", help="obstacle left of the ego's path [m], signed")
    p.add_argument("--goal-distance", type=float, metavar="M", help="goal straight ahead of the start [m]")
    p.add_argument("--speed", type=float, metavar="MPS", help="ego speed [m/s]")
    p.add_argument("--seed", type=_non_negative_int, metavar="N", help="SUMO and traffic seed")
    p.add_argument("--minimum-rule", choices=[r.value for r in MinimumRule], help="how the field's minimum is picked")
    p.add_argument("--no-figures", action="store_true", help="write the CSV files and configuration only")
    p.add_argument("--require-fit", action="store_true", default=None,
                   help="refuse a placement without room for the manoeuvre on same-direction lanes")
    t = p.add_argument_group("surrounding traffic and batches (docs/batch.md)")
    t.add_argument("--traffic", type=_non_negative_int, metavar="N",
                   help="about N random vehicles in the network (SUMO's randomTrips, seeded); 0: none")
    t.add_argument("--traffic-file", type=Path, metavar="ROUTES", help="a given SUMO demand (routes or trips) instead")
    t.add_argument("--warmup", type=_non_negative_float, metavar="S",
                   help="traffic runs S seconds around the parked obstacle before the ego starts")
    t.add_argument("--batch", type=_positive_int, metavar="K", help="run K traffic seeds, --seed S to S+K-1, "
                   "each with every function (writes runs.csv and comparison.csv)")
    t.add_argument("--workers", type=_positive_int, metavar="W", help="worker processes (default: one per core)")
    t.add_argument("--scheduler", metavar="ADDRESS", help="run the batch on the Dask cluster at ADDRESS instead")
    t.add_argument("--retry-failed", action="store_true", help="run the batch's failed runs again")
    t.add_argument("--task-timeout", type=_positive_float, metavar="S",
                   help=f"end a warm-up or run that takes more than S seconds of wall time and record it as failed "
                        f"(default {DEFAULT_TASK_TIMEOUT_S:g})")
    return p


def _non_negative_float(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a number: {text!r}") from None
    if not math.isfinite(value) or value < 0:
        raise argparse.ArgumentTypeError(f"must be a non-negative number: {text}")
    return value


def _positive_float(text: str) -> float:
    value = _non_negative_float(text)
    if value == 0:
        raise argparse.ArgumentTypeError("must be more than 0")
    return value


def parse_functions(text: str) -> list[AttractiveKind]:
    """'all' or a comma list of function names -> kinds, in the canonical order, no duplicates."""
    names = [t.strip().lower() for t in text.split(",") if t.strip()]
    if not names:
        raise UserError("--functions is empty")
    if names == ["all"]:
        return list(AttractiveKind)
    known = {k.value: k for k in AttractiveKind}
    for n in names:
        if n not in known:
            raise UserError(f"unknown function {n!r} (choose from {', '.join(known)}, or all)")
    return [k for k in AttractiveKind if k.value in names]


_SCENARIO_FLAGS = {
    "obstacle_distance": ("obstacle_distance_m", "--obstacle-distance"),
    "obstacle_offset": ("obstacle_offset_m", "--obstacle-offset"),
    "goal_distance": ("goal_distance_m", "--goal-distance"),
    "speed": ("speed_mps", "--speed"),
}
"""argparse destination -> (scenario key it overrides, the flag named in error messages)."""


def effective_config(args: argparse.Namespace, network_dir: Path) -> Config:
    """Defaults <- the folder's scenario.toml (or --config) <- command-line overrides, validated."""
    source = args.config if args.config is not None else network_dir / SCENARIO_FILE
    config = load_config(source) if (args.config is not None or source.is_file()) else Config()
    scen = {key: getattr(args, attr) for attr, (key, _) in _SCENARIO_FLAGS.items() if getattr(args, attr) is not None}
    try:
        if scen:
            config = replace(config, scenario=replace(config.scenario, **scen))
        if args.seed is not None:
            config = replace(config, simulation=replace(config.simulation, seed=args.seed))
        if args.require_fit:
            config = replace(config, scenario=replace(config.scenario, require_fit=True))
        if args.minimum_rule is not None:
            config = replace(config, field=replace(config.field, minimum_rule=args.minimum_rule))
        config = replace(config, traffic=_traffic_overrides(args, config.traffic, source.parent))
    except ConfigError as exc:
        message = str(exc)
        for key, flag in _SCENARIO_FLAGS.values():
            message = message.replace(f"scenario.{key}", flag)
        raise ConfigError(message) from None
    return config


def _traffic_overrides(args: argparse.Namespace, traffic: TrafficConfig, config_dir: Path) -> TrafficConfig:
    """--traffic / --traffic-file / --warmup on top of [traffic]; route files become absolute paths."""
    if args.traffic is not None and args.traffic_file is not None:
        raise UserError("--traffic and --traffic-file exclude each other")
    if args.traffic is not None:
        traffic = replace(traffic, vehicles=args.traffic, route_file="")
    if args.traffic_file is not None:
        if not args.traffic_file.is_file():
            raise UserError(f"--traffic-file: no such file: {args.traffic_file}")
        traffic = replace(traffic, vehicles=0, route_file=str(args.traffic_file.resolve()))
    elif traffic.route_file:
        route = Path(traffic.route_file)
        route = route if route.is_absolute() else (config_dir / route)
        if not route.is_file():
            raise ConfigError(f"traffic.route_file: no such file: {route}")
        traffic = replace(traffic, route_file=str(route.resolve()))
    if args.warmup is not None:
        traffic = replace(traffic, warmup_s=args.warmup)
    return traffic


def check_batch_options(args: argparse.Namespace, config: Config) -> None:
    """The batch options' own rules, checked before anything runs."""
    if args.batch is None:
        for flag, value in (("--workers", args.workers), ("--scheduler", args.scheduler),
                            ("--retry-failed", args.retry_failed or None), ("--task-timeout", args.task_timeout)):
            if value is not None:
                raise UserError(f"{flag} needs --batch K")
        return
    if not config.traffic.enabled:
        raise UserError("--batch needs surrounding traffic: --traffic N or --traffic-file ROUTES")
    if args.workers is not None and args.scheduler is not None:
        raise UserError("--workers and --scheduler exclude each other (Dask decides the workers)")
    if args.scheduler is not None and not args.scheduler.strip():
        raise UserError("--scheduler is empty")
    last = config.simulation.seed + args.batch - 1
    if last > MAX_SEED:
        raise UserError(f"--seed + --batch - 1 = {last} exceeds SUMO's largest seed {MAX_SEED}")


def default_out_dir(network_dir: Path, args: argparse.Namespace | None = None, config: Config | None = None) -> Path:
    """results/<network>-<time>; a batch's folder is named by its command instead, so that the
    same command again finds it and runs only what is missing."""
    name = network_dir.resolve().name
    if args is not None and config is not None and args.batch is not None:
        traffic = (f"traffic{config.traffic.vehicles}" if config.traffic.vehicles
                   else Path(config.traffic.route_file).name.split(".")[0])
        first = config.simulation.seed
        return Path("results") / f"{name}-{traffic}-seeds{first}-{first + args.batch - 1}"
    stamp = _dt.datetime.now().strftime("%Y%m%d-%H%M%S")
    return Path("results") / f"{name}-{stamp}"


def run(argv: Sequence[str] | None = None) -> int:
    """Parse, validate, run, write. Raises UserError for bad input."""
    from odgpf_sumo.sim.scenario import place_for
    from odgpf_sumo.sumo.network import check_sumo_loads, find_network, read_road_network

    args = build_parser().parse_args(argv)
    kinds = parse_functions(args.functions)
    net_file = find_network(args.network)
    config = effective_config(args, args.network)
    check_batch_options(args, config)
    road = read_road_network(net_file)
    check_sumo_loads(net_file)
    placement = place_for(road, config, kinds, [Path(config.traffic.route_file)] if config.traffic.route_file else [])
    if placement.auto_chosen:
        print(f"no lane given: the scenario goes on the best straight stretch, {placement.describe()}")
    if placement.fit_warning:
        print(f"warning: {placement.fit_warning}", file=sys.stderr)
    # record the lane that was used, so that config.toml repeats this run exactly
    config = replace(config, scenario=replace(config.scenario, lane=placement.lane_id,
                                              ego_start_m=placement.ego_start_lane_pos_m))
    out_dir = args.out if args.out is not None else default_out_dir(args.network, args, config)
    if out_dir.exists() and not out_dir.is_dir():
        raise UserError(f"--out {out_dir} exists and is not a folder")
    setup = run_setup(net_file, placement, config, out_dir)
    if args.batch is not None:
        from odgpf_sumo.cli.batch import run_batch_command

        return run_batch_command(args, setup, kinds, out_dir, net_file)
    return _run_single(args, setup, kinds, out_dir, net_file)


def run_setup(net_file: Path, placement, config: Config, out_dir: Path):
    """The picklable setup of every run: with the demand when there is traffic."""
    from odgpf_sumo.sim.driver import RunSetup
    from odgpf_sumo.sim.traffic import CACHE_DIR, build_demand

    net_file = net_file.resolve()
    demand = build_demand(net_file, config, out_dir.resolve() / CACHE_DIR) if config.traffic.enabled else None
    return RunSetup(net_file, placement, config, demand)


def _run_single(args, setup, kinds, out_dir: Path, net_file: Path) -> int:
    """All functions in one seed's conditions: summary.csv, timeseries.csv, config.toml, figures."""
    from odgpf_sumo.report.figures import write_figures
    from odgpf_sumo.report.tables import write_results
    from odgpf_sumo.sim.driver import run_functions

    runs = run_functions(setup, kinds)
    results = [r.result for r in runs]
    header = (f"Effective configuration of: run_scenario.py {args.network}\n"
              f"network: {net_file}\nfunctions: {', '.join(k.value for k in kinds)}\n"
              f"Repeat with: python run_scenario.py {args.network} --config <this file>")
    write_results(out_dir, results, setup.config, header)
    if not args.no_figures:
        write_figures(out_dir, results, setup.placement.path, setup.config)
    for r in runs:
        s = r.result.summary
        traffic = "" if setup.demand is None else (f"  traffic {r.mean_vehicles:.1f} vehicles, "
                                                   f"{r.removed_at_start} removed at the start")
        print(f"{r.function:>12}: reached_goal={s['reached_goal']} collided={s['collided']} "
              f"min_gap={s['min_gap_m']:.2f} m  peak |a_c|={s['max_abs_lat_acc_mps2']:.2f} m/s^2  "
              f"initial minimum {s['initial_min_angle_deg']:+.2f} deg{traffic}")
    from odgpf_sumo.report.validity import run_warnings, traffic_warnings

    for line in [w for r in runs for w in run_warnings(r.result.summary)]:
        print(f"warning: {line}", file=sys.stderr)
    if setup.demand is not None:
        for line in traffic_warnings([r.result.summary for r in runs]):
            print(f"warning: {line}", file=sys.stderr)
    print(f"results: {out_dir}")
    return 0


def main(argv: Sequence[str] | None = None) -> int:
    try:
        return run(argv)
    except UserError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return EXIT_USER_ERROR
    except KeyboardInterrupt:
        print("error: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
