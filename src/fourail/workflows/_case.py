"""The case a workflow takes: a `fourail.io.Case`, a case file, or the embedded default case."""

from __future__ import annotations

import os
from typing import Any

from ..io.case import Case, load_case
from ..errors import InputError

__all__ = ["as_case"]


def as_case(case: Case | str | os.PathLike | None) -> Case:
    """`case` itself, the case file (or fourail output) it names, or the default case for None (a super-cell
    track, ``[track.supercell]`` and ``[[track.dampers]]``, in `Case.layout`)."""
    if case is None or isinstance(case, (str, os.PathLike)):
        case = load_case(case)
    elif not isinstance(case, Case):
        raise InputError(f"case must be a fourail.Case, a case file name or None, got {type(case).__name__}")
    return case


def report_to(report: Any):
    """`report` or a callable that does nothing."""
    return report if report is not None else (lambda message: None)
