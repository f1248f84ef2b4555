"""Timing helpers shared by the benchmark scripts (no numpy here: `one_blas_thread` must come before it)."""

from __future__ import annotations

import os
import statistics
import time
from typing import Any, Callable


def one_blas_thread() -> None:
    """Limit OpenBLAS, OpenMP and MKL to one thread (call before numpy is imported) and keep freed memory in the
    process, as `fourail` commands and pool workers do (`fourail.resources.keep_freed_memory`)."""
    for name in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
        os.environ[name] = "1"
    from fourail.resources import keep_freed_memory

    keep_freed_memory()


def median_time(fn: Callable[[], Any], repeat: int, warm_up: bool = True) -> tuple[float, Any]:
    """Median wall time [s] of `repeat` calls of `fn` (after one call not timed, if `warm_up`), and its last result."""
    out = fn() if warm_up else None
    ts = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = fn()
        ts.append(time.perf_counter() - t0)
    return statistics.median(ts), out


def paired_ratio(fa: Callable[[], Any], fb: Callable[[], Any], repeat: int) -> tuple[float, float, float]:
    """``(a, b, ratio)``: median CPU times [s] of `fa` and `fb` called in turn `repeat` times (after one call of
    each not timed) and the median of the pairs' ratios ``a/b``. CPU time of this process, one BLAS thread: on a
    shared machine the wall time of either varies by a third from run to run, their ratio taken pair by pair
    much less."""
    fa(), fb()
    ta, tb = [], []
    for _ in range(repeat):
        t0 = time.process_time()
        fa()
        t1 = time.process_time()
        fb()
        t2 = time.process_time()
        ta.append(t1 - t0)
        tb.append(t2 - t1)
    return statistics.median(ta), statistics.median(tb), statistics.median(a / b for a, b in zip(ta, tb))
