"""Benchmark: cost of the completeness guard of the residue receptances in a single-wheel solve.

The guard (`fourail.receptance._completeness.complete_steps`, a stage of the
residue blocks' driver, and the `winding_many` that answers its first counts:
argument-principle count of the Floquet poles per group of zones, repair,
pole accuracy) runs in
every residue block here (``SolverSettings(guard="always")``). This prints, per damping kind and speed, the CPU time of
one single-wheel smooth-rail solve (K = 50, receptances included, a new
solver each time) and the CPU time spent in the guard within it (minimum over
the repeats; CPU time, so that other processes on the machine matter less).
Run with one BLAS thread:

    OPENBLAS_NUM_THREADS=1 python benchmarks/guard.py [--repeat 7] [--K 50]
"""

from __future__ import annotations

import argparse
import time
import warnings

import fourail
import fourail.receptance._completeness as completeness
import fourail.receptance._residues as residues
from fourail.errors import TruncationWarning


def measure(kind: str, speed: float, K: int, repeat: int) -> tuple[float, float]:
    """(solve CPU seconds, guard CPU seconds within it), minima over `repeat` solves."""
    spent = [0.0]
    steps, many = completeness.complete_steps, completeness.winding_many

    def timed_steps(*args):  # the generator's own work between its stages
        gen, value = steps(*args), None
        while True:
            c0 = time.process_time()
            try:
                request = gen.send(value)
            except StopIteration as stop:
                return stop.value
            finally:
                spent[0] += time.process_time() - c0
            value = yield request

    def timed_many(jobs):
        c0 = time.process_time()
        try:
            return many(jobs)
        finally:
            spent[0] += time.process_time() - c0

    residues.complete_steps, residues.winding_many = timed_steps, timed_many
    try:
        track = fourail.paper_track(damping=kind)
        best = (float("inf"), float("inf"))
        for _ in range(repeat):
            spent[0] = 0.0
            c0 = time.process_time()
            fourail.InteractionSolver(track, fourail.paper_wheel(), speed, K,
                                      settings=fourail.SolverSettings(guard="always")).solve()
            total = time.process_time() - c0
            if total < best[0]:
                best = (total, spent[0])
        return best
    finally:
        residues.complete_steps, residues.winding_many = steps, many


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=7)
    ap.add_argument("--K", type=int, default=50)
    args = ap.parse_args()
    # a smooth rail: the truncation warnings about its dynamic force (1e-4 % of the load) say nothing here
    warnings.simplefilter("ignore", TruncationWarning)
    fourail.InteractionSolver(fourail.paper_track(), fourail.paper_wheel(), 40.0, 5).solve()  # imports, caches
    for kind in ("hysteretic", "constant", "viscous", "causal"):
        for speed in (80.0, 40.0, 10.0, 1.0, 0.1):
            solve, guard = measure(kind, speed, args.K, args.repeat)
            print(f"{kind:10s} {speed:5.1f} m/s, K = {args.K}: solve {solve * 1e3:7.1f} ms CPU, "
                  f"guard {guard * 1e3:6.1f} ms = {100 * guard / solve:5.1f} %")


if __name__ == "__main__":
    main()
