"""``fourail reproduce``: the paper's figures and tables and the validation report."""

from __future__ import annotations

from pathlib import Path

#: Output folder when ``--out`` is not given (not a tracked folder of the repository).
DEFAULT_OUT = "reproduce-output"

EPILOG = f"""examples:
  fourail reproduce                         everything into ./{DEFAULT_OUT}
  fourail reproduce --quick --out /tmp/r    reduced resolution, about a minute
  fourail reproduce --only fig4,table2      just Fig. 4 and Table 2
  fourail reproduce --crosscheck            include the time-domain cross-check in validation.md
  fourail reproduce --crosscheck --docs docs/validation.md
                                            also write the validation report to docs/validation.md
                                            (how the repository's committed report is regenerated)

targets: fig02 ... fig16 (fig2 = fig02), table2, table3, validation (needs every figure's numbers)

Interrupted (Ctrl-C), it says which targets were written; `--only` with the
others computes only those (INCOMPLETE.txt marks the folder until a run ends).
"""


def add_parser(sub) -> None:
    """Register ``reproduce`` on the sub-command parsers `sub` of ``fourail``."""
    import argparse

    p = sub.add_parser(
        "reproduce", help="reproduce the reference paper's figures and tables",
        description="Compute and write every figure (figNN.png + figNN.csv) and table (tableN.csv/.md) of the "
                    "reference paper for its track and locomotive wheels, and validation.md, which puts each of "
                    "the paper's stated results next to the computed one. Progress goes to standard error.",
        epilog=EPILOG, formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.add_argument("--out", metavar="DIR", default=DEFAULT_OUT,
                   help=f"output folder (default: ./{DEFAULT_OUT}); the figures and tables are many files, so "
                        "--out is always a folder here")
    p.add_argument("--only", help="comma-separated targets, e.g. fig4,fig9,table2 (default: all)")
    p.add_argument("--quick", action="store_true",
                   help="reduced resolution (K = 40, coarse sweeps, looser quadrature) for a quick look or a test")
    p.add_argument("--docs", help="also write the validation report to this file (e.g. docs/validation.md); "
                                  "nothing is written outside --out without it")
    p.add_argument("--crosscheck", action="store_true",
                   help="run the time-domain cross-check (fourail.timedomain) for the report, about a minute")
    p.set_defaults(func=main)


def _written(out: Path, name: str, since: float) -> bool:
    """Whether the target `name` was written into `out` by the run that started at `since` (its last file)."""
    last = out / (f"{name}.png" if name.startswith("fig") else f"{name}.md")
    try:
        return last.stat().st_mtime >= since - 1.0
    except OSError:
        return False


def _continue_hint(args, out: Path, targets: list[str], since: float) -> str:
    """What an interrupted reproduction wrote and the command that does the rest."""
    done = [t for t in targets if _written(out, t, since)]
    rest = [t for t in targets if t not in done]
    line = getattr(args, "command_line", None) or "fourail reproduce"
    if args.only:  # the --only of the command line is replaced
        import shlex

        words = shlex.split(line)
        kept, skip = [], False
        for w in words:
            if skip:
                skip = False
                continue
            if w == "--only":
                skip = True
                continue
            if not w.startswith("--only="):
                kept.append(w)
        line = " ".join(shlex.quote(w) for w in kept)
    wrote = f"{', '.join(done)} written to {out}" if done else f"no target finished in {out}"
    again = f"{line} --only {','.join(rest)}"
    note = " (validation computes every figure's numbers again)" if "validation" in rest and len(rest) > 1 else ""
    return f"{wrote}; the rest with: {again}{note}"


def main(args) -> int:
    """Run ``fourail reproduce``."""
    from ..reproduce import ReproductionSettings, parse_targets, reproduce
    from ..errors import InputError

    targets = parse_targets(args.only)
    docs = None
    if args.docs:
        if "validation" not in targets:
            raise InputError("--docs needs the validation target (drop --only or add 'validation' to it)")
        docs = Path(args.docs)
    settings = ReproductionSettings.reduced() if args.quick else ReproductionSettings.full()
    from ..outputs import names_a_file

    out = Path(args.out)
    if out.exists() and not out.is_dir():
        raise InputError(f"--out {out} exists and is not a folder")
    if names_a_file(out):
        raise InputError(f"--out {out}: fourail reproduce writes many files; give a folder, not a {out.suffix} file")
    import time

    started = time.time()
    try:
        result = reproduce(out, targets, settings, docs=docs, crosscheck=args.crosscheck)
    except KeyboardInterrupt:
        from .common import Interrupted

        raise Interrupted(_continue_hint(args, out, targets, started)) from None
    from ..export import stamp_case
    from .common import printed_warnings

    for path in result["files"]:  # every warning printed, in every table (the command line too)
        if Path(path).suffix.lower() == ".csv":
            stamp_case(path, None, getattr(args, "command_line", None), notes=printed_warnings(args))
    print(f"wrote {len(result['files'])} files to {out} in {result['seconds']:.0f} s"
          + (f"; validation report also in {docs}" if docs else ""))
    return 0
