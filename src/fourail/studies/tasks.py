"""Splitting a study into tasks and running one task (in this process or in any worker).

Points of one track, wheel set, speed and solver settings form one task on one shared solver (its
receptance blocks, 0.1-1 s each, computed once); `run_task` takes and returns plain data.
"""

from __future__ import annotations

import pickle
import time
import traceback
from dataclasses import dataclass
from typing import Any, Sequence

import numpy as np

from ..errors import noted_warnings
from .outputs import Point, StudyShape, empty_values, get_output

__all__ = ["Task", "make_tasks", "run_task"]


@dataclass(frozen=True)
class Task:
    """Points solved together with one solver.

    Parameters
    ----------
    index : int (task number)
    points : tuple of int
        Flat point indices (C order of the study's shape).
    cases : tuple of Case
        Their cases (same track, wheels, speed and solver settings).
    outputs : tuple of str
    shape : StudyShape (output dimension sizes)
    """

    index: int
    points: tuple
    cases: tuple
    outputs: tuple
    shape: StudyShape


def solver_key(case: Any) -> bytes:
    """What decides a point's solver: track, wheels, speed, ``K`` and quadrature settings.

    Parameters
    ----------
    case : Case (a point's case)

    Returns
    -------
    bytes
    """
    return pickle.dumps((case.layout_track, case.wheels, case.speed, case.solver))


def make_tasks(cases: Sequence[Any], todo: Sequence[int], outputs: Sequence[str], shape: StudyShape, *,
               points_per_task: int | None = None, groups_per_task: int = 1) -> list[Task]:
    """Group the points `todo` by solver and split (or pack) the groups into tasks.

    Parameters
    ----------
    cases : sequence of Case
        Every point's case (flat index).
    todo : sequence of int (points still to compute)
    outputs : sequence of str
    shape : StudyShape (output dimension sizes)
    points_per_task : int, optional
        Largest number of points per task (default: a whole group).
    groups_per_task : int
        Whole groups packed into one task (ignored with `points_per_task`).

    Returns
    -------
    list of Task
    """
    groups: dict[bytes, list[int]] = {}
    for i in todo:
        groups.setdefault(solver_key(cases[i]), []).append(int(i))
    parts: list[list[int]] = []
    if points_per_task is not None:
        size = max(1, int(points_per_task))
        parts = [m[j:j + size] for m in groups.values() for j in range(0, len(m), size)]
    else:
        members = list(groups.values())
        g = max(1, int(groups_per_task))
        parts = [sum(members[j:j + g], []) for j in range(0, len(members), g)]
    return [Task(n, tuple(p), tuple(cases[i] for i in p), tuple(outputs), shape)
            for n, p in enumerate(parts)]


