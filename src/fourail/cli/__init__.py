"""Command-line interface: ``fourail <command> ...``.

Each sub-command lives in its own module exposing ``add_parser(subparsers)``
(which registers the command and sets ``func``) and is listed in `_COMMANDS`.
"""

from __future__ import annotations

import argparse
import importlib
import sys

from ..validation import InputError

_COMMANDS = (
    "run",
    "sweep",
    "receptance",
    "roughness",
    "simulate",
    "crosscheck",
    "bands",
    "decay",
    "passby",
    "reproduce",
    "study",
)


def build_parser() -> argparse.ArgumentParser:
    """The parser of ``fourail`` with every sub-command.

    Returns
    -------
    argparse.ArgumentParser
    """
    parser = argparse.ArgumentParser(
        prog="fourail",
        description="Wheels rolling on a periodically supported rail: the Fourier-series method.",
    )
    from .. import __version__

    parser.add_argument("--version", action="version", version=f"fourail {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for name in _COMMANDS:
        importlib.import_module(f"{__name__}.{name}").add_parser(sub)
    return parser


def _non_interactive_plots() -> None:
    """The command line only writes PNG files: matplotlib's Agg backend, chosen before any figure."""
    import os

    if "matplotlib" in sys.modules:
        import matplotlib

        matplotlib.use("Agg")
    else:
        os.environ["MPLBACKEND"] = "Agg"  # read by matplotlib when it is imported


def main(argv: list[str] | None = None) -> int:
    """Run ``fourail <command> ...``.

    Parameters
    ----------
    argv : list of str, optional
        The arguments (default ``sys.argv[1:]``).

    Returns
    -------
    int
        Exit status: 0 on success, 2 on bad input, 1 on a closed pipe, 130 on interrupt.
    """
    _non_interactive_plots()
    parser = build_parser()
    args = parser.parse_args(argv)
    if not getattr(args, "func", None):
        parser.print_help()
        return 2
    try:
        return int(args.func(args) or 0)
    except InputError as exc:
        print(f"fourail: error: {exc}", file=sys.stderr)
        return 2
    except BrokenPipeError:
        # output piped into a program that stopped reading (e.g. head)
        import os

        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        return 1
    except KeyboardInterrupt:
        print("fourail: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
