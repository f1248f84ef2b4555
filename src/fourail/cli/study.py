"""``fourail study``: a parameter study from a study file, on a local process pool or a Dask cluster."""

from __future__ import annotations

import argparse
import os
import shutil
from contextlib import contextmanager
from pathlib import Path
from typing import Any, Iterator

from ..pool import blas_limit, check_jobs
from .common import Interrupted, add_blas_threads_option, blas_threads, printed_warnings, progress, warn

EPILOG = """examples:
  fourail study study.toml                          summary on stdout (local pool, one worker per CPU)
  fourail study study.toml --out study.nc           netCDF (h5netcdf); study.zarr for zarr
  fourail study study.toml --out study.zarr --resume      continue an interrupted run
  fourail study study.toml --scheduler tcp://10.0.0.5:8786 --out study.zarr
  fourail study study.toml --scheduler-file ~/scheduler.json --out study.nc

study.toml:
  case = "case.toml"                 # or a [base] table with the tables of a case file
  outputs = ["force_components", "force_bands", "equivalent_roughness"]
  [sweep]
  "motion.speed" = [20, 40, 60, 80]
  "track.pad.stiffness" = {start = 1e8, stop = 1e9, num = 10, scale = "log"}
  "roughness.seed" = {range = [1, 100]}
  "wheels" = ["single", "locomotive"]
  # mode = "zip"                     # pair arrays of equal length instead of every combination

Finished points are kept in OUT.partial/ until the file is complete; after an
interruption (Ctrl-C, a lost worker) the same command with --resume computes
only the rest. The file's attributes carry the fourail version, the command,
the resolved case of the first point and every warning printed.

Each task runs with one BLAS thread (--blas-threads), in this process (--jobs 1)
as in every worker: the points are many small factorisations, which more
threads slow down on a busy machine.
"""


