"""Benchmark: study points in batches, the per-point cost against isolated solves.

Chains of 16 neighbouring points, K = 50, one BLAS thread: speeds 20-80 m/s
and pad stiffnesses 1e8-1e9 N/m (40 m/s), one wheel and the paper
locomotive (six wheels), the default case otherwise. Each point solved on its
own (`InteractionSolver(...).solve()`), and the 16 with their receptances
prepared together (`fourail.solver.interaction.prepare_together`, as a study
task and a serial `sweep_speeds` do), in turn three times after one of each
not timed: CPU time per point (user and sys: the page faults of fresh large arrays
are sys time, reported apart), and the largest difference of the forces
relative to the largest dynamic component. Target of the issue: <= 0.6 of an
isolated solve. Run from the repository root:

    python benchmarks/batched_points.py
"""

from __future__ import annotations

from _timing import one_blas_thread  # noqa: E402

one_blas_thread()

import resource  # noqa: E402
import warnings  # noqa: E402

import numpy as np  # noqa: E402

from fourail.io.case import case_from_mapping  # noqa: E402
from fourail.solver.interaction import InteractionSolver, prepare_together  # noqa: E402

LOCO = [{"position": p} for p in (0.0, -2.0, -4.0, -11.0, -13.0, -15.0)]


def chain(key: str, wheels) -> list:
    """The 16 cases of a chain."""
    out = []
    for v in (np.linspace(20.0, 80.0, 16) if key == "speed" else np.geomspace(1e8, 1e9, 16)):
        spec = {"solver": {"harmonics": 50}, "motion": {"speed": float(v) if key == "speed" else 40.0}}
        if key == "pad":
            spec["track"] = {"pad": {"stiffness": float(v)}}
        if wheels:
            spec["wheels"] = wheels
        out.append(case_from_mapping(spec))
    return out


def main() -> None:
    warnings.simplefilter("ignore")
    for wheels, label in ((None, "one wheel"), (LOCO, "locomotive")):
        for key in ("speed", "pad"):
            cases = chain(key, wheels)

            def alone():
                return [InteractionSolver(c.track, c.wheels, c.speed, settings=c.solver).solve(c.roughness)
                        for c in cases]

            def together():
                solvers = [InteractionSolver(c.track, c.wheels, c.speed, settings=c.solver) for c in cases]
                prepare_together(solvers, [s.excited_blocks(c.roughness) for s, c in zip(solvers, cases)])
                return [s.solve(c.roughness) for s, c in zip(solvers, cases)]

            alone(), together()
            ta, tb, ratios, sys_a, sys_b = [], [], [], [], []
            for _ in range(3):
                (a, ua, sa, fa), (b, ub, sb, fb) = _used(alone), _used(together)
                ta.append(ua + sa)
                tb.append(ub + sb)
                ratios.append((ub + sb) / (ua + sa))
                sys_a.append((sa, fa))
                sys_b.append((sb, fb))
            diff = 0.0
            for x, y in zip(a, b):
                dyn = x.coefficients.copy()
                dyn[0, :, x.harmonics] = 0.0
                diff = max(diff, float(np.max(np.abs(x.coefficients - y.coefficients)) / np.max(np.abs(dyn))))
            r = float(np.median(ratios))
            print(f"{label:10s} {key:5s} chain: isolated {np.median(ta) / 16 * 1e3:6.2f} ms/point, batch of 16 "
                  f"{np.median(tb) / 16 * 1e3:6.2f} ms/point, ratio {r:.3f} (target 0.6: "
                  f"{'met' if r <= 0.6 else 'NOT met'}); forces within {diff:.1e} of the largest dynamic one; "
                  f"of it sys (page faults) {np.median([s for s, _ in sys_a]) / 16 * 1e3:.2f} / "
                  f"{np.median([s for s, _ in sys_b]) / 16 * 1e3:.2f} ms a point, faults "
                  f"{int(np.median([f for _, f in sys_a]))} / {int(np.median([f for _, f in sys_b]))}",
                  flush=True)


def _used(run):
    """``(result, user s, sys s, minor page faults)`` of `run()` in this process (`resource.getrusage`: page
    faults of memory the allocator maps afresh are sys time; with freed memory kept, as here, there are few)."""
    r0 = resource.getrusage(resource.RUSAGE_SELF)
    out = run()
    r1 = resource.getrusage(resource.RUSAGE_SELF)
    return out, r1.ru_utime - r0.ru_utime, r1.ru_stime - r0.ru_stime, r1.ru_minflt - r0.ru_minflt


if __name__ == "__main__":
    main()
