"""The verdict vocabulary of the validation report and one checked statement (`Check`)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Iterable

__all__ = ["AGREES", "DIFFERS", "PARTLY", "INFO", "VERDICTS", "Check", "join_values"]

AGREES, DIFFERS, PARTLY, INFO = "agrees", "differs", "partly", "info"
#: Every verdict, in the order of the report's summary.
VERDICTS = (AGREES, PARTLY, DIFFERS, INFO)


@dataclass
class Check:
    """One statement of the paper next to ours.

    Attributes
    ----------
    section : str
        Where the paper states it (``"Fig. 2"``, ``"Table 2"``, ...).
    statement : str
        The paper's claim, quoted or closely paraphrased.
    paper, ours : str
        The paper's number(s) ("" if qualitative) and fourail's.
    verdict : str
        `AGREES`, `DIFFERS`, `PARTLY` or `INFO`.
    criterion, note : str
        The test applied, and the cause of a difference (tested) or context.
    """

    section: str
    statement: str
    paper: str
    ours: str
    verdict: str
    criterion: str = ""
    note: str = ""


def join_values(values: Iterable, fmt: str = "{:.1f}", sep: str = " / ") -> str:
    """The values formatted with ``fmt`` and joined by ``sep`` (``"1.4 / 2.0 / 2.9"``).

    Parameters
    ----------
    values : iterable
        Numbers (or anything ``fmt`` accepts).
    fmt, sep : str
        Format of one value, and separator.

    Returns
    -------
    str
    """
    return sep.join(fmt.format(v) for v in values)
