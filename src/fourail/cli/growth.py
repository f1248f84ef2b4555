"""``fourail growth``: roughness growth by wear — rates of the linearised map and the nonlinear evolution."""

from __future__ import annotations

import argparse
import time
from typing import Any

from .common import CASE_HELP, out_help, out_target, parse_floats, print_json, progress, wanted, with_inputs, write_out

#: Shortest default period [bays] of the growth computation (``[wear] period_bays`` not given).
MIN_DEFAULT_PERIOD_BAYS = 20

#: The file ``fourail growth --out FILE.<suffix>`` writes, per suffix.
FILES = {".json": "growth.json", ".csv": "growth_rates.csv", ".png": "growth_rates.png"}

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
    """Register ``growth`` on the ``fourail`` sub-command parser.

    Parameters
    ----------
    sub : argparse._SubParsersAction
        The sub-command parsers.
    """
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
    p.add_argument("--json", action="store_true", help="print the result as JSON on stdout")
    p.add_argument("--out", metavar="DIR|FILE", help=out_help(FILES))
    p.set_defaults(func=main)


def _model(case: Any) -> tuple[Any, str]:
    from ..growth.model import GrowthModel
    from ..validation import InputError

    setup = case.growth
    L = case.track.sleeper_spacing
    Nr = case.roughness.period_bays(L)
    # default: the roughness's period, made at least MIN_DEFAULT_PERIOD_BAYS long (a smooth or
    # sleeper-periodic rail would otherwise give the sleeper harmonics L/k only)
    N = setup.period_bays or Nr * -(-MIN_DEFAULT_PERIOD_BAYS // Nr)
    if N % Nr:
        raise InputError(f"wear.period_bays = {N} must be a multiple of the roughness period ({Nr} bays)")
    model = GrowthModel(case.track, setup.traffic, setup.wear, N, case.harmonics, rtol=case.rtol,
                        extra_segments=case.extra_segments)
    return model, setup.linearisation


def main(args: argparse.Namespace) -> int:
    """Run ``fourail growth``.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed options.

    Returns
    -------
    int
        Exit status 0.
    """
    from ..errors import warnings_json
    from ..growth.evolution import evolve
    from ..growth.rates import growth_rates
    from ..io.case import load_case
    from ..progress import progress_callback
    from ..validation import InputError

    t0 = time.perf_counter()
    out_target(args.out, FILES, "growth")  # before the computation
    case = load_case(args.case, harmonics=args.harmonics)
    if not args.passes >= 0 or args.passes == float("inf"):
        raise InputError(f"--passes must be a finite number >= 0, got {args.passes!r}")
    at = [args.passes / 10, args.passes / 3, args.passes]
    if args.at is not None:
        at = [float(v) for v in parse_floats("--at", args.at)]
        if min(at) < 0 or max(at) > args.passes:
            raise InputError(f"--at must lie in 0..--passes = {args.passes:g} axle passes, got {args.at!r}")
    model, about = _model(case)
    progress(f"growth: {len(model.traffic)} traffic entr{'y' if len(model.traffic) == 1 else 'ies'}, "
             f"N = {model.period_bays} bays, K = {model.harmonics}, {model.wear!r}")
    rates = growth_rates(model, about=about)
    out: dict[str, Any] = {"title": case.title, **rates.to_dict()}
    evo = None
    if not args.rates:
        cycles = args.passes / model.axles_per_cycle
        apc = model.axles_per_cycle
        report, close = progress_callback(True, "growth", 1.0)
        try:
            evo = evolve(model, case.roughness, cycles, args.updates,
                         outputs=[0.0, *(min(p / apc, cycles) for p in at)], progress=report)
        finally:
            close()
        d = evo.to_dict()
        out["evolution"] = d["evolution"]
        out["mean_wear_mm_per_million_passes"] = d["mean_wear_mm_per_million_passes"]
        out["warnings"] = d["warnings"]
    else:
        out["warnings"] = warnings_json(())
    out["timing_s"] = {**rates.timing_s, **({"evolution": evo.timing_s} if evo else {}),
                       "total": time.perf_counter() - t0}
    out = with_inputs(out, case, getattr(args, "command_line", None))
    _write(args, case, rates, evo, out)
    if args.json:
        print_json(out)
        return 0
    _print(rates, evo)
    return 0


def _write(args: argparse.Namespace, case: Any, rates: Any, evo: Any, out: dict) -> None:
    if not args.out:
        return
    import json

    from .. import plotting
    from ..export import write_text

    line = getattr(args, "command_line", None)
    with write_out(args.out, FILES, "growth", case=case, command_line=line) as tmp:
        rates.to_csv(tmp / "growth_rates.csv")
        if wanted(tmp, "growth_rates.png"):
            plotting.save(rates.plot().figure, tmp / "growth_rates.png")
        if evo is not None:
            evo.to_csv(tmp / "growth_spectra.csv")
            evo.profiles_to_csv(tmp / "growth_profiles.csv")
            if wanted(tmp, "growth_spectra.png"):
                plotting.save(evo.plot().figure, tmp / "growth_spectra.png")
        write_text(tmp / "growth.json", json.dumps(out, indent=2, allow_nan=False) + "\n")
    progress(f"wrote growth results to {args.out}")


def _print(rates: Any, evo: Any) -> None:
    f = rates.fastest()
    print(repr(rates))
    print(f"fastest growth: {f['rate_db_per_million_passes']:.3g} dB per 10^6 axle passes at "
          f"{f['wavelength_m'] * 1e3:.4g} mm ({f['frequency_hz']:.4g} Hz at {rates.speed:g} m/s)")
    print(f"mean wear: {rates.mean_wear_mm_per_million_passes:.4g} mm per 10^6 axle passes")
    if evo is not None:
        print(repr(evo))
        for w in evo.warnings():
            print(f"warning: {w}")
