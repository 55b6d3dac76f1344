"""Command line: ``odgpf-sumo NETWORK [options]`` (also ``python run_scenario.py`` and ``python -m odgpf_sumo``).

A thin layer over the public API (``odgpf_sumo.api``): it turns flags into the
API's arguments, names its flags in error messages and prints progress. A user
error prints one line, ``error: ...``, on stderr and exits with status 2,
before anything is written, and nothing else: what the command would say before
its run (the placement's line and warnings, a configuration's provenance warning)
is held in ``Notices`` until the inputs are known good, and dropped on an error.
"""

from __future__ import annotations

import argparse
import contextlib
import datetime as _dt
import shlex
import sys
import traceback
import warnings
from pathlib import Path
from typing import Sequence

from odgpf_sumo.api.inputs import (
    Prepared,
    apply_additional,
    apply_overrides,
    apply_traffic,
    base_config,
    choose_functions,
    place,
)
from odgpf_sumo.api.results import claim_folder, clear
from odgpf_sumo.api.run import CLI_NAMES, check_batch_options, run_prepared, scenario_header
from odgpf_sumo.atomic import check_writable_folder
from odgpf_sumo.cli.animate import run_animate
from odgpf_sumo.cli.batch import run_batch_command
from odgpf_sumo.cli.parser import SCENARIO_FLAGS, WARMUP_AUTO, build_parser, invocation, program_name
from odgpf_sumo.cli.watch import animate_after, check_watch_options, run_options
from odgpf_sumo.config import Config
from odgpf_sumo.errors import ConfigError, UserError
from odgpf_sumo.sim.catalogue import describe, scenario_names
from odgpf_sumo.sumo.network import bundled_networks, resolve_network
from odgpf_sumo.version import __version__

EXIT_USER_ERROR = 2


class Notices:
    """What the command says before its run proceeds, held until ``release`` (the inputs are checked: the
    demand made, SUMO started once) and then said in order; said at once after that. A bad input's error
    thus prints alone. Python warnings (``warnings.warn``, e.g. a configuration's provenance) come here too,
    as ``warning:`` lines, while ``capture`` is active."""

    def __init__(self) -> None:
        self._held: list[tuple[str, bool]] = []
        self.released = False

    def say(self, text: str, stderr: bool = False) -> None:
        if self.released:
            print(text, file=sys.stderr if stderr else sys.stdout, flush=stderr)
        else:
            self._held.append((text, stderr))

    def warn(self, text: str) -> None:
        self.say(f"warning: {text}", stderr=True)

    def release(self) -> None:
        """The run proceeds: say what was held."""
        self.released = True
        held, self._held = self._held, []
        for text, stderr in held:
            self.say(text, stderr)

    def _show(self, message, category, filename, lineno, file=None, line=None) -> None:  # the warnings API
        self.warn(str(message))

    @contextlib.contextmanager
    def capture(self):
        """Python warnings become this object's ``warning:`` lines."""
        with warnings.catch_warnings():
            warnings.simplefilter("default")
            warnings.showwarning = self._show
            yield self


def flag_overrides(args: argparse.Namespace) -> dict[str, dict[str, object]]:
    """The configuration keys that flags set, as ``overrides`` by section."""
    overrides: dict[str, dict[str, object]] = {}
    scen = {key: getattr(args, attr) for attr, (key, _) in SCENARIO_FLAGS.items() if getattr(args, attr) is not None}
    if args.require_fit:
        scen["require_fit"] = True
    if scen:
        overrides["scenario"] = scen
    if args.seed is not None:
        overrides["simulation"] = {"seed": args.seed}
    if args.minimum_rule is not None:
        overrides.setdefault("field", {})["minimum_rule"] = args.minimum_rule
    if args.tie_side is not None:
        overrides.setdefault("field", {})["tie_side"] = args.tie_side
    if args.road_boundaries:
        overrides["controller"] = {"road_boundaries": True}
    if args.predict_s is not None:
        overrides.setdefault("field", {})["predict_s"] = args.predict_s
    if args.speed_law is not None:
        overrides.setdefault("controller", {})["speed_law"] = args.speed_law
    if args.warmup == WARMUP_AUTO:
        overrides["traffic"] = {"warmup_until_traffic": True}
    elif args.warmup is not None:  # a fixed warm-up of that many seconds
        overrides["traffic"] = {"warmup_s": args.warmup, "warmup_until_traffic": False}
    if args.lateral_resolution is not None:
        overrides.setdefault("simulation", {})["lateral_resolution_m"] = args.lateral_resolution
    if args.lane_change_duration is not None:
        overrides.setdefault("simulation", {})["lane_change_duration_s"] = args.lane_change_duration
    return overrides


