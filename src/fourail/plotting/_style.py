"""Shared helpers of the plots: axes creation, saving, sleeper marks, level-against-wavelength axes.

matplotlib is imported on first use and the backend is never set here: the
command line picks ``Agg``; a script or notebook keeps its own.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any, Iterable

import numpy as np

from ..validation import check_positive

#: Smallest amplitude drawn on logarithmic force axes [N] (display floor only).
AMPLITUDE_FLOOR = 1e-6


def pyplot() -> Any:
    """``matplotlib.pyplot``, imported on first use (the backend is left as it is).

    Returns
    -------
    module
    """
    import matplotlib.pyplot as plt

    return plt


def new_axes(ax: Any = None, figsize: tuple[float, float] = (7.0, 4.2)) -> Any:
    """``ax`` itself, or the Axes of a new figure when ``ax`` is None.

    Parameters
    ----------
    ax : matplotlib Axes, optional
        Axes to draw on.
    figsize : tuple of float
        Size of a new figure [inch].

    Returns
    -------
    matplotlib.axes.Axes
    """
    if ax is not None:
        return ax
    _, ax = pyplot().subplots(figsize=figsize, constrained_layout=True)
    return ax


def save(fig: Any, path: str | Path, dpi: int = 150) -> Path:
    """Save a figure as PNG at `path` and close it.

    Parameters
    ----------
    fig : matplotlib Figure, Axes or array of Axes
        What to save (an Axes stands for its figure).
    path : str or Path
        The PNG file.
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
    """Sleepers ``j*spacing`` within ``[x0, x1]``: dashed lines and triangles on the axis, labelled once.

    The x-range is padded by 3% so that sleepers at the ends stay visible.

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
    j0, j1 = int(np.ceil(x0 / spacing - 1e-9)), int(np.floor(x1 / spacing + 1e-9))
    xs = np.arange(j0, j1 + 1) * spacing
    for x in xs:
        ax.axvline(x, color="0.45", lw=0.9, ls="--", zorder=0)
    ax.plot(xs, np.zeros_like(xs), marker="^", ms=9, color="0.3", ls="none", clip_on=False,
            transform=ax.get_xaxis_transform(), label="sleeper", zorder=5)
    pad = 0.03 * (x1 - x0)
    ax.set_xlim(x0 - pad, x1 + pad)
    return ax


def wavelength_levels(ax: Any, curves: Iterable[tuple[np.ndarray, np.ndarray, str]], speed: float | None = None,
                      **kwargs: Any) -> Any:
    """Roughness levels [dB re 1 um] against wavelength [cm], long to short (log axis).

    Parameters
    ----------
    ax : matplotlib Axes
        Axes to draw on.
    curves : iterable of (wavelength_m, level_db, label)
        One line each (markers at the band centres).
    speed : float, optional
        Running speed ``c`` [m/s]: adds a secondary axis of frequency ``c/lambda`` [Hz].
    **kwargs
        Passed to ``ax.plot``.

    Returns
    -------
    matplotlib.axes.Axes
    """
    labelled = False
    for lam, lev, label in curves:
        ax.plot(np.asarray(lam) * 100.0, lev, marker="o", label=label or None, **kwargs)
        labelled = labelled or bool(label)
    ax.set_xscale("log")
    lo, hi = ax.get_xlim()
    if lo < hi:
        ax.set_xlim(hi, lo)
    ax.set_xlabel("wavelength [cm]")
    ax.set_ylabel("roughness level [dB re 1 µm]")
    ax.grid(True, which="both", alpha=0.3)
    if labelled:
        ax.legend()
    if speed is not None:
        c = check_positive("speed", speed, "m/s")

        def reciprocal(v: Any, scale: float) -> np.ndarray:
            # wavelength [cm] <-> frequency [Hz]; matplotlib probes 0, where it is infinite
            with np.errstate(divide="ignore"):
                return scale / np.asarray(v, dtype=float)

        sec = ax.secondary_xaxis(
            "top", functions=(lambda lam_cm: reciprocal(lam_cm, 100.0 * c), lambda f: reciprocal(f, 100.0 * c)),
        )
        sec.set_xlabel(f"frequency at {c:g} m/s [Hz]")
    return ax
