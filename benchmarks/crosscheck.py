"""Benchmark: Fourier-series solver against the time-domain model on the same case.

Runs the default case (one paper wheel, smooth rail) with viscous damping by
both methods through `fourail.cross_check`, checks that they agree on the
first 8 harmonics, and prints both wall times and their ratio. The Fourier
side is timed warm (median of 7 solves, receptances included; the first,
cold call also pays for imports and caches); `benchmarks/run.py` reports the
same ratio at matched accuracy against the converged solution. Run:

    python benchmarks/crosscheck.py [--speed 40] [--harmonics 50]
"""

from __future__ import annotations

import argparse
import statistics
import time

from fourail import cross_check
from fourail.io.case import load_case
from fourail.solver.interaction import InteractionSolver


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--speed", type=float, default=40.0)
    ap.add_argument("--harmonics", type=int, default=50)
    args = ap.parse_args()
    case = load_case(None, speed=args.speed, harmonics=args.harmonics)
    result = cross_check(case)
    comps = result.components(0)[:8]
    worst = max(c["relative_difference"] for c in comps)
    t_cold, t_td = result.seconds_fourier, result.seconds_timedomain
    track = case.track.with_damping("viscous")
    ts = []
    for _ in range(7):
        t0 = time.perf_counter()
        InteractionSolver(track, case.wheels, case.speed, case.harmonics).solve(case.roughness)
        ts.append(time.perf_counter() - t0)
    t_fs = statistics.median(ts)
    print(f"one wheel, smooth rail, {args.speed:g} m/s, viscous damping, K = {args.harmonics}")
    print(f"largest relative difference on the first 8 harmonics: {worst:.2e}")
    print(f"Fourier series (receptances included): {t_fs:.4f} s (first, cold call: {t_cold:.3f} s)")
    print(f"time-domain model:                     {t_td:.3f} s")
    print(f"ratio time domain / Fourier series:    {t_td / t_fs:.1f}")


if __name__ == "__main__":
    main()