def groups_per_task(first: Task, seconds: float, groups_left: int, *, target: float = 0.1,
                    workers: int | None = None) -> int:
    """Groups to pack per task so that each takes about `target` seconds, from a timed first task.

    Parameters
    ----------
    first : Task (a task of one group, already run)
    seconds : float (its wall time [s])
    groups_left : int (groups still to run)
    target : float
        Smallest wanted task time [s] (0.1 s keeps Dask's ~1 ms per-task overhead below 1 %).
    workers : int, optional
        Workers of the executor: at least ``2 * workers`` tasks are kept so that none idles.

    Returns
    -------
    int
    """
    per_group = max(seconds, 1e-6)
    g = max(1, int(np.ceil(target / per_group)))
    if workers:
        g = min(g, max(1, groups_left // (2 * int(workers))))
    return g


def _solve_points(task: Task) -> dict[str, Any]:
    values = {name: [] for name in empty_values(task.outputs, task.shape)}
    status, errors, noted = [], [], []
    solver, key = None, None
    prepared = _prepared_solvers(task)
    for case in task.cases:
        if prepared:
            k = solver_key(case)
            if k != key and k in prepared:
                solver, key = prepared[k], k
        with noted_warnings(reissue=False) as caught:  # the study issues them once for all its points
            got, ok, error, solver, key, listed = _solve_point(task, case, solver, key)
        status.append(ok)
        errors.append(error)
        noted.append(_lines(caught, listed))
        for k in values:
            values[k].append(np.asarray(got[k]))
    return {"points": np.asarray(task.points, dtype=np.int64), "status": np.asarray(status, dtype=np.int8),
            "errors": np.asarray(errors, dtype=str), "warnings": np.asarray(noted, dtype=str),
            "values": {k: np.stack(v) for k, v in values.items()}}


#: Most solvers whose receptances one task evaluates together (`fourail.solver.interaction.prepare_together`).
BATCH_POINTS = 16


def _prepared_solvers(task: Task) -> dict:
    """The task's solvers (by `solver_key`), their receptances evaluated together in batches of at most
    `BATCH_POINTS` and a tenth of the memory limit; empty if the outputs need no solution. A point whose solver
    cannot be made, or a batch during which a warning is issued, is left to `_solve_point` (which records its
    error or its warnings point by point)."""
    from ..resources import memory_limit
    from ..solver.interaction import InteractionSolver, prepare_together
    from .outputs import needs_solution

    if not needs_solution(task.outputs) or len(task.cases) < 2:
        return {}
    solvers: dict = {}
    sigmas: dict = {}
    for case in task.cases:
        try:
            k = solver_key(case)
            if k not in solvers:
                solvers[k] = InteractionSolver(case.layout_track, case.wheels, case.speed, settings=case.solver)
                sigmas[k] = set()
            sigmas[k].update(solvers[k].excited_blocks(case.roughness))
        except Exception:  # noqa: BLE001 - recorded when the point is solved
            continue
    if len(solvers) < 2:
        return solvers
    keys = list(solvers)
    # a solver's receptances and blocks: about twice (blocks x M^2 (2K+1)^2) complex numbers
    size = max(32.0 * len(sigmas[k]) * (len(solvers[k].wheels) * (2 * solvers[k].harmonics + 1)) ** 2 for k in keys)
    batch = int(max(1, min(BATCH_POINTS, 0.1 * memory_limit() // max(size, 1.0))))
    for lo in range(0, len(keys), batch):
        part = keys[lo:lo + batch]
        failed = False
        with noted_warnings(reissue=False) as caught:
            try:
                prepare_together([solvers[k] for k in part], [sorted(sigmas[k]) for k in part])
            except Exception:  # noqa: BLE001 - the points meet it again one by one
                failed = True
        if failed or caught:
            for k in part:
                del solvers[k]
    return solvers


def _lines(*messages: Sequence) -> str:
    """Each `WarningMessage` once, as ``Category: message`` lines."""
    lines: list[str] = []
    for m in (m for group in messages for m in group):
        line = f"{m.category.__name__}: {m}"
        if line not in lines:
            lines.append(line)
    return "\n".join(lines)


def _solve_point(task: Task, case: Any, solver: Any, key: Any) -> tuple:
    """One point: ``(values, status, error, solver, solver key, the result's warnings)``; a failure is recorded."""
    from ..solver.interaction import InteractionSolver
    from ..workflows import solve
    from .outputs import needs_solution

    try:
        if not needs_solution(task.outputs):  # outputs of the track alone: no interaction to solve
            point = Point(case=case, result=None, solver=None)
            got = {}
            for name in task.outputs:
                got.update(get_output(name).compute(point, task.shape))
            return got, 1, "", solver, key, []
        if solver is None or solver_key(case) != key:  # packed tasks hold several groups, in turn
            solver = None
            key = solver_key(case)
            solver = InteractionSolver(case.layout_track, case.wheels, case.speed, settings=case.solver)
        result = solve(case, solver=solver)  # the points of a group share the solver's factorisations
        point = Point(case=case, result=result, solver=solver)
        got = {}
        for name in task.outputs:
            got.update(get_output(name).compute(point, task.shape))
        return got, 1, "", solver, key, result.warnings()
    except Exception as exc:  # a failed point is recorded and does not stop the others
        last = traceback.extract_tb(exc.__traceback__)[-1:] if exc.__traceback__ else []
        where = f" ({last[0].filename.rsplit('/', 1)[-1]}:{last[0].lineno})" if last else ""
        error = f"{type(exc).__name__}: {exc}{where}"
        return empty_values(task.outputs, task.shape), -1, error, solver, key, []


def run_task(task: Task) -> dict[str, Any]:
    """Solve the points of one task.

    Parameters
    ----------
    task : Task

    Returns
    -------
    dict
        ``points`` (flat indices), ``status`` (1 solved, -1 failed), per point ``errors`` and ``warnings``
        (``Category: message`` lines, ``""``: none), ``values`` (variable -> array, leading point axis) and
        ``seconds`` (wall time).
    """
    start = time.perf_counter()
    out = _solve_points(task)
    out["seconds"] = time.perf_counter() - start
    return out
