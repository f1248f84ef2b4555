"""Benchmark: how the cost of a solve grows with the truncation K, the wheels M and the period N.

Paper track, 40 m/s, one process, one BLAS thread, receptances included
(medians of several runs). Prints the times and the local exponents
``d log t / d log x`` between neighbouring points, and the exponent of a
least-squares fit over the upper half of the range. Run:

    python benchmarks/scaling.py [--repeat 5]
"""

from __future__ import annotations

from _timing import median_time, one_blas_thread  # noqa: E402

one_blas_thread()

import argparse  # noqa: E402

import numpy as np  # noqa: E402

import fourail  # noqa: E402
from fourail.solver.interaction import InteractionSolver  # noqa: E402


def series(name: str, xs, fn, repeat: int) -> None:
    ts = [median_time(lambda x=x: fn(x), repeat)[0] for x in xs]
    print(f"\n{name}")
    for i, (x, t) in enumerate(zip(xs, ts)):
        local = "" if i == 0 else f"   local exponent {np.log(t / ts[i - 1]) / np.log(x / xs[i - 1]):5.2f}"
        print(f"  {x:5d}: {1e3 * t:9.2f} ms{local}")
    h = len(xs) // 2
    p = np.polyfit(np.log(xs[h - 1:]), np.log(ts[h - 1:]), 1)[0]
    print(f"  fitted exponent over {xs[h - 1]}..{xs[-1]}: {p:.2f}")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--repeat", type=int, default=5)
    args = ap.parse_args()
    track = fourail.paper_track()

    series("K (one wheel, smooth rail, block sigma = 0)", [12, 25, 50, 100, 200],
           lambda K: InteractionSolver(track, [fourail.paper_wheel()], 40.0, K).solve(), args.repeat)

    def wheels(M: int):
        return [fourail.paper_wheel(-2.5 * j) for j in range(M)]

    series("M (wheels 2.5 m apart, K = 50, smooth rail)", [1, 2, 4, 8],
           lambda M: InteractionSolver(track, wheels(M), 40.0, 50).solve(), max(2, args.repeat // 2))

    series("N (blocks sigma = n/N, n < N, of a period of N bays; one wheel, K = 50)", [1, 2, 4, 8, 16],
           lambda N: InteractionSolver(track, [fourail.paper_wheel()], 40.0, 50).prepare(np.arange(N) / N),
           max(2, args.repeat // 2))


if __name__ == "__main__":
    main()
