"""``run_scenario`` and ``run_batch``: the public API that the command line is a layer over."""

from __future__ import annotations

import os
import tempfile
from contextlib import contextmanager
from dataclasses import replace
from pathlib import Path
from typing import Any, Iterable, Iterator, Mapping, NamedTuple

from odgpf_sumo.api.inputs import Prepared, prepare
from odgpf_sumo.api.results import BatchResults, Results
from odgpf_sumo.api.watch import backend_of, open_simulation
from odgpf_sumo.batch import DEFAULT_TASK_TIMEOUT_S, orchestrate
from odgpf_sumo.batch.orchestrate import BatchRequest
from odgpf_sumo.batch.tasks import BatchSpec
from odgpf_sumo.config import MAX_SEED, Config
from odgpf_sumo.errors import UserError
from odgpf_sumo.sim.driver import run_functions
from odgpf_sumo.sim.traffic import CACHE_DIR
from odgpf_sumo.sumo.connection import Backend

Overrides = Mapping[str, Mapping[str, Any]]


def check_out_dir(out: Path, name: str = "out") -> None:
    if out.exists() and not out.is_dir():
        raise UserError(f"{name} {out} exists and is not a folder")


@contextmanager
def _cache_folder(out: Path | None) -> Iterator[Path]:
    """Where random trips are cached: the results folder's cache/, or a temporary folder without one."""
    if out is not None:
        yield out.resolve() / CACHE_DIR
        return
    with tempfile.TemporaryDirectory(prefix="odgpf-trips-") as tmp:
        yield Path(tmp)


def scenario_header(command: str, prepared: Prepared, repeat: str) -> str:
    """config.toml's comment: what produced it and how to repeat it."""
    names = ", ".join(f.name for f in prepared.functions)
    return (f"Effective configuration of: {command}\nnetwork: {prepared.network.net_file}\nfunctions: {names}\n"
            f"Repeat with: {repeat}")


def api_call(name: str, network, **arguments) -> str:
    """An API call as [provenance] records it: ``odgpf_sumo.run_scenario('net', seed=3)`` (None and False left
    out; a Config object as '<Config>', since config.toml holds its contents)."""
    given = "".join(f", {k}={'<Config>' if isinstance(v, Config) else v!r}" for k, v in arguments.items()
                    if v is not None and v is not False)
    return f"odgpf_sumo.{name}({str(network)!r}{given})"


def run_prepared(prepared: Prepared, out: Path | None, header: str, *, sumo: Backend | str = Backend.LIBSUMO,
                 gui=None, fcd: bool = False, command: str = "", on_ready=None) -> Results:
    """Run every function of ``prepared`` in its seed's conditions (nothing is written but the trips cache,
    and with ``fcd`` SUMO's fcd-<function>.xml.gz in ``out``). ``sumo``: a ``Backend`` (or its value): ``libsumo``,
    ``traci`` (the ``sumo`` binary over TraCI, same results) or ``gui`` (sumo-gui, shown as ``gui``, a GuiOptions,
    says). ``on_ready``, if given, is called once the inputs are checked (the demand made), before the runs."""
    if fcd and out is None:
        raise UserError("fcd needs out: the folder SUMO writes fcd-<function>.xml.gz into")
    sim = open_simulation(sumo, gui)  # None for libsumo; a display is checked before anything is written
    try:
        with _cache_folder(out) as cache:
            setup = prepared.run_setup(cache)
            if on_ready is not None:
                on_ready()
            if fcd and out is not None:  # not None: checked above
                out.mkdir(parents=True, exist_ok=True)
                setup = replace(setup, fcd_dir=out.resolve())
            runs = run_functions(setup, prepared.functions, sim=sim)
    finally:
        if sim is not None:
            sim.close()
    return Results(tuple(runs), prepared.config, prepared.functions, prepared.placement, prepared.network.net_file,
                   header, in_traffic=setup.demand is not None, command=command)


