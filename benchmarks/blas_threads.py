"""Benchmark: a serial study (``--jobs 1``) on a busy machine, with and without ``OPENBLAS_NUM_THREADS=1``.

``fourail study`` runs every task under a limit of one BLAS thread (``--blas-threads``, threadpoolctl), in
this process as in every worker: the points are many small factorisations, which the BLAS library's own
threads slow down when another process keeps a core busy (a 12-point study took 47 s with the machine's
threads against 13 s with ``OPENBLAS_NUM_THREADS=1`` on a loaded 2-core machine). This script runs the
12-point study of the tests at the case-file defaults (2 speeds x 2 pad stiffnesses x 3 roughness seeds,
K = 50, a 0.02 m ISO 3095 profile over 4 bays) as ``fourail study --jobs 1`` in a subprocess:

1. with fourail's default (one BLAS thread), the thread variables removed from its environment;
2. with ``OPENBLAS_NUM_THREADS=1`` (and ``OMP_NUM_THREADS``, ``MKL_NUM_THREADS``) in its environment;
3. a control: ``--blas-threads 0`` without the variables (the BLAS library's own threads, as before the limit).

Meanwhile another process keeps one core busy. It prints the wall times and the ratio of 1 to 2 (target:
not above 1.05, i.e. the default is as fast as the environment variable), the CPU times of the study's
process (less disturbed by other work on a shared machine) and the ratio of 3 to 2 (what the limit saves
on this machine). Each figure is the median of ``--repeat`` runs, the variants taken in turn.

Run from the repository root: ``python benchmarks/blas_threads.py [--repeat 3]``.
"""

from __future__ import annotations

import argparse
import multiprocessing
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

SRC = str(Path(__file__).resolve().parents[1] / "src")
STUDY = """title = "12 points: 2 speeds x 2 pad stiffnesses x 3 seeds, K = 50"
outputs = ["force_components", "force_bands", "equivalent_roughness"]
[base.roughness]
type = "spectrum"
preset = "iso3095"
period_bays = 4
[sweep]
"motion.speed" = [30.0, 60.0]
"track.pad.stiffness" = [2e8, 8e8]
"roughness.seed" = {range = [1, 3]}
"""
THREAD_VARIABLES = ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS")


def busy() -> None:
    """Keep one core busy (pure Python) until terminated."""
    x = 0
    while True:
        x = (x * 31 + 7) % 1_000_003


def run_study(folder: Path, env_threads: str | None, options: list[str]) -> tuple[float, float]:
    """Wall and CPU time [s] of ``fourail study --jobs 1`` in a subprocess (thread variables set to `env_threads`)."""
    env = {k: v for k, v in os.environ.items() if k not in THREAD_VARIABLES}
    env.update(PYTHONPATH=SRC, MPLBACKEND="Agg")
    if env_threads is not None:
        env.update({v: env_threads for v in THREAD_VARIABLES})
    code = "import sys; from fourail.cli import main; sys.exit(main())"
    argv = [sys.executable, "-c", code, "study", "study.toml", "--jobs", "1", "--no-progress", *options]
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    done = subprocess.run(argv, cwd=folder, env=env, capture_output=True, text=True)
    seconds = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if done.returncode != 0:
        raise SystemExit(f"the study failed:\n{done.stderr}")
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return seconds, cpu


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=3, help="runs of each variant (their median is printed)")
    parser.add_argument("--no-control", action="store_true", help="skip the run with the library's own threads")
    args = parser.parse_args()
    variants = {"default (one BLAS thread)": (None, []), "OPENBLAS_NUM_THREADS=1": ("1", [])}
    if not args.no_control:
        variants["control: --blas-threads 0"] = (None, ["--blas-threads", "0"])
    print(f"cpus: {os.cpu_count()}, load average before: {os.getloadavg()[0]:.2f}")
    load = multiprocessing.get_context("spawn").Process(target=busy, daemon=True)
    load.start()
    walls: dict[str, list[float]] = {name: [] for name in variants}
    cpus: dict[str, list[float]] = {name: [] for name in variants}
    try:
        with tempfile.TemporaryDirectory() as tmp:
            folder = Path(tmp)
            (folder / "study.toml").write_text(STUDY, encoding="utf-8")
            for _ in range(args.repeat):
                for name, (env_threads, options) in variants.items():
                    t, cpu = run_study(folder, env_threads, options)
                    walls[name].append(t)
                    cpus[name].append(cpu)
                    print(f"  {name}: {t:.1f} s wall, {cpu:.1f} s CPU", flush=True)
    finally:
        load.terminate()
        load.join()
    times = {name: statistics.median(v) for name, v in walls.items()}
    cpus = {name: statistics.median(v) for name, v in cpus.items()}
    base = times["OPENBLAS_NUM_THREADS=1"]
    default = times["default (one BLAS thread)"]
    print(f"12-point study, --jobs 1, one core kept busy: default {default:.1f} s, "
          f"OPENBLAS_NUM_THREADS=1 {base:.1f} s, ratio {default / base:.2f} (target <= 1.05); CPU time "
          f"{cpus['default (one BLAS thread)']:.1f} s and {cpus['OPENBLAS_NUM_THREADS=1']:.1f} s, ratio "
          f"{cpus['default (one BLAS thread)'] / cpus['OPENBLAS_NUM_THREADS=1']:.2f}")
    if "control: --blas-threads 0" in times:
        own = times["control: --blas-threads 0"]
        print(f"control, the BLAS library's own threads (--blas-threads 0): {own:.1f} s "
              f"({cpus['control: --blas-threads 0']:.1f} s CPU), {own / base:.2f} x the wall time with one thread")
    print(f"load average after: {os.getloadavg()[0]:.2f}")


if __name__ == "__main__":
    main()
