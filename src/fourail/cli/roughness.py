"""``fourail roughness``: roughness spectra, random periodic profiles and their band levels."""

from __future__ import annotations

import argparse
import json
import math
import sys

from ..io.csv import read_profile_csv, write_profile_csv
from ..roughness.spectrum import RoughnessSpectrum, analyse_profile, available_spectrum_presets, load_spectrum_preset
from ..roughness.synthesis import realise_profile
from ..errors import InputError
from ..validation import check_positive
from ..outputs import check_out, with_inputs, write_out
from .common import out_help, printed_warnings

#: The file ``fourail roughness --realise --out FILE.<suffix>`` writes, per suffix.
FILES = {".csv": "profile.csv", ".json": "profile.json"}

_EXAMPLES = """\
examples:
  fourail roughness --preset iso3095 --json
  fourail roughness --file rail.csv
  fourail roughness --preset iso3095 --realise --period-bays 20 --seed 1 --out profile.csv
  fourail roughness --analyse profile.csv --period-bays 20 --json

--realise --out DIR writes profile.csv and profile.json into DIR; --out FILE.csv
(or FILE.json) writes only that file.
"""


def add_parser(subparsers: argparse._SubParsersAction) -> argparse.ArgumentParser:
    """Register ``roughness`` on the ``fourail`` sub-command parsers and return its parser."""
    p = subparsers.add_parser(
        "roughness",
        help="1/3-octave roughness spectra and random periodic profiles",
        description=(
            "Print a roughness spectrum (band levels in dB re 1 um, band centre wavelengths "
            "long to short), realise a random-phase profile periodic over N sleeper bays "
            "whose band levels reproduce it, or analyse a profile into band levels."
        ),
        epilog=_EXAMPLES,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    src = p.add_mutually_exclusive_group()
    src.add_argument(
        "--preset",
        metavar="NAME",
        help=f"shipped spectrum ({', '.join(available_spectrum_presets())})",
    )
    src.add_argument("--file", metavar="SPECTRUM.csv", help="spectrum CSV with header wavelength_m,level_db")
    src.add_argument("--analyse", metavar="PROFILE.csv", help="profile CSV with header x_m,z_m (one period)")
    p.add_argument("--json", action="store_true", help="print JSON on stdout instead of a table")
    p.add_argument("--realise", action="store_true", help="write a random periodic profile of the spectrum")
    p.add_argument("--period-bays", type=int, metavar="N", help="period of the profile in sleeper bays")
    p.add_argument("--sleeper-spacing", type=float, default=0.6, metavar="L", help="sleeper spacing [m] (0.6)")
    p.add_argument("--seed", type=int, metavar="S", help="seed of the random phases")
    p.add_argument("--samples", type=int, metavar="n", help="samples per period (default: automatic)")
    p.add_argument("--out", metavar="DIR|FILE",
                   help="where --realise writes the profile: " + out_help(FILES))
    p.set_defaults(func=run)
    return p


def _spectrum_json(spectrum: RoughnessSpectrum, command_line: str | None = None) -> str:
    return json.dumps(with_inputs({"bands": spectrum.to_dict()["bands"]}, None, command_line))


def _spectrum_table(spectrum: RoughnessSpectrum) -> str:
    lines = []
    if spectrum.source:
        lines.append(f"# {spectrum.source}")
    lines.append(f"{'band [cm]':>10}  {'wavelength [m]':>15}  {'level [dB re 1 um]':>18}")
    for label, w, v in zip(spectrum.labels("cm"), spectrum.wavelength_m, spectrum.level_db):
        lines.append(f"{label:>10}  {w:15.6g}  {v:18.2f}")
    lines.append(f"{'total':>10}  {'':15}  {spectrum.total_level_db():18.2f}")
    return "\n".join(lines)


def _period(args: argparse.Namespace, required: bool) -> float | None:
    if args.period_bays is None:
        if required:
            raise InputError("--realise needs --period-bays N (the period of the profile in sleeper bays)")
        return None
    if args.period_bays < 1:
        raise InputError(f"--period-bays must be an integer >= 1, got {args.period_bays}")
    spacing = check_positive("--sleeper-spacing", args.sleeper_spacing, "m")
    return args.period_bays * spacing


def run(args: argparse.Namespace) -> int:
    """Execute ``fourail roughness`` (exit status 0)."""
    if args.analyse is not None:
        if args.realise:
            raise InputError("--analyse and --realise cannot be combined")
        x, z = read_profile_csv(args.analyse)
        period = _period(args, required=False)
        if period is None:
            # One period sampled without its end point: P = n * dx.
            period = x.size * (x[-1] - x[0]) / (x.size - 1)
        elif not math.isclose(period, x.size * (x[1] - x[0]), rel_tol=1e-6):
            raise InputError(
                f"--period-bays {args.period_bays} x {args.sleeper_spacing:g} m = {period:g} m does not match "
                f"the profile's {x.size} samples spaced {x[1] - x[0]:g} m"
            )
        spectrum = analyse_profile(x, z, period, source=f"band levels of {args.analyse}")
        print(_spectrum_json(spectrum, getattr(args, "command_line", None)) if args.json else _spectrum_table(spectrum))
        return 0

    if args.preset is not None:
        spectrum = load_spectrum_preset(args.preset)
    elif args.file is not None:
        spectrum = RoughnessSpectrum.from_csv(args.file)
    else:
        raise InputError(
            "give --preset NAME, --file SPECTRUM.csv or --analyse PROFILE.csv "
            f"(presets: {', '.join(available_spectrum_presets())})"
        )

    if not args.realise:
        for name in ("out", "seed", "samples"):
            if getattr(args, name) is not None:
                raise InputError(f"--{name} is used only with --realise")
        print(_spectrum_json(spectrum, getattr(args, "command_line", None)) if args.json else _spectrum_table(spectrum))
        return 0

    period = _period(args, required=True)
    if args.out is None:
        raise InputError("--realise needs --out PROFILE.csv (or a folder)")
    x, z = realise_profile(spectrum, period, n_samples=args.samples, seed=args.seed)
    seed = "unseeded" if args.seed is None else f"seed {args.seed}"
    rms = math.sqrt(float((z**2).mean()))
    target = check_out(args.out, FILES, "roughness")
    profile = str(target[1] / FILES[".csv"]) if target[0] == "dir" else args.out
    summary = {
        "profile": profile,
        "period_length_m": period,
        "n_samples": int(x.size),
        "sample_spacing_m": float(x[1] - x[0]),
        "rms_m": rms,
        "seed": args.seed,
    }
    line = getattr(args, "command_line", None)
    printed = printed_warnings(args)
    with write_out(args.out, FILES, "roughness", command_line=line, notes=lambda: list(printed)) as tmp:
        write_profile_csv(tmp / FILES[".csv"], x, z,
                          source=f"random-phase realisation of {spectrum.source or 'a spectrum'} "
                                 f"over {period:g} m ({seed})")
        (tmp / FILES[".json"]).write_text(json.dumps(with_inputs(summary, None, line), indent=2) + "\n")
    if args.json:
        print(json.dumps(with_inputs(summary, None, line)))
    else:
        print(
            f"wrote {profile}: {x.size} samples over {period:g} m "
            f"(spacing {x[1] - x[0]:.4g} m), z_rms = {rms * 1e6:.3f} um",
            file=sys.stdout,
        )
    return 0
