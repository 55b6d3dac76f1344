"""Test hook: a batch with a Fault in one run (batch.tasks.Fault), which no input of the command line or the
API can ask for. ``with_fault`` sets it for the batches of this process (pytest's monkeypatch); run as a
script, it is the command line with that fault:

    python tests/fault_hook.py MODE:SEED:FUNCTION NETWORK [options]
"""

from __future__ import annotations

import sys
from dataclasses import replace
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from odgpf_sumo.batch import orchestrate
from odgpf_sumo.batch.tasks import Fault, FaultMode


def parse(text: str) -> Fault:
    mode, seed, function = text.split(":")
    return Fault(int(seed), function, FaultMode(mode))


def with_fault(monkeypatch, fault: Fault) -> None:
    """Every batch that orchestrate.run_batch runs from now on carries ``fault`` to its workers."""
    original = orchestrate.run_batch

    def run_batch(request, *args, **kwargs):
        return original(replace(request, spec=replace(request.spec, fault=fault)), *args, **kwargs)

    monkeypatch.setattr(orchestrate, "run_batch", run_batch)


if __name__ == "__main__":
    import pytest

    from odgpf_sumo.cli.main import main

    with pytest.MonkeyPatch.context() as patch:
        with_fault(patch, parse(sys.argv[1]))
        sys.exit(main(sys.argv[2:]))
