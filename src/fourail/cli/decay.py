"""``fourail decay``: EN 15461 track decay rates of a track, against the ISO 3095 limits."""

from __future__ import annotations

import argparse

from .common import CASE_HELP, out_help, out_target, print_json, progress, wanted, with_inputs, write_out

#: The file ``fourail decay --out FILE.<suffix>`` writes, per suffix.
FILES = {".json": "decay_rates.json", ".csv": "decay_rates.csv", ".png": "decay_rates.png"}

EPILOG = """examples:
  fourail decay --json
  fourail decay case.toml --fmin 100 --fmax 5000 --out decay/

EN 15461: accelerometer at mid-span of bay 0, force at the 29 positions of the
standard (0 ... 66 sleeper bays), band magnitude the RMS of the transfer
mobility over each one-third-octave band, DR = 4.343 / sum |A_n/A_0|^2 dx_n
[dB/m]. A band is suitable when DR >= 2 DR_min (DR_min = 4.343/x_max); the
far-field rule asks the last position to be 10 dB below the first. Also the
decay of the propagating Floquet wave. --out DIR writes decay_rates.json,
decay_rates.csv and decay_rates.png into DIR; --out FILE.json, FILE.csv or
FILE.png only that file.
"""


def add_parser(sub: argparse._SubParsersAction) -> argparse.ArgumentParser:
    """Register ``decay`` on the ``fourail`` sub-command parser.

    Parameters
    ----------
    sub : argparse._SubParsersAction
        The sub-command parsers.

    Returns
    -------
    argparse.ArgumentParser
    """
    p = sub.add_parser("decay", help="EN 15461 track decay rates against the ISO 3095 limits",
                       description="Track decay rate per one-third-octave band (EN 15461) of the modelled track.",
                       epilog=EPILOG, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("case", nargs="?", help=CASE_HELP + " (its [track]); default the preset 'paper'")
    p.add_argument("--fmin", type=float, default=50.0, help="lowest band centre [Hz] (default 50)")
    p.add_argument("--fmax", type=float, default=5000.0, help="highest band centre [Hz] (default 5000)")
    p.add_argument("--per-band", type=int, default=24, dest="per_band",
                   help="narrow-band frequencies averaged per band (default 24)")
    p.add_argument("--damping", choices=("hysteretic", "constant", "viscous"), help="override the damping convention")
    p.add_argument("--json", action="store_true", help="print JSON on stdout")
    p.add_argument("--out", metavar="DIR|FILE", help=out_help(FILES))
    p.set_defaults(func=main)
    return p


def main(args: argparse.Namespace) -> int:
    """Run ``fourail decay``.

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
    from ..track_response.decay import track_decay_rates

    import json

    out_target(args.out, FILES, "decay")  # before the computation
    # without a file: the default case, whose track is the preset 'paper'; --damping goes into the case
    # (and so into the resolved case the outputs carry)
    case = load_case(args.case, overrides={"track": {"damping": args.damping}} if args.damping else None)
    track = case.track
    rates = track_decay_rates(track, fmin=args.fmin, fmax=args.fmax, frequencies_per_band=args.per_band)
    line = getattr(args, "command_line", None)
    doc = with_inputs(rates.to_dict(), case, line)
    if args.out:
        from .. import plotting

        with write_out(args.out, FILES, "decay", case=case, command_line=line) as tmp:
            (tmp / "decay_rates.json").write_text(json.dumps(doc, indent=2, allow_nan=False) + "\n")
            rates.to_csv(tmp / "decay_rates.csv")
            if wanted(tmp, "decay_rates.png"):
                plotting.save(rates.plot(), tmp / "decay_rates.png")
        progress(f"wrote decay rates to {args.out}")
    if args.json:
        print_json(doc)
        return 0
    print(f"{rates!r}")
    print(f"{'band [Hz]':>10} {'DR [dB/m]':>10} {'Floquet':>9} {'suitable':>9} {'far field':>10} {'ISO 3095':>9}"
          f"  {'meets':>5}")
    below = []
    for b in rates.to_dict()["bands"]:
        lim = "-" if b["iso3095_limit_db_per_m"] is None else f"{b['iso3095_limit_db_per_m']:.2f}"
        meets = b.get("meets_iso3095_limit")
        mark = "-" if meets is None else ("yes" if meets else "NO")
        if meets is False:
            below.append(f"{b['frequency_hz']:g}")
        print(f"{b['frequency_hz']:10g} {b['decay_rate_db_per_m']:10.3f} {b['floquet_decay_db_per_m']:9.3f} "
              f"{str(b['suitable']):>9} {str(b['far_field']):>10} {lim:>9}  {mark:>5}")
    if below:
        print(f"below the ISO 3095 minimum vertical decay rate in {len(below)} band(s): {', '.join(below)} Hz")
    else:
        print("at or above the ISO 3095 minimum vertical decay rate in every band that has a limit")
    return 0
