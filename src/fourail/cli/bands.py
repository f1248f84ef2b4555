"""``fourail bands``: force levels in 1/3-octave bands and the total effective roughness of a case."""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

from ..errors import ContactLossWarning, TruncationWarning, WarningMessage, issue, warnings_json
from .common import CASE_HELP, out_help, out_target, print_json, progress, with_inputs, write_out

#: The file ``fourail bands --out FILE.<suffix>`` writes, per suffix.
FILES = {".json": "bands.json", ".csv": "force_bands.csv", ".png": "force_bands.png"}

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


def add_parser(sub: argparse._SubParsersAction) -> argparse.ArgumentParser:
    """Register ``bands`` on the ``fourail`` sub-command parser.

    Parameters
    ----------
    sub : argparse._SubParsersAction
        The sub-command parsers.

    Returns
    -------
    argparse.ArgumentParser
        The parser of ``bands``.
    """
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
    p.add_argument("--json", action="store_true", help="print JSON on stdout")
    p.add_argument("--out", metavar="DIR|FILE", help=out_help(FILES))
    p.set_defaults(func=main)
    return p


def load_band_case(path: str | None, speed: float | None = None, harmonics: int | None = None) -> tuple:
    """Read a case file with its roughness realisations and contact filter.

    Parameters
    ----------
    path : str or None
        The TOML case file (None: the embedded default case).
    speed : float, optional
        Overrides ``[motion] speed`` [m/s].
    harmonics : int, optional
        Overrides ``[solver] harmonics``.

    Returns
    -------
    case : Case
        Its own ``roughness`` is the first realisation.
    roughnesses : list of Roughness
        The roughness realisations (contact-filtered).
    contact_filter : ContactFilter or None
    """
    from ..io.case import load_case
    from ..io.roughness_table import case_contact_filter

    case = load_case(path, speed=speed, harmonics=harmonics)
    filt = case_contact_filter(case.spec, case.wheels)  # the resolved tables: also for a case read from an output
    return case, list(case.roughness_realisations), filt


def _force_rows(force, stats) -> list[dict[str, Any]]:
    """One realisation: ``level_db`` per band; several: ``mean_db``, ``std_db``, ``min_db``, ``max_db``."""
    return force[0].to_dict()["bands"] if len(force) == 1 else stats.to_dict()["bands"]


def main(args: argparse.Namespace) -> int:
    """Run ``fourail bands``.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed options.

    Returns
    -------
    int
        Exit status 0.
    """
    from ..bands import FORCE_LEVEL_CONVENTION
    from ..results import bands
    from ..solver import InteractionSolver, solve_realisations
    from ..validation import InputError

    out_target(args.out, FILES, "bands")  # before the computation
    case, roughnesses, filt = load_band_case(args.case, args.speed, args.harmonics)
    wheel = args.wheel
    if not (0 <= wheel < len(case.wheels)):
        raise InputError(f"--wheel must be in 0..{len(case.wheels) - 1} (wheels from 0 in [[wheels]] order), "
                         f"got {args.wheel}")
    R = len(roughnesses)
    if not args.json:
        progress(f"solving: {len(case.wheels)} wheel(s) at {case.speed:g} m/s, K = {case.harmonics}, "
                 f"{R} roughness realisation{'s' if R > 1 else ''} ...")
    solver = InteractionSolver(case.track, case.wheels, case.speed, case.harmonics,
                               rtol=case.rtol, extra_segments=case.extra_segments)
    results = solve_realisations(solver, roughnesses)
    complete = not args.all_bands
    force = [bands.force_bands(r, wheel, complete=complete) for r in results]
    stats = bands.force_band_statistics(force)
    # Realisations of one spectrum share their band levels (only the phases are
    # random), so the actual roughness is averaged in energy for generality.
    effs = [bands.effective_roughness(r, wheel, complete=complete) for r in results]
    eff = effs[0] if R == 1 else bands.mean_effective_roughness(effs)
    warnings = list(case.notes) + [issue(w) for w in _warnings(results)]  # printed once by `fourail.cli.main`
    listed = force[0] if R == 1 else stats

    summary = {
        "title": case.title,
        "speed_m_s": case.speed,
        "wheel": wheel,
        "position_m": case.wheels[wheel].position,
        "harmonics": case.harmonics,
        "period_bays": results[0].period_bays,
        "realisations": R,
        "contact_filter": None if filt is None else {
            "model": filt.model, "half_length_m": filt.half_length, "weighting": filt.weighting,
            "half_width_m": filt.half_width, "alpha": filt.alpha, "source": filt.source,
        },
        "force_level_convention": FORCE_LEVEL_CONVENTION,
        "force_bands": _force_rows(force, stats),
        "omitted_force_bands": listed.omitted_dicts(),
        "omitted_force_bands_note": listed.omitted_note(),
        "effective_roughness": eff.to_dict()["bands"],
        "omitted_effective_roughness_bands": eff.to_dict()["omitted_bands"],
        "warnings": warnings_json(warnings),
    }
    line = getattr(args, "command_line", None)
    summary = with_inputs(summary, case, line)
    if args.out:
        import json

        with write_out(args.out, FILES, "bands", case=case, command_line=line, notes=warnings) as tmp:
            (tmp / "bands.json").write_text(json.dumps(summary, indent=2, allow_nan=False) + "\n")
            _write_outputs(tmp, force, stats, eff, case.title or None)
        if not args.json:
            progress(f"wrote band levels to {args.out}")
    if args.json:
        print_json(summary)
    else:
        print(_text(summary, filt))
    return 0


