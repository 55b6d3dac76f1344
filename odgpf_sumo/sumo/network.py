"""Finding and reading a network with sumolib, into the plain road model of ``core.road``.

A network argument (``resolve_network``) names a folder, a ``.net.xml`` or
``.net.xml.gz`` file, a ``.sumocfg`` file, or a network shipped in the package
(``bundled_networks``).
"""

from __future__ import annotations

import gzip
import re
import subprocess
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from importlib import resources
from pathlib import Path
from typing import Any

import sumolib

from odgpf_sumo.core.road import Lane, RoadNetwork
from odgpf_sumo.errors import NetworkError
from odgpf_sumo.sumo.launch import sumo_binary

SumoNet = Any
"""sumolib's ``Net`` (sumolib has no type information)."""

NET_SUFFIXES = (".net.xml", ".net.xml.gz")
"""The file names that are networks."""

SCENARIO_FILE = "scenario.toml"
"""A network folder's own scenario settings."""


@dataclass(frozen=True)
class NetworkInput:
    """What a network argument names: the net file and, from a .sumocfg, its demand, additional files and begin."""

    net_file: Path
    """The network file, absolute."""
    name: str
    """The network's name (the folder's, or the file's without suffix), e.g. for results folder names."""
    folder: Path | None = None
    """The folder whose scenario.toml applies: the folder given, or the file's folder if it holds a
    scenario.toml; None otherwise."""
    route_files: tuple[Path, ...] = ()
    """A .sumocfg's <route-files>, absolute."""
    additional_files: tuple[Path, ...] = ()
    """A .sumocfg's <additional-files>, absolute."""
    begin_s: float | None = None
    """A .sumocfg's <begin> [s]."""


def _net_name(path: Path) -> str:
    for suffix in NET_SUFFIXES:
        if path.name.endswith(suffix):
            return path.name[: -len(suffix)]
    return path.name


def find_network(folder: Path) -> Path:
    """The ``.net.xml`` or ``.net.xml.gz`` file in ``folder`` (the one named after the folder if there are several)."""
    folder = Path(folder)
    if not folder.exists():
        raise NetworkError(f"no such folder: {folder}")
    if not folder.is_dir():
        raise NetworkError(f"not a folder: {folder}")
    nets = sorted(p for suffix in NET_SUFFIXES for p in folder.glob(f"*{suffix}") if p.is_file())
    if not nets:
        raise NetworkError(f"no .net.xml or .net.xml.gz file in {folder}")
    if len(nets) == 1:
        return nets[0]
    named = [folder / f"{folder.resolve().name}{suffix}" for suffix in NET_SUFFIXES]
    named = [p for p in named if p in nets]
    if len(named) == 1:
        return named[0]
    raise NetworkError(f"several network files in {folder}: {', '.join(p.name for p in nets)}")


def bundled_networks() -> dict[str, Path]:
    """Name -> folder of each network shipped in the package (``odgpf_sumo.networks``; in a source
    checkout, the repository's ``networks/`` folder)."""
    root = _bundled_root()
    if root is None:
        return {}
    return {p.name: p for p in sorted(root.iterdir())
            if p.is_dir() and any(next(p.glob(f"*{s}"), None) for s in NET_SUFFIXES)}


def _bundled_root() -> Path | None:
    try:
        root = Path(str(resources.files("odgpf_sumo.networks")))
        if root.is_dir():
            return root
    except (ModuleNotFoundError, TypeError, ValueError):  # a source tree: networks/ is not inside odgpf_sumo/
        pass
    checkout = Path(__file__).resolve().parents[2] / "networks"
    return checkout if checkout.is_dir() else None


def resolve_network(spec: str | Path) -> NetworkInput:
    """What ``spec`` names: a folder with a network file (``find_network``), a ``.net.xml`` or
    ``.net.xml.gz`` file, a ``.sumocfg`` file, or, when no such path exists, a bundled network's
    name. NetworkError with one line otherwise."""
    text = str(spec)
    if not text.strip():
        raise NetworkError("no network given")
    path = Path(text).expanduser()
    if not path.exists():
        bundled = bundled_networks()
        if text in bundled:
            return _folder_input(bundled[text])
        names = ", ".join(bundled) or "none"
        raise NetworkError(f"no such file, folder or bundled network: {text} (bundled networks: {names})")
    if path.is_dir():
        return _folder_input(path)
    path = path.resolve()
    if path.name.endswith(".sumocfg"):
        return _sumocfg_input(path)
    if path.name.endswith(NET_SUFFIXES):
        return NetworkInput(net_file=path, name=_net_name(path), folder=_scenario_folder(path.parent))
    raise NetworkError(f"not a network: {path} (give a folder, a .net.xml, .net.xml.gz or .sumocfg file, "
                       f"or a bundled network's name)")


