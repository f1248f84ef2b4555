"""Plots of what the track feels: EN 15461 decay rates and pass-by histories and band spectra.

They take `fourail.track_response.DecayRates` and `fourail.track_response.PassBy`
(or objects with the same attributes), never importing the package that makes them.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from ._style import new_axes

__all__ = ["plot_decay_rates", "plot_passby_history", "plot_passby_bands"]


def plot_decay_rates(rates: Any, ax: Any = None, *, floquet: bool = True) -> Any:
    """Decay rate [dB/m] per one-third-octave band in the standard's form: log rate axis, bands equidistant.

    Parameters
    ----------
    rates : DecayRates
        ``nominal_hz``, ``decay_rate_db_per_m``, ``floquet_db_per_m``,
        ``limits_db_per_m``, ``minimum_measurable_db_per_m``.
    ax : matplotlib Axes, optional
        Axes to draw on; a new figure is made when omitted.
    floquet : bool
        Also draw the decay of the propagating Floquet wave.

    Returns
    -------
    matplotlib.axes.Axes
    """
    ax = new_axes(ax)
    f = np.asarray(rates.nominal_hz, dtype=float)
    i = np.arange(f.size)
    ax.plot(i, rates.decay_rate_db_per_m, "o-", label="EN 15461 decay rate")
    if floquet:
        ax.plot(i, rates.floquet_db_per_m, "s--", ms=4, label="propagating Floquet wave")
    lim = np.array([np.nan if v is None else v for v in rates.limits_db_per_m], dtype=float)
    if np.isfinite(lim).any():
        ax.step(i, lim, where="mid", color="k", lw=1.5, label="ISO 3095 minimum (vertical)")
    ax.axhline(rates.minimum_measurable_db_per_m, color="0.5", ls=":", label="DR_min = 4.343/x_max")
    ax.set_yscale("log")
    ax.set_xticks(i)
    ax.set_xticklabels([f"{v:g}" for v in f], rotation=90)
    ax.set_xlabel("one-third-octave band [Hz]")
    ax.set_ylabel("decay rate [dB/m]")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    return ax


def plot_passby_history(passby: Any, quantity: str = "rail_displacement", index: int = 0, ax: Any = None) -> Any:
    """A pass-by time history with the wheel passages marked.

    Parameters
    ----------
    passby : PassBy
        ``time_s``, ``rail_x_m``, ``sleeper_x_m``, ``passage_times(x)`` and the histories.
    quantity : str
        ``"rail_displacement"`` (at ``rail_x_m[index]``, drawn in mm) or
        ``"ballast_force"`` / ``"pad_force"`` (of sleeper ``index``, drawn in kN).
    index : int
        Which rail point or sleeper.
    ax : matplotlib Axes, optional
        Axes to draw on.

    Returns
    -------
    matplotlib.axes.Axes
    """
    ax = new_axes(ax)
    t = np.asarray(passby.time_s)
    if quantity == "rail_displacement":
        x = float(passby.rail_x_m[index])
        ax.plot(t, 1e3 * np.asarray(passby.rail_displacement[index]), lw=0.8)
        ax.set_ylabel(f"rail displacement at x = {x:g} m [mm, down +]")
    else:
        x = float(passby.sleeper_x_m[index])
        data = passby.ballast_force if quantity == "ballast_force" else passby.pad_force
        ax.plot(t, 1e-3 * np.asarray(data[index]), lw=0.8)
        ax.set_ylabel(f"{quantity.replace('_', ' ')}, sleeper at {x:g} m [kN, compression +]")
    for tp in passby.passage_times(x):
        ax.axvline(tp, color="0.5", ls="--", lw=0.8)
    ax.set_xlabel("time t [s] (wheel l at a_l + c t; dashed: wheel passages)")
    ax.grid(True, alpha=0.3)
    return ax


def plot_passby_bands(passby: Any, ax: Any = None) -> Any:
    """One-third-octave velocity levels of the rail points and sleepers during the pass [dB re 1e-9 m/s].

    Parameters
    ----------
    passby : PassBy
        ``band_hz`` and ``band_levels("rail_velocity" | "sleeper_velocity", i)``.
    ax : matplotlib Axes, optional
        Axes to draw on.

    Returns
    -------
    matplotlib.axes.Axes
    """
    ax = new_axes(ax)
    f = np.asarray(passby.band_hz, dtype=float)
    i = np.arange(f.size)
    for j, x in enumerate(passby.rail_x_m):
        ax.plot(i, passby.band_levels("rail_velocity", j), "o-", ms=3, label=f"rail at x = {x:g} m")
    for j, x in enumerate(passby.sleeper_x_m):
        ax.plot(i, passby.band_levels("sleeper_velocity", j), "s--", ms=3, label=f"sleeper at {x:g} m")
    ax.set_xticks(i[::2])
    ax.set_xticklabels([f"{v:g}" for v in f[::2]], rotation=90)
    ax.set_xlabel("one-third-octave band [Hz]")
    ax.set_ylabel("velocity level over the pass [dB re 1e-9 m/s]")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    return ax
