"""Command line ``fourail <command> ...``: each command module of `_COMMANDS` has ``add_parser(subparsers)``."""

from __future__ import annotations

import argparse
import contextlib
import importlib
import re
import sys

from ..errors import InputError
from .common import error_line, one_line

_COMMANDS = (
    "run",
    "sweep",
    "receptance",
    "roughness",
    "simulate",
    "crosscheck",
    "bands",
    "decay",
    "growth",
    "passby",
    "noise",
    "reproduce",
    "study",
)


#: What argparse takes for a negative number rather than an option: ``-3``, ``-0.5``, ``-1e6``, ``-inf`` (its own
#: rule knows no exponent, so ``--passes -1e6`` would be "expected one argument" instead of the option's check).
NEGATIVE_NUMBER = re.compile(r"^-(?:(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?|inf(?:inity)?|nan)$", re.IGNORECASE)


class _Parser(argparse.ArgumentParser):
    """`argparse.ArgumentParser` whose error message stays one line whatever the arguments it echoes."""

    def error(self, message: str):
        self.print_usage(sys.stderr)
        self.exit(2, f"{self.prog}: error: {one_line(message)}\n")


def build_parser() -> argparse.ArgumentParser:
    """The parser of ``fourail`` with every sub-command."""
    parser = _Parser(
        prog="fourail",
        description="Wheels rolling on a periodically supported rail: the Fourier-series method.",
    )
    from .. import __version__

    parser.add_argument("--version", action="version", version=f"fourail {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for name in _COMMANDS:
        importlib.import_module(f"{__name__}.{name}").add_parser(sub)
    for p in (parser, *sub.choices.values()):
        p._negative_number_matcher = NEGATIVE_NUMBER  # a negative value reaches the option's own check
    return parser


def _non_interactive_plots() -> None:
    """The command line only writes PNG files: matplotlib's Agg backend, chosen before any figure."""
    import os

    if "matplotlib" in sys.modules:
        import matplotlib

        matplotlib.use("Agg")
    else:
        os.environ["MPLBACKEND"] = "Agg"  # read by matplotlib when it is imported


@contextlib.contextmanager
def _warnings_once():
    """Print each `FourailWarning` of a command once, as ``fourail: warning: <text>`` on stderr.

    Yields the list of the warnings printed (`WarningMessage`, in order): the command writes them into its files.
    """
    import warnings

    from ..errors import FourailWarning, WarningMessage

    printed: list[WarningMessage] = []
    shown = warnings.showwarning

    def show(message, category, filename, lineno, file=None, line=None):
        if isinstance(category, type) and issubclass(category, FourailWarning):
            text = str(message)
            if text not in printed:
                printed.append(WarningMessage(text, category))
                print(f"fourail: warning: {text}", file=sys.stderr, flush=True)
            return
        shown(message, category, filename, lineno, file, line)

    with warnings.catch_warnings():
        warnings.simplefilter("always", FourailWarning)
        warnings.showwarning = show
        yield printed


def main(argv: list[str] | None = None) -> int:
    """Run ``fourail <command> ...``; exit status 0, 2 on bad input, 1 on a closed pipe, 130 on interrupt."""
    _non_interactive_plots()
    import shlex

    from ..resources import keep_freed_memory

    keep_freed_memory()

    parser = build_parser()
    argv = sys.argv[1:] if argv is None else list(argv)
    args = parser.parse_args(argv)
    args.command_line = " ".join(["fourail", *(shlex.quote(str(a)) for a in argv)])
    if not getattr(args, "func", None):
        parser.print_help()
        return 2
    try:
        with _warnings_once() as printed:
            args.printed_warnings = printed  # every file the command writes lists them
            return int(args.func(args) or 0)
    except InputError as exc:
        error_line(str(exc))
        return 2
    except (FileNotFoundError, IsADirectoryError, NotADirectoryError, PermissionError) as exc:
        # a file named on the command line that cannot be read or written
        name = f" {exc.filename}" if exc.filename else ""
        error_line(f"cannot access{name}: {exc.strerror or exc}")
        return 2
    except BrokenPipeError:
        # output piped into a program that stopped reading (e.g. head)
        import os

        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        return 1
    except KeyboardInterrupt as exc:
        # one line: what was kept and how to continue, where the command knows (study, reproduce)
        hint = getattr(exc, "hint", "")
        start = "\n" if sys.stderr.isatty() else ""  # after the terminal's ^C or a progress bar
        print(f"{start}fourail: interrupted" + (f"; {hint}" if hint else ""), file=sys.stderr, flush=True)
        return 130


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