def _folder_input(folder: Path) -> NetworkInput:
    folder = folder.resolve()
    return NetworkInput(net_file=find_network(folder).resolve(), name=folder.name, folder=folder)


def _scenario_folder(folder: Path) -> Path | None:
    return folder if (folder / SCENARIO_FILE).is_file() else None


SUMOCFG_OPTIONS = {
    "net-file": "net", "net": "net", "n": "net",
    "route-files": "routes", "routes": "routes", "r": "routes",
    "additional-files": "additional", "additional": "additional", "a": "additional",
    "begin": "begin", "b": "begin",
}
"""The options read from a .sumocfg, by their names and SUMO's synonyms."""


def _sumocfg_input(cfg: Path) -> NetworkInput:
    try:
        root = ET.parse(cfg).getroot()
    except (OSError, ET.ParseError) as exc:
        raise NetworkError(f"cannot read {cfg}: {exc}") from None
    values: dict[str, str] = {}
    for elem in root.iter():
        key = SUMOCFG_OPTIONS.get(elem.tag)
        if key is not None and elem.get("value") is not None:
            values[key] = elem.get("value", "")
    nets = _file_list(values.get("net", ""), cfg)
    if not nets:
        raise NetworkError(f"{cfg} names no net-file")
    if len(nets) > 1:
        raise NetworkError(f"{cfg} names several net-files: {values['net']}")
    begin = None
    if values.get("begin", "").strip():
        begin = _sumo_time_s(values["begin"], cfg)
    return NetworkInput(net_file=nets[0], name=cfg.name[: -len(".sumocfg")] or _net_name(nets[0]),
                        folder=_scenario_folder(cfg.parent),
                        route_files=_file_list(values.get("routes", ""), cfg),
                        additional_files=_file_list(values.get("additional", ""), cfg), begin_s=begin)


def _file_list(value: str, cfg: Path) -> tuple[Path, ...]:
    """A SUMO file list (separated by commas or spaces), relative to the .sumocfg's folder; each must exist."""
    files = []
    for item in re.split(r"[,\s]+", value.strip()):
        if not item:
            continue
        path = (cfg.parent / Path(item).expanduser()).resolve()
        if not path.is_file():
            raise NetworkError(f"{cfg.name} names a file that does not exist: {item} ({path})")
        files.append(path)
    return tuple(files)


def _sumo_time_s(value: str, cfg: Path) -> float:
    """A SUMO time: seconds, or [[D:]H:]M:S."""
    try:
        parts = [float(p) for p in value.strip().split(":")]
        if len(parts) > 4 or any(p < 0 for p in parts[:-1]):
            raise ValueError
        seconds = 0.0
        for part, scale in zip(reversed(parts), (1.0, 60.0, 3600.0, 86400.0)):
            seconds += part * scale
        return seconds
    except ValueError:
        raise NetworkError(f"{cfg.name}: begin is not a time: {value!r}") from None


def read_network(net_file: Path, with_internal: bool = False) -> SumoNet:
    """Parse a network with sumolib (junction-internal lanes too with ``with_internal``); a broken file
    is a NetworkError."""
    try:
        net = sumolib.net.readNet(str(net_file), withInternal=with_internal)
    except Exception as exc:  # sumolib raises SAXParseException, KeyError, ValueError, ...
        reason = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
        raise NetworkError(f"cannot read {net_file}: {reason}") from None
    if not net.getEdges(withInternal=False):
        raise NetworkError(f"{net_file} holds no edges")
    return net


def read_road_network(net_file: Path) -> RoadNetwork:
    """The network as a ``RoadNetwork`` (lanes, permissions, straight-on successors); NetworkError if unreadable."""
    return road_network_of(read_network(net_file, with_internal=True), lefthand=is_lefthand(net_file))


