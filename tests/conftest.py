"""Shared fixtures. Tests that start SUMO are marked ``sumo``; run them with the rest."""

from __future__ import annotations

from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
NETWORK_DIR = ROOT / "networks" / "square_crossroad"


@pytest.fixture(scope="session")
def network_dir() -> Path:
    return NETWORK_DIR
