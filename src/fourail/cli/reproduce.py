"""``fourail reproduce``: the paper's figures and tables and the validation report."""

from __future__ import annotations

from pathlib import Path

EPILOG = """examples:
  fourail reproduce                         everything into ./reproduction (and docs/validation.md
                                            when run from the fourail repository)
  fourail reproduce --quick --out /tmp/r    reduced resolution, about a minute
  fourail reproduce --only fig4,table2      just Fig. 4 and Table 2
  fourail reproduce --crosscheck            include the time-domain cross-check in validation.md
  fourail reproduce --docs report.md        also write the validation report to report.md

targets: fig02 ... fig16 (fig2 = fig02), table2, table3, validation (needs every figure's numbers)
"""


def add_parser(sub) -> None:
    import argparse

    p = sub.add_parser(
        "reproduce", help="reproduce the reference paper's figures and tables",
        description="Compute and write every figure (figNN.png + figNN.csv) and table (tableN.csv/.md) of the "
                    "reference paper for its track and locomotive wheels, and validation.md, which puts each of "
                    "the paper's stated results next to the computed one. Progress goes to standard error.",
        epilog=EPILOG, formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.add_argument("--out", default="reproduction", help="output folder (default: ./reproduction)")
    p.add_argument("--only", help="comma-separated targets, e.g. fig4,fig9,table2 (default: all)")
    p.add_argument("--quick", action="store_true",
                   help="reduced resolution (K = 40, coarse sweeps, looser quadrature) for a quick look or a test")
    p.add_argument("--docs", help="also write the validation report to this file (default: docs/validation.md "
                                  "for a full run of every target from the repository root)")
    p.add_argument("--no-docs", action="store_true", help="do not write the validation report outside --out")
    p.add_argument("--crosscheck", action="store_true",
                   help="run the time-domain cross-check (fourail.timedomain) for the report, about a minute")
    p.set_defaults(func=main)


def _repository_docs() -> Path | None:
    """``docs/validation.md`` if the working directory is the fourail repository root."""
    here = Path.cwd()
    pyproject = here / "pyproject.toml"
    if (here / "docs").is_dir() and (here / "src" / "fourail").is_dir() and pyproject.is_file():
        if 'name = "fourail"' in pyproject.read_text():
            return here / "docs" / "validation.md"
    return None


def main(args) -> int:
    from ..reproduce import ReproductionSettings, parse_targets, reproduce
    from ..validation import InputError

    targets = parse_targets(args.only)
    if args.docs and args.no_docs:
        raise InputError("--docs and --no-docs exclude each other")
    docs = None
    if args.docs:
        if "validation" not in targets:
            raise InputError("--docs needs the validation target (drop --only or add 'validation' to it)")
        docs = Path(args.docs)
    elif not args.no_docs and not args.quick and args.only is None:
        docs = _repository_docs()
    settings = ReproductionSettings.reduced() if args.quick else ReproductionSettings.full()
    out = Path(args.out)
    if out.exists() and not out.is_dir():
        raise InputError(f"--out {out} exists and is not a folder")
    result = reproduce(out, targets, settings, docs=docs, crosscheck=args.crosscheck)
    print(f"wrote {len(result['files'])} files to {out} in {result['seconds']:.0f} s"
          + (f"; validation report also in {docs}" if docs else ""))
    return 0
