"""Plots of what the track feels: EN 15461 decay rates and pass-by histories and band spectra.

They take `fourail.track_response.DecayRates` and `fourail.track_response.PassBy` (or alike).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from ..bands import band_number, nominal
from ._style import CURVE_GID, already_drawn, curve_style, new_axes, next_curve

__all__ = ["plot_decay_rates", "plot_passby_history", "plot_passby_bands"]


#: ``gid`` of the ISO 3095 limit and of the ``DR_min`` line (drawn once per axes).
_LIMIT_GID, _DRMIN_GID = "fourail-iso3095-limit", "fourail-decay-minimum"
#: ``gid`` of the wheel-passage lines of a pass-by history (drawn once per passage time and axes).
_PASSAGE_GID = "fourail-passage"


def _band_ticks(ax: Any) -> None:
    """Ticks at every band of the decay curves on `ax` (x = band number), labelled with the nominal centres."""
    numbers = sorted({int(round(v)) for line in ax.get_lines() if line.get_gid() == CURVE_GID
                      for v in np.asarray(line.get_xdata(), dtype=float) if np.isfinite(v)})
    ax.set_xticks(numbers)
    ax.set_xticklabels([f"{nominal(10.0 ** (n / 10.0)):g}" for n in numbers], rotation=90)


def plot_decay_rates(rates: Any, ax: Any = None, *, floquet: bool = True, label: str | None = None,
                     **kwargs: Any) -> Any:
    """Decay rate [dB/m] per 1/3-octave band in the standard's form: log rate axis, bands equidistant.

    The x axis is the band number ``round(10 log10 f)``, so tracks computed over different bands line up;
    the ISO 3095 limit and the ``DR_min`` line are drawn once per Axes.

    Parameters
    ----------
    rates : DecayRates
        ``nominal_hz``, ``decay_rate_db_per_m``, ``floquet_db_per_m``, ``limits_db_per_m``,
        ``minimum_measurable_db_per_m``.
    floquet : bool
        Also draw the decay of the propagating Floquet wave (same colour, thin, no marker).
    ax, label : As `plot_force_spectrum` (default label ``"EN 15461 decay rate"``).
    **kwargs
        Style passed to ``ax.plot`` of the decay rate (e.g. ``color``, ``ls``, ``marker``).

    Returns
    -------
    matplotlib.axes.Axes
    """
    ax = new_axes(ax)
    f = np.asarray(rates.nominal_hz, dtype=float)
    x = band_number(f) if f.size else np.array([], dtype=int)
    style = {**curve_style(next_curve(ax)), **kwargs}
    (line,) = ax.plot(x, rates.decay_rate_db_per_m, label=label or "EN 15461 decay rate", **style)
    if floquet:
        ax.plot(x, rates.floquet_db_per_m, color=line.get_color(), ls="--", lw=1.0,
                label=f"{label}: propagating Floquet wave" if label else "propagating Floquet wave")
    lim = np.array([np.nan if v is None else v for v in rates.limits_db_per_m], dtype=float)
    if np.isfinite(lim).any() and not already_drawn(ax, _LIMIT_GID):
        ax.step(x, lim, where="mid", color="k", lw=1.5, label="ISO 3095 minimum (vertical)", gid=_LIMIT_GID)
    drmin = float(rates.minimum_measurable_db_per_m)
    if not any(ln.get_gid() == _DRMIN_GID and np.isclose(ln.get_ydata()[0], drmin) for ln in ax.get_lines()):
        first = not already_drawn(ax, _DRMIN_GID)
        ax.axhline(drmin, color="0.5", ls=":", gid=_DRMIN_GID,
                   label="DR_min = 4.343/x_max" if first else f"DR_min = {drmin:.3g} dB/m")
    ax.set_yscale("log")
    _band_ticks(ax)
    ax.set_xlabel("one-third-octave band [Hz]")
    ax.set_ylabel("decay rate [dB/m]")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    return ax


def plot_passby_history(passby: Any, quantity: str = "rail_displacement", index: int = 0, ax: Any = None, *,
                        label: str | None = None, **kwargs: Any) -> Any:
    """A pass-by time history with the wheel passages marked (once per Axes).

    Parameters
    ----------
    passby : PassBy
        ``time_s``, ``rail_x_m``, ``sleeper_x_m``, ``passage_times(x)`` and the histories.
    quantity : str
        ``"rail_displacement"`` (at ``rail_x_m[index]``, in mm, positive down) or ``"ballast_force"`` /
        ``"pad_force"`` (of sleeper ``index``, in kN, positive in compression).
    index : int
        Which rail point or sleeper.
    ax, label : As `plot_force_spectrum` (no label: no legend).
    **kwargs
        Style passed to ``ax.plot``.

    Returns
    -------
    matplotlib.axes.Axes
    """
    ax = new_axes(ax)
    t = np.asarray(passby.time_s)
    style = {**curve_style(next_curve(ax), marker=False), "lw": 0.8, **kwargs}
    if quantity == "rail_displacement":
        x = float(passby.rail_x_m[index])
        ax.plot(t, 1e3 * np.asarray(passby.rail_displacement[index]), label=label, **style)
        ax.set_ylabel(f"rail displacement at x = {x:g} m [mm, down +]")
    else:
        x = float(passby.sleeper_x_m[index])
        data = passby.ballast_force if quantity == "ballast_force" else passby.pad_force
        ax.plot(t, 1e-3 * np.asarray(data[index]), label=label, **style)
        ax.set_ylabel(f"{quantity.replace('_', ' ')}, sleeper at {x:g} m [kN, compression +]")
    marked = [float(ln.get_xdata()[0]) for ln in ax.get_lines() if ln.get_gid() == _PASSAGE_GID]
    for tp in passby.passage_times(x):
        if not np.any(np.isclose(tp, marked, rtol=0.0, atol=1e-9 * max(1.0, abs(tp)))):
            ax.axvline(tp, color="0.5", ls="--", lw=0.8, gid=_PASSAGE_GID)
    ax.set_xlabel("time t [s] (wheel l at a_l + c t; dashed: wheel passages)")
    ax.grid(True, alpha=0.3)
    if ax.get_legend_handles_labels()[0]:
        ax.legend(fontsize=8)
    return ax


def plot_passby_bands(passby: Any, ax: Any = None, *, label: str | None = None) -> Any:
    """1/3-octave velocity levels [dB re 1e-9 m/s] of the rail points and sleepers during the pass.

    Parameters
    ----------
    passby : PassBy
        ``band_hz`` and ``band_levels("rail_velocity" | "sleeper_velocity", i)``.
    ax, label : As `plot_force_spectrum`.

    Returns
    -------
    matplotlib.axes.Axes
    """
    ax = new_axes(ax)
    f = np.asarray(passby.band_hz, dtype=float)
    i = np.arange(f.size)
    pre, k = (f"{label}: " if label else ""), next_curve(ax)
    for j, x in enumerate(passby.rail_x_m):
        ax.plot(i, passby.band_levels("rail_velocity", j), label=f"{pre}rail at x = {x:g} m", **curve_style(k))
        k += 1
    for j, x in enumerate(passby.sleeper_x_m):
        ax.plot(i, passby.band_levels("sleeper_velocity", j), label=f"{pre}sleeper at {x:g} m", **curve_style(k))
        k += 1
    ax.set_xticks(i[::2])
    ax.set_xticklabels([f"{v:g}" for v in f[::2]], rotation=90)
    ax.set_xlabel("one-third-octave band [Hz]")
    ax.set_ylabel("velocity level over the pass [dB re 1e-9 m/s]")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    return ax
