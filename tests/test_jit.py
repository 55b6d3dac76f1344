"""The numba settings: IEEE division, and a kernel even where nothing can be cached."""

from __future__ import annotations

import math

import numba

from odgpf_sumo import jit


def test_division_by_zero_gives_inf_as_in_numpy():
    @jit.composite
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

    compiled = jit.kernel(twice)
    assert compiled(1.5) == 3.0
    assert compiled.py_func is twice
