"""Plot of harmonic-roughness sweeps: force level at the excitation frequency against frequency."""

from __future__ import annotations

from typing import Any, Sequence

import numpy as np

from ._style import new_axes

__all__ = ["plot_sweep"]


def plot_sweep(sweeps: Sequence[Any], wheel: int = 0, ax: Any = None, *, total: bool = False) -> Any:
    """Force level at the excitation frequency [dB re 1 N] against frequency [Hz], one line per speed.

    Parameters
    ----------
    sweeps : sequence of HarmonicSweep
        Sweep results (`fourail.results.HarmonicSweep` or alike: ``speed``,
        ``frequency_hz``, ``level_db(wheel, total=)``, ``amplitude``).
    wheel : int
        Wheel index (0-based).
    ax : matplotlib Axes, optional
        Axes to draw on; a new figure is made when omitted.
    total : bool
        Add the moving-axle-load component on the multiples of ``c/L``.

    Returns
    -------
    matplotlib.axes.Axes
    """
    ax = new_axes(ax)
    sweeps = list(sweeps)
    for sw in sweeps:
        order = np.argsort(sw.frequency_hz)
        lev = np.asarray(sw.level_db_rms(wheel, total=total), dtype=float)
        lev = np.where(np.isfinite(lev), lev, np.nan)  # a zero amplitude is left out of the line
        ax.semilogx(sw.frequency_hz[order], lev[order], lw=1, label=f"{sw.speed:g} m/s")
    amp0 = sweeps[0].amplitude if sweeps else 0.0
    ax.set_xlabel("Excitation frequency [Hz]")
    ax.set_ylabel("Force level [dB re 1 N]")
    ax.grid(True, which="both", alpha=0.3)
    ax.set_title(f"Force at the excitation frequency, roughness amplitude {amp0 * 1e6:g} um, wheel {wheel + 1}")
    if len(sweeps) > 1:
        ax.legend()
    return ax
