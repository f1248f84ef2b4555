"""Helpers shared by the sub-commands: parsing lists, JSON output, status lines, the end of a command."""

from __future__ import annotations

import json
import math
import sys
from typing import Any

import numpy as np

from ..outputs import check_out
from ..errors import InputError

__all__ = ["parse_floats", "parse_orders", "frequency_grid", "print_json", "warn", "progress", "CASE_HELP",
           "out_help", "add_output_options", "finish", "check_out", "printed_warnings", "Interrupted",
           "add_blas_threads_option", "blas_threads"]


class Interrupted(KeyboardInterrupt):
    """Ctrl-C during a command that can say how to continue: ``fourail: interrupted; <hint>``.

    Parameters
    ----------
    hint : str (one sentence: what was kept and the command that continues)
    """

    def __init__(self, hint: str) -> None:
        super().__init__(hint)
        self.hint = hint


def one_line(text: str) -> str:
    """`text` with its unprintable characters escaped, among them every one `str.splitlines` breaks at (an error
    message that echoes the user's input stays one line)."""
    text = str(text)
    if text.isprintable():
        return text
    return "".join(c if c.isprintable() else c.encode("unicode_escape").decode("ascii") for c in text)


def error_line(message: str) -> None:
    """Print ``fourail: error: <message>`` to stderr as one line."""
    print(f"fourail: error: {one_line(message)}", file=sys.stderr)


def add_blas_threads_option(p: Any) -> None:
    """``--blas-threads N`` of a command that runs many small tasks (sweep, study)."""
    p.add_argument("--blas-threads", type=int, default=1, dest="blas_threads", metavar="N",
                   help="BLAS threads of each task, in this process (--jobs 1) as in every worker (default 1: "
                        "the tasks are many small factorisations, which more threads slow on a busy machine; "
                        "0: leave the BLAS library's own setting)")


def blas_threads(args: Any) -> int | None:
    """The BLAS threads of ``--blas-threads`` (None for 0: the library's own setting), checked."""
    n = args.blas_threads
    if isinstance(n, bool) or not isinstance(n, int) or n < 0:
        raise InputError(f"--blas-threads must be an integer >= 0 (0: the BLAS library's own setting), got {n!r}")
    return n or None


def parse_floats(name: str, text: str) -> np.ndarray:
    """``"1,2.5,3"`` -> array; an error naming the option `name` otherwise."""
    try:
        vals = np.array([float(v) for v in text.split(",") if v.strip() != ""])
    except ValueError:
        raise InputError(f"{name} must be comma-separated numbers, got {text!r}") from None
    if vals.size == 0:
        raise InputError(f"{name} needs at least one value")
    if not np.all(np.isfinite(vals)):
        raise InputError(f"{name} must be finite numbers, got {text!r}")
    return vals


def parse_orders(text: str) -> np.ndarray:
    """``"-3:3"`` (inclusive range) or ``"0,1,5"`` -> integer array."""
    try:
        if ":" in text:
            a, b = text.split(":")
            lo, hi = int(a), int(b)
            if hi < lo:
                raise ValueError
            return np.arange(lo, hi + 1)
        return np.array([int(v) for v in text.split(",") if v.strip() != ""])
    except ValueError:
        raise InputError(f"--orders must be a range like -3:3 or integers like 0,1,2, got {text!r}") from None


#: Most points of a ``--fmin/--fmax/--points`` grid: the stationary receptance at so many frequencies takes some
#: 6 s (beyond, minutes); within it the memory check of each command refuses what it cannot hold.
MAX_GRID_POINTS = 100_000


def frequency_grid(args) -> np.ndarray:
    """Frequencies [Hz] from ``--frequencies`` or ``--fmin/--fmax/--points`` (log-spaced)."""
    if args.frequencies is not None:
        return parse_floats("--frequencies", args.frequencies)
    fmin, fmax, n = args.fmin, args.fmax, args.points
    if not (math.isfinite(fmin) and math.isfinite(fmax) and 0 < fmin < fmax):
        raise InputError(f"--fmin/--fmax must satisfy 0 < fmin < fmax, got {fmin:g}, {fmax:g}")
    if not 2 <= n <= MAX_GRID_POINTS:
        raise InputError(f"--points must be an integer in 2..{MAX_GRID_POINTS}, got {n}")
    return np.geomspace(fmin, fmax, n)


def print_json(obj: Any) -> None:
    """Pure JSON on stdout at full double precision (no NaN or infinity)."""
    sys.stdout.write(json.dumps(obj, indent=2, allow_nan=False) + "\n")
    sys.stdout.flush()


def warn(message: str, category: type | None = None) -> None:
    """Issue a `FourailWarning` (printed once as ``fourail: warning: <message>``, and put into the files written)."""
    import warnings

    from ..errors import FourailWarning

    warnings.warn(message, category or FourailWarning, stacklevel=2)


def progress(message: str) -> None:
    """A one-line status message on standard error, between the steps of a command (stdout may carry JSON)."""
    print(message, file=sys.stderr, flush=True)


#: Help text of the case argument of the commands.
CASE_HELP = "TOML case file, or a .json/.csv output of fourail that carries one"


def out_help(files: dict[str, str]) -> str:
    """The ``--out`` help text of a command writing `files` (suffix -> primary file name)."""
    names = ", ".join(files.values())
    return (f"a folder (made if needed) for all the files ({names}, ...), or one file by its suffix: "
            f"{' '.join('FILE' + s for s in files)}")


def add_output_options(p, files: dict[str, str]) -> None:
    """``--json`` and ``--out DIR|FILE`` of a command whose result writes `files`."""
    p.add_argument("--json", action="store_true", help="print the result as JSON on stdout")
    p.add_argument("--out", metavar="DIR|FILE", help=out_help(files))


def printed_warnings(args: Any) -> list:
    """The warnings the command has printed so far (`fourail.errors.WarningMessage`; empty outside `fourail.cli.main`)."""
    printed = getattr(args, "printed_warnings", None)
    return [] if printed is None else printed  # the live list: warnings printed later are in it too


def finish(args: Any, result: Any, text: str | None = None) -> int:
    """The end of a command: ``result.write(--out)``, then its JSON document (``--json``) or `text`; exit status 0.

    The summary is made before the files are written and the JSON document after, so that the files and the
    document list every warning the command printed (the list of `printed_warnings`, read as they are stamped).
    """
    line = getattr(args, "command_line", None)
    printed = printed_warnings(args)
    summary = None if args.json else (result.text() if text is None else text)
    if args.out:
        result.write(args.out, command=line, warnings=printed)
        if not args.json:
            progress(f"wrote {args.out}")
    if args.json:
        print_json(result.document(line, warnings=printed))
    else:
        print(summary)
    return 0
