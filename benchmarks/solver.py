"""Benchmark: Fourier-series solves of the paper's cases.

Prints median wall times of: one wheel on a smooth rail (K = 50, receptances
included), the four-wheel locomotive, and a new roughness at the same speed
re-using the factorisations (single solves, with and without the truncation
check filled into the result, and many right-hand sides at once).
Run:

    python benchmarks/solver.py [--repeat 3]
"""

from __future__ import annotations

from _timing import median_time

import argparse

import numpy as np

import fourail
from fourail.roughness.periodic import Harmonic
from fourail.solver.interaction import InteractionSolver


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--repeat", type=int, default=3)
    args = ap.parse_args()
    track = fourail.paper_track()
    wheel = fourail.paper_wheel()
    t1 = median_time(lambda: InteractionSolver(track, [wheel], 40.0, 50).solve(), args.repeat, warm_up=False)[0]
    print(f"single wheel, smooth rail, K = 50, 40 m/s: {t1:.4f} s   (target 0.02 s: ratio {t1 / 0.02:.2f})")
    pos = fourail.components.presets.load_preset("paper")["locomotive"]["positions"]
    t4 = median_time(lambda: InteractionSolver(track, [fourail.paper_wheel(a) for a in pos], 40.0, 50).solve(),
                     args.repeat, warm_up=False)[0]
    print(f"four wheels, smooth rail, K = 50, 40 m/s:  {t4:.4f} s   (target 0.06 s: ratio {t4 / 0.06:.2f})")
    s = InteractionSolver(track, [wheel], 40.0, 50)
    s.solve()
    h = Harmonic(amplitude=1e-5, wavelength=0.6 / 7)
    n = 200
    tr = median_time(lambda: [s.solve(h) for _ in range(n)], args.repeat, warm_up=False)[0] / n
    print(f"new roughness, same speed (factorisations reused): {1e3 * tr:.3f} ms per solve "
          f"(one solve() call at a time, truncation check included)")
    tq = median_time(lambda: [s.solve(h, check_truncation=False) for _ in range(n)], args.repeat, warm_up=False)[0] / n
    print(f"  the same without the truncation check (check_truncation=False): {1e3 * tq:.3f} ms per solve")
    Z = np.zeros((1000, 1, 101), dtype=complex)
    rng = np.random.default_rng(1)
    Z[:, 0, 51:] = (rng.standard_normal((1000, 50)) + 1j * rng.standard_normal((1000, 50))) * 1e-6
    Z[:, 0, :50] = np.conj(Z[:, 0, 51:][:, ::-1])
    tm = median_time(lambda: s.solve_many(Z), args.repeat, warm_up=False)[0]
    print(f"1000 roughness inputs at once (solve_many): {tm:.3f} s = {1000 / tm:.0f} solves per second")


if __name__ == "__main__":
    main()
