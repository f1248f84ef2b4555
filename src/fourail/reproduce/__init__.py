"""Reproduction of the reference paper's figures and tables, and its validation report.

``fourail reproduce`` (or `reproduce`) solves the paper's cases (Table 1 track, locomotive wheels) and
writes ``fig02.png`` ... ``fig16.png`` with their data as CSV, ``table2``/``table3`` as CSV and Markdown,
and ``validation.md``, which puts each result the paper states next to the computed one. Modules:
`settings`, `cases` (cached solvers and sweeps), `figures` and `plots`, `tables`, `verdicts` (`Check`),
`checks_smooth` and `checks` (`run_checks`), `alternative` (the errata's hypothesis), `crosscheck`,
`report` and `run`.
"""

from .run import TARGETS, parse_targets, reproduce
from .settings import ReproductionSettings

__all__ = ["TARGETS", "ReproductionSettings", "parse_targets", "reproduce"]
