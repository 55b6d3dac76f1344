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


def test_the_step_kernels_with_named_tuple_arguments_load_from_the_disk_cache_in_a_new_process():
    # numba caches a kernel whose arguments are NamedTuples of arrays (LidarArgs, FieldArgs, BoundaryArgs):
    # a second process loads every kernel of the step, with and without road boundaries, and compiles none
    code = textwrap.dedent("""
        import numpy as np
        from odgpf_sumo.config import AttractiveKind, Config
        from odgpf_sumo.core import boundaries, lidar, perception, potential
        from odgpf_sumo.core.boundaries import CarriagewayEdges
        from odgpf_sumo.core.geometry import Boxes
        from odgpf_sumo.core.path import StraightPath
        from odgpf_sumo.core.sections import CoreSections

        path = StraightPath(0.0, 0.0, 0.0, 100.0)
        edges = CarriagewayEdges(path, np.array([[-10.0, 2.0, 90.0, 2.0]]), np.array([[-10.0, -5.0, 90.0, -5.0]]))
        others = Boxes.of(20.0, 0.5, 0.0, 4.79, 2.16)
        for kind in AttractiveKind:
            for e in (None, edges):
                perception.Perception.of(kind, CoreSections.of(Config()), e).step(0.0, -1.0, 0.1, others, 3.0)
        kernels = [perception._plan, potential.field_kernel, lidar.sense_kernel, boundaries.boundary_into]
        kernels += [b.kernel for b in potential.BUILTIN_ATTRACTIVE.values()]
        print(sum(sum(k.stats.cache_misses.values()) for k in kernels),
              sum(sum(k.stats.cache_hits.values()) for k in kernels))
    """)
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    runs = [subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, check=True)
            .stdout.split() for _ in range(2)]
    misses, hits = map(int, runs[1])
    # the kernels called from Python, each version loaded once: _plan (without and with the boundary piece),
    # sense_kernel and the four built-ins' (field_kernel and boundary_into run inside _plan's machine code)
    assert misses == 0 and hits == 7


def test_fixed_types_gives_the_compiled_entry_for_those_types_once_per_process():
    import numpy as np

    @jit.uncached
    def weighted(values, weight):
        total = 0.0
        for i in range(values.shape[0]):
            total += values[i] * weight
        return total

    contiguous = np.arange(6.0)
    fast = jit.fixed_types(weighted, contiguous, 2.0)
    assert fast is not weighted and fast(contiguous, 0.5) == weighted(contiguous, 0.5) == 7.5
    assert jit.fixed_types(weighted, np.ones(3), 1.0) is fast  # the same types: the same entry, no call
    strided = jit.fixed_types(weighted, contiguous[::2], 1.0)  # another layout: its own compiled version
    assert strided is not fast and strided(contiguous[::2], 1.0) == 6.0
    assert len(weighted.signatures) == 2
