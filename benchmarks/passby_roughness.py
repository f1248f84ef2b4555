"""Benchmark: pass-by on a rough rail, the cost beyond the interaction solve.

Cases: a four-axle vehicle (two 2.5 m bogies, 12.5 m apart) at 33 m/s on the
ISO 3095 limit roughness (N = 20, K = 60, seed 1), two rail points and one
sleeper, on a soft-pad track (150 MN/m pads, 0.65 m spacing, 80 MN/m
ballast) and on the paper track; a bogie at 70 m/s on the paper track. For
each: the solve, the (hysteretic) pass-by beyond it, the pass-by with the
default (causal) law in all, and the same hysteretic pass-by with the
real-axis interval of the hysteretic receptances evaluated at every offset
(the way before the coarse offset grid), their ratio. One BLAS thread; CPU
time, the solve and the pass-by in turn three times (medians; the ratio the
median of the pairs'). Run from the repository root:

    python benchmarks/passby_roughness.py [--direct]
"""

from __future__ import annotations

from _timing import one_blas_thread  # noqa: E402

one_blas_thread()

import argparse  # noqa: E402
import statistics  # noqa: E402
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


def timed(case, damping: str = "hysteretic", repeat: int = 3) -> tuple[float, float, float]:
    """(solve, pass-by beyond the solve, their ratio) with the `damping` law: CPU time [s] of this process, the
    solve and the pass-by (which solves again) run in turn `repeat` times after one of each not timed, medians;
    the ratio is the median of the pairs' (the machine's speed drifts between pairs more than within one)."""
    case = case if damping == "hysteretic" else fourail.load_case(overrides={**case.spec, "track": {
        **case.spec.get("track", {}), "damping": damping}})
    ts, tb = [], []
    for i in range(repeat + 1):
        t0 = time.process_time()
        fourail.solve(case)
        t1 = time.process_time()
        fourail.compute_passby(case, [0.3, 0.0], [0], damping=damping)
        t2 = time.process_time()
        if i:
            ts.append(t1 - t0)
            tb.append(t2 - t1 - (t1 - t0))
    return (statistics.median(ts), statistics.median(tb), statistics.median(b / a for a, b in zip(ts, tb)))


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
            solve, fast, ratio = timed(case)
            line = f"{name:34s} solve {solve:6.2f} s, pass-by beyond it {fast:7.2f} s ({ratio:5.2f} x the solve)"
            c_solve, c_fast, c_ratio = timed(case, "causal")
            line += (f"; causal (the default) solve {c_solve:5.2f} s, pass-by in all {c_solve + c_fast:6.2f} s "
                     f"({c_ratio:5.2f} x beyond)")
            if args.direct:
                sums.real_contribution_row_contracted = contour._real_row_contracted
                try:
                    _, direct, _ = timed(case, repeat=1)
                finally:
                    sums.real_contribution_row_contracted = contour.real_contribution_row_contracted
                line += f"; every offset {direct:7.2f} s, ratio {direct / fast:5.1f}"
            print(line, flush=True)


if __name__ == "__main__":
    main()
