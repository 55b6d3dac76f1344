"""The one place that configures numba for the compiled kernels of the pure core.

The per-step kernels (lidar rays and clustering, field, outline gap, the
subscription's rows) are plain Python loops over numpy arrays, compiled by numba.
At the sizes of one step (a few boxes, 720 beams, 1201 headings) the cost of
numpy is its per-call overhead, not the arithmetic; a compiled loop avoids it.

* ``cache=True``: the machine code is cached beside the module (or in numba's
  user cache), so only the first process after an install pays the compile
  time (a few seconds for all kernels); later processes load it.
* numba checks a cached kernel against its own source file only, not against
  the files of the kernels it calls. A kernel that calls kernels of other
  modules is declared with ``composite(*modules)``: its cache is flushed
  whenever the source of one of those modules (or its own) differs from what
  it was compiled from, so an edit to, say, ``lidar.py`` never runs stale code.
* ``error_model="numpy"``: division by zero gives inf/nan as in numpy (the
  slab test relies on 1/cos(pi/2) being inf), not ZeroDivisionError;
* no ``fastmath``: IEEE arithmetic, so results are reproducible and match the
  numpy references to a few units in the last place.

Where numba finds no writable place for its cache (a read-only install and
home directory; ``NUMBA_CACHE_DIR`` names one), it refuses ``cache=True``; the
kernels are then compiled in every process instead.
"""

from __future__ import annotations

import hashlib
from pathlib import Path
from types import ModuleType
from typing import Any, Callable, TypeVar, cast

import numba
import numpy as np

from odgpf_sumo.atomic import atomic_write_text

F = TypeVar("F", bound=Callable[..., Any])
"""A kernel's Python function: the decorators below return its compiled dispatcher typed as the function itself
(it is called with the same arguments and returns the same values), so the kernels stay typed for mypy."""


_OPTIONS: dict[str, Any] = {"error_model": "numpy", "nogil": True}
"""numba.njit's options for every kernel (module docstring); benchmarks/kernel_args.py compiles with them too."""


def _njit(fn: F, cache: bool) -> F:
    """``numba.njit`` with the project's settings (``_OPTIONS``)."""
    return cast(F, numba.njit(fn, cache=cache, **_OPTIONS))


def uncached(fn: F) -> F:
    """Compile ``fn`` in every process, without the disk cache."""
    return _njit(fn, cache=False)


def kernel(fn: F) -> F:
    """Compile ``fn`` with the project's numba settings, cached on disk."""
    try:
        return _njit(fn, cache=True)
    except RuntimeError:  # "cannot cache function ...: no locator available"
        return uncached(fn)


def sources_digest(files: list[str]) -> str:
    """SHA-256 over the bytes of ``files``, in order."""
    digest = hashlib.sha256()
    for name in files:
        digest.update(Path(name).read_bytes())
    return digest.hexdigest()


def composite(*depends_on: ModuleType) -> Callable[[F], F]:
    """Decorator for a kernel that calls kernels of the modules ``depends_on``.

    Cached like ``kernel``, but a file beside numba's cache records the digest
    of the sources the cache was built from (``fn``'s module and
    ``depends_on``); when it differs, the cache is flushed first, and numba
    compiles and caches the kernel afresh. If numba's cache object is not what
    this expects, the kernel is compiled per process instead (always correct).
    """

    def wrap(fn: F) -> F:
        try:
            dispatcher = _njit(fn, cache=True)
            cache = getattr(dispatcher, "_cache")  # numba's disk cache of this function: cache_path, flush()
            files = [fn.__code__.co_filename] + [str(m.__file__) for m in depends_on]
            digest = sources_digest(files)
            stamp = Path(cache.cache_path) / f"{fn.__module__}.{fn.__qualname__}.sources"
            if not stamp.exists() or stamp.read_text() != digest:
                cache.flush()
                atomic_write_text(stamp, digest)
            return dispatcher
        except (RuntimeError, AttributeError, OSError):
            return uncached(fn)

    return wrap


def _type_key(value: object) -> object:
    """What numba's type of ``value`` depends on, worked out in plain Python: an array's dtype, dimensions,
    layout flags, alignment and writeability; a tuple's class and its items'; anything else its class."""
    if isinstance(value, np.ndarray):
        flags = value.flags
        return ("array", value.dtype.str, value.ndim, flags.c_contiguous, flags.f_contiguous, flags.aligned,
                flags.writeable)
    if isinstance(value, tuple):
        return (type(value), tuple(_type_key(v) for v in value))
    return type(value)


_ENTRY_POINTS: dict[tuple[object, object], Callable[..., Any]] = {}
"""(dispatcher, type keys) -> the compiled entry point ``fixed_types`` found for them, once per process."""


def fixed_types(dispatcher: Callable[..., Any], *example_args: object) -> Callable[..., Any]:
    """``dispatcher``'s machine code for the argument types of ``example_args``, called without numba's type
    dispatch: the returned callable takes arguments of exactly those types (their number, dtype, dimensions
    and layout; floats may be any Python or numpy float) and does not check them.

    numba types each argument on every call to find the compiled version; for a NamedTuple it does so in
    Python (about 0.8 us each; docs/performance.md, "One field kernel"). A caller that passes its own arrays
    and tuples, built once with these types, skips that. The first time a process asks for these types the
    call goes through the dispatcher, with ``example_args`` (compiled, or loaded from the disk cache); later
    requests for the same types get the same entry point without a call (``_ENTRY_POINTS``). If numba's
    compiled-versions table is not what this expects, the dispatcher itself is returned (always correct,
    only slower).
    """
    key = (dispatcher, tuple(_type_key(a) for a in example_args))
    found = _ENTRY_POINTS.get(key)
    if found is not None:
        return found
    dispatcher(*example_args)
    try:
        overloads = getattr(dispatcher, "overloads")  # numba's compiled versions, by argument types
        types = tuple(numba.typeof(a) for a in example_args)  # type: ignore[no-untyped-call]  # unannotated in numba
        found = cast(Callable[..., Any], overloads[types].entry_point)
    except (AttributeError, KeyError, TypeError):
        return dispatcher
    _ENTRY_POINTS[key] = found
    return found
