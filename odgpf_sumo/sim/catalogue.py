"""The catalogue of named scenarios: ``odgpf_sumo/scenarios/<name>.toml``, shipped as package data
(docs/scenarios.md). Each file's first comment line says what it is."""

from __future__ import annotations

from pathlib import Path

from odgpf_sumo.errors import ConfigError

FOLDER = Path(__file__).resolve().parents[1] / "scenarios"


def scenario_names() -> list[str]:
    return sorted(p.stem for p in FOLDER.glob("*.toml"))


def scenario_file(name: str) -> Path:
    """The catalogue file of ``name``; ConfigError naming the catalogue otherwise."""
    path = FOLDER / f"{name}.toml"
    if not name or "/" in name or not path.is_file():
        raise ConfigError(f"unknown scenario {name!r} (known: {', '.join(scenario_names())})")
    return path


def describe(name: str) -> str:
    """The first comment line of the scenario's file."""
    for line in scenario_file(name).read_text().splitlines():
        if line.startswith("#"):
            return line.lstrip("# ").strip()
    return ""
