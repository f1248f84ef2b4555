"""``fourail growth``: roughness growth by wear — rates of the linearised map and the nonlinear evolution."""

from __future__ import annotations

import argparse
from typing import Any

from .common import CASE_HELP, add_output_options, check_out, finish, parse_floats, progress

EPILOG = """examples:
  fourail growth case.toml --rates --json      growth rate of every pattern of the period
  fourail growth case.toml --passes 1e6 --updates 100 --out growth/
  fourail growth case.toml --passes 2e6 --at 5e5,1e6,2e6 --json

The case's [wear] table sets the wear law (k_w, creepage, traction coefficient,
relaxation length) and [[traffic]] the passes of one traffic cycle (default: the
case's wheels at its speed). Rates are dB per 10^6 axle passes of the linearised
map; the evolution applies the full wear law in --updates pass groups to the
case's [roughness] (the initial profile). --out writes growth_rates.csv/.png and,
for the evolution, growth_spectra.csv/.png and growth_profiles.csv; growth.json.
--out FILE.json, FILE.csv or FILE.png writes only that file (the CSV and PNG:
the rates).
"""


def add_parser(sub: Any) -> None:
    """Register ``growth`` on the ``fourail`` sub-command parser."""
    from ..growth.results import GrowthEvolution

    p = sub.add_parser("growth", help="roughness and corrugation growth by wear, pass after pass",
                       description="Growth rates and evolution of the rail roughness by frictional-power wear.",
                       epilog=EPILOG, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("case", nargs="?", help=CASE_HELP + " (default: the embedded default case)")
    p.add_argument("--rates", action="store_true", help="growth rates only (no evolution)")
    p.add_argument("--passes", type=float, default=1e6, help="axle passes of the evolution (default 1e6)")
    p.add_argument("--updates", type=int, default=100, help="pass groups (re-solves) of the evolution (default 100)")
    p.add_argument("--at", help="axle passes at which the profile and spectrum are kept, comma-separated "
                                "(default: a tenth, a third and all of --passes)")
    p.add_argument("--harmonics", type=int, help="truncation K, overrides [solver] harmonics")
    add_output_options(p, GrowthEvolution.FILES)
    p.set_defaults(func=main)


def main(args: argparse.Namespace) -> int:
    """Run ``fourail growth``."""
    from ..growth.results import GrowthEvolution
    from ..io.case import load_case
    from ..progress import progress_callback
    from ..workflows import compute_growth_rates, evolve_roughness

    check_out(args.out, GrowthEvolution.FILES, "growth")  # before the computation
    case = load_case(args.case, harmonics=args.harmonics)
    if args.rates:
        return finish(args, compute_growth_rates(case, report=progress))
    at = None if args.at is None else [float(v) for v in parse_floats("--at", args.at)]
    bar, close = progress_callback(True, "growth", 1.0)
    try:
        evo = evolve_roughness(case, passes=args.passes, updates=args.updates, at=at, report=progress, progress=bar)
    finally:
        close()
    return finish(args, evo)
