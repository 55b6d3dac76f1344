"""The one place that configures numba for the compiled kernels of the pure core.

The per-step kernels (lidar rays and clustering, field, outline gap, the
subscription's rows) are plain Python loops over numpy arrays, compiled by numba.
At the sizes of one step (a few boxes, 720 beams, 1201 headings) the cost of
numpy is its per-call overhead, not the arithmetic; a compiled loop avoids it.

* ``cache=True``: the machine code is cached beside the module (or in numba's
  user cache), so only the first process after an install pays the compile
  time (a few seconds for all kernels). numba checks a cached kernel against
  its own source file only, not against the files of the kernels it calls, so
  a kernel that calls kernels of other modules (``composite``) is compiled
  afresh in every process (about 0.5 s) rather than risk running stale code
  after an edit to one of them;
* ``error_model="numpy"``: division by zero gives inf/nan as in numpy (the
  slab test relies on 1/cos(pi/2) being inf), not ZeroDivisionError;
* no ``fastmath``: IEEE arithmetic, so results are reproducible and match the
  numpy references to a few units in the last place.
"""

from __future__ import annotations

import numba


def kernel(fn):
    """Compile ``fn`` with the project's numba settings.

    Where numba finds no writable place for its cache (a read-only install and
    home directory; ``NUMBA_CACHE_DIR`` names one), it refuses ``cache=True``;
    the kernel is then compiled in every process instead.
    """
    try:
        return numba.njit(cache=True, error_model="numpy", nogil=True)(fn)
    except RuntimeError:  # "cannot cache function ...: no locator available"
        return composite(fn)


def composite(fn):
    """Compile ``fn``, which calls kernels of other modules, without the disk cache (see above)."""
    return numba.njit(cache=False, error_model="numpy", nogil=True)(fn)