def run_scenario(network: str | Path, *, functions: Any = None, traffic: int | None = None,
                 traffic_file: str | Path | Iterable[str | Path] | None = None, seed: int | None = None,
                 config: Config | str | Path | None = None, out: str | Path | None = None,
                 overrides: Overrides | None = None, figures: bool = True, sumo: Backend | str = Backend.LIBSUMO,
                 gui=None, fcd: bool = False, controllers: Any = None) -> Results:
    """Run the paper's scenario on ``network`` for each attractive function, in one seed's conditions.

    ``network``: a folder holding a .net.xml, a .net.xml(.gz) or .sumocfg file, or a bundled network's
    name. ``functions``: built-in names, ``module:attr`` references, callables, or a mapping
    {name: callable}. ``traffic``: about that many random vehicles; ``traffic_file``: a SUMO demand.
    An argument left at None keeps the configuration's value: the network folder's scenario.toml,
    or ``config`` (a Config or a TOML file), with ``overrides`` ({section: {key: value}}) on top.
    With ``out``, the results are saved there as the command line saves them (``Results.save``).
    ``sumo``: a ``Backend`` (``odgpf_sumo.sumo.connection``) or its value: ``libsumo`` (default), ``traci`` (the
    ``sumo`` binary over TraCI: the same results) or ``gui`` (sumo-gui over TraCI, needs a display; ``gui``:
    ``odgpf_sumo.sumo.gui.GuiOptions``).
    ``fcd``: SUMO's --fcd-output of each function's run into ``out`` as fcd-<function>.xml.gz.
    ``controllers``: user controllers (``module:attr``, a comma string or a list; core.control) that run
    beside the functions' ODG-PF runs; None keeps [run] controllers.
    Raises UserError (one line) for bad input, before anything is written.
    """
    backend = backend_of(sumo)  # a bad value: UserError, before anything runs
    prepared = prepare(network, functions=functions, traffic=traffic, traffic_file=traffic_file, seed=seed,
                       config=config, overrides=overrides, controllers=controllers)
    out_dir = None if out is None else Path(out)
    if out_dir is not None:
        check_out_dir(out_dir)
    header = scenario_header(f"odgpf_sumo.run_scenario({str(network)!r})", prepared,
                             f"odgpf-sumo {network} --config <this file>")
    call = api_call("run_scenario", network, functions=functions, traffic=traffic, traffic_file=traffic_file,
                    seed=seed, config=config, overrides=overrides,
                    sumo=None if backend is Backend.LIBSUMO else backend.value, fcd=fcd)
    results = run_prepared(prepared, out_dir, header, sumo=backend, gui=gui, fcd=fcd, command=call)
    if out_dir is not None:
        results.save(out_dir, figures=figures)
    return results


def batch_seeds(seeds: int | Iterable[int], config: Config, name: str = "seeds") -> range:
    """The batch's seeds: a count (from the configuration's seed on) or consecutive seeds (e.g. a range)."""
    if isinstance(seeds, bool):
        raise UserError(f"{name} must be a count or consecutive seeds, got {seeds!r}")
    if isinstance(seeds, int):
        if seeds < 1:
            raise UserError(f"{name} must be at least 1, got {seeds}")
        found = range(config.simulation.seed, config.simulation.seed + seeds)
    else:
        values = sorted(set(seeds))
        if not values or not all(isinstance(s, int) and not isinstance(s, bool) for s in values):
            raise UserError(f"{name} must be a count or consecutive integer seeds")
        if values != list(range(values[0], values[-1] + 1)) or values[0] < 0:
            raise UserError(f"{name} must be consecutive non-negative seeds, e.g. range(0, 20)")
        found = range(values[0], values[-1] + 1)
    return found


class BatchOptionNames(NamedTuple):
    """How a caller spells the batch's options in check_batch_options' messages."""

    batch: str
    traffic: str
    workers: str
    scheduler: str
    dask_security: str
    last_seed: str


API_NAMES = BatchOptionNames("a batch", "traffic=N or traffic_file=ROUTES", "workers", "scheduler", "dask_security",
                             "the last seed")
"""run_batch's keywords."""
CLI_NAMES = BatchOptionNames("--batch", "--traffic N or --traffic-file ROUTES", "--workers", "--scheduler",
                             "--dask-security", "--seed + --batch - 1 =")
"""The command line's flags."""


def check_batch_options(config: Config, seeds: range, *, workers: int | None = None, scheduler: str | None = None,
                        dask_security: str | Path | None = None, names: BatchOptionNames = API_NAMES) -> None:
    """The batch options' rules, for run_batch and the command line alike (before anything runs): UserError
    with the same message for both, each option named as ``names`` spells it."""
    if not config.traffic.enabled:
        raise UserError(f"{names.batch} needs surrounding traffic: {names.traffic}")
    if workers is not None and scheduler is not None:
        raise UserError(f"{names.workers} and {names.scheduler} exclude each other (Dask decides the workers)")
    if scheduler is not None and not scheduler.strip():
        raise UserError(f"{names.scheduler} is empty")
    if dask_security is not None and scheduler is None:
        raise UserError(f"{names.dask_security} needs {names.scheduler} (a tls:// Dask cluster)")
    if seeds[-1] > MAX_SEED:
        raise UserError(f"{names.last_seed} {seeds[-1]} exceeds SUMO's largest seed {MAX_SEED}")


