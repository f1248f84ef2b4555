"""The one figure style of fourail: axes, titles, legends, curve styles, ticks, floors, saving.

Figures of `FIGSIZE` with constrained layout and a grid; the case title above the panel's own; legends
outside the data; successive curves differ in colour, line style and marker, and a plot continues after
the `CURVE_GID` curves already on its Axes; marks of the axes (sleepers, limits) are drawn once.
"""

from __future__ import annotations

import textwrap
from pathlib import Path
from typing import Any

import numpy as np


#: Size of a one-panel figure [inch] (the reproduced paper figures' size).
FIGSIZE = (7.2, 4.4)
#: Font size of panel titles [pt].
TITLE_SIZE = 10.5
#: Longest line of a panel title [characters] (longer ones are wrapped).
TITLE_WIDTH = 72
#: Dynamic range drawn below the largest level [dB]: lower levels are numerical noise for the plots.
FLOOR_DB = 60.0
#: Styles of successive curves: colour, line style and marker all differ, so coinciding curves stay visible.
CURVE_STYLES = (
    {"color": "C0", "ls": "-", "marker": "o", "lw": 1.6},
    {"color": "C1", "ls": "--", "marker": "s", "lw": 1.6},
    {"color": "C3", "ls": "-.", "marker": "^", "lw": 1.6},
    {"color": "C2", "ls": ":", "marker": "D", "lw": 2.2},
    {"color": "C4", "ls": (0, (5, 1, 1, 1, 1, 1)), "marker": "v", "lw": 1.4},
    {"color": "C5", "ls": (0, (1, 1)), "marker": "x", "lw": 1.4},
)
#: ``gid`` of every data curve fourail draws (counted by `next_curve`).
CURVE_GID = "fourail-curve"
#: ``gid`` of the sleeper marks of `mark_sleepers`.
SLEEPER_GID = "fourail-sleepers"


def pyplot() -> Any:
    """``matplotlib.pyplot``, imported on first use (the backend is left as it is).

    Returns
    -------
    module
    """
    import matplotlib.pyplot as plt

    return plt


def new_axes(ax: Any = None, figsize: tuple[float, float] = FIGSIZE) -> Any:
    """``ax`` itself, or the gridded Axes of a new figure (constrained layout) when ``ax`` is None.

    Parameters
    ----------
    ax : matplotlib Axes, optional
    figsize : tuple of float
        Size of a new figure [inch].

    Returns
    -------
    matplotlib.axes.Axes
    """
    if ax is not None:
        return ax
    _, ax = pyplot().subplots(figsize=figsize, constrained_layout=True)
    ax.grid(True, which="both", alpha=0.3)
    return ax


def curve_style(i: int, *, marker: bool = True, line: bool = True) -> dict:
    """``ax.plot`` keywords of the ``i``-th curve (`CURVE_STYLES`, cycled; hollow markers, ``gid`` `CURVE_GID`)."""
    st = dict(CURVE_STYLES[i % len(CURVE_STYLES)], gid=CURVE_GID)
    if not line:
        st["ls"] = "none"
    if marker:
        st.update(ms=4, mfc="none", mew=1.0)
    else:
        st.pop("marker")
    return st


def next_curve(ax: Any) -> int:
    """Index of the next `curve_style` on ``ax``: the number of fourail curves already drawn there."""
    return sum(1 for line in ax.get_lines() if line.get_gid() == CURVE_GID)


def already_drawn(ax: Any, gid: str) -> bool:
    """Whether a mark tagged ``gid`` is on ``ax`` already (then it and its legend entry are not drawn again)."""
    return any(a.get_gid() == gid for a in (*ax.get_lines(), *ax.collections))


def set_title(ax: Any, what: str, case_title: str | None = None) -> Any:
    """Title of a panel: the case's title (when given) above what is drawn, wrapped at `TITLE_WIDTH`."""
    lines = [textwrap.fill(line, TITLE_WIDTH) for line in ([case_title] if case_title else []) + what.split("\n")]
    ax.set_title("\n".join(lines), fontsize=TITLE_SIZE)
    return ax


def legend_outside(ax: Any, where: str = "right", **kwargs: Any) -> Any:
    """A legend right of the axes or below them (``where="below"``), sleepers last; None without labels."""
    handles, labels = ax.get_legend_handles_labels()
    if not handles:
        return None
    # the marks of the axes (sleepers) after the results, however many results were drawn
    order = sorted(range(len(handles)), key=lambda i: getattr(handles[i], "get_gid", lambda: None)() == SLEEPER_GID)
    opts = {"fontsize": "small", "frameon": False,
            "handles": [handles[i] for i in order], "labels": [labels[i] for i in order]}
    if where == "below":
        opts.update(loc="upper center", bbox_to_anchor=(0.5, -0.18), ncol=3)
    else:
        opts.update(loc="upper left", bbox_to_anchor=(1.01, 1.0))
    opts.update(kwargs)
    return ax.legend(**opts)


def level_floor(levels: Any, below: float = FLOOR_DB) -> float:
    """The lowest level drawn: ``below`` dB under the largest finite level (``-inf`` when there is none)."""
    lev = np.asarray(levels, dtype=float)
    lev = lev[np.isfinite(lev)]
    return float(lev.max() - below) if lev.size else -np.inf


