"""Benchmark: Fourier-series solver against the time-domain model on the same case.

Runs the default case (one paper wheel, smooth rail) with viscous damping by
both methods, checks that they agree on the first 8 harmonics (matched
accuracy: the time-domain settings are the defaults, which reach ~1e-3 on
them), and prints both wall times and their ratio. Run:

    python benchmarks/crosscheck.py [--speed 40] [--harmonics 50]
"""

from __future__ import annotations

import argparse

from fourail.cli.crosscheck import crosscheck
from fourail.config import load_case


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--speed", type=float, default=40.0)
    ap.add_argument("--harmonics", type=int, default=50)
    args = ap.parse_args()
    from dataclasses import replace

    case = replace(load_case(None, speed=args.speed), harmonics=args.harmonics)
    out = crosscheck(case)
    comps = out["wheels"][0]["components"][:8]
    worst = max(c["relative_difference"] for c in comps)
    t_fs, t_td = out["timing_s"]["fourier"], out["timing_s"]["timedomain"]
    print(f"one wheel, smooth rail, {args.speed:g} m/s, viscous damping, K = {args.harmonics}")
    print(f"largest relative difference on the first 8 harmonics: {worst:.2e}")
    print(f"Fourier series (receptances included): {t_fs:.3f} s")
    print(f"time-domain model:                     {t_td:.3f} s")
    print(f"ratio time domain / Fourier series:    {t_td / t_fs:.1f}")


if __name__ == "__main__":
    main()