def batch_request(prepared: Prepared, seeds: range, out: Path, *, workers: int | None = None,
                  scheduler: str | None = None, dask_security: str | Path | None = None,
                  retry_failed: bool = False, figures: bool = True, task_timeout_s: float | None = None,
                  progress: bool = True, header: str = "", keep_trajectories: bool = False, command: str = ""):
    """The batch layer's request for ``prepared`` over ``seeds`` (whose first is the configuration's seed)."""
    check_batch_options(prepared.config, seeds, workers=workers, scheduler=scheduler, dask_security=dask_security)
    setup = prepared.run_setup(out.resolve() / CACHE_DIR)
    spec = BatchSpec(setup, None, task_timeout_s or DEFAULT_TASK_TIMEOUT_S, functions=prepared.functions,
                     keep_trajectories=keep_trajectories)
    return BatchRequest(spec=spec, functions=tuple(f.name for f in prepared.functions), first_seed=seeds[0],
                        count=len(seeds), out_dir=out, workers=workers or os.cpu_count() or 1,
                        scheduler=scheduler, dask_security=None if dask_security is None else str(dask_security),
                        retry_failed=retry_failed, progress=progress, figures=figures,
                        header=header, command=command)


def run_request(request, prepared: Prepared, on_ready=None) -> BatchResults:
    """Run what ``request``'s folder does not hold yet; the batch's results. ``on_ready``, if given, is
    called once the batch's inputs are checked (its first start) and its folder taken, before its runs."""
    outcome = orchestrate.run_batch(request, on_ready=on_ready)  # looked up per call (tests/fault_hook.py wraps it)
    return BatchResults(request.out_dir, prepared.config, prepared.functions, outcome.planned, outcome.done_before,
                        outcome.failures, outcome.complete, tuple(outcome.warnings))


def run_batch(network: str | Path, *, seeds: int | Iterable[int], functions: Any = None, traffic: int | None = None,
              traffic_file: str | Path | Iterable[str | Path] | None = None, workers: int | None = None,
              scheduler: str | None = None, dask_security: str | Path | None = None, out: str | Path,
              config: Config | str | Path | None = None,
              overrides: Overrides | None = None, retry_failed: bool = False, figures: bool = True,
              task_timeout_s: float | None = None, progress: bool = False,
              keep_trajectories: bool = False, controllers: Any = None) -> BatchResults:
    """Run every function in identical traffic for each seed (a paired design), on ``workers`` local
    processes (default: one per core) or the Dask cluster at ``scheduler`` (for tls://, with Dask's TLS
    configuration or ``dask_security``, a YAML file in Dask's config format: docs/batch.md).

    ``seeds``: a count (from the configuration's seed on) or consecutive seeds (``range(0, 20)``).
    ``traffic`` / ``traffic_file`` as for ``run_scenario`` (one is needed, here or in the configuration).
    ``out`` is required: the batch journals every finished run there, and the same call again runs
    only what is missing. User functions must import by reference (``module:attr``): the workers import
    them. ``keep_trajectories``: each run's trajectories.csv also goes into ``out`` as
    trajectories/s<seed>-<function>.csv (runs done before without it get none). Returns the runs and,
    once all are there, the comparison with linear.
    """
    if out is None:
        raise UserError("run_batch needs out: the folder where the batch journals its runs")
    base = prepare(network, functions=functions, traffic=traffic, traffic_file=traffic_file, config=config,
                   overrides=overrides, for_workers=True, controllers=controllers)
    chosen = batch_seeds(seeds, base.config)
    prepared = replace(base, config=replace(base.config, simulation=replace(base.config.simulation,
                                                                           seed=chosen[0])))
    out_dir = Path(out)
    check_out_dir(out_dir)
    names = ", ".join(f.name for f in prepared.functions)
    header = (f"Effective configuration of a batch: odgpf_sumo.run_batch({str(network)!r}, seeds=range({chosen[0]}, "
              f"{chosen[-1] + 1}))\nnetwork: {prepared.network.net_file}\nseeds {chosen[0]} to {chosen[-1]} "
              f"(traffic and SUMO), the first one below; functions: {names}\n"
              f"Repeat with: odgpf-sumo {network} --config <this file> --batch {len(chosen)} --seed {chosen[0]}")
    request = batch_request(prepared, chosen, out_dir, workers=workers, scheduler=scheduler,
                            dask_security=dask_security,
                            retry_failed=retry_failed, figures=figures, task_timeout_s=task_timeout_s,
                            progress=progress, header=header, keep_trajectories=keep_trajectories,
                            command=api_call("run_batch", network, seeds=chosen, functions=functions, traffic=traffic,
                                             traffic_file=traffic_file, config=config, overrides=overrides))
    return run_request(request, prepared)


__all__ = ["run_batch", "run_scenario"]
