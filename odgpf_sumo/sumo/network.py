"""Finding and reading a network with sumolib, into the plain road model of ``core.road``."""

from __future__ import annotations

from pathlib import Path

from odgpf_sumo.core.road import Lane, RoadNetwork
from odgpf_sumo.errors import NetworkError

def find_network(folder: Path) -> Path:
    """The ``.net.xml`` file in ``folder`` (the one named after the folder if there are several)."""
    if not folder.exists():
        raise NetworkError(f"no such folder: {folder}")
    if not folder.is_dir():
        raise NetworkError(f"not a folder: {folder}")
    nets = sorted(folder.glob("*.net.xml"))
    if not nets:
        raise NetworkError(f"no .net.xml file in {folder}")
    if len(nets) == 1:
        return nets[0]
    named = folder / f"{folder.resolve().name}.net.xml"
    if named in nets:
        return named
    raise NetworkError(f"several .net.xml files in {folder}: {', '.join(p.name for p in nets)}")


def read_network(net_file: Path):
    """Parse a network with sumolib; a broken file is a NetworkError."""
    import sumolib

    try:
        net = sumolib.net.readNet(str(net_file), withInternal=False)
    except Exception as exc:  # sumolib raises SAXParseException, KeyError, ValueError, ...
        reason = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
        raise NetworkError(f"cannot read {net_file}: {reason}") from None
    if not net.getEdges():
        raise NetworkError(f"{net_file} holds no edges")
    return net


def read_road_network(net_file: Path) -> RoadNetwork:
    """The network as a ``RoadNetwork`` (lanes, permissions, straight-on successors); NetworkError if unreadable."""
    return road_network_of(read_network(net_file), lefthand=is_lefthand(net_file))


def is_lefthand(net_file: Path) -> bool:
    """Whether the network drives on the left: the ``lefthand`` attribute of its ``<net>`` element
    (sumolib does not keep it)."""
    import gzip
    import xml.etree.ElementTree as ET

    opener = gzip.open if str(net_file).endswith(".gz") else open
    try:
        with opener(net_file, "rb") as f:
            for _, elem in ET.iterparse(f, events=("start",)):
                return elem.tag == "net" and elem.get("lefthand", "false").lower() in ("true", "1")
    except (OSError, ET.ParseError):
        return False
    return False


def road_network_of(net, lefthand: bool = False) -> RoadNetwork:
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
    return RoadNetwork(tuple(lanes), lengths, successors, lefthand=lefthand)


def check_sumo_loads(net_file: Path) -> None:
    """Let the ``sumo`` binary load the network once, so a network that sumolib reads but SUMO
    rejects becomes a one-line NetworkError instead of a libsumo failure mid-run."""
    import subprocess

    from odgpf_sumo.sumo.launch import sumo_binary

    proc = subprocess.run([sumo_binary(), "-n", str(net_file), "--begin", "0", "--end", "0", "--no-step-log", "true",
                           "--no-warnings", "true"], capture_output=True, text=True)
    if proc.returncode != 0:
        lines = [ln.strip() for ln in (proc.stderr + proc.stdout).splitlines() if ln.strip()]
        reason = next((ln for ln in lines if ln.startswith("Error")), lines[0] if lines else f"exit {proc.returncode}")
        raise NetworkError(f"SUMO cannot load {net_file}: {reason}")
