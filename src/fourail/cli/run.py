"""``fourail run``: solve a case (the embedded default case without arguments)."""

from __future__ import annotations

import argparse
from typing import Any

from .common import CASE_HELP, add_output_options, check_out, finish, progress

EPILOG = """examples:
  fourail run                         one paper wheel at 40 m/s on a smooth rail
  fourail run case.toml --speed 80    a case file at another speed
  fourail run case.toml --json        machine-readable result on stdout
  fourail run case.toml --out results CSV/JSON files and PNG plots in results/
  fourail run case.toml --out a.json  only result.json, as a.json
  fourail run results/result.json     the same case again (every output carries it)

--out DIR writes every file into DIR (made if needed); --out FILE.json, FILE.csv
or FILE.png writes only that file (result.json, spectrum.csv, force_spectrum.png).
Wheels are numbered from 0 in the order of [[wheels]], as in the library.
"""


def add_parser(sub: Any) -> None:
    """Register ``run`` on the ``fourail`` sub-command parser."""
    from ..results.interaction import InteractionResult

    p = sub.add_parser(
        "run", help="solve a wheel/rail interaction case",
        description="Solve the steady-state wheel/rail interaction of a case file by the Fourier-series method.",
        epilog=EPILOG, formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.add_argument("case", nargs="?", help=CASE_HELP + " (default: the embedded default case)")
    p.add_argument("--speed", type=float, help="running speed [m/s], overrides [motion] speed")
    p.add_argument("--harmonics", type=int, help="truncation K, overrides [solver] harmonics")
    add_output_options(p, InteractionResult.FILES)
    p.add_argument("--existence", action="store_true",
                   help="also run the existence/uniqueness check of Eq. (32) over sigma in [0, 1)")
    p.set_defaults(func=main)


def main(args: argparse.Namespace) -> int:
    """Run ``fourail run``."""
    from ..io.case import load_case
    from ..results.interaction import InteractionResult
    from ..workflows import solve

    check_out(args.out, InteractionResult.FILES, "run")  # before the computation
    case = load_case(args.case, speed=args.speed, harmonics=args.harmonics)
    result = solve(case, existence=args.existence, report=None if args.json else progress)
    return finish(args, result)
