"""Plot of harmonic-roughness sweeps: force level at the excitation frequency against frequency."""

from __future__ import annotations

from typing import Any, Sequence

import numpy as np

from ._style import curve_style, legend_outside, new_axes, next_curve, set_title

__all__ = ["plot_sweep"]


def plot_sweep(sweeps: Sequence[Any], wheel: int = 0, ax: Any = None, *, total: bool = False,
               title: str | None = None, label: str | None = None) -> Any:
    """Force level at the excitation frequency [dB re 1 N, rms] against frequency [Hz], one line per speed.

    Parameters
    ----------
    sweeps : sequence of HarmonicSweep
        Or alike: ``speed``, ``frequency_hz``, ``level_db_rms(wheel, total=)``, ``amplitude``.
    wheel : int
        Wheel index (0-based).
    total : bool
        Add the moving-axle-load component on the multiples of ``c/L``.
    ax, title, label : As `plot_force_spectrum` (``label`` gives ``"<label>, 40 m/s"``).

    Returns
    -------
    matplotlib.axes.Axes
    """
    ax = new_axes(ax)
    sweeps = list(sweeps)
    i0 = next_curve(ax)
    for i, sw in enumerate(sweeps):
        order = np.argsort(sw.frequency_hz)
        lev = np.asarray(sw.level_db_rms(wheel, total=total), dtype=float)
        lev = np.where(np.isfinite(lev), lev, np.nan)  # a zero amplitude is left out of the line
        every = max(1, order.size // 12)
        name = f"{label}, {sw.speed:g} m/s" if label else f"{sw.speed:g} m/s"
        ax.semilogx(sw.frequency_hz[order], lev[order], label=name,
                    markevery=(i * every // max(len(sweeps), 1), every), **curve_style(i0 + i))
    amp0 = sweeps[0].amplitude if sweeps else 0.0
    speeds = ", ".join(f"{sw.speed:g}" for sw in sweeps)
    ax.set_xlabel("Excitation frequency [Hz]")
    ax.set_ylabel("Force level [dB re 1 N, rms]")
    part = "total force" if total else "force due to the roughness"
    set_title(ax, f"Harmonic roughness of amplitude {amp0 * 1e6:g} µm: {part} at the excitation frequency, "
                  f"wheel {wheel}, {speeds} m/s", title)
    legend_outside(ax, case=None if label else title, title="speed")
    return ax
