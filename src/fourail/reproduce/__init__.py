"""Reproduction of the reference paper's figures and tables, and its validation report.

``fourail reproduce`` (or `reproduce`) solves the paper's cases for its track
(Table 1) and locomotive wheels and writes, figure by figure, ``fig02.png``
... ``fig16.png`` each with its data as CSV, ``table2``/``table3`` as CSV and
Markdown, and ``validation.md``, which puts each result the paper states next
to the computed one.

Modules: `settings` (resolution, the paper's published numbers, read by
`paper_tables`), `cases` (the cached solvers and sweeps), `figures` (numbers
of each figure), `plots` (hands them to `fourail.plotting.paper`), `tables`
(and their checks), `verdicts` (`Check` and the verdict vocabulary),
`checks_smooth` and `checks` (the paper's statements tested; `run_checks`),
`alternative` (the errata's hypothesis), `crosscheck` (time-domain model,
through `fourail.crosscheck`), `report` (Markdown), `run`.
"""

from .run import TARGETS, parse_targets, reproduce
from .settings import ReproductionSettings

__all__ = ["TARGETS", "ReproductionSettings", "parse_targets", "reproduce"]
