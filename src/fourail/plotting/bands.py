"""Plots of the 1/3-octave band outputs: force band levels and the total effective roughness.

They take `fourail.results.ForceBands`, `ForceBandStatistics` and
`EffectiveRoughness` (or objects with the same attributes).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from ._style import new_axes, wavelength_levels

__all__ = ["plot_force_bands", "plot_effective_roughness"]

_PARTS = {"total": ("level_db", "total effective roughness"),
          "actual": ("actual_db", "actual roughness"),
          "equivalent": ("equivalent_db", "equivalent roughness of the moving axle load")}


def plot_effective_roughness(effective: Any, ax: Any = None, *, parts: bool = True) -> Any:
    """Total effective roughness (and its parts) [dB re 1 um] against wavelength, long to short.

    Parameters
    ----------
    effective : EffectiveRoughness
        The band levels (``wavelength_m``, ``level_db``, ``actual_db``,
        ``equivalent_db``, ``speed``, ``wheel``, ``wheel_position``).
    ax : matplotlib Axes, optional
        Axes to draw on; a new figure is made when omitted.
    parts : bool
        Also draw the actual and the equivalent roughness.

    Returns
    -------
    matplotlib.axes.Axes
        With a secondary axis of frequency ``c / lambda`` [Hz] at the running speed.

    Notes
    -----
    The equivalent roughness is drawn as markers only: it exists in the bands
    holding a wavelength ``L/k`` and nowhere between them.
    """
    from matplotlib.ticker import NullFormatter

    where = f"{effective.speed:g} m/s, wheel {effective.wheel + 1} (a = {effective.wheel_position:g} m)"
    lam = np.asarray(effective.wavelength_m, dtype=float)
    curves, styles = [], []
    for part in ("total", "actual", "equivalent") if parts else ("total",):
        attr, name = _PARTS[part]
        lev = np.asarray(getattr(effective, attr), dtype=float)
        ok = np.isfinite(lev)
        if part != "total" and not ok.any():
            continue
        curves.append((lam[ok], lev[ok], f"{name}, {where}"))
        styles.append({"total": "-", "actual": "--", "equivalent": "none"}[part])
    ax = new_axes(ax)
    ax = wavelength_levels(ax, curves, speed=effective.speed)
    for line, style in zip(ax.get_lines()[-len(curves):], styles):
        line.set_linestyle(style)  # equivalent: discrete lines at L/k, no level between them
    for axis in [ax.xaxis] + [c.xaxis for c in ax.child_axes]:
        axis.set_minor_formatter(NullFormatter())  # decade labels only: the minor ones overlap
    ax.legend(fontsize="small")
    return ax


def plot_force_bands(bands: Any, ax: Any = None, **kwargs: Any) -> Any:
    """Force band levels [dB re 1 N] against band centre frequency [Hz] (log axis).

    Parameters
    ----------
    bands : ForceBands or ForceBandStatistics
        Band levels of one case; statistics are drawn as the mean level with
        error bars of one standard deviation.
    ax : matplotlib Axes, optional
        Axes to draw on; a new figure is made when omitted.
    **kwargs
        Passed to ``ax.plot`` (``ax.errorbar`` for statistics).

    Returns
    -------
    matplotlib.axes.Axes
    """
    ax = new_axes(ax)
    f = np.asarray(bands.frequency_hz)
    if hasattr(bands, "levels_db"):
        ax.errorbar(f, bands.mean_db, yerr=bands.std_db, marker="o", capsize=3,
                    label=f"mean ± 1 s.d. of {bands.realisations} realisations", **kwargs)
        ax.legend(fontsize="small")
    else:
        ax.plot(f, bands.level_db, marker="o", **kwargs)
    ax.set_xscale("log")
    ax.set_xlabel("1/3-octave band centre frequency [Hz]")
    ax.set_ylabel("force level [dB re 1 N]")
    ax.set_title(f"Dynamic wheel/rail force, {bands.speed:g} m/s")
    ax.grid(True, which="both", alpha=0.3)
    return ax
