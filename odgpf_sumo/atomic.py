"""Writing a file so that readers see either the old file or the whole new one (no pandas, no numpy)."""

from __future__ import annotations

import os
import tempfile
from pathlib import Path

from odgpf_sumo.errors import UserError


def _umask() -> int:
    mask = os.umask(0o022)
    os.umask(mask)
    return mask


FILE_MODE = 0o666 & ~_umask()
"""What ``open`` would create, the user's umask applied (normally 0644); mkstemp's 0600 is widened to it."""


def atomic_write_bytes(path: Path, data: bytes) -> None:
    """Write ``data`` to ``path`` so that readers see either the old file or the whole new one."""
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as f:
            os.fchmod(f.fileno(), FILE_MODE)
            f.write(data)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def atomic_write_text(path: Path, text: str) -> None:
    atomic_write_bytes(path, text.encode("utf-8"))


def check_writable_folder(folder: Path, what: str = "--out") -> None:
    """UserError (one line) unless ``folder`` is, or can be made, a folder this process can write into;
    checked before a run, creating nothing."""
    folder = Path(folder)
    try:
        name_max = os.pathconf(".", "PC_NAME_MAX")
    except (OSError, ValueError, AttributeError):
        name_max = 255
    for part in folder.parts:
        if len(os.fsencode(part)) > name_max:
            raise UserError(f"{what} {folder}: a name in it is longer than {name_max} bytes")
    if "\0" in str(folder):
        raise UserError(f"{what} {folder!r}: a path cannot hold a NUL character")
    probe = folder.absolute()
    while not probe.exists():
        if probe.is_symlink():
            raise UserError(f"{what} {folder}: {probe} is a broken link")
        probe = probe.parent
    if not probe.is_dir():
        raise UserError(f"{what} {folder}: {probe} is not a folder" if probe != folder.absolute()
                        else f"{what} {folder} exists and is not a folder")
    denied = f"{what} {folder}: cannot write in {probe}"
    if not os.access(probe, os.W_OK | os.X_OK):
        raise UserError(f"{denied} (permission denied)")
    try:  # the system's word (read-only file systems, /proc, root's access() that says yes to all)
        fd, tmp = tempfile.mkstemp(dir=probe, prefix=".odgpf-write-check.")
    except OSError as exc:
        raise UserError(f"{denied} ({exc.strerror or exc})") from None
    os.close(fd)
    os.unlink(tmp)
