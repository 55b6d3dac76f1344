"""What ``pip install .`` puts into site-packages: every subpackage, the bundled networks, the package data."""

from __future__ import annotations

import json
import subprocess
import tomllib
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


def _setuptools_config() -> dict:
    return tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["setuptools"]


def test_every_subpackage_and_the_networks_are_in_the_wheel_s_package_list():
    packages = set(_setuptools_config()["packages"])
    found = {".".join(p.parent.relative_to(ROOT).parts) for p in (ROOT / "odgpf_sumo").rglob("__init__.py")
             if "__pycache__" not in p.parts}
    assert found <= packages, f"missing from pyproject.toml's packages: {sorted(found - packages)}"
    assert _setuptools_config()["package-dir"]["odgpf_sumo.networks"] == "networks"
    assert "odgpf_sumo.networks" in packages and (ROOT / "networks" / "__init__.py").is_file()


def test_the_package_data_patterns_take_every_network_file():
    from fnmatch import fnmatch

    data = _setuptools_config()["package-data"]
    patterns = data["odgpf_sumo.networks"]
    files = [p.relative_to(ROOT / "networks").as_posix() for p in (ROOT / "networks").glob("*/*") if p.is_file()]
    assert files
    assert [f for f in files if not any(fnmatch(f, pat) for pat in patterns)] == []
    assert "paper_reference.toml" in data["odgpf_sumo.report"]
    assert (ROOT / "odgpf_sumo" / "report" / "paper_reference.toml").is_file()


PROBE = """
import json, odgpf_sumo, odgpf_sumo.sumo.network as n
from odgpf_sumo.report.paper_comparison import REFERENCE
print(sorted(n.bundled_networks()))
print(json.dumps({"package": odgpf_sumo.__file__, "reference": str(REFERENCE),
                  **{name: str(n.resolve_network(name).net_file) for name in ("square_crossroad", "cologne8")}}))
"""


@pytest.mark.slow
def test_an_installed_copy_resolves_the_bundled_networks_inside_its_site_packages(installed_package, tmp_path):
    """Ask the installed copy (conftest.installed_package: a wheel built from a copy of the sources, in a
    fresh virtual environment) from a folder outside the checkout."""
    python, purelib = installed_package.python, installed_package.purelib
    work = tmp_path / "elsewhere"
    work.mkdir()
    probe = subprocess.run([str(python), "-c", PROBE], cwd=work, env=installed_package.env, check=True,
                           capture_output=True, text=True, timeout=300)
    names, paths = probe.stdout.strip().splitlines()[-2:]
    from odgpf_sumo.sumo.network import bundled_networks

    assert names == str(sorted(bundled_networks()))  # the checkout's networks/, every one of them
    assert "'cologne8'" in names and "'square_crossroad'" in names
    found = {k: Path(v) for k, v in json.loads(paths).items()}
    installed = purelib / "odgpf_sumo"
    assert found["package"] == installed / "__init__.py"
    assert found["square_crossroad"] == installed / "networks" / "square_crossroad" / "square_crossroad.net.xml"
    assert found["cologne8"] == installed / "networks" / "cologne8" / "cologne8.net.xml"
    assert found["reference"] == installed / "report" / "paper_reference.toml"
    for path in found.values():
        assert path.is_file() and ROOT not in path.parents
    for name in ("LICENSE-CC.pdf", "README.md", "cologne8.rou.xml", "cologne8.sumocfg"):
        assert (installed / "networks" / "cologne8" / name).is_file()
    assert (installed / "networks" / "square_crossroad" / "scenario.toml").is_file()
