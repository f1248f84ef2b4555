"""Benchmark: pass-by on a rough rail, the cost beyond the interaction solve.

Cases: a four-axle vehicle (two 2.5 m bogies, 12.5 m apart) at 33 m/s on the
ISO 3095 limit roughness (N = 20, K = 60, seed 1), two rail points and one
sleeper, on a soft-pad track (150 MN/m pads, 0.65 m spacing, 80 MN/m
ballast) and on the paper track; a bogie at 70 m/s on the paper track. For
each: the solve, the (hysteretic) pass-by beyond it, the pass-by with the
default (causal) law in all, and the same hysteretic pass-by with the
real-axis interval of the hysteretic receptances evaluated at every offset
(the way before the coarse offset grid), their ratio. One BLAS thread; wall
time, one run each (they are long). Run from the repository root:

    python benchmarks/passby_roughness.py [--direct]
"""

from __future__ import annotations

from _timing import one_blas_thread  # noqa: E402

one_blas_thread()

import argparse  # noqa: E402
import tempfile  # noqa: E402
import time  # noqa: E402
import warnings  # noqa: E402
from pathlib import Path  # noqa: E402

import fourail  # noqa: E402
import fourail.receptance._contour as contour  # noqa: E402
import fourail.receptance._residue_sums as sums  # noqa: E402

SOFT = """[track]
sleeper_spacing = 0.65
[track.pad]
stiffness = 150e6
loss_factor = 0.25
[track.ballast]
stiffness = 80e6
loss_factor = 1.0
"""
VEHICLE = "".join(f"[[wheels]]\nposition = {p}\n" for p in (0.0, -2.5, -12.5, -15.0))
BOGIE = "".join(f"[[wheels]]\nposition = {p}\n" for p in (0.0, -2.5))
ROUGH = '[roughness]\ntype = "spectrum"\npreset = "iso3095"\nperiod_bays = 20\nseed = 1\n[solver]\nharmonics = 60\n'
CASES = {
    "four axles, soft pads, 33 m/s": SOFT + "[motion]\nspeed = 33.0\n" + VEHICLE + ROUGH,
    "four axles, paper track, 33 m/s": "[motion]\nspeed = 33.0\n" + VEHICLE + ROUGH,
    "bogie, paper track, 70 m/s": "[motion]\nspeed = 70.0\n" + BOGIE + ROUGH,
}


def timed(case, damping: str = "hysteretic") -> tuple[float, float]:
    """(solve seconds, pass-by seconds beyond the solve) with the `damping` law."""
    case = case if damping == "hysteretic" else fourail.load_case(overrides={**case.spec, "track": {
        **case.spec.get("track", {}), "damping": damping}})
    t0 = time.perf_counter()
    fourail.solve(case)
    solve = time.perf_counter() - t0
    t0 = time.perf_counter()
    fourail.compute_passby(case, [0.3, 0.0], [0], damping=damping)
    return solve, time.perf_counter() - t0 - solve


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--direct", action="store_true", help="also time the every-offset real-axis evaluation")
    args = ap.parse_args()
    warnings.simplefilter("ignore")
    with tempfile.TemporaryDirectory() as tmp:
        for name, text in CASES.items():
            path = Path(tmp) / "case.toml"
            path.write_text(text)
            case = fourail.load_case(path)
            solve, fast = timed(case)
            line = f"{name:34s} solve {solve:6.2f} s, pass-by beyond it {fast:7.2f} s ({fast / solve:5.1f} x the solve)"
            c_solve, c_fast = timed(case, "causal")
            line += f"; causal (the default) solve {c_solve:5.2f} s, pass-by in all {c_solve + c_fast:6.2f} s"
            if args.direct:
                sums.real_contribution_row_contracted = contour._real_row_contracted
                try:
                    _, direct = timed(case)
                finally:
                    sums.real_contribution_row_contracted = contour.real_contribution_row_contracted
                line += f"; every offset {direct:7.2f} s, ratio {direct / fast:5.1f}"
            print(line, flush=True)


if __name__ == "__main__":
    main()
