"""Surrounding traffic: a seeded random demand from SUMO's randomTrips, or a given route file.

A random demand for about N vehicles is a stream of trips (SUMO routes each
when it departs), one every ``period_s`` seconds, each from a random position
on its first edge. By Little's law the number of vehicles in the network is
the departure rate times the mean trip time, so ``period_s = T / N``; ``T`` is
the mean free-flow time of a sample of trips routed by duarouter, times
``DELAY_FACTOR``. The network fills within about two trip times, which the
warm-up (at a coarse step, see sim/traffic.py) covers.

A demand can be focused (``Focus``): its trips' first and last edges are then
drawn with weights that fall off with the distance from a point, so that more
of them pass by it (e.g. the ego's stretch, to put traffic within lidar range).

Each seed's trips are generated once and cached under ``cache_dir``, named by
a hash of everything that shapes them; an existing file is used as it is.
"""

from __future__ import annotations

import hashlib
import importlib.util
import io
import json
import math
import os
import sys
import tempfile
import xml.etree.ElementTree as ET
from contextlib import contextmanager, redirect_stderr, redirect_stdout
from dataclasses import dataclass
from pathlib import Path
from types import ModuleType
from typing import Callable, Iterator, Sequence

from odgpf_sumo.atomic import atomic_write_bytes
from odgpf_sumo.errors import ConfigError, NetworkError
from odgpf_sumo.sumo.launch import sumo_home
from odgpf_sumo.sumo.network import SumoNet, read_network

GENERATOR_VERSION = 1
"""Bump when the generated demand changes for the same inputs (invalidates caches)."""

DELAY_FACTOR = 1.6
"""Mean trip time over mean free-flow trip time. Measured on square_crossroad
(signalised crossroads, 50 km/h): 122 s / 73 s = 1.67 (docs/batch.md)."""

MIN_DISTANCE_FRACTION = 0.25
"""A trip's ends are at least this fraction of the network's diagonal apart."""

CALIBRATION_TRIPS = 200
"""Routed trips in the sample that gives the mean free-flow trip time."""

TRIP_ATTRIBUTES = 'departLane="best" departSpeed="max"'
"""Trip attributes: insert on the best lane at the highest safe speed."""


@dataclass(frozen=True)
class Focus:
    """Trips weighted towards a point: an edge's weight as a trip's first or last edge is
    ``floor + exp(-(d / scale_m)^2)``, d from the midpoint between the edge's ends to (x_m, y_m) [m]
    (randomTrips' ``--weights-prefix``). With the defaults, an edge 250 m away weighs 0.42 of one at the
    point, and one 500 m or more away about 0.05."""

    x_m: float
    y_m: float
    scale_m: float = 250.0
    floor: float = 0.05

    def __post_init__(self) -> None:
        if not (self.scale_m > 0.0 and math.isfinite(self.scale_m)):
            raise ConfigError(f"a focus needs a positive scale, got {self.scale_m!r}")
        if not (self.floor >= 0.0 and math.isfinite(self.floor)):
            raise ConfigError(f"a focus needs a non-negative floor, got {self.floor!r}")

    def edge_weights(self, net: SumoNet) -> dict[str, float]:
        """The weight of every passenger edge of the sumolib ``net`` (internal edges have none)."""
        weights = {}
        for edge in net.getEdges():
            if edge.getFunction() == "internal" or not edge.allows("passenger"):
                continue
            shape = edge.getShape()
            mx, my = 0.5 * (shape[0][0] + shape[-1][0]), 0.5 * (shape[0][1] + shape[-1][1])
            d = math.hypot(mx - self.x_m, my - self.y_m)
            weights[edge.getID()] = self.floor + math.exp(-((d / self.scale_m) ** 2))
        return weights

    def write_weight_files(self, net: SumoNet, prefix: Path) -> None:
        """randomTrips' ``PREFIX.src.xml`` and ``PREFIX.dst.xml`` (edgedata), the same weights in both."""
        lines = ["<edgedata>", '    <interval id="focus" begin="0" end="1e9">']
        lines += [f'        <edge id="{edge}" value="{100.0 * w:.4f}"/>'
                  for edge, w in sorted(self.edge_weights(net).items())]
        text = "\n".join([*lines, "    </interval>", "</edgedata>", ""])
        for suffix in (".src.xml", ".dst.xml"):
            Path(f"{prefix}{suffix}").write_text(text)


