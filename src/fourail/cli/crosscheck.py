"""``fourail crosscheck``: the Fourier-series solver against the time-domain model."""

from __future__ import annotations

import sys
from typing import Any

from .common import CASE_HELP, out_help, out_target, print_json, progress, warn, with_inputs, write_out

#: The file ``fourail crosscheck --out FILE.<suffix>`` writes, per suffix.
FILES = {".json": "crosscheck.json", ".csv": "crosscheck.csv"}

EPILOG = """examples:
  fourail crosscheck                  the default case (one paper wheel, 40 m/s, smooth rail)
  fourail crosscheck case.toml --json

Both methods run the case with viscous damping (k(1 + i eta omega/omega_ref),
exact dashpots in the time domain) and linear contact. A case with other
damping (the default: hysteretic) is converted to viscous at its reference
frequency f_ref ([track] damping_reference_frequency, default 1000 Hz), equal
to it only at f_ref; the output says so (a DampingConversionWarning). For each wheel the
leading non-zero components (amplitude above 0.1% of the largest) up to
max(8 c/L, 1.2 x the highest roughness frequency) are compared;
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
    """Register ``crosscheck`` on the sub-command parsers `sub` of ``fourail``.

    Parameters
    ----------
    sub : argparse subparsers action
        Of the ``fourail`` parser.
    """
    import argparse

    p = sub.add_parser(
        "crosscheck", help="compare the Fourier-series solution with the time-domain model",
        description="Run a case by both methods (viscous damping, linear contact) and compare the force components.",
        epilog=EPILOG, formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.add_argument("case", nargs="?", help=CASE_HELP + " (default: the default case of fourail run)")
    p.add_argument("--speed", type=float, help="running speed [m/s], overrides [motion] speed")
    p.add_argument("--json", action="store_true", help="print the comparison as JSON on stdout")
    p.add_argument("--threshold", type=float, default=1e-3,
                   help="compare components above this fraction of the largest (default 1e-3)")
    p.add_argument("--out", metavar="DIR|FILE", help=out_help(FILES))
    p.set_defaults(func=main)


def crosscheck(case, *, threshold: float = 1e-3, report=None) -> dict:
    """Run a case file's case by both methods (`fourail.crosscheck.crosscheck`); the comparison as a dict.

    Parameters
    ----------
    case : fourail.io.case.Case
        The case (its ``[timedomain]`` table sets the time-domain settings and periods).
    threshold : float
        Components below this fraction of the wheel's largest are left out, in (0, 1).
    report : callable, optional
        Receives progress lines; the time-domain run then shows the progress display.

    Returns
    -------
    dict
        The comparison (`fourail.crosscheck.CrossCheck.to_dict`), without the inputs.
    """
    return compare_case(case, threshold=threshold, report=report).to_dict(threshold)


def compare_case(case: Any, *, threshold: float = 1e-3, report: Any = None) -> Any:
    """Run a case file's case by both methods (`fourail.crosscheck.crosscheck`).

    Parameters
    ----------
    case : fourail.io.case.Case
        The case (its ``[timedomain]`` table sets the time-domain settings and periods).
    threshold : float
        Components below this fraction of the wheel's largest are left out, in (0, 1).
    report : callable, optional
        Receives progress lines; the time-domain run then shows the progress display.

    Returns
    -------
    fourail.crosscheck.CrossCheck
    """
    from ..crosscheck import crosscheck as compare
    from ..timedomain import TimeDomainSettings
    from ..validation import InputError

    if not (0 < threshold < 1):
        raise InputError(f"--threshold must be in (0, 1), got {threshold!r}")
    td = case.timedomain_options
    options, periods = td.settings_kwargs(), td.periods
    result = compare(
        case.track, case.wheels, case.speed, case.roughness, harmonics=case.harmonics, periods=periods,
        settings=TimeDomainSettings(**options), rtol=case.rtol, extra_segments=case.extra_segments,
        log=report, progress=bool(report),
    )
    return result


def main(args) -> int:
    """Run ``fourail crosscheck``.

    Parameters
    ----------
    args : argparse.Namespace
        Parsed options (``case``, ``speed``, ``json``, ``threshold``).

    Returns
    -------
    int
        Exit code: 0, or 1 when the time-domain run stops.
    """
    from ..io.case import load_case
    from ..timedomain import SimulationError

    import json

    out_target(args.out, FILES, "crosscheck")  # before the computation
    case = load_case(args.case, speed=args.speed)
    if case.timedomain_options.contact != "linear":
        warn(f"[timedomain] contact = {case.timedomain_options.contact!r} is used by fourail simulate; the "
             "cross-check compares both methods with linear contact")
    try:
        cc = compare_case(case, threshold=args.threshold, report=progress)
    except SimulationError as exc:
        print(f"fourail: error: time-domain model: {exc}", file=sys.stderr)
        return 1
    line = getattr(args, "command_line", None)
    out = with_inputs(cc.to_dict(args.threshold), case, line)
    if args.out:
        with write_out(args.out, FILES, "crosscheck", case=case, command_line=line) as tmp:
            (tmp / "crosscheck.json").write_text(json.dumps(out, indent=2, allow_nan=False) + "\n")
            cc.to_csv(tmp / "crosscheck.csv")
        progress(f"wrote {args.out}")
    if args.json:
        print_json(out)
        return 0
    print(f"speed {out['speed_m_s']:g} m/s, {out['damping']} damping (f_ref = {out['reference_frequency_hz']:g} Hz), "
          f"linear contact; Fourier {out['timing_s']['fourier']:.2f} s, time domain {out['timing_s']['timedomain']:.2f} s")
    for w in out["warnings"]:
        if w["category"] == "DampingConversionWarning":
            print(f"NOTE: {w['message']}")
    for w in out["wheels"]:
        print(f"\nwheel {w['wheel']} at a = {w['position_m']:g} m")
        print(f"  {'f [Hz]':>10} {'Fourier [N]':>12} {'time dom. [N]':>14} {'phase FS':>9} {'phase TD':>9} {'rel. diff':>10}")
        for c in w["components"]:
            print(f"  {c['frequency_hz']:10.3f} {c['fourier_amplitude_n']:12.2f} {c['timedomain_amplitude_n']:14.2f} "
                  f"{c['fourier_phase_rad']:9.4f} {c['timedomain_phase_rad']:9.4f} {c['relative_difference']:10.2e}")
    return 0
