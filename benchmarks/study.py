"""Benchmark of `fourail.study`: the machinery's per-point overhead and the speed-up of two local workers.

1. Overhead: a serial study against the direct library calls a user would
   write for the same points (one `InteractionSolver` per track and speed,
   one `solve` per roughness realisation, the force coefficients kept).
   Target: at most 10 % more time per point (wall time, and the process's
   CPU time, which other load on the machine disturbs less).
2. Scaling: a 64-point study (4 speeds x 4 pad stiffnesses x 4 roughness
   seeds: 16 tasks of 4 points) on a spawned process pool of one and of two
   workers (one BLAS thread each). Target on a 2-core machine: >= 1.6x.

Run from the repository root: ``python benchmarks/study.py [--repeat 3]``.
Each figure is the shortest of `--repeat` runs; the machine's load average is
printed with the figures, and the speed-up of a pure CPU loop on the same
pools as a control (the speed-up needs two idle cores).
"""

from __future__ import annotations

import os

for _v in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ[_v] = "1"

import argparse  # noqa: E402
import multiprocessing  # noqa: E402
import time  # noqa: E402
from concurrent.futures import ProcessPoolExecutor  # noqa: E402

import numpy as np  # noqa: E402

import fourail  # noqa: E402
from fourail.io.case import case_from_mapping  # noqa: E402

BASE = {"solver": {"harmonics": 50},
        "roughness": {"type": "spectrum", "preset": "iso3095", "period_bays": 4, "shortest_wavelength": 0.02}}


def sweep(n_speeds: int, n_pads: int, n_seeds: int) -> dict:
    """The benchmark's sweep: speeds 30-60 m/s, pad stiffness 2e8-8e8 N/m (log), seeds 1..n."""
    return {"motion.speed": {"start": 30.0, "stop": 60.0, "num": n_speeds},
            "track.pad.stiffness": {"start": 2e8, "stop": 8e8, "num": n_pads, "scale": "log"},
            "roughness.seed": {"range": [1, n_seeds]}}


def direct(n_speeds: int, n_pads: int, n_seeds: int) -> list:
    """The same points by direct library calls (no study machinery)."""
    out = []
    for c in np.linspace(30.0, 60.0, n_speeds):
        for kp in np.geomspace(2e8, 8e8, n_pads):
            solver = None
            for seed in range(1, n_seeds + 1):
                spec = {**BASE, "motion": {"speed": float(c)}, "track": {"pad": {"stiffness": float(kp)}},
                        "roughness": {**BASE["roughness"], "seed": seed}}
                case = case_from_mapping(spec)
                if solver is None:
                    solver = fourail.InteractionSolver(case.track, case.wheels, case.speed, case.harmonics)
                out.append(solver.solve(case.roughness).coefficients)
    return out


def burn(n: int) -> int:
    """Pure-Python CPU load: the control of what two processes get from this machine right now."""
    s = 0
    for i in range(n):
        s += i * i
    return s


def timed(fn, repeat: int, clock=time.perf_counter) -> float:
    """Shortest time of `repeat` runs [s] (the least disturbed by other load on the machine)."""
    times = []
    for _ in range(repeat):
        t = clock()
        fn()
        times.append(clock() - t)
    return min(times)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=5)
    args = parser.parse_args()
    print(f"load average before: {os.getloadavg()[0]:.2f} {os.getloadavg()[1]:.2f}, cpus: {os.cpu_count()}")
    shape = (2, 2, 4)
    direct(1, 1, 1)
    fourail.study(BASE, {"roughness.seed": [1]})  # imports xarray once (~1 s), not a per-point cost
    n = int(np.prod(shape))
    for name, clock in (("wall", time.perf_counter), ("cpu", time.process_time)):
        t_direct = timed(lambda: direct(*shape), args.repeat, clock)
        t_study = timed(lambda: fourail.study(BASE, sweep(*shape), ["force_components"]), args.repeat, clock)
        print(f"overhead ({name} time): {n} points, direct {t_direct / n * 1e3:.1f} ms/point, "
              f"study {t_study / n * 1e3:.1f} ms/point, overhead {100 * (t_study / t_direct - 1):+.1f} % "
              "(target <= +10 %)")
    ctx = multiprocessing.get_context("spawn")
    big = sweep(4, 4, 4)
    times, control = {}, {}
    for workers in (1, 2):
        with ProcessPoolExecutor(max_workers=workers, mp_context=ctx) as pool:
            list(pool.map(abs, range(2 * workers)))  # start the workers
            times[workers] = timed(lambda: fourail.study(BASE, big, ["force_components", "force_bands"],
                                                         executor=pool, workers=workers), args.repeat)
            control[workers] = timed(lambda: list(pool.map(burn, [2_000_000] * 8)), args.repeat)
    print(f"scaling: 64 points, 1 worker {times[1]:.2f} s, 2 workers {times[2]:.2f} s, "
          f"speed-up {times[1] / times[2]:.2f}x (target >= 1.6x); a CPU-bound control on the same pools: "
          f"{control[1] / control[2]:.2f}x")
    print(f"load average after: {os.getloadavg()[0]:.2f}")


if __name__ == "__main__":
    main()