def is_lefthand(net_file: Path) -> bool:
    """Whether the network drives on the left: the ``lefthand`` attribute of its ``<net>`` element
    (sumolib does not keep it)."""
    opener = gzip.open if str(net_file).endswith(".gz") else open
    try:
        with opener(net_file, "rb") as f:
            for _, elem in ET.iterparse(f, events=("start",)):
                return elem.tag == "net" and elem.get("lefthand", "false").lower() in ("true", "1")
    except (OSError, ET.ParseError):
        return False
    return False


def road_network_of(net: SumoNet, lefthand: bool = False) -> RoadNetwork:
    """Convert a sumolib network into the plain road model."""
    lanes = []
    for edge in net.getEdges():
        internal = edge.getFunction() == "internal"
        for lane in edge.getLanes():
            lanes.append(Lane(
                lane_id=lane.getID(), edge_id=edge.getID(), index=lane.getIndex(),
                lanes_on_edge=len(edge.getLanes()), shape=tuple((float(x), float(y)) for x, y in lane.getShape()),
                length_m=float(lane.getLength()), width_m=float(lane.getWidth()),
                allows_passenger=bool(lane.allows("passenger")), internal=internal,
            ))
    lengths = {e.getID(): float(e.getLength()) for e in net.getEdges() if e.getFunction() != "internal"}
    successors = {}
    for edge in net.getEdges():
        if edge.getFunction() == "internal":
            continue
        ahead = sorted(to.getID() for to, conns in edge.getOutgoing().items()
                       if any(c.getDirection() == "s" for c in conns) and to.allows("passenger"))
        if ahead:
            successors[edge.getID()] = tuple(ahead)
    junctions = tuple(tuple((float(x), float(y)) for x, y in node.getShape()) for node in net.getNodes()
                      if len(node.getShape() or ()) >= 3)
    return RoadNetwork(tuple(lanes), lengths, successors, lefthand=lefthand, junction_shapes=junctions)


def check_sumo_loads(net_file: Path, additional_files: tuple[Path, ...] = (), route_files: tuple[Path, ...] = (),
                     step_length_s: float | None = None) -> None:
    """Let the ``sumo`` binary load the network (with ``additional_files``, every route of ``route_files``
    and the step length) once, so that what sumolib reads but SUMO rejects (an unknown route, edge or
    vType, a bad departure, an impossible step) becomes a one-line NetworkError naming the files and
    SUMO's reason, instead of a libsumo failure at the start of every run."""
    extra = ["-a", ",".join(str(p) for p in additional_files)] if additional_files else []
    if route_files:
        extra += ["-r", ",".join(str(p) for p in route_files)]
    if step_length_s is not None:
        extra += ["--step-length", repr(float(step_length_s))]
    others = [p.name for p in (*additional_files, *route_files)]
    what = net_file if not others else f"{net_file} with {', '.join(others)}"
    check_sumo_starts(["-n", str(net_file), *extra, "--begin", "0"], what)


def check_sumo_starts(args: list[str], what: object) -> None:
    """Start the ``sumo`` binary with ``args`` (SUMO's options, without the binary; their ``--begin``, if
    any, is also the end, and every route is loaded at once) and let it quit at once; a refusal becomes a
    one-line NetworkError "SUMO cannot load ``what``: SUMO's reason"."""
    begin = args[args.index("--begin") + 1] if "--begin" in args else "0"
    quiet = {"--end": begin, "--route-steps": "0", "--no-step-log": "true", "--no-warnings": "true"}
    extra = [part for option, value in quiet.items() if option not in args for part in (option, value)]
    proc = subprocess.run([sumo_binary(), *args, *extra], capture_output=True, text=True, errors="replace")
    if proc.returncode != 0:
        lines = [ln.strip() for ln in (proc.stderr + proc.stdout).splitlines() if ln.strip()]
        start = next((i for i, ln in enumerate(lines) if ln.startswith("Error")), None)
        if start is None:
            reason = next((ln for ln in lines if not ln.startswith("Warning")), f"exit {proc.returncode}")
        else:  # SUMO's error, with its continuation lines, up to "Quitting"
            rest = [ln for ln in lines[start + 1:] if not ln.startswith(("Warning", "Error"))]
            cut = next((i for i, ln in enumerate(rest) if ln.startswith("Quitting")), len(rest))
            reason = " ".join([lines[start], *rest[:cut]])
        raise NetworkError(f"SUMO cannot load {what}: {reason}")
