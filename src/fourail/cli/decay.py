"""``fourail decay``: EN 15461 track decay rates of a track, against the ISO 3095 limits."""

from __future__ import annotations

import argparse

from ..components.damping import DAMPING_KINDS

from .common import CASE_HELP, add_output_options, check_out, finish

EPILOG = """examples:
  fourail decay --json
  fourail decay case.toml --fmin 100 --fmax 5000 --out decay/

EN 15461: accelerometer at mid-span of bay 0 (--bay J: bay J of the case's
[track.supercell], whose sleepers and [[track.dampers]] repeat every S bays), force at the 29 positions of the
standard (0 ... 66 sleeper bays), band magnitude the RMS of the transfer
mobility over each one-third-octave band, DR = 4.343 / sum |A_n/A_0|^2 dx_n
[dB/m]. A band is suitable when DR >= 2 DR_min (DR_min = 4.343/x_max); the
far-field rule asks the last position to be 10 dB below the first. Also the
decay of the propagating Floquet wave. --out DIR writes decay_rates.json,
decay_rates.csv and decay_rates.png into DIR; --out FILE.json, FILE.csv or
FILE.png only that file.
"""


def add_parser(sub: argparse._SubParsersAction) -> None:
    """Register ``decay`` on the ``fourail`` sub-command parser."""
    from ..track_response.decay import DecayRates

    p = sub.add_parser("decay", help="EN 15461 track decay rates against the ISO 3095 limits",
                       description="Track decay rate per one-third-octave band (EN 15461) of the modelled track.",
                       epilog=EPILOG, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("case", nargs="?", help=CASE_HELP + " (its [track]); default the preset 'paper'")
    p.add_argument("--fmin", type=float, default=50.0, help="lowest band centre [Hz] (default 50)")
    p.add_argument("--fmax", type=float, default=5000.0, help="highest band centre [Hz] (default 5000)")
    p.add_argument("--per-band", type=int, default=24, dest="per_band",
                   help="narrow-band frequencies averaged per band (default 24)")
    p.add_argument("--damping", choices=DAMPING_KINDS, help="override the damping convention")
    p.add_argument("--bay", type=int, default=0,
                   help="bay of the super-cell ([track.supercell]) whose mid-span holds the accelerometer (default 0)")
    add_output_options(p, DecayRates.FILES)
    p.set_defaults(func=main)


def main(args: argparse.Namespace) -> int:
    """Run ``fourail decay``."""
    from ..io.case import load_case
    from ..track_response.decay import DecayRates
    from ..workflows import compute_decay_rates

    check_out(args.out, DecayRates.FILES, "decay")  # before the computation
    # without a file: the default case, whose track is the preset 'paper'; --damping goes into the case
    # (and so into the resolved case the outputs carry)
    case = load_case(args.case, overrides={"track": {"damping": args.damping}} if args.damping else None)
    return finish(args, compute_decay_rates(case, fmin=args.fmin, fmax=args.fmax, per_band=args.per_band,
                                            bay=args.bay))
