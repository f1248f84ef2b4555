"""``fourail run``: solve a case (the embedded default case without arguments)."""

from __future__ import annotations

import json
import time

from .common import atomic_output, print_json, progress, warn

EPILOG = """examples:
  fourail run                         one paper wheel at 40 m/s on a smooth rail
  fourail run case.toml --speed 80    a case file at another speed
  fourail run case.toml --json        machine-readable result on stdout
  fourail run case.toml --out results CSV/JSON files and PNG plots in results/
"""


def add_parser(sub) -> None:
    import argparse

    p = sub.add_parser(
        "run", help="solve a wheel/rail interaction case",
        description="Solve the steady-state wheel/rail interaction of a case file by the Fourier-series method.",
        epilog=EPILOG, formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.add_argument("case", nargs="?", help="TOML case file (default: the embedded default case)")
    p.add_argument("--speed", type=float, help="running speed [m/s], overrides [motion] speed")
    p.add_argument("--harmonics", type=int, help="truncation K, overrides [solver] harmonics")
    p.add_argument("--json", action="store_true", help="print the result as JSON on stdout")
    p.add_argument("--out", help="write CSV, JSON and PNG files to this folder")
    p.add_argument("--existence", action="store_true",
                   help="also run the existence/uniqueness check of Eq. (32) over sigma in [0, 1)")
    p.set_defaults(func=main)


def solve_case(case, *, existence: bool = False, report=None):
    """Solve `case`; return ``(result, warnings, timing)``.

    `report`, if given, is called with a progress message once the input has
    been validated.
    """
    from ..solver.interaction import InteractionSolver

    t0 = time.perf_counter()
    solver = InteractionSolver(case.track, case.wheels, case.speed, case.harmonics,
                               rtol=case.rtol, extra_segments=case.extra_segments)
    if report is not None:
        report(f"solving: {len(case.wheels)} wheel(s) at {case.speed:g} m/s, K = {case.harmonics} ...")
    result = solver.solve(case.roughness)
    warnings = result.warnings(check_existence=existence)
    total = time.perf_counter() - t0
    timing = {
        "receptances": solver.timing["receptances"],
        "solve": solver.timing["solve"],
        "total": total,
    }
    return result, warnings, timing


def summary_text(case, result, warnings) -> str:
    lines = []
    if case.title:
        lines.append(case.title)
    lines.append(
        f"speed {result.speed:g} m/s, sleeper-passing frequency {result.sleeper_passing_frequency:.4g} Hz, "
        f"roughness period N = {result.period_bays} bays, K = {result.harmonics}"
    )
    for l, w in enumerate(result.wheels):
        pmin, pmax = result.force_extremes(l)
        lines.append("")
        lines.append(f"wheel {l + 1}: position {w.position:g} m, static load {w.static_load:.6g} N")
        lines.append(f"  force min {pmin:.6g} N, max {pmax:.6g} N")
        comps = sorted(result.components(l), key=lambda c: -c.amplitude_n)[:8]
        comps.sort(key=lambda c: c.frequency_hz)
        lines.append(f"  {'frequency [Hz]':>15} {'amplitude [N]':>14} {'% of static':>12} {'phase [rad]':>12}")
        for c in comps:
            lines.append(
                f"  {c.frequency_hz:15.4f} {c.amplitude_n:14.6g} {100 * c.amplitude_n / w.static_load:12.4f} "
                f"{c.phase_rad:12.4f}"
            )
    if warnings:
        lines.append("")
        lines.extend(f"warning: {w}" for w in warnings)
    return "\n".join(lines)


def write_outputs(folder, case, result, warnings, timing) -> None:
    """Write the standard files of a run into `folder`."""
    from ..plotting import core as plotting

    (folder / "result.json").write_text(
        json.dumps(dict(result.to_dict(warnings=warnings), timing_s=timing), indent=2) + "\n"
    )
    (folder / "spectrum.csv").write_text(result.spectrum_csv())
    (folder / "history.csv").write_text(result.history_csv(bays=result.period_bays))
    (folder / "equivalent_roughness.csv").write_text(result.equivalent_roughness_csv())
    plotting.save(plotting.plot_force_spectrum(result), folder / "force_spectrum.png")
    plotting.save(plotting.plot_position_history(result, bays=result.period_bays), folder / "position_history.png")
    plotting.save(plotting.plot_equivalent_roughness(result), folder / "equivalent_roughness.png")


def main(args) -> int:
    from ..io.case import load_case

    case = load_case(args.case, speed=args.speed, harmonics=args.harmonics)
    result, warnings, timing = solve_case(case, existence=args.existence,
                                          report=None if args.json else progress)
    for w in warnings:
        warn(w)
    if args.out:
        with atomic_output(args.out) as tmp:
            write_outputs(tmp, case, result, warnings, timing)
        if not args.json:
            progress(f"wrote results to {args.out}")
    if args.json:
        print_json(dict(result.to_dict(warnings=warnings), timing_s=timing))
    else:
        print(summary_text(case, result, warnings))
    return 0
