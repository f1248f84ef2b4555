"""Benchmark: moving-load quasi-receptances of the paper's track.

Times, for both methods (Floquet-pole residues, the solver's default for
pad/sleeper/ballast supports, and the adaptive quadrature), the block the solver needs (``r_{m-k}(m Omega0)``, ``k, m = -50..50``)
and the full set ``r_mu`` for every order ``|mu| <= 100`` at the 101
frequencies ``m Omega0`` (``m = -50..50``), one speed, ``d = 0``, and prints
the accuracy against a tightly converged reference. Run:

    python benchmarks/receptances.py [--speed 40] [--repeat 3]
"""

from __future__ import annotations

import argparse
import statistics
import time

import numpy as np

import fourail
from fourail.settings import SolverSettings
from fourail.receptance.moving import quasi_receptance_block, receptance_block


def timed(fn, repeat):
    times, out = [], None
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times), out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--speed", type=float, default=40.0)
    ap.add_argument("--repeat", type=int, default=3)
    args = ap.parse_args()
    track = fourail.paper_track()
    cols = np.arange(-50, 51)
    rows_full = np.arange(-150, 151)
    print(f"paper track, {args.speed:g} m/s, d = 0")
    t_ref, ref = timed(lambda: receptance_block(track, args.speed, 0.0, rows_full, cols, rtol=1e-11,
                                                extra_segments=60)[0], 1)
    print(f"reference (rtol 1e-11, 60 extra segments): {t_ref:.2f} s")
    scale = np.max(np.abs(ref))
    for method in ("residues", "quadrature"):
        for label, rows in (("solver block 101 x 101 (|m-k| <= 100)", cols),
                            ("all |mu| <= 100 at 101 frequencies", rows_full)):
            t, E = timed(lambda: quasi_receptance_block(track, args.speed, 0.0, rows, cols, settings=SolverSettings(method=method))[0],
                         args.repeat)
            sub = ref[np.searchsorted(rows_full, rows)]
            err = np.max(np.abs(E - sub)) / scale
            print(f"[{method}] {label}: {t:.3f} s (median of {args.repeat}), max error {err:.1e} of max|r|, "
                  f"ratio to the 2 s budget {t / 2.0:.3f}")


if __name__ == "__main__":
    main()
