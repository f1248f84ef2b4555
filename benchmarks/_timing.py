"""Timing helpers shared by the benchmark scripts (no numpy here: `one_blas_thread` must come before it)."""

from __future__ import annotations

import os
import statistics
import time
from typing import Any, Callable


def one_blas_thread() -> None:
    """Limit OpenBLAS, OpenMP and MKL to one thread (call before numpy is imported)."""
    for name in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
        os.environ[name] = "1"


def median_time(fn: Callable[[], Any], repeat: int, warm_up: bool = True) -> tuple[float, Any]:
    """Median wall time [s] of `repeat` calls of `fn` (after one call not timed, if `warm_up`), and its last result."""
    out = fn() if warm_up else None
    ts = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = fn()
        ts.append(time.perf_counter() - t0)
    return statistics.median(ts), out
