"""``fourail bands``: force levels in 1/3-octave bands and the total effective roughness of a case."""

from __future__ import annotations

import argparse
from typing import Any

from .common import CASE_HELP, add_output_options, check_out, finish, progress

EPILOG = """examples:
  fourail bands                          the default case: one paper wheel at 40 m/s, smooth rail
  fourail bands case.toml --json         band levels as JSON on stdout
  fourail bands case.toml --out bands    CSV files (the total effective roughness loads back with
                                         RoughnessSpectrum.from_csv) and PNG plots in bands/

A case may ask for several roughness realisations and for the contact filter:
  [roughness]
  type = "spectrum"
  preset = "iso3095"
  period_bays = 4
  seed = 1
  realisations = 8
  [contact_filter]
  rail_radius = 0.3        # Hertz patch for the wheel load and radius (or half_length = ...)

Force bands that hold no component, or lie more than 60 dB below the largest
band (numerical noise), are not given a level: the table marks them, the JSON
lists them under omitted_bands and force_bands.csv names them in its header.

--out DIR writes bands.json, force_bands.csv, effective_roughness.csv and the
two PNG plots into DIR; --out FILE.json, FILE.csv or FILE.png writes only
bands.json, force_bands.csv or force_bands.png.
"""


def add_parser(sub: Any) -> None:
    """Register ``bands`` on the ``fourail`` sub-command parser."""
    from ..results.bands import BandLevels

    p = sub.add_parser(
        "bands",
        help="force levels and total effective roughness in 1/3-octave bands",
        description=(
            "Solve a case and print the dynamic wheel/rail force in 1/3-octave frequency bands "
            "(dB of the rms re 1 N; mean and standard deviation over roughness realisations) and the total "
            "effective roughness (actual contact-filtered roughness + the roughness equivalent to "
            "the moving axle load, dB re 1 um) in 1/3-octave wavelength bands."
        ),
        epilog=EPILOG,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.add_argument("case", nargs="?", help=CASE_HELP + " (default: the embedded default case)")
    p.add_argument("--speed", type=float, help="running speed [m/s], overrides [motion] speed")
    p.add_argument("--harmonics", type=int, help="truncation K, overrides [solver] harmonics")
    p.add_argument("--wheel", type=int, default=0, help="wheel index, from 0 in the order of [[wheels]] (default 0)")
    p.add_argument("--all-bands", action="store_true",
                   help="also list bands only partly inside the truncation (K c/L, L/(K+1))")
    add_output_options(p, BandLevels.FILES)
    p.set_defaults(func=main)


def main(args: argparse.Namespace) -> int:
    """Run ``fourail bands``."""
    from ..io.case import load_case
    from ..results.bands import BandLevels
    from ..workflows import compute_bands

    check_out(args.out, BandLevels.FILES, "bands")  # before the computation
    case = load_case(args.case, speed=args.speed, harmonics=args.harmonics)
    levels = compute_bands(case, wheel=args.wheel, all_bands=args.all_bands,
                           report=None if args.json else progress)
    return finish(args, levels)
