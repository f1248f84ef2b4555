"""``fourail receptance``: stationary and moving-load receptances of the track."""

from __future__ import annotations

import argparse

from ..components.damping import DAMPING_KINDS

from .common import (CASE_HELP, add_output_options, check_out, finish, frequency_grid, parse_floats, parse_orders,
                     progress)

EPILOG = """examples:
  fourail receptance --frequencies 100,500,1070 --positions 0,0.3 --json
  fourail receptance --fmin 10 --fmax 5000 --points 400 --out fig3.png
  fourail receptance --force-at 0.3 --positions 0,1.2,3 --frequencies 0,500 --json
  fourail receptance --speed 40 --orders=-3:3 --offset=0 --frequencies 0,500 --json

Stationary: alpha(x, f) [m/N], downward rail displacement per unit downward
load at x (time factor exp(+i omega t)); with --force-at X the transfer
receptance alpha(x, X, f) at each --positions x of a load at X. Moving (with --speed): r_m(f; d) of
a unit load exp(i 2 pi f t) at x = c t (over a sleeper at t = 0), the
displacement at x = c t + d being exp(i 2 pi f t) sum_m r_m exp(-i m 2 pi (c/L) t).

--out DIR writes receptance.json, receptance.csv and receptance.png into DIR;
--out FILE.json, FILE.csv or FILE.png only that file (--plot FILE.png is the
same as --out FILE.png).
"""


def add_parser(sub) -> None:
    """Register ``receptance`` on the ``fourail`` sub-command parser."""
    from ..results.receptance import Receptances

    p = sub.add_parser(
        "receptance", help="stationary or moving-load receptances of the track",
        description="Receptances of the rail on periodic discrete supports.",
        epilog=EPILOG, formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.add_argument("case", nargs="?", help=CASE_HELP + " (its [track]); default the preset 'paper'")
    p.add_argument("--frequencies", help="comma-separated frequencies [Hz]")
    p.add_argument("--fmin", type=float, default=10.0, help="lowest frequency [Hz] of a log grid (default 10)")
    p.add_argument("--fmax", type=float, default=5000.0, help="highest frequency [Hz] (default 5000)")
    p.add_argument("--points", type=int, default=200, help="points of the log grid (default 200)")
    p.add_argument("--positions", help="comma-separated load positions [m] (default 0 and L/2)")
    p.add_argument("--force-at", type=float, dest="force_at",
                   help="load position X [m]: transfer receptance at --positions (default: point receptance)")
    p.add_argument("--speed", type=float, help="load speed [m/s]: moving-load quasi-receptances")
    p.add_argument("--orders", default="-3:3", help="orders m, e.g. -3:3 or 0,1,2 (moving load)")
    p.add_argument("--offset", type=float, default=0.0, help="observation offset d [m] ahead of the load")
    p.add_argument("--damping", choices=DAMPING_KINDS, help="override the damping convention")
    add_output_options(p, Receptances.FILES)
    p.add_argument("--plot", metavar="FILE.png", help="draw magnitude and phase to this PNG file (= --out FILE.png)")
    p.set_defaults(func=main)


def main(args: argparse.Namespace) -> int:
    """Run ``fourail receptance``."""
    from ..io.case import load_case
    from ..results.receptance import Receptances
    from ..errors import InputError
    from ..workflows import compute_receptance

    if args.plot and args.out:
        raise InputError("give --out or --plot, not both (--plot FILE.png is --out FILE.png)")
    if args.plot and not str(args.plot).lower().endswith(".png"):
        raise InputError(f"--plot {args.plot}: give a .png file name (or --out DIR|FILE)")
    args.out = args.out or args.plot
    check_out(args.out, Receptances.FILES, "receptance", "--plot" if args.plot else "--out")  # before computing
    # without a file: the default case, whose track is the preset 'paper'; --damping goes into the case
    # (and so into the resolved case the outputs carry)
    case = load_case(args.case, overrides={"track": {"damping": args.damping}} if args.damping else None)
    f = frequency_grid(args)
    positions = parse_floats("--positions", args.positions) if args.positions else None
    if args.speed is None:
        result = compute_receptance(case, f, positions=positions, force_at=args.force_at)
    else:
        result = compute_receptance(case, f, positions=positions, force_at=args.force_at, speed=args.speed,
                                    orders=parse_orders(args.orders), offset=args.offset,
                                    report=None if args.json else progress)
    return finish(args, result)
