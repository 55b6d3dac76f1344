"""What ``pip install .`` puts into site-packages: every subpackage, the bundled networks, the package data."""

from __future__ import annotations

import json
import os
import shutil
import site
import subprocess
import sys
import tomllib
from importlib import metadata
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
SOURCES = ("pyproject.toml", "README.md", "run_scenario.py", "odgpf_sumo", "networks")
"""What a build of the package reads from the checkout."""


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


def _recent_setuptools() -> bool:
    try:
        return int(metadata.version("setuptools").split(".")[0]) >= 77
    except (metadata.PackageNotFoundError, ValueError):
        return False


PROBE = """
import json, odgpf_sumo, odgpf_sumo.sumo.network as n
from odgpf_sumo.report.paper_comparison import REFERENCE
print(sorted(n.bundled_networks()))
print(json.dumps({"package": odgpf_sumo.__file__, "reference": str(REFERENCE),
                  **{name: str(n.resolve_network(name).net_file) for name in ("square_crossroad", "cologne8")}}))
"""


@pytest.mark.slow
def test_an_installed_copy_resolves_the_bundled_networks_inside_its_site_packages(tmp_path):
    """Build the wheel from a copy of the sources (so the checkout gets no build/ folder), install it
    into a fresh virtual environment and ask the installed copy, from a folder outside the checkout."""
    src = tmp_path / "src"
    src.mkdir()
    for name in SOURCES:
        if (ROOT / name).is_dir():
            shutil.copytree(ROOT / name, src / name, ignore=shutil.ignore_patterns("__pycache__", "*.pyc"))
        else:
            shutil.copy(ROOT / name, src / name)
    # with setuptools >= 77 here (the [test] extra brings it) the build needs no package index;
    # an older one cannot read pyproject.toml's licence string, so pip then fetches the build backend
    isolation = ["--no-build-isolation"] if _recent_setuptools() else []
    subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-deps", *isolation, "--quiet",
                    "-w", str(tmp_path / "dist"), str(src)], check=True, capture_output=True, text=True, timeout=300)
    (wheel,) = (tmp_path / "dist").glob("odgpf_sumo-*.whl")

    venv = tmp_path / "venv"
    subprocess.run([sys.executable, "-m", "venv", "--system-site-packages", str(venv)], check=True, timeout=300)
    python = venv / "bin" / "python"
    purelib = Path(subprocess.run([str(python), "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"],
                                  check=True, capture_output=True, text=True).stdout.strip())
    # the dependencies come from this interpreter's environment (itself maybe a virtual environment,
    # which --system-site-packages alone would skip); the venv's own site-packages stays first
    (purelib / "outer-environment.pth").write_text("\n".join(site.getsitepackages()) + "\n")
    subprocess.run([str(python), "-m", "pip", "install", "--no-deps", "--no-index", "--quiet", str(wheel)],
                   check=True, capture_output=True, text=True, timeout=300)

    work = tmp_path / "elsewhere"
    work.mkdir()
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "PYTHONHOME")}
    probe = subprocess.run([str(python), "-c", PROBE], cwd=work, env=env, check=True, capture_output=True,
                           text=True, timeout=300)
    names, paths = probe.stdout.strip().splitlines()[-2:]
    assert names == "['cologne8', 'square_crossroad']"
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
