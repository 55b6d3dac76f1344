"""Shared fixtures. Tests that start SUMO are marked ``sumo``; run them with the rest."""

from __future__ import annotations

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