def stems(ax: Any, x: Any, y: Any, base: float, style: dict, label: str | None = None) -> Any:
    """A discrete spectrum: a marker at every ``(x, y)`` on a thin stem from ``base``; returns the markers."""
    x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
    ax.vlines(x, base, y, colors=style.get("color"), lw=0.7, alpha=0.6, linestyles=style.get("ls", "-"))
    (line,) = ax.plot(x, y, ls="none", marker=style.get("marker", "o"), ms=3.5, mfc="none", mew=0.9,
                      color=style.get("color"), label=label, gid=CURVE_GID)
    return line


def _tick_step(count: int, most: int, steps: tuple[int, ...]) -> int:
    """The smallest of `steps` leaving at most `most` of `count` ticks labelled."""
    for step in steps:
        if count <= most * step:
            return step
    return steps[-1]


def band_ticks(axis: Any, centres: Any, labels: Any, band_numbers: Any, most: int = 12) -> Any:
    """Ticks at band centres, labelled (nominal) where the band number is a multiple of 1, 3, 6, 9 ... bands."""
    from matplotlib.ticker import FixedFormatter, FixedLocator, NullFormatter, NullLocator

    centres = np.asarray(centres, dtype=float)
    numbers = np.asarray(band_numbers, dtype=int)
    step = _tick_step(centres.size, most, (1, 3, 6, 9, 12, 30))
    keep = numbers % step == 0
    axis.set_major_locator(FixedLocator(centres[keep]))
    axis.set_major_formatter(FixedFormatter([lab for lab, k in zip(labels, keep) if k]))
    axis.set_minor_locator(FixedLocator(centres[~keep]) if (~keep).any() else NullLocator())
    axis.set_minor_formatter(NullFormatter())
    return axis


def wavelength_ticks(axis: Any, spacing: float, shortest: float, scale: float = 1.0) -> Any:
    """Ticks at wavelengths ``L/k``, ``k`` = 1, 2, 3, 5, 10, 20, ... to ``shortest`` (``scale``: axis unit per m)."""
    from matplotlib.ticker import FixedFormatter, FixedLocator, NullFormatter

    orders = [k * 10**d for d in range(6) for k in (1, 2, 3, 5)]
    orders = [k for k in orders if spacing / k >= shortest * (1 - 1e-9)]
    ticks = [spacing / k * scale for k in orders]
    axis.set_major_locator(FixedLocator(ticks))
    axis.set_major_formatter(FixedFormatter([f"{t:.3g}" for t in ticks]))
    axis.set_minor_formatter(NullFormatter())
    return axis


def save(fig: Any, path: str | Path, dpi: int = 150) -> Path:
    """Save a figure as PNG at ``path`` and close it.

    Parameters
    ----------
    fig : matplotlib Figure, Axes or array of Axes
        What to save (an Axes stands for its figure).
    path : str or Path
    dpi : int
        Resolution [dots per inch].

    Returns
    -------
    Path
    """
    plt = pyplot()
    if isinstance(fig, (list, tuple, np.ndarray)):
        fig = np.ravel(fig)[0]
    fig = getattr(fig, "figure", fig) if not hasattr(fig, "savefig") else fig
    path = Path(path)
    with np.errstate(divide="ignore"):  # secondary axes c/lambda are probed at lambda = 0 while drawing
        fig.savefig(path, dpi=dpi)
    plt.close(fig)
    return path


def mark_sleepers(ax: Any, x0: float, x1: float, spacing: float) -> Any:
    """Sleepers ``j * spacing`` within ``[x0, x1]``: dashed lines and triangles on the axis, labelled once.

    The x-range is padded by 3 % so that end sleepers stay visible; drawn again on the same Axes, only
    sleepers not yet marked are added, and the x-range grows to hold both.

    Parameters
    ----------
    ax : matplotlib Axes
        Axes of a position history.
    x0, x1 : float
        Range of positions [m].
    spacing : float
        Sleeper spacing ``L`` [m].

    Returns
    -------
    matplotlib.axes.Axes
    """
    marks = [line for line in ax.get_lines() if line.get_gid() == SLEEPER_GID]
    known = np.concatenate([np.asarray(m.get_xdata(), dtype=float) for m in marks]) if marks else np.array([])
    j0, j1 = int(np.ceil(x0 / spacing - 1e-9)), int(np.floor(x1 / spacing + 1e-9))
    xs = np.arange(j0, j1 + 1) * spacing
    xs = xs[~np.any(np.isclose(xs[:, None], known[None, :], rtol=0.0, atol=1e-9 * spacing), axis=1)]
    for x in xs:
        ax.axvline(x, color="0.45", lw=0.9, ls="--", zorder=0)
    ax.plot(xs, np.zeros_like(xs), marker="^", ms=9, color="0.3", ls="none", clip_on=False, gid=SLEEPER_GID,
            transform=ax.get_xaxis_transform(), label="_sleeper" if marks else "sleeper", zorder=5)
    pad = 0.03 * (x1 - x0)
    lo, hi = x0 - pad, x1 + pad
    if marks:
        old = ax.get_xlim()
        lo, hi = min(lo, old[0]), max(hi, old[1])
    ax.set_xlim(lo, hi)
    return ax
