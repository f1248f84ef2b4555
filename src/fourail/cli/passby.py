"""``fourail passby``: rail, pad, sleeper and ballast responses at fixed points as the wheels pass."""

from __future__ import annotations

import argparse

from .common import (CASE_HELP, out_help, out_target, parse_floats, print_json, progress, wanted, with_inputs,
                     write_out)

#: The file ``fourail passby --out FILE.<suffix>`` writes, per suffix.
FILES = {".json": "passby.json", ".csv": "passby.csv", ".png": "bands.png"}

EPILOG = """examples:
  fourail passby case.toml --positions 0,0.3 --sleepers 0 --json
  fourail passby case.toml --positions 0.3 --sleepers 0,1 --out passby/

Time histories over the whole pass (first wheel 30 bays ahead to last wheel
30 bays behind; t is the solver's time, wheel l at a_l + c t) from the
Fourier-series solution: rail displacement/velocity/acceleration at each
--positions x [m], rail-pad force, sleeper displacement/acceleration and
ballast force of each --sleepers j (x = jL). Displacements positive down,
forces total (elastic + damping) and positive in compression. --out DIR writes
passby.json, passby.csv and PNG plots (histories with the wheel passages
marked, bands.png) into DIR; --out FILE.json, FILE.csv or FILE.png only that
file (the PNG: bands.png).
"""


def add_parser(sub: argparse._SubParsersAction) -> argparse.ArgumentParser:
    """Register ``passby`` on the ``fourail`` sub-command parser.

    Parameters
    ----------
    sub : argparse._SubParsersAction
        The sub-command parsers.

    Returns
    -------
    argparse.ArgumentParser
    """
    p = sub.add_parser("passby", help="track responses at fixed points during a pass-by",
                       description="Rail, pad, sleeper and ballast responses at fixed points as the wheels pass.",
                       epilog=EPILOG, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("case", help=CASE_HELP + " (track, wheels, speed, roughness)")
    p.add_argument("--positions", default="0.3", help="comma-separated rail points x [m] (default 0.3)")
    p.add_argument("--sleepers", default="0", help="comma-separated sleeper indices j, x = jL (default 0)")
    p.add_argument("--extra-orders", type=int, default=8, dest="extra_orders",
                   help="response orders kept beyond +-K (default 8)")
    p.add_argument("--json", action="store_true", help="print JSON on stdout")
    p.add_argument("--out", metavar="DIR|FILE", help=out_help(FILES))
    p.set_defaults(func=main)
    return p


def main(args: argparse.Namespace) -> int:
    """Run ``fourail passby``.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed options.

    Returns
    -------
    int
        Exit status 0.
    """
    from ..io.case import load_case
    from ..progress import progress_callback
    from ..solver.interaction import solve
    from ..track_response.fixed_points import check_points, passby

    import json

    out_target(args.out, FILES, "passby")  # before the computation
    case = load_case(args.case)
    x = parse_floats("--positions", args.positions) if args.positions.strip() else []
    j = parse_floats("--sleepers", args.sleepers) if args.sleepers.strip() else []
    check_points(case.track, [w.position for w in case.wheels], x, j)
    progress(f"solving: {len(case.wheels)} wheel(s) at {case.speed:g} m/s, K = {case.harmonics} ...")
    result = solve(case.track, case.wheels, case.speed, case.roughness, harmonics=case.harmonics,
                   rtol=case.rtol, extra_segments=case.extra_segments)
    report, close = progress_callback(not args.json, "pass-by responses")
    try:
        pb = passby(case.track, result, x, j, extra_orders=args.extra_orders, rtol=case.rtol,
                    extra_segments=case.extra_segments, progress=report)
    finally:
        close()
    line = getattr(args, "command_line", None)
    data = with_inputs(pb.to_dict(), case, line)
    if args.out:
        from .. import plotting

        with write_out(args.out, FILES, "passby", case=case, command_line=line) as tmp:
            (tmp / "passby.json").write_text(json.dumps(data, indent=2, allow_nan=False) + "\n")
            pb.to_csv(tmp / "passby.csv")
            if pb.rail_x_m.size and wanted(tmp, "rail_displacement.png"):
                plotting.save(pb.plot(quantity="rail_displacement"), tmp / "rail_displacement.png")
            if pb.sleeper_index.size and wanted(tmp, "ballast_force.png"):
                plotting.save(pb.plot(quantity="ballast_force"), tmp / "ballast_force.png")
            if wanted(tmp, "bands.png"):
                plotting.save(plotting.plot_passby_bands(pb), tmp / "bands.png")
        progress(f"wrote pass-by responses to {args.out}")
    if args.json:
        print_json(data)
        return 0
    print(repr(pb))
    for r in data["rail"]:
        print(f"rail x = {r['x_m']:g} m: peak displacement {r['peak_displacement_m']:.4e} m, "
              f"rms velocity {r['rms_velocity_m_s']:.4e} m/s, peak |acceleration| {r['peak_acceleration_m_s2']:.4e} m/s^2")
    for s in data["sleepers"]:
        print(f"sleeper {s['index']} (x = {s['x_m']:g} m): peak pad force {s['peak_pad_force_n']:.1f} N, "
              f"peak ballast force {s['peak_ballast_force_n']:.1f} N "
              f"(x {s['ballast_force_amplification']:.3f} of the static {s['static_peak_ballast_force_n']:.1f} N)")
    return 0
