"""matplotlib for every figure the package draws: its headless backend, and one way to write a PNG."""

from __future__ import annotations

import io
from pathlib import Path

from odgpf_sumo.atomic import atomic_write_bytes


def pyplot():
    """``matplotlib.pyplot`` on the Agg backend (no display needed); imported on first use."""
    import matplotlib  # noqa: PLC0415  (matplotlib: loaded on first use)

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt  # noqa: PLC0415  (after choosing the Agg backend)

    return plt


def save(fig, path: Path, dpi: int = 120) -> Path:
    """Write ``fig`` to ``path`` as a PNG, atomically and without the matplotlib version in its metadata
    (the same figure gives the same bytes), and close it."""
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=dpi, metadata={"Software": None})
    pyplot().close(fig)
    atomic_write_bytes(path, buf.getvalue())
    return path
