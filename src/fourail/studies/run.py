"""Running a study: tasks on any `concurrent.futures.Executor`, a resumable checkpoint, the Dataset.

With ``checkpoint=DIR`` each finished task is saved at once, and a run with the same folder computes only
the points not found there; those of a dead worker are reported missing (`IncompleteStudy`).
"""

from __future__ import annotations

import json
import os
import uuid
from concurrent.futures import Executor
from pathlib import Path
from typing import Any, Callable, Mapping, Sequence

import numpy as np

from ..errors import InputError
from ..pool import blas_limit, run_tasks
from .dataset import build_dataset
from .outputs import StudyShape, empty_values, study_shape
from .spec import StudySpec, study_from_mapping
from .tasks import groups_per_task, make_tasks, run_task

__all__ = ["study", "run_study", "check_study", "IncompleteStudy"]


class IncompleteStudy(InputError):
    """Some points were not computed (a worker died); the checkpoint keeps the others."""


def _checkpoint_open(folder: Path, spec: StudySpec, shape: StudyShape) -> dict[int, tuple]:
    """Read a checkpoint (made if missing): flat point -> (status, error, values)."""
    meta = {"study": spec.to_dict(), "shape": [shape.wheels, shape.blocks, shape.harmonics]}
    marker = json.dumps(meta, sort_keys=True, default=str)
    folder.mkdir(parents=True, exist_ok=True)
    info = folder / "study.json"
    if info.exists():
        if info.read_text(encoding="utf-8") != marker:
            raise InputError(f"checkpoint {folder} belongs to another study; delete it or use another --out")
    else:
        tmp = folder / f".study.json.{uuid.uuid4().hex}"
        tmp.write_text(marker, encoding="utf-8")
        os.replace(tmp, info)
    done: dict[int, tuple] = {}
    for part in sorted(folder.glob("part-*.npz")):
        try:
            with np.load(part, allow_pickle=False) as z:
                names = [k[2:] for k in z.files if k.startswith("v_")]
                vals = {n: z[f"v_{n}"] for n in names}
                noted = z["warnings"] if "warnings" in z.files else np.full(len(z["points"]), "")
                for j, p in enumerate(z["points"]):
                    done[int(p)] = (int(z["status"][j]), str(z["errors"][j]), {n: vals[n][j] for n in names},
                                    str(noted[j]))
        except (OSError, ValueError, KeyError):
            part.unlink(missing_ok=True)  # unreadable part: its points are computed again
    return done


def _checkpoint_save(folder: Path, out: Mapping[str, Any]) -> None:
    name = f"part-{int(out['points'][0]):08d}-{uuid.uuid4().hex[:8]}"
    tmp = folder / f".{name}.npz"
    arrays = {"points": out["points"], "status": out["status"], "errors": out["errors"],
              "warnings": out["warnings"]}
    arrays.update({f"v_{k}": v for k, v in out["values"].items()})
    with open(tmp, "wb") as fh:
        np.savez(fh, **arrays)
        fh.flush()
        os.fsync(fh.fileno())
    os.replace(tmp, folder / f"{name}.npz")


def check_study(spec: StudySpec) -> float:
    """Estimate the memory of a whole study from a few of its points, and refuse it above the memory limit.

    Every point's case and results are held until the dataset is made: the estimate is the number of points
    times their cost (`fourail.resources.estimate_study`), the output shape that of the sample points
    (`StudySpec.sample_cases`). It runs before the cases of every point are built.

    Parameters
    ----------
    spec : StudySpec

    Returns
    -------
    float
        The estimated peak memory [bytes].
    """
    from ..resources import check_memory, estimate_study

    shape = study_shape(spec.sample_cases())
    per_point = float(sum(v.nbytes for v in empty_values(spec.outputs, shape).values()))
    sizes = ", ".join(f"{k!r}: {len(v)}" for k, v in spec.sweep) or "no swept key"
    return check_memory(f"this study of {spec.size} points ({spec.mode}; {sizes} values)",
                        estimate_study(spec.size, per_point),
                        "sweep fewer values (or split the study into several)")


def _run_tasks(tasks: list, executor: Executor | None, record: Callable[[Mapping[str, Any]], None],
               blas_threads: int | None) -> list:
    """Run every task; ``(task, message)`` of the tasks that failed as a whole (e.g. their worker died)."""
    failed = run_tasks(run_task, tasks, executor, on_result=lambda i, out: record(out), blas_threads=blas_threads,
                       keep_going=True)
    return [(tasks[i], f"{type(exc).__name__}: {exc}") for i, exc in failed]


