"""The task engine (`fourail.pool.run_tasks`): BLAS threads of the tasks in this process and on an executor."""

from __future__ import annotations

import numpy as np  # noqa: F401  (loads the BLAS library that threadpoolctl reports)
import pytest

from fourail.pool import run_tasks

threadpoolctl = pytest.importorskip("threadpoolctl")


def _blas_threads(_task) -> int:
    info = [p for p in threadpoolctl.threadpool_info() if p.get("user_api") == "blas"]
    return max(p["num_threads"] for p in info) if info else -1


def test_tasks_in_this_process_run_with_one_blas_thread_by_default():
    """``--jobs 1`` runs the tasks here: they get one BLAS thread as the pool's workers do (a 12-point study took
    47 s with the machine's threads against 13 s with one on a loaded 2-core machine), and the process's own
    setting is back afterwards; ``blas_threads=None`` leaves it."""
    before = _blas_threads(None)
    assert before >= 1  # numpy's BLAS is loaded and seen
    seen: list[int] = []
    run_tasks(_blas_threads, [0, 1], on_result=lambda i, n: seen.append(n))
    assert seen == [1, 1]
    assert _blas_threads(None) == before
    left: list[int] = []
    run_tasks(_blas_threads, [0], on_result=lambda i, n: left.append(n), blas_threads=None)
    assert left == [before]
