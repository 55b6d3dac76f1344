"""The public API (re-exported by ``odgpf_sumo``): run_scenario, run_batch and their results.

``inputs`` turns arguments into a checked, placed run; ``run`` runs it; ``results``
holds what comes back. The command line (``odgpf_sumo.cli``) is a layer over these.
"""

from odgpf_sumo.api.results import BatchResults, Results
from odgpf_sumo.api.run import run_batch, run_scenario

__all__ = ["BatchResults", "Results", "run_batch", "run_scenario"]