def run_study(spec: StudySpec, executor: Executor | None = None, *, checkpoint: str | os.PathLike | None = None,
              progress: bool | Callable[[float], None] = False, points_per_task: int | None = None,
              blas_threads: int | None = 1, cases: Sequence[Any] | None = None,
              workers: int | None = None, task_seconds: float = 0.1) -> Any:
    """Run a checked study.

    Parameters
    ----------
    spec : StudySpec
        The study (e.g. `fourail.studies.load_study`).
    executor, checkpoint, progress, points_per_task, blas_threads, workers : As `study`.
    cases : sequence of Case, optional
        ``spec.cases()`` if already built (checked).
    task_seconds : float
        Smallest wanted task time [s]: with an executor and no `points_per_task`, the first group runs here,
        timed, and the others are packed into tasks of about this long (at least ``2 * workers`` tasks).

    Returns
    -------
    xarray.Dataset

    Raises
    ------
    IncompleteStudy
        If a task's worker failed; the other points are in the checkpoint.
    """
    from ..progress import progress_callback

    if cases is None:
        check_study(spec)
        cases = spec.cases()  # every input error before any work
    cases = list(cases)
    shape = study_shape(cases)
    folder = None if checkpoint is None else Path(checkpoint)
    done = {} if folder is None else _checkpoint_open(folder, spec, shape)
    todo = [i for i in range(spec.size) if i not in done]
    tasks = make_tasks(cases, todo, spec.outputs, shape, points_per_task=points_per_task)
    report, close = progress_callback(progress, "study", spec.size, "point")
    report(len(done))

    def record(out: Mapping[str, Any]) -> None:
        if folder is not None:
            _checkpoint_save(folder, out)
        for j, p in enumerate(out["points"]):
            done[int(p)] = (int(out["status"][j]), str(out["errors"][j]),
                            {k: v[j] for k, v in out["values"].items()}, str(out["warnings"][j]))
        report(len(done))

    try:
        if executor is not None and points_per_task is None and len(tasks) > 2:
            with blas_limit(blas_threads):  # timed here: how many quick groups make a task worth sending
                first = run_task(tasks[0])
            record(first)
            g = groups_per_task(tasks[0], first["seconds"], len(tasks) - 1, target=task_seconds, workers=workers)
            rest = [i for t in tasks[1:] for i in t.points]
            tasks = make_tasks(cases, rest, spec.outputs, shape, groups_per_task=g)
        lost = _run_tasks(tasks, executor, record, blas_threads)
    finally:
        close()
    if lost:
        missing = sum(len(t.points) for t, _ in lost)
        raise IncompleteStudy(f"{missing} of {spec.size} points were not computed ({lost[0][1]}); "
                              "run again with the same checkpoint (--resume) to compute them")
    blank = empty_values(spec.outputs, shape)
    values = {k: np.stack([done[i][2][k] for i in range(spec.size)]) for k in blank}
    status = np.array([done[i][0] for i in range(spec.size)], dtype=np.int8)
    errors = [done[i][1] for i in range(spec.size)]
    noted = [done[i][3] for i in range(spec.size)]
    issued = _issue_once(noted)
    return build_dataset(spec, shape, values, status, errors, noted, case=cases[0].spec if cases else None,
                         issued=issued)


def _issue_once(noted: Sequence[str]) -> list:
    """Issue each distinct warning of the points once, with the number of points it concerns; the warnings issued."""
    from .. import errors

    issued = []
    counts: dict[str, int] = {}
    for text in noted:
        for line in filter(None, text.split("\n")):
            counts[line] = counts.get(line, 0) + 1
    for line, n in counts.items():
        name, _, message = line.partition(": ")
        category = getattr(errors, name, errors.FourailWarning)
        if not (isinstance(category, type) and issubclass(category, errors.FourailWarning)):
            category = errors.FourailWarning
        issued.append(errors.issue(f"{message} ({n} of {len(noted)} points; see the warnings variable)", category,
                                   stacklevel=3))
    return issued


def study(base_case: Mapping[str, Any] | str | os.PathLike | None, sweep: Mapping[str, Any] | Sequence,
          outputs: Sequence[str] = ("force_components",), executor: Executor | None = None, *,
          mode: str = "product", checkpoint: str | os.PathLike | None = None,
          progress: bool | Callable[[float], None] = False, points_per_task: int | None = None,
          blas_threads: int | None = 1, workers: int | None = None) -> Any:
    """A parameter study: the base case with dotted case keys swept, as a labelled `xarray.Dataset`.

    Parameters
    ----------
    base_case : mapping, path or None
        The base case: a case file's tables, its path, or None for the default case.
    sweep : mapping or sequence of (str, values)
        Dotted case key -> values, as ``[sweep]`` of a study file (`fourail.studies.spec`), e.g.
        ``{"motion.speed": [40, 80], "track.pad.stiffness": {"start": 1e8, "stop": 1e9, "num": 4, "scale": "log"}}``.
    outputs : sequence of str
        Output names (`fourail.studies.available_outputs`).
    executor : concurrent.futures.Executor, optional (runs the tasks; None: this process, one after the other)
    mode : {"product", "zip"}
        Every combination (one dimension per key) or paired arrays (one dimension ``point``).
    checkpoint : path-like, optional
        Resumable folder of finished tasks; points found there are not computed again.
    progress : bool or callable
        True: a progress bar of points on stderr; a callable receives the fraction done.
    points_per_task : int, optional
        Largest number of points per task (default: every point of one solver).
    blas_threads : int or None
        BLAS threads in each executor worker (threadpoolctl); None leaves them.
    workers : int, optional
        Workers of the executor, if known: quick groups are packed into tasks of about 0.1 s.

    Returns
    -------
    xarray.Dataset
        One dimension per swept key (coordinates with ``units``), the outputs' variables, ``status`` and
        ``error`` per point; the study and fourail version in ``attrs``.
    """
    folder = "."
    if base_case is None or isinstance(base_case, Mapping):
        table: dict[str, Any] = {} if base_case is None else {"base": dict(base_case)}
    else:
        table = {"case": Path(base_case).name}
        folder = str(Path(base_case).parent)
    sw = dict(sweep.items() if isinstance(sweep, Mapping) else sweep)
    table.update({"sweep": {**sw, "mode": mode}, "outputs": list(outputs)})
    spec = study_from_mapping(table, folder)
    return run_study(spec, executor, checkpoint=checkpoint, progress=progress,
                     points_per_task=points_per_task, blas_threads=blas_threads, workers=workers)
