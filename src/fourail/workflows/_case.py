"""The case a workflow takes: a `fourail.io.Case`, a case file, or the embedded default case."""

from __future__ import annotations

import os
from typing import Any

from ..io.case import Case, load_case
from ..errors import InputError

__all__ = ["as_case", "solving_track"]


def as_case(case: Case | str | os.PathLike | None) -> Case:
    """`case` itself, the case file (or fourail output) it names, or the default case for None (a super-cell
    track, ``[track.supercell]`` and ``[[track.dampers]]``, in `Case.layout`)."""
    if case is None or isinstance(case, (str, os.PathLike)):
        case = load_case(case)
    elif not isinstance(case, Case):
        raise InputError(f"case must be a fourail.Case, a case file name or None, got {type(case).__name__}")
    return case


def solving_track(case: Case, track: Any = None) -> Any:
    """The track a case's moving wheels are solved on: `track` (default the case's) with the case's layout (a
    `fourail.components.SupercellTrack` with ``[track.supercell]`` or ``[[track.dampers]]``), every roughness
    realisation's period checked against its period first (a profile over part of a super-cell is refused,
    naming ``roughness.period_bays``, before any solve)."""
    if track is None or case.layout is None:
        out = case.layout_track if track is None else track
    else:
        from ..components.supercell import SupercellTrack

        out = SupercellTrack(track=track, cell=case.layout)
    for roughness in case.realisations:
        roughness.period_bays(out.period)
    return out


def report_to(report: Any):
    """`report` or a callable that does nothing."""
    return report if report is not None else (lambda message: None)
