"""The fuzz tests' summary: the hostile inputs checked per kind and their wall time, at the end of the run."""

from __future__ import annotations


def pytest_terminal_summary(terminalreporter) -> None:
    """Print `fuzz.COUNT` and `fuzz.SECONDS` when any fuzz example ran."""
    import sys

    fuzz = next((m for name, m in sys.modules.items() if name.endswith("robustness.fuzz")), None)
    if fuzz is None or not fuzz.COUNT:
        return
    terminalreporter.write_sep("-", "hostile inputs checked")
    for kind, n in fuzz.COUNT.items():
        terminalreporter.write_line(f"{kind}: {n} examples, {fuzz.SECONDS.get(kind, 0.0):.0f} s")
    terminalreporter.write_line(f"in all: {sum(fuzz.COUNT.values())} examples")
