"""Plots of what the track feels: EN 15461 decay rates and pass-by histories and band spectra.

They take `fourail.track_response.DecayRates` and `fourail.track_response.PassBy` (or alike).
"""

from __future__ import annotations

import textwrap
from typing import Any

import numpy as np

from ..bands import band_number, nominal
from ..errors import InputError
from ._style import (CURVE_GID, TITLE_WIDTH, already_drawn, curve_style, legend_outside, mark_at, new_axes,
                     next_curve, panel_axes, set_title)

__all__ = ["plot_decay_rates", "plot_passby_history", "plot_passby_bands", "plot_force_density"]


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
                     title: str | None = None, **kwargs: Any) -> Any:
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
    ax, label, title : As `plot_force_spectrum` (default label ``"EN 15461 decay rate"``).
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
    ax.set_xlabel("1/3-octave band centre frequency [Hz]")
    ax.set_ylabel("Decay rate [dB/m]")
    ax.grid(True, which="both", alpha=0.3)
    what = getattr(rates, "title", "") or "EN 15461 track decay rate"
    set_title(ax, what[:1].upper() + what[1:], title)
    legend_outside(ax, case=None if label else title)
    return ax


#: What each pass-by history is: (panel title, axis label, scale to the axis unit, name of its point).
_HISTORIES = {
    "rail_displacement": ("Rail displacement", "Rail displacement [mm, down +]", 1e3, "rail"),
    "rail_velocity": ("Rail velocity", "Rail velocity [mm/s, down +]", 1e3, "rail"),
    "rail_acceleration": ("Rail acceleration", "Rail acceleration [m/s², down +]", 1.0, "rail"),
    "pad_force": ("Rail-pad force", "Pad force [kN, compression +]", 1e-3, "sleeper"),
    "ballast_force": ("Ballast force", "Ballast force [kN, compression +]", 1e-3, "sleeper"),
    "sleeper_displacement": ("Sleeper displacement", "Sleeper displacement [mm, down +]", 1e3, "sleeper"),
    "sleeper_velocity": ("Sleeper velocity", "Sleeper velocity [mm/s, down +]", 1e3, "sleeper"),
    "sleeper_acceleration": ("Sleeper acceleration", "Sleeper acceleration [m/s², down +]", 1.0, "sleeper"),
}


def _point(passby: Any, quantity: str, index: int) -> tuple[float, str]:
    """Position [m] of rail point or sleeper `index` of `quantity`, and its name (``"rail at x = 0.3 m"``)."""
    if _HISTORIES[quantity][3] == "rail":
        x = float(passby.rail_x_m[index])
        return x, f"rail at x = {x:g} m"
    x = float(passby.sleeper_x_m[index])
    j = getattr(passby, "sleeper_index", None)
    return x, (f"sleeper j = {int(j[index])} (x = {x:g} m)" if j is not None else f"sleeper at x = {x:g} m")


def _passages(ax: Any, passby: Any, x: float) -> None:
    """The wheel passages over `x` as dashed lines, each time once per Axes."""
    marked = [float(ln.get_xdata()[0]) for ln in ax.get_lines() if ln.get_gid() == _PASSAGE_GID]
    for tp in passby.passage_times(x):
        if not np.any(np.isclose(tp, marked, rtol=0.0, atol=1e-9 * max(1.0, abs(tp)))):
            ax.axvline(tp, color="0.5", ls="--", lw=0.8, gid=_PASSAGE_GID)


def plot_passby_history(passby: Any, quantity: str = "rail_displacement", index: int | None = 0, ax: Any = None, *,
                        label: str | None = None, title: str | None = None, **kwargs: Any) -> Any:
    """A pass-by time history with the wheel passages marked (once per Axes); ``index=None``: every point.

    A force history also shows the peak static force of the sleeper (``c -> 0``), when known.

    Parameters
    ----------
    passby : PassBy
        ``time_s``, ``rail_x_m``, ``sleeper_x_m``, ``passage_times(x)`` and the histories.
    quantity : str
        ``"rail_displacement"``, ``"rail_velocity"``, ``"rail_acceleration"`` (at ``rail_x_m[index]``) or
        ``"pad_force"``, ``"ballast_force"``, ``"sleeper_displacement"``, ``"sleeper_velocity"``,
        ``"sleeper_acceleration"`` (of sleeper ``index``); displacements in mm, positive down, forces in kN,
        positive in compression.
    index : int or None
        Which rail point or sleeper; None: every one, one panel each (a new figure; ``ax`` is not used).
    ax, label, title : As `plot_force_spectrum` (no label: the point names the curve).
    **kwargs
        Style passed to ``ax.plot``.

    Returns
    -------
    matplotlib.axes.Axes or numpy.ndarray of them
        The Axes; with ``index=None`` the panels, top to bottom.
    """
    if quantity not in _HISTORIES:
        raise InputError(f"pass-by quantity must be one of {', '.join(_HISTORIES)}, got {quantity!r}")
    what, ylabel, scale, kind = _HISTORIES[quantity]
    speed = getattr(passby, "speed", None)
    at = f", {speed:g} m/s" if speed is not None else ""
    law = getattr(passby, "damping", "")  # `Damping.describe`, under the time axis
    if index is None:
        count = len(passby.rail_x_m if kind == "rail" else passby.sleeper_x_m)
        axes = panel_axes(count)
        for i, a in enumerate(axes):
            plot_passby_history(passby, quantity, i, ax=a, label=label, title=title if i == 0 else None, **kwargs)
            a.set_title("")
            if i < count - 1:
                a.set_xlabel("")
        points = "every rail point" if kind == "rail" else "every sleeper"
        set_title(axes[0], f"{what} during the pass{at}, {points} asked for" if count > 1 else
                  f"{what} during the pass{at}, {_point(passby, quantity, 0)[1]}", title)
        return axes
    ax = new_axes(ax)
    t = np.asarray(passby.time_s)
    x, name = _point(passby, quantity, index)
    style = {**curve_style(next_curve(ax), marker=False), "lw": 0.9, **kwargs}
    ax.plot(t, scale * np.asarray(getattr(passby, quantity)[index]), label=label or name, **style)
    static = getattr(passby, f"static_{quantity}", None) if quantity.endswith("_force") else None
    if static is not None and np.size(static) > index and np.isfinite(static[index]) and label is None:
        ax.axhline(scale * float(static[index]), color="0.35", lw=0.9, ls=(0, (4, 2, 1, 2)),
                   label=f"static peak (c → 0) {scale * float(static[index]):.3g} kN")
    _passages(ax, passby, x)
    ax.set_ylabel(ylabel)
    ax.set_xlabel("Time t [s] (wheel l at a_l + c t; dashed: the wheels passing the point)"
                  + (f"\n{textwrap.fill(law, TITLE_WIDTH)}" if law else ""))
    ax.grid(True, alpha=0.3)
    set_title(ax, f"{what}, {name}{at}", title)
    legend_outside(ax, case=None if label else title)
    return ax


