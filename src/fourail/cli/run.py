"""``fourail run``: solve a case (the embedded default case without arguments)."""

from __future__ import annotations

import json
import time
from typing import Any, Callable

from ..errors import InputDroppedWarning, issue
from .common import CASE_HELP, out_help, out_target, print_json, progress, with_inputs, write_out

#: The file ``fourail run --out FILE.<suffix>`` writes, per suffix.
FILES = {".json": "result.json", ".csv": "spectrum.csv", ".png": "force_spectrum.png"}
#: Components listed per wheel in the text table.
LISTED = 8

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
    """Register ``run`` on the ``fourail`` sub-command parser.

    Parameters
    ----------
    sub : argparse._SubParsersAction
        The sub-command parsers.
    """
    import argparse

    p = sub.add_parser(
        "run", help="solve a wheel/rail interaction case",
        description="Solve the steady-state wheel/rail interaction of a case file by the Fourier-series method.",
        epilog=EPILOG, formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.add_argument("case", nargs="?", help=CASE_HELP + " (default: the embedded default case)")
    p.add_argument("--speed", type=float, help="running speed [m/s], overrides [motion] speed")
    p.add_argument("--harmonics", type=int, help="truncation K, overrides [solver] harmonics")
    p.add_argument("--json", action="store_true", help="print the result as JSON on stdout")
    p.add_argument("--out", metavar="DIR|FILE", help=out_help(FILES))
    p.add_argument("--existence", action="store_true",
                   help="also run the existence/uniqueness check of Eq. (32) over sigma in [0, 1)")
    p.set_defaults(func=main)


def solve_case(case: Any, *, existence: bool = False,
               report: Callable[[str], None] | None = None) -> tuple[Any, list[str], dict[str, float]]:
    """Solve `case`.

    Parameters
    ----------
    case : fourail.io.Case
        The case.
    existence : bool
        Also run the existence/uniqueness check of Eq. (32).
    report : callable, optional
        Called with a status message once the input has been validated.

    Returns
    -------
    result : InteractionResult
    warnings : list of str
    timing : dict
        Wall seconds: ``receptances``, ``solve`` and ``total``.
    """
    from ..solver.interaction import InteractionSolver

    t0 = time.perf_counter()
    solver = InteractionSolver(case.track, case.wheels, case.speed, case.harmonics,
                               rtol=case.rtol, extra_segments=case.extra_segments)
    if report is not None:
        report(f"solving: {len(case.wheels)} wheel(s) at {case.speed:g} m/s, K = {case.harmonics} ...")
    result = solver.solve(case.roughness, check_existence=existence)
    warnings = list(case.notes) + result.warnings(check_existence=existence)
    if case.timedomain:
        keys = ", ".join(k for k, _ in case.timedomain)
        warnings.append(issue(
            f"[timedomain] ({keys}) is used by fourail simulate and crosscheck only; fourail run ignores it",
            InputDroppedWarning))
    total = time.perf_counter() - t0
    timing = {
        "receptances": solver.timing["receptances"],
        "solve": solver.timing["solve"],
        "total": total,
    }
    return result, warnings, timing


def summary_text(case: Any, result: Any, warnings: list[str]) -> str:
    """The text table of ``fourail run``.

    Parameters
    ----------
    case : fourail.io.Case
        The case (for its title).
    result : InteractionResult
        Its solution.
    warnings : list of str
        Warnings to list at the end.

    Returns
    -------
    str
    """
    lines = []
    if case.title:
        lines.append(case.title)
    lines.append(
        f"speed {result.speed:g} m/s, sleeper-passing frequency {result.sleeper_passing_frequency:.4g} Hz, "
        f"roughness period N = {result.period_bays} bays, K = {result.harmonics}"
    )
    if result.existence is not None:
        lines.append(existence_text(result.existence))
    for l, w in enumerate(result.wheels):
        pmin, pmax = result.force_extremes(l)
        lines.append("")
        lines.append(f"wheel {l}: position {w.position:g} m, static load {w.static_load:.6g} N")
        lines.append(f"  force min {pmin:.6g} N, max {pmax:.6g} N")
        every = result.components(l)
        comps = sorted(every, key=lambda c: -c.amplitude_n)[:LISTED]
        comps.sort(key=lambda c: c.frequency_hz)
        shown = f"the {len(comps)} largest of {len(every)}" if len(comps) < len(every) else f"all {len(every)}"
        lines.append(f"  {shown} components (single-sided amplitude 2|P|); all in spectrum.csv (--out) or --json")
        lines.append(f"  {'frequency [Hz]':>15} {'amplitude [N]':>14} {'% of static':>12} {'phase [rad]':>12}")
        for c in comps:
            lines.append(
                f"  {c.frequency_hz:15.4f} {c.amplitude_n:14.6g} {100 * c.amplitude_n / w.static_load:12.4f} "
                f"{c.phase_rad:12.4f}"
            )
    if warnings:
        lines.append("")
        lines.append(f"{len(warnings)} warning{'s' if len(warnings) > 1 else ''} (printed on standard error)")
    return "\n".join(lines)


def existence_text(existence: dict[str, Any]) -> str:
    """The outcome of the existence/uniqueness check (paper Eq. 32) in one line.

    Parameters
    ----------
    existence : dict
        `InteractionResult.existence`.

    Returns
    -------
    str
    """
    from ..results.interaction import ILL_CONDITIONED

    worst = existence["worst_condition_number"]
    n = len(existence["sigma"])
    verdict = ("passed: the periodic solution exists and is unique" if worst <= ILL_CONDITIONED
               else "FAILED: ill-conditioned, the periodic solution may not be unique")
    return (f"existence/uniqueness check (Eq. 32) over {n} values of sigma in [0, 1): {verdict} "
            f"(worst condition number {worst:.3g}, limit {ILL_CONDITIONED:.0e})")


def result_document(case: Any, result: Any, warnings: list[str], timing: dict[str, float],
                    command_line: str | None = None) -> dict[str, Any]:
    """The ``--json`` document and ``result.json`` of ``fourail run``: inputs, result and checks.

    Parameters
    ----------
    case : fourail.io.Case
        The case (its resolved tables become ``case``).
    result : InteractionResult
        Its solution.
    warnings : list of str
        The warnings.
    timing : dict
        Wall seconds.
    command_line : str, optional
        Recorded as ``command``.

    Returns
    -------
    dict
        ``fourail_version``, ``command``, ``case``, then `InteractionResult.to_dict`,
        ``existence`` (when checked: ``passed``, ``worst_condition_number``,
        ``limit`` and the per-sigma values) and ``timing_s``.
    """
    from ..export import jsonable
    from ..results.interaction import ILL_CONDITIONED

    doc = dict(result.to_dict(warnings=warnings))
    if result.existence is not None:
        ex = result.existence
        doc["existence"] = jsonable({"passed": ex["worst_condition_number"] <= ILL_CONDITIONED,
                                     "limit": ILL_CONDITIONED, **ex})
    doc["timing_s"] = timing
    return with_inputs(doc, case, command_line)


def write_outputs(folder: Any, case: Any, result: Any, warnings: list[str], timing: dict[str, float]) -> None:
    """Write the standard files of a run into `folder`.

    ``result.json`` (the ``--json`` document), ``spectrum.csv``,
    ``history.csv`` (over the roughness period) and
    ``equivalent_roughness.csv`` (the tables of `InteractionResult.table`, in
    the self-describing header of `fourail.export`), and three PNG plots.

    Parameters
    ----------
    folder : Path
        The (temporary) output folder.
    case : fourail.io.Case
        The case.
    result : InteractionResult
        Its solution.
    warnings : list of str
        The warnings listed in ``result.json``.
    timing : dict
        Wall seconds listed in ``result.json``.
    """
    from .. import plotting

    (folder / "result.json").write_text(json.dumps(result_document(case, result, warnings, timing), indent=2) + "\n")
    result.to_csv(folder / "spectrum.csv", "spectrum")
    result.to_csv(folder / "history.csv", "history", bays=result.period_bays)
    result.to_csv(folder / "equivalent_roughness.csv", "equivalent_roughness")
    from .common import wanted

    title = case.title or None
    for name, kind, options in (("force_spectrum.png", "spectrum", {}),
                                ("position_history.png", "history", {"bays": result.period_bays}),
                                ("equivalent_roughness.png", "equivalent_roughness", {})):
        if wanted(folder, name):
            plotting.save(result.plot(kind=kind, title=title, **options), folder / name)


def main(args: Any) -> int:
    """Run ``fourail run``.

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

    out_target(args.out, FILES, "run")  # before the computation
    case = load_case(args.case, speed=args.speed, harmonics=args.harmonics)
    result, warnings, timing = solve_case(case, existence=args.existence,
                                          report=None if args.json else progress)
    # the warnings were issued by the solver; `fourail.cli.main` prints each once on stderr
    line = getattr(args, "command_line", None)
    if args.out:
        with write_out(args.out, FILES, "run", case=case, command_line=line, notes=warnings) as tmp:
            write_outputs(tmp, case, result, warnings, timing)
        if not args.json:
            progress(f"wrote results to {args.out}")
    if args.json:
        print_json(result_document(case, result, warnings, timing, line))
    else:
        print(summary_text(case, result, warnings))
    return 0
