"""What made a result: the ``[provenance]`` table of every config.toml (issue 13).

``provenance`` gathers the package version, the git commit where the package runs from a git checkout
and whether that checkout was clean (``tree_clean``), the versions of SUMO, numpy, numba and Python,
the command line and the network file's SHA-256;
``with_provenance`` appends it to a configuration's TOML. ``load_config`` reads past the table
(``split_provenance``): it never changes a run, and a mismatch with the running code is a warning.
"""

from __future__ import annotations

import functools
import hashlib
import platform
import shlex
import subprocess
import sys
import warnings
from importlib import metadata
from pathlib import Path
from typing import Any

from odgpf_sumo.config.tomlio import dict_to_toml, read_toml

__version__ = "0.4.0"
"""This package's version: the one place it is written (pyproject.toml reads it; CITATION.cff and
CHANGELOG.md repeat it, tests/test_release.py checks them). Bump it with every change a user can see."""

SECTION = "provenance"


class ProvenanceWarning(UserWarning):
    """A configuration's ``[provenance]`` names other code than this (the command line prints it as a
    ``warning:`` line once the run proceeds)."""


def _version(distribution: str) -> str:
    try:
        return metadata.version(distribution)
    except metadata.PackageNotFoundError:
        return ""


def package_version() -> str:
    """This package's version: the source's own (``__version__``), whether installed or run from a checkout."""
    return __version__


@functools.lru_cache(maxsize=1)
def git_commit() -> str:
    """``git rev-parse HEAD`` in the package's folder, with ``+dirty`` for local changes; '' outside a checkout."""
    folder = Path(__file__).resolve().parent
    try:
        head = subprocess.run(["git", "rev-parse", "HEAD"], cwd=folder, capture_output=True, text=True, timeout=5)
        if head.returncode != 0:
            return ""
        dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no", "--", "."], cwd=folder,
                               capture_output=True, text=True, timeout=5)
    except (OSError, subprocess.SubprocessError):
        return ""
    return head.stdout.strip() + ("+dirty" if dirty.returncode == 0 and dirty.stdout.strip() else "")


TREE_CLEAN_EXCLUDES = ("docs", "benchmarks/results")
"""Folders ``tree_clean`` does not look at: what tools/regenerate_docs.py and the benchmarks write."""


@functools.lru_cache(maxsize=1)
def tree_clean(folder: Path | None = None) -> bool | None:
    """True when no tracked file of the checkout (of this package, or holding ``folder``)
    differs from its commit (outside ``TREE_CLEAN_EXCLUDES``:
    the outputs a regeneration writes), False when one does; None outside a checkout. Untracked files are not
    counted, as in ``git_commit``'s ``+dirty`` (which looks at the package's folder only)."""
    folder = folder or Path(__file__).resolve().parent
    try:
        top = subprocess.run(["git", "rev-parse", "--show-toplevel"], cwd=folder, capture_output=True, text=True,
                             timeout=5)
        if top.returncode != 0:
            return None
        status = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no", "--", ".",
                                 *(f":(exclude){p}" for p in TREE_CLEAN_EXCLUDES)],
                                cwd=top.stdout.strip(), capture_output=True, text=True, timeout=5)
    except (OSError, subprocess.SubprocessError):
        return None
    return None if status.returncode != 0 else not status.stdout.strip()


def code_version() -> str:
    """The package version, and its commit where there is one: ``0.2.0`` or ``0.2.0+g<commit>``."""
    commit = git_commit()
    if not commit:
        return package_version()
    return f"{package_version()}+g{commit[:12]}{'.dirty' if commit.endswith('+dirty') else ''}"


def sha256_of(path: Path) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def provenance(net_file: Path | None = None, argv: list[str] | None = None, command: str = "") -> dict[str, Any]:
    """The ``[provenance]`` table; its ``command`` is ``command``, else ``argv`` joined, else this process's."""
    clean = tree_clean()
    table = {"package": "odgpf-sumo", "version": package_version(), "git_commit": git_commit(),
             **({} if clean is None else {"tree_clean": clean}),
             "sumo": _version("eclipse-sumo") or _version("libsumo"), "numpy": _version("numpy"),
             "numba": _version("numba"), "python": platform.python_version(),
             "command": command or shlex.join(sys.argv if argv is None else argv)}
    if net_file is not None:
        table["network"] = str(net_file)
        table["network_sha256"] = sha256_of(Path(net_file))
    return table


def recorded_provenance(path: Path) -> dict[str, Any]:
    """The ``[provenance]`` table of the config.toml at ``path``; {} where it has none (a results folder written
    before the table existed). No warning: ``load_config`` (``split_provenance``) gives that."""
    table = read_toml(path).get(SECTION)
    return table if isinstance(table, dict) else {}


def with_provenance(toml_text: str, table: dict[str, Any] | None) -> str:
    """A configuration's TOML with the ``[provenance]`` table after it (unchanged for None)."""
    return toml_text if table is None else toml_text + "\n" + dict_to_toml({SECTION: table})


def split_provenance(path: Path, data: dict[str, Any]) -> dict[str, Any]:
    """``data`` without its ``[provenance]`` table; a ProvenanceWarning where the table names other code."""
    table = data.pop(SECTION, None)
    if isinstance(table, dict):
        made = {"version": table.get("version"), "git_commit": table.get("git_commit")}
        here = {"version": package_version(), "git_commit": git_commit() if made["git_commit"] else None}
        if made["version"] != here["version"] or (made["git_commit"] and made["git_commit"] != here["git_commit"]):
            this = f" (commit {here['git_commit']})" if here["git_commit"] else ""
            warnings.warn(f"{path} was written by odgpf-sumo {made['version']} (commit {made['git_commit'] or '?'}); "
                          f"this is {here['version']}{this}", ProvenanceWarning, stacklevel=3)
    return data
