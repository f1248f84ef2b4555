"""``fourail sweep``: harmonic-roughness sweeps over frequencies and speeds."""

from __future__ import annotations

import argparse
from typing import Any

import numpy as np

from ..pool import check_jobs
from .common import (CASE_HELP, add_blas_threads_option, add_output_options, blas_threads, check_out, finish,
                     frequency_grid, parse_floats)

EPILOG = """examples:
  fourail sweep                                   the default case, 40 m/s, 300 frequencies 50-3000 Hz
  fourail sweep case.toml --speeds 20:80:10       speeds 20, 30, ..., 80 m/s (two worker processes)
  fourail sweep case.toml --speeds 40,80 --fmin 100 --fmax 2000 --points 200 --out sweep
  fourail sweep --frequencies 500,1000,2000 --json

Each frequency is moved to the nearest (k + n/N) c/L with N <= --max-bays (the
frequencies solved are listed); the roughness is z = A cos(2 pi f x / c) with
x = 0 on a sleeper. The case's own [roughness] is not used, nor [solver]
harmonics (K grows with the frequency). The sweep is the case's [sweep] table
(speeds, frequencies or fmin/fmax/points, amplitude [m], max_bays, harmonics),
each option given here replacing its value; the outputs carry the table with
the values used, so `fourail sweep out/sweep.json` repeats the sweep. The force
is the response to the roughness alone: force_amplitude_n is the peak amplitude
2|P| [N] and force_level_db_rms its level in dB of the rms re 1 N,
20 log10(2|P|/sqrt(2)), as every force level of fourail; total_amplitude_n adds
the moving-axle-load component on the multiples of c/L.

--out DIR writes sweep.csv, sweep.json and sweep.png (sweep_wheel<l>.png per
wheel l = 0, 1, ... with several wheels) into DIR; --out FILE.csv, FILE.json or
FILE.png writes only that file (the PNG of wheel 0).

Each speed runs with one BLAS thread (--blas-threads), in this process (--jobs
1) as in every worker process.
"""


def add_parser(sub: Any) -> None:
    """Register ``sweep`` on the ``fourail`` sub-command parser."""
    from ..results.sweep import SpeedSweep

    p = sub.add_parser(
        "sweep", help="force at the excitation frequency over harmonic roughnesses (frequencies x speeds)",
        description="Solve a harmonic roughness at many excitation frequencies and speeds, re-using one "
                    "factorised block per fractional frequency n/N.",
        epilog=EPILOG, formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.add_argument("case", nargs="?", help=CASE_HELP + " (default: the embedded default case)")
    p.add_argument("--speeds", help="speeds [m/s]: 40,80 or a range 20:80:10 (default: [sweep] speeds, "
                                    "else the case's speed)")
    p.add_argument("--frequencies", help="comma-separated excitation frequencies [Hz]")
    p.add_argument("--fmin", type=float, help="lowest frequency [Hz] (default 50)")
    p.add_argument("--fmax", type=float, help="highest frequency [Hz] (default 3000)")
    p.add_argument("--points", type=int, help="log-spaced frequencies (default 300)")
    p.add_argument("--max-bays", type=int, help="largest roughness period N of the grid (default 8)")
    p.add_argument("--amplitude", type=float, help="roughness amplitude [um] (default 10)")
    p.add_argument("--harmonics", type=int,
                   help="truncation K (default: the highest excitation order + 10 at each speed)")
    p.add_argument("--jobs", type=int, default=None,
                   help="worker processes over speeds, >= 0 (default: 2 for several speeds, 1 for one; 0: one per "
                        "CPU)")
    add_blas_threads_option(p)
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    add_output_options(p, SpeedSweep.FILES)
    p.set_defaults(func=main)


def parse_speeds(text: str | None, default: float) -> Any:
    """``"40,80"`` or ``"20:80:10"`` (inclusive) -> array of speeds [m/s]; None gives ``[default]``."""
    import numpy as np

    from ..errors import InputError

    if text is None:
        return np.array([default])
    if ":" in text:
        try:
            a, b, st = (float(v) for v in text.split(":"))
        except ValueError:
            raise InputError(f"--speeds range must be start:stop:step, got {text!r}") from None
        if not (a > 0 and b >= a and st > 0):
            raise InputError(f"--speeds range needs 0 < start <= stop and step > 0, got {text!r}")
        return np.arange(a, b + 0.5 * st, st)
    return parse_floats("--speeds", text)


def sweep_overrides(args: Any) -> dict[str, Any]:
    """The ``[sweep]`` keys the options replace, checked here so that errors name the option."""
    from ..errors import InputError

    out: dict[str, Any] = {}
    if args.speeds is not None:
        out["speeds"] = [float(v) for v in parse_speeds(args.speeds, 0.0)]
    if args.frequencies is not None:
        out.update(frequencies=[float(v) for v in parse_floats("--frequencies", args.frequencies)],
                   fmin=None, fmax=None, points=None)
    grid = {k: getattr(args, k) for k in ("fmin", "fmax", "points") if getattr(args, k) is not None}
    if grid:
        if args.frequencies is not None:
            raise InputError("give either --frequencies or --fmin/--fmax/--points, not both")
        filled = {"fmin": 50.0, "fmax": 3000.0, "points": 300, **grid}
        frequency_grid(argparse.Namespace(frequencies=None, **filled))  # the options' own checks
        out.update(grid, frequencies=None)
    if args.amplitude is not None:
        if not (args.amplitude > 0 and np.isfinite(args.amplitude)):
            raise InputError(f"--amplitude must be positive [um], got {args.amplitude:g}")
        out["amplitude"] = args.amplitude * 1e-6
    if args.max_bays is not None:
        if not (1 <= args.max_bays <= 64):
            raise InputError(f"--max-bays must be an integer in 1..64, got {args.max_bays}")
        out["max_bays"] = args.max_bays
    if args.harmonics is not None:
        out["harmonics"] = args.harmonics
    return out


def main(args: Any) -> int:
    """Run ``fourail sweep``."""
    from ..io.case import load_case
    from ..results.sweep import SpeedSweep
    from ..workflows import sweep

    check_out(args.out, SpeedSweep.FILES, "sweep")  # before the computation
    if args.jobs is not None:
        check_jobs("--jobs", args.jobs)
    threads = blas_threads(args)
    case = load_case(args.case, overrides={"sweep": sweep_overrides(args)})
    result = sweep(case, jobs=args.jobs, progress=not (args.no_progress or args.json), blas_threads=threads)
    return finish(args, result)