def add_parser(sub: argparse._SubParsersAction) -> argparse.ArgumentParser:
    """Register ``study`` on the ``fourail`` sub-command parser."""
    p = sub.add_parser(
        "study",
        help="parameter study: any case key swept, results as netCDF/zarr (local pool or Dask)",
        description=("Run a base case over swept case keys (full factorial or zipped) and write one labelled "
                     "dataset (xarray; netCDF or zarr) with a dimension per swept key."),
        epilog=EPILOG,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.add_argument("study", help="TOML study file")
    p.add_argument("--jobs", type=int, default=0,
                   help="local worker processes, >= 0 (default 0: one per CPU; 1: in this process)")
    where = p.add_mutually_exclusive_group()
    where.add_argument("--scheduler", metavar="ADDR", help="Dask scheduler address, e.g. tcp://host:8786")
    where.add_argument("--scheduler-file", metavar="F", help="Dask scheduler file (dask-jobqueue, dask-mpi, ...)")
    p.add_argument("--connect-timeout", type=float, default=10.0,
                   help="seconds to wait for the Dask scheduler (default 10)")
    p.add_argument("--out", metavar="DIR|FILE",
                   help="a folder (made if needed) for study.nc, or one file by its suffix: FILE.nc (netCDF) "
                        "FILE.zarr")
    p.add_argument("--resume", action="store_true", help="continue the interrupted run of --out")
    p.add_argument("--points-per-task", type=int, help="largest number of points per task (default: a whole group)")
    add_blas_threads_option(p)
    p.add_argument("--no-progress", action="store_true", help="no progress bar on stderr")
    p.set_defaults(func=main)
    return p


@contextmanager
def _executor(args: argparse.Namespace, points: int) -> Iterator[Any]:
    """The executor of the options: Dask, a spawned local pool, or None (this process)."""
    from ..errors import InputError

    if args.scheduler or args.scheduler_file:
        if not (0 < args.connect_timeout <= 600):
            raise InputError(f"--connect-timeout must be in (0, 600] s, got {args.connect_timeout:g}")
        try:
            from distributed import Client
        except ImportError:
            raise InputError("--scheduler needs dask.distributed: pip install 'fourail[study]'") from None
        target = args.scheduler or args.scheduler_file
        if args.scheduler_file and not Path(args.scheduler_file).is_file():
            raise InputError(f"--scheduler-file {args.scheduler_file}: file not found")
        try:
            # the user's distributed configuration (TLS security included) applies unchanged
            if args.scheduler:
                client = Client(args.scheduler, timeout=args.connect_timeout)
            else:
                client = Client(scheduler_file=args.scheduler_file, timeout=args.connect_timeout)
        except (OSError, TimeoutError, ValueError) as exc:
            message = " ".join(str(exc).split()) or type(exc).__name__
            raise InputError(f"cannot reach the Dask scheduler {target} within {args.connect_timeout:g} s "
                             f"({message[:200]})") from None
        try:
            yield client.get_executor(), len(client.scheduler_info().get("workers", {})) or None
        finally:
            client.close()
        return
    from ..pool import local_pool

    jobs = min(args.jobs if args.jobs > 0 else (os.cpu_count() or 1), points)
    with local_pool(jobs, points, blas_threads=blas_threads(args)) as pool:
        yield pool, (jobs if pool is not None else None)


def _out_file(out: str | None) -> Path | None:
    """The study file of ``--out``: FILE.nc / FILE.zarr as given; a folder (as for every command) gets study.nc.

    Nothing is made here: the folder is made only once the study is checked and about to run.
    """
    from ..errors import InputError
    from ..outputs import names_a_file

    if not out:
        return None
    path = Path(out)
    if path.suffix.lower() == ".zarr" or names_a_file(path):
        return path  # study_format refuses the suffixes a study does not write
    if path.exists() and not path.is_dir():
        raise InputError(f"--out {path} exists and is not a folder")
    return path / "study.nc"


def _continue_hint(args: argparse.Namespace, checkpoint: Path | None) -> str:
    """What an interrupted study kept and the command that continues it."""
    if checkpoint is None:
        return ("no point was kept (a study without --out has no checkpoint); run it with --out FILE.nc (or "
                "FILE.zarr), which --resume continues after an interruption")
    line = getattr(args, "command_line", None) or f"fourail study {args.study} --out {args.out}"
    again = line if args.resume else f"{line} --resume"
    return f"the finished points are kept in {checkpoint}; continue with: {again}"


def main(args: argparse.Namespace) -> int:
    """Run ``fourail study`` (exit status 0)."""
    from ..errors import InputError
    from ..progress import progress_callback
    from ..resources import format_bytes
    from ..studies.dataset import study_format, write_study
    from ..studies.run import check_study, run_study
    from ..studies.spec import load_study

    spec = load_study(args.study)
    out = _out_file(args.out)
    checkpoint = None
    if out is not None:
        study_format(out)
        checkpoint = out.with_name(out.name + ".partial")
        if checkpoint.exists() and not args.resume:
            raise InputError(f"an interrupted run of {out} exists ({checkpoint}): use --resume, or delete it")
    elif args.resume:
        raise InputError("--resume needs --out (the interrupted run's file)")
    if args.points_per_task is not None and args.points_per_task < 1:
        raise InputError(f"--points-per-task must be >= 1, got {args.points_per_task}")
    check_jobs("--jobs", args.jobs)
    threads = blas_threads(args)
    with blas_limit(threads):  # the checks of the points too: small factorisations like the points
        try:
            memory = check_study(spec)  # the whole study, before its points are built
            many = spec.size >= 10_000 and not args.no_progress
            report, close = progress_callback(many, "checking the points", spec.size, "point")
            try:
                cases = spec.cases(progress=report)  # every bad key or value before any connection or work
            finally:
                close()
        except InputError as exc:
            raise InputError(f"{args.study}: {exc}") from None
        try:
            with _executor(args, spec.size) as (executor, workers):
                progress(f"fourail study: {spec.size} points, outputs {', '.join(spec.outputs)}, about "
                         f"{format_bytes(memory)} of memory")
                if out is not None:  # checked and connected: the run starts
                    try:
                        out.parent.mkdir(parents=True, exist_ok=True)
                    except OSError as exc:
                        raise InputError(f"--out {args.out}: cannot make the folder {out.parent} "
                                         f"({exc.strerror or exc})") from None
                ds = run_study(spec, executor, checkpoint=checkpoint, progress=not args.no_progress,
                               points_per_task=args.points_per_task, cases=cases, workers=workers,
                               blas_threads=threads)
        except KeyboardInterrupt:
            raise Interrupted(_continue_hint(args, checkpoint)) from None
    failed = int((ds["status"].values < 0).sum())
    if failed:
        first = next(e for e in ds["error"].values.ravel() if e)
        warn(f"{failed} of {spec.size} points failed (see the error variable); first: {first}")
    if out is not None:
        write_study(ds, out, command=getattr(args, "command_line", None), warnings=printed_warnings(args))
        shutil.rmtree(checkpoint, ignore_errors=True)
        progress(f"wrote {out}")
    else:
        print(ds)
    return 0
