"""Attractive functions by name: the paper's four built-ins, or your own callable.

Wherever functions are named (the API's ``functions=``, ``--functions``, a
configuration's ``[run] functions``, batches) each entry is one of

* a built-in name, ``linear``, ``parabola``, ``exponential`` or ``modified``
  (``all`` stands for the four); they run on the compiled path;
* a reference ``module:attr`` (or ``name=module:attr``) to an importable callable;
* in the API, the callable itself, or a mapping ``{name: callable or reference}``.

A user function is ``func(delta_deg: numpy.ndarray) -> numpy.ndarray``: it
takes |Delta theta_i| in degrees, the angle between each candidate heading and
the target direction, and returns the attractive potential at each. Its name in
the CSV files and figures is its ``__name__`` (or the mapping's key, or the
``name=`` prefix). It is checked once when it is resolved, on ``PROBE_DEG``
(same shape back, every value finite), before anything is written.

A batch's workers import a user function by its reference, from the folder its
module was imported from (``search_path``), and check that the module's source
is still the one the batch started with (``source_sha256``).
"""

from __future__ import annotations

import hashlib
import importlib
import os
import re
import sys
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Iterable, Mapping, Protocol

import numpy as np

from odgpf_sumo.config import AttractiveKind
from odgpf_sumo.errors import UserError

BUILTIN_FUNCTIONS = tuple(k.value for k in AttractiveKind)
"""The built-in attractive functions' names, in the order they run (paper Eqs. 6-9)."""

ALL = "all"
"""Stands for every built-in function."""

PROBE_DEG = np.linspace(0.0, 360.0, 3601)
"""|Delta theta| [deg] a user function is tried on when it is resolved: every angle it can meet, 0.1 deg apart."""

_IDENTIFIER = r"[A-Za-z_][A-Za-z0-9_]*"
REFERENCE = re.compile(rf"^(?:(?P<name>{_IDENTIFIER})=)?(?P<module>{_IDENTIFIER}(?:\.{_IDENTIFIER})*)"
                       rf":(?P<attr>{_IDENTIFIER}(?:\.{_IDENTIFIER})*)$")
"""``[name=]module:attr``."""


class FunctionError(UserError):
    """A user function cannot be used: it does not import, is not callable, or returns the wrong thing."""


@dataclass(frozen=True)
class AttractiveFunction:
    """One attractive function of a run: a built-in (``builtin``) or a user's callable.

    Pickled without the callable when it has a ``reference``: the receiving
    process imports it (``callable``), so that a worker needs only the module.
    """

    name: str
    """Its name in every CSV file and figure."""
    builtin: AttractiveKind | None = None
    reference: str | None = None
    """``module:attr`` of a user function that can be imported by reference; None for a built-in or
    a callable that can not (which then runs only in this process)."""
    source_sha256: str = ""
    """SHA-256 of the reference's module source ('' if it has no source file)."""
    search_path: str = ""
    """The sys.path folder the module was imported from ('' if unknown)."""
    func: Callable[[np.ndarray], Any] | None = field(default=None, compare=False, repr=False)

    @staticmethod
    def of_kind(kind: AttractiveKind) -> "AttractiveFunction":
        return AttractiveFunction(kind.value, builtin=kind)

    @property
    def is_builtin(self) -> bool:
        return self.builtin is not None

    @property
    def entry(self) -> str:
        """How ``[run] functions`` names it, so that a configuration repeats it."""
        if self.builtin is not None or self.reference is None:
            return self.name
        attr = self.reference.split(":")[1]
        return self.reference if attr.split(".")[-1] == self.name else f"{self.name}={self.reference}"

    def callable(self) -> Callable[[np.ndarray], Any]:
        """The user's callable (imported by reference on first use in this process)."""
        if self.builtin is not None:
            raise TypeError(f"{self.name} is a built-in function")
        if self.func is not None:
            return self.func
        return checked_import(self)

    def evaluate(self, delta_deg: np.ndarray) -> np.ndarray:
        """The user function at ``delta_deg`` [deg], checked: a float array of that shape, all finite."""
        func = self.callable()
        with np.errstate(all="ignore"):
            try:
                out = func(delta_deg.copy())
            except Exception as exc:  # the user's code: reported in one line
                raise FunctionError(f"function {self.name} raised {_describe(exc)}") from None
        if np.iscomplexobj(out):
            raise FunctionError(f"function {self.name} must return real numbers, got complex ones")
        try:
            values = np.asarray(out, dtype=np.float64)
        except (TypeError, ValueError):
            raise FunctionError(f"function {self.name} must return an array of numbers, "
                                f"got {type(out).__name__}") from None
        if values.shape != delta_deg.shape:
            raise FunctionError(f"function {self.name} returned shape {values.shape} for an input of shape "
                                f"{delta_deg.shape}: it must return one value per angle")
        finite = np.isfinite(values)
        if not finite.all():
            i = int(np.argmin(finite))
            raise FunctionError(f"function {self.name} returned {values[i]} (not a finite number) at "
                                f"|delta theta| = {delta_deg[i]:g} deg")
        return np.ascontiguousarray(values)

    def __getstate__(self) -> dict[str, Any]:
        state = dict(self.__dict__)
        if self.reference is not None:
            state["func"] = None  # the receiver imports it: a worker need not unpickle user code
        return state


