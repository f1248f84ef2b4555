"""``fourail simulate``: time-domain simulation of a case (default: that of ``fourail run``, viscous damping)."""

from __future__ import annotations

import argparse
from typing import Any

from .common import CASE_HELP, add_output_options, check_out, error_line, finish, progress

EXAMPLES = """\
examples:
  fourail simulate                        paper wheel, 40 m/s, smooth rail, linear contact
  fourail simulate case.toml --contact hertz --json
  fourail simulate --speed 80 --out results/

case file: as for `fourail run`, plus the [timedomain] table. Damping other
than "viscous" is replaced by "viscous" k(1 + i eta f/f_ref) with the case's
reference frequency ([track] damping_reference_frequency, default 1000 Hz): the
two agree only at f_ref. The result says so (a DampingConversionWarning in the
JSON, the CSV header, the figure title and the printed output).

--out DIR writes timedomain_history.csv, timedomain_harmonics.json and
contact_force.png into DIR; --out FILE.csv, FILE.json or FILE.png only that file.

  [timedomain]  elements_per_bay, max_frequency [Hz], steps_per_period, lead_in_time [s],
                fine_lead_in_time [s], lead_in_max_frequency [Hz], margin_bays, absorbing_bays,
                periods, harmonics, contact ("linear" or "hertz")

--speed, --contact and --harmonics replace the case's [motion] speed and
[timedomain] contact and harmonics; the outputs carry the case with the values
used, so `fourail simulate out/timedomain_harmonics.json` repeats the run.
"""


def add_parser(subparsers: Any) -> None:
    """Register ``simulate`` on the ``fourail`` sub-command parser."""
    from ..timedomain.history import Simulation

    p = subparsers.add_parser(
        "simulate",
        help="time-domain simulation (finite elements, Newmark) of wheels rolling over the track",
        description=(
            "Simulate wheels rolling at constant speed over the discretely supported rail with an "
            "independent finite-element time-domain model, and print the wheel/rail force harmonics "
            "over whole periods of the steady state (time origin: each wheel at its position)."
        ),
        epilog=EXAMPLES,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.add_argument("case", nargs="?", help=CASE_HELP + "; default: the paper's single wheel")
    p.add_argument("--contact", choices=("linear", "hertz"),
                   help="contact law (default: [timedomain] contact, else linear)")
    add_output_options(p, Simulation.FILES)
    p.add_argument("--speed", type=float, metavar="C", help="wheel speed [m/s], overrides [motion] speed")
    p.add_argument(
        "--harmonics", type=int, metavar="K",
        help="number of harmonics of the fundamental to report (default: up to max(8 c/L, 1.5 times the "
        "highest roughness frequency))",
    )
    p.set_defaults(func=main)


def main(args: argparse.Namespace) -> int:
    """Run ``fourail simulate``; exit 1 when the time-domain run stops."""
    from ..io.case import load_case
    from ..timedomain import SimulationError
    from ..timedomain.history import Simulation
    from ..workflows import simulate

    check_out(args.out, Simulation.FILES, "simulate")  # before the computation
    given = {k: v for k, v in (("contact", args.contact), ("harmonics", args.harmonics)) if v is not None}
    case = load_case(args.case, speed=args.speed, overrides={"timedomain": given} if given else None)
    try:
        sim = simulate(case, report=progress, progress=True)
    except SimulationError as exc:
        error_line(str(exc))
        return 1
    return finish(args, sim)
