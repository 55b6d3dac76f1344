"""Running a batch on an existing Dask cluster (``dask.distributed``, the optional extra ``[distributed]``).

The same two tasks as the local pool: one warm-up per seed, whose saved state
Dask hands to that seed's runs wherever they go, and one task per run. A Dask
worker process does not run libsumo itself: it hands each task, under a
process-wide lock, to its one simulation process (``child.SimulationChild``),
started on first use and reused. So a worker never runs two simulations at
once whatever its thread count (start workers with ``--nthreads 1`` and one
worker per core), and a crashing simulation costs only its run, recorded
with the same error as in a local batch, while the Dask worker lives on.

Workers must import this package and see the network and the output folder
at the same paths (a shared file system).
"""

from __future__ import annotations

import socket
import threading
import uuid
from pathlib import Path
from typing import TYPE_CHECKING, Any, Callable
from urllib.parse import urlsplit

from odgpf_sumo.batch.child import WORKER_DIED, ChildDied, SimulationChild
from odgpf_sumo.batch.tasks import BatchSpec, WarmUp, describe_error, failed_row
from odgpf_sumo.errors import UserError

if TYPE_CHECKING:  # for the annotations only: distributed is the optional [distributed] extra
    import distributed

Row = dict[str, object]

CONNECT_TIMEOUT_S = 10


class _SimulationHost:
    """This Dask worker process's simulation process, one task at a time."""

    def __init__(self) -> None:
        self.lock = threading.Lock()
        self.child: SimulationChild | None = None

    def call(self, task: tuple, timeout_s: float) -> Any:
        with self.lock:
            if self.child is None or not self.child.alive():
                self.child = SimulationChild()
            try:
                return self.child.call(task, timeout_s)
            except ChildDied:
                self.child = None
                raise


_HOST = _SimulationHost()
"""One per Dask worker process (module level, as Dask tasks are plain functions); starts nothing on import."""


def dask_warm_up(spec: BatchSpec, seed: int) -> WarmUp:
    try:
        return _HOST.call(("warmup", spec, seed), spec.task_timeout_s)
    except ChildDied as exc:
        return WarmUp(seed, error=f"{exc} during the warm-up")


def dask_run(spec: BatchSpec, seed: int, function: str, warm: WarmUp) -> Row:
    if warm.error:
        return failed_row(spec, seed, function, warm.error)
    try:
        return _HOST.call(("run", spec, seed, function, warm), spec.task_timeout_s)
    except ChildDied as exc:
        return failed_row(spec, seed, function, str(exc))


def _import_distributed():
    try:
        import distributed  # noqa: PLC0415  (the optional [distributed] extra, only with --scheduler)
    except ImportError:
        raise UserError('--scheduler needs dask.distributed: pip install ".[distributed]"') from None
    return distributed


def _flatten(data: dict, prefix: str = "") -> dict[str, object]:
    flat = {}
    for key, value in data.items():
        name = f"{prefix}{key}"
        if isinstance(value, dict):
            flat.update(_flatten(value, f"{name}."))
        else:
            flat[name] = value
    return flat


def load_security_file(path: str | Path) -> dict[str, object]:
    """``--dask-security FILE``: a YAML file in the format of Dask's config (``distributed: comm: tls:
    ca-file: ..., client: {cert: ..., key: ...}``), as Dask's dotted keys; UserError where it is not."""
    import yaml  # noqa: PLC0415  (comes with dask, the optional [distributed] extra)

    name = f"--dask-security {path}"
    try:
        text = Path(path).read_text(encoding="utf-8")
    except (OSError, ValueError) as exc:
        reason = exc.strerror if isinstance(exc, OSError) and exc.strerror else str(exc)
        raise UserError(f"{name}: cannot read it ({reason})") from None
    try:
        data = yaml.safe_load(text)
    except yaml.YAMLError as exc:
        first = str(exc).strip().splitlines()[0] if str(exc).strip() else type(exc).__name__
        raise UserError(f"{name}: not YAML ({first})") from None
    if not isinstance(data, dict):
        raise UserError(f"{name}: not Dask's config format (a mapping: distributed: comm: tls: ...)")
    flat = _flatten(data)
    bad = sorted(k for k in flat if not k.startswith("distributed.comm."))
    if bad:
        raise UserError(f"{name}: {bad[0]} is not a distributed.comm.* key (only Dask's security settings go here)")
    for key, value in flat.items():
        if key.endswith("require-encryption"):
            if not isinstance(value, bool) and value is not None:
                raise UserError(f"{name}: {key} must be true or false")
        elif not isinstance(value, str) and value is not None:
            raise UserError(f"{name}: {key} must be a string (a path)")
    base = Path(path).resolve().parent
    for key, value in list(flat.items()):
        if key.split(".")[-1] in ("ca-file", "cert", "key") and isinstance(value, str) \
                and not value.lstrip().startswith("-----BEGIN"):
            file = Path(value).expanduser()
            file = file if file.is_absolute() else base / file  # relative to the YAML file
            if not file.is_file():
                raise UserError(f"{name}: {key} {value}: no such file")
            flat[key] = str(file)
    return flat


