"""Plots of the 1/3-octave band outputs: force band levels and the total effective roughness.

They take `fourail.results.ForceBands`, `ForceBandStatistics` and `EffectiveRoughness` (or alike).
Force levels are dB of the rms re 1 N; bands without a level (empty, or more than `FLOOR_DB` below the
largest: numerical noise) are left out, and no line is drawn across them.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from ..bands import band_number
from ._levels import frequency_band_axis, wavelength_levels, with_gaps
from ._style import curve_style, legend_outside, level_floor, new_axes, next_curve, set_title

__all__ = ["plot_force_bands", "plot_effective_roughness"]

_PARTS = {"total": ("level_db", "total effective roughness"),
          "actual": ("actual_db", "actual roughness"),
          "equivalent": ("equivalent_db", "equivalent roughness of the moving axle load")}


def plot_effective_roughness(effective: Any, ax: Any = None, *, parts: bool = True, title: str | None = None,
                             label: str | None = None) -> Any:
    """Total effective roughness (and its parts) [dB re 1 µm] against wavelength, long to short.

    A secondary axis gives the frequency ``c / lambda`` [Hz]; the equivalent roughness is drawn as markers
    only, since it exists only in the bands holding a wavelength ``L/k``.

    Parameters
    ----------
    effective : EffectiveRoughness
        ``wavelength_m``, ``level_db``, ``actual_db``, ``equivalent_db``, ``speed``, ``wheel``,
        ``wheel_position``.
    parts : bool
        Also draw the actual and the equivalent roughness.
    ax, title, label : As `plot_force_spectrum`.

    Returns
    -------
    matplotlib.axes.Axes
    """
    ax = new_axes(ax)
    i0 = next_curve(ax)
    lam = np.asarray(effective.wavelength_m, dtype=float)
    curves, styles = [], []
    for i, part in enumerate(("total", "actual", "equivalent") if parts else ("total",)):
        attr, name = _PARTS[part]
        lev = np.asarray(getattr(effective, attr), dtype=float)
        ok = np.isfinite(lev)
        if part != "total" and not ok.any():
            continue
        curves.append((lam[ok], lev[ok], f"{label}: {name}" if label else name))
        styles.append(curve_style(i0 + len(styles), line=part != "equivalent"))
    wavelength_levels(ax, curves, speed=effective.speed, styles=styles, legend="below")
    set_title(ax, f"Total effective roughness, {effective.speed:g} m/s, wheel {effective.wheel} "
                  f"(a = {effective.wheel_position:g} m)", title)
    return ax


def plot_force_bands(bands: Any, ax: Any = None, title: str | None = None, **kwargs: Any) -> Any:
    """Force band levels [dB re 1 N, rms] against band centre frequency [Hz] (log axis, band-centre ticks).

    Parameters
    ----------
    bands : ForceBands or ForceBandStatistics
        Band levels of one case; statistics are drawn as the mean with error bars of one standard deviation.
    ax, title : As `plot_force_spectrum`.
    **kwargs
        Passed to ``ax.plot`` (``ax.errorbar`` for statistics); ``label`` names the case in the legend
        (default ``"dynamic force"``).

    Returns
    -------
    matplotlib.axes.Axes
    """
    ax = new_axes(ax)
    f = np.asarray(bands.frequency_hz, dtype=float)
    many = hasattr(bands, "levels_db")
    lev = np.asarray(bands.mean_db if many else bands.level_db, dtype=float)
    floor = level_floor(lev)
    keep = np.isfinite(lev) & (lev >= floor)
    numbers = band_number(f[keep]) if f.size else np.array([], dtype=int)
    x, y = with_gaps(f[keep], lev[keep], numbers)
    label = kwargs.pop("label", None)
    st = {**curve_style(next_curve(ax)), **kwargs}
    if many:
        _, yerr = with_gaps(f[keep], np.asarray(bands.std_db, dtype=float)[keep], numbers)
        what = f"mean ± 1 s.d. of {bands.realisations} realisations"
        gid = st.pop("gid", None)  # the data line only, not its caps (`next_curve` counts results)
        bars = ax.errorbar(x, y, yerr=yerr, capsize=3, label=f"{label}: {what}" if label else what, **st)
        bars.lines[0].set_gid(gid)
    else:
        ax.plot(x, y, label=label or "dynamic force", **st)
    frequency_band_axis(ax, f[keep])
    if keep.any():
        ax.set_ylim(bottom=max(floor, float(np.min(lev[keep]))) - 5.0)
    ax.set_ylabel("Force level [dB re 1 N, rms]")
    dropped = int(np.count_nonzero(~keep))
    what = f"Dynamic wheel/rail force in 1/3-octave bands, {bands.speed:g} m/s, wheel {bands.wheel}"
    set_title(ax, what, title)
    legend_outside(ax, title=f"{dropped} band(s) below the floor not drawn" if dropped else None,
                   title_fontsize="small")
    return ax
