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
           "out_help", "add_output_options", "finish", "check_out"]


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


def frequency_grid(args) -> np.ndarray:
    """Frequencies [Hz] from ``--frequencies`` or ``--fmin/--fmax/--points`` (log-spaced)."""
    if args.frequencies is not None:
        return parse_floats("--frequencies", args.frequencies)
    fmin, fmax, n = args.fmin, args.fmax, args.points
    if not (math.isfinite(fmin) and math.isfinite(fmax) and 0 < fmin < fmax):
        raise InputError(f"--fmin/--fmax must satisfy 0 < fmin < fmax, got {fmin:g}, {fmax:g}")
    if n < 2:
        raise InputError(f"--points must be >= 2, got {n}")
    return np.geomspace(fmin, fmax, n)


def print_json(obj: Any) -> None:
    """Pure JSON on stdout at full double precision (no NaN or infinity)."""
    sys.stdout.write(json.dumps(obj, indent=2, allow_nan=False) + "\n")
    sys.stdout.flush()


def warn(message: str) -> None:
    """``fourail: warning: <message>`` on standard error."""
    print(f"fourail: warning: {message}", file=sys.stderr)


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


def finish(args: Any, result: Any, text: str | None = None) -> int:
    """The end of a command: ``result.write(--out)``, then its JSON document (``--json``) or `text`; exit status 0."""
    line = getattr(args, "command_line", None)
    if args.out:
        result.write(args.out, command=line)
        if not args.json:
            progress(f"wrote {args.out}")
    if args.json:
        print_json(result.document(line))
    else:
        print(result.text() if text is None else text)
    return 0
