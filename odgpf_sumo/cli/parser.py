"""The command line's options: argparse, named as the program was called, each default shown, three examples."""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

from odgpf_sumo import __version__
from odgpf_sumo.batch import DEFAULT_TASK_TIMEOUT_S
from odgpf_sumo.config import DEFAULT_LANE_CHANGE_DURATION_S, Config, MinimumRule, SpeedLaw, TieSide
from odgpf_sumo.core.functions import BUILTIN_FUNCTIONS
from odgpf_sumo.errors import UserError

SCENARIO_FLAGS = {
    "obstacle_distance": ("obstacle_distance_m", "--obstacle-distance"),
    "obstacle_offset": ("obstacle_offset_m", "--obstacle-offset"),
    "goal_distance": ("goal_distance_m", "--goal-distance"),
    "speed": ("speed_mps", "--speed"),
}
"""argparse destination -> (scenario key it overrides, the flag named in error messages)."""


def program_name(argv0: str | None = None) -> str:
    """How the program was called: ``run_scenario.py``, ``odgpf-sumo`` or ``python -m odgpf_sumo``."""
    name = Path(sys.argv[0] if argv0 is None else argv0).name
    if name in ("__main__.py", "-m", "-c", ""):
        return "python -m odgpf_sumo"
    return name


def invocation(prog: str) -> str:
    """The command a user types for ``prog``: a script needs ``python`` in front."""
    return f"python {prog}" if prog.endswith(".py") else prog


class OneLineParser(argparse.ArgumentParser):
    """argparse, but a usage error is one ``error:`` line (no usage dump)."""

    def error(self, message: str):  # the argparse API
        raise UserError(message)


