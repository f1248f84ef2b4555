"""Splitting a study into tasks and running one task (in this process or in any worker).

Points whose cases share the track, wheels, speed and solver settings share
one `fourail.solver.InteractionSolver`, so its receptance blocks and their
factorisations are computed once for all of them (only the roughness
differs). Each such group is one task (a receptance block costs 0.1-1 s,
well above the per-task overhead of a process pool or of Dask); a group of
more than ``points_per_task`` points is split into several tasks, which run
in parallel at the price of computing the blocks once per task.

`run_task` is a module-level function of plain data in, plain data out
(NumPy arrays and strings), so any `concurrent.futures.Executor` can run it,
including remote Dask workers; it limits the BLAS threads of the worker with
threadpoolctl (environment variables do not reach remote workers).
"""

from __future__ import annotations

import pickle
import time
import traceback
from dataclasses import dataclass
from typing import Any, Sequence

import numpy as np

from .outputs import Point, StudyShape, empty_values, get_output

__all__ = ["Task", "make_tasks", "run_task"]


@dataclass(frozen=True)
class Task:
    """Points solved together with one solver.

    Parameters
    ----------
    index : int
        Task number.
    points : tuple of int
        Flat point indices (C order of the study's shape).
    cases : tuple of Case
        Their cases (same track, wheels, speed and solver settings).
    outputs : tuple of str
        Output names.
    shape : StudyShape
        Output dimension sizes.
    blas_threads : int or None
        BLAS threads inside the worker (None: leave as they are).
    """

    index: int
    points: tuple
    cases: tuple
    outputs: tuple
    shape: StudyShape
    blas_threads: int | None = 1


def solver_key(case: Any) -> bytes:
    """What decides a point's solver: track, wheels, speed, ``K``, quadrature settings.

    Parameters
    ----------
    case : Case
        A point's case.

    Returns
    -------
    bytes
    """
    return pickle.dumps((case.track, case.wheels, case.speed, case.harmonics, case.rtol, case.extra_segments))


def make_tasks(cases: Sequence[Any], todo: Sequence[int], outputs: Sequence[str], shape: StudyShape, *,
               points_per_task: int | None = None, blas_threads: int | None = 1) -> list[Task]:
    """Group the points `todo` by solver and split the groups into tasks.

    Parameters
    ----------
    cases : sequence of Case
        Every point's case (flat index).
    todo : sequence of int
        Points still to compute.
    outputs : sequence of str
        Output names.
    shape : StudyShape
        Output dimension sizes.
    points_per_task : int, optional
        Largest number of points per task (default: a whole group).
    blas_threads : int or None
        BLAS threads per worker.

    Returns
    -------
    list of Task
    """
    groups: dict[bytes, list[int]] = {}
    for i in todo:
        groups.setdefault(solver_key(cases[i]), []).append(int(i))
    size = None if points_per_task is None else max(1, int(points_per_task))
    tasks = []
    for members in groups.values():
        step = size or len(members)
        for j in range(0, len(members), step):
            part = tuple(members[j:j + step])
            tasks.append(Task(len(tasks), part, tuple(cases[i] for i in part), tuple(outputs), shape,
                              blas_threads))
    return tasks


def _solve_points(task: Task) -> dict[str, Any]:
    from ..solver.interaction import InteractionSolver

    values = {name: [] for name in empty_values(task.outputs, task.shape)}
    status, errors = [], []
    solver = None
    for case in task.cases:
        try:
            if solver is None:
                solver = InteractionSolver(case.track, case.wheels, case.speed, case.harmonics,
                                           rtol=case.rtol, extra_segments=case.extra_segments)
            result = solver.solve(case.roughness)
            point = Point(case=case, result=result, solver=solver)
            got = {}
            for name in task.outputs:
                got.update(get_output(name).compute(point, task.shape))
            status.append(1)
            errors.append("")
        except Exception as exc:  # a failed point is recorded and does not stop the others
            got = empty_values(task.outputs, task.shape)
            status.append(-1)
            last = traceback.extract_tb(exc.__traceback__)[-1:] if exc.__traceback__ else []
            where = f" ({last[0].filename.rsplit('/', 1)[-1]}:{last[0].lineno})" if last else ""
            errors.append(f"{type(exc).__name__}: {exc}{where}")
        for k in values:
            values[k].append(np.asarray(got[k]))
    return {"points": np.asarray(task.points, dtype=np.int64), "status": np.asarray(status, dtype=np.int8),
            "errors": np.asarray(errors, dtype=str),
            "values": {k: np.stack(v) for k, v in values.items()}}


def run_task(task: Task) -> dict[str, Any]:
    """Solve the points of one task.

    Parameters
    ----------
    task : Task
        The task.

    Returns
    -------
    dict
        ``points`` (flat indices), ``status`` (1 solved, -1 failed),
        ``errors`` (message per point, ``""`` if solved), ``values``
        (variable -> array with a leading point axis), ``seconds`` (wall time).
    """
    start = time.perf_counter()
    if task.blas_threads is None:
        out = _solve_points(task)
    else:
        from threadpoolctl import threadpool_limits

        with threadpool_limits(limits=int(task.blas_threads)):
            out = _solve_points(task)
    out["seconds"] = time.perf_counter() - start
    return out