def _security(address: str, distributed, security_file: str | Path | None = None):
    """Dask's security for ``address``: for tls://, ``security_file``'s or else Dask's own
    ``distributed.comm.tls.*`` configuration (mutual TLS: the client's certificate and key, the CA);
    UserError, before any connection, where that is missing."""
    scheme = address.split("://", 1)[0].lower() if "://" in address else "tcp"
    if scheme in ("tcp", "inproc", "ws"):
        if security_file is not None:
            raise UserError(f"--dask-security needs a tls:// scheduler, not {address}")
        return None
    if scheme == "ucx":
        raise UserError(f"--scheduler {address}: ucx:// is not supported here; use tcp:// or tls://")
    if scheme not in ("tls", "wss"):
        raise UserError(f"--scheduler {address}: unknown protocol {scheme}:// (tcp:// or tls://)")
    import dask  # noqa: PLC0415  (the optional [distributed] extra, only with --scheduler)

    settings = load_security_file(security_file) if security_file is not None else {}
    with dask.config.set(settings):
        try:
            security = distributed.Security(require_encryption=True)
        except (TypeError, ValueError, ImportError) as exc:
            source = f"--dask-security {security_file}" if security_file is not None else "Dask's config"
            raise UserError(f"{source}: {exc}") from None
    if not (security.tls_ca_file and security.tls_client_cert):
        where = f"in --dask-security {security_file}" if security_file is not None else "in Dask's config"
        raise UserError(f"--scheduler {address} needs Dask's TLS configuration: distributed.comm.tls.ca-file and "
                        f"distributed.comm.tls.client.cert (and .key) {where} (docs/batch.md)")
    return security


def _reachable(address: str) -> None:
    """A plain TCP connect to the scheduler's port first, so that an unreachable one fails at once and
    leaves no half-made Client behind (whose clean-up would stall for 20 s)."""
    try:
        parts = urlsplit(address if "://" in address else f"tcp://{address}")
        host, port = parts.hostname, parts.port or 8786
    except ValueError as exc:
        raise UserError(f"--scheduler {address}: not an address ({exc})") from None
    if not host:
        raise UserError(f"--scheduler {address}: not an address (PROTOCOL://HOST:PORT)")
    try:
        with socket.create_connection((host, port), timeout=CONNECT_TIMEOUT_S):
            pass
    except (OSError, UnicodeError) as exc:
        reason = exc.strerror if isinstance(exc, OSError) and exc.strerror else str(exc) or type(exc).__name__
        raise UserError(f"cannot reach the Dask scheduler at {address}: {reason}") from None


class DaskExecutor:
    """A client of the scheduler at ``address``; connect with ``open`` before anything is written."""

    def __init__(self, address: str, security_file: str | Path | None = None) -> None:
        self.address = address
        self.security_file = security_file
        self.client: distributed.Client | None = None

    def open(self) -> "DaskExecutor":
        distributed = _import_distributed()
        security = _security(self.address, distributed, self.security_file)
        _reachable(self.address)
        try:
            self.client = distributed.Client(self.address, timeout=CONNECT_TIMEOUT_S, set_as_default=False,
                                             security=security)
        except (OSError, TimeoutError, ValueError, TypeError) as exc:
            raise UserError(f"cannot reach the Dask scheduler at {self.address}: {describe_error(exc)}") from None
        return self

    def close(self) -> None:
        if self.client is not None:
            self.client.close()
            self.client = None

    def run(self, spec: BatchSpec, functions: dict[int, list[str]], on_row: Callable[[Row], None]) -> None:
        """Submit every warm-up and run; ``on_row`` gets each row as it arrives."""
        distributed = _import_distributed()
        client = self.client
        if client is None:
            raise RuntimeError("DaskExecutor.run before open")
        token = uuid.uuid4().hex[:8]  # task keys unique to this submission
        spec_future = client.scatter(spec, broadcast=True, hash=False)
        runs = {}
        warm_ups = {}
        for seed in sorted(functions):
            if not functions[seed]:
                continue
            warm_ups[seed] = client.submit(dask_warm_up, spec_future, seed, key=f"odgpf-warmup-{token}-{seed}",
                                           pure=False)
            for function in functions[seed]:
                future = client.submit(dask_run, spec_future, seed, function, warm_ups[seed], pure=False,
                                       key=f"odgpf-run-{token}-{seed}-{function}", priority=1)
                runs[future] = (seed, function)
        left = {seed: len(f) for seed, f in functions.items() if f}
        try:
            for future in distributed.as_completed(list(runs), loop=client.loop):
                seed, function = runs.pop(future)
                try:
                    row = future.result()
                except distributed.KilledWorker:  # the Dask worker itself died, again and again
                    row = failed_row(spec, seed, function, f"{WORKER_DIED} (dask: KilledWorker)")
                except Exception as exc:  # recorded, the batch goes on
                    row = failed_row(spec, seed, function, describe_error(exc))
                on_row(row)
                left[seed] -= 1
                if left[seed] == 0:
                    warm_ups.pop(seed).release()  # its state is no longer needed
        finally:
            client.cancel(list(runs) + list(warm_ups.values()), force=True)
