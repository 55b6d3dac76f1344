"""Command line: ``python run_scenario.py NETWORK_DIR [options]``.

A user error prints one line, ``error: ...``, on stderr and exits with status 2,
before anything is written.
"""

from __future__ import annotations

import argparse
import datetime as _dt
import sys
from dataclasses import replace
from pathlib import Path
from typing import Sequence

from .config import AttractiveKind, Config, MinimumRule, load_config
from .errors import ConfigError, UserError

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
    return p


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


def effective_config(args: argparse.Namespace, network_dir: Path) -> Config:
    """Defaults <- the folder's scenario.toml (or --config) <- command-line overrides, validated."""
    source = args.config if args.config is not None else network_dir / SCENARIO_FILE
    config = load_config(source) if (args.config is not None or source.is_file()) else Config()
    scen = {}
    for attr, key in (("obstacle_distance", "obstacle_distance_m"), ("obstacle_offset", "obstacle_offset_m"),
                      ("goal_distance", "goal_distance_m"), ("speed", "speed_mps")):
        value = getattr(args, attr)
        if value is not None:
            scen[key] = value
    try:
        if scen:
            config = replace(config, scenario=replace(config.scenario, **scen))
        if args.seed is not None:
            config = replace(config, simulation=replace(config.simulation, seed=args.seed))
        if args.minimum_rule is not None:
            config = replace(config, field=replace(config.field, minimum_rule=args.minimum_rule))
    except ConfigError as exc:
        flag = {"obstacle_distance_m": "--obstacle-distance", "obstacle_offset_m": "--obstacle-offset",
                "goal_distance_m": "--goal-distance", "speed_mps": "--speed"}
        message = str(exc)
        for key, name in flag.items():
            message = message.replace(f"scenario.{key}", name)
        raise ConfigError(message) from None
    return config


def default_out_dir(network_dir: Path) -> Path:
    stamp = _dt.datetime.now().strftime("%Y%m%d-%H%M%S")
    return Path("results") / f"{network_dir.resolve().name}-{stamp}"


def run(argv: Sequence[str] | None = None) -> int:
    """Parse, validate, run, write. Raises UserError for bad input."""
    from .plots import write_figures
    from .report import write_results
    from .runner import run_functions
    from .sumo.network import check_sumo_loads, find_network, place_scenario, read_network

    args = build_parser().parse_args(argv)
    kinds = parse_functions(args.functions)
    net_file = find_network(args.network)
    config = effective_config(args, args.network)
    net = read_network(net_file)
    check_sumo_loads(net_file)
    placement = place_scenario(net, config.scenario, config.vehicle)
    if placement.auto_chosen:
        print(f"no lane given: the scenario goes on the longest straight stretch, {placement.describe()}")
    # record the lane that was used, so that config.toml repeats this run exactly
    config = replace(config, scenario=replace(config.scenario, lane=placement.lane_id,
                                              ego_start_m=placement.ego_start_lane_pos_m))
    out_dir = args.out if args.out is not None else default_out_dir(args.network)
    if out_dir.exists() and not out_dir.is_dir():
        raise UserError(f"--out {out_dir} exists and is not a folder")
    results = run_functions(net_file, placement, config, kinds)
    header = (f"Effective configuration of: run_scenario.py {args.network}\n"
              f"network: {net_file}\nfunctions: {', '.join(k.value for k in kinds)}\n"
              f"Repeat with: python run_scenario.py {args.network} --config <this file>")
    write_results(out_dir, results, config, header)
    if not args.no_figures:
        write_figures(out_dir, results, placement.path, config)
    for r in results:
        s = r.summary
        print(f"{r.function:>12}: reached_goal={s['reached_goal']} collided={s['collided']} "
              f"min_gap={s['min_gap_m']:.2f} m  peak |a_c|={s['max_abs_lat_acc_mps2']:.2f} m/s^2  "
              f"initial minimum {s['initial_min_angle_deg']:+.2f} deg")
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
