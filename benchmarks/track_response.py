"""Benchmark: EN 15461 decay rates of a track, and a pass-by at two points and one sleeper.

Targets of issue 14: decay rates (29 positions x all bands 50 Hz - 5 kHz) in
<= 1 s; a pass-by at two rail points and one sleeper for the four-wheel
locomotive in <= 1 s beyond its interaction solve. Median of several runs,
one BLAS thread. Run from the repository root:

    python benchmarks/track_response.py [--repeat 3] [--harmonics 10,30,50]
"""

from __future__ import annotations

from _timing import median_time, one_blas_thread  # noqa: E402

one_blas_thread()

import argparse  # noqa: E402

import fourail  # noqa: E402
from fourail.track_response import passby, track_decay_rates  # noqa: E402


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--harmonics", default="10,30,50")
    args = ap.parse_args()
    track = fourail.paper_track()
    t, rates = median_time(lambda: track_decay_rates(track), args.repeat)
    print(f"decay rates ({len(rates.nominal_hz)} bands x {len(rates.positions_m)} positions x "
          f"{rates.frequencies_per_band} frequencies): {t:.3f} s (target 1 s, ratio {t:.2f})")
    vtrack = fourail.paper_track("viscous")
    loco = fourail.paper_locomotive()
    for K in (int(k) for k in args.harmonics.split(",")):
        res = fourail.InteractionSolver(vtrack, loco, speed=40.0, harmonics=K).solve()
        t, pb = median_time(lambda: passby(vtrack, res, [0.0, 0.3], [0]), args.repeat)
        print(f"pass-by, locomotive, 40 m/s, K = {K}, 2 points + 1 sleeper, {pb.time_s.size} samples: "
              f"{t:.2f} s beyond the solve (target 1 s, ratio {t:.2f})")


if __name__ == "__main__":
    main()
