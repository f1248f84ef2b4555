"""Run a reproduction: compute the selected figures and tables, write them, and the validation report."""

from __future__ import annotations

import re
import sys
import time
from pathlib import Path
from typing import Callable, Iterable

from ..errors import InputError
from .cases import Cases
from .figures import FIGURES
from .settings import ReproductionSettings
from .tables import TABLES

__all__ = ["TARGETS", "INCOMPLETE_MARKER", "parse_targets", "reproduce"]

#: Everything `reproduce` can write, in order.
TARGETS = tuple(FIGURES) + tuple(TABLES) + ("validation",)

#: File in the output folder of a reproduction that has not finished (partial files).
INCOMPLETE_MARKER = "INCOMPLETE.txt"


def parse_targets(text: str | Iterable[str] | None) -> list[str]:
    """Targets from ``"fig4,table2"`` (``fig4`` = ``fig04``); None or empty: all.

    Parameters
    ----------
    text : str, iterable of str or None
        Comma-separated names or a list of names; an unknown name raises `InputError`.

    Returns
    -------
    list of str
        Names from `TARGETS`, in their order.
    """
    if text is None:
        return list(TARGETS)
    items = text.split(",") if isinstance(text, str) else list(text)
    out = []
    for raw in items:
        name = raw.strip().lower()
        if not name:
            continue
        m = re.fullmatch(r"fig(?:ure)?\.?\s*0*(\d+)", name)
        if m:
            name = f"fig{int(m.group(1)):02d}"
        if name not in TARGETS:
            raise InputError(f"--only: unknown target {raw.strip()!r}; choose from {', '.join(TARGETS)}")
        if name not in out:
            out.append(name)
    if not out:
        raise InputError("--only: no target given")
    return sorted(out, key=TARGETS.index)


def _stderr(message: str) -> None:
    print(message, file=sys.stderr, flush=True)


def reproduce(
    out: str | Path,
    targets: Iterable[str] | None = None,
    settings: ReproductionSettings | None = None,
    *,
    docs: str | Path | None = None,
    crosscheck: bool = False,
    progress: Callable[[str], None] | None = _stderr,
) -> dict:
    """Compute and write the paper's figures and tables and the validation report.

    Parameters
    ----------
    out : path
        Folder (created if needed) for ``figNN.png``/``.csv``, ``tableN.csv``/``.md`` and ``validation.md``.
    targets : iterable of str, optional
        Names from `TARGETS` (default all).
    settings : ReproductionSettings, optional
        Resolution (default `ReproductionSettings.full`).
    docs : path, optional
        Also write the validation report to this file (e.g. ``docs/validation.md``).
    crosscheck : bool
        Run the time-domain cross-check for the report (about a minute).
    progress : callable, optional
        Receives progress lines (default: standard error).

    Returns
    -------
    dict
        ``{"files": [paths], "seconds": total, "timing": {target: s}, "checks": [...]}``.
    """
    from . import plots

    settings = ReproductionSettings.full() if settings is None else settings
    log = progress or (lambda m: None)
    targets = parse_targets(None if targets is None else list(targets))
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    # written first and removed last: a run that stops early (interrupt,
    # error) leaves its partial files marked as such
    marker = out / INCOMPLETE_MARKER
    marker.write_text("fourail reproduce did not finish: the files in this folder are partial; run it again.\n")
    cases = Cases(settings, log)
    t_start = time.perf_counter()
    log(f"fourail reproduce: {settings.describe()}")
    want_report = "validation" in targets
    figure_names = [n for n in FIGURES if n in targets or want_report]
    table_names = [n for n in TABLES if n in targets or want_report]
    files: list[Path] = []
    timing: dict[str, float] = {}
    figures, tables = {}, {}
    for i, name in enumerate(figure_names + table_names, start=1):
        t0 = time.perf_counter()
        log(f"[{i}/{len(figure_names) + len(table_names)}] {name}")
        if name in FIGURES:
            fd = FIGURES[name](cases)
            figures[name] = fd
            if name in targets:
                files.append(fd.write_csv(out))
                files.append(plots.draw(fd, out / f"{name}.png", cases.sleeper_spacing))
        else:
            td = TABLES[name](cases)
            tables[name] = td
            if name in targets:
                files.extend(td.write(out))
        timing[name] = time.perf_counter() - t0
        log(f"      {name}: {timing[name]:.1f} s")
    checks = []
    if want_report:
        from .checks import run_checks
        from .report import write_report

        t0 = time.perf_counter()
        log("[validation] checking the paper's statements")
        checks = run_checks(cases, figures, tables, crosscheck=crosscheck, log=log)
        timing["validation"] = time.perf_counter() - t0
        total = time.perf_counter() - t_start
        text = write_report(checks, figures, tables, cases, timing, total, crosscheck=crosscheck)
        path = out / "validation.md"
        path.write_text(text)
        files.append(path)
        if docs is not None:
            docs = Path(docs)
            docs.parent.mkdir(parents=True, exist_ok=True)
            docs.write_text(text)
            files.append(docs)
    marker.unlink(missing_ok=True)
    total = time.perf_counter() - t_start
    log(f"fourail reproduce: {len(files)} files in {out} ({total:.0f} s; {cases.blocks_built} blocks factorised "
        f"in {cases.block_seconds:.0f} s)")
    return {"files": files, "seconds": total, "timing": timing, "checks": checks}
