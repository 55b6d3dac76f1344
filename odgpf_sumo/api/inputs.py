"""From a run's arguments to what it runs: the network, the effective configuration, the functions, the placement.

Each step is a function, so that the command line can name its own flags in
error messages; ``prepare`` chains them for the API. Everything here is
checked before anything is written.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any, Iterable, Mapping

from odgpf_sumo.config import Config, RunConfig, TieSide, config_from_dict, load_config
from odgpf_sumo.core.control import UserController, resolve_controllers
from odgpf_sumo.core.functions import AttractiveFunction, resolve_functions
from odgpf_sumo.core.sections import CoreSections
from odgpf_sumo.errors import ConfigError, UserError
from odgpf_sumo.sim.catalogue import scenario_file
from odgpf_sumo.sim.driver import RunSetup
from odgpf_sumo.sim.scenario import Placement, place_for
from odgpf_sumo.sim.traffic import build_demand
from odgpf_sumo.sumo.network import SCENARIO_FILE, NetworkInput, check_sumo_loads, read_road_network, resolve_network


@dataclass(frozen=True)
class Prepared:
    """A run, checked and placed, before anything is written."""

    network: NetworkInput
    config: Config
    """The effective configuration: the functions, the lane and start that were used, absolute file paths."""
    functions: tuple[AttractiveFunction | UserController, ...]
    placement: Placement

    def run_setup(self, cache_dir: Path) -> RunSetup:
        """The picklable setup of every run, with the demand when there is traffic (random trips cached
        in ``cache_dir``)."""
        net_file = self.network.net_file
        demand = build_demand(net_file, self.config, cache_dir) if self.config.traffic.enabled else None
        return RunSetup(net_file, self.placement, self.config, demand,
                        tuple(Path(p) for p in self.config.simulation.additional_files))


def base_config(network: NetworkInput, config: Config | str | Path | None,
                scenario: str | None = None) -> tuple[Config, Path]:
    """(the configuration, the folder its relative file names are relative to).

    ``config``: None for the network folder's scenario.toml (or the defaults), a ``Config``, or a TOML file.
    ``scenario``: a catalogue scenario's name (sim.catalogue), read on top of scenario.toml, under ``config``."""
    named = scenario_file(scenario) if scenario is not None else None
    if config is None:
        folder = network.folder
        if folder is not None and (folder / SCENARIO_FILE).is_file():
            base = load_config(folder / SCENARIO_FILE)
            return (load_config(named, base) if named else base), folder
        return (load_config(named) if named else Config()), folder or network.net_file.parent
    if isinstance(config, Config):
        return config, Path.cwd()
    if not isinstance(config, (str, Path)):
        raise ConfigError(f"config must be a Config or the path of a TOML file, got {type(config).__name__}")
    return load_config(Path(config), load_config(named) if named else None), Path(config).parent


def apply_overrides(config: Config, overrides: Mapping[str, Mapping[str, Any]] | None) -> Config:
    """``overrides`` ({section: {key: value}}) on top of ``config``, checked like a TOML file."""
    if not overrides:
        return config
    if not isinstance(overrides, Mapping):
        raise ConfigError("overrides must be a mapping by section, e.g. {'scenario': {'speed_mps': 8}}")
    return config_from_dict({k: dict(v) if isinstance(v, Mapping) else v for k, v in overrides.items()}, config)


def _files(text: str, folder: Path, what: str, error: type[UserError] = ConfigError) -> list[Path]:
    """A comma list of files, each relative to ``folder`` unless absolute, each existing."""
    found = []
    for item in (p.strip() for p in text.split(",")):
        if not item:
            continue
        path = Path(item).expanduser()
        path = path if path.is_absolute() else folder / path
        if not path.is_file():
            raise error(f"{what}: no such file: {path}")
        found.append(path.resolve())
    return found


def apply_traffic(config: Config, network: NetworkInput, config_dir: Path, vehicles: int | None = None,
                  route_files: str | Path | Iterable[str | Path] | None = None,
                  names: tuple[str, str] = ("traffic", "traffic_file")) -> Config:
    """Random traffic of about ``vehicles`` vehicles, or the demand in ``route_files``, on top of [traffic];
    a .sumocfg's route files and begin when neither is configured. Route files become absolute paths.
    ``names``: how the two are named in error messages."""
    tr = config.traffic
    if vehicles is not None and route_files is not None:
        raise UserError(f"{names[0]} and {names[1]} exclude each other")
    if vehicles is not None:
        if isinstance(vehicles, bool) or not isinstance(vehicles, int) or vehicles < 0:
            raise UserError(f"{names[0]} must be a non-negative integer, got {vehicles!r}")
        tr = replace(tr, vehicles=vehicles, route_files=())
    if route_files is not None:
        items = [route_files] if isinstance(route_files, (str, Path)) else list(route_files)
        files = [p for item in items for p in _files(str(item), Path.cwd(), names[1], UserError)]
        if not files:
            raise UserError(f"{names[1]} names no file")
        tr = replace(tr, vehicles=0, route_files=tuple(str(p) for p in files))
    elif tr.route_files:
        tr = replace(tr, route_files=tuple(str(p) for item in tr.route_files
                                           for p in _files(item, config_dir, "traffic.route_files")))
    elif vehicles is None and not tr.enabled and network.route_files:
        # a .sumocfg's demand, from its begin
        begin = network.begin_s if network.begin_s is not None and tr.begin_s < 0 else tr.begin_s
        tr = replace(tr, route_files=tuple(str(p) for p in network.route_files), begin_s=begin)
    return replace(config, traffic=tr)


