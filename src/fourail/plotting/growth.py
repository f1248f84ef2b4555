"""Plots of roughness growth: rate against wavelength, and spectra after given numbers of passes.

The titles name the traffic of one cycle (each entry's passes, axles and speed) when the result holds it.
"""

from __future__ import annotations

from typing import Any, Sequence

import numpy as np

from ._levels import wavelength_levels
from ._style import (CURVE_GID, below_floor_note, curve_style, legend_outside, new_axes, next_curve, set_title)

__all__ = ["plot_growth_rates", "plot_growth_spectra", "traffic_text"]

#: Growth rates drawn below zero at least [dB per 10^6 axle passes]; the axis goes on to 4 times the fastest
#: growth, and patterns decaying faster lie below it (their number is stated).
GROWTH_FLOOR_DB = 30.0


def traffic_text(traffic: Sequence[Any]) -> str:
    """The traffic of one cycle in words: ``"traffic per cycle, freight: 1 pass of 4 axles at 30 m/s; ..."``.

    Parameters
    ----------
    traffic : sequence of Traffic
        Or alike: ``label``, ``passes``, ``speed`` and ``wheels`` (or ``axles``).

    Returns
    -------
    str
        Empty for no traffic.
    """
    parts = []
    for i, t in enumerate(traffic):
        axles = int(getattr(t, "axles", len(getattr(t, "wheels", ())) or 1))
        name = str(getattr(t, "label", "") or "").strip() or (f"entry {i + 1}" if len(traffic) > 1 else "")
        passes = float(t.passes)
        parts.append(f"{name + ': ' if name else ''}{passes:g} pass{'' if passes == 1 else 'es'} of {axles} "
                     f"axle{'' if axles == 1 else 's'} at {float(t.speed):g} m/s")
    return ("traffic per cycle, " + "; ".join(parts)) if parts else ""


def _rate_limits(ax: Any) -> tuple[float, float, float]:
    """``(bottom, top, floor)`` of the rate axis from every rate curve on `ax` (floor: -inf when none cuts)."""
    ys = [np.asarray(ln.get_ydata(), dtype=float) for ln in ax.get_lines() if ln.get_gid() == CURVE_GID]
    y = np.concatenate(ys) if ys else np.zeros(0)
    y = y[np.isfinite(y)]
    if not y.size:
        return -1.0, 1.0, -np.inf
    hi = max(float(y.max()), 0.0)
    floor = -5.0 * np.ceil(max(GROWTH_FLOOR_DB, 4.0 * hi) / 5.0)
    lo = float(y.min())
    cut = lo < floor
    bottom = floor if cut else lo
    span = max(hi - bottom, 1.0)
    return bottom - (0.0 if cut else 0.05 * span), hi + 0.08 * span, floor if cut else -np.inf


def plot_growth_rates(rates: Any, ax: Any = None, *, title: str | None = None, label: str | None = None) -> Any:
    """Growth rate [dB per 10^6 axle passes] against wavelength [m], moving wheels and moving roughness.

    The rate axis shows the growing and the slowly decaying patterns: from 4 times the fastest growth (at
    least `GROWTH_FLOOR_DB`) below zero to above the fastest; how many patterns decay faster, below the
    axis, is stated in the legend.

    Parameters
    ----------
    rates : GrowthRates
        Or alike: ``wavelength_m``, ``rate_db_per_million_passes``, ``moving_roughness`` (dict of arrays),
        optionally ``traffic`` (named in the title).
    ax, title, label : As `plot_force_spectrum`.

    Returns
    -------
    matplotlib.axes.Axes
    """
    from matplotlib.ticker import FuncFormatter, LogLocator, NullFormatter

    ax = new_axes(ax)
    i0 = next_curve(ax)
    pre = f"{label}: " if label else ""
    lam = np.asarray(rates.wavelength_m, dtype=float)
    rate = np.asarray(rates.rate_db_per_million_passes, dtype=float)
    ax.semilogx(lam, rate, label=f"{pre}moving wheels (eigenvalues)", **curve_style(i0, line=False))
    for i, (key, r) in enumerate(rates.moving_roughness.items()):
        o = np.argsort(lam)
        ax.semilogx(lam[o], np.asarray(r)[o], label=f"{pre}moving roughness, wheel at {key}",
                    **curve_style(i0 + i + 1, marker=False))
    ax.axhline(0.0, color="0.5", linewidth=0.8)
    bottom, top, floor = _rate_limits(ax)
    ax.set_ylim(bottom, top)
    ax.xaxis.set_major_locator(LogLocator(base=10.0, subs=(1.0, 2.0, 5.0)))
    ax.xaxis.set_major_formatter(FuncFormatter(lambda v, _: f"{v:g}"))
    ax.xaxis.set_minor_formatter(NullFormatter())
    ax.set_xlabel("Roughness wavelength [m]")
    ax.set_ylabel("Growth rate [dB per 10^6 axle passes]")
    traffic = traffic_text(getattr(rates, "traffic", ()))
    set_title(ax, "Roughness growth rate of every pattern of the period" + (f"\n{traffic}" if traffic else ""),
              title)
    note = ""
    if np.isfinite(floor):
        note = below_floor_note(int(np.count_nonzero(rate < floor)), int(np.count_nonzero(np.isfinite(rate))),
                                floor, "dB per 10^6 passes")
        note = note.replace(" (not drawn)", ": faster decay, below the axis").replace(" of ", " of the ", 1)
        note = note.replace(" below ", " patterns below ", 1)
    legend_outside(ax, "below", case=None if label else title, title=note or None, ncol=2)
    return ax


#: Style of the initial roughness in `plot_growth_spectra`: wide and grey, under the later spectra.
INITIAL_STYLE = {"color": "0.6", "ls": "-", "lw": 3.5, "marker": "o", "ms": 7, "mfc": "0.8", "mec": "0.45",
                 "alpha": 0.8, "zorder": 1.2, "gid": CURVE_GID}


def plot_growth_spectra(evolution: Any, ax: Any = None, *, title: str | None = None,
                        label: str | None = None) -> Any:
    """1/3-octave roughness spectra [dB re 1 µm] after each output number of passes, long to short.

    The initial roughness (0 passes) is drawn wide and grey beneath the later spectra, which it meets
    wherever the wear has not changed the roughness yet.

    Parameters
    ----------
    evolution : GrowthEvolution
        Or alike: ``spectra`` (RoughnessSpectrum or None each), ``axle_passes``, optionally ``traffic``.
    ax, title, label : As `plot_force_spectrum`.

    Returns
    -------
    matplotlib.axes.Axes
    """
    ax = new_axes(ax)
    pre = f"{label}: " if label else ""
    curves, styles = [], []
    i0 = next_curve(ax)
    for p, s in zip(evolution.axle_passes, evolution.spectra):
        if s is None:
            continue
        initial = p == 0
        name = f"{pre}initial roughness (0 axle passes)" if initial else f"{pre}after {p:,.0f} axle passes"
        curves.append((np.asarray(s.wavelength_m), np.asarray(s.level_db), name))
        styles.append(dict(INITIAL_STYLE) if initial else curve_style(i0 + len(styles)))
    traffic = traffic_text(getattr(evolution, "traffic", ()))
    set_title(ax, "Roughness spectrum during growth" + (f"\n{traffic}" if traffic else ""), title)
    wavelength_levels(ax, curves, styles=styles, legend="auto", case=None if label else title)
    return ax
