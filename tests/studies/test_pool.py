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


def _worker_threads(_task) -> dict:
    """BLAS threads of each library, and the thread variables, where the task runs."""
    import os

    import scipy.linalg  # noqa: F401  (both BLAS libraries of the wheels)

    from fourail.pool import THREAD_VARIABLES

    info = [p for p in threadpoolctl.threadpool_info() if p.get("user_api") == "blas"]
    return {"threads": sorted({p["num_threads"] for p in info}), "env": [os.environ.get(v) for v in THREAD_VARIABLES]}


def _limited_to(n: int) -> list[int]:
    """The BLAS threads a limit of `n` gives here (no more than the machine allows)."""
    with threadpoolctl.threadpool_limits(limits=n):
        return _worker_threads(None)["threads"]


@pytest.mark.parametrize("threads", [1, 2])
def test_pool_workers_get_the_blas_threads_asked_for(threads):
    """``--jobs N``: the spawned workers start with `blas_threads` in their environment and run under the limit."""
    from fourail.pool import local_pool

    seen: list[dict] = []
    with local_pool(2, 2, blas_threads=threads) as pool:
        assert pool is not None
        run_tasks(_worker_threads, [0, 1], pool, on_result=lambda i, r: seen.append(r), blas_threads=threads)
    assert [r["env"] for r in seen] == [[str(threads)] * 3] * 2
    assert all(r["threads"] == _limited_to(threads) for r in seen)


def _spy_threads(monkeypatch, module, name: str) -> list:
    """Replace the task function ``module.name`` by one that records the BLAS threads it runs with."""
    seen: list = []
    task = getattr(module, name)

    def spy(arg):
        seen.append(_worker_threads(None)["threads"])
        return task(arg)

    monkeypatch.setattr(module, name, spy)
    return seen


@pytest.mark.parametrize("option, expected", [([], 1), (["--blas-threads", "2"], 2), (["--blas-threads", "0"], None)])
def test_sweep_and_study_in_this_process_take_blas_threads_from_the_command_line(tmp_path, capsys, monkeypatch,
                                                                                  option, expected):
    """``--jobs 1``: every task runs here under ``--blas-threads`` (default 1; 0 leaves the library's own)."""
    pytest.importorskip("xarray")
    import fourail.solver.sweep
    import fourail.studies.run
    from fourail.cli import main

    want = _worker_threads(None)["threads"] if expected is None else _limited_to(expected)
    seen = _spy_threads(monkeypatch, fourail.solver.sweep, "_sweep_task")
    assert main(["sweep", "--speeds", "40,60", "--frequencies", "300", "--jobs", "1", "--no-progress", *option]) == 0
    assert seen == [want, want]
    seen = _spy_threads(monkeypatch, fourail.studies.run, "run_task")
    (tmp_path / "s.toml").write_text('outputs = ["force_bands"]\n[base.solver]\nharmonics = 6\n'
                                     '[sweep]\n"motion.speed" = [30.0, 40.0]\n')
    assert main(["study", str(tmp_path / "s.toml"), "--jobs", "1", "--no-progress", *option]) == 0
    assert seen and all(s == want for s in seen)
    capsys.readouterr()


def test_blas_threads_option_is_checked(capsys):
    from fourail.cli import main

    assert main(["sweep", "--blas-threads", "-1", "--no-progress"]) == 2
    assert "--blas-threads must be an integer >= 0" in capsys.readouterr().err