def plot_passby_bands(passby: Any, ax: Any = None, *, label: str | None = None, title: str | None = None,
                      shortest_wavelength: float | None = None) -> Any:
    """1/3-octave velocity levels [dB re 1e-9 m/s] of the rail points and sleepers during the pass.

    Parameters
    ----------
    passby : PassBy
        ``band_hz``, ``band_levels("rail_velocity" | "sleeper_velocity", i)``, ``speed`` and optionally
        ``shortest_wavelength_m``.
    ax, label, title : As `plot_force_spectrum`.
    shortest_wavelength : float, optional
        Shortest roughness wavelength solved for [m] (default the pass-by's ``shortest_wavelength_m``): its
        frequency ``c / lambda_min`` is marked as the roughness's cut-off, above which only the moving axle
        load excites the track.

    Returns
    -------
    matplotlib.axes.Axes
    """
    from ._levels import frequency_band_axis
    from .bands import cutoff_marks

    ax = new_axes(ax)
    f = np.asarray(passby.band_hz, dtype=float)
    pre, k = (f"{label}: " if label else ""), next_curve(ax)
    for j, x in enumerate(passby.rail_x_m):
        ax.plot(f, passby.band_levels("rail_velocity", j), label=f"{pre}rail at x = {x:g} m", **curve_style(k))
        k += 1
    for j, x in enumerate(passby.sleeper_x_m):
        ax.plot(f, passby.band_levels("sleeper_velocity", j), label=f"{pre}sleeper at {x:g} m", **curve_style(k))
        k += 1
    speed = getattr(passby, "speed", None)
    if shortest_wavelength is None:
        shortest_wavelength = getattr(passby, "shortest_wavelength_m", None)
    marks = cutoff_marks(speed, shortest_wavelength) if speed is not None else {}
    mark_at(ax, marks)
    frequency_band_axis(ax, f)
    ax.set_ylabel("Velocity level over the pass [dB re 1e-9 m/s]")
    ax.grid(True, which="both", alpha=0.3)
    set_title(ax, "Rail and sleeper velocity over the pass in 1/3-octave bands"
              + (f", {speed:g} m/s" if speed is not None else ""), title)
    legend_outside(ax, "auto", case=None if label else title)
    return ax


def plot_force_density(passby: Any, ax: Any = None, *, label: str | None = None, title: str | None = None) -> Any:
    """Ballast-force density level per 1/3-octave band [dB re 1 N/sqrt(m)]: the source of ground vibration.

    Parameters
    ----------
    passby : PassBy
        ``density_band_numbers``, ``ballast_force_density_db()``, ``vehicle_length_m``, ``speed``.
    ax, label, title : As `plot_force_spectrum` (default label ``"ballast-force density"``).

    Returns
    -------
    matplotlib.axes.Axes
    """
    from ._levels import frequency_band_axis

    ax = new_axes(ax)
    f = np.atleast_1d(nominal(10.0 ** (np.asarray(passby.density_band_numbers) / 10.0))).astype(float)
    level = np.asarray(passby.ballast_force_density_db(), dtype=float)
    ax.plot(f, np.where(np.isfinite(level), level, np.nan),
            label=label or f"ballast-force density, vehicles of {passby.vehicle_length_m:g} m",
            **curve_style(next_curve(ax)))
    frequency_band_axis(ax, f)
    ax.set_ylabel("Force density [dB re 1 N/√m]")
    ax.grid(True, which="both", alpha=0.3)
    set_title(ax, f"Ballast-force density (ground-vibration source), {passby.speed:g} m/s", title)
    legend_outside(ax, "auto", case=None if label else title)
    return ax