@dataclass(frozen=True)
class Demand:
    """The traffic of one batch: route files per seed and the simulation's begin [s].

    ``vehicles > 0`` is a random demand (one trip file per seed, built on first
    use); otherwise the given ``route_files`` serve every seed.
    """

    label: str
    """What runs.csv's ``traffic`` column says: the vehicle count, or the route files' names."""
    begin_s: float
    net_file: Path
    vehicles: int = 0
    period_s: float = 0.0
    end_s: float = 0.0
    min_distance_m: float = 0.0
    cache_dir: Path | None = None
    route_files: tuple[Path, ...] = ()
    """A given demand's route files (absolute), in SUMO's loading order; () for a random demand."""
    focus: Focus | None = None
    """Weight the trips' first and last edges towards a point; None (the default): uniform."""
    allow_fringe: bool = False
    """randomTrips' ``--allow-fringe``: trips may start on edges that leave the network and end on edges that
    enter it (one-edge trips). Set only where randomTrips finds no trip without it (``random_demand``), e.g. a
    road whose edges all end in dead ends (networks/two_lane_road)."""
    short_end_s: float = 0.0
    """A random demand's trips up to here (0: ``end_s``) serve what departs before it: randomTrips' trips up to
    it are the first ones of the whole demand (the same seed, the same departures), so a simulation that ends
    ``DEMAND_MARGIN_S`` before it runs on them as on the whole demand, for a tenth of the trips to make and
    for SUMO to load (sim.traffic: a warm-up that ends with its fixed part, and its runs)."""

    def __post_init__(self) -> None:
        object.__setattr__(self, "route_files", tuple(Path(p) for p in self.route_files))

    @property
    def route_file(self) -> Path | None:
        """The first given route file (None for a random demand)."""
        return self.route_files[0] if self.route_files else None

    def files_of_seed(self, seed: int, short: bool = False) -> tuple[Path, ...]:
        """The route files of ``seed``'s traffic, generated now if not cached; ``short``: a random demand's
        trips up to ``short_end_s`` only."""
        if self.route_files:
            return self.route_files
        return (random_trips(self, seed, self.short_end_s if short and self.short_end_s else None),)