def effective_config(args: argparse.Namespace, network) -> tuple[Config, Path]:
    """Defaults <- the folder's scenario.toml (or --config) <- the flags, checked; (config, its folder)."""
    config, config_dir = base_config(network, args.config, scenario=args.scenario)
    try:
        config = apply_overrides(config, flag_overrides(args))
    except ConfigError as exc:
        message = str(exc)
        for key, flag in SCENARIO_FLAGS.values():
            message = message.replace(f"scenario.{key}", flag)
        raise ConfigError(message) from None
    config = apply_traffic(config, network, config_dir, args.traffic, args.traffic_file,
                           names=("--traffic", "--traffic-file"))
    return apply_additional(config, network, config_dir, args.additional, name="--additional"), config_dir


def check_batch_flags(args: argparse.Namespace, config: Config) -> None:
    """The batch flags' rules, checked before anything runs: without --batch none of them; with it, the API's
    (api.run.check_batch_options)."""
    if args.batch is None:
        for flag, value in (("--workers", args.workers), ("--scheduler", args.scheduler),
                            ("--dask-security", args.dask_security),
                            ("--retry-failed", args.retry_failed or None), ("--task-timeout", args.task_timeout),
                            ("--keep-trajectories", args.keep_trajectories or None)):
            if value is not None:
                raise UserError(f"{flag} needs --batch K")
        return
    first = config.simulation.seed
    check_batch_options(config, range(first, first + args.batch), workers=args.workers, scheduler=args.scheduler,
                        dask_security=args.dask_security, names=CLI_NAMES)  # the API's rules, in flags


def default_out_dir(name: str, args: argparse.Namespace | None = None, config: Config | None = None) -> Path:
    """results/<network>-<time>; a batch's folder is named by its command instead, so that the
    same command again finds it and runs only what is missing."""
    if args is not None and config is not None and args.batch is not None:
        traffic = (f"traffic{config.traffic.vehicles}" if config.traffic.vehicles
                   else Path(config.traffic.route_files[0]).name.split(".")[0])
        first = config.simulation.seed
        return Path("results") / f"{name}-{traffic}-seeds{first}-{first + args.batch - 1}"
    stamp = _dt.datetime.now().strftime("%Y%m%d-%H%M%S")
    return Path("results") / f"{name}-{stamp}"


def list_networks() -> int:
    networks = bundled_networks()
    if not networks:
        print("no bundled networks")
    for name, folder in networks.items():
        print(f"{name:<20} {folder}")
    return 0


def run(argv: Sequence[str] | None = None, notices: Notices | None = None) -> int:
    """Parse, check, run, write. Raises UserError for bad input; ``notices`` hold what is said before the
    run proceeds (by default they are said at once)."""
    if notices is None:
        notices = Notices()
        notices.release()
    prog = program_name()
    argv = sys.argv[1:] if argv is None else list(argv)
    if argv[:1] == ["animate"]:  # the sub-command: odgpf-sumo animate RESULTS_DIR
        return run_animate(argv[1:], prog)
    args = build_parser(prog).parse_args(argv)
    args.command_line = " ".join([invocation(prog), *map(shlex.quote, argv)])  # for [provenance]
    if args.list_networks:
        return list_networks()
    if args.list_scenarios:
        for name in scenario_names():
            print(f"{name:<12} {describe(name)}")
        return 0
    if args.network is None:
        raise UserError("give a network: a folder, a .net.xml or .sumocfg file, or a bundled network's name "
                        "(--list-networks names them)")
    if args.functions is not None and not args.functions.strip(", "):
        raise UserError("--functions is empty")
    if args.out is not None:  # before anything slow: a folder that cannot take the results
        check_writable_folder(args.out)
    network = resolve_network(args.network)
    config, _ = effective_config(args, network)
    if args.controller is not None and not args.controller.strip(", "):
        raise UserError("--controller is empty")
    config, functions = choose_functions(config, args.functions, for_workers=args.batch is not None,
                                         controllers=args.controller)
    check_batch_flags(args, config)
    check_watch_options(args)
    prepared = place(network, config, functions, fallback=args.scenario is not None)
    placement = prepared.placement
    if placement.auto_chosen:
        why = "the folder's lane does not hold it (see the warning)" if placement.note else "no lane given"
        notices.say(f"{why}: the scenario goes on the best straight stretch, {placement.describe()}")
    if placement.fit_warning:
        notices.warn(placement.fit_warning)
    out_dir = args.out if args.out is not None else default_out_dir(network.name, args, prepared.config)
    check_writable_folder(out_dir)
    stale = claim_folder(out_dir, batch=args.batch is not None, overwrite=args.overwrite)
    if args.batch is not None:
        return run_batch_command(args, prog, prepared, out_dir, notices)
    return _run_single(args, prog, prepared, out_dir, stale, notices)


