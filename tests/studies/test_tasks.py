"""Grouping points by solver, and packing quick groups into tasks."""

from __future__ import annotations

import numpy as np

from fourail.studies.outputs import study_shape
from fourail.studies.spec import study_from_mapping
from fourail.studies.tasks import groups_per_task, make_tasks, run_task

from .conftest import BASE, SWEEP


def test_points_sharing_track_and_speed_share_a_task():
    spec = study_from_mapping({"base": BASE, "sweep": SWEEP})
    cases = spec.cases()
    shape = study_shape(cases)
    tasks = make_tasks(cases, range(spec.size), spec.outputs, shape)
    assert [t.points for t in tasks] == [(0, 1, 2), (3, 4, 5), (6, 7, 8), (9, 10, 11)]  # the seeds vary fastest
    split = make_tasks(cases, range(spec.size), spec.outputs, shape, points_per_task=2)
    assert [len(t.points) for t in split] == [2, 1] * 4
    packed = make_tasks(cases, range(spec.size), spec.outputs, shape, groups_per_task=3)
    assert [len(t.points) for t in packed] == [9, 3]
    # a packed task (three solvers in turn) gives what the single-group tasks give
    one = {int(p): v for t in tasks for out in [run_task(t)] for p, v in zip(out["points"], out["values"]["force"])}
    out = run_task(packed[0])
    for p, v in zip(out["points"], out["values"]["force"]):
        np.testing.assert_allclose(v, one[int(p)], rtol=0, atol=1e-12 * np.nanmax(np.abs(v)))


def test_groups_per_task_reaches_the_target_time_and_keeps_workers_busy():
    spec = study_from_mapping({"base": BASE, "sweep": SWEEP})
    t = make_tasks(spec.cases(), range(3), spec.outputs, study_shape(spec.cases()))[0]
    assert groups_per_task(t, 0.03, 100, target=0.1) == 4
    assert groups_per_task(t, 0.5, 100, target=0.1) == 1
    assert groups_per_task(t, 0.001, 40, target=0.1, workers=4) == 5  # 8 tasks for 4 workers


def test_a_tasks_solvers_are_prepared_together_and_solve_as_alone(monkeypatch):
    """A packed task's solvers have their receptances evaluated together (`prepare_together`, one Newton
    iteration over every point's seeds): the forces as with each solver preparing its own, to 1e-12."""
    import fourail.studies.tasks as tasks

    spec = study_from_mapping({"base": BASE, "sweep": SWEEP})
    cases = spec.cases()
    packed = make_tasks(cases, range(spec.size), spec.outputs, study_shape(cases), groups_per_task=4)[0]
    solvers = tasks._prepared_solvers(packed)
    assert len(solvers) == 4 and all(s._cross_cache for s in solvers.values())
    together = run_task(packed)
    monkeypatch.setattr(tasks, "_prepared_solvers", lambda task: {})
    alone = run_task(packed)
    a, b = together["values"]["force"], alone["values"]["force"]
    np.testing.assert_allclose(a, b, rtol=0, atol=1e-12 * np.nanmax(np.abs(b)))
