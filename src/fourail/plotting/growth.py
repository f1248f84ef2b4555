"""Plots of roughness growth: rate against wavelength, and spectra after given numbers of passes."""

from __future__ import annotations

from typing import Any

import numpy as np

from ._levels import wavelength_levels
from ._style import curve_style, legend_outside, new_axes, next_curve, set_title

__all__ = ["plot_growth_rates", "plot_growth_spectra"]


def plot_growth_rates(rates: Any, ax: Any = None, *, title: str | None = None, label: str | None = None) -> Any:
    """Growth rate [dB per 10^6 axle passes] against wavelength [m], moving wheels and moving roughness.

    Parameters
    ----------
    rates : GrowthRates
        Or alike: ``wavelength_m``, ``rate_db_per_million_passes``, ``moving_roughness`` (dict of arrays).
    ax, title, label : As `plot_force_spectrum`.

    Returns
    -------
    matplotlib.axes.Axes
    """
    ax = new_axes(ax)
    i0 = next_curve(ax)
    pre = f"{label}: " if label else ""
    lam = np.asarray(rates.wavelength_m, dtype=float)
    ax.semilogx(lam, rates.rate_db_per_million_passes, label=f"{pre}moving wheels (eigenvalues)",
                **curve_style(i0, line=False))
    for i, (key, r) in enumerate(rates.moving_roughness.items()):
        o = np.argsort(lam)
        ax.semilogx(lam[o], np.asarray(r)[o], label=f"{pre}moving roughness, wheel at {key}",
                    **curve_style(i0 + i + 1, marker=False))
    ax.axhline(0.0, color="0.5", linewidth=0.8)
    ax.set_xlabel("Roughness wavelength [m]")
    ax.set_ylabel("Growth rate [dB per 10^6 axle passes]")
    set_title(ax, "roughness growth rate", title)
    legend_outside(ax)
    return ax


def plot_growth_spectra(evolution: Any, ax: Any = None, *, title: str | None = None,
                        label: str | None = None) -> Any:
    """1/3-octave roughness spectra [dB re 1 µm] after each output number of passes, long to short.

    Parameters
    ----------
    evolution : GrowthEvolution
        Or alike: ``spectra`` (RoughnessSpectrum or None each), ``axle_passes``.
    ax, title, label : As `plot_force_spectrum`.

    Returns
    -------
    matplotlib.axes.Axes
    """
    ax = new_axes(ax)
    pre = f"{label}: " if label else ""
    curves = [(np.asarray(s.wavelength_m), np.asarray(s.level_db), f"{pre}after {p:,.0f} axle passes")
              for p, s in zip(evolution.axle_passes, evolution.spectra) if s is not None]
    wavelength_levels(ax, curves)
    set_title(ax, "roughness spectrum during growth", title)
    return ax