def apply_additional(config: Config, network: NetworkInput, config_dir: Path,
                     additional: str | Path | Iterable[str | Path] | None = None,
                     name: str = "additional") -> Config:
    """SUMO additional files: a .sumocfg's, the configuration's and ``additional``'s, each once, absolute."""
    files = list(network.additional_files)
    for item in config.simulation.additional_files:
        files += _files(item, config_dir, "simulation.additional_files")
    if additional is not None:
        items = [additional] if isinstance(additional, (str, Path)) else list(additional)
        for extra in items:
            files += _files(str(extra), Path.cwd(), name, UserError)
    unique = tuple(dict.fromkeys(str(p) for p in files))
    return replace(config, simulation=replace(config.simulation, additional_files=unique))


def apply_seed(config: Config, seed: int | None) -> Config:
    if seed is None:
        return config
    return replace(config, simulation=replace(config.simulation, seed=seed))


def choose_functions(config: Config, functions: Any = None, *, for_workers: bool = False,
                     controllers: Any = None) -> tuple[Config, tuple[AttractiveFunction | UserController, ...]]:
    """The functions to run (``functions``, or the configuration's [run] functions), imported and checked, then
    the user controllers (``controllers``: a comma string or a list, or the configuration's [run] controllers;
    ``core.control``), each checked with one probe step; the configuration records both so that it repeats
    the run."""
    chosen = resolve_functions(config.run.functions if functions is None else functions, for_workers=for_workers)
    if controllers is None:
        entries = config.run.controllers
    elif isinstance(controllers, str):
        entries = tuple(t.strip() for t in controllers.split(",") if t.strip())
    else:
        entries = tuple(controllers)
    users = resolve_controllers(entries, CoreSections.of(config))
    names = {f.name for f in chosen}
    clash = next((c.name for c in users if c.name in names), None)
    if clash is not None:
        raise UserError(f"controller {clash!r} has the name of a function of the run; give it another name")
    run = RunConfig(tuple(f.entry for f in chosen), tuple(c.entry for c in users))
    return replace(config, run=run), (*chosen, *users)


def resolve_tie_side(config: Config, lefthand: bool) -> Config:
    """``field.tie_side`` OVERTAKING as the side it means on the network: the right where it drives on the left
    (``lefthand``), else the left; so the run's config.toml records the side taken."""
    if config.field.tie_side is not TieSide.OVERTAKING:
        return config
    side = TieSide.RIGHT if lefthand else TieSide.LEFT
    return replace(config, field=replace(config.field, tie_side=side))


def place(network: NetworkInput, config: Config, functions: tuple[AttractiveFunction | UserController, ...], *,
          fallback: bool = False) -> Prepared:
    """Read the network, let SUMO load it once, take the network's overtaking side for ties
    (``resolve_tie_side``), place the scenario where ``functions``' manoeuvre fits (preferring the demand's
    edges); the configuration records the tie side, lane and start that were used."""
    road = read_road_network(network.net_file)
    config = resolve_tie_side(config, road.lefthand)
    demand = [Path(p) for p in config.traffic.route_files]
    check_sumo_loads(network.net_file, tuple(Path(p) for p in config.simulation.additional_files), tuple(demand),
                     config.simulation.step_length_s)
    placement = place_for(road, config, functions, list(dict.fromkeys([*demand, *network.route_files])),
                          fallback=fallback)
    config = replace(config, scenario=replace(config.scenario, lane=placement.lane_id,
                                              ego_start_m=placement.ego_start_lane_pos_m))
    return Prepared(network, config, functions, placement)


def prepare(network: str | Path, *, functions: Any = None, traffic: int | None = None,
            traffic_file: str | Path | Iterable[str | Path] | None = None, seed: int | None = None,
            config: Config | str | Path | None = None, overrides: Mapping[str, Mapping[str, Any]] | None = None,
            for_workers: bool = False, controllers: Any = None, scenario: str | None = None) -> Prepared:
    """The API's arguments, resolved and checked, in this order: the network, its scenario.toml or
    ``config`` (with ``scenario``, a catalogue scenario's name, on top, as ``--scenario``), ``overrides``, then
    ``seed``, ``traffic``/``traffic_file`` and ``functions``."""
    net = resolve_network(network)
    cfg, config_dir = base_config(net, config, scenario)
    cfg = apply_overrides(cfg, overrides)
    cfg = apply_seed(cfg, seed)
    cfg = apply_traffic(cfg, net, config_dir, traffic, traffic_file)
    cfg = apply_additional(cfg, net, config_dir)
    cfg, chosen = choose_functions(cfg, functions, for_workers=for_workers, controllers=controllers)
    return place(net, cfg, chosen)