def _warnings(results, convergence_tol: float = 0.01) -> list[str]:
    """Loss of contact in any realisation; truncation check on the first one (`InteractionResult.warnings`)."""
    out = []
    R = len(results)
    for i, r in enumerate(results, start=1):
        where = f"realisation {i}, " if R > 1 else ""
        out += [WarningMessage(where + m, ContactLossWarning)
                for m in r.warnings(convergence_tol=convergence_tol) if m.category is ContactLossWarning]
    out += [m for m in results[0].warnings(convergence_tol=convergence_tol) if m.category is TruncationWarning]
    return out


def _write_outputs(folder: Path, force, stats, eff, title: str | None = None) -> None:
    from .. import plotting

    bands = force[0] if len(force) == 1 else stats
    bands.to_csv(folder / "force_bands.csv")
    from .common import wanted

    if wanted(folder, "force_bands.png"):
        plotting.save(bands.plot(title=title), folder / "force_bands.png")
    eff.to_csv(folder / "effective_roughness.csv")
    if wanted(folder, "effective_roughness.png"):
        plotting.save(eff.plot(title=title), folder / "effective_roughness.png")


def _fmt(v: float | None, width: int = 8) -> str:
    return f"{'-':>{width}}" if v is None else f"{v:{width}.2f}"


def _text(s: dict[str, Any], filt) -> str:
    lines = []
    if s["title"]:
        lines.append(s["title"])
    lines.append(
        f"speed {s['speed_m_s']:g} m/s, wheel {s['wheel']} (a = {s['position_m']:g} m), K = {s['harmonics']}, "
        f"roughness period N = {s['period_bays']} bays, {s['realisations']} realisation"
        f"{'s' if s['realisations'] > 1 else ''}"
    )
    lines.append(f"contact filter: {'none' if filt is None else f'{filt.model}, {filt.source}'}")
    lines.append("")
    lines.append("dynamic wheel/rail force, 1/3-octave band levels of the rms [dB re 1 N]")
    many = s["realisations"] > 1
    head = f"{'band [Hz]':>10} {'mean' if many else 'level':>8}"
    lines.append(head + (f" {'s.d.':>6} {'min':>8} {'max':>8}" if many else ""))
    rows = [(b["nominal_hz"], b) for b in s["force_bands"]]
    rows += [(b["nominal_hz"], None) for b in s["omitted_force_bands"]]
    reasons = {b["nominal_hz"]: b for b in s["omitted_force_bands"]}
    for nominal, b in sorted(rows, key=lambda r: r[0]):
        if b is None:
            o = reasons[nominal]
            why = o["reason"] + (f", {o['level_db']:.1f} dB" if o["level_db"] is not None else "")
            lines.append(f"{nominal:>10g} {'-':>8}  ({why}: no level)")
            continue
        row = f"{nominal:>10g} {_fmt(b['mean_db'] if many else b['level_db'])}"
        if many:
            row += f" {_fmt(b['std_db'], 6)} {_fmt(b['min_db'])} {_fmt(b['max_db'])}"
        lines.append(row)
    if s["omitted_force_bands"]:
        from ..results.band_forces import LEVEL_FLOOR_DB

        lines.append(f"  (-: empty = no solved component in the band; below floor = more than {LEVEL_FLOOR_DB:g} dB "
                     "below the largest band, numerical noise)")
    lines.append("")
    lines.append("total effective roughness = actual (+) equivalent to the moving axle load [dB re 1 um]")
    lines.append(f"{'band [cm]':>10} {'f [Hz]':>8} {'total':>8} {'actual':>8} {'equiv.':>8}")
    from ..bands import band_label

    rows = [(b["wavelength_m"], b) for b in s["effective_roughness"]]
    rows += [(b["wavelength_m"], None) for b in s["omitted_effective_roughness_bands"]]
    for lam, b in sorted(rows, key=lambda r: -r[0]):
        head = f"{band_label(lam):>10} {s['speed_m_s'] / lam:8.1f}"
        if b is None:
            lines.append(f"{head} {'-':>8}  (empty: no roughness line in the band)")
            continue
        lines.append(f"{head} {_fmt(b['level_db'])} {_fmt(b['actual_db'])} {_fmt(b['equivalent_db'])}")
    if s["warnings"]:
        n = len(s["warnings"])
        lines.append("")
        lines.append(f"{n} warning{'s' if n > 1 else ''} (printed on standard error)")
    return "\n".join(lines)
