"""Importing the package's entry points loads none of the heavy optional packages: matplotlib loads when a
figure is drawn, dask and distributed with --scheduler, gymnasium with the environment (pyproject.toml's ruff
PLC0415: imports at the top of a module, but these inside the function that needs them). The command line
imports the API, the batch and the report layers (the animation too); the studies sit beside it."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
HEAVY = ("matplotlib", "dask", "distributed", "gymnasium")

CHECK = """
import importlib, sys
importlib.import_module(sys.argv[1])
print(" ".join(sorted(h for h in sys.argv[2:] if h in sys.modules)))
"""


@pytest.mark.parametrize("module", ["odgpf_sumo.cli.main", "odgpf_sumo.studies.calibration_report"])
def test_an_entry_point_imports_no_heavy_optional_package(module):
    done = subprocess.run([sys.executable, "-c", CHECK, module, *HEAVY], cwd=ROOT, capture_output=True,
                          text=True, timeout=120)
    assert done.returncode == 0, done.stderr  # an import cycle fails here too
    assert done.stdout.split() == [], f"importing {module} loads {done.stdout.strip()}"


def test_the_check_sees_a_heavy_package():
    done = subprocess.run([sys.executable, "-c", CHECK, "matplotlib.pyplot", *HEAVY], cwd=ROOT,
                          capture_output=True, text=True, timeout=120)
    assert done.stdout.split() == ["matplotlib"]