def non_negative_int(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not an integer: {text!r}") from None
    if value < 0:
        raise argparse.ArgumentTypeError(f"must not be negative: {text}")
    return value


def positive_int(text: str) -> int:
    value = non_negative_int(text)
    if value == 0:
        raise argparse.ArgumentTypeError("must be at least 1")
    return value


def non_negative_float(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a number: {text!r}") from None
    if not math.isfinite(value) or value < 0:
        raise argparse.ArgumentTypeError(f"must be a non-negative number: {text}")
    return value


def positive_float(text: str) -> float:
    value = non_negative_float(text)
    if value == 0:
        raise argparse.ArgumentTypeError("must be more than 0")
    return value


MAX_TASK_TIMEOUT_S = 7 * 86_400.0
"""--task-timeout is at most a week [s] (a thread's wait takes no more than about 24.8 days)."""
MAX_WORKERS = 1024


def _task_timeout(text: str) -> float:
    value = positive_float(text)
    if value > MAX_TASK_TIMEOUT_S:
        raise argparse.ArgumentTypeError(f"must be at most {MAX_TASK_TIMEOUT_S:g} s (a week): {text}")
    return value


def _workers(text: str) -> int:
    value = positive_int(text)
    if value > MAX_WORKERS:
        raise argparse.ArgumentTypeError(f"must be at most {MAX_WORKERS}: {text}")
    return value


WARMUP_AUTO = "auto"
"""--warmup auto: wait for traffic near the ego (traffic.warmup_until_traffic)."""


def _warmup(text: str) -> str | float:
    """--warmup: 'auto', or a fixed warm-up of S seconds."""
    if text.strip().lower() == WARMUP_AUTO:
        return WARMUP_AUTO
    try:
        return non_negative_float(text)
    except argparse.ArgumentTypeError:
        raise argparse.ArgumentTypeError(f"must be auto or a non-negative number of seconds: {text}") from None


def _examples(prog: str) -> str:
    cmd = invocation(prog)
    return (
        "examples:\n"
        f"  {cmd} square_crossroad --out results/paper\n"
        "      the paper's scenario, all four functions, with its figures\n"
        f"  {cmd} square_crossroad --functions linear,mymodule:steep\n"
        "      your own attractive function (steep in mymodule.py) beside linear\n"
        f"  {cmd} square_crossroad --traffic 100 --batch 50 --seed 0\n"
        "      50 seeds in about 100 random vehicles, every function in each, paired"
    )


def build_parser(prog: str | None = None) -> argparse.ArgumentParser:
    prog = prog or program_name()
    d = Config()
    conf = "(default: the configuration's, {} built in)".format
    p = OneLineParser(
        prog=prog,
        description="Run the paper's ODG-PF obstacle-avoidance scenario in SUMO for the chosen attractive functions. "
                    "An option left out keeps the configuration's value: the network folder's scenario.toml, "
                    "or --config.",
        epilog=_examples(prog), formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.add_argument("network", nargs="?",
                   help="a folder holding a .net.xml (and optionally scenario.toml), a .net.xml, .net.xml.gz or "
                        ".sumocfg file, or a bundled network's name (--list-networks)")
    p.add_argument("--out", type=Path, metavar="DIR",
                   help="results folder (default: results/<network>-<time>; a batch's: named by its command)")
    p.add_argument("--config", type=Path, metavar="FILE",
                   help="a TOML configuration instead of the network folder's scenario.toml, e.g. a run's "
                        "config.toml (default: scenario.toml if there is one, else the built-in values)")
    p.add_argument("--functions", metavar="LIST",
                   help="comma list of " + ", ".join(BUILTIN_FUNCTIONS) + ", all, or your own as module:attr "
                        "(default: the configuration's [run] functions, all built in)")
    p.add_argument("--obstacle-distance", type=float, metavar="M",
                   help="one parked obstacle, its centre ahead of the ego [m]; replaces the configuration's "
                        "obstacles " + conf(d.scenario.obstacles[0].distance_m))
    p.add_argument("--obstacle-offset", type=float, metavar="M",
                   help="one parked obstacle, its centre left of the ego's path [m], signed "
                        + conf(d.scenario.obstacles[0].offset_m))
    p.add_argument("--goal-distance", type=float, metavar="M",
                   help="goal straight ahead of the start [m] " + conf(d.scenario.goal_distance_m))
    p.add_argument("--speed", type=float, metavar="MPS", help="ego speed [m/s] " + conf(d.scenario.speed_mps))
    p.add_argument("--seed", type=non_negative_int, metavar="N",
                   help="SUMO and traffic seed " + conf(d.simulation.seed))
    p.add_argument("--scenario", metavar="NAME",
                   help="a catalogue scenario (--list-scenarios) on top of the network folder's scenario.toml; "
                        "--config and the obstacle flags go on top of it (default: none)")
    p.add_argument("--list-scenarios", action="store_true", help="name the catalogue's scenarios and exit")
    p.add_argument("--keep-trajectories", action="store_true",
                   help="a batch writes each run's trajectories into its folder as trajectories/s<seed>-<function>.csv "
                        "(default: off; a single run always writes trajectories.csv)")
    p.add_argument("--minimum-rule", choices=[r.value for r in MinimumRule],
                   help="how the field's minimum is picked " + conf(d.field.minimum_rule.value))
    p.add_argument("--tie-side", choices=[t.value for t in TieSide],
                   help="where two minima of the field tie (an obstacle dead ahead), the side taken: the network's "
                        "overtaking side (left in right-hand traffic, right in left-hand), left or right "
                        + conf(d.field.tie_side.value))
    p.add_argument("--road-boundaries", action="store_true", default=None,
                   help="beyond the paper: the edges of the ego's carriageway repel in the field "
                        "([controller] road_boundaries) " + conf("off"))
    p.add_argument("--predict-s", type=non_negative_float, metavar="S",
                   help="beyond the paper: each moving vehicle also repels from the outline it sweeps over the next S "
                        "seconds ([field] predict_s; 0: the paper's field) " + conf(d.field.predict_s))
    p.add_argument("--speed-law", choices=[law.value for law in SpeedLaw],
                   help="beyond the paper: how the ego's speed is set, constant (the paper's), free_distance "
                        "(stop within the lidar's free distance) or follow (IDM) ([controller] speed_law) "
                        + conf(d.controller.speed_law.value))
    p.add_argument("--controller", metavar="LIST",
                   help="comma list of controllers to run beside the functions' ODG-PF runs: odgpf, or your own "
                        "as module:attr (docs/api.md) (default: the configuration's [run] controllers, none)")
    p.add_argument("--require-fit", action="store_true", default=None,
                   help="refuse a placement without room for the manoeuvre on same-direction lanes "
                        "(default: the configuration's, off built in)")
    p.add_argument("--additional", metavar="FILE[,FILE]",
                   help="SUMO additional files (vTypes, detectors, ...) to load with the network (default: none "
                        "but the configuration's and a .sumocfg's)")
    p.add_argument("--no-figures", action="store_true",
                   help="write the CSV files and configuration only (default: figures too)")
    p.add_argument("--overwrite", action="store_true",
                   help="replace the previous single run's results in --out, its figures included (default: refuse "
                        "a folder that holds results)")
    p.add_argument("--list-networks", action="store_true", help="name the bundled networks and exit")
    p.add_argument("--version", action="version", version=f"%(prog)s {__version__}",
                   help="print the version and exit")
    t = p.add_argument_group("surrounding traffic and batches (docs/batch.md)")
    t.add_argument("--traffic", type=non_negative_int, metavar="N",
                   help="about N random vehicles in the network (SUMO's randomTrips, seeded); 0: none "
                        "(default: the configuration's, none built in)")
    t.add_argument("--traffic-file", metavar="ROUTES[,ROUTES]",
                   help="a given SUMO demand (routes or trips) instead (default: a .sumocfg's route files, if any)")
    t.add_argument("--warmup", type=_warmup, metavar="auto|S",
                   help=f"auto: traffic runs at least traffic.warmup_s ({d.traffic.warmup_s:g} s built in) around the "
                        f"parked obstacle, then until a traffic vehicle is on the ego's stretch or within lidar range "
                        f"of its start, at most traffic.warmup_max_s ({d.traffic.warmup_max_s:g} s); S: exactly S "
                        f"seconds (default: the configuration's, auto built in)")
    t.add_argument("--lateral-resolution", type=non_negative_float, metavar="M",
                   help="SUMO's sublane model, lanes cut into stripes M m wide, so that traffic sees the ego's "
                        "lateral position (no continuous lane change then); 0: off, the lane-based model "
                        + conf(d.simulation.lateral_resolution_m))
    t.add_argument("--lane-change-duration", type=non_negative_float, metavar="S",
                   help="the lane-based model's lane changes take S seconds (SUMO's --lanechange.duration), so that "
                        "no car moves a lane sideways in one step and traffic sees the ego in both lanes it covers; "
                        "0: in one step; not with --lateral-resolution (default: the configuration's; built in: "
                        f"{DEFAULT_LANE_CHANGE_DURATION_S:g} s in traffic unless --lateral-resolution, else 0)")
    t.add_argument("--batch", type=positive_int, metavar="K", help="run K traffic seeds, --seed S to S+K-1, "
                   "each with every function (writes runs.csv and comparison.csv; default: one run)")
    t.add_argument("--workers", type=_workers, metavar="W",
                   help="worker processes (default: one per core)")
    t.add_argument("--scheduler", metavar="ADDRESS", help="run the batch on the Dask cluster at ADDRESS instead "
                   "(default: local workers)")
    t.add_argument("--dask-security", metavar="FILE", help="for --scheduler tls://...: Dask's TLS settings (CA, the "
                   "client's certificate and key) from FILE, YAML in Dask's config format (default: Dask's own config)")
    t.add_argument("--retry-failed", action="store_true", help="run the batch's failed runs again (default: keep them)")
    t.add_argument("--task-timeout", type=_task_timeout, metavar="S",
                   help=f"end a warm-up or run that takes more than S seconds of wall time and record it as failed "
                        f"(default: {DEFAULT_TASK_TIMEOUT_S:g})")
    from odgpf_sumo.cli.watch import add_watch_arguments  # noqa: PLC0415  (cycle: cli.watch imports cli.parser)

    add_watch_arguments(p)
    return p
