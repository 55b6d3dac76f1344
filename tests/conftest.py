"""Shared fixtures. Tests that start SUMO are marked ``sumo``; run them with the rest."""

from __future__ import annotations

import os
import shutil
import site
import subprocess
import sys
from dataclasses import dataclass
from importlib import metadata
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
NETWORK_DIR = ROOT / "networks" / "square_crossroad"


@pytest.fixture(scope="session")
def network_dir() -> Path:
    return NETWORK_DIR


BATCH_ARGS = ["--traffic", "100", "--batch", "3", "--functions", "linear,parabola", "--no-figures"]
"""The batch the batch tests share: 3 seeds x 2 functions in about 100 vehicles."""


@pytest.fixture(scope="session")
def reference_batch(tmp_path_factory) -> Path:
    """An uninterrupted batch (BATCH_ARGS on 2 workers): the folder holding its runs.csv."""
    from odgpf_sumo.cli.main import main

    out = tmp_path_factory.mktemp("reference") / "batch"
    assert main([str(NETWORK_DIR), *BATCH_ARGS, "--workers", "2", "--out", str(out)]) == 0
    return out


PACKAGE_SOURCES = ("pyproject.toml", "README.md", "run_scenario.py", "odgpf_sumo", "networks")
"""What a build of the package reads from the checkout."""


@dataclass(frozen=True)
class Installed:
    """The package installed from a wheel into a fresh virtual environment."""

    python: Path
    bin: Path
    """The venv's scripts folder (``odgpf-sumo``)."""
    purelib: Path
    """Its site-packages, which holds the installed ``odgpf_sumo``."""
    env: dict
    """An environment to run it in: no PYTHONPATH, so nothing of the checkout leaks in."""


def _recent_setuptools() -> bool:
    try:
        return int(metadata.version("setuptools").split(".")[0]) >= 77
    except (metadata.PackageNotFoundError, ValueError):
        return False


@pytest.fixture(scope="session")
def installed_package(tmp_path_factory) -> Installed:
    """Build the wheel from a copy of the sources (so the checkout gets no build/ folder) and install it
    into a fresh virtual environment (``--system-site-packages``, dependencies from this interpreter's
    environment); one per session, shared by the tests of the installed package."""
    tmp = tmp_path_factory.mktemp("installed")
    src = tmp / "src"
    src.mkdir()
    for name in PACKAGE_SOURCES:
        if (ROOT / name).is_dir():
            shutil.copytree(ROOT / name, src / name, ignore=shutil.ignore_patterns("__pycache__", "*.pyc"))
        else:
            shutil.copy(ROOT / name, src / name)
    # with setuptools >= 77 here (the [test] extra brings it) the build needs no package index;
    # an older one cannot read pyproject.toml's licence string, so pip then fetches the build backend
    isolation = ["--no-build-isolation"] if _recent_setuptools() else []
    subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-deps", *isolation, "--quiet",
                    "-w", str(tmp / "dist"), str(src)], check=True, capture_output=True, text=True, timeout=300)
    (wheel,) = (tmp / "dist").glob("odgpf_sumo-*.whl")
    venv = tmp / "venv"
    subprocess.run([sys.executable, "-m", "venv", "--system-site-packages", str(venv)], check=True, timeout=300)
    python = venv / "bin" / "python"
    purelib = Path(subprocess.run([str(python), "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"],
                                  check=True, capture_output=True, text=True).stdout.strip())
    # the dependencies come from this interpreter's environment (itself maybe a virtual environment,
    # which --system-site-packages alone would skip); the venv's own site-packages stays first
    (purelib / "outer-environment.pth").write_text("\n".join(site.getsitepackages()) + "\n")
    # --ignore-installed: the outer environment may hold odgpf-sumo itself (CI installs it there), which
    # pip would take as already satisfied and not install here
    subprocess.run([str(python), "-m", "pip", "install", "--no-deps", "--no-index", "--ignore-installed", "--quiet",
                    str(wheel)],
                   check=True, capture_output=True, text=True, timeout=300)
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "PYTHONHOME")}
    env["PATH"] = os.pathsep.join([str(venv / "bin"), env.get("PATH", "")])
    return Installed(python, venv / "bin", purelib, env)