def _run_single(args: argparse.Namespace, prog: str, prepared: Prepared, out_dir: Path,
                stale: Sequence[Path] = (), notices: Notices | None = None) -> int:
    """All functions in one seed's conditions: summary.csv, timeseries.csv, config.toml, figures."""
    cmd = invocation(prog)
    header = scenario_header(f"{prog} {args.network}", prepared, f"{cmd} {args.network} --config <this file>")
    clear(list(stale))  # --overwrite: the previous run's files go before this run writes any
    results = run_prepared(prepared, out_dir, header, command=args.command_line,
                           on_ready=None if notices is None else notices.release, **run_options(args))
    results.save(out_dir, figures=not args.no_figures)
    for r in results.runs:
        s = r.result.summary
        traffic = "" if not results.in_traffic else (f"  traffic {r.mean_vehicles:.1f} vehicles, "
                                                     f"{r.removed_at_start} removed at the start, "
                                                     + (f"{r.ahead_at_start} ahead of the ego before the obstacle, "
                                                        if r.ahead_at_start else "") +
                                                     f"warm-up {r.warmup_s:g} s")
        print(f"{r.function:>12}: reached_goal={s.reached_goal} collided={s.collided} "
              f"min_gap={s.min_gap_m:.2f} m  peak |a_c|={s.max_abs_lat_acc_mps2:.2f} m/s^2  "
              f"initial minimum {s.initial_min_angle_deg:+.2f} deg{traffic}")
    for line in results.warnings:
        print(f"warning: {line}", file=sys.stderr)
    print(f"results: {out_dir}")
    animation = animate_after(args, out_dir)
    if animation is not None:
        print(f"animation: {animation}")
    return 0


def one_line(text: str) -> str:
    """``text`` on one line: newlines, NUL and other control characters escaped as Python writes them."""
    return "".join(c if c.isprintable() or c == " " else repr(c)[1:-1] for c in text)


def main(argv: Sequence[str] | None = None) -> int:
    notices = Notices()  # what the run would say first: dropped if the input turns out bad
    try:
        with notices.capture():
            code = run(argv, notices)
        notices.release()  # a command that ran nothing (e.g. --list-networks) held nothing
        return code
    except UserError as exc:
        print(f"error: {one_line(str(exc))}", file=sys.stderr)
        return EXIT_USER_ERROR
    except KeyboardInterrupt:
        print("error: interrupted", file=sys.stderr)
        return 130
    except OSError as exc:  # the system refused a file (disk full, a folder gone mid-run): not a bug
        if exc.filename is None:
            notices.release()  # with a bug, all that was said helps the report
            return _bug()
        print(f"error: {one_line(f'{exc.strerror or exc}: {exc.filename}')}", file=sys.stderr)
        return EXIT_USER_ERROR
    except Exception:  # a bug in the package: say so, with its traceback
        notices.release()  # with a bug, all that was said helps the report
        return _bug()


EXIT_BUG = 1


def _bug() -> int:
    """A traceback and one line asking to report it."""
    traceback.print_exc()
    print(f"error: this is a bug in odgpf-sumo {__version__}; please report it with the command line and the "
          f"traceback above", file=sys.stderr)
    return EXIT_BUG


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
