"""The numba settings: IEEE division, a kernel even where nothing can be cached, and no stale composite."""

from __future__ import annotations

import math
import os
import subprocess
import sys
import textwrap
from pathlib import Path

import numba

from odgpf_sumo.core import jit

ROOT = Path(__file__).resolve().parents[2]


def test_division_by_zero_gives_inf_as_in_numpy():
    @jit.uncached
    def inverse(x):
        return 1.0 / x

    assert inverse(0.0) == math.inf and inverse(-0.0) == -math.inf


def test_kernel_without_a_cache_location_is_compiled_per_process(monkeypatch):
    real_njit = numba.njit

    def njit_without_cache(*args, **kwargs):
        if kwargs.get("cache"):
            raise RuntimeError("cannot cache function 'f': no locator available for file 'f.py'")
        return real_njit(*args, **kwargs)

    monkeypatch.setattr(jit.numba, "njit", njit_without_cache)

    def twice(x):
        return 2.0 * x

    for decorate in (jit.kernel, jit.composite(jit)):
        compiled = decorate(twice)
        assert compiled(1.5) == 3.0 and compiled.py_func is twice


def _run(package: Path, module: str) -> str:
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([str(package), str(ROOT)]))
    env.pop("NUMBA_CACHE_DIR", None)
    code = f"import {module}; print({module}.outer(1.0))"
    return subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True,
                          check=True).stdout.strip()


def test_composite_follows_an_edit_to_the_kernel_it_calls_where_plain_caching_does_not(tmp_path):
    (tmp_path / "inner.py").write_text(textwrap.dedent("""
        from odgpf_sumo.core.jit import kernel

        @kernel
        def add(x):
            return x + 1.0
    """))
    for name, decorator in (("plain", "kernel"), ("tracked", "composite(inner)")):
        (tmp_path / f"{name}.py").write_text(textwrap.dedent(f"""
            import inner
            from odgpf_sumo.core.jit import composite, kernel

            @{decorator}
            def outer(x):
                return inner.add(x) * 10.0
        """))
    assert _run(tmp_path, "plain") == _run(tmp_path, "tracked") == "20.0"
    assert _run(tmp_path, "tracked") == "20.0"  # now from the cache
    assert list((tmp_path / "__pycache__").glob("tracked.outer-*.nbi"))
    source = (tmp_path / "inner.py").read_text().replace("x + 1.0", "x + 2.0")
    (tmp_path / "inner.py").write_text(source)
    assert _run(tmp_path, "tracked") == "30.0"
    # with numba 0.68, "plain" still prints 20.0 here: its cache keeps the old inner.add, the hazard
    # composite() exists for (not asserted, so that a numba that tracks other files passes too)
