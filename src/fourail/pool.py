"""The one engine that runs independent tasks: in this process, on a local process pool or on any executor.

Sweeps over speeds and studies hand their numpy-bound tasks to `run_tasks`; a `local_pool` spawns workers
with one BLAS thread each (``blas_threads``), and every task, in this process or on any executor (Dask,
mpi4py), runs under a threadpoolctl limit of its BLAS threads (one by default).
"""

from __future__ import annotations

import os
from concurrent.futures import FIRST_COMPLETED, Executor, wait
from contextlib import contextmanager
from typing import Any, Callable, Iterator, Sequence

__all__ = ["local_pool", "run_tasks", "check_jobs", "blas_limit", "THREAD_VARIABLES"]

#: Environment variables that set the BLAS threads of a spawned worker.
THREAD_VARIABLES = ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS")


def check_jobs(name: str, jobs: Any) -> int:
    """Worker processes `jobs` as an int if it is a whole number >= 0 (0: one per CPU), else an `InputError`.

    Parameters
    ----------
    name : str (the option or argument, e.g. ``"--jobs"``)
    jobs : any

    Returns
    -------
    int
    """
    import operator

    from .errors import InputError

    try:
        n = None if isinstance(jobs, bool) else operator.index(jobs)
    except TypeError:
        n = None
    if n is None or n < 0:
        raise InputError(f"{name} must be an integer >= 0 (worker processes; 0: one per CPU), got {jobs!r}")
    return n


def _quiet_worker() -> None:
    """A pool worker leaves Ctrl-C to the main process (which stops the pool and says how to continue) and keeps
    the memory its tasks free (`fourail.resources.keep_freed_memory`)."""
    import signal

    from .resources import keep_freed_memory

    signal.signal(signal.SIGINT, signal.SIG_IGN)
    keep_freed_memory()


@contextmanager
def local_pool(jobs: int, tasks: int, *, blas_threads: int | None = 1) -> Iterator[Executor | None]:
    """A spawned process pool of ``min(jobs, tasks)`` workers with `blas_threads` BLAS threads each; None for one.

    Parameters
    ----------
    jobs : int (worker processes; 0: one per CPU)
    tasks : int
        Number of tasks (no more workers than tasks).
    blas_threads : int or None
        BLAS threads of each worker, set by `THREAD_VARIABLES` in its environment (None: inherited).

    Yields
    ------
    concurrent.futures.ProcessPoolExecutor or None
    """
    import multiprocessing
    from concurrent.futures import ProcessPoolExecutor

    jobs = int(min(jobs if jobs > 0 else (os.cpu_count() or 1), max(tasks, 1)))
    if jobs <= 1:
        yield None
        return
    saved = {v: os.environ.get(v) for v in THREAD_VARIABLES}
    if blas_threads is not None:  # inherited by the workers as they are spawned
        os.environ.update({v: str(int(blas_threads)) for v in THREAD_VARIABLES})
    try:
        pool = ProcessPoolExecutor(max_workers=jobs, mp_context=multiprocessing.get_context("spawn"),
                                   initializer=_quiet_worker)
        try:
            yield pool
        except BaseException:
            pool.shutdown(wait=False, cancel_futures=True)  # an interrupt: do not wait for the queued tasks
            raise
        pool.shutdown(wait=True)
    finally:
        for v, val in saved.items():
            if val is None:
                os.environ.pop(v, None)
            else:
                os.environ[v] = val


@contextmanager
def blas_limit(threads: int | None) -> Iterator[None]:
    """At most `threads` BLAS threads within the block (threadpoolctl, when installed; None: leave them).

    numpy's and scipy's BLAS libraries (two of them in the wheels) are both loaded first: a library loaded
    inside the block would escape the limit.

    Parameters
    ----------
    threads : int or None

    Yields
    ------
    None
    """
    if threads is None:
        yield
        return
    try:
        from threadpoolctl import threadpool_limits
    except ImportError:  # optional: the study extra installs it
        yield
        return
    import numpy.linalg  # noqa: F401  (loads the BLAS libraries the tasks use)
    import scipy.linalg  # noqa: F401

    with threadpool_limits(limits=int(threads)):
        yield


def _limited(func: Callable[[Any], Any], task: Any, threads: int | None) -> Any:
    """``func(task)`` with at most `threads` BLAS threads."""
    with blas_limit(threads):
        return func(task)


def run_tasks(func: Callable[[Any], Any], tasks: Sequence[Any], executor: Executor | None = None, *,
              on_result: Callable[[int, Any], None] | None = None, blas_threads: int | None = 1,
              keep_going: bool = False) -> list[tuple[int, BaseException]]:
    """Run ``func(task)`` for every task; each result goes to ``on_result(index, result)`` as it is done.

    Parameters
    ----------
    func : callable
        A module-level function (pickled for a process pool).
    tasks : sequence (its arguments, one per task)
    executor : concurrent.futures.Executor, optional
        Runs the tasks (None: this process, in order).
    on_result : callable, optional
        Receives the task's index and result, in the order they finish.
    blas_threads : int or None
        BLAS threads of each task, in this process as on an executor (None: leave them). One by default: the
        tasks are many small factorisations, which more threads slow on a busy machine.
    keep_going : bool
        True: a task that raises is recorded and the others go on; False: its exception is raised at once and
        the tasks not started are cancelled.

    Returns
    -------
    list of (int, BaseException)
        The tasks that raised (with `keep_going`).
    """
    report = on_result or (lambda i, r: None)
    failed: list[tuple[int, BaseException]] = []
    if executor is None:
        with blas_limit(blas_threads):
            for i, t in enumerate(tasks):
                report(i, func(t))
        return failed
    pending = {executor.submit(_limited, func, t, blas_threads): i for i, t in enumerate(tasks)}
    try:
        while pending:
            done, _ = wait(list(pending), return_when=FIRST_COMPLETED)
            for fut in done:
                i = pending.pop(fut)
                try:
                    result = fut.result()
                except Exception as exc:  # the task or its worker failed
                    if not keep_going:
                        raise
                    failed.append((i, exc))
                    continue
                report(i, result)
    finally:
        for fut in pending:
            fut.cancel()
    return failed
