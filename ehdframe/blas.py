"""Single-threaded BLAS for the command line (the library leaves the user's process alone).

The dense matrices here are small ((N+1) to 4(N+1) square): BLAS threads do not pay.  On an idle
2-core machine the default OpenBLAS threads made one right-hand side of the
canonical capsule at N = 32 about 8x slower and a Jacobian about 14x slower than one thread
(benchmarks/blas_threads.py, table in docs/performance.md).  ``ehdframe`` commands call
:func:`limit_blas_threads` before numpy is imported; ``ehdframe.run`` in a process without the
variables logs :func:`threads_warning` once.  In a notebook or a dask worker set
``OPENBLAS_NUM_THREADS=1`` (or use threadpoolctl) before numpy is imported.
"""

from __future__ import annotations

import logging
import os

VARIABLES = ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS")


def limit_blas_threads() -> None:
    """Default the BLAS thread-count variables to 1 (values already set are kept); has no
    effect once numpy has loaded its BLAS."""
    for variable in VARIABLES:
        os.environ.setdefault(variable, "1")


_warned = False


def threads_warning() -> str | None:
    """The advice to set one BLAS thread, when this process has none of :data:`VARIABLES`
    set and more than one CPU (its BLAS then runs a thread per core); else None."""
    if any(variable in os.environ for variable in VARIABLES) or (os.cpu_count() or 1) < 2:
        return None
    return ("BLAS may use a thread per core in this process (none of "
            + ", ".join(VARIABLES) + " is set): at the sizes here that makes a run several "
            "times slower (docs/performance.md, BLAS threads).  Set OPENBLAS_NUM_THREADS=1 "
            "before numpy is imported, as the ehdframe commands do.")


def warn_threads_once() -> None:
    """Log :func:`threads_warning` (logger ``ehdframe.blas``) the first time it applies."""
    global _warned
    message = None if _warned else threads_warning()
    if message is not None:
        _warned = True
        logging.getLogger("ehdframe.blas").warning(message)
