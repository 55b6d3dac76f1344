"""ODG-PF obstacle avoidance in SUMO.

The public API (docs/api.md)::

    import odgpf_sumo
    results = odgpf_sumo.run_scenario("square_crossroad", functions=["linear", "modified"])
    results.summary          # a pandas DataFrame, summary.csv's columns

``run_scenario``, ``run_batch``, ``load_config``, the configuration types and
``BUILTIN_FUNCTIONS`` are importable from here. They load on first use, so that
``import odgpf_sumo`` stays cheap (a batch's worker processes import it).

The pure core (``odgpf_sumo.core``) works on numpy arrays and never imports
SUMO; only ``odgpf_sumo.sumo`` talks to libsumo.
"""
import importlib

_EXPORTS = {
    "__version__": "odgpf_sumo.version",
    "run_scenario": "odgpf_sumo.api.run",
    "run_batch": "odgpf_sumo.api.run",
    "Results": "odgpf_sumo.api.results",
    "BatchResults": "odgpf_sumo.api.results",
    "load_config": "odgpf_sumo.config",
    "config_to_toml": "odgpf_sumo.config",
    "Config": "odgpf_sumo.config",
    "ScenarioConfig": "odgpf_sumo.config",
    "VehicleConfig": "odgpf_sumo.config",
    "LidarConfig": "odgpf_sumo.config",
    "FieldConfig": "odgpf_sumo.config",
    "ControllerConfig": "odgpf_sumo.config",
    "SimulationConfig": "odgpf_sumo.config",
    "TrafficConfig": "odgpf_sumo.config",
    "RunConfig": "odgpf_sumo.config",
    "MetricsConfig": "odgpf_sumo.config",
    "AttractiveKind": "odgpf_sumo.config",
    "MinimumRule": "odgpf_sumo.config",
    "WidthMargin": "odgpf_sumo.config",
    "BUILTIN_FUNCTIONS": "odgpf_sumo.core.functions",
    "AttractiveFunction": "odgpf_sumo.core.functions",
    "UserError": "odgpf_sumo.errors",
    "ConfigError": "odgpf_sumo.errors",
    "bundled_networks": "odgpf_sumo.sumo.network",
}
"""Public name -> the module that defines it."""

__all__ = ["__version__", *_EXPORTS]


def __getattr__(name: str):
    if name in _EXPORTS:
        value = getattr(importlib.import_module(_EXPORTS[name]), name)
        globals()[name] = value
        return value
    raise AttributeError(f"module 'odgpf_sumo' has no attribute {name!r}")


def __dir__():
    return sorted(set(globals()) | set(__all__))