def as_function(function: AttractiveKind | AttractiveFunction) -> AttractiveFunction:
    """A kind as its built-in AttractiveFunction; an AttractiveFunction as it is."""
    if isinstance(function, AttractiveFunction):
        return function
    if isinstance(function, AttractiveKind):
        return AttractiveFunction.of_kind(function)
    raise TypeError(f"not an attractive function: {function!r}")


def _describe(exc: BaseException) -> str:
    text = str(exc).strip().splitlines()
    return f"{type(exc).__name__}: {text[0]}" if text else type(exc).__name__


_CACHE: dict[str, Callable[..., Any]] = {}
"""reference -> callable, imported once per process."""


class ByReference(Protocol):
    """What ``checked_import`` reads: an ``AttractiveFunction`` or a ``control.UserController``."""

    @property
    def name(self) -> str: ...

    @property
    def reference(self) -> str | None: ...

    @property
    def source_sha256(self) -> str: ...

    @property
    def search_path(self) -> str: ...


def checked_import(function: ByReference) -> Callable[..., Any]:
    """A worker's import of ``function.reference``, with the batch's source checked."""
    ref = function.reference
    if ref is None:
        raise FunctionError(f"function {function.name}: it has no module:attr reference to import")
    if ref in _CACHE:
        return _CACHE[ref]
    module, func = import_reference(ref, function.search_path)
    digest = source_digest(module)
    if function.source_sha256 and digest != function.source_sha256:
        raise FunctionError(f"function {function.name}: the source of module {module.__name__} changed "
                            f"since the batch started ({getattr(module, '__file__', '?')})")
    _CACHE[ref] = func
    return func


def _ensure_on_path(folder: str) -> None:
    if folder and folder not in sys.path:
        sys.path.append(folder)


def import_reference(reference: str, search_path: str = "") -> tuple[Any, Callable[..., Any]]:
    """(module, callable) of ``module:attr``, imported from sys.path, ``search_path`` and the current
    folder; FunctionError with one line if it does not import or is not callable."""
    module_name, attr = reference.split(":")
    _ensure_on_path(search_path)
    _ensure_on_path(os.getcwd())
    try:
        module = importlib.import_module(module_name)
    except Exception as exc:  # whatever the module raises on import
        raise FunctionError(f"function {reference}: cannot import module {module_name}: {_describe(exc)}") from None
    obj: Any = module
    for part in attr.split("."):
        try:
            obj = getattr(obj, part)
        except AttributeError:
            raise FunctionError(f"function {reference}: module {module_name} has no attribute {attr}") from None
    if not callable(obj):
        raise FunctionError(f"function {reference}: {attr} is not callable (it is {type(obj).__name__})")
    return module, obj


def source_digest(module: Any) -> str:
    """SHA-256 of a module's source file ('' if it has none)."""
    file = getattr(module, "__file__", None)
    if not file or not Path(file).is_file():
        return ""
    return hashlib.sha256(Path(file).read_bytes()).hexdigest()


def search_root(module: Any) -> str:
    """The sys.path folder ``module`` was imported from ('' if it has no file)."""
    file = getattr(module, "__file__", None)
    if not file:
        return ""
    path = Path(file).resolve()
    if path.stem == "__init__":
        path = path.parent
    return str(path.parents[len(module.__name__.split(".")) - 1])


