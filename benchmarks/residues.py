"""Benchmark: receptance blocks by Floquet-pole residues against the quadrature.

For the single-wheel smooth-rail case (the block ``r_{m-k}(m Omega0)``,
``k, m = -K..K``, sigma = 0, d = 0) prints the wall and CPU time (medians)
of `residue_block` and of `receptance_block`, their ratio, and the error of
both against a tight quadrature reference (``rtol = 1e-11``, 60 extra
segments) relative to max|r|. Run with one BLAS thread:

    OPENBLAS_NUM_THREADS=1 python benchmarks/residues.py [--speed 40] [--K 50] [--repeat 7]
"""

from __future__ import annotations

import argparse
import statistics
import time

import numpy as np

import fourail
from fourail.receptance.moving import receptance_block, residue_block


def timed(fn, repeat):
    wall, cpu, out = [], [], None
    for _ in range(repeat):
        t0, c0 = time.perf_counter(), time.process_time()
        out = fn()
        wall.append(time.perf_counter() - t0)
        cpu.append(time.process_time() - c0)
    return statistics.median(wall), statistics.median(cpu), out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--speed", type=float, default=40.0)
    ap.add_argument("--K", type=int, default=50)
    ap.add_argument("--repeat", type=int, default=7)
    ap.add_argument("--damping", nargs="+", default=["hysteretic", "constant"])
    args = ap.parse_args()
    idx = np.arange(-args.K, args.K + 1)
    print(f"paper track, {args.speed:g} m/s, sigma = 0, d = 0, block {idx.size} x {idx.size}")
    for kind in args.damping:
        track = fourail.paper_track(damping=kind)
        t0 = time.perf_counter()
        ref = receptance_block(track, args.speed, 0.0, idx, rtol=1e-11, extra_segments=60)[0]
        t_ref = time.perf_counter() - t0
        scale = np.max(np.abs(ref))
        residue_block(track, args.speed, 0.0, idx)  # warm-up
        w_res, c_res, E_res = timed(lambda: residue_block(track, args.speed, 0.0, idx)[0], args.repeat)
        w_q, c_q, E_q = timed(lambda: receptance_block(track, args.speed, 0.0, idx)[0], max(1, args.repeat // 3))
        err_res = np.max(np.abs(E_res - ref)) / scale
        err_q = np.max(np.abs(E_q - ref)) / scale
        print(f"[{kind}] reference (rtol 1e-11, 60 extra segments): {t_ref:.2f} s")
        print(f"[{kind}] residue_block:    wall {1e3 * w_res:7.1f} ms  cpu {1e3 * c_res:7.1f} ms  "
              f"error {err_res:.1e} of max|r|")
        print(f"[{kind}] receptance_block: wall {1e3 * w_q:7.1f} ms  cpu {1e3 * c_q:7.1f} ms  "
              f"error {err_q:.1e} of max|r|")
        print(f"[{kind}] speed-up {w_q / w_res:.1f}x (wall), {c_q / c_res:.1f}x (cpu); "
              f"ratio to the 20 ms target {1e3 * w_res / 20.0:.2f}")


if __name__ == "__main__":
    main()