def _file_digest(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def _key(*parts: object) -> str:
    return hashlib.sha256(json.dumps([str(p) for p in parts]).encode()).hexdigest()[:16]


def _random_trips_module() -> ModuleType:
    """SUMO's tools/randomTrips.py from the installed eclipse-sumo, imported once per process."""
    name = "_odgpf_randomTrips"
    if name in sys.modules:
        return sys.modules[name]
    path = sumo_home() / "tools" / "randomTrips.py"
    spec = importlib.util.spec_from_file_location(name, path)
    if spec is None or spec.loader is None:
        raise NetworkError(f"cannot load SUMO's {path}")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    # randomTrips found "a" duarouter when imported; use the one of this SUMO
    setattr(module, "DUAROUTER", str(sumo_home() / "bin" / "duarouter"))
    sys.modules[name] = module
    return module


@contextmanager
def _captured_output() -> Iterator[Callable[[], str]]:
    """This process's stdout and stderr, Python's streams and file descriptors 1 and 2 (so duarouter's too), into
    a buffer and a temporary file while the block runs; yields a function that returns what was written."""
    with tempfile.TemporaryFile() as sink, io.StringIO() as python_output:
        sys.stdout.flush()
        sys.stderr.flush()
        saved = os.dup(1), os.dup(2)
        os.dup2(sink.fileno(), 1)
        os.dup2(sink.fileno(), 2)

        def text() -> str:
            sink.seek(0)
            return python_output.getvalue() + sink.read().decode("utf-8", "replace")

        try:
            with redirect_stdout(python_output), redirect_stderr(python_output):
                yield text
        finally:
            for fd, copy in zip((1, 2), saved):
                os.dup2(copy, fd)
                os.close(copy)


def _sumo_error(output: str) -> str:
    """The first ``Error`` line of a SUMO tool's output, as ': Error: ...' ('' for none)."""
    line = next((ln.strip() for ln in output.splitlines() if ln.strip().startswith("Error")), "")
    return f": {line}" if line else ""


def _run_random_trips(args: list[str]) -> str:
    """SUMO's randomTrips with ``args``; what it and duarouter printed (not shown: one error line at most)."""
    rt = _random_trips_module()
    with _captured_output() as output:
        try:
            rt.main(rt.get_options(args))
        except SystemExit as exc:  # randomTrips exits on bad options or unroutable networks
            raise NetworkError(f"randomTrips failed (exit {exc.code}) with {' '.join(args)}"
                               f"{_sumo_error(output())}") from None
        except FileNotFoundError as exc:  # duarouter wrote no routes (e.g. every lane's speed is 0)
            raise NetworkError(f"randomTrips failed with {' '.join(args)}: duarouter wrote no {Path(exc.filename).name}"
                               f"{_sumo_error(output())}") from None
        out: str = output()
        return out


def _common_args(net_file: Path, min_distance_m: float, seed: int, allow_fringe: bool = False) -> list[str]:
    """randomTrips' options. Trips start at a random position of their first edge; with ``allow_fringe``
    (a road of dead ends, where every trip is one edge) at its start instead, so cars enter at the road's
    ends: from a random position, one that cannot go because the spot is taken would hold back every later
    departure on its edge (SUMO inserts an edge's vehicles in order)."""
    return ["-n", str(net_file), "--seed", str(seed), "--vclass", "passenger",
            *([] if allow_fringe else ["--random-departpos"]),
            "--min-distance", repr(float(min_distance_m)), "--trip-attributes", TRIP_ATTRIBUTES,
            "--threads", "1", *(["--allow-fringe"] if allow_fringe else [])]


def network_diagonal_m(net: SumoNet) -> float:
    """Length of the diagonal of the network's bounding box [m]."""
    (x0, y0), (x1, y1) = net.getBBoxXY()
    return math.hypot(x1 - x0, y1 - y0)


def free_flow_trip_time_s(net_file: Path, net: SumoNet, min_distance_m: float, allow_fringe: bool = False) -> float:
    """Mean free-flow time [s] of CALIBRATION_TRIPS trips (seed 0) routed by duarouter.

    About 0.3 s on square_crossroad; computed once per command, writes nothing
    that stays (so a bad command still leaves no files behind).
    """
    with tempfile.TemporaryDirectory(prefix="odgpf-calibration-") as tmp:
        routes = Path(tmp) / "sample.rou.xml"
        output = _run_random_trips([*_common_args(net_file, min_distance_m, 0, allow_fringe), "-o",
                                    str(Path(tmp) / "sample.trips.xml"), "-r", str(routes), "--validate", "-b", "0",
                                    "-e", str(CALIBRATION_TRIPS), "-p", "1"])
        times = []
        for route in ET.parse(routes).getroot().iter("route"):
            edges = [net.getEdge(e) for e in route.get("edges", "").split()]
            times.append(sum(e.getLength() / e.getSpeed() for e in edges))
    if not times:
        raise NetworkError(f"randomTrips found no routable trips in {net_file} (a trip's ends at least "
                           f"{min_distance_m:.0f} m apart, {MIN_DISTANCE_FRACTION:g} of the network's diagonal"
                           f"{', one-edge trips allowed' if allow_fringe else ''}){_sumo_error(output)}")
    out: float = sum(times) / len(times)
    return out


def random_demand(net_file: Path, vehicles: int, begin_s: float, end_s: float, cache_dir: Path,
                  focus: Focus | None = None) -> Demand:
    """A random demand of about ``vehicles`` vehicles, departing from ``begin_s`` to ``end_s`` [s].

    The period comes from the unfocused calibration sample even with a ``focus``.
    """
    if vehicles <= 0:
        raise ConfigError("a random demand needs at least one vehicle")
    if end_s <= begin_s:
        raise ConfigError("a random demand needs an end after its begin")
    net = read_network(net_file)
    min_distance = MIN_DISTANCE_FRACTION * network_diagonal_m(net)
    allow_fringe = False
    try:
        free_flow_s = free_flow_trip_time_s(net_file, net, min_distance)
    except NetworkError as exc:
        if "allow-fringe" not in str(exc):
            raise
        allow_fringe = True  # every edge is a fringe edge (dead ends): one-edge trips are the only ones
        free_flow_s = free_flow_trip_time_s(net_file, net, min_distance, allow_fringe=True)
    trip_time = DELAY_FACTOR * free_flow_s
    return Demand(label=str(vehicles), begin_s=float(begin_s), net_file=net_file, vehicles=vehicles,
                  period_s=trip_time / vehicles, end_s=float(end_s), min_distance_m=min_distance,
                  cache_dir=cache_dir, focus=focus, allow_fringe=allow_fringe)


def file_demand(net_file: Path, route_files: Path | Sequence[Path], begin_s: float) -> Demand:
    """A given demand of one or several route files; a negative ``begin_s`` means their earliest departure."""
    files = (Path(route_files),) if isinstance(route_files, (str, Path)) else tuple(Path(p) for p in route_files)
    if not files:
        raise ConfigError("a given demand needs at least one route file")
    for route_file in files:
        if not route_file.is_file():
            raise ConfigError(f"no such route file: {route_file}")
    begin = earliest_departure_s(*files) if begin_s < 0 else float(begin_s)
    return Demand(label=",".join(p.name for p in files), begin_s=begin, net_file=net_file,
                  route_files=tuple(p.resolve() for p in files))


def earliest_departure_s(*route_files: Path) -> float:
    """The earliest numeric ``depart`` (vehicles, trips) or ``begin`` (flows) over route files [s]
    (a file with no departures, e.g. only vTypes, is passed over while another has some)."""
    earliest = min(_earliest_in(p) for p in route_files) if route_files else math.inf
    if not math.isfinite(earliest):
        names = ", ".join(str(p) for p in route_files)
        raise ConfigError(f"route file {names} has no vehicle with a numeric departure time")
    return earliest


def _earliest_in(route_file: Path) -> float:
    earliest = math.inf
    try:
        for _, elem in ET.iterparse(route_file):
            attr = "begin" if elem.tag == "flow" else "depart" if elem.tag in ("vehicle", "trip") else None
            if attr is not None:
                try:
                    earliest = min(earliest, float(elem.get(attr, "nan")))
                except ValueError:  # 'triggered' and the like
                    pass
            elem.clear()
    except ET.ParseError as exc:
        raise ConfigError(f"cannot read route file {route_file}: {exc}") from None
    return earliest


def random_trips(demand: Demand, seed: int, end_s: float | None = None) -> Path:
    """The trip file of ``seed``'s random traffic (up to ``end_s``, default the demand's end), generated and
    cached on first use."""
    end_s = demand.end_s if end_s is None else float(end_s)
    parts = [GENERATOR_VERSION, _file_digest(demand.net_file), demand.vehicles, demand.period_s,
             demand.begin_s, end_s, demand.min_distance_m, TRIP_ATTRIBUTES]
    if demand.focus is not None:  # only then: an unfocused demand keeps the cache files it always had
        f = demand.focus
        parts.append(f"focus {f.x_m!r} {f.y_m!r} {f.scale_m!r} {f.floor!r}")
    if demand.allow_fringe:  # likewise
        parts.append("allow-fringe, from the ends")
    key = _key(*parts)
    if demand.cache_dir is None:
        raise ValueError(f"demand {demand.label}: random trips need a cache_dir (random_demand sets it)")
    target = demand.cache_dir / f"traffic-{demand.vehicles}-{key}" / f"seed{seed}.trips.xml"
    if target.is_file():
        return target
    with tempfile.TemporaryDirectory(prefix="odgpf-trips-") as tmp:
        raw = Path(tmp) / "raw.trips.xml"
        weights = []
        if demand.focus is not None:
            prefix = Path(tmp) / "focus"
            demand.focus.write_weight_files(read_network(demand.net_file), prefix)
            weights = ["--weights-prefix", str(prefix)]
        _run_random_trips([*_common_args(demand.net_file, demand.min_distance_m, seed, demand.allow_fringe),
                           "-o", str(raw),
                           "--no-validate", "--prefix", "t", "-b", repr(demand.begin_s), "-e", repr(end_s),
                           "-p", repr(demand.period_s), *weights])
        root = ET.parse(raw).getroot()
    # written again without randomTrips' header comment, which holds the time of day
    tree = ET.ElementTree(root)
    ET.indent(tree)
    atomic_write_bytes(target, ET.tostring(root, encoding="utf-8", xml_declaration=True) + b"\n")
    return target
