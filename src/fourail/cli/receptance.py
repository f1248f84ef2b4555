"""``fourail receptance``: stationary and moving-load receptances of the track."""

from __future__ import annotations

import math

import numpy as np

from .common import (CASE_HELP, frequency_grid, out_help, out_target, parse_floats, parse_orders, print_json,
                     progress, wanted, with_inputs, write_out)

#: The file ``fourail receptance --out FILE.<suffix>`` writes, per suffix.
FILES = {".json": "receptance.json", ".csv": "receptance.csv", ".png": "receptance.png"}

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
    """Register ``receptance`` on the ``fourail`` sub-command parser.

    Parameters
    ----------
    sub : argparse._SubParsersAction
        The sub-command parsers.
    """
    import argparse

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
    p.add_argument("--damping", choices=("hysteretic", "constant", "viscous"), help="override the damping convention")
    p.add_argument("--json", action="store_true", help="print JSON on stdout")
    p.add_argument("--out", metavar="DIR|FILE", help=out_help(FILES))
    p.add_argument("--plot", metavar="FILE.png", help="draw magnitude and phase to this PNG file (= --out FILE.png)")
    p.set_defaults(func=main)


def _track(args):
    from ..io.case import load_case

    # without a file: the default case, whose track is the preset 'paper'; --damping goes into the case
    # (and so into the resolved case the outputs carry)
    case = load_case(args.case, overrides={"track": {"damping": args.damping}} if args.damping else None)
    return case.track, case


def _stationary(args, track, f: np.ndarray, case=None) -> tuple:
    """JSON document, CSV columns and plot arguments of the stationary receptance."""
    from ..export import Column
    from ..receptance.stationary import stationary_receptance

    L = track.sleeper_spacing
    x = parse_floats("--positions", args.positions) if args.positions else np.array([0.0, 0.5 * L])
    alpha = stationary_receptance(track, 2 * math.pi * f, x, load_position=args.force_at)
    doc = {
        "frequency_hz": f.tolist(),
        "force_position_m": None if args.force_at is None else float(args.force_at),
        "curves": [
            {"position_m": float(xi), "real": alpha[:, i].real.tolist(), "imag": alpha[:, i].imag.tolist()}
            for i, xi in enumerate(x)
        ],
    }
    load = "the response point" if args.force_at is None else f"x = {args.force_at:g} m"
    cols = [Column("frequency_hz", f.tolist(), "Hz", "frequency")]
    for i, xi in enumerate(x):
        cols += [Column(f"real_x{i}_m_per_n", alpha[:, i].real.tolist(), "m/N",
                        f"real part of alpha at x = {xi:g} m, load at {load}"),
                 Column(f"imag_x{i}_m_per_n", alpha[:, i].imag.tolist(), "m/N",
                        f"imaginary part of alpha at x = {xi:g} m")]
    where = "" if args.force_at is None else f", load at {args.force_at:g} m"
    curves = {f"response at x = {xi:g} m{where}": alpha[:, i] for i, xi in enumerate(x)}
    title = "Stationary point receptance" if args.force_at is None else "Stationary transfer receptance"
    return doc, cols, {"curves": curves, "title": title}, alpha, x


def _moving(args, track, f: np.ndarray, case) -> tuple:
    """JSON document, CSV columns and plot arguments of the moving-load receptance (the case's [solver] rtol and
    extra_segments set the wavenumber quadrature)."""
    from ..export import Column
    from ..receptance.moving import moving_receptance
    from ..validation import InputError

    if args.force_at is not None:
        raise InputError("--force-at applies to stationary receptances (without --speed)")
    if args.positions:
        raise InputError("--positions applies to stationary receptances; with --speed use --offset")
    orders = parse_orders(args.orders)
    if not args.json:
        progress(f"moving-load receptances at {args.speed:g} m/s for {f.size} frequencies ...")
    r = moving_receptance(track, args.speed, 2 * math.pi * f, orders, args.offset, rtol=case.rtol,
                          extra_segments=case.extra_segments)
    doc = {"frequency_hz": f.tolist(), "speed_m_s": float(args.speed), "offset_m": float(args.offset),
           "orders": orders.tolist(), "real": r.real.tolist(), "imag": r.imag.tolist()}
    cols = [Column("frequency_hz", f.tolist(), "Hz", "frequency of the moving load")]
    for j, m in enumerate(orders):
        cols += [Column(f"real_r{m}_m_per_n", r[:, j].real.tolist(), "m/N", f"real part of r_m, m = {m}"),
                 Column(f"imag_r{m}_m_per_n", r[:, j].imag.tolist(), "m/N", f"imaginary part of r_m, m = {m}")]
    curves = {f"r_{m}": r[:, j] for j, m in enumerate(orders)}
    plot = {"curves": curves,
            "title": f"Moving-load quasi-receptance, {args.speed:g} m/s, offset d = {args.offset:g} m",
            "ylabel": "Moving-load receptance $|r_m|$ [m/N]"}
    return doc, cols, plot, r, orders


def main(args) -> int:
    """Run ``fourail receptance``.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed options.

    Returns
    -------
    int
        Exit status 0.
    """
    from ..validation import InputError

    if args.plot and args.out:
        raise InputError("give --out or --plot, not both (--plot FILE.png is --out FILE.png)")
    out = args.out or args.plot
    if args.plot and not str(args.plot).lower().endswith(".png"):
        raise InputError(f"--plot {args.plot}: give a .png file name (or --out DIR|FILE)")
    option = "--plot" if args.plot else "--out"
    out_target(out, FILES, "receptance", option)  # before the computation
    track, case = _track(args)
    f = frequency_grid(args)
    moving = args.speed is not None
    doc, cols, plot, values, where = (_moving if moving else _stationary)(args, track, f, case)
    line = getattr(args, "command_line", None)
    doc = with_inputs(doc, case, line)
    if args.json:
        print_json(doc)
    elif moving:
        print(f"speed {args.speed:g} m/s, offset d = {args.offset:g} m; |r_m| [m/N]")
        print(f"{'frequency [Hz]':>15}" + "".join(f"{'m=' + str(m):>14}" for m in where))
        for i, fi in enumerate(f):
            print(f"{fi:15.4f}" + "".join(f"{abs(v):14.4e}" for v in values[i]))
    else:
        head = "".join(f"  |alpha(x={xi:g} m)| [m/N]   phase [deg]" for xi in where)
        print(f"{'frequency [Hz]':>15}{head}")
        for i, fi in enumerate(f):
            row = "".join(f"  {abs(values[i, j]):22.6e} {math.degrees(np.angle(values[i, j])):13.2f}"
                          for j in range(where.size))
            print(f"{fi:15.4f}{row}")
    if out:
        import json

        from .. import plotting
        from ..export import write_csv

        with write_out(out, FILES, "receptance", case=case, command_line=line, option=option) as tmp:
            (tmp / "receptance.json").write_text(json.dumps(doc, indent=2, allow_nan=False) + "\n")
            write_csv(tmp / "receptance.csv", cols, title=plot["title"].lower(),
                      source="fourail receptance", notes=["time factor exp(+i omega t); displacement and load "
                                                          "positive downwards"])
            if wanted(tmp, "receptance.png"):
                plotting.save(plotting.plot_receptance(f, plot["curves"], title=plot["title"],
                                                       case_title=case.title if args.case else None,
                                                       **({"ylabel": plot["ylabel"]} if "ylabel" in plot else {})),
                              tmp / "receptance.png")
    return 0
