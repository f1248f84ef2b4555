"""Interrupt and resume: finished points are kept, only the missing ones are computed, the end is identical."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from concurrent.futures import Executor, Future
from pathlib import Path

import numpy as np
import pytest

from fourail.studies import open_study, study_from_mapping
from fourail.studies.run import IncompleteStudy, run_study

from .conftest import BASE, OUTPUTS, SWEEP

xr = pytest.importorskip("xarray")
SRC = str(Path(__file__).resolve().parents[2] / "src")


class CountingExecutor(Executor):
    """Runs each task at once in this process and records the points it was given."""

    def __init__(self, fail_after: int | None = None):
        self.points: list[int] = []
        self.fail_after = fail_after

    def submit(self, fn, /, *args, **kwargs):
        fut: Future = Future()
        task = args[1]  # fourail.pool submits (func, task, blas_threads)
        if self.fail_after is not None and len(self.points) >= self.fail_after:
            fut.set_exception(RuntimeError("worker lost"))  # as a killed worker reports it
            return fut
        self.points.extend(task.points)
        fut.set_result(fn(*args, **kwargs))
        return fut


def _spec():
    return study_from_mapping({"base": BASE, "sweep": SWEEP, "outputs": OUTPUTS})


def test_interrupted_study_resumes_without_recomputing(serial_study, tmp_path):
    spec, ck = _spec(), tmp_path / "ck"

    def interrupt(fraction):
        if fraction >= 0.5:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        run_study(spec, None, checkpoint=ck, progress=interrupt)
    parts = sorted(ck.glob("part-*.npz"))
    assert len(parts) == 2  # two of the four (speed, pad) groups finished
    ex = CountingExecutor()
    resumed = run_study(spec, ex, checkpoint=ck)  # one BLAS thread, as in the serial run
    assert len(ex.points) == 6 and len(set(ex.points)) == 6  # only the missing half
    xr.testing.assert_identical(resumed.drop_attrs(), serial_study.drop_attrs())
    assert resumed.attrs == serial_study.attrs


def test_lost_worker_leaves_the_missing_points_to_the_next_run(serial_study, tmp_path):
    spec, ck = _spec(), tmp_path / "ck"
    with pytest.raises(IncompleteStudy, match="6 of 12 points were not computed"):
        run_study(spec, CountingExecutor(fail_after=6), checkpoint=ck,
                  points_per_task=3)  # one task per group
    ex = CountingExecutor()
    resumed = run_study(spec, ex, checkpoint=ck)  # one BLAS thread, as in the serial run
    assert len(ex.points) == 6
    xr.testing.assert_identical(resumed, serial_study)


def test_checkpoint_of_another_study_is_refused(tmp_path):
    from fourail.errors import InputError

    ck = tmp_path / "ck"
    small = study_from_mapping({"base": BASE, "sweep": {"roughness.seed": [1]}})
    run_study(small, None, checkpoint=ck)
    other = study_from_mapping({"base": BASE, "sweep": {"roughness.seed": [2]}})
    with pytest.raises(InputError, match="another study"):
        run_study(other, None, checkpoint=ck)


def _study_file(tmp_path: Path, seeds: int = 3, speeds: str = "[30.0, 60.0]") -> Path:
    text = f'''outputs = ["force_components", "force_bands"]
[base.solver]
harmonics = 20
[base.roughness]
type = "spectrum"
preset = "iso3095"
period_bays = 2
shortest_wavelength = 0.05
[sweep]
"motion.speed" = {speeds}
"track.pad.stiffness" = [2e8, 8e8]
"roughness.seed" = {{range = [1, {seeds}]}}
'''
    path = tmp_path / "study.toml"
    path.write_text(text, encoding="utf-8")
    return path


def _cli(*args: str, cwd: Path) -> subprocess.Popen:
    env = dict(os.environ, PYTHONPATH=SRC, MPLBACKEND="Agg")
    code = "import sys; from fourail.cli import main; sys.exit(main())"
    return subprocess.Popen([sys.executable, "-c", code, *args], cwd=cwd, env=env,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def _kill_after_first_part(tmp_path: Path, out: str, jobs: str, sig: int = signal.SIGKILL) -> None:
    proc = _cli("study", "study.toml", "--out", out, "--jobs", jobs, "--no-progress", "--points-per-task", "1",
                cwd=tmp_path)
    partial = tmp_path / f"{out}.partial"
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline and not list(partial.glob("part-*.npz")) and proc.poll() is None:
        time.sleep(0.02)
    assert proc.poll() is None, "the study ended before it could be interrupted"
    os.kill(proc.pid, sig)
    code = proc.wait()
    if sig == signal.SIGINT:  # Ctrl-C: a one-line message saying how to continue, exit status 130
        (line,) = [ln for ln in proc.stderr.read().splitlines() if ln.startswith("fourail: interrupted")]
        assert code == 130 and f"kept in {out}.partial" in line
        assert line.endswith(f"continue with: fourail study study.toml --out {out} --jobs {jobs} --no-progress "
                             "--points-per-task 1 --resume")
    assert not (tmp_path / out).exists()  # never a file that looks complete but is not


def _finish(tmp_path: Path, out: str, jobs: str):
    partial = tmp_path / f"{out}.partial"
    kept = len(list(partial.glob("part-*.npz")))
    assert 0 < kept
    refused = _cli("study", "study.toml", "--out", out, cwd=tmp_path)
    assert refused.wait() == 2 and "--resume" in refused.stderr.read()
    done = _cli("study", "study.toml", "--out", out, "--jobs", jobs, "--no-progress", "--resume",
                "--points-per-task", "1", cwd=tmp_path)
    assert done.wait() == 0, done.stderr.read()
    assert not partial.exists()
    return open_study(tmp_path / out), kept


@pytest.mark.parametrize("out, sig", [("s.zarr", signal.SIGINT), ("s.nc", signal.SIGKILL)])
def test_killed_command_resumes(tmp_path, out, sig):
    _study_file(tmp_path, seeds=8, speeds="[30.0]")
    _kill_after_first_part(tmp_path, out, "1", sig)
    resumed, kept = _finish(tmp_path, out, "1")
    # the uninterrupted command with the same split (one point per task) gives the same numbers bit for bit
    name = "full" + Path(out).suffix
    full = _cli("study", "study.toml", "--out", name, "--jobs", "1", "--no-progress", "--points-per-task", "1",
                cwd=tmp_path)
    assert full.wait() == 0
    full = open_study(tmp_path / name)
    assert full.attrs["command"].startswith(f"fourail study study.toml --out {name}")
    xr.testing.assert_identical(_without_command(resumed), _without_command(full))


def _without_command(ds):
    """The study without its ``command`` attribute (which names the output)."""
    return ds.assign_attrs(command="")


@pytest.mark.slow
def test_killed_command_resumes_full(tmp_path):
    _study_file(tmp_path, seeds=8)
    _kill_after_first_part(tmp_path, "s.zarr", "2")
    resumed, kept = _finish(tmp_path, "s.zarr", "2")
    assert int((resumed["status"] == 1).sum()) == 32
    proc = _cli("study", "study.toml", "--out", "full.zarr", "--jobs", "2", "--no-progress", "--points-per-task", "1",
                cwd=tmp_path)
    assert proc.wait() == 0
    full = open_study(tmp_path / "full.zarr")
    for name in ("force", "force_band_level"):
        x, y = resumed[name].values, full[name].values
        ok = ~np.isnan(x)
        assert np.array_equal(ok, ~np.isnan(y))
        assert np.max(np.abs(x[ok] - y[ok])) <= 1e-12 * np.max(np.abs(x[ok]))
