"""Benchmark: pole continuation along chains of neighbouring problems, isolated vs continued.

Two 31-point chains of the paper's track, smooth rail, K = 50, one BLAS
thread (threadpoolctl):

* speed: 20-80 m/s (2 m/s apart);
* pad stiffness: 1e8-1e9 N/m, log-spaced, at 40 m/s;

each for one wheel and for the four-wheel locomotive. At every point the
isolated solve (a new `InteractionSolver`, seeded pole search) and the
continued one (a new solver given the ``poles`` of the previous continued
solver) are timed one after the other, so that both see the same load of the
shared machine. Printed per chain: the median and total wall time per point
of each, their ratios (target <= 0.35), the largest block difference
(cross receptances of block sigma = 0, relative to their max|r|; target
1e-9), the largest force difference (relative to the largest dynamic
component; target 1e-8) and the continuation's counters (blocks continued,
poles added by the guard's repair, blocks searched again from the seeds).
Run from the repository root:

    python benchmarks/continuation.py [--points 31] [--repeat 1]
"""

from __future__ import annotations

import argparse
import dataclasses
import statistics
import time

import numpy as np

import fourail
from fourail.components.presets import load_preset
from fourail.solver.interaction import InteractionSolver

K = 50


def _solve(track, wheels, speed, poles=None):
    t0 = time.perf_counter()
    s = InteractionSolver(track, wheels, speed, K, poles=poles)
    P = s.force_coefficients(None)[1]
    return time.perf_counter() - t0, s, P


def _dynamic_scale(P: np.ndarray) -> float:
    dyn = np.abs(P).copy()
    dyn[0, :, K] = 0.0  # the static load
    return float(np.max(dyn))


def chain(points: list, wheels: list, repeat: int) -> dict:
    """Isolated and continued solves along `points` ((track, speed) pairs)."""
    t_iso, t_con, e_block, e_force = [], [], [], []
    prev = None
    stats = {"continued": 0, "repaired": 0, "reseeded": 0}
    for track, speed in points:
        ti, si, Pi = min((_solve(track, wheels, speed) for _ in range(repeat)), key=lambda r: r[0])
        poles = None if prev is None else prev.poles
        tc, sc, Pc = min((_solve(track, wheels, speed, poles) for _ in range(repeat)), key=lambda r: r[0])
        if poles is not None:
            for k, v in poles.stats.items():
                stats[k] += v // repeat
        prev = sc
        Ci, Cc = si.cross_receptances(0.0), sc.cross_receptances(0.0)
        e_block.append(float(np.max(np.abs(Ci - Cc)) / np.max(np.abs(Ci))))
        e_force.append(float(np.max(np.abs(Pi - Pc)) / _dynamic_scale(Pi)))
        t_iso.append(ti)
        t_con.append(tc)
    # the first point of a chain has nothing to continue from: its cost is the isolated one
    return {"iso_median": statistics.median(t_iso[1:]), "con_median": statistics.median(t_con[1:]),
            "iso_total": sum(t_iso), "con_total": sum(t_con),
            "ratio_median": statistics.median(np.array(t_con[1:]) / np.array(t_iso[1:])),
            "block": max(e_block), "force": max(e_force), "stats": stats}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--points", type=int, default=31)
    ap.add_argument("--repeat", type=int, default=1, help="solves per point and method (the fastest kept)")
    ap.add_argument("--only", choices=["speed", "pad"], default=None)
    args = ap.parse_args()
    from threadpoolctl import threadpool_limits

    track = fourail.paper_track()
    one = [fourail.paper_wheel()]
    loco = [fourail.paper_wheel(a) for a in load_preset("paper")["locomotive"]["positions"]]
    speeds = np.linspace(20.0, 80.0, args.points)
    pads = np.geomspace(1e8, 1e9, args.points)

    def with_pad(k):
        sup = track.support
        return dataclasses.replace(track, support=dataclasses.replace(sup, pad=dataclasses.replace(sup.pad,
                                                                                                   stiffness=k)))

    chains = {"speed 20-80 m/s": [(track, float(c)) for c in speeds],
              "pad 1e8-1e9 N/m, 40 m/s": [(with_pad(float(k)), 40.0) for k in pads]}
    if args.only == "speed":
        chains.pop("pad 1e8-1e9 N/m, 40 m/s")
    elif args.only == "pad":
        chains.pop("speed 20-80 m/s")
    with threadpool_limits(limits=1):
        _solve(track, one, 40.0)  # imports, caches
        for name, pts in chains.items():
            for label, wheels in (("one wheel", one), ("locomotive", loco)):
                r = chain(pts, wheels, args.repeat)
                print(f"{name:24s} {label:10s}: isolated {r['iso_median'] * 1e3:6.1f} ms, continued "
                      f"{r['con_median'] * 1e3:6.1f} ms per point (median ratio {r['ratio_median']:.2f}, "
                      f"totals {r['iso_total']:.2f} s / {r['con_total']:.2f} s = "
                      f"{r['con_total'] / r['iso_total']:.2f}); block {r['block']:.1e}, force {r['force']:.1e}; "
                      f"{r['stats']}", flush=True)


if __name__ == "__main__":
    main()
