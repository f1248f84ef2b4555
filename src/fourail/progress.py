"""The one progress display of fourail, on stderr: a bar on a terminal, a line per 10 % otherwise.

After a few seconds of work the display adds the time left, extrapolated from the time so far.

Long library calls take ``progress=`` (False, True or a callable), turned into a callback by `progress_callback`.
"""

from __future__ import annotations

import sys
import time
from collections.abc import Callable
from typing import Any, TextIO

__all__ = ["ProgressBar", "progress_callback"]


class ProgressBar:
    """Progress of `total` units of work: redrawn in place on a terminal, a line per 10 % (and per minute) elsewhere.

    Parameters
    ----------
    label : str
        What is being done (e.g. ``"sweep"``, ``"simulating"``).
    total : float
        Amount of work (e.g. the number of speeds; 1.0 for fractions).
    unit : str
        Unit of `total` in the display (e.g. ``"speed"``); empty for fractions.
    stream : file-like, optional
        Where to write (default ``sys.stderr``).
    """

    def __init__(self, label: str, total: float = 1.0, unit: str = "", stream: TextIO | None = None) -> None:
        self.label = label
        self.total = float(total) if total > 0 else 1.0
        self.unit = unit
        self.stream = stream if stream is not None else sys.stderr
        self.tty = bool(getattr(self.stream, "isatty", lambda: False)())
        self._last_step = -1
        self._closed = False
        self._start = self._line = time.perf_counter()
        self._width = 0

    #: Seconds of work after which the display adds the estimated time left.
    ESTIMATE_AFTER = 5.0
    #: Longest interval [s] between two lines off a terminal (at least one line per 10 % besides).
    LINE_EVERY = 60.0

    def _text(self, done: float, pct: int) -> str:
        text = f"{self.label}: {pct:3d} %"
        if self.unit:
            text += f" ({done:g}/{self.total:g} {self.unit})"
        elapsed, frac = time.perf_counter() - self._start, done / self.total
        if elapsed >= self.ESTIMATE_AFTER and 0.0 < frac < 1.0:
            from .resources import format_duration

            text += f", about {format_duration(elapsed * (1.0 - frac) / frac)} left"
        return text

    def update(self, done: float) -> None:
        """Show that `done` of `total` units are finished.

        Parameters
        ----------
        done : float
            Units finished so far (0 ... `total`).
        """
        if self._closed:
            return
        frac = min(max(done / self.total, 0.0), 1.0)
        pct = int(100 * frac)
        if self.tty:
            text = self._text(done, pct)
            self.stream.write("\r" + text.ljust(self._width))  # blanks over a longer line before it
            self._width = len(text)
            if frac >= 1.0:
                self.stream.write("\n")
                self._closed = True
        elif pct // 10 > self._last_step or frac >= 1.0 or time.perf_counter() - self._line > self.LINE_EVERY:
            self.stream.write(self._text(done, pct).replace("  ", " ") + "\n")
            self._last_step = pct // 10
            self._line = time.perf_counter()
            if frac >= 1.0:
                self._closed = True
        self.stream.flush()

    def __call__(self, fraction: float) -> None:
        """Callback form: ``fraction`` of the work (0 ... 1) is finished."""
        self.update(fraction * self.total)

    def close(self) -> None:
        """End the display (a terminal line is finished with a newline)."""
        if not self._closed and self.tty:
            self.stream.write("\n")
            self.stream.flush()
        self._closed = True

    def __enter__(self) -> "ProgressBar":
        return self

    def __exit__(self, *exc: Any) -> None:
        self.close()


def progress_callback(
    progress: bool | Callable[[float], None] | None, label: str, total: float = 1.0, unit: str = ""
) -> tuple[Callable[[float], None], Callable[[], None]]:
    """``(report, close)`` for a library call's `progress` argument.

    Parameters
    ----------
    progress : bool or callable or None
        True: show a `ProgressBar`; a callable: called with the fraction done (0 ... 1); False or None: nothing.
    label, total, unit : As `ProgressBar`.

    Returns
    -------
    report, close : callable
        ``report(done)``, `done` in units of `total`; ``close()`` ends the display.
    """
    if callable(progress):
        return (lambda done: progress(min(max(done / (total or 1.0), 0.0), 1.0))), (lambda: None)
    if not progress:
        return (lambda done: None), (lambda: None)
    bar = ProgressBar(label, total, unit)
    return bar.update, bar.close
