"""``fourail passby``: rail, pad, sleeper and ballast responses at fixed points as the wheels pass."""

from __future__ import annotations

import argparse

from ..components.damping import DAMPING_KINDS
from .common import CASE_HELP, add_output_options, check_out, finish, parse_floats, progress

EPILOG = """examples:
  fourail passby case.toml --positions 0,0.3 --sleepers 0 --json
  fourail passby case.toml --positions 0.3 --sleepers 0,1 --out passby/

Time histories over the whole pass (first wheel 30 bays ahead to last wheel
30 bays behind; t is the solver's time, wheel l at a_l + c t) from the
Fourier-series solution (damping: the case's [track] damping if it names one,
else "causal", whose static limit is the static track; --damping to choose):
rail displacement/velocity/acceleration at each
--positions x [m], rail-pad force, sleeper displacement/acceleration and
ballast force of each --sleepers j (x = jL). Displacements positive down,
forces total (elastic + damping) and positive in compression; the ballast-force
density per band (4-250 Hz, dB re 1 N/sqrt(m), the source of ground vibration,
exact over every sleeper). --out DIR writes passby.json, passby.csv,
force_density.csv and PNG plots into DIR (force_density.png too): rail_displacement.png (a panel
per rail point), pad_force.png and ballast_force.png (a panel per sleeper, the
static peak marked), the wheel passages dashed, and bands.png (the roughness's
cut-off marked); --out FILE.json, FILE.csv or FILE.png only that file (the
PNG: bands.png).
"""


def add_parser(sub: argparse._SubParsersAction) -> None:
    """Register ``passby`` on the ``fourail`` sub-command parser."""
    from ..track_response.fixed_points import PassBy

    p = sub.add_parser("passby", help="track responses at fixed points during a pass-by",
                       description="Rail, pad, sleeper and ballast responses at fixed points as the wheels pass.",
                       epilog=EPILOG, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("case", help=CASE_HELP + " (track, wheels, speed, roughness)")
    p.add_argument("--positions", default="0.3", help="comma-separated rail points x [m] (default 0.3)")
    p.add_argument("--sleepers", default="0", help="comma-separated sleeper indices j, x = jL (default 0)")
    p.add_argument("--extra-orders", type=int, default=8, dest="extra_orders",
                   help="response orders kept beyond +-K, 0..100 (default 8)")
    p.add_argument("--damping", choices=DAMPING_KINDS,
                   help="damping law of the pass-by (default: the case's [track] damping if it names one, else "
                        "causal: static limit the static track)")
    add_output_options(p, PassBy.FILES)
    p.set_defaults(func=main)


def main(args: argparse.Namespace) -> int:
    """Run ``fourail passby``."""
    from ..io.case import load_case
    from ..progress import progress_callback
    from ..track_response.fixed_points import PassBy
    from ..workflows import compute_passby

    check_out(args.out, PassBy.FILES, "passby")  # before the computation
    case = load_case(args.case)
    x = parse_floats("--positions", args.positions) if args.positions.strip() else []
    j = parse_floats("--sleepers", args.sleepers) if args.sleepers.strip() else []
    report, close = progress_callback(not args.json, "pass-by responses")
    try:
        pb = compute_passby(case, x, j, extra_orders=args.extra_orders, damping=args.damping, report=progress,
                            progress=report)
    finally:
        close()
    return finish(args, pb)