def _check_name(name: str, where: str) -> None:
    if not re.fullmatch(_IDENTIFIER, name):
        raise FunctionError(f"function name {name!r} ({where}) is not a Python identifier; "
                            f"give the function as {{'a_name': func}}")
    if name in BUILTIN_FUNCTIONS or name == ALL:
        raise FunctionError(f"function name {name!r} ({where}) is a built-in's; give yours another name")


def _from_reference(text: str, name: str | None = None) -> AttractiveFunction:
    match = REFERENCE.match(text)
    if match is None:
        raise FunctionError(f"unknown function {text!r} (choose from {', '.join(BUILTIN_FUNCTIONS)}, or {ALL}, "
                            f"or give your own as module:attr)")
    reference = f"{match['module']}:{match['attr']}"
    module, func = import_reference(reference)
    name = str(name or match["name"] or getattr(func, "__name__", match["attr"].split(".")[-1]))
    _check_name(name, reference)
    return AttractiveFunction(name, reference=reference, source_sha256=source_digest(module),
                              search_path=search_root(module), func=func)


def _from_callable(func: Callable[..., Any], name: str | None = None) -> AttractiveFunction:
    if not callable(func):
        raise FunctionError(f"not a function: {func!r}")
    name = str(name or getattr(func, "__name__", None) or type(func).__name__)
    _check_name(name, repr(func))
    module_name, qualname = getattr(func, "__module__", None), getattr(func, "__qualname__", None)
    reference = digest = root = None
    if module_name and qualname and module_name != "__main__" and re.fullmatch(
            rf"{_IDENTIFIER}(\.{_IDENTIFIER})*", qualname):
        try:
            module, found = import_reference(f"{module_name}:{qualname}")
        except FunctionError:
            found = None
        if found is func:
            reference, digest, root = f"{module_name}:{qualname}", source_digest(module), search_root(module)
    return AttractiveFunction(name, reference=reference, source_sha256=digest or "", search_path=root or "",
                              func=func)


def _entries(functions: Any) -> list[tuple[str | None, Any]]:
    """(name or None, entry) pairs of any accepted form."""
    if isinstance(functions, str):
        return [(None, t.strip()) for t in functions.split(",") if t.strip()]
    if isinstance(functions, Mapping):
        return [(str(k), v) for k, v in functions.items()]
    if isinstance(functions, Iterable):
        return [(None, f) for f in functions]
    return [(None, functions)]


def resolve_functions(functions: Any, *, for_workers: bool = False) -> tuple[AttractiveFunction, ...]:
    """Every function that ``functions`` names, checked; built-ins first (in their order), then the
    user's in the order given. ``for_workers``: every user function must import by reference.

    Raises UserError (FunctionError) with one line for anything that cannot run.
    """
    builtins: set[AttractiveKind] = set()
    users: list[AttractiveFunction] = []
    for name, entry in _entries(functions):
        if isinstance(entry, AttractiveFunction):
            if entry.builtin is not None:
                builtins.add(entry.builtin)
            else:
                users.append(entry)
            continue
        if isinstance(entry, AttractiveKind):
            builtins.add(entry)
            continue
        if isinstance(entry, str) and name is None and entry.strip().lower() in BUILTIN_FUNCTIONS + (ALL,):
            text = entry.strip().lower()
            builtins.update(AttractiveKind if text == ALL else [AttractiveKind(text)])
            continue
        if isinstance(entry, str):
            users.append(_from_reference(entry.strip(), name))
        else:
            users.append(_from_callable(entry, name))
    if not builtins and not users:
        raise FunctionError("no attractive function given")
    seen: set[str] = set()
    for f in users:
        if f.name in seen:
            raise FunctionError(f"two functions are named {f.name!r}; names must be unique in a run")
        seen.add(f.name)
        if for_workers and f.reference is None:
            where = f"{getattr(f.func, '__module__', '?')}:{getattr(f.func, '__qualname__', '?')}"
            raise FunctionError(f"function {f.name}: a batch's workers import it by reference, but {where} "
                                f"does not lead to it (define it at the top level of an importable module, "
                                f"not in __main__, a function or a lambda)")
        f.evaluate(PROBE_DEG)
    return tuple(AttractiveFunction.of_kind(k) for k in AttractiveKind if k in builtins) + tuple(users)


__all__ = ["ALL", "BUILTIN_FUNCTIONS", "AttractiveFunction", "FunctionError", "as_function", "resolve_functions"]
