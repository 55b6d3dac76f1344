"""The layers of docs/architecture.md: each folder imports only downward, and only odgpf_sumo.sumo talks to SUMO."""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parents[1] / "odgpf_sumo"

LAYERS = {"core": 1, "sumo": 2, "sim": 3, "report": 4, "batch": 5, "api": 6, "studies": 7, "cli": 7, "env": 7}
"""Rank of each layer: a module may import its own layer and those below it. Layers of one rank stand side by
side and import neither each other: the studies (sweeps, searches), the command line and the Gymnasium environment
all sit on the API."""
SHARED = {"config", "errors", "atomic", "version"}
"""Top-level modules and the config package, which every layer may import; they import only each other."""
ENTRY = {"__init__", "__main__"}
"""The package's entry points sit above everything (they expose the public API)."""
SUMO_MODULES = {"libsumo", "traci", "sumolib", "sumo"}
"""SUMO's own Python modules (``sumo`` is the eclipse-sumo wheel)."""
NOT_IN_CORE = SUMO_MODULES | {"matplotlib", "pandas", "dask", "distributed"}


def _layer_of(parts: tuple[str, ...]) -> str:
    """The layer of a module path inside odgpf_sumo, e.g. ('core', 'lidar') -> 'core'."""
    head = parts[0]
    if head in SHARED:
        return "shared"
    if head in ENTRY:
        return "entry"
    return head


def _rank(layer: str) -> int:
    return {"shared": 0, "entry": 99}.get(layer, LAYERS.get(layer, -1))


def _modules():
    for path in sorted(PACKAGE.rglob("*.py")):
        rel = path.relative_to(PACKAGE).with_suffix("")
        if rel.parts[0] == "networks":
            continue
        yield path, rel.parts


def _imports(path: Path) -> list[str]:
    tree = ast.parse(path.read_text(), filename=str(path))
    names = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            names += [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            assert node.level == 0, f"{path}: relative import (the layers are checked on absolute ones)"
            base = node.module or ""
            names.append(base)
            names += [f"{base}.{a.name}" for a in node.names]  # "from odgpf_sumo.core import lidar"
    return names


def test_every_folder_is_a_known_layer():
    for _, parts in _modules():
        assert _rank(_layer_of(parts)) >= 0, f"odgpf_sumo/{'/'.join(parts)}.py is in no layer of {sorted(LAYERS)}"


def violations(path: Path, parts: tuple[str, ...]) -> list[str]:
    """Every import of the module at ``path`` (``parts``: its path inside odgpf_sumo) that breaks the layers."""
    layer, found = _layer_of(parts), []
    for name in _imports(path):
        top = name.split(".")[0]
        if top in SUMO_MODULES and layer != "sumo":
            found.append(f"{name}: only odgpf_sumo/sumo/ may talk to SUMO")
        elif layer == "core" and top in NOT_IN_CORE:
            found.append(f"{name}: the core imports neither SUMO nor plotting, tables or clusters")
        if top != "odgpf_sumo" or name == "odgpf_sumo":
            continue
        target_layer = _layer_of(tuple(name.split(".")[1:]))
        if target_layer == "entry":
            continue  # "import odgpf_sumo" for the package's location (batch/child.py)
        beside = _rank(target_layer) == _rank(layer) and target_layer != layer
        if _rank(target_layer) > _rank(layer) or beside or (layer == "shared" and target_layer != "shared"):
            message = f"odgpf_sumo.{target_layer} is {'beside' if beside else 'above'} {layer}"
            if message not in found:
                found.append(message)
    return found


@pytest.mark.parametrize("path,parts", list(_modules()), ids=lambda v: "/".join(v) if isinstance(v, tuple) else "")
def test_imports_go_only_downward(path, parts):
    assert violations(path, parts) == [], f"odgpf_sumo/{'/'.join(parts)}.py"


def test_the_check_catches_upward_and_sumo_imports(tmp_path):
    bad = tmp_path / "bad.py"
    bad.write_text("import libsumo\nfrom odgpf_sumo.sim.episode import run_episode\n"
                   "from odgpf_sumo.core import lidar\n")
    assert len(violations(bad, ("core", "bad"))) == 2  # libsumo in the core, and the simulation layer above it
    assert violations(bad, ("sim", "bad")) == ["libsumo: only odgpf_sumo/sumo/ may talk to SUMO"]
    assert violations(bad, ("cli", "bad")) == ["libsumo: only odgpf_sumo/sumo/ may talk to SUMO"]
    assert violations(bad, ("config",))[-1] == "odgpf_sumo.core is above shared"


def test_the_studies_sit_above_the_api_and_beside_the_command_line(tmp_path):
    study = tmp_path / "study.py"
    study.write_text("from odgpf_sumo.api.inputs import prepare\nfrom odgpf_sumo.report.tables import frame_to_csv\n")
    assert violations(study, ("studies", "study")) == []
    up = tmp_path / "up.py"
    up.write_text("from odgpf_sumo.studies.sensitivity import findings\n")
    for layer in ("report", "batch", "api"):
        assert violations(up, (layer, "up")) == [f"odgpf_sumo.studies is above {layer}"]
    assert violations(up, ("cli", "up")) == ["odgpf_sumo.studies is beside cli"]
    down = tmp_path / "down.py"
    down.write_text("from odgpf_sumo.cli.main import main\n")
    assert violations(down, ("studies", "down")) == ["odgpf_sumo.cli is beside studies"]


def test_no_report_module_imports_a_study():
    found = [f"{'/'.join(p)}.py: {name}" for path, p in _modules() if p[0] == "report"
             for name in _imports(path) if name.startswith("odgpf_sumo.studies")]
    assert not found, found


def private_imports(path: Path) -> list[str]:
    """Every ``from odgpf_sumo.x import _name`` in the module at ``path``: a helper that another module needs is
    public (dunders such as ``__version__`` are not private)."""
    tree = ast.parse(path.read_text(), filename=str(path))
    return [f"{node.module}.{a.name}" for node in ast.walk(tree)
            if isinstance(node, ast.ImportFrom) and (node.module or "").split(".")[0] == "odgpf_sumo"
            for a in node.names if a.name.startswith("_") and not a.name.startswith("__")]


@pytest.mark.parametrize("path,parts", list(_modules()), ids=lambda v: "/".join(v) if isinstance(v, tuple) else "")
def test_no_private_name_is_imported_across_modules(path, parts):
    assert private_imports(path) == [], f"odgpf_sumo/{'/'.join(parts)}.py imports a private name"


def test_the_private_import_check_catches_one(tmp_path):
    bad = tmp_path / "bad.py"
    bad.write_text("from odgpf_sumo import __version__\nfrom odgpf_sumo.report.figures import label, _pyplot\n"
                   "from numpy import _globals\n")
    assert private_imports(bad) == ["odgpf_sumo.report.figures._pyplot"]


def test_no_module_over_400_lines():
    long = [f"{'/'.join(p)}.py ({n} lines)" for path, p in _modules()
            if (n := len(path.read_text().splitlines())) > 400]
    assert not long, f"split along a real seam: {long}"
