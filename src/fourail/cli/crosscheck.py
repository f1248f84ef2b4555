"""``fourail crosscheck``: the Fourier-series solver against the time-domain model."""

from __future__ import annotations

from .common import CASE_HELP, add_output_options, check_out, error_line, finish, progress

EPILOG = """examples:
  fourail crosscheck                  the default case (one paper wheel, 40 m/s, smooth rail)
  fourail crosscheck case.toml --json

Both methods run the case with viscous damping (k(1 + i eta omega/omega_ref),
exact dashpots in the time domain) or its causal damping (Maxwell arms in the
time domain) and linear contact. A case with other
damping (the default: hysteretic) is converted to viscous at its reference
frequency f_ref ([track] damping_reference_frequency, default 1000 Hz), equal
to it only at f_ref; the output says so (a DampingConversionWarning). For each wheel the
leading non-zero components (amplitude above 0.1% of the largest) up to
max(8 c/L, 1.5 x the highest roughness frequency) are compared;
relative_difference = |P_td - P_fs| / |P_fs| of the complex amplitudes.
A [timedomain] table in the case file sets the time-domain settings
(elements_per_bay, max_frequency, steps_per_period, ...); the cross-check
uses 20 elements per bay unless told otherwise: near the pinned-pinned
frequency 10 elements per bay shift the FE resonance enough to change the
force by several per cent (measured: 8th harmonic at 80 m/s, 62% with 10,
0.7% with 20 elements per bay).

--out DIR writes crosscheck.json and crosscheck.csv into DIR; --out FILE.json
or FILE.csv writes only that file.
"""


def add_parser(sub) -> None:
    """Register ``crosscheck`` on the ``fourail`` sub-command parser."""
    import argparse

    from ..results.crosscheck import CrossCheck

    p = sub.add_parser(
        "crosscheck", help="compare the Fourier-series solution with the time-domain model",
        description="Run a case by both methods (viscous or causal damping, linear contact) and compare the force "
                    "components.",
        epilog=EPILOG, formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.add_argument("case", nargs="?", help=CASE_HELP + " (default: the default case of fourail run)")
    p.add_argument("--speed", type=float, help="running speed [m/s], overrides [motion] speed")
    p.add_argument("--threshold", type=float, default=1e-3,
                   help="compare components above this fraction of the largest (default 1e-3)")
    add_output_options(p, CrossCheck.FILES)
    p.set_defaults(func=main)


def main(args) -> int:
    """Run ``fourail crosscheck``; exit 1 when the time-domain run stops."""
    from ..io.case import load_case
    from ..results.crosscheck import CrossCheck
    from ..timedomain import SimulationError
    from ..workflows import cross_check

    check_out(args.out, CrossCheck.FILES, "crosscheck")  # before the computation
    case = load_case(args.case, speed=args.speed)
    try:
        cc = cross_check(case, threshold=args.threshold, report=progress, progress=True)
    except SimulationError as exc:
        error_line(f"time-domain model: {exc}")
        return 1
    return finish(args, cc)
